"""Szolc et al.: blower fixture, 4-DOF matrices, complex modes and the modal SDOF reduction.

Reference numbers are from docs/blower.md (Szolc et al. reference table, items 1-18): [T] text of the
paper, [M] identities, [R] values of the reconstructed parameter sets recomputed independently.
"""

import math

import numpy as np
import pytest

from exurotor.analysis.complexmodes import ComplexModes, ModalResponseSum, ModalSdof
from exurotor.analysis.jeffcott import RigidRotorEigenvalues
from exurotor.analysis.response import HarmonicResponse
from exurotor.analysis.statespace import StateMatrix
from exurotor.errors import InputError, ModelFileError
from exurotor.model.base import SystemMatrices
from exurotor.machines.blower import RPM, BlowerRotor, LoadBlowerModel
from exurotor.studies.blower_matrix import CalibrateBlower
from exurotor.model.components import LinearBearing
from exurotor.model.rigidrotor import RigidRotorModel, StationMatrix
from exurotor.studies.blower_matrix import BlowerCampbell, ModalCase, SynchronousCrossings


@pytest.fixture(scope="module")
def r2():
    return LoadBlowerModel("R2")


@pytest.fixture(scope="module")
def r1():
    return LoadBlowerModel("R1")


def _Undamped(rotor):
    m = rotor.Matrices(0.0).Dense()
    return SystemMatrices(m.M, m.K, np.zeros((4, 4)), m.G)


def _Stations(rotor):
    return [StationMatrix(rotor.Arm(b.axialPosition)) for b in rotor.bearings]


def test_fixture_data(r2, r1):
    # [T] item 1: mass, span and speed range are the paper's numbers, exactly
    for b in (r2, r1):
        assert b.rotor.mass == 60.13
        assert b.span == pytest.approx(0.275, abs=1e-12)
        assert b.speedRangeRpm == (0.0, 7200.0)
    # provenance: every reconstructed number is labelled as such, the paper's as 'paper'
    src = {p["quantity"]: p["source"] for p in r2.provenance}
    assert src["rotor.mass"] == "paper" and src["rotor.polarInertia"] == "reconstructed"
    assert src["bearings.kxx = kyy"] == "calibrated"
    assert {p["source"] for p in r2.provenance} <= {"paper", "reconstructed", "calibrated"}


def test_calibration_reproduces_model_file(r2, r1):
    # the TOML k and l1 are the CalibrateBlower solution (9 significant digits stored -> 1e-8)
    for b, f1b in ((r2, 6.1), (r1, 0.61)):
        k, l1 = CalibrateBlower(b.rotor.mass, b.rotor.polarInertia, b.rotor.diametralInertia, 0.275,
                                targets=(("1B", 3080.0, f1b), ("1F", 6600.0, 13.67)),
                                guess=(4e5 if f1b > 1 else 2.4e5, 0.08))
        K0 = b.rotor.bearings[0].Value("kxx", 0.0)
        assert K0 == pytest.approx(k, rel=1e-8)
        assert -b.rotor.bearings[0].axialPosition == pytest.approx(l1, rel=1e-8)


def test_matrix_identities(r2):
    # [M] item 2: G skew, M diagonal, K and C symmetric for isotropic bearings (round-off only)
    m = r2.rotor.Matrices(100.0).Dense()
    assert np.max(np.abs(m.G + m.G.T)) < 1e-12
    assert np.max(np.abs(m.M - np.diag(np.diag(m.M)))) == 0.0
    assert np.max(np.abs(m.K - m.K.T)) < 1e-12 * np.max(np.abs(m.K))
    assert np.max(np.abs(m.C - m.C.T)) < 1e-12 * np.max(np.abs(m.C))


def test_bearing_block_matches_seed_formula():
    # [M] item 3: one bearing with cross terms at station a; the explicit block of the paper (its
    # coordinates r = [y, z, theta_z, theta_y]) mapped onto exurotor's q = [x, y, thetaX, thetaY]
    a, kyy, kyz, kzy, kzz = -0.37, 3.1e5, 4.0e4, -2.5e4, 2.2e5
    seed = np.array([[kyy, kyz, a * kyy, -a * kyz],
                     [kzy, kzz, a * kzy, -a * kzz],
                     [a * kyy, a * kyz, a * a * kyy, -a * a * kyz],
                     [-a * kzy, -a * kzz, -a * a * kzy, a * a * kzz]])
    p = [0, 1, 3, 2]          # exurotor index i <-> seed index p[i] (x<-y, y<-z, thetaX<-theta_y, thetaY<-theta_z)
    expected = seed[np.ix_(p, p)]
    b = LinearBearing(axialPosition=a, kxx=kyy, kxy=kyz, kyx=kzy, kyy=kzz)
    r = RigidRotorModel(mass=1.0, polarInertia=0.1, diametralInertia=0.2, bearings=[b])
    assert np.max(np.abs(r.Matrices(0.0).K - expected)) < 1e-12 * kyy
    # isotropic pair: closed form of the paper, K[0,2]_seed = -k (l1 + l2) -> K[0,3] here
    k, l1, l2 = 4e5, 0.08, 0.355
    rr = BlowerRotor(60.0, 0.7, 1.2, k, l1, l2 - l1)
    K = rr.Matrices(0.0).K
    assert K[0, 3] == pytest.approx(-k * (l1 + l2), rel=1e-12)
    assert K[1, 2] == pytest.approx(k * (l1 + l2), rel=1e-12)
    assert K[3, 3] == pytest.approx(k * (l1 ** 2 + l2 ** 2), rel=1e-12)


def test_conservative_gyroscopic_eigenvalues_are_imaginary(r2):
    # [M] item 4: C = 0 -> purely imaginary spectrum (round-off 1e-15; limit 1e-10)
    u = _Undamped(r2.rotor)
    for rpm in (0.0, 3080.0, 7200.0):
        lam = np.linalg.eigvals(StateMatrix(u.M, u.K, u.C, u.G, speed=rpm * RPM))
        assert np.max(np.abs(lam.real) / np.abs(lam)) < 1e-10


def test_zero_speed_pairs(r2):
    # [M/R] item 5: isotropic at speed 0 -> equal pairs (1e-8 rel); values recomputed (1e-3 abs)
    cm = ComplexModes(r2.rotor, 0.0)
    lam = cm.eigenvalues[:4]
    assert abs(lam[0] - lam[1]) < 1e-8 * abs(lam[0])
    assert abs(lam[2] - lam[3]) < 1e-8 * abs(lam[2])
    assert lam[0].real == pytest.approx(-1.119, abs=1e-3) and lam[0].imag == pytest.approx(55.111, abs=1e-3)
    assert lam[2].real == pytest.approx(-19.832, abs=1e-3) and lam[2].imag == pytest.approx(231.192, abs=1e-3)


def test_whirl_purity_and_labels(r2):
    # [M] item 6: isotropic rotor at speed: every mode is purely circular (ratio 0 or 1 within 1e-6)
    cm = ComplexModes(r2.rotor, 3080 * RPM)
    fr = cm.forwardRatio[:cm.nPairs]
    assert np.all(np.minimum(fr, 1.0 - fr) < 1e-6)
    assert cm.ModeNames() == ["1B", "1F", "2B", "2F"]
    # forward whirl is stiffened (frequency rises with speed): sign of G
    assert cm.frequencyHz[cm.Index("1F")] > ComplexModes(r2.rotor, 0.0).frequencyHz[0]


def _Frequency(b, rpm, name, damped=False):
    sysm = b.rotor if damped else _Undamped(b.rotor)
    cm = ComplexModes(sysm, rpm * RPM, whirlStations=_Stations(b.rotor))
    return cm.frequencyHz[cm.Index(name)]


@pytest.mark.calibration
def test_calibration_targets_are_met(r2, r1):
    # k and l1 were fitted to these printed frequencies: this shows the fit converged (TOML stores 9
    # significant digits -> 1e-3 Hz), it does not validate the model
    assert _Frequency(r2, 3080, "1B") == pytest.approx(6.100, abs=1e-3)
    assert _Frequency(r2, 6600, "1F") == pytest.approx(13.670, abs=1e-3)
    assert _Frequency(r1, 6600, "1F") == pytest.approx(13.670, abs=1e-3)
    assert _Frequency(r1, 3080, "1B") == pytest.approx(0.610, abs=1e-3)


@pytest.mark.parametrize("rpm", [0.0, 3080.0, 6600.0])
def test_undamped_frequencies_vs_characteristic_polynomial(r2, rpm):
    # second method: the hand-written characteristic polynomial of the undamped rigid rotor
    # (numpy.roots) against the state-space eigenvalues; simple roots agree to ~1e-12, the double
    # roots of the isotropic bearings at 0 rpm only to ~sqrt(eps) -> 1e-6
    rot = r2.rotor
    bearings = [(b.axialPosition, b.Value("kxx", 0.0), b.Value("kyy", 0.0)) for b in rot.bearings]
    ref = RigidRotorEigenvalues(rot.mass, rot.polarInertia, rot.diametralInertia, bearings, rpm * RPM,
                                rot.centerOfMass).imag / (2 * math.pi)
    cm = ComplexModes(_Undamped(rot), rpm * RPM, whirlStations=_Stations(rot))
    np.testing.assert_allclose(np.sort(cm.frequencyHz[:cm.nPairs]), np.sort(ref), rtol=1e-6)


def test_rubber_damping_lowers_the_calibrated_frequencies_slightly(r2):
    # [R] items 7, 8: the damped 1B and 1F lie 1.5e-3 and 1.4e-3 Hz below the undamped ones (recomputed
    # in the reference table of docs/blower.md; the shift is second order in the damping ratio)
    assert _Frequency(r2, 3080, "1B", damped=True) == pytest.approx(6.0985, abs=1e-3)
    assert _Frequency(r2, 6600, "1F", damped=True) == pytest.approx(13.6686, abs=1e-3)
    assert _Frequency(r2, 3080, "1B", damped=True) < _Frequency(r2, 3080, "1B")


def test_campbell_damping_trends(r2):
    # [R] items 10, 11 (1e-3 / 1e-2 s^-1 as in the table) and the batched eig against ComplexModes
    c0 = BlowerCampbell(r2)
    c2 = BlowerCampbell(r2, mrfCoefficient=2000.0)
    rpm = c0["speedsRpm"]
    i36 = int(np.argmin(np.abs(rpm - 3600)))
    d1b = c0["delta"][0]
    assert np.all(np.diff(d1b) < 0.0)
    assert (d1b[0], d1b[i36], d1b[-1]) == pytest.approx((1.119, 0.683, 0.370), abs=1e-3)
    assert np.all(c2["delta"] > c0["delta"])
    assert (c2["delta"][0, 0], c2["delta"][0, -1]) == pytest.approx((7.75, 1.79), abs=1e-2)
    gain = c2["delta"][0] - c0["delta"][0]
    assert gain[-1] < gain[0]
    # second method: one ComplexModes per speed (different eig routine, left/right solve)
    for k in (5, 77, 144):
        cm = ComplexModes(r2.rotor, rpm[k] * RPM)
        for i, nm in enumerate(c0["names"]):
            assert c0["frequencyHz"][i, k] == pytest.approx(cm.frequencyHz[cm.Index(nm)], rel=1e-10)


def test_synchronous_crossings(r2):
    # [R] item 13: +-5 rpm (the 50 rpm grid with linear interpolation is far better than that)
    cr = SynchronousCrossings(BlowerCampbell(r2))
    assert cr["1F"][0] == pytest.approx(558.0, abs=5.0)
    assert cr["2F"][0] == pytest.approx(3107.0, abs=5.0)


def test_biorthonormality(r2):
    # [M] item 14: w_j^T v_k = delta_jk; left vectors come from an independent left eigen-solve
    for rpm in (500.0, 3080.0, 6600.0):
        cm = ComplexModes(r2.rotor, rpm * RPM, extraDamping=r2.MrfDampingMatrix(1000.0))
        assert np.max(np.abs(cm.left.T @ cm.right - np.eye(8))) < 1e-10
        assert np.max(np.abs(cm.left.T @ cm.S - np.diag(cm.eigenvalues) @ cm.left.T)) < 1e-10 * np.abs(cm.eigenvalues).max()


def test_modal_sum_equals_full_response(r2):
    # [M] item 15: the real-SDOF modal responses add up to the direct harmonic solve (round-off)
    T1 = r2.mrfStation
    W = 6600 * RPM
    cm = ComplexModes(r2.rotor, W)
    res = ModalResponseSum(cm, r2.rotor.UnbalanceForce(W), W, T1[0])
    assert res.relativeError < 1e-10
    # shares of case B (Szolc et al.: 1F 54 %, 1B 24 %, 2B 19 %, 2F 3 %; 1 % abs)
    assert res.shares == pytest.approx([0.24, 0.54, 0.19, 0.03], abs=0.01)
    # general non-symmetric, gyroscopic, overdamped-mode system: still exact
    rng = np.random.default_rng(3)
    n = 3
    M = np.diag(rng.uniform(1, 2, n))
    K = rng.uniform(-1, 1, (n, n)); K = K @ K.T + 3 * np.eye(n); K[0, 1] += 0.4
    C = np.diag([40.0, 0.1, 0.2])
    G = np.array([[0, 1.0, 0], [-1.0, 0, 0.5], [0, -0.5, 0]])
    cm = ComplexModes(SystemMatrices(M, K, C, G), 2.0, whirlStations=[])
    F = rng.normal(size=n) + 1j * rng.normal(size=n)
    res = ModalResponseSum(cm, F, 1.3, [0.2, 1.0, -0.4])
    assert 2 * cm.nPairs < 2 * n                      # there are real (overdamped) modes
    assert res.relativeError < 1e-10


def test_modal_sdof_of_single_dof_is_itself():
    # closed form: a 1-DOF oscillator reduces to its own m, c, k; forcing amplitude and phase kept
    m, c, k = 3.0, 1.2, 75.0
    s = ModalSdof(ComplexModes(SystemMatrices(np.eye(1) * m, np.eye(1) * k, np.eye(1) * c, np.zeros((1, 1)))), 0, [1.0],
                  force=np.array([2.0 * np.exp(0.3j)]), frequency=4.0, damper=np.eye(1), damperCoefficient=0.5)
    assert (s.mass, s.damping, s.stiffness) == pytest.approx((m, c, k), rel=1e-12)
    assert s.forceAmplitude == pytest.approx(2.0, rel=1e-12)
    assert s.forcePhase == pytest.approx(-0.3, abs=1e-12)      # F cos(nu t - phi) = Re(2 e^{0.3i} e^{i nu t})
    assert s.controlFactor == pytest.approx(1.0, rel=1e-12)    # u enters as itself
    assert s.deltaFirstOrder == pytest.approx((c + 0.5) / (2 * m), rel=1e-12)  # exact: delta linear in c


def test_damper_sensitivity_cases(r2):
    # [R] item 16 (< 1 %) and 18 (1e-3 rel); dlambda/dc against a finite difference of the eigenvalue
    A = ModalCase(r2, "A")
    B = ModalCase(r2, "B")
    for mc, fo, ex in ((A, 4.150, 4.166), (B, 14.908, 14.986)):
        assert mc["deltaFirstOrder"] == pytest.approx(fo, rel=1e-3)
        assert mc["deltaExact"] == pytest.approx(ex, rel=1e-3)
        assert abs(mc["deltaFirstOrder"] / mc["deltaExact"] - 1) < 0.01
    assert A["mass"] == pytest.approx(586.85, rel=1e-3)
    assert B["mass"] == pytest.approx(156.31, rel=1e-3)
    assert B["delta"] == pytest.approx(2.1104, rel=1e-3)
    assert B["uMax"] / B["mrfMax"] == pytest.approx(2.00, rel=1e-3)
    assert B["forceAmplitude"] == pytest.approx(3140.0, rel=1e-3)
    W = 6600 * RPM
    h = 1e-3
    cm = ComplexModes(r2.rotor, W)
    s = ModalSdof(cm, "1F", r2.mrfStation[0], damper=r2.mrfStation)
    lp = ComplexModes(r2.rotor, W, extraDamping=r2.MrfDampingMatrix(h))
    fd = (lp.eigenvalues[lp.Index("1F")] - cm.eigenvalues[cm.Index("1F")]) / h
    assert abs(s.dLambdaDc - fd) < 1e-5 * abs(fd)        # FD truncation ~ h * d2lambda/dc2


def test_unbalance_orbit_far_above_criticals(r2):
    # [R] item 17: |x_cm| / e at 6600 rpm = 1.032 (1e-3); the orbit is forward and circular
    W = 6600 * RPM
    Q = HarmonicResponse(r2.rotor, W, r2.rotor.UnbalanceForce(W), W)
    assert abs(Q[0]) / r2.eccentricity == pytest.approx(1.032, abs=1e-3)
    assert abs(Q[0] - 1j * Q[1]) < 1e-12 * abs(Q[0])     # x + i y backward part = 0 <=> Y = -i X


def test_bad_inputs():
    with pytest.raises(InputError, match="pathOrName"):
        LoadBlowerModel("R7")
    with pytest.raises(InputError, match="stiffness"):
        BlowerRotor(60.0, 0.7, 1.2, -1.0, 0.08, 0.275)
    cm = ComplexModes(LoadBlowerModel("R2").rotor, 100.0)
    with pytest.raises(InputError, match="reference"):
        ModalSdof(cm, 0, [1.0, 0.0])
    with pytest.raises(InputError, match="mode"):
        ModalSdof(cm, "3F", [1.0, 0, 0, 0])
    with pytest.raises(InputError, match="frequency"):
        ModalSdof(cm, 0, [1.0, 0, 0, 0], force=np.ones(4))


@pytest.mark.parametrize("old, new, match", [
    ("mass = 60.13", "mass = -60.13", "rotor.mass"),
    ("bearing = 0", "bearing = 5", "mrf.bearing"),
    ("speedRangeRpm = [0.0, 7200.0]", "speedRangeRpm = [7200.0]", "speedRangeRpm"),
    ("kxx = 407245.503", "kxx = 'stiff'", r"bearings\[0\]\.kxx"),   # named with its bearing's index
    ('unit = "kg"', 'unit = ""', r"provenance\[0\]\.unit"),
], ids=["mass", "mrf bearing", "speed range", "bearing coefficient", "provenance unit"])
def test_model_file_errors(tmp_path, old, new, match):
    from exurotor.machines.blower import _MODELS
    text = (_MODELS / "blower_R2.toml").read_text()
    assert old in text
    p = tmp_path / "bad.toml"
    p.write_text(text.replace(old, new, 1))
    with pytest.raises(ModelFileError, match=match):
        LoadBlowerModel(p)
