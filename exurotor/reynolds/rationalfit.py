"""Rational (state-space) fit of frequency-dependent bearing coefficients for the time domain.

Each coefficient of Z(w) = K(w) + i w D(w) (2x2, row = force) is fitted as

    Z_ij(s) = k0_ij + sum_m k_m,ij * s / (s + a_m),     s = i w,  a_m > 0 (shared, stable poles)

i.e. a static spring k0 in parallel with Maxwell elements (spring k_m in series with a damper
k_m/a_m). Poles are found by nonlinear least squares on log(a_m) with the residues solved by
linear least squares at every step (variable projection); the fit is weighted per coefficient by
1/max_w |Z_ij|.

Realisation (extra coordinates w_m in R^2 per pole, the Maxwell-element internal points):

    w_m' = a_m (x - w_m),     F = -k0 x - sum_m k_m (x - w_m)

which is the state-space ``w' = A w + B x, F = C w + D x`` of :meth:`RationalFit.StateSpace`; as
second-order coordinates (for an ODE2 rotor model, unit mass) the same dynamics reads
``w_m'' + a_m w_m' - a_m x' = 0`` (see :meth:`RationalFit.SecondOrderBlocks`; each such coordinate
adds one eigenvalue at exactly 0, the integration constant).
"""

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from ..checks import CheckInteger
from ..errors import ConvergenceError, InputError

__all__ = ["RationalFit"]


def _Basis(w, poles):
    s = 1j * np.asarray(w, float)[:, None]
    return np.column_stack([np.ones(len(w), dtype=complex), s / (s + poles[None, :])])


def _SolveResidues(w, Z, poles, scale):
    """Real least-squares residues for fixed poles; returns coefficients (M+1, 2, 2) and weighted residual."""
    Phi = _Basis(w, poles)
    A = np.vstack([Phi.real, Phi.imag])
    coef = np.zeros((len(poles) + 1, 2, 2))
    res = []
    for i in range(2):
        for j in range(2):
            y = np.concatenate([Z[:, i, j].real, Z[:, i, j].imag]) / scale[i, j]
            c, *_ = np.linalg.lstsq(A, y, rcond=None)
            coef[:, i, j] = c * scale[i, j]
            res.append(A @ c - y)
    return coef, np.concatenate(res)


def _CheckSamples(frequencies, impedance, M):
    """(w (n,), Z (n, 2, 2)) as arrays, checked for a fit with M poles."""
    w = np.asarray(frequencies, float).reshape(-1)
    Z = np.asarray(impedance, complex)
    if Z.shape != (w.size, 2, 2):
        raise InputError(f"impedance: shape {Z.shape}, expected (len(frequencies)={w.size}, 2, 2)")
    if not np.all(np.isfinite(w)) or np.any(w < 0) or np.unique(w).size < M + 2:
        raise InputError(f"frequencies: need >= nPoles + 2 = {M + 2} distinct finite values >= 0 (rad/s)")
    if not np.all(np.isfinite(Z)):
        raise InputError("impedance: contains non-finite values")
    return w, Z


def _Scale(Z, significant):
    """Per-coefficient weights max_w |Z_ij| and the mask of coefficients counted in fitError.

    Numerically zero coefficients (below ``significant * max |Z|``) get the largest scale instead:
    dividing by their own tiny maximum would blow their round-off up into the fit.
    """
    scale = np.max(np.abs(Z), axis=0)
    big = scale.max()
    counted = scale >= significant * big
    return np.where(counted, scale, big), counted


@dataclass
class RationalFit:
    """Fitted rational model of Z(w) = K(w) + i w D(w).

    Attributes:
        poles: a_m > 0 (rad/s), shape (M,).
        k0: static stiffness (N/m), (2, 2).
        residues: k_m (N/m), (M, 2, 2).
        fitError: max over coefficients of max_w |Z_fit - Z| / max_w |Z_ij| (-).
        coefficientErrors: the same per coefficient, (2, 2).
        frequencies: the fitted frequencies (rad/s).
    """
    poles: np.ndarray
    k0: np.ndarray
    residues: np.ndarray
    fitError: float
    coefficientErrors: np.ndarray
    frequencies: np.ndarray

    @classmethod
    def Fit(cls, frequencies, impedance, nPoles=3, significant=1e-6):
        """Fit the rational model to tabulated Z(w).

        Args:
            frequencies: w (rad/s), >= 0, at least nPoles + 2 distinct values.
            impedance: Z (n, 2, 2) complex (N/m), e.g. DynamicCoefficientsResult.impedance.
            nPoles: number of shared poles M (1..8).
            significant: coefficients with max |Z_ij| below ``significant * max |Z|`` are not counted in
                fitError (they are numerically zero, e.g. cross terms of a symmetric bearing).

        Returns:
            :class:`RationalFit`.

        Example:
            >>> w = np.linspace(0, 1e4, 30); a = 2e3
            >>> Z = (1e6 + 5e5 * (1j * w) / (1j * w + a))[:, None, None] * np.eye(2)
            >>> f = RationalFit.Fit(w, Z, nPoles=1); round(float(f.poles[0]))
            2000
        """
        M = CheckInteger("nPoles", nPoles, low=1, high=8, where="RationalFit.Fit")
        w, Z = _CheckSamples(frequencies, impedance, M)
        scale, _ = _Scale(Z, significant)
        wpos = w[w > 0]
        lo, hi = wpos.min(), wpos.max()
        p0 = np.geomspace(lo * 0.5, hi * 2.0, M) if M > 1 else np.array([np.sqrt(lo * hi)])
        bounds = (np.full(M, np.log(lo * 1e-3)), np.full(M, np.log(hi * 1e3)))
        fun = lambda lp: _SolveResidues(w, Z, np.exp(lp), scale)[1]
        sol = least_squares(fun, np.log(p0), bounds=bounds, x_scale=1.0, xtol=1e-12, ftol=1e-12, max_nfev=400)
        if not np.all(np.isfinite(sol.x)):
            raise ConvergenceError("RationalFit: pole optimisation failed")
        return cls.FitWithPoles(w, Z, np.sort(np.exp(sol.x)), significant=significant)

    @classmethod
    def FitWithPoles(cls, frequencies, impedance, poles, significant=1e-6):
        """Fit the residues k0, k_m to tabulated Z(w) for fixed poles a_m (linear least squares).

        The same weighting (1/max_w |Z_ij| per coefficient) and fitError as :meth:`Fit`, which ends with
        this solve for its optimised poles; used alone it refits a table with poles shared from another
        one (e.g. one set of poles for all speeds of a coefficient table).

        Args:
            frequencies: w (rad/s), >= 0, at least len(poles) + 2 distinct values.
            impedance: Z (n, 2, 2) complex (N/m).
            poles: a_m (rad/s), finite and > 0, 1 to 8 of them; kept in the given order.
            significant: as in :meth:`Fit`.

        Returns:
            :class:`RationalFit` with these poles.

        Example:
            >>> w = np.linspace(0, 1e4, 30); a = 2e3
            >>> Z = (1e6 + 5e5 * (1j * w) / (1j * w + a))[:, None, None] * np.eye(2)
            >>> f = RationalFit.FitWithPoles(w, Z, [a]); round(float(f.residues[0, 0, 0]))
            500000
        """
        where = "RationalFit.FitWithPoles"
        try:
            a = np.array(poles, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise InputError(f"{where}: poles = {poles!r}: must be a sequence of numbers (rad/s)") from None
        CheckInteger("len(poles)", a.size, low=1, high=8, where=where)
        if not np.all(np.isfinite(a)) or np.any(a <= 0):
            raise InputError(f"{where}: poles = {poles!r}: must be finite values in (0, inf) (rad/s)")
        w, Z = _CheckSamples(frequencies, impedance, a.size)
        scale, counted = _Scale(Z, significant)
        coef, _ = _SolveResidues(w, Z, a, scale)
        fit = cls(poles=a, k0=coef[0], residues=coef[1:], fitError=0.0, coefficientErrors=np.zeros((2, 2)),
                  frequencies=w)
        err = np.max(np.abs(fit.Evaluate(w) - Z), axis=0) / scale
        fit.coefficientErrors = np.where(counted, err, 0.0)
        fit.fitError = float(np.max(fit.coefficientErrors))
        return fit

    def Evaluate(self, frequencies):
        """Z_fit(w) (n, 2, 2) complex (N/m)."""
        Phi = _Basis(np.atleast_1d(frequencies), self.poles)
        return np.einsum("nm,mij->nij", Phi, np.concatenate([self.k0[None], self.residues]))

    def StiffnessDamping(self, frequencies):
        """(K(w), D(w)) of the fit; D at w = 0 is the limit sum k_m / a_m."""
        w = np.atleast_1d(np.asarray(frequencies, float))
        Z = self.Evaluate(w)
        D = np.empty(Z.shape)
        nz = w > 0
        D[nz] = Z[nz].imag / w[nz, None, None]
        D[~nz] = np.sum(self.residues / self.poles[:, None, None], axis=0)
        return Z.real, D

    @property
    def nStates(self):
        """Number of internal coordinates (2 per pole)."""
        return 2 * len(self.poles)

    def StateSpace(self):
        """First-order realisation w' = A w + B x, F = C w + D x (x = journal displacement, F = film force).

        States are w = [w_1 (x, y), w_2 (x, y), ...]; F/x = -Z(s).

        Returns:
            dict with 'A' (2M, 2M), 'B' (2M, 2), 'C' (2, 2M), 'D' (2, 2).
        """
        M = len(self.poles)
        A = np.kron(np.diag(-self.poles), np.eye(2))
        B = np.vstack([a * np.eye(2) for a in self.poles])
        C = np.hstack(list(self.residues)) if M else np.zeros((2, 0))
        D = -(self.k0 + self.residues.sum(axis=0))
        return {"A": A, "B": B, "C": C, "D": D}

    def SecondOrderBlocks(self):
        """Blocks to append the fit to an ODE2 model M q'' + D q' + K q = f with q = [x_bearing, w].

        Rotor (bearing) rows: add ``Kxx`` to the stiffness block of the bearing node's (x, y) and
        ``Kxw`` as coupling to w. New rows (one per internal coordinate): ``Mww w'' + Dww w' + Dwx x' = 0``.

        Returns:
            dict 'Kxx' (2, 2) = k0 + sum k_m, 'Kxw' (2, 2M) = -[k_1 ... k_M], 'Mww' = I (2M),
            'Dww' (2M, 2M) = diag(a_m), 'Dwx' (2M, 2) = -[a_m I].
        """
        ss = self.StateSpace()
        return {"Kxx": -ss["D"], "Kxw": -ss["C"], "Mww": np.eye(self.nStates), "Dww": -ss["A"], "Dwx": -ss["B"]}
