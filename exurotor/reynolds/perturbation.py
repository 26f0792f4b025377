"""First-order (Lund) perturbation of the discrete Reynolds equation: K(w) + i w D(w) and B(w).

For small harmonic journal motion dX_j e^{i w t} (j = X, Y) and actuator input du_m e^{i w t}:

    [dR/dP - i sigma diag(A H0)] P_j = -dR/dx_j + i sigma A P0 H_j,   H_X = -cos, H_Y = -sin
    [dR/dP - i sigma diag(A H0)] P_u = -dGamma/du P0 (P_s - P0)

with sigma = 12 mu w R^2 / (p_a C^2), A the control-volume areas and dR/dP the static Newton
Jacobian (so the w = 0 result is the exact derivative of the discrete film force). Then

    Z_ij = K_ij + i w D_ij = (p_a R^2 / C) sum A P_j n_i,   n = (cos, sin)     (row i = force)
    B_im = -p_a R^2 sum A P_u n_i                                                (N per unit input)

so that the film force is dF = -Z dx + B du (docs/conventions.md: F = -K x - D x').
"""

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..checks import CheckChoice
from ..errors import InputError, NumericalError
from .static import StaticSolution, IntegrateCoefficients, SUPERLU_ORDERING

__all__ = ["DynamicCoefficients", "DynamicCoefficientsResult", "ActiveForceCoefficients"]


@dataclass
class DynamicCoefficientsResult:
    """Frequency-dependent film coefficients.

    Attributes:
        frequencies: excitation frequencies w (rad/s), shape (n,).
        impedance: Z = K + i w D, shape (n, 2, 2) complex (N/m); row = force, column = displacement.
        stiffness: K = Re Z (N/m), shape (n, 2, 2).
        damping: D = Im Z / w (N s/m), shape (n, 2, 2); at w = 0 the exact limit dIm Z/dw.
        activeForce: B(w) (N per unit input), shape (n, 2, nInputs) complex (empty without inputs).
        speed: spin Omega (rad/s); bearingNumber: Lambda; position: (X_J, Y_J) (m).
    """
    frequencies: np.ndarray
    impedance: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    activeForce: np.ndarray
    speed: float
    bearingNumber: float
    position: tuple

    def Normalised(self, bearing):
        """(K_bar, D_bar) = (K C/(p_a L D), D C Omega/(p_a L D)); D_bar uses Omega = speed (must be != 0)."""
        s = bearing.clearance / bearing.forceScale
        if self.speed == 0:
            raise InputError("Normalised: D_bar = D C Omega/(p_a L D) needs a spin speed != 0")
        return self.stiffness * s, self.damping * s * self.speed


def _Factor(J, sigmaD, method):
    """Factor J - i sigma D (D diagonal): complex SuperLU or the real 2x2 block form."""
    if sigmaD is None:
        lu = spla.splu(J, permc_spec=SUPERLU_ORDERING)
        return lambda b: lu.solve(np.ascontiguousarray(b.real)) + 1j * lu.solve(np.ascontiguousarray(b.imag)) \
            if np.iscomplexobj(b) else lu.solve(b)
    if method == "complex":
        lu = spla.splu((J - 1j * sp.diags(sigmaD)).tocsc(), permc_spec=SUPERLU_ORDERING)
        return lambda b: lu.solve(np.asarray(b, dtype=complex))
    n = J.shape[0]
    Dg = sp.diags(sigmaD)
    big = sp.bmat([[J, Dg], [-Dg, J]], format="csc")
    lu = spla.splu(big, permc_spec=SUPERLU_ORDERING)

    def Solve(b):
        b = np.asarray(b, dtype=complex)
        x = lu.solve(np.concatenate([b.real, b.imag]))
        return x[:n] + 1j * x[n:]
    return Solve


def _Check(solution, frequencies):
    if not isinstance(solution, StaticSolution):
        raise InputError(f"solution = {solution!r}: must be a StaticSolution (from SolveStatic)")
    w = np.atleast_1d(np.asarray(frequencies, dtype=float))
    if w.ndim != 1 or w.size == 0 or not np.all(np.isfinite(w)) or np.any(w < 0):
        raise InputError(f"frequencies = {frequencies!r}: must be a non-empty list of finite values >= 0 (rad/s)")
    return w


def DynamicCoefficients(solution, frequencies, includeInputs=True, method="auto"):
    """K(w), D(w) (and B(w)) at a static operating point, at any list of excitation frequencies.

    The excitation frequency w is independent of the spin speed (which is fixed in ``solution``);
    the w = 0 stiffness equals -dF/dX of the nonlinear solver.

    Args:
        solution: :class:`StaticSolution` (from :func:`SolveStatic`).
        frequencies: excitation frequencies w >= 0 (rad/s).
        includeInputs: also compute the active-force coefficients B(w).
        method: 'auto', 'complex' (complex SuperLU) or 'block' (real 2x2 block form; steadier timing on
            large grids). 'auto' uses 'complex' below 4000 unknowns.

    Returns:
        :class:`DynamicCoefficientsResult`.

    Example:
        >>> from exurotor.reynolds import geometry, grid, static
        >>> b = geometry.GasBearing(radius=0.02, length=0.04, clearance=25e-6)
        >>> s = static.SolveStatic(b, bearingNumber=1.0, grid=grid.Grid(36, 13))
        >>> r = DynamicCoefficients(s, [0.0, 100.0])
        >>> bool(r.damping[0, 0, 0] > 0)
        True
    """
    w = _Check(solution, frequencies)
    CheckChoice("method", method, ("auto", "complex", "block"), "DynamicCoefficients")
    b = solution.bearing
    op = solution.operator
    fg = op.fg
    inter = fg.interior
    if method == "auto":
        method = "complex" if fg.grid.nUnknowns < 4000 else "block"
    p0 = solution.pressure.ravel()
    p0i = p0[inter]
    area = fg.areaFlat[inter]
    h0 = op.hNode[inter]
    hj = np.column_stack([-fg.nodeCos[inter], -fg.nodeSin[inter]])
    rhsX = -op.PositionDerivatives(p0i)
    nIn = b.nInputs if includeInputs else 0
    if nIn:
        dG = b.SourceStrengthDerivatives(solution.gaps) * b.gapPerInput      # dGamma_k/du per unit weight
        wts = fg.gammaWeights.reshape(len(b.injectors), -1)[:, inter]
        gu = (wts * dG[:, None]).T @ b.inputMap                            # (n, nInputs)
        rhsU = -gu * (p0i * (op.ps - p0i))[:, None]
    else:
        rhsU = np.zeros((len(p0i), 0))
    rhs0 = np.column_stack([rhsX, rhsU])
    sigma1 = b.SqueezeNumber(1.0)                                          # d sigma / d w
    pa, R = b.gas.ambientPressure, b.radius
    a = area
    nc, ns = fg.nodeCos[inter] * a, fg.nodeSin[inter] * a
    Z = np.zeros((w.size, 2, 2), dtype=complex)
    B = np.zeros((w.size, 2, nIn), dtype=complex)
    D = np.zeros((w.size, 2, 2))
    J = solution.jacobian
    solve0 = None
    for k, om in enumerate(w):
        sig = sigma1 * om
        if om == 0.0:
            if solve0 is None:
                solve0 = _Factor(J, None, method)
            x = solve0(rhs0)
            # exact zero-frequency damping: d/dw of the solution
            dx = solve0(sigma1 * (area * h0)[:, None] * x[:, :2] + sigma1 * (area * p0i)[:, None] * hj)
            D[k] = IntegrateCoefficients(b, fg, dx)
        else:
            solve = _Factor(J, sig * area * h0, method)
            rhs = rhs0.astype(complex)
            rhs[:, :2] += 1j * sig * (area * p0i)[:, None] * hj
            x = solve(rhs)
        Z[k] = IntegrateCoefficients(b, fg, x[:, :2])
        if om > 0:
            D[k] = Z[k].imag / om
        if nIn:
            B[k] = -pa * R ** 2 * np.stack([nc @ x[:, 2:], ns @ x[:, 2:]])
    if not np.all(np.isfinite(Z)):
        raise NumericalError("DynamicCoefficients: non-finite coefficients (singular perturbation matrix)")
    return DynamicCoefficientsResult(frequencies=w, impedance=Z, stiffness=Z.real.copy(), damping=D,
                                     activeForce=B, speed=solution.speed, bearingNumber=solution.bearingNumber,
                                     position=solution.position)


def ActiveForceCoefficients(solution, frequencies=(0.0,), method="auto"):
    """Active-force coefficients B(w) = dF/du (N per unit input, e.g. N/V), shape (n, 2, nInputs).

    Perturbs the injector gaps through the bearing's actuator map
    (gap_k = g_k + gapPerInput * inputMap[k, :] @ u) and integrates the perturbed pressure.

    Example:
        >>> from exurotor.reynolds.modelfile import LoadGasBearing
        >>> from exurotor.reynolds import static, grid
        >>> b = LoadGasBearing("models/gas_bearing.toml")                   # doctest: +SKIP
        >>> B = ActiveForceCoefficients(static.SolveStatic(b, grid=grid.Grid(72, 24)))  # doctest: +SKIP
    """
    if isinstance(solution, StaticSolution) and solution.bearing.nInputs == 0:
        raise InputError("ActiveForceCoefficients: the bearing has no actuator inputs (inputMap has 0 columns)")
    return DynamicCoefficients(solution, frequencies, includeInputs=True, method=method).activeForce
