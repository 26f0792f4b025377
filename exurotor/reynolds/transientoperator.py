"""The static solver's discrete Reynolds operator, evaluated fast for time stepping.

:class:`~exurotor.reynolds.static.FilmOperator` builds its index arrays and a new sparse matrix for
every operating point; a time step changes only the journal position, the spin and the injector
gaps. :class:`FastFilmOperator` builds the index arrays, the face-to-node summation matrix and the
sparsity pattern of the Jacobian once per grid and then evaluates the same residual R(P), the same
Jacobian dR/dP (values written into a fixed compressed-column pattern) and the same dR/dx_j as
FilmOperator (the same flux P^2-form diffusion, the same Couette face values, the same injection
source), so the physics is the static solver's; tests/reynolds/test_transient_operator.py checks
the two against each other to round-off.
"""

import math

import numpy as np
import scipy.sparse as sp

from ..errors import NumericalError

__all__ = ["FastFilmOperator"]

_CENTRAL = 0.5      # the face weight of the central scheme (identity-tested to take the factored flux)


class FastFilmOperator:
    """R(P), dR/dP and dR/dx_j of :class:`~exurotor.reynolds.static.FilmOperator` on fixed index arrays.

    Args:
        bearing: :class:`~exurotor.reynolds.geometry.GasBearing`.
        fg: :class:`~exurotor.reynolds.grid.FilmGrid`.
        scheme: Couette scheme of the static solver ('auto', 'central', 'hybrid', 'upwind').

    Call :meth:`Update` with the operating point before evaluating.
    """

    def __init__(self, bearing, fg, scheme="auto"):
        self.bearing, self.fg, self.scheme = bearing, fg, scheme
        self.ps = bearing.gas.supplyRatio
        nT, nZ = fg.nT, fg.nZ
        self.n = n = fg.grid.nUnknowns
        self._slice = slice(nT, nT * (nZ - 1))                  # interior rows are contiguous in the node list
        self._full = np.ones(nZ * nT)
        self.fa, self.fb = fg.faceA, fg.faceB
        self.cosF, self.sinF = fg.faceCos, fg.faceSin
        inter = fg.interior
        self.cosN, self.sinN = fg.nodeCos[inter], fg.nodeSin[inter]
        self._diffCoef = fg.faceCoef / (2.0 * fg.faceSpacing)     # A = diffCoef H^3
        self._convCoef = np.where(fg.isTheta, fg.faceCoef, 0.0)  # B = convCoef Lambda H
        self._spacing = fg.faceSpacing
        ua, ub = fg.unknownIndex[fg.faceA], fg.unknownIndex[fg.faceB]
        nf = fg.faceA.size
        # face -> interior node summation: r = S phi with +1 at the face's a node, -1 at its b node
        rows = np.concatenate([ua, ub])
        vals = np.concatenate([np.ones(nf), -np.ones(nf)])
        cols = np.concatenate([np.arange(nf), np.arange(nf)])
        m = rows >= 0
        self._sum = sp.csr_matrix((vals[m], (rows[m], cols[m])), shape=(n, nf))
        # Jacobian pattern: entries (ua,ua) da, (ua,ub) db, (ub,ua) -da, (ub,ub) -db, then the diagonal
        jr = np.concatenate([ua, ua, ub, ub, np.arange(n)])
        jc = np.concatenate([ua, ub, ua, ub, np.arange(n)])
        self._jmask = (jr >= 0) & (jc >= 0)
        key = jc[self._jmask] * n + jr[self._jmask]             # column-major order = CSC order
        uniq, self._jpos = np.unique(key, return_inverse=True)
        self._nnz = uniq.size
        self._indices = (uniq % n).astype(np.int32)
        self._indptr = np.searchsorted(uniq // n, np.arange(n + 1)).astype(np.int32)
        self._gapsKey = None
        self.gamma = np.zeros(n)
        self._injected = len(bearing.injectors) > 0
        self._kept = None
        # the FilmGrid numbering (theta faces of the interior rows, then axial faces) lets the central
        # residual work on (nZ, nTheta) views instead of gathering and scattering face values
        node = np.arange(nZ * nT).reshape(nZ, nT)
        self._nTF = nTF = nT * (nZ - 2)
        self._structured = (nf == nTF + nT * (nZ - 1)
                            and np.array_equal(fg.faceA[:nTF], node[1:-1].ravel())
                            and np.array_equal(fg.faceB[:nTF], np.roll(node[1:-1], -1, axis=1).ravel())
                            and np.array_equal(fg.faceA[nTF:], node[:-1].ravel())
                            and np.array_equal(fg.faceB[nTF:], node[1:].ravel())
                            and not np.any(self._convCoef[nTF:]))
        self._ext = np.ones((nZ, nT + 1))                         # nodal field with a periodic ghost column
        self._shapeT, self._shapeZ = (nZ - 2, nT), (nZ - 1, nT)

    def Update(self, bearingNumber, x, y, gaps):
        """Set the operating point: Lambda, journal position / C (x, y) and injector gaps (m)."""
        self.lam, self.x, self.y = float(bearingNumber), float(x), float(y)
        eps = math.hypot(self.x, self.y)
        if not eps < 1.0:                                          # H >= 1 - eps on every node and face
            raise NumericalError(f"film thickness <= 0 at (x, y) = ({x:.6g}, {y:.6g}) C: eccentricity ratio "
                                 f"{eps:.6g} (must be < 1)")
        hF = 1.0 - x * self.cosF - y * self.sinF
        self.hNode = 1.0 - x * self.cosN - y * self.sinN
        self.hFace = hF
        self.A = self._diffCoef * (hF * hF * hF)                  # (h * h * h: numpy pow is ~15x slower)
        self._halfB = (0.5 * self.lam) * self._convCoef * hF     # B/2, B = convCoef Lambda H
        if self._structured:
            self._AT = self.A[:self._nTF].reshape(self._shapeT)
            self._AZ = self.A[self._nTF:].reshape(self._shapeZ)
            self._halfBT = self._halfB[:self._nTF].reshape(self._shapeT)
        if self.scheme in ("auto", "central"):
            self.w = _CENTRAL
        else:
            wUp = 1.0 if self.lam >= 0 else 0.0
            if self.scheme == "upwind":
                self.w = wUp
            else:
                pe = abs(self.lam) * self._spacing / hF ** 2
                self.w = np.where(pe > 2.0, wUp, 0.5)
        self._SetGaps(gaps)

    @property
    def B(self):
        """Couette coefficient B = convCoef Lambda H per face."""
        return 2.0 * self._halfB

    def _SetGaps(self, gaps):
        b = self.bearing
        if not len(b.injectors):
            return
        key = tuple(np.asarray(gaps, dtype=float))
        if key != self._gapsKey:                               # source strengths only when the gaps change
            self._gapsKey = key
            gk = b.SourceStrengths(np.asarray(key))
            w = self.fg.gammaWeights.reshape(len(gk), -1)[:, self.fg.interior]
            self.gamma = gk @ w

    def _Faces(self, pInt):
        p = self._full
        p[self._slice] = pInt
        return p[self.fa], p[self.fb]

    def Residual(self, pInt):
        """R(P) on the interior nodes (as FilmOperator.Residual)."""
        if self.w is _CENTRAL and self._structured:
            r = self._CentralResidual(pInt)
        else:
            pa, pb = self._Faces(pInt)
            if self.w is _CENTRAL:                                 # A (pb^2 - pa^2) - B (pa + pb)/2, factored
                phi = (pa + pb) * (self.A * (pb - pa) - self._halfB)
            else:
                w = self.w
                phi = self.A * (pb * pb - pa * pa) - self.B * (w * pa + (1.0 - w) * pb)
            r = self._sum @ phi
        if self._injected:
            r += self.gamma * pInt * (self.ps - pInt)
        return r

    def _CentralResidual(self, pInt):
        """The central residual on (nZ, nTheta) views: theta faces (i, i+1) with a periodic ghost column,
        axial faces (j, j+1); each node gains the flux of the faces it starts and loses that of the
        faces it ends."""
        e = self._ext
        nT = self._shapeT[1]
        P = pInt.reshape(self._shapeT)
        e[1:-1, :nT] = P
        e[1:-1, nT] = P[:, 0]
        pbT = e[1:-1, 1:]
        phiT = (P + pbT) * (self._AT * (pbT - P) - self._halfBT)
        paZ, pbZ = e[:-1, :nT], e[1:, :nT]
        phiZ = (paZ + pbZ) * (self._AZ * (pbZ - paZ))
        r = phiZ[1:] - phiZ[:-1]
        r += phiT
        r[:, 1:] -= phiT[:, :-1]
        r[:, 0] -= phiT[:, -1]
        return r.reshape(-1)

    def JacobianData(self, pInt, diagonal=0.0):
        """Values of dR/dP + diag(diagonal) in the fixed CSC pattern (:meth:`Matrix`)."""
        pa, pb = self._Faces(pInt)
        w = self.w
        da = -2.0 * self.A * pa - self.B * w
        db = 2.0 * self.A * pb - self.B * (1.0 - w)
        vals = np.concatenate([da, db, -da, -db, self.gamma * (self.ps - 2.0 * pInt) + diagonal])
        return np.bincount(self._jpos, vals[self._jmask], self._nnz)

    def Matrix(self, data):
        """CSC matrix of Jacobian values from :meth:`JacobianData`."""
        return sp.csc_matrix((data, self._indices, self._indptr), shape=(self.n, self.n))

    def MatrixProduct(self, data, v):
        """M v for the matrix M of Jacobian values ``data`` (v: (n,) or (n, k)); one matrix object is kept
        and only its values are replaced (no new sparse matrix per product)."""
        if self._kept is None:
            self._kept = sp.csc_matrix((data.copy(), self._indices, self._indptr), shape=(self.n, self.n))
        else:
            self._kept.data[:] = data
        return self._kept @ v

    def JacobianProduct(self, pInt, v):
        """(dR/dP) v without assembling the matrix (v: (n,) or (n, k))."""
        pa, pb = self._Faces(pInt)
        w = self.w
        da = -2.0 * self.A * pa - self.B * w
        db = 2.0 * self.A * pb - self.B * (1.0 - w)
        vf = np.zeros((self._full.size,) + v.shape[1:])
        vf[self._slice] = v
        va, vb = vf[self.fa], vf[self.fb]
        if v.ndim == 2:
            da, db = da[:, None], db[:, None]
            src = (self.gamma * (self.ps - 2.0 * pInt))[:, None]
        else:
            src = self.gamma * (self.ps - 2.0 * pInt)
        return self._sum @ (da * va + db * vb) + src * v

    def PositionDerivatives(self, pInt):
        """dR/dx and dR/dy at fixed P, shape (n, 2) (as FilmOperator.PositionDerivatives)."""
        pa, pb = self._Faces(pInt)
        w = self.w
        d2 = pb * pb - pa * pa
        pf = w * pa + (1.0 - w) * pb
        # d(phi)/dx_j = -(dA/dH d2 - dB/dH P_f) n_j with dH/dx_j = -n_j (n = cos, sin)
        g = -3.0 * self._diffCoef * (self.hFace * self.hFace) * d2 + (self._convCoef * self.lam) * pf
        return np.column_stack([self._sum @ (g * self.cosF), self._sum @ (g * self.sinF)])
