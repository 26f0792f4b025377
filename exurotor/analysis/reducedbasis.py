"""Reduced-basis damped eigen-solver of the Campbell diagram, with per-mode error control.

Used by :func:`exurotor.analysis.campbell.Campbell` (``method="reduced"``); the dense reference
is :func:`exurotor.analysis.statespace.DampedEigenvalues` at every speed. The undamped modes of
the basis come from one dense symmetric eigen-solve up to :data:`DENSE_BASIS_MAX_DOF`
coordinates and from sparse shift-invert Lanczos above (:mod:`exurotor.analysis.sparseeigen`);
all other work is sparse products and one sparse LU, so the cost grows like the model.

At every speed the matrices are projected onto a Galerkin basis ``V`` of the lowest undamped
modes of the non-rotating system and a small dense eigen-problem is solved. Every mode is checked against the
full matrices: with the right and left Ritz vectors ``phi = V y``, ``psi = V u`` and their
residuals ``rR = Q(lambda) phi``, ``rL = Q(lambda)^H psi`` (``Q(s) = s^2 M + s D + K``), the
Galerkin eigenvalue error is second order,
``dLambda ~ rL^H F rR / (psi^H Q'(lambda) phi)``, with ``F = (K + sigma M)^-1`` standing in for
``Q^-1`` on the modes left out (the lowest left-out undamped mode is kept at least 1.25 times
above the highest requested frequency, and the estimate is scaled by the resulting bound
``(wc^2 + sigma)/(wc^2 - |lambda|^2)``). The basis starts as the lowest ``nModes + 4``
undamped modes plus residual vectors, the static response ``F [C V, speedMax G V]`` to the
damping and gyroscopic loads of those modes. Where the estimate exceeds ``tolerance``
the basis is enriched with the correction vectors ``F rR`` (and ``F^H rL``) and the speed is
solved again; after ``maxEnrichments`` rounds the speed falls back to the full-model solver
(dense state space for small models, sparse Arnoldi above, ``sparseeigen.FullDampedModes``). So
the fast path is never silently inaccurate.

The residuals are affine in the matrices: ``rL^H F rR`` is a quadratic form in the small
coefficient vectors of each mode with the Gram matrix ``H = [A_i^T V]^T F [A_j V]`` (A = K, C,
G, M). Where the matrices do not change with speed, ``H`` is computed once per basis (4N sparse
solves, extended when correction vectors are appended) and a speed costs O(N^2) per mode
instead of O(n N) products and a sparse solve (:class:`_ResidualGram`); a rigorous bound of
the round-off of that cancelling quadratic form is added to the estimate, and a mode that fails
the tolerance only through that bound is checked with explicit residuals. Models whose bearing
matrices vary with speed form the residuals explicitly at every speed.
"""

import math

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps

from ..errors import NumericalError
from .sparseeigen import FullDampedModes, UndampedModes
from .sparselinalg import FactorSparse
from .statespace import DenseArray, SelectOscillatory, ZeroLevel

__all__ = ["DENSE_BASIS_MAX_DOF"]


class NotReducible(Exception):
    """The reduced method does not apply (mass matrix not positive definite); use dense."""


#: up to this many coordinates the undamped modes come from one dense symmetric eigen-solve (all
#: modes at once); above it from sparse shift-invert Lanczos (crossover measured by
#: benchmarks/bench_scaling.py: about 250-300 coordinates on the project's machine)
DENSE_BASIS_MAX_DOF = 256


def _RealTimesComplex(A, Z):
    """A @ Z for a real (n x N) A and a complex (N x m) Z: one pass over A, no complex copy of it."""
    m = Z.shape[1]
    P = A @ np.hstack([Z.real, Z.imag])
    return P[:, :m] + 1j * P[:, m:]


def _Symmetry(A):
    """1 if the matrix is symmetric, -1 if skew-symmetric, else 0 (exact comparison)."""
    if sps.issparse(A):
        if abs(A - A.T).max() == 0:
            return 1
        return -1 if abs(A + A.T).max() == 0 else 0
    A = np.asarray(A)
    if np.array_equal(A, A.T):
        return 1
    return -1 if np.array_equal(A, -A.T) else 0


def _Residuals(terms):
    """Sums of A V Y_right and A^T V Y_left over terms (projection of ``_Project``, Yr, Yl).

    A (skew-)symmetric A is read once for both sums; a zero A is skipped.
    """
    rR = rL = 0.0
    for (_, AV, AtV, symmetry, isZero), YR, YL in terms:
        if isZero:
            continue
        if symmetry:
            P = _RealTimesComplex(AV, np.hstack([YR, symmetry * YL]))
            m = YR.shape[1]
            rR, rL = rR + P[:, :m], rL + P[:, m:]
        else:
            rR, rL = rR + _RealTimesComplex(AV, YR), rL + _RealTimesComplex(AtV, YL)
    return rR, rL


class _ResidualGram:
    """Small Gram matrices giving ``rL^H F rR`` of every reduced mode without forming residuals.

    With the basis ``V`` and the constant matrices ``A_j`` (K, C, G, M; zero ones left out), the
    residuals of a reduced mode are ``rR = sum_j A_j V yR_j`` and ``rL = sum_i A_i^T V yL_i``
    (the coefficients carry lambda, the speed and conj(lambda), see ``_SolveWithBasis``), so
    ``rL^H F rR = sum_ij yL_i^H H_ij yR_j`` with the N x N blocks ``H_ij = (A_i^T V)^T F (A_j V)``,
    computed once per basis (4N sparse solves) and extended when the basis grows by appended
    vectors, so a speed costs O(N^2 m) instead of O(n N m). ``A V`` and ``A^T V`` are the
    projections' own arrays (not copied); ``F A_j V`` is kept for the extensions.

    Round-off: the quadratic form cancels where the residual is small, so a rigorous bound of its
    floating-point error is carried along (standard inner-product analysis, unit round-off u):
    ``|d(yL^H H yR)| <= g_n (|yL|^T c_L)(c_R^T |yR|) + g_(16N+8) |yL|^T |H| |yR|`` with
    ``g_k = k u / (1 - k u)``, ``c_L`` and ``c_R`` the column norms of ``A_i^T V`` and
    ``F A_j V`` (Cauchy-Schwarz bounds the entry-wise error of ``H``; the second term's count is
    doubled for complex arithmetic and the rounding of the coefficients). Errors of the sparse LU
    solve itself enter as in the explicit evaluation.
    """

    def __init__(self, solve):
        self.solve = solve
        self.stamp = None
        self.N = 0

    def Update(self, stamp, blocks):
        """Bring H up to the basis of blocks = [(A V, A^T V)] of the non-zero matrices.

        stamp: changes when the basis is rebuilt; with the same stamp a larger basis has only
        appended vectors (its leading columns are the old basis).
        """
        N, nb = blocks[0][0].shape[1], len(blocks)
        old = self.N if (stamp == self.stamp and nb == self.H.shape[0] and self.N <= N) else 0
        self.blocks, self.stamp = blocks, stamp
        if old == N:
            return
        X = self.solve(np.hstack([AV[:, old:] for AV, _ in blocks]))
        k = N - old
        new = [X[:, j * k:(j + 1) * k] for j in range(nb)]
        H = np.zeros((nb, nb, N, N))
        for i, (_, AtV) in enumerate(blocks):
            for j in range(nb):
                H[i, j, :, old:] = AtV.T @ new[j]
                if old:
                    H[i, j, :old, :old] = self.H[i, j]
                    H[i, j, old:, :old] = AtV[:, old:].T @ self.FAV[j]
        self.FAV = [np.hstack([self.FAV[j], new[j]]) for j in range(nb)] if old else new
        self.H, self.N = H, N
        # one (nb N x nb N) matrix, row i N + a, for BLAS products in Form
        self.Hm = H.transpose(0, 2, 1, 3).reshape(nb * N, nb * N)
        self.Habs = np.abs(self.Hm)
        self.cL = np.array([np.linalg.norm(AtV, axis=0) for _, AtV in blocks])
        self.cR = np.array([np.linalg.norm(F, axis=0) for F in self.FAV])

    def Form(self, yL, yR):
        """(sum_ij yL_i^H H_ij yR_j per mode, its round-off bound); yL, yR: (nb, N, m)."""
        k = self.Hm.shape[0]
        yL, yR = yL.reshape(k, -1), yR.reshape(k, -1)
        a = np.einsum("ij,ij->j", yL.conj(), _RealTimesComplex(self.Hm, yR))
        u = np.finfo(float).eps / 2
        n = self.blocks[0][0].shape[0]
        g = lambda j: j * u / (1.0 - j * u)   # noqa: E731
        aL, aR = np.abs(yL), np.abs(yR)
        bound = (g(n) * (self.cL.ravel() @ aL) * (self.cR.ravel() @ aR)
                 + g(4 * k + 8) * np.einsum("ij,ij->j", aL, self.Habs @ aR))
        return a, bound

    def Residuals(self, yL, yR):
        """Explicit rR = sum_j A_j V yR_j and rL = sum_i A_i^T V yL_i (n x m each)."""
        rR = sum(_RealTimesComplex(AV, y) for (AV, _), y in zip(self.blocks, yR))
        rL = sum(_RealTimesComplex(AtV, y) for (_, AtV), y in zip(self.blocks, yL))
        return rR, rL


class _UndampedModeSource:
    """Lowest undamped modes of the non-rotating system, computed as far as they are needed.

    Dense (all modes, ``scipy.linalg.eigh``) up to :data:`DENSE_BASIS_MAX_DOF` coordinates, else
    sparse Lanczos (:func:`exurotor.analysis.sparseeigen.UndampedModes`), asked again for more
    modes when the basis has to grow.
    """

    def __init__(self, M, K, n):
        self.M, self.K, self.n = M, K, n
        self.isDense = n <= DENSE_BASIS_MAX_DOF
        self.w2 = np.zeros(0)
        self.phi = np.zeros((n, 0))
        if self.isDense:
            Md = DenseArray(M)
            Ks = DenseArray(K)
            Ks = 0.5 * (Ks + Ks.T)
            try:
                self.w2, self.phi = sla.eigh(Ks, Md, check_finite=False)
            except np.linalg.LinAlgError:
                raise NotReducible("M is not positive definite") from None
        elif np.any(np.asarray(M.diagonal()) <= 0.0):
            raise NotReducible("M has coordinates without mass (M is not positive definite)")

    def Need(self, k):
        """Squared frequencies of at least the lowest min(k, n) modes (rad^2/s^2)."""
        k = min(k, self.n)
        if len(self.w2) < k:
            # ARPACK needs k < n: ask for a few more than needed now, the basis tends to grow
            kk = min(self.n - 1, max(k + 4, int(1.25 * k)))
            try:
                self.w2, self.phi = UndampedModes(self.M, self.K, kk, "Campbell (undamped basis)")
            except NumericalError as e:
                raise NotReducible(str(e)) from None
        return self.w2


class ReducedSolver:
    """Modal (Galerkin) reduction with per-mode a-posteriori error control (see module docstring)."""

    def __init__(self, system, speeds, nModes, tolerance, basisSize, maxEnrichments, mats):
        self.system = system
        self.n = system.ndof
        self.nModes = nModes
        self.tolerance = tolerance
        self.maxEnrichments = maxEnrichments
        self.residualRank = 1e-4
        self.separation = 1.25   # lowest left-out mode at least this factor above the highest kept
        self.maxResidual = nModes // 2 + 2
        self.stats = {"basisSize": 0, "enrichments": 0, "fullFallbacks": 0,
                      "maxErrorEstimate": 0.0, "basisRebuilds": 0, "explicitResiduals": 0}
        self._mats = {}        # the matrices seen at the previous speed (reuse test)
        self._proj = {}        # their projections on the current basis
        self._symmetry = {}    # 1 / -1 / 0 per matrix (see _Symmetry)
        self._fact = None
        self._kVersion = 0     # counts changes of K (the flexibility F is refactored)
        self._varying = False  # a matrix changed between speeds: residuals formed explicitly
        self._gram = None
        self.zero = ZeroLevel(mats)
        nb = basisSize if basisSize is not None else nModes + 4
        self.nb = min(self.n, nb)
        self.modes = _UndampedModeSource(mats.M, mats.K, self.n)
        self.modes.Need(self.nb + 1)
        self.V = self.modes.phi[:, :self.nb].copy()
        self.Vcorr = np.zeros((self.n, 0))
        self.maxSpeed = float(np.max(np.abs(speeds)))
        self._mats0 = mats
        self.nResidual = self._AddResidualVectors(mats)

    def _AddResidualVectors(self, mats):
        """Static correction of the velocity-proportional loads: span of F [C V, maxSpeed G V].

        The gyroscopic and damping forces of the kept modes excite the left-out modes mostly
        quasi-statically; the static flexibility F = (K + sigma M)^-1 applied to those loads is
        the classic residual-vector enrichment. Only directions outside the basis that carry a
        significant part of that response are kept (rank-revealing SVD in the M inner product).
        """
        M = mats.M
        D = np.hstack([np.asarray(mats.C @ self.V), self.maxSpeed * np.asarray(mats.G @ self.V)])
        if not np.any(D):
            return 0
        sigma = 0.1 * self._TopFrequency2() if self._TopFrequency2() > 0 else 1.0
        Ks = 0.5 * (mats.K + mats.K.T) + sigma * M
        if sps.issparse(Ks) and self.n > 400:
            R = FactorSparse(Ks, "Campbell (residual vectors)").Solve(D)
        else:
            R = sla.solve(DenseArray(Ks), D, assume_a="sym", check_finite=False)
        V = self.V
        for _ in range(2):
            R = R - V @ (V.T @ np.asarray(M @ R))
        # M-orthonormal basis of the complement part, ordered by significance
        Mr = R.T @ np.asarray(M @ R)
        Mr = 0.5 * (Mr + Mr.T)
        s2, Q = sla.eigh(Mr)
        s2, Q = s2[::-1], Q[:, ::-1]
        keep = s2 > (self.residualRank ** 2) * max(s2[0], 1e-300)
        keep &= np.arange(len(s2)) < self.maxResidual
        if not np.any(keep):
            return 0
        W = R @ (Q[:, keep] / np.sqrt(s2[keep]))
        self.Vcorr = np.zeros((self.n, 0))
        return self._AddCorrections(W, M)

    # --- basis ------------------------------------------------------------------------------
    def _Basis(self):
        """[V, Vcorr], assembled once per change of either (n x N copies are not free)."""
        key = getattr(self, "_basisKey", (None, None))
        if key[0] is not self.V or key[1] is not self.Vcorr:
            self._basisKey = (self.V, self.Vcorr)
            self._basisArray = np.hstack([self.V, self.Vcorr]) if self.Vcorr.shape[1] else self.V
        return self._basisArray

    def _TopFrequency2(self):
        return self.modes.w2[self.nb - 1]

    def _FirstLeftOut2(self):
        """Squared frequency of the lowest undamped mode not in the basis (inf if none)."""
        w2 = self.modes.Need(self.nb + 1) if self.nb < self.n else ()
        return w2[self.nb] if len(w2) > self.nb else np.inf

    def _GrowModal(self, wantedW2):
        """Take more undamped modes until the basis reaches wantedW2 (or all modes)."""
        nb = self.nb
        while nb < self.n and self.modes.Need(nb)[nb - 1] < wantedW2:
            nb = min(self.n, nb + max(4, nb // 4))
        if nb != self.nb:
            self.nb = nb
            self.modes.Need(nb + 1)
            self.V = self.modes.phi[:, :nb].copy()
            self.Vcorr = np.zeros((self.n, 0))
            self._proj = {}
            self._fact = None
            self.nResidual = self._AddResidualVectors(self._mats0)
            self.stats["basisRebuilds"] += 1

    def _AddCorrections(self, vecs, M):
        """M-orthonormalise new vectors against the basis and append them."""
        B = self._Basis()
        new = []
        for v in vecs.T:
            for _ in range(2):
                v = v - B @ (B.T @ (M @ v))
                for u in new:
                    v = v - u * (u @ (M @ v))
            nrm = math.sqrt(max(float(v @ (M @ v)), 0.0))
            if nrm > 1e-10:
                new.append(v / nrm)
        if new:
            self.Vcorr = np.hstack([self.Vcorr, np.array(new).T])
            self._proj = {}
        return len(new)

    # --- one speed --------------------------------------------------------------------------
    @staticmethod
    def _Same(old, A):
        """True if matrix A equals old (exact comparison)."""
        if sps.issparse(A) != sps.issparse(old) or A.shape != old.shape:
            return False
        if sps.issparse(A):
            if A.format != old.format or A.format not in ("csr", "csc"):
                return A.nnz == old.nnz and (A != old).nnz == 0
            return (np.array_equal(A.indptr, old.indptr) and np.array_equal(A.indices, old.indices)
                    and np.array_equal(A.data, old.data))
        return np.array_equal(A, old)

    def Solve(self, speed, mats):
        M, K, C, G = mats.M, mats.K, mats.C, mats.G
        for attempt in range(self.maxEnrichments + 2):
            out = self._SolveWithBasis(speed, M, K, C, G)
            if out is None:               # basis needed to grow; solve again
                continue
            lam, Phi, est, corr = out
            emax = float(np.max(est)) if len(est) else 0.0
            if emax <= self.tolerance:
                self.stats["maxErrorEstimate"] = max(self.stats["maxErrorEstimate"], emax)
                return lam, Phi
            if attempt >= self.maxEnrichments:
                break
            added = self._AddCorrections(corr, M)
            self.stats["enrichments"] += 1
            if added == 0:
                break
        self.stats["fullFallbacks"] += 1
        lam, Phi = FullDampedModes(mats, speed, self.nModes, self.zero, "Campbell")
        idx = SelectOscillatory(lam, self.zero)[:self.nModes]
        return lam[idx], Phi[:, idx]

    def _Record(self, key, A):
        """Keep matrix A under key; True if it is new or differs from the previous speed's."""
        old = self._mats.get(key)
        if old is not None and self._Same(old, A):
            return False
        if old is not None:
            self._varying = True
            self._gram = None
            if key == "K":
                self._kVersion += 1
        self._mats[key] = A.copy()
        self._symmetry.pop(key, None)
        return True

    def Estimates(self, speed, mats):
        """Reduced eigenvalues at one speed and their error estimates, with the basis as it is.

        No enrichment and no fall-back (the basis may still grow to reach above the modes, see
        the module docstring): what :meth:`Solve` checks against the tolerance.

        Returns:
            (lam, est): the lowest oscillatory reduced eigenvalues (1/s) and the estimated
            relative error of each.
        """
        while True:
            out = self._SolveWithBasis(speed, mats.M, mats.K, mats.C, mats.G)
            if out is not None:
                return out[0], out[2]

    def _Project(self, key, A, B):
        """(B^T A B, A B, A^T B, symmetry, A == 0), reused when A did not change since the previous speed.

        symmetry is 1 if A is symmetric (A^T B is A B), -1 if skew (A^T B = -A B), 0 otherwise:
        the residuals then read A B once per speed instead of twice.
        """
        if not self._Record(key, A) and key in self._proj:
            return self._proj[key]
        AB = np.asarray(A @ B)
        symmetry = self._symmetry.get(key)
        if symmetry is None:
            symmetry = self._symmetry[key] = _Symmetry(A)
        ATB = AB if symmetry == 1 else -AB if symmetry == -1 else np.asarray(A.T @ B)
        isZero = (A.count_nonzero() == 0) if sps.issparse(A) else not np.any(A)
        out = (B.T @ AB, AB, ATB, symmetry, isZero)
        self._proj[key] = out
        return out

    def _Factor(self, K, M, sigma):
        """LU of K + sigma M (the flexibility standing in for the left-out modes), reused."""
        if self._fact is not None and self._fact[1:] == (sigma, self._kVersion):
            return self._fact[0]
        Ks = K + sigma * M
        f = FactorSparse(Ks if sps.issparse(Ks) and self.n > 400 else DenseArray(Ks),
                         "Campbell (error estimate)")
        solve = (f.Solve, f.SolveTransposed)
        self._fact = (solve, sigma, self._kVersion)
        self._gram = None
        return solve

    def _GramFor(self, solve, terms, V):
        """The residual Gram matrices for this basis, or None while the matrices vary with speed.

        Built at the first speed, they pay off over the speeds that follow; a model whose
        matrices change between speeds forms the residuals explicitly instead (the Gram
        matrices would have to be rebuilt at every speed).
        """
        if self._varying:
            return None
        if self._gram is None:
            self._gram = _ResidualGram(solve)
        self._gram.Update(self.stats["basisRebuilds"], [(t[0][1], t[0][2]) for t in terms if not t[0][4]])
        return self._gram

    def _SolveWithBasis(self, speed, M, K, C, G):
        V = self._Basis()
        N = V.shape[1]
        pM = self._Project("M", M, V)
        pK = self._Project("K", K, V)
        pC = self._Project("C", C, V)
        pG = self._Project("G", G, V)
        Mr, Kr, Cr, Gr = pM[0], pK[0], pC[0], pG[0]
        Dr = Cr + speed * Gr
        try:
            cf = sla.cho_factor(Mr, check_finite=False)
        except np.linalg.LinAlgError:
            raise NotReducible("projected mass matrix is not positive definite") from None
        A = np.zeros((2 * N, 2 * N))
        A[:N, N:] = np.eye(N)
        A[N:, :] = -sla.cho_solve(cf, np.hstack([Kr, Dr]), check_finite=False)
        lam, Z = sla.eig(A, check_finite=False, overwrite_a=True)
        if not np.all(np.isfinite(lam)):
            raise NumericalError(f"Campbell: reduced eigen-problem at speed {speed:g} rad/s "
                                 f"returned non-finite eigenvalues")
        idx = SelectOscillatory(lam, self.zero)[:self.nModes]
        lam = lam[idx]
        m = len(idx)
        # the basis must reach well above the highest requested mode (the left-out modes are
        # then represented by the static flexibility F in the error estimate)
        if m:
            wanted = self.separation ** 2 * float(np.max(np.abs(lam))) ** 2
            if self.nb < self.n and self._FirstLeftOut2() < wanted:
                self._GrowModal(wanted)
                return None
        Y = Z[:N, idx]
        # left eigenvectors of A are the rows of Z^-1; their lower half times Mr^-1 is the
        # left vector of the reduced quadratic problem
        E = np.zeros((2 * N, m), dtype=complex)
        E[idx, np.arange(m)] = 1.0
        L2 = sla.lu_solve(sla.lu_factor(Z, check_finite=False), E, trans=1,
                          check_finite=False)[N:].T            # rows l2 of Z^-1 (m, N)
        U = sla.cho_solve(cf, L2.T, check_finite=False).conj()  # columns u with u^H = l2 Mr^-1
        Phi = _RealTimesComplex(V, Y)
        lam2 = lam ** 2
        Yl, Ul = Y * lam, U * lam.conj()
        # rR = Q(lambda) phi and rL = Q(lambda)^H psi with psi = V u:
        # K^T V u + conj(lambda) D^T V u + conj(lambda)^2 M^T V u
        terms = ((pK, Y, U), (pC, Yl, Ul), (pG, speed * Yl, speed * Ul),
                 (pM, Y * lam2, U * lam2.conj()))
        den = np.einsum("ij,ij->j", U.conj(), (2.0 * Mr) @ Y * lam + Dr @ Y)
        sigma = 0.1 * self._TopFrequency2() if self._TopFrequency2() > 0 else 1.0
        solve, solveT = self._Factor(K, M, sigma)
        scale = np.abs(den) * np.maximum(np.abs(lam), 1e-300)
        # F = (K + sigma M)^-1 underestimates Q(lambda)^-1 on a left-out mode of frequency wc by
        # (wc^2 + sigma) / (wc^2 - |lambda|^2); bound that factor with the lowest left-out mode
        wc2 = self._FirstLeftOut2()
        if np.isfinite(wc2):
            scale = scale * np.maximum(wc2 - np.abs(lam) ** 2, 1e-300 * wc2) / (wc2 + sigma)
        gram = self._GramFor(solve, terms, V)
        if gram is not None:
            live = [t for t in terms if not t[0][4]]
            yR = np.array([t[1] for t in live])
            yL = np.array([t[2] for t in live])
            a, bound = gram.Form(yL, yR)
            with np.errstate(invalid="ignore", divide="ignore"):
                est = (np.abs(a) + bound) / scale
                # the round-off bound alone decides: form those residuals explicitly
                doubt = (est > self.tolerance) & (np.abs(a) / scale <= self.tolerance)
            need = (est > self.tolerance) | ~np.isfinite(est)
            if np.any(need):
                rR, rL = gram.Residuals(yL[:, :, need], yR[:, :, need])
                zR = solve(rR)
            else:
                rR = rL = zR = np.zeros((self.n, 0), dtype=complex)
            if np.any(doubt):
                self.stats["explicitResiduals"] += int(np.sum(doubt))
                d = doubt[need]
                with np.errstate(invalid="ignore", divide="ignore"):
                    est[doubt] = np.abs(np.einsum("ij,ij->j", rL[:, d].conj(), zR[:, d])) / scale[doubt]
        else:
            rR, rL = _Residuals(terms)
            zR = solve(rR)
            with np.errstate(invalid="ignore", divide="ignore"):
                est = np.abs(np.einsum("ij,ij->j", rL.conj(), zR)) / scale
            need = np.ones(m, dtype=bool)
        est = np.where(np.isfinite(est), est, np.inf)
        bad = est > self.tolerance
        # correction vectors (right and left) of the modes that failed the check; the left ones
        # (K + sigma M)^-H rL only for those modes (one solve fewer per speed on the fast path)
        sel = bad[need]
        corrL = solveT(rL[:, sel]) if np.any(sel) else rL[:, :0]
        corr = np.hstack([zR.real[:, sel], zR.imag[:, sel], corrL.real, corrL.imag])
        self.stats["basisSize"] = max(self.stats["basisSize"], N)
        return lam, Phi, est, corr
