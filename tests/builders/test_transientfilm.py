"""The transient-film bearing connector (exurotor.builders.transientfilm).

Wiring and coupling are checked with a film of the TransientFilm interface whose force is linear,
F = -K x - D v: with it the implicit and linearised couplings must reproduce the same rotor on the built-in linear
bearing law (CreateStationConnector path of CreateRigidRotor) to the Newton tolerance, and the
explicit coupling only to its one-step lag. The real film is checked in the gas-whirl suite.
"""

import numpy as np
import pytest

import exudyn as exu

from exurotor.builders.rigid import CreateRigidRotor
from exurotor.builders.simulate import SimulateTime
from exurotor.builders.transientfilm import (CreateTransientGasBearing, FilmLimitError, RotorPointMarker,
                                            SimulateTransient)
from exurotor.errors import InputError
from exurotor.laws.linear import LinearBearingLaw
from exurotor.reynolds.geometry import GasBearing

KXX, KXY, KYY, CXX = 2.0e6, 4.0e5, 1.5e6, 300.0
Z = (-0.1, 0.1)
X0 = 5e-6     # initial journal offset (m), both bearings; at rest (a film's force depends on its state only)
BEARING = GasBearing(radius=0.02, length=0.04, clearance=25e-6)


class LinearFilm:
    """TransientFilm interface with F = -K x - D v (no film dynamics); no CommitLinearised: the linearised
    coupling commits it by Advance."""

    def __init__(self):
        self.K = np.array([[KXX, KXY], [-KXY, KYY]])
        self.D = np.eye(2) * CXX
        self.time, self.force = 0.0, np.zeros(2)

    def Start(self, position, speed, gaps=None):
        self.time, self.force = 0.0, -self.K @ np.asarray(position, float)

    def Advance(self, dt, position, velocity, speed, gaps=None, commit=True):
        f = -self.K @ np.asarray(position, float) - self.D @ np.asarray(velocity, float)
        if commit:
            self.time += dt
            self.force = f
        return f

    def Sensitivity(self):
        return -self.K, -self.D


def Rotor(mbs, bearings):
    return CreateRigidRotor(mbs, mass=4.0, polarInertia=2e-3, diametralInertia=1.5e-2, bearings=bearings,
                            axialStiffness=1e6, speed=1000.0, sensorPositions=[Z[1]],
                            initialDisplacement=[X0, 0.0, 0.0, 0.0], show=False)


def Reference(h, endTime, solver="GeneralizedAlpha"):
    law = LinearBearingLaw(kxx=KXX, kxy=KXY, kyx=-KXY, kyy=KYY, cxx=CXX, cyy=CXX)
    mbs = exu.SystemContainer().AddSystem()
    r = Rotor(mbs, [(Z[0], law), (Z[1], law)])
    mbs.Assemble()
    SimulateTime(mbs, endTime, stepSize=h, solver=solver, spectralRadius=1.0, progress=False)
    return r.Displacement(Z[1])


def WithFilms(h, endTime, coupling, solver="GeneralizedAlpha"):
    mbs = exu.SystemContainer().AddSystem()
    r = Rotor(mbs, [])                                    # no bearing law: the films carry the rotor
    films = [CreateTransientGasBearing(mbs, RotorPointMarker(mbs, r, z), BEARING, 1000.0,
                                       localPosition=(0.0, 0.0, z), coupling=coupling, startPosition=(X0, 0.0),
                                       film=LinearFilm())
             for z in Z]
    mbs.Assemble()
    SimulateTransient(mbs, endTime, h, solver=solver, progress=False)
    return r.Displacement(Z[1]), films


@pytest.mark.parametrize("coupling, solver", [("implicit", "GeneralizedAlpha"), ("implicit", "RK44"),
                                              ("linearised", "GeneralizedAlpha")])
def test_implicit_couplings_reproduce_the_linear_bearing(coupling, solver):
    h, T = 2e-5, 0.01
    t, x, y = Reference(h, T, solver)
    (t2, x2, y2), films = WithFilms(h, T, coupling, solver)
    scale = np.max(np.abs(x))
    # the same equations with the same solver: equal to its Newton tolerance (RK44: to round-off)
    assert np.max(np.abs(x2 - x)) < 1e-8 * scale and np.max(np.abs(y2 - y)) < 1e-8 * scale
    # every step committed once, at the end of the step before
    tc, eps = films[1].EccentricityHistory()
    assert tc[-1] == pytest.approx(T - h, rel=1e-9) and eps.size == round(T / h)


def test_stop_at_the_stated_fraction_of_the_clearance():
    mbs = exu.SystemContainer().AddSystem()
    r = CreateRigidRotor(mbs, mass=4.0, polarInertia=2e-3, diametralInertia=1.5e-2,
                         bearings=[], axialStiffness=1e6, speed=1000.0,
                         initialVelocity=[0.05, 0.0, 0.0, 0.0], show=False)    # 50 mm/s: leaves the film fast
    for z in Z:
        CreateTransientGasBearing(mbs, RotorPointMarker(mbs, r, z), BEARING, 1000.0, localPosition=(0.0, 0.0, z),
                                  stopFraction=0.5, film=LinearFilm())
    mbs.Assemble()
    with pytest.raises(FilmLimitError, match="stopFraction 0.5") as err:
        SimulateTransient(mbs, 0.01, 2e-5, progress=False)
    t, eps = err.value.history
    assert eps[-1] >= 0.5 > eps[-2] and np.all(np.diff(t) > 0)


def test_bad_input_is_refused():
    mbs = exu.SystemContainer().AddSystem()
    r = Rotor(mbs, [])
    m = RotorPointMarker(mbs, r, Z[0])
    with pytest.raises(InputError, match="coupling"):
        CreateTransientGasBearing(mbs, m, BEARING, 1000.0, coupling="ode1", film=LinearFilm())
    with pytest.raises(InputError, match="stopFraction"):
        CreateTransientGasBearing(mbs, m, BEARING, 1000.0, stopFraction=1.0, film=LinearFilm())
    with pytest.raises(InputError, match="startPosition"):
        CreateTransientGasBearing(mbs, m, BEARING, 1000.0, startPosition=(30e-6, 0.0), film=LinearFilm())
    with pytest.raises(InputError, match="bearing"):
        CreateTransientGasBearing(mbs, m, "bearing", 1000.0, film=LinearFilm())
    CreateTransientGasBearing(mbs, m, BEARING, 1000.0, film=LinearFilm())
    mbs.Assemble()
    with pytest.raises(InputError, match="explicit solver"):
        SimulateTransient(mbs, 1e-3, 1e-4, solver="RK44", progress=False)


def test_real_film_holds_the_rotor_at_its_static_equilibrium():
    # reference: the static solver's equilibrium under the weight share; a film started there must hold
    # the rotor still (its force = the load to the static Newton tolerance), whatever the coupling
    from exurotor.reynolds.static import EquilibriumPosition
    from exurotor.reynolds.transient import CoarseGrid
    grid, speed, m = CoarseGrid(BEARING), 1000.0, 4.0
    eq = EquilibriumPosition(BEARING, (0.0, -m * 9.81 / 2), speed, grid=grid).position
    mbs = exu.SystemContainer().AddSystem()
    r = CreateRigidRotor(mbs, mass=m, polarInertia=2e-3, diametralInertia=1.5e-2, bearings=[],
                         axialStiffness=1e6, speed=speed, gravity=[0.0, -9.81, 0.0], sensorPositions=[Z[1]],
                         initialDisplacement=[eq[0], eq[1], 0.0, 0.0], show=False)
    films = [CreateTransientGasBearing(mbs, RotorPointMarker(mbs, r, z), BEARING, speed, localPosition=(0.0, 0.0, z),
                                       grid=grid, startPosition=eq) for z in Z]
    mbs.Assemble()
    SimulateTransient(mbs, 0.01, 2e-4, progress=False)
    t, x, y = r.Displacement(Z[1])
    assert np.max(np.hypot(x - eq[0], y - eq[1])) < 1e-4 * BEARING.clearance
    assert films[0].film.time == pytest.approx(0.01 - 2e-4, rel=1e-9)


def RealFilmOrbit(coupling, endTime=0.03, h=1e-4):
    """A perturbed rigid rotor on two real coarse films at 8900 rpm: journal orbit at the second bearing
    relative to the static equilibrium, and the films' counters."""
    from exurotor.reynolds.static import EquilibriumPosition
    from exurotor.reynolds.transient import CoarseGrid
    grid, speed, m = CoarseGrid(BEARING), 932.0, 4.0
    eq = EquilibriumPosition(BEARING, (0.0, -m * 9.81 / 2), speed, grid=grid).position
    mbs = exu.SystemContainer().AddSystem()
    r = CreateRigidRotor(mbs, mass=m, polarInertia=2e-3, diametralInertia=1.5e-2, bearings=[],
                         axialStiffness=1e6, speed=speed, gravity=[0.0, -9.81, 0.0], sensorPositions=[Z[1]],
                         initialDisplacement=[eq[0], eq[1], 0.0, 0.0], initialVelocity=[0.0, 2e-4, 0.0, 0.0],
                         show=False)
    films = [CreateTransientGasBearing(mbs, RotorPointMarker(mbs, r, z), BEARING, speed, localPosition=(0.0, 0.0, z),
                                       grid=grid, coupling=coupling, startPosition=eq) for z in Z]
    mbs.Assemble()
    SimulateTransient(mbs, endTime, h, progress=False)
    t, x, y = r.Displacement(Z[1])
    return x - eq[0], y - eq[1], films[1].film.stats


def test_linearised_coupling_follows_the_implicit_one_on_the_real_film():
    """Reference: the implicit coupling (the film solved at every Newton iterate of the rotor). The linearised
    coupling (one film solve per rotor step, the step stored by the linear correction) gives the same orbit
    to 5.2e-5 of its amplitude over 300 steps (5.4e-5 when each step is stored by a Newton solve instead:
    the difference is the film's Newton tolerance, not the correction): bound 2e-4. Stored at the
    predicted journal state without the correction the orbit is 1.6e-2 off, with the correction's sign
    flipped 3.3e-2."""
    xi, yi, _ = RealFilmOrbit("implicit")
    xl, yl, stats = RealFilmOrbit("linearised")
    amplitude = np.max(np.hypot(xi, yi))
    assert amplitude > 1e-8                                            # the perturbation moved the rotor
    assert np.max(np.hypot(xl - xi, yl - yi)) < 2e-4 * amplitude
    assert stats["linearCommits"] >= 0.9 * stats["steps"]              # the linear correction did the commits


@pytest.mark.parametrize("coupling", ["linearised", "implicit"])
def test_a_retried_step_commits_nothing(coupling):
    """The solver may retry a step with a smaller size: its pre-step is called again from the same start. The
    film must not be committed by the retry (the old step end was never reached), and the new trial must use
    the new step size."""
    from exurotor.builders.controls import PRE_STEP_FUNCTION_KEY
    mbs = exu.SystemContainer().AddSystem()
    r = Rotor(mbs, [])
    films = [CreateTransientGasBearing(mbs, RotorPointMarker(mbs, r, z), BEARING, 1000.0, localPosition=(0.0, 0.0, z),
                                       coupling=coupling, startPosition=(X0, 0.0), film=LinearFilm()) for z in Z]
    mbs.Assemble()
    preStep = mbs.variables[PRE_STEP_FUNCTION_KEY]
    h = 1e-4
    preStep(mbs, h)                                     # the first attempt of [0, h]
    preStep(mbs, h / 2)                                 # retried as [0, h/2]: nothing was converged yet
    assert all(f.film.time == 0.0 for f in films)
    assert all(f.EccentricityHistory()[0].size == 1 for f in films)   # only the start is recorded
