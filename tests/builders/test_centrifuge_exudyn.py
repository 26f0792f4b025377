"""Seed 001: the Exudyn multibody centrifuge against the closed forms and the dimensionless equations."""

import math
from dataclasses import replace

import numpy as np
import pytest

pytest.importorskip("exudyn")

from exurotor.analysis.centrifuge import (CentrifugeCriticalSpeeds, DimensionlessParameters, PassageSummary,
                                          SimulateFull, StationaryStart)
from exurotor.builders.system import NewSystem
from exurotor.errors import InputError
from exurotor.machines.centrifuge import LoadCentrifugeModel
from exurotor.studies.centrifuge_mbs import (CentrifugeCriticalSpeedsMbs, CentrifugeEigenvalues, EquivalentParameters,
                                             ScaledCentrifugeModel, CreateCentrifugeMbs,
                                             SimulateCentrifugeMbs)


@pytest.fixture(scope="module")
def model():
    return LoadCentrifugeModel("centrifuge")


@pytest.fixture(scope="module")
def undamped(model):
    return replace(model, damping=0.0, cubicDamping=0.0)


def test_eigenvalues_at_rest_vs_closed_form(undamped):
    # at rest no gyroscopic coupling: tilt frequencies sqrt((c1i l0^2 - m g L) / J0); the gravity term is
    # 0.2 % of the frequency, the tolerance 1e-6 is set by the penalty-joint compliance (1e10 N/m: ~2e-7)
    m = undamped
    lam = CentrifugeEigenvalues(m, 0.0, jointStiffness=1e10)
    J0, g = m.hingeInertia, m.mass * m.gravity * m.diskHeight
    ref = [math.sqrt((c * m.supportHeight ** 2 - g) / J0) for c in (m.stiffnessX, m.stiffnessY)]
    assert len(lam) == 2
    assert np.max(np.abs(np.abs(lam) / ref - 1)) < 1e-6
    noGravity = [math.sqrt(c * m.supportHeight ** 2 / J0) for c in (m.stiffnessX, m.stiffnessY)]
    assert np.min(np.abs(np.abs(lam) / noGravity - 1)) > 1e-3   # gravity destiffening is really there


@pytest.mark.parametrize("isotropic", [False, True])
def test_critical_speeds_vs_closed_form(undamped, isotropic):
    # fixed point eigenfrequency(Omega) = Omega of the Exudyn linearisation (gyroscopic Rxyz body) vs
    # (k1 - J0 w^2)(k2 - J0 w^2) - JP^2 w^4 = 0; joint compliance ~2e-7 -> tolerance 1e-6
    e1, e2 = CentrifugeCriticalSpeedsMbs(undamped, isotropic=isotropic, jointStiffness=1e10)
    w1, w2 = CentrifugeCriticalSpeeds(undamped, isotropic=isotropic)
    assert e1 == pytest.approx(w1, rel=1e-6)
    assert e2 == pytest.approx(w2, rel=1e-6)
    if not isotropic:   # and the paper's printed values (TEXT, 4 digits)
        assert e1 == pytest.approx(64.94, abs=0.005) and e2 == pytest.approx(71.34, abs=0.005)


def test_scaled_rig_keeps_dimensionless_parameters(model):
    # the eps-scaling leaves q/eps, mu3 eps^2, C3 eps^2, chi/eps^2 of the scaled rig equal to the study's
    eps = 0.1
    d0 = DimensionlessParameters(model, isotropic=True)
    d1 = DimensionlessParameters(ScaledCentrifugeModel(model, eps), isotropic=True)
    assert d1.q / eps == pytest.approx(d0.q, rel=1e-13)
    assert d1.mu3 * eps ** 2 == pytest.approx(d0.mu3, rel=1e-13)
    assert d1.C3 * eps ** 2 == pytest.approx(d0.C3, rel=1e-13)
    assert d1.chi / eps ** 2 == pytest.approx(d0.chi, rel=1e-13)
    par, _ = EquivalentParameters(model, eps)
    assert par.inertia == pytest.approx(d0.j / eps ** 2 + d0.je, rel=1e-13)


@pytest.mark.parametrize("W", [0.95, 1.05])
def test_stationary_whirl_vs_dimensionless(model, W):
    # ideal source at constant speed, radial support: the circular whirl is an exact solution of the
    # dimensionless equations (amplitude = averaged a). The multibody rig (tilt 0.025-0.10 rad) adds the
    # geometric nonlinearity (~alpha^2/6 <= 2e-3) and the generalized-alpha step error; measured
    # -1.5e-4 / +3e-5 at tau = 400 -> tolerance 2e-3
    par, _ = EquivalentParameters(model, 0.1, form="radial")
    a = StationaryStart(par, W=W)[0]
    run = SimulateCentrifugeMbs(model, 400.0, source="ideal", speedStart=W, form="radial", progress=False)
    assert np.mean(run.passage.amplitude[-40:]) == pytest.approx(a, rel=2e-3)
    assert run.maxTilt < 0.12   # the rig stays in small angles (eps = 0.1 times a <= 1.04, plus the start transient)


def test_nonideal_constant_voltage_vs_dimensionless(model):
    # DC motor at constant voltage: stationary (a, W) of the equations with the rig's motor inertia;
    # the spin speed is set by the motor characteristic and the whirl's load torque (Sommerfeld
    # coupling): W must hold to 2e-4 (the load torque shifts W by (u1 - W) = T/chi = 0.004 here, so an
    # Exudyn model without the coupling would be 20x outside), a to 3e-3 (geometric nonlinearity);
    # measured W -4e-5, a -8e-4
    par, _ = EquivalentParameters(model, 0.1, form="radial")
    a, psi, W = StationaryStart(par, u1=1.0)
    assert 1.0 - W > 2e-3
    run = SimulateCentrifugeMbs(model, 400.0, source="nonIdeal", u1Start=1.0, form="radial", progress=False)
    assert np.mean(run.passage.speed[-40:]) == pytest.approx(W, abs=2e-4)
    assert np.mean(run.passage.amplitude[-40:]) == pytest.approx(a, rel=3e-3)


def _Compare(model, rate, direction, source):
    lo, hi = 0.9, 1.3
    start, nu = (lo, rate) if direction == "up" else (hi, -rate)
    tauEnd = (hi - lo) / rate
    par, _ = EquivalentParameters(model, 0.1, form="radial")
    kw = dict(u1Start=start) if source == "nonIdeal" else dict(speedStart=start)
    full = PassageSummary(SimulateFull(par, tauEnd, form="radial", source=source, rate=nu, **kw))
    exu = PassageSummary(SimulateCentrifugeMbs(model, tauEnd, source=source, rate=nu, form="radial", progress=False,
                                               **kw).passage)
    return full, exu


@pytest.mark.parametrize("source", ["nonIdeal", "ideal"])
def test_short_passage_vs_full_equations(model, source):
    # nu = 0.002 (8x the paper's rate; 200 tau, 3 s of rig time): the same passage by the multibody
    # model and the dimensionless full equations. Measured aMax +0.08 % / +0.17 %, jump -5e-4 / -1e-3 in
    # u1 / W (two output samples); tolerances 1 % and 2e-3 (geometric nonlinearity of the 0.1 rad tilt;
    # one revolution = 0.012 in u1 at this rate)
    full, exu = _Compare(model, 2e-3, "up", source)
    assert exu["aMax"] == pytest.approx(full["aMax"], rel=1e-2)
    assert exu["u1AtJump"] == pytest.approx(full["u1AtJump"], abs=2e-3)
    assert exu["OmegaAtMax"] == pytest.approx(full["OmegaAtMax"], abs=5e-3)


@pytest.mark.parametrize("direction", ["up", "down"])
def test_slow_passage_vs_full_equations(model, direction):
    # the paper's rate nu = 0.00025 (1600 tau, 25 s of rig time, ~1.5 s wall): measured aMax +0.27 % (up) /
    # +0.09 % (down), jump u1 -4e-4 / -2e-4; tolerances as in the short passage
    full, exu = _Compare(model, 2.5e-4, direction, "nonIdeal")
    assert exu["aMax"] == pytest.approx(full["aMax"], rel=1e-2)
    assert exu["u1AtJump"] == pytest.approx(full["u1AtJump"], abs=2e-3)


def test_symbolic_and_python_user_functions_agree(model):
    # the same short run with the support law and the motor recorded symbolically and as Python user
    # functions: identical arithmetic, so the histories agree to round-off accumulated over the run (1e-9)
    runs = [SimulateCentrifugeMbs(model, 30.0, source="nonIdeal", u1Start=1.0, rate=1e-3, form="perAxis",
                                  symbolic=s, progress=False).passage for s in (True, False)]
    assert np.max(np.abs(runs[0].x - runs[1].x)) < 1e-9
    assert np.max(np.abs(runs[0].speed - runs[1].speed)) < 1e-9


def test_bad_input(model):
    SC, mbs = NewSystem()
    with pytest.raises(InputError, match="scale"):
        ScaledCentrifugeModel(model, 0.0)
    with pytest.raises(InputError, match="source"):
        CreateCentrifugeMbs(mbs, model, source="battery", u1Start=1.0)
    with pytest.raises(InputError, match="tauEnd"):
        CreateCentrifugeMbs(mbs, model, u1Start=0.9, rate=1e-3)
    # a run-up whose voltage ramp stays below the first critical speed cannot pass the resonance
    with pytest.raises(InputError, match="never reaches"):
        CreateCentrifugeMbs(mbs, model, u1Start=0.5, rate=1e-4, tauEnd=1000.0)
    with pytest.raises(InputError, match="damping"):
        CreateCentrifugeMbs(mbs, replace(model, damping=-1.0), u1Start=1.0)
    with pytest.raises(InputError, match="stiffnessX"):
        CreateCentrifugeMbs(mbs, replace(model, stiffnessX=0.0), u1Start=1.0)
