"""The transient gas film (exurotor.reynolds.transient) against the static and the perturbation solvers.

* Steady state: the journal is moved from another position to the target and held; the film force
  relaxes to the static solution on the same grid (load and attitude angle within 1e-6 relative):
  a plain self-acting bearing at 20 000 rpm, the injection-fed bearing of models/gas_bearing.toml
  (0 rpm and 4000 rpm, with actuator inputs), and the bearing of the gas-bearing rig
  (models/gas_bearing_rig.toml: 18 um clearance, calibrated feed length) at its gravity equilibrium.
* Impedance: small harmonic journal motion (amplitude 1 % of the clearance, 64 time steps per
  period, trapezoidal rule), Fourier coefficient of the steady-periodic force, against
  K(w) + i w D(w) of the Lund perturbation on the same grid at whirl frequency ratios 0.25 ... 2
  (sub- and super-synchronous), plain and injection-fed; requirement 1 % of max |Z_ij|.
* Active force: a harmonic actuator input moves the injector gaps; the force's Fourier coefficient
  against B(w) of the perturbation solver (1 %).
* Time scheme: the shift of the linear whirl-onset speed of a rigid rotor (mass chosen neutrally
  stable at 20 000 rpm) caused by the time discretisation of the film at 64 steps per revolution,
  from the discrete impedance error (first-order perturbation of the neutral condition).
* Coarse preset (36 x 12) against the default grid (72 x 24): load and impedance.
"""

import math
from pathlib import Path

import numpy as np

from ..base import ValidationCase

__all__ = ["TITLE", "ValidationCases", "SteadyStateError", "ImpedanceError", "ActiveForceError", "WhirlOnsetShift",
           "STEADY_TOLERANCE", "IMPEDANCE_TOLERANCE", "WHIRL_RATIOS", "STEPS_PER_PERIOD", "AMPLITUDE"]

TITLE = "Transient gas film: steady state = static solution, impedance = Lund perturbation, time-scheme onset shift"

STEADY_TOLERANCE = 1e-6       # relative, load and attitude (issue #17)
IMPEDANCE_TOLERANCE = 1e-2    # max |Z_transient - Z_perturbation| / max |Z| (issue #17)
ONSET_TOLERANCE = 2e-3        # a tenth of the 2 % onset budget of the rotor study
COARSE_LOAD_TOLERANCE = 0.05  # the accuracy docs/transient_film.md states for the 36 x 12 preset
COARSE_IMPEDANCE_TOLERANCE = 0.05
WHIRL_RATIOS = (0.25, 0.5, 1.0, 1.5, 2.0)
STEPS_PER_PERIOD = 64
AMPLITUDE = 0.01              # of the clearance
SPEED_RPM = 20000.0
_MODELS = Path(__file__).resolve().parents[3] / "models"


def _Plain():
    from ...reynolds.validation import PlainBearing
    return PlainBearing(1.0)


def _Injected():
    from ...reynolds.modelfile import LoadGasBearing
    return LoadGasBearing(_MODELS / "gas_bearing.toml")


def SteadyStateError(bearing, position, speed, grid=None, inputs=None, holdTimeConstants=40.0):
    """Relative load and attitude errors of the relaxed transient film against the static solution.

    The film starts from the static solution at 0.6 x the target position turned by 20 deg, the
    journal moves there along a smooth (1 - cos) path in 5 film time constants sigma_1 =
    12 mu R^2/(p_a C^2) and is held for ``holdTimeConstants`` more; steps of sigma_1/25.

    Returns:
        (load error, attitude error, static solution); the attitude error is relative, or absolute in
        rad where the static attitude is below 1e-3 deg (an aerostatic bearing at 0 rpm: attitude 0).
    """
    from ...reynolds.static import SolveStatic
    from ...reynolds.transient import TransientFilm
    film = TransientFilm(bearing, grid=grid)
    target = np.asarray(position, float)
    c, s = math.cos(math.radians(20.0)), math.sin(math.radians(20.0))
    start = 0.6 * np.array([c * target[0] - s * target[1], s * target[0] + c * target[1]])
    gaps = bearing.InjectorGaps(inputs)
    film.Start(start, speed, gaps=gaps)
    tau = bearing.SqueezeNumber(1.0)
    dt = tau / 25.0
    nMove, nHold = 125, int(round(holdTimeConstants * 25))
    for k in range(1, nMove + nHold + 1):
        u = min(k / nMove, 1.0)
        shape = 0.5 * (1.0 - math.cos(math.pi * u))
        rate = 0.5 * math.pi * math.sin(math.pi * u) / (nMove * dt) if k < nMove else 0.0
        f = film.Advance(dt, start + shape * (target - start), rate * (target - start), speed, gaps=gaps)
    ref = SolveStatic(bearing, target, speed, film.grid, inputs=inputs)
    wT, wS = np.hypot(*f), ref.loadCapacity
    e, load = target, -f
    att = math.degrees(math.acos(max(-1.0, min(1.0, float(e @ load) / (np.linalg.norm(e) * np.linalg.norm(load))))))
    dAtt = abs(att - ref.attitudeAngle)
    eAtt = dAtt / ref.attitudeAngle if ref.attitudeAngle > 1e-3 else math.radians(dAtt)
    return abs(wT - wS) / wS, eAtt, ref


def ImpedanceError(bearing, position, speed, ratio, grid=None, stepsPerPeriod=STEPS_PER_PERIOD,
                   amplitude=AMPLITUDE, timeScheme="trapezoidal", periods=10):
    """max |Z_transient - Z_perturbation| / max |Z_perturbation| at the whirl frequency ratio * speed.

    Returns:
        (relative error, Z_transient, Z_perturbation), Z 2x2 complex (N/m).
    """
    from ...reynolds.perturbation import DynamicCoefficients
    from ...reynolds.static import SolveStatic
    from ...reynolds.transient import TransientFilm
    from ...reynolds.transientimpedance import HarmonicImpedance
    film = TransientFilm(bearing, grid=grid, timeScheme=timeScheme)
    w = ratio * speed
    zt = HarmonicImpedance(film, position, speed, w, amplitude * bearing.clearance, stepsPerPeriod, periods)
    zp = DynamicCoefficients(SolveStatic(bearing, position, speed, film.grid), [w]).impedance[0]
    return float(np.max(np.abs(zt - zp)) / np.max(np.abs(zp))), zt, zp


def ActiveForceError(bearing, position, speed, frequency, grid=None, stepsPerPeriod=STEPS_PER_PERIOD, periods=8,
                     amplitude=1.0):
    """max_i |B_transient - B_perturbation| / max |B| for a harmonic input u_0 = amplitude cos(w t).

    The injector gaps follow the actuator map (gap_k = g_k + gapPerInput inputMap[k, 0] u_0); B (N per
    unit input) from the Fourier coefficient of the force over the last period, against
    :func:`~exurotor.reynolds.perturbation.ActiveForceCoefficients` on the same grid.

    Returns:
        (relative error, B_transient (2,), B_perturbation (2,)) complex.
    """
    from ...reynolds.perturbation import ActiveForceCoefficients
    from ...reynolds.static import SolveStatic
    from ...reynolds.transient import TransientFilm
    film = TransientFilm(bearing, grid=grid)
    ref = ActiveForceCoefficients(SolveStatic(bearing, position, speed, film.grid), [frequency])[0][:, 0]
    film.Start(position, speed)
    dt = 2.0 * math.pi / frequency / stepsPerPeriod
    u = np.zeros(bearing.nInputs)
    acc = np.zeros(2, dtype=complex)
    for k in range(1, stepsPerPeriod * periods + 1):
        t = k * dt
        u[0] = amplitude * math.cos(frequency * t)
        f = film.Advance(dt, position, (0.0, 0.0), speed, gaps=bearing.InjectorGaps(u))
        if k > stepsPerPeriod * (periods - 1):
            acc += f * np.exp(-1j * frequency * t)
    got = 2.0 * acc / stepsPerPeriod / amplitude
    return float(np.max(np.abs(got - ref)) / np.max(np.abs(ref))), got, ref


def WhirlOnsetShift(bearing, position, speed, timeScheme="trapezoidal", stepsPerRevolution=64, grid=None,
                    amplitude=1e-3):
    """Relative shift of the linear whirl-onset speed caused by the film's time discretisation.

    A rigid point mass m on the film (at the fixed journal position) is neutral at ``speed`` when
    det(Z(w; Omega) - m w^2 I) = 0 for a real whirl frequency w: solved for (w, m) with the
    perturbation impedance. The transient film at ``stepsPerRevolution`` steps per revolution
    sees Z + dZ (identified at amplitude ``amplitude`` x C, small enough to be linear); to first
    order the neutral point moves by (dw, dOmega) with g_w dw + g_Omega dOmega = -tr(adj(M) dZ),
    g = det(M), M = Z - m w^2 I.

    Returns:
        dict: onsetShift (dOmega/Omega), whirlRatio (w/Omega), mass (kg), stepsPerWhirlPeriod,
        impedanceError (max |dZ| / max |Z|).
    """
    from scipy.optimize import fsolve
    from ...reynolds.perturbation import DynamicCoefficients
    from ...reynolds.static import SolveStatic
    from ...reynolds.transient import TransientFilm
    from ...reynolds.transientimpedance import HarmonicImpedance
    film = TransientFilm(bearing, grid=grid, timeScheme=timeScheme)
    statics = {}

    def Z(w, om):
        if om not in statics:
            statics[om] = SolveStatic(bearing, position, om, film.grid)
        return DynamicCoefficients(statics[om], [w]).impedance[0]

    def G(w, om, m):
        return np.linalg.det(Z(w, om) - m * w * w * np.eye(2))

    z0 = Z(0.5 * speed, speed)
    scale = np.linalg.det(z0).real

    def Neutral(v):
        g = G(v[0] * speed, speed, v[1] * z0[0, 0].real / (0.25 * speed ** 2)) / scale
        return [g.real, g.imag]
    sol, info, ok, msg = fsolve(Neutral, [0.5, 1.0], full_output=True)
    if ok != 1:
        from ...errors import ConvergenceError
        raise ConvergenceError(f"WhirlOnsetShift: no neutral whirl found ({msg})")
    w0, m = sol[0] * speed, sol[1] * z0[0, 0].real / (0.25 * speed ** 2)
    M = Z(w0, speed) - m * w0 * w0 * np.eye(2)
    adj = np.array([[M[1, 1], -M[0, 1]], [-M[1, 0], M[0, 0]]])
    h = 1e-4
    gw = (G(w0 * (1 + h), speed, m) - G(w0 * (1 - h), speed, m)) / (2 * h * w0)
    go = (G(w0, speed * (1 + h), m) - G(w0, speed * (1 - h), m)) / (2 * h * speed)
    n = int(round(stepsPerRevolution * speed / w0))
    zt = HarmonicImpedance(film, position, speed, w0, amplitude * bearing.clearance, n, 8)
    zp = M + m * w0 * w0 * np.eye(2)
    dg = np.trace(adj @ (zt - zp))
    dw, dOm = np.linalg.solve(np.array([[gw.real, go.real], [gw.imag, go.imag]]), [-dg.real, -dg.imag])
    return {"onsetShift": float(dOm / speed), "whirlFrequencyShift": float(dw / w0), "whirlRatio": float(w0 / speed),
            "mass": float(m), "stepsPerWhirlPeriod": n,
            "impedanceError": float(np.max(np.abs(zt - zp)) / np.max(np.abs(zp)))}


def _Rig():
    """The rig's bearing (clearance and calibrated feed length of the rig file) and its gravity load."""
    from ...machines.gasbearingrig import LoadGasBearingRig
    from ...reynolds.grid import Grid
    rig = LoadGasBearingRig(_MODELS / "gas_bearing_rig.toml", grid=Grid(24, 8))   # coarse: only the bearing is used
    return rig.bearing, np.asarray(rig.staticLoad, float)


def _SteadyCases(quick):
    from ...reynolds.static import EquilibriumPosition
    from ...units import RpmToRadPerS
    V = ValidationCase
    grid = "coarse" if quick else None
    gname = "36 x 12" if quick else "72 x 24"
    plain, inj = _Plain(), _Injected()
    cases = [("plain bearing, eps = 0.5, 20000 rpm", plain, (0.3 * plain.clearance, -0.4 * plain.clearance),
              RpmToRadPerS(SPEED_RPM), None),
             ("injection-fed bearing (gas_bearing.toml), eps = 0.4, 0 rpm, inputs (20, -10) V", inj,
              (0.0, -0.4 * inj.clearance), 0.0, (20.0, -10.0)),
             ("injection-fed bearing (gas_bearing.toml), eps = 0.3, 4000 rpm", inj,
              (0.2 * inj.clearance, -0.2236 * inj.clearance), RpmToRadPerS(4000.0), None)]
    if not quick:
        rigBearing, load = _Rig()
        eq = EquilibriumPosition(rigBearing, load, 0.0)
        cases.append((f"rig bearing (gas_bearing_rig.toml, C = 18 um) at its gravity equilibrium, eps = "
                      f"{eq.eccentricityRatio:.3f}, 0 rpm", rigBearing, eq.position, 0.0, None))
    out = []
    for label, b, pos, om, inputs in cases:
        eW, eA, ref = SteadyStateError(b, pos, om, grid=None if grid is None else _Grid(b, grid), inputs=inputs)
        note = (f"default grid {gname}; journal moved from 0.6 x the target turned by 20 deg and held 40 sigma_1; "
                "tolerance: issue #17")
        out.append(V(f"steady transient = static: load, {label}", eW, 0.0, STEADY_TOLERANCE, "second method", "-",
                     f"relative error against SolveStatic (W = {ref.loadCapacity:.4g} N); " + note))
        out.append(V(f"steady transient = static: attitude, {label}", eA, 0.0, STEADY_TOLERANCE, "second method", "-",
                     f"relative error against SolveStatic (attitude {ref.attitudeAngle:.4f} deg); " + note))
    return out


def _Grid(bearing, grid):
    from ...reynolds.transient import CoarseGrid
    return CoarseGrid(bearing) if grid == "coarse" else grid


def _ImpedanceCases(quick):
    from ...units import RpmToRadPerS
    V = ValidationCase
    plain, inj = _Plain(), _Injected()
    grid = "coarse" if quick else None
    ratios = (0.5, 2.0) if quick else WHIRL_RATIOS
    om = RpmToRadPerS(SPEED_RPM)
    out = []
    for label, b, pos, speed in (("plain bearing, eps = 0.3, 20000 rpm", plain, (0.0, -0.3 * plain.clearance), om),
                                 ("injection-fed bearing, eps = 0.3, 4000 rpm", inj, (0.0, -0.3 * inj.clearance),
                                  RpmToRadPerS(4000.0))):
        for r in ratios:
            err, zt, zp = ImpedanceError(b, pos, speed, r, grid=None if grid is None else _Grid(b, grid))
            out.append(V(f"impedance transient vs perturbation, {label}, w/Omega = {r:g}", err, 0.0, IMPEDANCE_TOLERANCE,
                         "second method", "-",
                         f"max_ij |Z_ij - Z_ij,Lund| / max |Z_ij| (max |Z| = {np.max(np.abs(zp)):.4g} N/m); amplitude "
                         f"{AMPLITUDE:g} C, {STEPS_PER_PERIOD} steps per whirl period, trapezoidal rule, last of 10 periods"))
    return out


def _ActiveForceCases(quick):
    from ...units import HzToRadPerS, RpmToRadPerS
    V = ValidationCase
    b = _Injected()
    grid = _Grid(b, "coarse") if quick else None
    out = []
    for hz in ((300.0,) if quick else (100.0, 300.0, 1000.0)):
        err, got, ref = ActiveForceError(b, (0.0, -0.2 * b.clearance), RpmToRadPerS(4000.0), HzToRadPerS(hz), grid=grid)
        out.append(V(f"active force from harmonic injector gaps vs perturbation B(w), injection-fed bearing, eps = 0.2, "
                     f"4000 rpm, {hz:g} Hz", err, 0.0, IMPEDANCE_TOLERANCE, "second method", "-",
                     f"max_i |B_i - B_i,Lund| / max |B_i| (|B_x| = {abs(ref[0]):.4g} N/V); input ux = 1 V, "
                     f"{STEPS_PER_PERIOD} steps per period, last of 8 periods"))
    return out


def _SchemeCases(quick):
    from ...units import RpmToRadPerS
    V = ValidationCase
    b = _Plain()
    pos = (0.0, -0.3 * b.clearance)
    out = []
    for scheme in ("trapezoidal", "bdf2"):
        r = WhirlOnsetShift(b, pos, RpmToRadPerS(SPEED_RPM), scheme, 64, grid=_Grid(b, "coarse"))
        out.append(V(f"whirl onset shift by the film time scheme '{scheme}', 64 steps per revolution", r["onsetShift"], 0.0,
                     ONSET_TOLERANCE, "second method", "-",
                     f"rigid point mass {r['mass']:.3g} kg neutral at 20000 rpm on the plain bearing at eps = 0.3 (coarse "
                     f"grid), whirl ratio {r['whirlRatio']:.3f}, {r['stepsPerWhirlPeriod']} steps per whirl period; "
                     f"reference: perturbation impedance; tolerance a tenth of the 2 % onset requirement"))
    return out


def _CoarseCases(quick):
    from ...reynolds.perturbation import DynamicCoefficients
    from ...reynolds.static import SolveStatic, DefaultGrid
    from ...reynolds.transient import CoarseGrid
    from ...units import RpmToRadPerS
    V = ValidationCase
    out = []
    for label, b, speed in (("plain bearing, eps = 0.3, 20000 rpm", _Plain(), RpmToRadPerS(SPEED_RPM)),
                            ("injection-fed bearing, eps = 0.3, 4000 rpm", _Injected(), RpmToRadPerS(4000.0))):
        pos = (0.0, -0.3 * b.clearance)
        sc, sd = SolveStatic(b, pos, speed, CoarseGrid(b)), SolveStatic(b, pos, speed, DefaultGrid(b))
        out.append(V(f"coarse preset 36 x 12 vs default 72 x 24: load, {label}", sc.loadCapacity, sd.loadCapacity,
                     COARSE_LOAD_TOLERANCE, "default grid", "N", "the accuracy stated for the coarse preset "
                     "(docs/transient_film.md)"))
        w = 0.5 * speed
        zc = DynamicCoefficients(sc, [w]).impedance[0]
        zd = DynamicCoefficients(sd, [w]).impedance[0]
        out.append(V(f"coarse preset 36 x 12 vs default 72 x 24: impedance at w = {w:.4g} rad/s, {label}",
                     float(np.max(np.abs(zc - zd)) / np.max(np.abs(zd))), 0.0, COARSE_IMPEDANCE_TOLERANCE, "default grid",
                     "-", "max_ij |dZ_ij| / max |Z_ij|; the accuracy stated for the coarse preset"))
    return out


def ValidationCases(quick=False):
    """Rows: steady state, impedance at five whirl ratios, active force of harmonic gaps, time-scheme onset
    shift, coarse preset."""
    return (_SteadyCases(quick) + _ImpedanceCases(quick) + _ActiveForceCases(quick) + _SchemeCases(quick)
            + _CoarseCases(quick))
