"""Iskakov et al. 2022 centrifuge: dimensionless parameters, critical speeds, full equations and slow passages.

Dimensional data (:class:`exurotor.machines.centrifuge.CentrifugeModel`) -> dimensionless parameters with
the time scale p (tau = p t)::

    J0 = JT + m L^2,  k_i = c1i l0^2 - m g L,  p^2 = k_1 / J0 (default)
    q = m e L / J0,  j = JP / J0,  je = m e^2 / J0,  w_i^2 = k_i / (J0 p^2)
    mu1 = b1 l0^2 / (J0 p),  mu3 = b3 l0^4 p / J0,  C3 = c3 l0^4 / (J0 p^2)
    chi = c_m c_e / (R J0 p),  u1 = U / (c_e p)

Critical speeds of the anisotropic gyroscopic rotor: (k1 - J0 w^2)(k2 - J0 w^2) - JP^2 w^4 = 0.

Full dimensionless equations (docs/centrifuge.md; x = alpha, y = beta, W = phi')::

    x'' + j W y' + wx^2 x + mu1 x' + mu3 cx(x', y') + C3 kx(x, y) = q (W^2 cos phi + W' sin phi)
    y'' - j W x' + wy^2 y + mu1 y' + mu3 cy(x', y') + C3 ky(x, y) = q (W^2 sin phi - W' cos phi)
    (j + je) W' = chi (u1(tau) - W) + q (x'' sin phi - y'' cos phi)

with kx = x^3 (per axis) or (x^2 + y^2) x (radial), likewise for the damping. The accelerations are
solved in closed form: W' = [M + q (sin phi Fx - cos phi Fy)] / (j + je - q^2). Integrated with
scipy's solve_ivp (DOP853). Ideal source: W(tau) prescribed, phi(tau) its integral.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..checks import CheckChoice, CheckFinite, CheckPositive
from ..errors import InputError, NumericalError
from ..laws.cubic import KappaOfForm
from ..machines.centrifuge import DEFAULT_SCALE
from .averaging import (AveragedCartesianRates, AveragedRotorParameters, AmplitudesAtSpeed,
                        FrequencyResponseCurve, FrequencyResponseDerivatives, Phase)

__all__ = ["CentrifugeDimensionless", "DimensionlessParameters", "EquivalentParameters", "CentrifugeCriticalSpeeds", "FullRates",
           "Passage", "StationaryStart", "WhirlState", "SimulateFull", "SimulateAveraged", "StationaryAmplitudeFull",
           "RevolutionEnvelope", "PassageSummary", "ThresholdConvention", "IdealThresholdConventions"]


@dataclass(frozen=True)
class CentrifugeDimensionless:
    """Dimensionless parameters of the centrifuge (see the module docstring).

    Attributes:
        timeScale: p (1/s).
        q, j, je, mu1, mu3, C3, chi: as in :class:`~exurotor.analysis.averaging.AveragedRotorParameters`.
        omegaXSq, omegaYSq: w_x^2, w_y^2 (-).
        form: 'perAxis' or 'radial'.
    """
    timeScale: float
    q: float
    j: float
    je: float
    mu1: float
    mu3: float
    C3: float
    chi: float
    omegaXSq: float
    omegaYSq: float
    form: str

    def Averaged(self, **override):
        """:class:`AveragedRotorParameters` of the isotropic model (w0^2 = w_x^2), je included."""
        kw = dict(q=self.q, j=self.j, mu1=self.mu1, mu3=self.mu3, C3=self.C3, omega0Sq=self.omegaXSq,
                  chi=self.chi, je=self.je, kappa=KappaOfForm(self.form))
        kw.update(override)
        return AveragedRotorParameters(**kw)


def _TiltStiffness(model, isotropic):
    """(J0, k1, k2): hinge inertia (kg m^2) and tilt stiffnesses k_i = c1i l0^2 - m g L (N m/rad)."""
    m = model
    g = m.mass * m.gravity * m.diskHeight
    k1 = m.stiffnessX * m.supportHeight ** 2 - g
    k2 = (m.stiffnessX if isotropic else m.stiffnessY) * m.supportHeight ** 2 - g
    return m.hingeInertia, k1, k2


def DimensionlessParameters(model, timeScale=None, isotropic=False, form=None):
    """Dimensionless parameters of a :class:`~exurotor.machines.centrifuge.CentrifugeModel`.

    Args:
        model: the dimensional model.
        timeScale: p (1/s); default sqrt((c11 l0^2 - m g L) / J0) so that w_x^2 = 1.
        isotropic: use c11 for both directions.
        form: override the support form.

    Example:
        >>> from exurotor.machines.centrifuge import LoadCentrifugeModel
        >>> d = DimensionlessParameters(LoadCentrifugeModel("centrifuge"))
        >>> round(d.q, 4), round(d.j, 5), round(d.timeScale, 2)
        (0.0346, 0.02143, 65.01)
    """
    m = model
    J0, k1, k2 = _TiltStiffness(m, isotropic)
    if k1 <= 0 or k2 <= 0:
        raise InputError(f"DimensionlessParameters: support stiffness minus gravity destiffening "
                         f"k = ({k1:.6g}, {k2:.6g}) N m must be > 0")
    p = math.sqrt(k1 / J0) if timeScale is None else CheckPositive("timeScale", timeScale,
                                                                     where="DimensionlessParameters")
    l0 = m.supportHeight
    return CentrifugeDimensionless(
        timeScale=p, q=m.mass * m.eccentricity * m.diskHeight / J0, j=m.polarInertia / J0,
        je=m.mass * m.eccentricity ** 2 / J0, mu1=m.damping * l0 ** 2 / (J0 * p),
        mu3=m.cubicDamping * l0 ** 4 * p / J0, C3=m.cubicStiffness * l0 ** 4 / (J0 * p ** 2),
        chi=m.torqueConstant * m.backEmfConstant / (m.resistance * J0 * p),
        omegaXSq=k1 / (J0 * p ** 2), omegaYSq=k2 / (J0 * p ** 2), form=form or m.supportForm)


def EquivalentParameters(model, scale=DEFAULT_SCALE, form=None, isotropic=True):
    """Dimensionless parameters of the X-equations that the scaled rig integrates (docs/centrifuge.md §6).

    q, j, mu1, mu3, C3, chi are those of ``model`` (the study's); the motor inertia is
    I' = j / eps^2 + je (``je`` field set to I' - j).

    Args:
        model: :class:`~exurotor.machines.centrifuge.CentrifugeModel` (unscaled).
        scale: eps of :func:`~exurotor.machines.centrifuge.ScaledCentrifugeModel`, > 0.
        form: support form override.
        isotropic: use c11 for both directions.

    Returns:
        (AveragedRotorParameters, CentrifugeDimensionless of the *unscaled* model).

    Example:
        >>> from exurotor.machines.centrifuge import LoadCentrifugeModel
        >>> par, d = EquivalentParameters(LoadCentrifugeModel("centrifuge"), 0.1)
        >>> round((par.inertia - d.je) / d.j, 6)      # I' = j / eps^2 + je
        100.0
    """
    eps = CheckPositive("scale", scale, where="EquivalentParameters")
    d = DimensionlessParameters(model, isotropic=isotropic, form=form)
    inertia = d.j / eps ** 2 + d.je
    return d.Averaged(je=inertia - d.j), d


def CentrifugeCriticalSpeeds(model, isotropic=False):
    """Synchronous critical speeds (1/s) of the anisotropic gyroscopic rotor with gravity destiffening.

    Roots of (k1 - J0 w^2)(k2 - J0 w^2) - JP^2 w^4 = 0, k_i = c1i l0^2 - m g L, J0 = JT + m L^2.

    Example:
        >>> from exurotor.machines.centrifuge import LoadCentrifugeModel
        >>> w1, w2 = CentrifugeCriticalSpeeds(LoadCentrifugeModel("centrifuge"))
        >>> round(w1, 2), round(w2, 2)
        (64.94, 71.34)
    """
    J0, k1, k2 = _TiltStiffness(model, isotropic)
    JP = model.polarInertia
    a2, a1, a0 = J0 ** 2 - JP ** 2, -J0 * (k1 + k2), k1 * k2
    disc = a1 * a1 - 4 * a2 * a0
    if disc < 0 or a2 <= 0:
        raise NumericalError(f"CentrifugeCriticalSpeeds: no real critical speeds (discriminant {disc:.6g})")
    X = sorted([(-a1 - math.sqrt(disc)) / (2 * a2), (-a1 + math.sqrt(disc)) / (2 * a2)])
    if X[0] <= 0:
        raise NumericalError(f"CentrifugeCriticalSpeeds: non-positive w^2 = {X[0]:.6g}")
    return math.sqrt(X[0]), math.sqrt(X[1])


def FullRates(tau, state, par, form, omegaYSq=None, u1=None, speed=None):
    """Right-hand side of the full dimensionless equations.

    Args:
        tau: dimensionless time.
        state: non-ideal [x, x', y, y', phi, W]; ideal [x, x', y, y'].
        par: :class:`AveragedRotorParameters` (its omega0Sq is w_x^2; kappa is ignored, ``form`` rules).
        form: 'perAxis' or 'radial'.
        omegaYSq: w_y^2 (default w_x^2).
        u1: callable u1(tau) for the non-ideal source.
        speed: ideal source: callable tau -> (phi, W, W').
    """
    x, vx, y, vy = state[0], state[1], state[2], state[3]
    wy2 = par.omega0Sq if omegaYSq is None else omegaYSq
    if form == "perAxis":
        kx, ky, cx, cy = x * x * x, y * y * y, vx * vx * vx, vy * vy * vy
    else:
        r2, v2 = x * x + y * y, vx * vx + vy * vy
        kx, ky, cx, cy = r2 * x, r2 * y, v2 * vx, v2 * vy
    if speed is not None:
        phi, W, dW = speed(tau)
    else:
        phi, W = state[4], state[5]
    sp, cp = math.sin(phi), math.cos(phi)
    q = par.q
    Fx = -par.j * W * vy - par.omega0Sq * x - par.mu1 * vx - par.mu3 * cx - par.C3 * kx + q * W * W * cp
    Fy = par.j * W * vx - wy2 * y - par.mu1 * vy - par.mu3 * cy - par.C3 * ky + q * W * W * sp
    if speed is None:
        M = par.chi * (u1(tau) - W)
        dW = (M + q * (sp * Fx - cp * Fy)) / (par.inertia - q * q)
        return [vx, Fx + q * sp * dW, vy, Fy - q * cp * dW, W, dW]
    return [vx, Fx + q * sp * dW, vy, Fy - q * cp * dW]


@dataclass
class Passage:
    """Time history of a run (full or averaged equations), dimensionless.

    Attributes:
        tau: times.
        amplitude: sqrt(x^2 + y^2) (full) or a (averaged).
        envelope: running maximum of the amplitude over one revolution (full), a (averaged).
        speed: W(tau).
        controlParameter: u1(tau) (W for an ideal source).
        x, y: the coordinates (full runs; None for averaged runs).
        kind: 'full' or 'averaged'.
        source: 'ideal' or 'nonIdeal'.
    """
    tau: np.ndarray
    amplitude: np.ndarray
    envelope: np.ndarray
    speed: np.ndarray
    controlParameter: np.ndarray
    x: np.ndarray = None
    y: np.ndarray = None
    kind: str = "full"
    source: str = "nonIdeal"


def _Ramp(start, rate):
    return lambda tau: start + rate * tau


def _SampleTimes(tauEnd, sampleStep):
    """Output times 0, sampleStep, ... <= tauEnd."""
    tEval = np.arange(0.0, tauEnd + 0.5 * sampleStep, sampleStep)
    return tEval[tEval <= tauEnd]


def _RunSetup(where, par, tauEnd, source, rate, sampleStep, u1Start):
    """Checked (tauEnd, rate, output times, u1Start, u1 ramp) of a passage; the last two None for 'ideal'."""
    if not isinstance(par, AveragedRotorParameters):
        raise InputError(f"{where}: par = {par!r}: must be an AveragedRotorParameters")
    tauEnd = CheckPositive("tauEnd", tauEnd, where=where)
    CheckChoice("source", source, ("ideal", "nonIdeal"), where=where)
    rate = CheckFinite("rate", rate, where=where)
    sampleStep = CheckPositive("sampleStep", sampleStep, where=where)
    u1s = u1 = None
    if source == "nonIdeal":
        if par.ideal:
            raise InputError(f"{where}: source = 'nonIdeal' needs a finite chi")
        u1s = CheckFinite("u1Start", u1Start, where=where)
        u1 = _Ramp(u1s, rate)
    return tauEnd, rate, _SampleTimes(tauEnd, sampleStep), u1s, u1


def WhirlState(a, psi, W):
    """Full-equation state [x, x', y, y'] of the forward whirl x = a cos(phi + psi), y = a sin(phi + psi) at phi = 0.

    Args:
        a: amplitude (-).
        psi: phase behind the unbalance (rad).
        W: spin speed (-).

    Example:
        >>> WhirlState(0.5, 0.0, 1.0)
        [0.5, -0.0, 0.0, 0.5]
    """
    return [a * math.cos(psi), -a * W * math.sin(psi), a * math.sin(psi), a * W * math.cos(psi)]


def StationaryStart(par, u1=None, W=None):
    """Stable stationary whirl (a, psi, W) of the averaged model with the smallest amplitude.

    Give ``W`` (ideal source) or ``u1`` (non-ideal source).
    """
    if (u1 is None) == (W is None):
        raise InputError("StationaryStart: give exactly one of u1 and W")
    if W is not None:
        W = CheckPositive("W", W, where="StationaryStart")
        amps = AmplitudesAtSpeed(W, par)
        Gs = FrequencyResponseDerivatives(amps ** 2, W, par)[1]
        st = amps[Gs > 0]
        if len(st) == 0:
            raise NumericalError(f"StationaryStart: no stable stationary whirl at W = {W}")
        a = float(st[0])
        return a, float(Phase(a, W, par)), W
    u1 = CheckPositive("u1", u1, where="StationaryStart")
    frc = FrequencyResponseCurve(par, nPoints=2000, speedRange=(1e-3, max(3.0, 2 * u1)))
    g = frc.controlParameter - u1
    cand = []
    for k in np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) <= 0)[0]:
        if frc.stableNonIdeal[k] or frc.stableNonIdeal[k + 1]:
            t = g[k] / (g[k] - g[k + 1]) if g[k] != g[k + 1] else 0.0
            a = frc.amplitude[k] + t * (frc.amplitude[k + 1] - frc.amplitude[k])
            Wk = frc.speed[k] + t * (frc.speed[k + 1] - frc.speed[k])
            cand.append((a, Wk))
    if not cand:
        raise NumericalError(f"StationaryStart: no stable stationary whirl at u1 = {u1}")
    a, Wk = min(cand)
    # polish on the exact response at this speed
    amps = AmplitudesAtSpeed(Wk, par)
    a = float(amps[np.argmin(np.abs(amps - a))])
    return a, float(Phase(a, Wk, par)), float(Wk)


def _SamplesPerRevolution(tau, speed):
    """Samples of the uniform time grid ``tau`` in one revolution at the median speed (at least 3)."""
    dt = tau[1] - tau[0] if len(tau) > 1 else 1.0
    return max(3, int(round(2 * math.pi / max(np.median(speed), 1e-3) / dt)))


def RevolutionEnvelope(amplitude, tau, speed):
    """Running maximum of ``amplitude`` over one revolution (window at the median speed).

    Args:
        amplitude: samples on the uniform dimensionless time grid ``tau``.
        tau: times (-), uniformly spaced.
        speed: W(tau) (-).

    Example:
        >>> tau = np.arange(0.0, 20.0, 0.1)
        >>> env = RevolutionEnvelope(np.abs(np.sin(tau)), tau, np.ones_like(tau))
        >>> bool(env.min() > 0.99)
        True
    """
    if len(tau) < 3:
        return amplitude.copy()
    from scipy.ndimage import maximum_filter1d   # lazy: keep the module import cheap
    return maximum_filter1d(amplitude, size=_SamplesPerRevolution(tau, speed), mode="nearest")


def _Solve(fun, span, y0, tEval, rtol, atol, maxStep, method="DOP853"):
    from scipy.integrate import solve_ivp
    sol = solve_ivp(fun, span, y0, method=method, t_eval=tEval, rtol=rtol, atol=atol, max_step=maxStep)
    if not sol.success:
        raise NumericalError(f"solve_ivp failed: {sol.message}")
    if not np.all(np.isfinite(sol.y)):
        raise NumericalError("solve_ivp returned non-finite values")
    return sol


def SimulateFull(par, tauEnd, form="perAxis", source="nonIdeal", u1Start=None, rate=0.0, speedStart=None,
                 omegaYSq=None, initial=None, sampleStep=0.25, rtol=1e-8, atol=1e-10):
    """Integrate the full dimensionless equations.

    Args:
        par: :class:`AveragedRotorParameters` (omega0Sq = w_x^2; chi for the non-ideal source).
        tauEnd: end time (-), > 0.
        form: 'perAxis' or 'radial'.
        source: 'nonIdeal' (u1(tau) = u1Start + rate tau) or 'ideal' (W(tau) = speedStart + rate tau).
        u1Start, speedStart: start values.
        rate: nu = du1/dtau or dW/dtau (e.g. +-0.00025).
        omegaYSq: w_y^2 for the anisotropic support (default w_x^2).
        initial: state at tau = 0 ([x, x', y, y', phi, W] or [x, x', y, y']); default: the stable
            stationary averaged whirl at the start value with the smallest amplitude.
        sampleStep: output spacing (-).
        rtol, atol: solver tolerances.

    Returns:
        :class:`Passage`.
    """
    w = "SimulateFull"
    CheckChoice("form", form, ("perAxis", "radial"), where=w)
    tauEnd, rate, tEval, u1s, u1 = _RunSetup(w, par, tauEnd, source, rate, sampleStep, u1Start)
    if source == "nonIdeal":
        if initial is None:
            a, psi, W0 = StationaryStart(par, u1=u1s)
            initial = WhirlState(a, psi, W0) + [0.0, W0]
        fun = lambda t, s: FullRates(t, s, par, form, omegaYSq, u1=u1)  # noqa: E731
        sol = _Solve(fun, (0.0, tauEnd), initial, tEval, rtol, atol, 0.5)
        x, y, W = sol.y[0], sol.y[2], sol.y[5]
        u1v = u1(sol.t)
    else:
        W0 = CheckPositive("speedStart", speedStart, where=w)

        def speed(t):
            return W0 * t + 0.5 * rate * t * t, W0 + rate * t, rate

        if initial is None:
            a, psi, _ = StationaryStart(par, W=W0)
            initial = WhirlState(a, psi, W0)
        fun = lambda t, s: FullRates(t, s, par, form, omegaYSq, speed=speed)  # noqa: E731
        sol = _Solve(fun, (0.0, tauEnd), initial, tEval, rtol, atol, 0.5)
        x, y = sol.y[0], sol.y[2]
        W = W0 + rate * sol.t
        u1v = W.copy()
    amp = np.hypot(x, y)
    return Passage(tau=sol.t, amplitude=amp, envelope=RevolutionEnvelope(amp, sol.t, W), speed=W, controlParameter=u1v,
                   x=x, y=y, kind="full", source=source)


def SimulateAveraged(par, tauEnd, source="nonIdeal", u1Start=None, rate=0.0, speedStart=None, initial=None,
                     sampleStep=0.25, rtol=1e-9, atol=1e-12):
    """Integrate the averaged equations (u = a cos psi, v = a sin psi, W) on the same ramp as SimulateFull.

    LSODA: the speed equation is mildly stiff (rate chi / I ~ 50 for chi = 1, I = 0.021).

    ``initial`` is (a, psi, W) (non-ideal) or (a, psi); default the stable stationary start.
    """
    w = "SimulateAveraged"
    tauEnd, rate, tEval, u1s, u1 = _RunSetup(w, par, tauEnd, source, rate, sampleStep, u1Start)
    if source == "nonIdeal":
        a, psi, W0 = initial if initial is not None else StationaryStart(par, u1=u1s)

        def fun(t, s):
            return list(AveragedCartesianRates(s[0], s[1], s[2], par, u1=u1(t)))

        sol = _Solve(fun, (0.0, tauEnd), [a * math.cos(psi), a * math.sin(psi), W0], tEval, rtol, atol, 5.0,
                     method="LSODA")
        W = sol.y[2]
        u1v = u1(sol.t)
    else:
        W0 = CheckPositive("speedStart", speedStart, where=w)
        a, psi = initial if initial is not None else StationaryStart(par, W=W0)[:2]

        def fun(t, s):
            return list(AveragedCartesianRates(s[0], s[1], W0 + rate * t, par)[:2])

        sol = _Solve(fun, (0.0, tauEnd), [a * math.cos(psi), a * math.sin(psi)], tEval, rtol, atol, 5.0,
                     method="LSODA")
        W = W0 + rate * sol.t
        u1v = W.copy()
    amp = np.hypot(sol.y[0], sol.y[1])
    return Passage(tau=sol.t, amplitude=amp, envelope=amp.copy(), speed=W, controlParameter=u1v, kind="averaged",
                   source=source)


def StationaryAmplitudeFull(par, speed, form="radial", tauEnd=600.0, omegaYSq=None, perturbation=0.0,
                            rtol=1e-11, atol=1e-13):
    """Steady whirl amplitude of the full equations at constant speed (ideal source).

    Starts on the averaged stationary whirl (optionally scaled by 1 + perturbation), integrates to
    ``tauEnd`` and returns the forward-whirl amplitude |<(x + i y) e^{-i phi}>| averaged over the last
    10 revolutions, and the max of sqrt(x^2 + y^2) there.

    Returns:
        (forwardAmplitude, maxRadius).
    """
    W = CheckPositive("speed", speed, where="StationaryAmplitudeFull")
    a, psi, _ = StationaryStart(par, W=W)
    a0 = a * (1.0 + CheckFinite("perturbation", perturbation, where="StationaryAmplitudeFull"))
    init = WhirlState(a0, psi, W)
    T = 2 * math.pi / W
    tEval = np.linspace(tauEnd - 10 * T, tauEnd, 2001)

    def speedFun(t):
        return W * t, W, 0.0

    sol = _Solve(lambda t, s: FullRates(t, s, par, form, omegaYSq, speed=speedFun), (0.0, tauEnd), init, tEval,
                 rtol, atol, 0.5)
    z = (sol.y[0] + 1j * sol.y[2]) * np.exp(-1j * W * sol.t)
    return float(abs(np.mean(z[:-1]))), float(np.max(np.hypot(sol.y[0], sol.y[2])))


def PassageSummary(passage):
    """Key numbers of a passage: aMax, OmegaAtMax, u1AtMax, u1AtJump, OmegaAtJump.

    The jump is where the smoothed envelope changes fastest (largest |d envelope / d tau|, averaged over
    one revolution).
    """
    if not isinstance(passage, Passage):
        raise InputError(f"PassageSummary: passage = {passage!r}: must be a Passage")
    from scipy.ndimage import uniform_filter1d
    env = passage.envelope
    k = int(np.argmax(env))
    tau = passage.tau
    sm = uniform_filter1d(env, size=_SamplesPerRevolution(tau, passage.speed), mode="nearest")
    d = np.gradient(sm, tau)
    kj = int(np.argmax(np.abs(d)))
    return {"aMax": float(env[k]), "OmegaAtMax": float(passage.speed[k]), "u1AtMax": float(passage.controlParameter[k]),
            "u1AtJump": float(passage.controlParameter[kj]), "OmegaAtJump": float(passage.speed[kj])}


@dataclass
class ThresholdConvention:
    """The ideal-source threshold under one reading of the paper's dimensionless form.

    Attributes:
        reading: what the time scale p and the equations contain.
        timeScale: p (1/s). gravityInEquations: the tilt equations keep -m g L.
        omega0Sq: the resulting w0^2 = k_eq / (J0 p^2) (-). mu3Star: mu3 at which the region vanishes (-).
    """
    reading: str
    timeScale: float
    gravityInEquations: bool
    omega0Sq: float
    mu3Star: float


def IdealThresholdConventions(model, par, fixedTimeScale=65.0):
    """mu3* of the ideal source for the readings of the paper's Appendix A and its time scale.

    The paper's dimensionless mu1, mu3, C3 are printed numbers, so a convention enters only through
    w0^2 = k_eq / (J0 p^2): the critical speeds 64.94 / 71.34 1/s need gravity in the natural frequency
    (eq. (34)), while Appendix A neglects the gravity moments in the equations; the anisotropic example
    scales time by 65 1/s.

    Args:
        model: CentrifugeModel (dimensional). par: AveragedRotorParameters (the study's model; its
            omega0Sq is replaced). fixedTimeScale: the paper's rounded time scale (1/s).

    Returns:
        list of ThresholdConvention.
    """
    from .averaging import IdealInstabilityThreshold
    m = model
    J0 = m.hingeInertia
    kc = m.stiffnessX * m.supportHeight ** 2
    g = m.mass * m.gravity * m.diskHeight
    pg, p0 = math.sqrt((kc - g) / J0), math.sqrt(kc / J0)
    readings = [
        ("p with gravity, gravity in the equations (this model)", pg, True),
        ("p with gravity (eq. (34), omega1 = 64.94 1/s), gravity moments neglected in the equations (Appendix A)",
         pg, False),
        ("p without gravity, gravity in the equations", p0, True),
        (f"p = {fixedTimeScale:g} 1/s (the anisotropic example), gravity in the equations", fixedTimeScale, True),
        (f"p = {fixedTimeScale:g} 1/s, gravity moments neglected in the equations", fixedTimeScale, False),
    ]
    out = []
    for text, p, grav in readings:
        w0 = ((kc - g) if grav else kc) / (J0 * p ** 2)
        out.append(ThresholdConvention(reading=text, timeScale=p, gravityInEquations=grav, omega0Sq=w0,
                                       mu3Star=float(IdealInstabilityThreshold(par.With(omega0Sq=w0)))))
    return out
