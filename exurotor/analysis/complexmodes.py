"""Complex modes of a linear rotor and their reduction to real single-DOF oscillators.

The rotor ``M q'' + (C + speed*G) q' + K q = f(t)`` is written in first-order form
``s' = S s + b(t)`` with ``s = [q; q']``, ``S = [[0, I], [-M^-1 K, -M^-1 (C + speed G)]]`` and
``b = [0; M^-1 f]`` (:func:`exurotor.analysis.statespace.StateMatrix`). For a gyroscopic or non-proportionally damped rotor the right eigenvectors
(``S v = lambda v``) and the left ones (``w^T S = lambda w^T``) differ; both are returned,
biorthonormalised so that ``w_j^T v_k = delta_jk``. The modal coordinates ``eta_j = w_j^T s`` then
obey the exact, uncoupled equations ``eta_j' = lambda_j eta_j + w_j^T b``.

Real SDOF of one mode pair (``lambda = -delta + i*omega``, ``omega > 0``). With the right vector
scaled so that its *reference* displacement ``c^T v_q`` is 1 (e.g. the x displacement at bearing 1),
``x = 2 Re(eta)`` is exactly that mode's contribution to the reference displacement and satisfies

    x'' + 2 delta x' + (delta^2 + omega^2) x = 2 Re[(d/dt - conj(lambda)) g(t)],   g = w^T b.

The modal mass is ``m = |1 / (2 i omega g_unit)|`` where ``g_unit`` is the modal input of a unit force
acting at the reference point in the reference direction (generalised force ``c``); for a plain
SDOF oscillator this returns its own mass. Then ``c_modal = 2 delta m`` and
``k_modal = (delta^2 + omega^2) m`` (the normalisation of the Szolc et al. study, §2). The modal mass
is a convention only: the energy scales with m and the control enters as u/m, so optimal controls
and relative reductions do not depend on it.
"""

from dataclasses import dataclass, fields
from typing import Any, Optional

import numpy as np
import scipy.linalg

from ..checks import CheckFinite, CheckInteger, CheckNonNegative
from ..errors import InputError, NumericalError
from ..model.base import SystemMatrices
from .response import DynamicStiffness, SolveDense
from .statespace import DenseArray, StateMatrix
from .whirl import ClassifyWhirl, ForwardRatio, WhirlStations

__all__ = ["ComplexModes", "ModalSdof", "ModalSdofResult", "ModalResponseSum", "ModalResponseSumResult"]


def _SystemMatrices(system, speed):
    """SystemMatrices (dense) of a LinearRotorSystem or a SystemMatrices(M, K, C, G)."""
    if isinstance(system, SystemMatrices):
        return system.Dense()
    if isinstance(system, (tuple, list)):   # a bare tuple would hide the matrix order
        raise InputError(f"system: a tuple of {len(system)} matrices: pass SystemMatrices(M, K, C, G) "
                         "(exurotor.model.base) instead")
    if hasattr(system, "Matrices"):
        return system.Matrices(speed).Dense()
    raise InputError(f"system = {system!r}: must be a LinearRotorSystem or a SystemMatrices(M, K, C, G)")


class ComplexModes:
    """Right and left eigenvectors of the first-order state matrix, biorthonormalised.

    Args:
        system: a LinearRotorSystem (e.g. RigidRotorModel) or a SystemMatrices(M, K, C, G).
        speed: spin speed (rad/s).
        extraDamping: optional (n x n) damping matrix added to C (e.g. a passive damper).
        whirlStations: optional list of (2 x n) matrices giving the (x, y) displacement of stations
            used for forward/backward labels; default :func:`~exurotor.analysis.whirl.WhirlStations`
            (the bearing stations of a rigid rotor, else ``system.lateralDofs``).

    Attributes:
        eigenvalues: (2n,) complex; the modes with Im > 0 come first, sorted by |Im|, then their
            conjugates in the same order, then real eigenvalues.
        right: (2n, 2n) complex, column j = v_j (S v_j = lambda_j v_j).
        left: (2n, 2n) complex, column j = w_j (w_j^T S = lambda_j w_j^T), with left.T @ right = I.
        nPairs: number of oscillatory pairs (Im lambda > 0 modes, indices 0 .. nPairs-1).
        conjugateIndex: (nPairs,) index of the conjugate of pair j.
        forwardRatio: (2n,) sum of |X + iY|^2 / sum(|X + iY|^2 + |X - iY|^2) over the stations, for
            the motion Re(v e^{lambda t}) (1 = pure forward, 0 = pure backward; NaN for real
            eigenvalues).
        whirl: (2n,) 'forward', 'backward', 'mixed' (the rule of exurotor.analysis.whirl), or
            'real' for real eigenvalues.
        frequencyHz: (2n,) |Im lambda| / 2 pi; dampingExponent: (2n,) delta = -Re lambda (1/s).
        S, matrices, speed: the state matrix, the dense SystemMatrices and the speed used.

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6, cxx=50.0, cyy=50.0) for z in (-0.2, 0.2)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=b)
        >>> cm = ComplexModes(r, speed=300.0)
        >>> bool(np.allclose(cm.left.T @ cm.right, np.eye(8)))
        True
    """

    def __init__(self, system, speed=0.0, extraDamping=None, whirlStations=None):
        self.speed = CheckFinite("speed", speed, where="ComplexModes")
        mats = _SystemMatrices(system, self.speed)
        n = mats.M.shape[0]
        C = mats.C if extraDamping is None else mats.C + DenseArray(extraDamping)
        self.matrices = SystemMatrices(mats.M, mats.K, C, mats.G)
        self.ndof = n
        self.S = StateMatrix(mats.M, mats.K, C, mats.G, self.speed)
        if not np.all(np.isfinite(self.S)):
            raise NumericalError("ComplexModes: the state matrix contains NaN/inf (check M, K, C, G)")
        lam, vl, vr = scipy.linalg.eig(self.S, left=True, right=True)
        # scipy returns vl with vl^H S = lam vl^H, so w = conj(vl) satisfies w^T S = lam w^T
        wl = np.conj(vl)
        scale = np.einsum("ij,ij->j", wl, vr)
        if np.any(np.abs(scale) < 1e-13 * np.linalg.norm(wl, axis=0) * np.linalg.norm(vr, axis=0)):
            raise NumericalError("ComplexModes: w^T v ~ 0 for some mode (defective eigenvalue, e.g. "
                                 "critical damping); the modal decomposition does not exist there")
        wl = wl / scale
        order = self._Order(lam)
        self.eigenvalues = lam[order]
        self.right = vr[:, order]
        self.left = wl[:, order]
        imag = self.eigenvalues.imag
        tol = 1e-9 * max(1.0, np.max(np.abs(self.eigenvalues)))
        self.nPairs = int(np.sum(imag > tol))
        self.conjugateIndex = np.arange(self.nPairs) + self.nPairs
        self.frequencyHz = np.abs(imag) / (2.0 * np.pi)
        self.dampingExponent = -self.eigenvalues.real
        stations = (WhirlStations(system, n) if whirlStations is None
                    else np.array(list(whirlStations), dtype=float).reshape(-1, 2, n))
        self._Classify(stations, tol)

    @staticmethod
    def _Order(lam):
        tol = 1e-9 * max(1.0, np.max(np.abs(lam)))
        pos = [i for i in range(len(lam)) if lam[i].imag > tol]
        pos.sort(key=lambda i: (lam[i].imag, -lam[i].real))
        neg = []
        used = set()
        negAll = [i for i in range(len(lam)) if lam[i].imag < -tol]
        for i in pos:  # match each conjugate
            j = min((k for k in negAll if k not in used), key=lambda k: abs(lam[k] - np.conj(lam[i])))
            used.add(j)
            neg.append(j)
        real = sorted((i for i in range(len(lam)) if abs(lam[i].imag) <= tol), key=lambda i: -lam[i].real)
        return np.array(pos + neg + real, dtype=int)

    def _Classify(self, stations, tol):
        N = 2 * self.ndof
        self.forwardRatio = np.full(N, np.nan)
        self.whirl = np.array(["real"] * N, dtype=object)
        osc = np.nonzero(np.abs(self.eigenvalues.imag) > tol)[0]
        if not len(stations):
            self.whirl[osc] = "mixed"
            return
        # the motion of a mode and its conjugate is Re(v e^{i omega t}) with omega > 0
        v = self.right[:self.ndof, osc]
        v = np.where(self.eigenvalues[osc].imag > 0, v, np.conj(v))
        XY = np.einsum("sin,nm->sim", stations, v)           # (nStations, 2, nOsc)
        self.forwardRatio[osc] = ForwardRatio(XY[:, 0], XY[:, 1])
        self.whirl[osc] = ClassifyWhirl(XY[:, 0], XY[:, 1])

    def ModeNames(self):
        """Names '1B', '1F', '2B', ... of the oscillatory pairs (list of length nPairs).

        Forward and backward pairs are numbered separately by frequency. At speed 0 (where the
        pairs of an isotropic rotor are degenerate and the whirl label is arbitrary), or when some
        labels are 'mixed' or the forward and backward counts differ, the pairs are taken two by two
        in frequency order and named nB, nF.
        """
        names = [None] * self.nPairs
        labels = self.whirl[:self.nPairs]
        nf, nb = int(np.sum(labels == "forward")), int(np.sum(labels == "backward"))
        if self.speed != 0.0 and nf + nb == self.nPairs and nf == nb:
            for lab, ch in (("forward", "F"), ("backward", "B")):
                idx = [j for j in range(self.nPairs) if labels[j] == lab]
                for k, j in enumerate(idx):
                    names[j] = f"{k + 1}{ch}"
        else:
            for j in range(self.nPairs):
                names[j] = f"{j // 2 + 1}{'B' if j % 2 == 0 else 'F'}"
        return names

    def Index(self, name):
        """Pair index of a mode named '1B', '1F', ... (see :meth:`ModeNames`)."""
        names = self.ModeNames()
        if name not in names:
            raise InputError(f"mode = {name!r}: must be one of {names}")
        return names.index(name)


@dataclass
class ModalSdofResult:
    """Real SDOF oscillator of one mode pair (see :func:`ModalSdof`). All fields SI.

    Attributes:
        index, name: pair index in the ComplexModes and its name ('1B', ...).
        eigenvalue: lambda = -delta + i omega; delta (1/s), omega (rad/s), frequencyHz, zeta.
        right, left: v and w of the pair, scaled so that c^T v_q = 1 (w^T v = 1 kept).
        massComplex: 1 / (2 i omega g_unit); mass = |massComplex| (kg), massPhase = arg (rad).
        damping: 2 delta m (N s/m); stiffness: (delta^2 + omega^2) m (N/m).
        forceAmplitude, forcePhase: modal force m * 2|A| cos(nu t - phi) (N, rad), if a force was given;
            forceCoefficient: the complex A (1/s^2 ... per unit modal mass).
        frequency: nu (rad/s) of that force.
        dLambdaDc: d lambda / d c_damper (first order, w^T D v), per N s/m.
        controlFactor: u / c_damper = 2 m (-Re dLambdaDc) (dimensionless); controlCoefficient =
            controlFactor * damperCoefficient (N s/m) if given.
        deltaFirstOrder, deltaExact: delta with the damper at damperCoefficient, to first order and
            from the exact eigenvalue of the damped system (1/s).
    """

    index: int
    name: str
    eigenvalue: complex
    delta: float
    omega: float
    frequencyHz: float
    zeta: float
    right: Any
    left: Any
    massComplex: complex
    mass: float
    massPhase: float
    damping: float
    stiffness: float
    forceAmplitude: Optional[float] = None
    forcePhase: Optional[float] = None
    forceCoefficient: Optional[complex] = None
    frequency: Optional[float] = None
    dLambdaDc: Optional[complex] = None
    controlFactor: Optional[float] = None
    controlCoefficient: Optional[float] = None
    deltaFirstOrder: Optional[float] = None
    deltaExact: Optional[float] = None

    def AsDict(self):
        """The real-valued attributes as a dict (vectors and complex numbers left out), same names."""
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, np.ndarray) or isinstance(v, complex):
                continue
            out[f.name] = v
        return out


@dataclass
class ModalResponseSumResult:
    """Modal sum of the harmonic response at the reference displacement (see :func:`ModalResponseSum`).

    Attributes:
        modal: (nPairs,) complex amplitudes X_j of the mode pairs (m).
        realModes: complex sum of the real-eigenvalue contributions (m).
        sum: complex total of the modal contributions (m); full: c^T Q from the direct solve (m).
        relativeError: |sum - full| / |full|.
        shares: (nPairs,) |X_j| / sum |X_j|; names: the pairs' names ('1B', ...).
    """
    modal: Any
    realModes: complex
    sum: complex
    full: complex
    relativeError: float
    shares: Any
    names: list


def _ReferenceVector(reference, n):
    c = np.asarray(reference, dtype=float).reshape(-1)
    if c.shape != (n,):
        raise InputError(f"reference: has shape {c.shape}: must be a length-{n} vector "
                         "(e.g. StationMatrix(a)[0] for the x displacement at arm a)")
    if not np.any(c):
        raise InputError("reference: is all zeros: must select a displacement")
    return c


def ModalSdof(modes, mode, reference, force=None, frequency=None, damper=None, damperCoefficient=None):
    """One mode pair as a real SDOF oscillator m x'' + c x' + k x = F cos(nu t - phi) - u x'.

    Args:
        modes: a :class:`ComplexModes`.
        mode: pair index (0 .. nPairs-1) or name ('1B', '1F', ...).
        reference: (n,) vector c: the reference displacement is c^T q (e.g. ``StationMatrix(a1)[0]``,
            the x displacement at bearing 1). The mode is scaled so that its reference displacement
            is 1, and the unit force of the modal-mass definition acts on c (generalised force c).
        force: optional complex generalised force amplitude F (n,), f(t) = Re(F e^{i nu t}).
        frequency: nu (rad/s) of that force (required with ``force``).
        damper: optional (k x n) matrix B of a damper that adds c_d B^T B to C (e.g. ``StationMatrix(a1)``,
            an isotropic damper at bearing 1).
        damperCoefficient: c_d (N s/m) at which controlCoefficient and deltaFirstOrder/deltaExact are
            evaluated.

    Returns:
        ModalSdofResult.

    Example:
        >>> M, K, C, G = np.eye(1) * 2.0, np.eye(1) * 8.0, np.eye(1) * 0.4, np.zeros((1, 1))
        >>> s = ModalSdof(ComplexModes(SystemMatrices(M, K, C, G)), 0, reference=[1.0])
        >>> round(float(s.mass), 12), round(float(s.stiffness), 12), round(float(s.damping), 12)
        (2.0, 8.0, 0.4)
    """
    n = modes.ndof
    j = modes.Index(mode) if isinstance(mode, str) else CheckInteger("mode", mode, low=0, high=modes.nPairs - 1)
    c = _ReferenceVector(reference, n)
    M = modes.matrices.M
    Minv = np.linalg.inv(M)
    lam = modes.eigenvalues[j]
    v = modes.right[:, j].copy()
    w = modes.left[:, j].copy()
    ref = c @ v[:n]
    if abs(ref) < 1e-12 * np.linalg.norm(v[:n]):
        raise InputError(f"reference: mode {j} has (almost) no reference displacement (|c^T v| = {abs(ref):.3e})"
                         "; choose another reference")
    v = v / ref
    w = w * ref
    delta, omega = -lam.real, lam.imag
    bUnit = np.concatenate([np.zeros(n), Minv @ c])
    gUnit = w @ bUnit
    mC = 1.0 / (2j * omega * gUnit)
    m = abs(mC)
    out = dict(index=j, name=modes.ModeNames()[j], eigenvalue=lam, delta=delta, omega=omega,
               frequencyHz=omega / (2 * np.pi), zeta=delta / abs(lam), right=v, left=w,
               massComplex=mC, mass=m, massPhase=float(np.angle(mC)), damping=2.0 * delta * m,
               stiffness=(delta ** 2 + omega ** 2) * m, forceAmplitude=None, forcePhase=None,
               forceCoefficient=None, frequency=None, dLambdaDc=None, controlFactor=None,
               controlCoefficient=None, deltaFirstOrder=None, deltaExact=None)
    if force is not None:
        if frequency is None:
            raise InputError("frequency: is None: give the excitation frequency nu (rad/s) with force")
        nu = CheckFinite("frequency", frequency, where="ModalSdof")
        F = np.asarray(force, dtype=complex).reshape(-1)
        if F.shape != (n,):
            raise InputError(f"force: has shape {F.shape}: must be length {n}")
        bHat = np.concatenate([np.zeros(n), Minv @ F])
        p = w @ bHat / 2.0
        q = w @ np.conj(bHat) / 2.0
        lb = np.conj(lam)
        A = (1j * nu - lb) * p + np.conj((-1j * nu - lb) * q)
        out.update(forceCoefficient=A, forceAmplitude=m * 2.0 * abs(A), forcePhase=float(-np.angle(A)),
                   frequency=nu)
    if damper is not None:
        B = np.atleast_2d(np.asarray(damper, dtype=float))
        if B.shape[1] != n:
            raise InputError(f"damper: has shape {B.shape}: must have {n} columns")
        D = np.zeros((2 * n, 2 * n))
        D[n:, n:] = -Minv @ (B.T @ B)
        dl = w @ D @ v
        out.update(dLambdaDc=dl, controlFactor=2.0 * m * (-dl.real))
        if damperCoefficient is not None:
            cd = CheckNonNegative("damperCoefficient", damperCoefficient, where="ModalSdof")
            out["controlCoefficient"] = out["controlFactor"] * cd
            out["deltaFirstOrder"] = delta - dl.real * cd
            # exact: eigenvalue of the damped system nearest to the first-order prediction
            Sd = modes.S + cd * D
            ev = np.linalg.eigvals(Sd)
            guess = lam + dl * cd
            out["deltaExact"] = float(-ev[np.argmin(np.abs(ev - guess))].real)
    return ModalSdofResult(**out)


def ModalResponseSum(modes, force, frequency, reference):
    """Sum of the real-SDOF harmonic responses of all modes at the reference displacement.

    Each pair contributes ``X_j = 2 A_j / (delta_j^2 + omega_j^2 - nu^2 + 2 i delta_j nu)`` (the
    steady state of its real SDOF equation, reference-normalised); a real eigenvalue contributes its
    first-order response. The sum equals the full response c^T Q exactly (up to round-off).

    Args:
        modes: a :class:`ComplexModes`.
        force: complex generalised force amplitude F (n,).
        frequency: nu (rad/s).
        reference: (n,) vector c of the reference displacement.

    Returns:
        :class:`ModalResponseSumResult`.

    Example:
        >>> M, K, C, G = np.diag([1.0, 2.0]), np.array([[3.0, -1.0], [-1.0, 2.0]]), 0.1 * np.eye(2), np.zeros((2, 2))
        >>> r = ModalResponseSum(ComplexModes(SystemMatrices(M, K, C, G)), np.array([1.0, 0.0]), 0.7, [1.0, 0.0])
        >>> r.relativeError < 1e-12
        True
    """
    n = modes.ndof
    c = _ReferenceVector(reference, n)
    nu = CheckFinite("frequency", frequency, where="ModalResponseSum")
    F = np.asarray(force, dtype=complex).reshape(-1)
    Minv = np.linalg.inv(modes.matrices.M)
    bHat = np.concatenate([np.zeros(n), Minv @ F])
    X = np.zeros(modes.nPairs, dtype=complex)
    for j in range(modes.nPairs):
        s = ModalSdof(modes, j, c, force=F, frequency=nu)
        d, om = s.delta, s.omega
        X[j] = 2.0 * s.forceCoefficient / (d * d + om * om - nu * nu + 2j * d * nu)
    realPart = 0.0 + 0.0j
    for j in range(2 * modes.nPairs, 2 * n):
        lam = modes.eigenvalues[j]
        v, w = modes.right[:, j], modes.left[:, j]
        # eta' = lam eta + w^T b(t), b = (bHat e^{i nu t} + conj(bHat) e^{-i nu t}) / 2, real mode
        etaP = (w @ bHat / 2.0) / (1j * nu - lam)
        etaM = (w @ np.conj(bHat) / 2.0) / (-1j * nu - lam)
        realPart += (c @ v[:n]) * (etaP + np.conj(etaM))
    total = X.sum() + realPart
    full = c @ SolveDense(DynamicStiffness(modes.matrices, nu, modes.speed), F)
    err = abs(total - full) / max(abs(full), 1e-300)
    return ModalResponseSumResult(modal=X, realModes=realPart, sum=total, full=full, relativeError=float(err),
                                  shares=np.abs(X) / max(np.abs(X).sum(), 1e-300), names=modes.ModeNames())
