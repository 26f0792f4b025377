"""Gas-bearing rig (Pierart & Santos): FE rotor with the frequency-dependent film, reduction, PD control."""

import math
import re

import numpy as np
import pytest

from exurotor.analysis.identification import IdentifyDamping
from exurotor.control.modefilter import DirectionalModes
from exurotor.control.pd import ClosedLoop, ClosedLoopModes, PDController, RotorStateSpace
from exurotor.control.reduction import PseudoModalReduction
from exurotor.errors import InputError, ModelFileError
from exurotor.machines.gasbearingrig import RIG_MODEL, CoarserGrid, LoadGasBearingRig
from exurotor.studies import gas_bearing_rig as rigstudy


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    return LoadGasBearingRig(cacheDir=tmp_path_factory.mktemp("gbcache"))


def _First(A, B, C, kp):
    lam, vec = ClosedLoopModes(A, B, C, kp, 0.0, 1e4)
    return DirectionalModes(lam, vec, C).eigenvalues


@pytest.fixture(scope="module")
def plant(rig):
    return RotorStateSpace(rig.rotor, 0.0, rig.InputMatrix(), rig.OutputMatrix())


def test_reduced_vs_full_two_lowest_modes(plant):
    A, B, C = plant
    red = PseudoModalReduction(A, B, C, nModes=4)
    assert red.A.dtype == float and red.A.shape == (8, 8)
    for kp in (0.0, -1e5, -1.5e5, 5e4):
        ef = _First(A, B, C, kp)
        lr, _ = ClosedLoopModes(red.A, red.B, red.C, kp, 0.0, 1e4)
        lr = lr[lr.imag > 0]
        for d in ("vertical", "horizontal"):
            near = lr[np.argmin(np.abs(lr - ef[d]))]
            # the 4-DOF reduced model estimates the two lowest modes well (Pierart & Santos); with the
            # calibrated soft supports the truncation error reaches 3.3 % (D, horizontal): 4 % bound
            assert abs(near - ef[d]) / abs(ef[d]) < 4e-2
            # damping factor too: truncated modes spill over through the non-collocated loop (no static
            # correction); with the calibrated soft supports this reaches 12.5 % (D, horizontal): 15 % bound.
            # The reduced model only draws the gain maps; Table 1 uses the full model.
            zf, zr = -ef[d].real / abs(ef[d]), -near.real / abs(near)
            assert abs(zr - zf) / zf < 0.15


def test_python_control_vs_exudyn_log_decrement(rig, plant):
    A, B, C = plant
    cl = ClosedLoop(plant, PDController(-1e5, 0.0, 1e4))
    poles = np.asarray(cl.poles())
    ef = _First(A, B, C, -1e5)
    r = rigstudy.SimulateImpulse(rig, -1e5, 0.0, 1e4, endTime=0.05)
    for d, sig in (("vertical", r.y), ("horizontal", r.x)):
        p = poles[np.argmin(np.abs(poles - ef[d]))]
        zPc = -p.real / abs(p)
        zId, wId = IdentifyDamping(r.t, sig, [(zPc, p.imag)], tStart=rigstudy.IDENTIFY_START_S,
                                   realDecays=[abs(p.real)])
        # the closed loop has a real pole of about the mode's amplitude: fitted with a real term the
        # identification is exact to the zero-order hold of the loop (< 0.1 %, discrete-time model) and
        # the integrator (0.3 % in the signal): 1 %. Without it the damping is 3-10 % low.
        assert abs(zId - zPc) / zPc < 0.01
        assert abs(wId - p.imag) / p.imag < 1e-2


def test_rational_fit_vs_reynolds_coefficients(rig):
    from exurotor.reynolds.perturbation import DynamicCoefficients
    from exurotor.reynolds.static import EquilibriumPosition
    from exurotor.reynolds.grid import Grid
    gb = rig.gasBearing
    t = rig.table
    # tabulated points: 3 poles over 16 frequencies fit the calibrated film to 0.16 % (K) and 0.2 % (D)
    for k in (0, 5, 10, 15):
        K, D = gb.Coefficients(t.frequencies[k], 0.0)
        assert np.max(np.abs(K - t.stiffness[0, k])) / np.max(np.abs(t.stiffness[0, k])) < 5e-3
        assert np.max(np.abs(D - t.damping[0, k])) / np.max(np.abs(t.damping[0, k])) < 5e-3
    # off-table frequencies: independent Reynolds solves (the fit interpolates, 3 poles)
    # (the rig's table is the Richardson extrapolation of its grid and the one of half the node counts)
    wOff = 2 * np.pi * np.array([77.0, 333.0, 1234.0])
    rs = []
    for g in (rig.grid, CoarserGrid(rig.grid)):
        eq = EquilibriumPosition(rig.bearing, rig.staticLoad, speed=0.0, grid=g)
        rs.append(DynamicCoefficients(eq.solution, wOff, includeInputs=False))
    Kr = rs[0].stiffness + (rs[0].stiffness - rs[1].stiffness) / 3.0
    Dr = rs[0].damping + (rs[0].damping - rs[1].damping) / 3.0
    for k, w in enumerate(wOff):
        K, D = gb.Coefficients(w, 0.0)
        assert np.max(np.abs(K - Kr[k])) / np.max(np.abs(Kr[k])) < 5e-3
        assert np.max(np.abs(D - Dr[k])) / np.max(np.abs(Dr[k])) < 5e-3


def test_exudyn_eigenvalues_of_augmented_model(rig):
    import exudyn as exu
    from exurotor.analysis.modalanalysis import ModalAnalysis
    from exurotor.builders.eigen import ExudynEigenvalues
    from exurotor.builders.flexible import CreateFlexibleRotor
    assert rig.rotor.ndof == 72 + 6
    mbs = exu.SystemContainer().AddSystem()
    CreateFlexibleRotor(mbs, rig.rotor, speed=0.0)
    mbs.Assemble()
    le = ExudynEigenvalues(mbs)
    le = le[np.abs(le) > 1.0][:6]     # drop the integration-constant zeros of the extra coordinates
    lm = ModalAnalysis(rig.rotor, 0.0, nModes=6).eigenvalues
    # the same augmented M, K, C in C++ and in the matrix path: eigen-solver round-off only
    assert np.max(np.abs(le - lm) / np.abs(lm)) < 1e-7


def test_case_a_unstable_and_growing_at_the_predicted_rate(rig):
    # with the calibrated feed length case A (Kp = 2e5 V/m) is unstable, as in the paper; second
    # method: the Exudyn response (no actuator limit) grows at Re(lambda) of the matrix path
    z = {c: rigstudy._Damping(rig, 0.0, g) for c, g in rigstudy.CASES.items()}
    for d in ("vertical", "horizontal"):
        assert z["D"].Damping(d) > z["C"].Damping(d) > z["B"].Damping(d)
    assert not z["A"].stable
    lam = z["A"].eigenvalues["vertical"]
    assert lam.real > 0
    r = rigstudy.SimulateImpulse(rig, rigstudy.CASES["A"], endTime=0.06, stepSize=2.5e-6, impulse=(0.0, 1e-3))
    zId, _ = IdentifyDamping(r.t, r.y, [(-lam.real / abs(lam), lam.imag)], tStart=rigstudy.IDENTIFY_START_S,
                             realDecays=[abs(lam.real)])
    # growth rate of the unstable mode, identified with the closed loop's real pole as its own term: 2 %
    assert abs(-zId * abs(lam) - lam.real) / lam.real < 0.02


def test_actuator_limit_is_the_film_force_at_full_stroke(rig):
    # the limit is a nonlinear Reynolds result; at a small stroke it must equal the linear B u (B from the
    # perturbation), and at the full stroke it must stay below the film's load capacity scale p_a L D
    small = rigstudy.ActuatorForceLimit(rig, piezoVoltage=1.0)
    assert small[1] == pytest.approx(abs(rig.reynoldsB[1, 1]) / rig.amplifierGain, rel=2e-2)
    full = rigstudy.ActuatorForceLimit(rig)
    assert 0 < full[1] < rig.bearing.forceScale


def test_bad_input(rig, tmp_path, plant):
    with pytest.raises(InputError, match="N"):
        PDController(1e5, 1.0, 0.0)
    with pytest.raises(InputError, match="improper"):
        PDController(1e5, 1.0, math.inf)
    with pytest.raises(InputError, match="Kp"):
        PDController(math.nan)
    with pytest.raises(InputError, match="inputMatrix"):
        RotorStateSpace(rig.rotor, 0.0, np.zeros((3, 2)), rig.OutputMatrix())
    src = RIG_MODEL.read_text().replace("sensorNode = 0 ", "sensorNode = 40 ")
    p = tmp_path / "gas_bearing_rig.toml"
    p.write_text(src)
    (tmp_path / "gas_bearing.toml").write_text((RIG_MODEL.parent / "gas_bearing.toml").read_text())
    with pytest.raises(ModelFileError, match="sensorNode"):
        LoadGasBearingRig(p, cacheDir=tmp_path)
    p.write_text(re.sub(r"\nfeedLength = [^ ]+", "\nfeedLength = -1.0", RIG_MODEL.read_text()))
    with pytest.raises(ModelFileError, match="feedLength"):
        LoadGasBearingRig(p, cacheDir=tmp_path)
    with pytest.raises(InputError, match="overrides"):
        LoadGasBearingRig(cacheDir=tmp_path, overrides={"clearance": 1e-5})
    from exurotor.machines.gasbearingelement import FrequencyDependentBearing
    fit = rig.gasBearing.fits[0]
    b = FrequencyDependentBearing(6, [fit, fit], speeds=[0.0, 100.0])
    with pytest.raises(InputError, match="speed"):
        b.Parameters(200.0)
    with pytest.raises(InputError, match="nModes"):
        PseudoModalReduction(*plant, nModes=1000)
    A, B, C = plant
    with pytest.raises(InputError, match="shapes"):
        ClosedLoopModes(A, B, C[:1], 1e5)
    with pytest.raises(InputError, match="axes"):
        ClosedLoopModes(A, B, C, 1e5, axes=[2])


def test_speed_interpolated_blocks_are_linear_in_speed(rig):
    # the realised blocks are linear in (poles, k0, residues), which are interpolated linearly in
    # speed: at 30 % of the way they equal the 70/30 mix of the end blocks (round-off, 1e-12)
    from exurotor.machines.gasbearingelement import FrequencyDependentBearing
    f0 = rig.gasBearing.fits[0]
    f1 = type(f0)(poles=1.5 * f0.poles, k0=0.8 * f0.k0, residues=1.3 * f0.residues, fitError=0.0,
                  coefficientErrors=np.zeros((2, 2)), frequencies=f0.frequencies)
    b = FrequencyDependentBearing(6, [f0, f1], speeds=[0.0, 100.0], massScale=2.5)
    mid, lo, hi = b.Blocks(30.0), b.Blocks(0.0), b.Blocks(100.0)
    for key in ("Kxx", "Kxw", "Mww", "Dww", "Dwx"):
        ref = 0.7 * lo[key] + 0.3 * hi[key]
        assert np.max(np.abs(mid[key] - ref)) <= 1e-12 * np.max(np.abs(ref))
    assert np.max(np.abs(lo["Dww"] - 2.5 * np.kron(np.diag(f0.poles), np.eye(2)))) == 0.0   # mass scale on the extra rows
