"""Transient film (exurotor.reynolds.transient) against the static and the perturbation solvers.

Coarse 36 x 12 grids: both references are computed on the same grid, so the comparison measures the
time integration, not the spatial discretisation.
"""

import numpy as np
import pytest

from exurotor.builders.transientfilm import PredictedJournalState
from exurotor.errors import InputError, NumericalError
from exurotor.reynolds.geometry import GasBearing
from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.perturbation import DynamicCoefficients
from exurotor.reynolds.static import SolveStatic
from exurotor.reynolds.transient import TransientFilm
from exurotor.units import RpmToRadPerS

from pathlib import Path

MODELS = Path(__file__).resolve().parents[2] / "models"
SPEED = RpmToRadPerS(20000.0)


def PlainBearing():
    return GasBearing(radius=0.02, length=0.04, clearance=25e-6)


def HarmonicImpedance(film, position, speed, frequency, amplitude, direction, stepsPerPeriod=64, periods=10):
    """Column `direction` of Z = -dF/dX from the steady-periodic force of X = X0 + a cos(w t) e_direction."""
    film.Start(position, speed)
    e = np.zeros(2)
    e[direction] = 1.0
    dt = 2.0 * np.pi / frequency / stepsPerPeriod
    acc = np.zeros(2, dtype=complex)
    for k in range(1, stepsPerPeriod * periods + 1):
        t = k * dt
        f = film.Advance(dt, position + amplitude * np.cos(frequency * t) * e,
                         -amplitude * frequency * np.sin(frequency * t) * e, speed)
        if k > stepsPerPeriod * (periods - 1):        # last period: Fourier coefficient of the force
            acc += f * np.exp(-1j * frequency * t)
    return -2.0 * acc / stepsPerPeriod / amplitude


def test_steady_state_is_the_static_solution_plain():
    b = PlainBearing()
    film = TransientFilm(b, grid="coarse")
    film.Start((0.0, -5e-6), SPEED)
    target = np.array([3e-6, -8e-6])
    dt = 2.0 * np.pi / SPEED / 64
    for _ in range(300):                              # hold at the new position: the film relaxes
        f = film.Advance(dt, target, (0.0, 0.0), SPEED)
    ref = SolveStatic(b, target, SPEED, film.grid).force
    assert np.linalg.norm(f - ref) <= 1e-6 * np.linalg.norm(ref)
    assert film.time == pytest.approx(300 * dt)
    assert film.eccentricityRatio == pytest.approx(np.hypot(*target) / b.clearance)


def test_steady_state_is_the_static_solution_injected_with_other_gaps():
    b = LoadGasBearing(MODELS / "gas_bearing.toml")
    film = TransientFilm(b, grid="coarse")
    film.Start((0.0, -5e-6), 0.0)
    gaps = b.InjectorGaps((3.0, -2.0))                 # actuator inputs in V -> gaps
    dt = 2e-5
    for _ in range(300):
        f = film.Advance(dt, (0.0, -5e-6), (0.0, 0.0), 0.0, gaps=gaps)
    ref = SolveStatic(b, (0.0, -5e-6), 0.0, film.grid, inputs=(3.0, -2.0)).force
    assert np.linalg.norm(f - ref) <= 1e-6 * np.linalg.norm(ref)


@pytest.mark.parametrize("ratio", [0.5, 2.0])
def test_impedance_equals_perturbation(ratio):
    """1 % of |Z| (the V&V requirement); a flipped squeeze sign turns the damping negative (error >> 1),
    a wrong rotation direction flips the cross-coupling (error ~ 2 on the off-diagonal term)."""
    b = PlainBearing()
    film = TransientFilm(b, grid="coarse")
    pos = np.array([0.0, -10e-6])
    w = ratio * SPEED
    zx = HarmonicImpedance(film, pos, SPEED, w, 0.01 * b.clearance, 0)
    ref = DynamicCoefficients(SolveStatic(b, pos, SPEED, film.grid), [w]).impedance[0][:, 0]
    assert np.all(np.abs(zx - ref) <= 1e-2 * np.abs(ref))
    assert zx[0].imag > 0                               # direct damping positive


def test_sensitivity_matches_finite_differences():
    b = PlainBearing()
    film = TransientFilm(b, grid="coarse", tolerance=1e-13)     # tight: the finite differences need it
    pos, vel = np.array([1e-6, -8e-6]), np.array([0.01, -0.02])
    film.Start((0.0, -8e-6), SPEED)
    dt = 1e-5
    film.Advance(dt, pos, vel, SPEED)                  # commit: the reference step
    film.Advance(dt, pos + [2e-7, 0], vel + [0.0, 0.01], SPEED, commit=False)
    dFdX, dFdV = film.Sensitivity(tolerance=1e-10)
    hX, hV = 1e-9, 1e-4
    for j in range(2):
        e = np.zeros(2)
        e[j] = 1.0
        p0 = pos + [2e-7, 0]
        v0 = vel + [0.0, 0.01]
        fdX = (film.Advance(dt, p0 + hX * e, v0, SPEED, commit=False)
               - film.Advance(dt, p0 - hX * e, v0, SPEED, commit=False)) / (2 * hX)
        fdV = (film.Advance(dt, p0, v0 + hV * e, SPEED, commit=False)
               - film.Advance(dt, p0, v0 - hV * e, SPEED, commit=False)) / (2 * hV)
        assert np.allclose(dFdX[:, j], fdX, rtol=1e-5, atol=1e-6 * np.abs(dFdX).max())
        assert np.allclose(dFdV[:, j], fdV, rtol=1e-5, atol=1e-6 * np.abs(dFdV).max())
    assert dFdV[0, 0] < 0 and dFdV[1, 1] < 0             # squeeze film damps: F = -D v


def WhirlOrbit(bearing, k, dt, amplitude):
    """Journal position (m) and velocity (m/s) at step k of a forward whirl at half the spin speed, radius
    amplitude x C, around (0, -0.3 C)."""
    w, a, t = 0.5 * SPEED, amplitude * bearing.clearance, k * dt
    pos = np.array([0.0, -0.3 * bearing.clearance]) + a * np.array([np.cos(w * t) - 1.0, np.sin(w * t)])
    return pos, a * w * np.array([-np.sin(w * t), np.cos(w * t)])


@pytest.mark.parametrize("amplitude", [0.05, 0.3])
def test_linear_commit_is_the_newton_step_along_a_whirl_orbit(amplitude):
    """The linearised coupling's film (trial step at the predicted journal state, Sensitivity, CommitLinearised
    at the actual state) against Newton steps at the actual states (tolerance 1e-12), over two whirl periods
    at 64 steps per revolution. Newton at the default tolerance 1e-6 is 3.8e-5 / 1.4e-5 of the dynamic force
    off the reference on these orbits; the linear commit adds the error of the extrapolated sensitivities:
    bound 2e-4. A commit without the correction (the film left at the predicted state) is 5e-3 / 3e-3 off,
    a correction of the wrong sign twice that."""
    b = PlainBearing()
    dt = 2.0 * np.pi / SPEED / 64
    ref = TransientFilm(b, grid="coarse", tolerance=1e-12)
    lin = TransientFilm(b, grid="coarse")
    f0 = ref.Start(WhirlOrbit(b, 0, dt, amplitude)[0], SPEED)
    lin.Start(WhirlOrbit(b, 0, dt, amplitude)[0], SPEED)
    err, dyn = 0.0, 0.0
    vOld = None
    for k in range(1, 129):
        pos, vel = WhirlOrbit(b, k - 1, dt, amplitude)
        acc = (vel - vOld) / dt if vOld is not None else np.zeros(2)
        vOld = vel
        lin.Advance(dt, *PredictedJournalState(pos, vel, acc, dt), SPEED, commit=False)
        lin.Sensitivity()
        fLin = lin.CommitLinearised(*WhirlOrbit(b, k, dt, amplitude))
        fRef = ref.Advance(dt, *WhirlOrbit(b, k, dt, amplitude), SPEED)
        err, dyn = max(err, np.abs(fLin - fRef).max()), max(dyn, np.abs(fRef - f0).max())
    assert err < 2e-4 * dyn
    assert lin.stats["linearCommits"] == 128                      # every step took the linear path ...
    assert lin.stats["sensitivityRefinements"] < 0.6 * 128        # ... and the sensitivities were reused


def test_linear_commit_far_from_the_prediction_is_a_newton_step():
    b = PlainBearing()
    lin, ref = TransientFilm(b, grid="coarse"), TransientFilm(b, grid="coarse")
    for f in (lin, ref):
        f.Start((0.0, -5e-6), SPEED)
    lin.Advance(1e-5, (0.0, -5e-6), (0.0, 0.0), SPEED, commit=False)
    lin.Sensitivity()
    far = (2e-6, -5e-6), (0.2, 0.0)                              # 0.08 C and 0.2 m/s from the prediction
    f = lin.CommitLinearised(*far)
    assert lin.stats["linearCommits"] == 0
    assert np.allclose(f, ref.Advance(1e-5, *far, SPEED), rtol=1e-5)   # two Newton solves at tolerance 1e-6
    assert lin.time == ref.time == 1e-5
    with pytest.raises(InputError, match="CommitLinearised"):      # nothing uncommitted left to commit
        lin.CommitLinearised(*far)


def test_reused_sensitivities_stay_within_their_tolerance():
    """Sensitivity(tolerance=1e-2) extrapolates between refinements; along a 30 % C whirl orbit its derivatives
    stay within 1e-2 of refined ones (tolerance 1e-10) of a second film on the same steps."""
    b = PlainBearing()
    dt = 2.0 * np.pi / SPEED / 64
    kept, fresh = TransientFilm(b, grid="coarse"), TransientFilm(b, grid="coarse")
    for f in (kept, fresh):
        f.Start(WhirlOrbit(b, 0, dt, 0.3)[0], SPEED)
    worst = 0.0
    for k in range(1, 97):
        state = WhirlOrbit(b, k, dt, 0.3)
        derivatives = []
        for f, tol in ((kept, 1e-2), (fresh, 1e-10)):
            f.Advance(dt, *state, SPEED, commit=False)
            derivatives.append(np.hstack(f.Sensitivity(tolerance=tol)))
            f.Advance(dt, *state, SPEED)
        d, r = derivatives
        worst = max(worst, max(np.abs(d[:, j] - r[:, j]).max() / np.abs(r[:, j]).max() for j in range(4)))
    assert worst < 1e-2
    assert kept.stats["sensitivityRefinements"] < 0.7 * 96


def test_commit_false_keeps_the_state():
    film = TransientFilm(PlainBearing(), grid="coarse")
    f0 = film.Start((0.0, -5e-6), SPEED)
    film.Advance(1e-5, (1e-6, -5e-6), (0.1, 0.0), SPEED, commit=False)
    assert film.time == 0.0
    assert np.array_equal(film.force, f0)


def test_errors():
    film = TransientFilm(PlainBearing(), grid="coarse")
    with pytest.raises(InputError, match="Start"):
        film.Advance(1e-5, (0.0, 0.0), (0.0, 0.0), SPEED)
    with pytest.raises(InputError, match="eccentricity ratio"):
        film.Start((0.0, -25e-6), SPEED)
    film.Start((0.0, -5e-6), SPEED)
    with pytest.raises(InputError, match="dt"):
        film.Advance(0.0, (0.0, -5e-6), (0.0, 0.0), SPEED)
    with pytest.raises(NumericalError, match="eccentricity ratio 1.04"):
        film.Advance(1e-5, (0.0, -26e-6), (0.0, 0.0), SPEED)
    with pytest.raises(InputError, match="timeScheme"):
        TransientFilm(PlainBearing(), timeScheme="euler")


def test_start_with_other_gaps_is_their_static_solution():
    b = LoadGasBearing(MODELS / "gas_bearing.toml")
    film = TransientFilm(b, grid="coarse")
    f = film.Start((0.0, -5e-6), 0.0, gaps=b.InjectorGaps((10.0, 5.0)))
    ref = SolveStatic(b, (0.0, -5e-6), 0.0, film.grid, inputs=(10.0, 5.0)).force
    assert np.linalg.norm(f - ref) <= 1e-9 * np.linalg.norm(ref)


def test_harmonic_injector_gaps_give_the_active_force_coefficients():
    """Time-varying gaps feed the film as in the perturbation solver: the force of a small harmonic
    actuator input du cos(w t) is Re(B(w) du e^{iwt}) with B from ActiveForceCoefficients (1 %)."""
    from exurotor.reynolds.perturbation import ActiveForceCoefficients
    b = LoadGasBearing(MODELS / "gas_bearing.toml")
    film = TransientFilm(b, grid="coarse")
    pos, speed, w, du = np.array([0.0, -5e-6]), RpmToRadPerS(4000.0), 2.0 * np.pi * 300.0, 1.0
    ref = ActiveForceCoefficients(SolveStatic(b, pos, speed, film.grid), [w])[0][:, 0]   # N/V, input ux
    film.Start(pos, speed)
    n, periods = 64, 8
    dt = 2.0 * np.pi / w / n
    acc = np.zeros(2, dtype=complex)
    for k in range(1, n * periods + 1):
        t = k * dt
        f = film.Advance(dt, pos, (0.0, 0.0), speed, gaps=b.InjectorGaps((du * np.cos(w * t), 0.0)))
        if k > n * (periods - 1):
            acc += f * np.exp(-1j * w * t)
    got = 2.0 * acc / n / du
    assert np.all(np.abs(got - ref) <= 1e-2 * np.max(np.abs(ref)))
    assert abs(got[0]) > 0.5 * np.max(np.abs(ref))            # +ux pushes along x (the push-pull pair on x)
