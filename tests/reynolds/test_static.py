"""Static compressible Reynolds solver: input checks, Newton, closed-form limits, conservation."""

import math

import numpy as np
import pytest

from exurotor.errors import ConvergenceError, InputError, ModelFileError
from exurotor.reynolds import closedform as cf
from exurotor.reynolds.geometry import Gas, GasBearing, Injector
from exurotor.reynolds.grid import Grid
from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.static import EquilibriumPosition, FilmGridFor, FilmOperator, SolveStatic
from exurotor.reynolds.validation import GridConvergence, PlainBearing

MODEL = "models/gas_bearing.toml"


@pytest.fixture(scope="module")
def seed():
    return LoadGasBearing(MODEL)


def test_bad_input_messages():
    b = PlainBearing()
    with pytest.raises(InputError, match="eccentricity ratio"):
        SolveStatic(b, position=(0.0, -b.clearance))
    with pytest.raises(InputError, match="clearance"):
        GasBearing(radius=0.02, length=0.04, clearance=0.0)
    with pytest.raises(InputError, match="supplyPressure"):
        Gas(supplyPressure=0.5e5)
    with pytest.raises(InputError, match="inside the bearing"):
        GasBearing(radius=0.02, length=0.04, clearance=25e-6, gas=Gas(supplyPressure=5e5),
                   injectors=[Injector(angle=0.0, axialPosition=0.0395)])
    with pytest.raises(InputError, match="gap"):
        Injector(angle=0.0, axialPosition=0.02, gap=-1e-6)


def test_model_file_errors_name_file_and_key(tmp_path):
    text = open(MODEL).read().replace("clearance = 25e-6", "clearance = -25e-6")
    p = tmp_path / "bad.toml"
    p.write_text(text)
    with pytest.raises(ModelFileError, match=r"bad\.toml: bearing:.*clearance"):
        LoadGasBearing(p)
    p.write_text(open(MODEL).read().replace("gap = 45e-6", "gap = 'x'"))
    with pytest.raises(ModelFileError, match=r"injectorDefaults\.gap"):
        LoadGasBearing(p)


def test_convergence_error_carries_history():
    b = PlainBearing()
    with pytest.raises(ConvergenceError) as exc:
        SolveStatic(b, (0.0, -0.7 * b.clearance), bearingNumber=5.0, grid=Grid(24, 9), maxIterations=1)
    assert len(exc.value.history) >= 1 and exc.value.history[0] > 0


def test_analytic_jacobian_equals_finite_differences(seed):
    # the Newton Jacobian must be the exact derivative of the residual (central FD error ~1e-10)
    for b, lam in ((PlainBearing(), 3.0), (seed, 0.5)):
        fg = FilmGridFor(b, Grid(16, 7))
        op = FilmOperator(b, fg, lam, 0.2, -0.4, b.InjectorGaps(), "auto")
        rng = np.random.default_rng(1)
        p = 1.0 + rng.random(fg.grid.nUnknowns)
        J = op.Jacobian(p).toarray()
        Jfd = np.zeros_like(J)
        h = 1e-6
        for k in range(p.size):
            e = np.zeros(p.size)
            e[k] = h
            Jfd[:, k] = (op.Residual(p + e) - op.Residual(p - e)) / (2 * h)
        assert np.max(np.abs(J - Jfd)) / np.max(np.abs(J)) < 1e-8


def test_small_eccentricity_closed_form():
    # Ausman/Al-Bender eps->0 solution; 72x24 central has 0.25 % second-order grid error
    b = PlainBearing(1.0)
    for lam in (0.3, 1.0, 3.0):
        s = SolveStatic(b, (0.0, -0.01 * b.clearance), bearingNumber=lam, grid=Grid(72, 24), scheme="central")
        w, phi = cf.SmallEccentricityLoad(lam, 1.0)
        assert abs(s.loadCapacityBar / 0.01 / w - 1) < 5e-3
        assert abs(s.attitudeAngle - phi) < 0.1
        assert s.iterations <= 6


def test_ocvirk_short_bearing_limit():
    # Lambda -> 0 incompressible short bearing; L/D = 1/16 has a ~0.5 % finite-length deficit
    b = PlainBearing(1.0 / 16.0)
    for eps in (0.2, 0.5):
        s = SolveStatic(b, (0.0, -eps * b.clearance), bearingNumber=1e-3, grid=Grid(72, 17), scheme="central")
        assert abs(s.loadCapacityBar / cf.OcvirkLoad(1e-3, eps, 1 / 16) - 1) < 1.5e-2
        assert abs(s.attitudeAngle - 90.0) < 0.05


def test_sommerfeld_long_bearing_limit():
    # W(L/D) = W_inf (1 - c D/L): extrapolation of L/D = 4, 8 removes the end effect
    w = []
    for ld in (4.0, 8.0):
        b = PlainBearing(ld)
        s = SolveStatic(b, (0.0, -0.5 * b.clearance), bearingNumber=1e-3, grid=Grid(48, 33, 0.5), scheme="central")
        w.append(s.loadCapacityBar / 1e-3)
    assert abs((2 * w[1] - w[0]) / cf.SommerfeldLoad(1.0, 0.5) - 1) < 1e-2


def test_high_bearing_number_limit():
    # W -> W_inf - c/sqrt(Lambda); extrapolate from Lambda = 300, 1000 (hybrid upwind, clustered grid)
    b = PlainBearing(1.0)
    w = []
    prev = None
    for lam in (300.0, 1000.0):
        s = SolveStatic(b, (0.0, -0.5 * b.clearance), bearingNumber=lam, grid=Grid(96, 36, 0.7), initial=prev)
        prev = s.pressure
        w.append(s.loadCapacityBar)
    q1, q2 = math.sqrt(300.0), math.sqrt(1000.0)
    wInf = (q2 * w[1] - q1 * w[0]) / (q2 - q1)
    assert abs(wInf / cf.HighBearingNumberLoad(0.5) - 1) < 1e-2
    assert s.attitudeAngle < 5.0


def test_grid_convergence_order_is_two():
    # central scheme: the observed order from three nested grids must be 2 (+-0.1)
    w, p, rich = GridConvergence(grids=((24, 9), (48, 17), (96, 33)))
    assert abs(p - 2.0) < 0.1
    assert abs(w[-1] / rich - 1) < 2e-3     # finest grid within 0.2 % of the extrapolated value


def test_elrod_burgdorfer_invariant_and_symmetry():
    b = PlainBearing(1.0)
    s = SolveStatic(b, (0.2 * b.clearance, -0.5 * b.clearance), bearingNumber=3.0, grid=Grid(48, 17))
    assert s.ellipticInvariant < 1e-11
    assert np.max(np.abs(s.pressure - s.pressure[::-1])) < 1e-12     # mid-plane symmetry


def test_mass_conservation_with_injection(seed):
    # injected (sum of sources) = leaked (end fluxes): exact in finite volumes
    s = SolveStatic(seed, (0.05 * seed.clearance, -0.3 * seed.clearance), grid=Grid(48, 16))
    assert s.massFlowInjected > 0
    assert abs(s.massFlowInjected / s.massFlowLeaked - 1) < 1e-9
    # each injector obeys the seed's law m = rho(p) C_d Q_hat/(4 mu) (p_s - p)/l, re-evaluated here in
    # dimensional units from the pressure field and the footprint weights (independent of the
    # dimensionless source bookkeeping); agreement to round-off
    g = seed.gas
    fg = FilmGridFor(seed, Grid(48, 16))
    p = s.pressurePa.ravel()
    for k, inj in enumerate(seed.injectors):
        w = fg.gammaWeights[k].ravel()
        q = inj.dischargeCoefficient * inj.FlowFactor() / (4 * g.viscosity * inj.feedLength)
        mk = np.sum(w * q * (g.supplyPressure - p) * p / (g.gasConstant * g.temperature))
        assert abs(s.injectorMassFlows[k] / mk - 1) < 1e-12


def test_equilibrium_recovers_forward_solution():
    b = PlainBearing(1.0)
    ref = SolveStatic(b, (0.0, -0.5 * b.clearance), bearingNumber=1.0, grid=Grid(48, 17))
    eq = EquilibriumPosition(b, -ref.force, bearingNumber=1.0, grid=Grid(48, 17))
    assert abs(eq.eccentricityRatio - 0.5) < 1e-7
    assert abs(eq.attitudeAngle - ref.attitudeAngle) < 1e-5
    assert eq.iterations < 12


def test_aerostatic_equilibrium_under_gravity(seed):
    # injected bearing at 0 rpm carries a 20 N load with a small eccentricity along the load
    eq = EquilibriumPosition(seed, (0.0, -20.0), speed=0.0, grid=Grid(48, 16))
    assert np.linalg.norm(eq.solution.force - (0.0, 20.0)) < 1e-6
    assert abs(eq.position[0]) < 1e-3 * seed.clearance          # symmetric layout: no side motion
    assert eq.attitudeAngle < 1e-3
