"""Cell-vertex finite-volume grid on the unrolled film (theta periodic, zeta = z/R with P = 1 at the ends).

Nodes: theta_i (i = 0..nTheta-1, theta_0 = 0), zeta_j (j = 0..nZ-1) with zeta_0 = 0 and zeta_{nZ-1} = L/R;
the end rows are Dirichlet (ambient). Control-volume faces lie half-way between nodes, so the spacing
may vary in both directions: uniform by default, axially clustered toward the ends (``clustering``), or
refined around the orifices of an injection-fed bearing (``orificeRefinement``). Unknowns are the
interior nodes, numbered k = (j-1)*nTheta + i.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..checks import CheckChoice, CheckInteger, CheckNonNegative, CheckPositive, CheckRange
from ..errors import InputError

__all__ = ["Grid", "FilmGrid", "RefinedCoordinates"]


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
        orificeRefinement: r >= 0: local refinement around the orifices of an injection-fed bearing, in
            theta around each injector angle and in z around each orifice plane. The node density is
            1 + r times the far-field density over the orifice (smooth plateau of half-width
            ``refinementWidth`` orifice diameters, :func:`RefinedCoordinates`). 0 (the default) = off:
            the grid is exactly the one without this option. Needs ``clustering`` = 0.
        refinementWidth: half-width of the refined zone in orifice diameters (> 0; 1 = the orifice disc
            and one orifice radius around it).
        orificeSource: the feed region of each orifice in the film: 'annulus' (the default: the pin-bore
            annulus d_int < d < d0, weighted with its Poiseuille profile, a ring source) or 'disc' (the
            whole orifice disc d < d0, area-weighted, a pocket of the orifice's size). Either is sampled
            by quadrature points assigned to the control volumes that contain them, so the discrete
            source converges to the physical region as the cells shrink.

    Example:
        >>> Grid(72, 24).nUnknowns
        1584
    """
    nTheta: int = 72
    nZ: int = 24
    clustering: float = 0.0
    orificeRefinement: float = 0.0
    refinementWidth: float = 1.0
    orificeSource: str = "annulus"

    def __post_init__(self):
        CheckInteger("nTheta", self.nTheta, low=8, where="Grid")
        CheckInteger("nZ", self.nZ, low=3, where="Grid")
        CheckRange("clustering", self.clustering, 0.0, 1.0, highOpen=True, where="Grid")
        CheckNonNegative("orificeRefinement", self.orificeRefinement, where="Grid")
        CheckPositive("refinementWidth", self.refinementWidth, where="Grid")
        CheckChoice("orificeSource", self.orificeSource, ("annulus", "disc"), "Grid")
        if self.orificeRefinement > 0 and self.clustering > 0:
            raise InputError(f"Grid: orificeRefinement = {self.orificeRefinement!r} with clustering = "
                             f"{self.clustering!r}: choose one (end clustering or orifice refinement)")

    @property
    def nUnknowns(self):
        return self.nTheta * (self.nZ - 2)

    @property
    def refined(self):
        """True when the grid is refined around the orifices."""
        return self.orificeRefinement > 0

    def Describe(self):
        d = {"nTheta": self.nTheta, "nZ": self.nZ, "clustering": self.clustering}
        if self.refined:   # only then: the cache keys of the grids without these options stay as they were
            d.update(orificeRefinement=self.orificeRefinement, refinementWidth=self.refinementWidth)
        if self.orificeSource != "annulus":
            d["orificeSource"] = self.orificeSource
        return d


def RefinedCoordinates(n, length, centres, halfWidth, refinement, periodic, samples=20000):
    """Node coordinates with density 1 + refinement * sum_k exp(-((x - c_k)/halfWidth)^4) (smooth plateau).

    The nodes are the inverse of the normalised cumulative density at equal steps, so that refining the
    node count keeps the same mapping (a smooth grid family for Richardson extrapolation).

    Args:
        n: number of nodes (periodic: nodes 0..n-1 on [0, length), node 0 at 0; else n nodes on [0, length]
            including both ends).
        length: period or interval length (any unit, the same as ``centres`` and ``halfWidth``).
        centres: refinement centres; periodic distances are wrapped.
        halfWidth: plateau half-width (> 0).
        refinement: r >= 0 (0: uniform).
        periodic: circumferential (True) or axial (False) coordinate.
        samples: resolution of the cumulative density (trapezoid rule).

    Returns:
        (n,) increasing coordinates.

    Example:
        >>> x = RefinedCoordinates(8, 1.0, [0.5], 0.1, 0.0, periodic=False)
        >>> bool(np.allclose(x, np.linspace(0, 1, 8)))
        True
    """
    xs = np.linspace(0.0, length, samples + 1)
    rho = np.ones_like(xs)
    for c in np.unique(np.asarray(centres, float)):
        d = xs - c
        if periodic:
            d = (d + 0.5 * length) % length - 0.5 * length
        rho += refinement * np.exp(-(d / halfWidth) ** 4)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (rho[1:] + rho[:-1]) * np.diff(xs))])
    cum /= cum[-1]
    s = np.arange(n) / n if periodic else np.linspace(0.0, 1.0, n)
    x = np.interp(s, cum, xs)
    if not periodic:
        x[0], x[-1] = 0.0, length
    return x


class FilmGrid:
    """Geometry arrays of a :class:`Grid` on a bearing (built once per bearing and grid).

    Attributes:
        theta (nTheta,), zeta (nZ,): node coordinates; thetaFace (nTheta,): theta_{i+1/2}, half-way to the
            next node.
        dTheta: mean circumferential spacing 2 pi / nTheta (the spacing itself on a grid without
            orifice refinement).
        thetaSpacing (nTheta,): theta_{i+1} - theta_i (periodic); cvTheta (nTheta,), cvZeta (nZ,):
            control-volume widths (end rows: half volumes). On uniform theta both equal dTheta.
        uniformTheta: True unless the grid is refined around the orifices (a bearing without injectors
            ignores ``orificeRefinement``).
        area (nZ, nTheta): control-volume areas cvZeta x cvTheta in (theta, zeta).
        faces: arrays a, b (full node indices), coef (CV face length), spacing (node distance across the
            face), kind (0 theta, 1 zeta), cosf, sinf (of the face angle).
        gammaWeights (nInjectors, nZ, nTheta): footprint of each injector, each summing to 1.
    """

    def __init__(self, bearing, grid):
        self.grid = grid
        nT, nZ = grid.nTheta, grid.nZ
        self.nT, self.nZ = nT, nZ
        lr = bearing.length / bearing.radius
        self.lengthRatio = lr
        self.dTheta = 2.0 * math.pi / nT
        refine = grid.refined and bool(bearing.injectors)
        if refine:
            R = bearing.radius
            width = grid.refinementWidth * max(inj.orificeDiameter for inj in bearing.injectors)
            self.zeta = RefinedCoordinates(nZ, lr, [inj.axialPosition / R for inj in bearing.injectors],
                                           width / R, grid.orificeRefinement, periodic=False)
            self.theta = RefinedCoordinates(nT, 2.0 * math.pi, [inj.angle % (2.0 * math.pi) for inj in bearing.injectors],
                                            width / R, grid.orificeRefinement, periodic=True)
            self.thetaSpacing = np.diff(self.theta, append=2.0 * math.pi)
            self.cvTheta = 0.5 * (self.thetaSpacing + np.roll(self.thetaSpacing, 1))
            self.thetaFace = self.theta + 0.5 * self.thetaSpacing
        else:
            s = np.linspace(0.0, 1.0, nZ)
            beta = grid.clustering
            self.zeta = lr * ((1.0 - beta) * s + beta * 0.5 * (1.0 - np.cos(math.pi * s)))
            self.theta = np.arange(nT) * self.dTheta
            self.thetaSpacing = np.full(nT, self.dTheta)
            self.cvTheta = np.full(nT, self.dTheta)
            self.thetaFace = self.theta + 0.5 * self.dTheta
        self.uniformTheta = not refine
        dz = np.diff(self.zeta)
        cvz = np.zeros(nZ)
        cvz[1:-1] = 0.5 * (dz[:-1] + dz[1:])
        cvz[0], cvz[-1] = 0.5 * dz[0], 0.5 * dz[-1]
        self.cvZeta = cvz
        self.area = np.outer(cvz, self.cvTheta)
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
        self.faceCoef = np.concatenate([self.cvZeta[jT], self.cvTheta[iZ]])
        self.faceSpacing = np.concatenate([self.thetaSpacing[iT], dz[jZ]])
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
        """Distribute each injector's footprint over the control volumes (area-weighted).

        The footprint is the orifice's physical feed region, not a point: the annulus d_int/2 < r < d0/2
        (Gauss in r with the Poiseuille weight) or the disc r < d0/2 (uniform in area), uniform in angle
        (``Grid.orificeSource``). Its quadrature points are assigned to the control volume that contains
        them, so that the discrete source converges to the physical region as the cells shrink (on cells
        much larger than the orifice it is a point source). On a refined grid, or for the disc, the
        footprint is sampled at least four points per smallest cell along the ring. The weights are
        computed at the nominal gap and kept fixed when the gap changes (the footprint radius moves by at
        most a few tens of micrometres).
        """
        nInj = len(bearing.injectors)
        w = np.zeros((nInj, self.nZ, self.nT))
        R = bearing.radius
        zFaces = np.concatenate([[-np.inf], 0.5 * (self.zeta[1:] + self.zeta[:-1]), [np.inf]])
        xg, wg = np.polynomial.legendre.leggauss(nRad)
        disc = self.grid.orificeSource == "disc"
        nDisc = nRad
        if disc or not self.uniformTheta:
            # at least 4 points per smallest cell along the ring (and 2 across the disc); a multiple of 4:
            # no point on the orifice's own axes, so that a symmetric grid gets symmetric weights
            hMin = R * min(float(np.min(self.thetaSpacing)), float(np.min(np.diff(self.zeta))))
            d0 = max(inj.orificeDiameter for inj in bearing.injectors)
            nRing = max(nRing, 4 * int(math.ceil(math.pi * d0 / hMin)))
            nDisc = max(nRad, 2 * int(math.ceil(d0 / hMin)))
        for k, inj in enumerate(bearing.injectors):
            ro, ri = inj.orificeDiameter / 2.0, inj.innerDiameter / 2.0
            if disc:    # uniform over the orifice disc: r^2 uniform in (0, ro^2), equal weights
                r = ro * np.sqrt((np.arange(nDisc) + 0.5) / nDisc)
                wr = np.full(nDisc, 1.0)
            else:
                r = ri + (ro - ri) * (xg + 1.0) / 2.0
                phi = (ro ** 2 - r ** 2) - (ro ** 2 - ri ** 2) * np.log(ro / r) / np.log(ro / ri)
                wr = wg * phi * r
            a = (np.arange(nRing) + 0.5) * 2.0 * math.pi / nRing
            rr, aa = np.meshgrid(r, a, indexing="ij")
            ww = np.repeat(wr[:, None], nRing, axis=1)
            th = (inj.angle + rr * np.cos(aa) / R) % (2.0 * math.pi)
            ze = (inj.axialPosition + rr * np.sin(aa)) / R
            if self.uniformTheta:
                it = np.rint(th / self.dTheta).astype(int) % self.nT
            else:   # the control volume of node i spans [thetaFace[i-1], thetaFace[i])
                it = np.searchsorted(self.thetaFace, th, side="right") % self.nT
            # points in an ambient half-volume go to the first interior row (the source must not be lost)
            jz = np.clip(np.searchsorted(zFaces, ze.ravel()) - 1, 1, self.nZ - 2)
            np.add.at(w[k], (jz, it.ravel()), ww.ravel())
            w[k] /= w[k].sum()
        return w
