"""PD control with a filtered derivative for linear rotor models (python-control), and damping maps.

Conventions (docs/gas_bearing_rig.md):

* plant ``x' = A x + B u``, ``y = C x`` with ``x = [q, q']`` of ``M q'' + (C + Omega G) q' + K q = B* u``,
  ``B*`` the actuator force per volt at the actuator coordinates (N/V; ``B* > 0``: +u pushes the
  rotor toward +x / +y), ``y`` the measured displacements (m);
* error ``e = r - y`` with reference ``r = 0``;
* per axis ``u = (Kp + Kd N / (1 + N/s)) e = (Kp + Kd N s / (s + N)) e`` (Kp in V/m, Kd in V s/m,
  N > 0 the derivative filter corner in rad/s). Its state-space form is
  ``z' = -N z + e``, ``u = -Kd N^2 z + (Kp + Kd N) e``.

A closed loop whose eigenvalues have ``Re > 0`` is reported as unstable (``stable`` False, damping
factors < 0), never hidden.
"""

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..analysis.statespace import StateMatrix
from ..checks import CheckFinite, CheckInteger
from ..errors import InputError, NumericalError

__all__ = ["PDController", "RotorStateSpace", "ClosedLoop", "ClosedLoopModes", "SampledClosedLoopModes",
           "DampingMap", "DampingMapResult", "ModeDamping", "StableRange"]


def _CheckFilterCorner(N, where):
    """The derivative filter corner N (rad/s) as a float in (0, inf)."""
    try:
        v = float(N)
    except (TypeError, ValueError):
        raise InputError(f"{where}: N = {N!r}: must be a real number (rad/s)") from None
    if math.isinf(v):
        raise InputError(f"{where}: N = {N!r}: an infinite filter corner makes the derivative improper; "
                         "allowed range (0, inf) rad/s")
    if not v > 0.0:
        raise InputError(f"{where}: N = {N!r}: the derivative filter needs N > 0; allowed range (0, inf) rad/s")
    return v


@dataclass(frozen=True)
class PDController:
    """PD law with first-order filtered derivative, ``C(s) = Kp + Kd N s / (s + N)``.

    Args:
        Kp: proportional gain (V/m). Kd: derivative gain (V s/m). N: filter corner (rad/s), 0 < N < inf
            (N -> inf would be the ideal, improper derivative).

    Example:
        >>> c = PDController(-1e5, 0.0, 1e4)
        >>> float(c.TransferFunction()(0.0).real)
        -100000.0
    """
    Kp: float
    Kd: float = 0.0
    N: float = 1e4

    def __post_init__(self):
        w = "PDController"
        object.__setattr__(self, "Kp", CheckFinite("Kp", self.Kp, where=w))
        object.__setattr__(self, "Kd", CheckFinite("Kd", self.Kd, where=w))
        object.__setattr__(self, "N", _CheckFilterCorner(self.N, w))

    def Matrices(self):
        """(a, b, c, d) of one axis: z' = a z + b e, u = c z + d e."""
        return -self.N, 1.0, -self.Kd * self.N ** 2, self.Kp + self.Kd * self.N

    def TransferFunction(self):
        """python-control TransferFunction ((Kp + Kd N) s + Kp N) / (s + N)."""
        import control
        return control.tf([self.Kp + self.Kd * self.N, self.Kp * self.N], [1.0, self.N])

    def StateSpace(self, nAxes=2):
        """python-control StateSpace of ``nAxes`` equal, independent axes (e -> u)."""
        import control
        a, b, c, d = self.Matrices()
        I = np.eye(CheckInteger("nAxes", nAxes, low=1, where="PDController.StateSpace"))
        return control.ss(a * I, b * I, c * I, d * I)


def RotorStateSpace(system, speed, inputMatrix, outputMatrix):
    """Plant ``x = [q, q']``: ``A = [[0, I], [-M^-1 K, -M^-1 (C + speed G)]]``, ``B = [0; M^-1 B*]``, ``C = [C*, 0]``.

    Args:
        system: a LinearRotorSystem (e.g. RotorModel with extra coordinates).
        speed: spin speed (rad/s).
        inputMatrix: B* (ndof x nu), force per input unit (N/V).
        outputMatrix: C* (ny x ndof), measured displacements.

    Returns:
        (A, B, C) dense arrays.

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=b)
        >>> A, B, C = RotorStateSpace(r, 0.0, np.eye(4)[:, :2], np.eye(4)[:2])
        >>> A.shape, float(B[4, 0])   # 1 / mass
        ((8, 8), 0.1)
    """
    w = "RotorStateSpace"
    speed = CheckFinite("speed", speed, where=w)
    mats = system.Matrices(speed).Dense()
    n = mats.M.shape[0]
    Bs = np.asarray(inputMatrix, float)
    Cs = np.asarray(outputMatrix, float)
    if Bs.ndim != 2 or Bs.shape[0] != n:
        raise InputError(f"{w}: inputMatrix has shape {Bs.shape}: must be ({n}, nInputs)")
    if Cs.ndim != 2 or Cs.shape[1] != n:
        raise InputError(f"{w}: outputMatrix has shape {Cs.shape}: must be (nOutputs, {n})")
    A = StateMatrix(mats.M, mats.K, mats.C, mats.G, speed)
    B = np.vstack([np.zeros_like(Bs), scipy.linalg.solve(mats.M, Bs, assume_a="pos")])
    C = np.hstack([Cs, np.zeros_like(Cs)])
    return A, B, C


def ClosedLoop(plant, controller):
    """Closed loop of a plant (A, B, C) or python-control StateSpace with ``u = C(s) (0 - y)`` per axis.

    Built with ``control.feedback(plant, controller)`` (negative feedback). The controller is a
    :class:`PDController` (the same on every axis) or a python-control system (ny -> nu).

    Returns:
        python-control StateSpace of the closed loop (reference r -> y).
    """
    import control
    if isinstance(plant, control.StateSpace):
        P = plant
    else:
        A, B, C = plant
        P = control.ss(A, B, C, np.zeros((C.shape[0], B.shape[1])))
    if P.ninputs != P.noutputs:
        raise InputError(f"ClosedLoop: plant has {P.ninputs} inputs and {P.noutputs} outputs: need one per axis")
    K = controller.StateSpace(P.ninputs) if isinstance(controller, PDController) else controller
    return control.feedback(P, K, sign=-1)


def _ModeWeights(vectors, nPlant, modeStates):
    """Share of each eigenvector in the plant states of each mode: (..., nModes, nEig)."""
    v = np.abs(vectors[..., :nPlant, :]) ** 2
    tot = v.sum(axis=-2, keepdims=True)
    tot = np.where(tot > 0, tot, 1.0)
    return np.stack([v[..., s, :].sum(axis=-2) for s in modeStates], axis=-2) / tot


def ClosedLoopModes(A, B, C, Kp, Kd=0.0, N=1e4, axes=None):
    """Closed-loop eigenvalues of (A, B, C) with PD gains, batched over gain arrays.

    The loop matrix per gain set is ``[[A - B Dc C, B Cc], [-Bc C, Ac]]`` with the PD state space of
    :class:`PDController` on every axis (or only ``axes``; the others open).

    Args:
        A, B, C: plant (real arrays). Kp, Kd: gains (broadcast together; V/m, V s/m). N: filter (rad/s).
        axes: controlled axes (indices of the inputs = outputs), default all.

    Returns:
        (eigenvalues (..., n + nAxes), eigenvectors (..., n + nAxes, n + nAxes)).
    """
    w = "ClosedLoopModes"
    N = _CheckFilterCorner(N, w)
    A, B, C = (np.asarray(X, float) for X in (A, B, C))
    n = A.shape[0]
    if A.shape != (n, n) or B.ndim != 2 or B.shape[0] != n or C.ndim != 2 or C.shape != (B.shape[1], n):
        raise InputError(f"{w}: shapes A {A.shape}, B {B.shape}, C {C.shape}: need A (n, n), B (n, nu), "
                         "C (nu, n) (one measured output per actuated axis)")
    Kp, Kd = np.broadcast_arrays(np.asarray(Kp, float), np.asarray(Kd, float))
    if not (np.all(np.isfinite(Kp)) and np.all(np.isfinite(Kd))):
        raise InputError(f"{w}: Kp and Kd must be finite")
    nu = B.shape[1]
    axes = list(range(nu)) if axes is None else [CheckInteger(f"axes[{i}]", a, low=0, high=nu - 1, where=w)
                                                 for i, a in enumerate(axes)]
    Bs, Cs = B[:, axes], C[axes, :]
    na = len(axes)
    sh = Kp.shape
    d = (Kp + Kd * N).reshape(-1)
    c = (-Kd * N * N).reshape(-1)
    BC = Bs @ Cs
    big = np.zeros((d.size, n + na, n + na))
    big[:, :n, :n] = A[None] - d[:, None, None] * BC[None]
    big[:, :n, n:] = c[:, None, None] * Bs[None]
    big[:, n:, :n] = -Cs[None]
    big[:, n:, n:] = -N * np.eye(na)[None]
    lam, vec = np.linalg.eig(big)
    if not np.all(np.isfinite(lam)):
        raise NumericalError("ClosedLoopModes: non-finite closed-loop eigenvalues")
    return lam.reshape(sh + (n + na,)), vec.reshape(sh + (n + na, n + na))


def SampledClosedLoopModes(A, B, C, controller, samplePeriod):
    """Closed-loop eigenvalues of (A, B, C) under the sampled PD law with zero-order hold (one sample of delay
    in the output the plant sees), as continuous-time equivalents s = ln(z) / h.

    The law is that of :class:`~exurotor.control.digital.DigitalPD` on every axis: at each sample
    ``u = Kp e + Kd N (e - w)``, ``w += (1 - exp(-N h)) (e - w)``, held for one period; the plant is
    discretised exactly for the hold (``control.c2d``, 'zoh'). As h -> 0 the result tends to
    :func:`ClosedLoopModes` (error O(h)).

    Args:
        A, B, C: plant (one measured output per input). controller: :class:`PDController`.
        samplePeriod: h (s), > 0.

    Returns:
        (n + nu,) complex eigenvalues (1/s); a mode with Re > 0 is unstable.

    Example:
        >>> A = np.array([[0.0, 1.0], [-1e4, -2.0]]); B = np.array([[0.0], [1.0]]); C = np.array([[1.0, 0.0]])
        >>> lam = SampledClosedLoopModes(A, B, C, PDController(0.0, 0.0, 1e4), 1e-4)   # open loop: exact
        >>> bool(np.allclose(np.sort_complex(lam), np.sort_complex(np.append(np.linalg.eigvals(A), -1e4)), rtol=1e-9))
        True
    """
    import control
    w = "SampledClosedLoopModes"
    if not isinstance(controller, PDController):
        raise InputError(f"{w}: controller = {controller!r}: must be a PDController")
    h = CheckFinite("samplePeriod", samplePeriod, where=w)
    if not h > 0:
        raise InputError(f"{w}: samplePeriod = {samplePeriod!r}: allowed range (0, inf) s")
    A, B, C = (np.asarray(X, float) for X in (A, B, C))
    n, nu = A.shape[0], B.shape[1]
    if A.shape != (n, n) or B.shape[0] != n or C.shape != (nu, n):
        raise InputError(f"{w}: shapes A {A.shape}, B {B.shape}, C {C.shape}: need A (n, n), B (n, nu), C (nu, n)")
    d = control.c2d(control.ss(A, B, C, np.zeros((nu, nu))), h, method="zoh")
    Ad, Bd = np.asarray(d.A), np.asarray(d.B)
    kp, kdn = controller.Kp, controller.Kd * controller.N
    alpha = 1.0 - math.exp(-controller.N * h)
    # states [x; w], e = -C x:  u = -(Kp + Kd N) C x - Kd N w
    big = np.zeros((n + nu, n + nu))
    big[:n, :n] = Ad - (kp + kdn) * Bd @ C
    big[:n, n:] = -kdn * Bd
    big[n:, :n] = -alpha * C
    big[n:, n:] = (1.0 - alpha) * np.eye(nu)
    z = np.linalg.eigvals(big).astype(complex)
    if np.any(z == 0):
        raise NumericalError(f"{w}: a sampled closed-loop eigenvalue is 0 (a dead-beat mode has no s equivalent)")
    return np.log(z) / h


def ModeDamping(lam, vec, nPlant, modeStates):
    """Damping factor of the closed-loop eigenvalue that follows each reduced mode.

    Args:
        lam, vec: from :func:`ClosedLoopModes` (reduced plant).
        nPlant: number of plant states.
        modeStates: list of state-index lists, one per mode to follow (e.g. [[0, 1], [2, 3]]).

    Returns:
        (damping factors (..., nModes), eigenvalues (..., nModes)): the eigenvalue with Im > 0 whose
        eigenvector has the largest share in the mode's states; damping < 0 means unstable.
    """
    wts = _ModeWeights(vec, nPlant, modeStates)                 # (..., nModes, nEig)
    wts = np.where((lam.imag > 0)[..., None, :], wts, -1.0)
    j = np.argmax(wts, axis=-1)
    sel = np.take_along_axis(lam, j, axis=-1)
    return -sel.real / np.abs(sel), sel


@dataclass
class DampingMapResult:
    """Damping factors over a (Kd, Kp) gain grid.

    Attributes:
        damping: (nKd, nKp, nModes) damping factors (-), < 0 where the followed mode is unstable.
        eigenvalues: (nKd, nKp, nModes) the followed closed-loop eigenvalues (1/s).
        stable: (nKd, nKp) True where every closed-loop eigenvalue has Re < 0.
        Kp: (nKp,) V/m; Kd: (nKd,) V s/m.
    """
    damping: np.ndarray
    eigenvalues: np.ndarray
    stable: np.ndarray
    Kp: np.ndarray
    Kd: np.ndarray


def DampingMap(reduced, KpGrid, KdGrid, N=1e4, modeStates=None, axes=None):
    """Damping factors over a grid of gains on a reduced model (batched eig of the small loops).

    Args:
        reduced: :class:`~exurotor.control.reduction.ReducedModel` (or (A, B, C)).
        KpGrid, KdGrid: 1-D gain arrays (V/m, V s/m).
        N: derivative filter (rad/s).
        modeStates: modes to follow (default every reduced mode: [[0, 1], [2, 3], ...]).
        axes: controlled axes (default all).

    Returns:
        :class:`DampingMapResult`.
    """
    A, B, C = (reduced.A, reduced.B, reduced.C) if hasattr(reduced, "A") else reduced
    kp = np.asarray(KpGrid, float).ravel()
    kd = np.asarray(KdGrid, float).ravel()
    if kp.size == 0 or kd.size == 0:
        raise InputError("DampingMap: KpGrid and KdGrid must not be empty")
    KP, KD = np.meshgrid(kp, kd)
    lam, vec = ClosedLoopModes(A, B, C, KP, KD, N, axes)
    n = A.shape[0]
    if modeStates is None:
        modeStates = [[2 * m, 2 * m + 1] for m in range(n // 2)]
    z, e = ModeDamping(lam, vec, n, modeStates)
    return DampingMapResult(damping=z, eigenvalues=e, stable=np.all(lam.real < 0, axis=-1), Kp=kp, Kd=kd)


def StableRange(gains, mask):
    """(low, high) of the contiguous run of ``mask`` True that contains the gain nearest 0, or None.

    Args:
        gains: 1-D increasing gain grid (V/m or V s/m). mask: same length, True where the loop is stable.

    Example:
        >>> StableRange([-2.0, -1.0, 0.0, 1.0, 2.0], [False, True, True, True, False])
        (-1.0, 1.0)
    """
    g = np.asarray(gains, float).ravel()
    m = np.asarray(mask, bool).ravel()
    if g.size == 0 or m.shape != g.shape:
        raise InputError(f"StableRange: gains has {g.size} values and mask {m.size}: need the same, at least one")
    i0 = int(np.argmin(np.abs(g)))
    if not m[i0]:
        return None
    lo = i0
    while lo > 0 and m[lo - 1]:
        lo -= 1
    hi = i0
    while hi < g.size - 1 and m[hi + 1]:
        hi += 1
    return float(g[lo]), float(g[hi])
