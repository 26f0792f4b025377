"""Cell-vertex finite-volume grid on the unrolled film (theta periodic, zeta = z/R with P = 1 at the ends).

Nodes: theta_i = i*2pi/nTheta (i = 0..nTheta-1), zeta_j (j = 0..nZ-1) with zeta_0 = 0 and
zeta_{nZ-1} = L/R; the end rows are Dirichlet (ambient). Control-volume faces lie half-way between
nodes. Unknowns are the interior nodes, numbered k = (j-1)*nTheta + i.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..checks import CheckInteger, CheckRange

__all__ = ["Grid", "FilmGrid"]


@dataclass(frozen=True)
class Grid:
    """Grid resolution.

    Args:
        nTheta: circumferential nodes (periodic), >= 8.
        nZ: axial nodes including both ambient end rows, >= 3.
        clustering: axial end clustering beta in [0, 1): zeta = (L/R)[(1-beta) s + beta (1-cos(pi s))/2];
            0 = uniform. 0.7 resolves the end boundary layers of thickness ~Lambda^-1/2 of a self-acting
            bearing (the largest error of a uniform 72 x 24 grid at Lambda >= 30: up to 2 % in load at
            L/D = 2); uniform resolves mid-length orifices of injection-fed bearings better. The solver's
            default grid (:func:`~exurotor.reynolds.static.DefaultGrid`) picks one of the two.

    Example:
        >>> Grid(72, 24).nUnknowns
        1584
    """
    nTheta: int = 72
    nZ: int = 24
    clustering: float = 0.0

    def __post_init__(self):
        CheckInteger("nTheta", self.nTheta, low=8, where="Grid")
        CheckInteger("nZ", self.nZ, low=3, where="Grid")
        CheckRange("clustering", self.clustering, 0.0, 1.0, highOpen=True, where="Grid")

    @property
    def nUnknowns(self):
        return self.nTheta * (self.nZ - 2)

    def Describe(self):
        return {"nTheta": self.nTheta, "nZ": self.nZ, "clustering": self.clustering}


class FilmGrid:
    """Geometry arrays of a :class:`Grid` on a bearing (built once per bearing and grid).

    Attributes:
        theta (nTheta,), zeta (nZ,): node coordinates; thetaFace (nTheta,): theta_{i+1/2}.
        area (nZ, nTheta): control-volume areas in (theta, zeta) (end rows: half volumes).
        faces: arrays a, b (full node indices), coef (CV face length), spacing, kind (0 theta, 1 zeta),
            cosf, sinf (of the face angle).
        gammaWeights (nInjectors, nZ, nTheta): footprint of each injector, each summing to 1.
    """

    def __init__(self, bearing, grid):
        self.grid = grid
        nT, nZ = grid.nTheta, grid.nZ
        self.nT, self.nZ = nT, nZ
        lr = bearing.length / bearing.radius
        self.lengthRatio = lr
        s = np.linspace(0.0, 1.0, nZ)
        beta = grid.clustering
        self.zeta = lr * ((1.0 - beta) * s + beta * 0.5 * (1.0 - np.cos(math.pi * s)))
        self.dTheta = 2.0 * math.pi / nT
        self.theta = np.arange(nT) * self.dTheta
        self.thetaFace = self.theta + 0.5 * self.dTheta
        dz = np.diff(self.zeta)
        cvz = np.zeros(nZ)
        cvz[1:-1] = 0.5 * (dz[:-1] + dz[1:])
        cvz[0], cvz[-1] = 0.5 * dz[0], 0.5 * dz[-1]
        self.cvZeta = cvz
        self.area = np.outer(cvz, np.full(nT, self.dTheta))
        # unknown numbering
        idx = -np.ones((nZ, nT), dtype=np.int64)
        idx[1:-1, :] = np.arange(grid.nUnknowns).reshape(nZ - 2, nT)
        self.unknownIndex = idx.ravel()
        self.interior = idx.ravel() >= 0
        node = np.arange(nZ * nT).reshape(nZ, nT)
        # theta faces (interior rows only: end rows are fixed at P = 1 and have no residual)
        aT = node[1:-1, :].ravel()
        bT = np.roll(node[1:-1, :], -1, axis=1).ravel()
        jT = np.repeat(np.arange(1, nZ - 1), nT)
        iT = np.tile(np.arange(nT), nZ - 2)
        # zeta faces (between rows j and j+1, all i)
        aZ = node[:-1, :].ravel()
        bZ = node[1:, :].ravel()
        iZ = np.tile(np.arange(nT), nZ - 1)
        jZ = np.repeat(np.arange(nZ - 1), nT)
        self.nThetaFaces = aT.size
        self.faceA = np.concatenate([aT, aZ])
        self.faceB = np.concatenate([bT, bZ])
        self.faceCoef = np.concatenate([self.cvZeta[jT], np.full(aZ.size, self.dTheta)])
        self.faceSpacing = np.concatenate([np.full(aT.size, self.dTheta), dz[jZ]])
        angT = self.thetaFace[iT]
        angZ = self.theta[iZ]
        self.faceCos = np.concatenate([np.cos(angT), np.cos(angZ)])
        self.faceSin = np.concatenate([np.sin(angT), np.sin(angZ)])
        self.isTheta = np.zeros(self.faceA.size, dtype=bool)
        self.isTheta[:aT.size] = True
        self.nodeCos = np.tile(np.cos(self.theta), nZ)
        self.nodeSin = np.tile(np.sin(self.theta), nZ)
        self.areaFlat = self.area.ravel()
        self.bottomFaces = np.arange(aT.size, aT.size + nT)              # between rows 0 and 1
        self.topFaces = np.arange(self.faceA.size - nT, self.faceA.size)  # between rows nZ-2 and nZ-1
        self.gammaWeights = self._InjectorWeights(bearing)

    def _InjectorWeights(self, bearing, nRing=96, nRad=4):
        """Distribute each injector's annular footprint over the control volumes (area-weighted).

        Quadrature points on the annulus d_int/2 < r < d0/2 (Gauss in r with the Poiseuille weight,
        uniform in angle) are assigned to the control volume (nearest node in theta and in zeta)
        that contains them. The weights are computed at the nominal gap and kept fixed when the
        gap changes (the footprint radius moves by at most a few tens of micrometres).
        """
        nInj = len(bearing.injectors)
        w = np.zeros((nInj, self.nZ, self.nT))
        R = bearing.radius
        zFaces = np.concatenate([[-np.inf], 0.5 * (self.zeta[1:] + self.zeta[:-1]), [np.inf]])
        xg, wg = np.polynomial.legendre.leggauss(nRad)
        for k, inj in enumerate(bearing.injectors):
            ro, ri = inj.orificeDiameter / 2.0, inj.innerDiameter / 2.0
            r = ri + (ro - ri) * (xg + 1.0) / 2.0
            phi = (ro ** 2 - r ** 2) - (ro ** 2 - ri ** 2) * np.log(ro / r) / np.log(ro / ri)
            wr = wg * phi * r
            a = (np.arange(nRing) + 0.5) * 2.0 * math.pi / nRing
            rr, aa = np.meshgrid(r, a, indexing="ij")
            ww = np.repeat(wr[:, None], nRing, axis=1)
            th = (inj.angle + rr * np.cos(aa) / R) % (2.0 * math.pi)
            ze = (inj.axialPosition + rr * np.sin(aa)) / R
            it = np.rint(th / self.dTheta).astype(int) % self.nT
            # points in an ambient half-volume go to the first interior row (the source must not be lost)
            jz = np.clip(np.searchsorted(zFaces, ze.ravel()) - 1, 1, self.nZ - 2)
            np.add.at(w[k], (jz, it.ravel()), ww.ravel())
            w[k] /= w[k].sum()
        return w
