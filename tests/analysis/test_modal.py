"""Modal analysis, Campbell diagram and critical speeds against closed forms and the dense solver."""

import math
from pathlib import Path

import numpy as np
import pytest

from exurotor.analysis.jeffcott import (CantileverStiffness, CentredDiscFrequencies,
                                        DiscWhirlFrequencies, RigidRotorEigenvalues)
from exurotor.analysis.campbell import Campbell
from exurotor.analysis.criticalspeeds import CriticalSpeeds
from exurotor.analysis.modalanalysis import ModalAnalysis, ModalAssuranceCriterion
from exurotor.analysis.whirl import WhirlDirection
from exurotor.errors import InputError
from exurotor.model.base import SystemMatrices
from exurotor.model.components import Disc, LinearBearing
from exurotor.model.material import STEEL
from exurotor.model.rigidrotor import RigidRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement

BENCH = Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml"


class _MatrixSystem:
    """A LinearRotorSystem from fixed dense matrices (coordinates [x, y, thetaX, thetaY] per station)."""

    def __init__(self, M, K, C, G, lateralDofs):
        self.M, self.K, self.C, self.G = (np.asarray(A, float) for A in (M, K, C, G))
        self.ndof = self.M.shape[0]
        self.lateralDofs = np.asarray(lateralDofs)

    def Matrices(self, speed=0.0):
        return SystemMatrices(self.M, self.K, self.C, self.G)

    def UnbalanceForce(self, speed):
        return np.zeros(self.ndof, complex)


def _AnisotropicRigidRotor():
    b = [LinearBearing(axialPosition=-0.3, kxx=1.0e6, kyy=2.0e6),
         LinearBearing(axialPosition=0.25, kxx=1.5e6, kyy=0.8e6)]
    return RigidRotorModel(mass=12.0, polarInertia=0.2, diametralInertia=0.15, bearings=b,
                           centerOfMass=0.02)


def _CentredDisc(m=10.0, Jp=0.12, Jd=0.07, k=2e6, kTheta=3e4):
    # two bearings at +-a with k/2 each: translation stiffness k, tilt stiffness k a^2 = kTheta
    a = math.sqrt(kTheta / k)
    b = [LinearBearing(axialPosition=-a, kxx=k / 2, kyy=k / 2),
         LinearBearing(axialPosition=a, kxx=k / 2, kyy=k / 2)]
    return RigidRotorModel(mass=m, polarInertia=Jp, diametralInertia=Jd, bearings=b)


def _Fe17():
    from exurotor.model.modelio import LoadRotorModel
    return LoadRotorModel(BENCH)


# ------------------------------------------------------------------------------- single speed

@pytest.mark.parametrize("speed", [0.0, 300.0, 1500.0])
def test_rigid_rotor_eigenvalues_match_characteristic_polynomial(speed):
    r = _AnisotropicRigidRotor()
    res = ModalAnalysis(r, speed)
    ref = RigidRotorEigenvalues(12.0, 0.2, 0.15, [(-0.3, 1.0e6, 2.0e6), (0.25, 1.5e6, 0.8e6)],
                                speed, centerOfMass=0.02)
    assert res.nModes == 4
    # two independent double-precision paths (QR on the state space vs polished polynomial
    # roots) on a well-conditioned 8x8 problem: agreement far below 1e-8 relative
    np.testing.assert_allclose(res.eigenvalues, ref, rtol=1e-8, atol=0)


def test_undamped_gyroscopic_fe_rotor_is_purely_imaginary():
    shaft = [ShaftElement(0.1, 0.04, STEEL) for _ in range(8)]
    rotor = RotorModel(shaft, discs=[Disc(3, 8.0, 0.08, 0.045)],
                       bearings=[LinearBearing(0, kxx=2e7, kyy=3e7), LinearBearing(8, kxx=1e6, kyy=1.5e6)])
    res = ModalAnalysis(rotor, 2000.0, nModes=10)
    # conservative gyroscopic system: lambda = i w exactly; rounding of the 72-state eig leaves
    # |Re| of order eps * ||A|| / |lambda| ~ 1e-10 relative at most
    assert res.nModes == 10
    assert np.max(np.abs(res.eigenvalues.real) / np.abs(res.eigenvalues)) < 1e-9
    np.testing.assert_allclose(res.dampingRatios, 0.0, atol=1e-9)


@pytest.mark.parametrize("speed", [0.0, 400.0, 2000.0])
def test_centred_disc_forward_backward_tilt_frequencies(speed):
    r = _CentredDisc()
    ref = CentredDiscFrequencies(10.0, 0.12, 0.07, 2e6, 3e4, speed)
    res = ModalAnalysis(r, speed)
    wd = res.dampedFrequencies
    # undamped: damped = natural frequency; state-space eig relative accuracy ~1e-13
    expected = sorted([ref.translation, ref.translation, ref.tiltForward, ref.tiltBackward])
    np.testing.assert_allclose(wd, expected, rtol=1e-10)
    if speed > 0:
        # tilt modes are circular: forward for the upper (stiffened) branch, backward for the lower
        jF = int(np.argmin(abs(wd - ref.tiltForward)))
        jB = int(np.argmin(abs(wd - ref.tiltBackward)))
        assert res.whirl[jF] == "forward" and res.whirl[jB] == "backward"


def test_overhung_disc_on_massless_cantilever_whirl():
    E, I, L = 211e9, math.pi * 0.03 ** 4 / 64, 0.4
    Kp = CantileverStiffness(E, I, L)                        # on (x, thetaY = dx/dz)
    m, Jp, Jd = 6.0, 0.05, 0.03
    K = np.zeros((4, 4))
    K[np.ix_([0, 3], [0, 3])] = Kp                           # x-plane: (x, thetaY)
    S = np.diag([1.0, -1.0])                                 # y-plane: (y, thetaX) = (y, -dy/dz)
    K[np.ix_([1, 2], [1, 2])] = S @ Kp @ S
    G = np.zeros((4, 4))
    G[2, 3], G[3, 2] = Jp, -Jp
    sys_ = _MatrixSystem(np.diag([m, m, Jd, Jd]), K, np.zeros((4, 4)), G, [[0, 1]])
    speed = 1200.0
    fw, bw = DiscWhirlFrequencies(m, Jp, Jd, Kp, speed)
    res = ModalAnalysis(sys_, speed)
    got_fw = sorted(res.dampedFrequencies[[w == "forward" for w in res.whirl]])
    got_bw = sorted(res.dampedFrequencies[[w == "backward" for w in res.whirl]])
    # quartic roots (numpy.roots, well separated) vs state-space eig: both ~1e-12 relative
    np.testing.assert_allclose(got_fw, fw, rtol=1e-9)
    np.testing.assert_allclose(got_bw, bw, rtol=1e-9)


def test_isotropic_rotor_whirl_classification():
    # isotropic bearings, disc off-centre: every mode is a circular forward or backward whirl;
    # the closed-form complex-coordinate quartic gives which frequencies are forward
    b = [LinearBearing(axialPosition=-0.1, kxx=1e6, kyy=1e6),
         LinearBearing(axialPosition=0.3, kxx=1e6, kyy=1e6)]
    r = RigidRotorModel(mass=8.0, polarInertia=0.1, diametralInertia=0.06, bearings=b)
    a1, a2 = -0.1, 0.3
    Kp = 1e6 * np.array([[2.0, a1 + a2], [a1 + a2, a1 ** 2 + a2 ** 2]])
    speed = 800.0
    fw, bw = DiscWhirlFrequencies(8.0, 0.1, 0.06, Kp, speed)
    res = ModalAnalysis(r, speed)
    for wd, label in zip(res.dampedFrequencies, res.whirl):
        dF, dB = np.min(abs(fw - wd)) / wd, np.min(abs(bw - wd)) / wd
        assert min(dF, dB) < 1e-9                           # each mode is one of the closed-form roots
        assert label == ("forward" if dF < dB else "backward")


def test_whirl_direction_rule():
    ld = np.array([[0, 1], [2, 3]])
    # x = cos, y = sin at both stations: forward; y = -sin: backward; one of each: mixed
    assert WhirlDirection(np.array([1, -1j, 2, -2j]), ld) == "forward"
    assert WhirlDirection(np.array([1, 1j, 2, 2j]), ld) == "backward"
    assert WhirlDirection(np.array([1, -1j, 2, 2j]), ld) == "mixed"
    # a station below 1e-3 of the largest is ignored
    assert WhirlDirection(np.array([1, -1j, 1e-4, 1e-4j]), ld) == "forward"


def test_overdamped_modes_are_left_out():
    # x: m x'' + c x' + k x with c > 2 sqrt(k m) (overdamped); y underdamped
    m, k, cx, cy = 2.0, 800.0, 200.0, 8.0
    sys_ = _MatrixSystem(np.diag([m, m]), np.diag([k, k]), np.diag([cx, cy]), np.zeros((2, 2)), [[0, 1]])
    res = ModalAnalysis(sys_, 0.0)
    lam = -cy / (2 * m) + 1j * math.sqrt(k / m - (cy / (2 * m)) ** 2)
    assert res.nModes == 1 and res.nReal == 2
    np.testing.assert_allclose(res.eigenvalues[0], lam, rtol=1e-12)
    zeta = cy / (2 * math.sqrt(k * m))
    np.testing.assert_allclose(res.dampingRatios[0], zeta, rtol=1e-12)
    np.testing.assert_allclose(res.logDecrements[0], 2 * math.pi * zeta / math.sqrt(1 - zeta ** 2), rtol=1e-12)
    # Campbell on the same system: one branch, the other column absent -> not in ToDict
    cr = Campbell(sys_, [0.0, 10.0], nModes=2, method="dense")
    assert [len(v) for v in cr.ToDict()["dampedFrequencies_Hz"]] == [1, 1]


def test_mode_shapes_are_normalised_and_satisfy_the_equation():
    r = _AnisotropicRigidRotor()
    res = ModalAnalysis(r, 700.0)
    S = r.Matrices(700.0)
    for j in range(res.nModes):
        phi, lam = res.modeShapes[:, j], res.eigenvalues[j]
        assert abs(np.max(np.abs(phi)) - 1.0) < 1e-14
        resid = (lam ** 2 * S.M + lam * (S.C + 700.0 * S.G) + S.K) @ phi
        # relative to the size of the terms (K ~ 1e6, |lambda|^2 m ~ 1e6)
        assert np.linalg.norm(resid) < 1e-9 * np.linalg.norm(S.K @ phi)


# ----------------------------------------------------------------------------------- Campbell

def _Compare(ref, red):
    a = np.sort(ref.dampedFrequencies, axis=1)
    b = np.sort(red.dampedFrequencies, axis=1)
    an = np.sort(ref.naturalFrequencies, axis=1)
    bn = np.sort(red.naturalFrequencies, axis=1)
    return max(np.max(np.abs(a - b) / a), np.max(np.abs(an - bn) / an))


def test_reduced_campbell_matches_dense_on_fe17_model():
    rotor = _Fe17()
    speeds = np.linspace(0.0, 2500.0, 14)
    ref = Campbell(rotor, speeds, nModes=12, method="dense", track=False)
    red = Campbell(rotor, speeds, nModes=12, method="reduced", track=False)
    # required 1e-4; the solver's own per-mode error control is set to 1e-5 (default)
    assert _Compare(ref, red) < 1e-4
    assert _Compare(ref, red) < 10 * red.info["tolerance"]
    # the a-posteriori estimate is close to the true error (second-order estimate, within 3x)
    assert _Compare(ref, red) < 3 * red.info["maxErrorEstimate"]
    np.testing.assert_allclose(np.sort(red.dampingRatios, 1), np.sort(ref.dampingRatios, 1), atol=1e-5)


def test_reduced_campbell_enriches_a_too_small_basis():
    # a basis of only 4 undamped modes cannot hold 8 modes: the error control must grow or
    # enrich it (or fall back) and still meet the tolerance
    rotor = _Fe17()
    speeds = np.linspace(0.0, 3000.0, 7)
    ref = Campbell(rotor, speeds, nModes=8, method="dense", track=False)
    red = Campbell(rotor, speeds, nModes=8, basisSize=4, tolerance=1e-7, track=False)
    assert red.info["basisRebuilds"] + red.info["enrichments"] + red.info["fullFallbacks"] > 0
    assert _Compare(ref, red) < 1e-6


def test_reduced_campbell_falls_back_to_dense():
    # no enrichment allowed and an unreachable tolerance: every speed must be solved densely
    rotor = _Fe17()
    speeds = [0.0, 1000.0, 2000.0]
    ref = Campbell(rotor, speeds, nModes=6, method="dense", track=False)
    red = Campbell(rotor, speeds, nModes=6, tolerance=1e-15, maxEnrichments=0, track=False)
    assert red.info["fullFallbacks"] == 3
    np.testing.assert_allclose(red.eigenvalues, ref.eigenvalues, rtol=1e-12)


def test_reduced_campbell_speed_dependent_cross_coupled_bearings():
    shaft = [ShaftElement(1.0 / 12, 0.04, STEEL) for _ in range(12)]
    tab = [0.0, 1000.0, 3000.0]
    b0 = LinearBearing(0, speeds=tab, kxx=[1e7, 2e7, 4e7], kyy=[1.5e7, 2.5e7, 5e7],
                       kxy=[0.0, 3e6, 8e6], kyx=[0.0, -3e6, -8e6], cxx=[500.0, 400.0, 300.0],
                       cyy=[500.0, 400.0, 300.0])
    b1 = LinearBearing(12, kxx=5e6, kyy=5e6, cxx=200.0, cyy=200.0)
    rotor = RotorModel(shaft, discs=[Disc(4, 6.0, 0.05, 0.03)], bearings=[b0, b1])
    speeds = np.linspace(0.0, 3000.0, 9)
    ref = Campbell(rotor, speeds, nModes=10, method="dense", track=False)
    red = Campbell(rotor, speeds, nModes=10, track=False)
    assert _Compare(ref, red) < 1e-4
    # Campbell takes the bearings per speed from BearingMatrices; ModalAnalysis uses Matrices
    one = ModalAnalysis(rotor, speeds[5], nModes=10)
    np.testing.assert_allclose(np.sort(red.dampedFrequencies[5]), one.dampedFrequencies, rtol=1e-4)
    np.testing.assert_allclose(np.sort(ref.dampedFrequencies[5]), one.dampedFrequencies, rtol=1e-10)


def test_campbell_tracking_follows_closed_form_branches():
    # centred disc: translation flat at sqrt(k/m), tilt FW rises, BW falls and crosses the
    # translation pair; a tracked column must stay on one closed-form branch
    r = _CentredDisc()
    speeds = np.linspace(0.0, 4000.0, 41)
    cr = Campbell(r, speeds, nModes=4, method="dense", track=True)
    fwd = np.array([CentredDiscFrequencies(10.0, 0.12, 0.07, 2e6, 3e4, s).tiltForward for s in speeds])
    bwd = np.array([CentredDiscFrequencies(10.0, 0.12, 0.07, 2e6, 3e4, s).tiltBackward for s in speeds])
    cols = {}
    for j in range(4):
        wd = cr.dampedFrequencies[1:, j]       # from the first non-zero speed
        if np.allclose(wd, fwd[1:], rtol=1e-9):
            cols["F"] = j
        elif np.allclose(wd, bwd[1:], rtol=1e-9):
            cols["B"] = j
    assert set(cols) == {"F", "B"}
    assert all(cr.whirl[i][cols["F"]] == "forward" for i in range(1, len(speeds)))
    assert all(cr.whirl[i][cols["B"]] == "backward" for i in range(1, len(speeds)))


def test_critical_speed_equals_jeffcott_closed_form():
    m, k = 10.0, 2e6
    r = _CentredDisc(m=m, k=k)
    cr = Campbell(r, np.linspace(0.0, 2000.0, 21), nModes=4)
    crit = CriticalSpeeds(cr)
    wc = math.sqrt(k / m)
    # flat translation branches: linear interpolation of a straight line is exact (1e-12)
    got = [c.speed for c in crit if abs(c.speed - wc) < 0.01 * wc]
    assert len(got) == 2
    np.testing.assert_allclose(got, wc, rtol=1e-12)
    assert all(abs(c.rpm - c.speed * 30 / math.pi) < 1e-9 for c in crit)


def test_critical_speeds_of_gyroscopic_tilt_modes_refined():
    # 1X crossings of the tilt branches: Jd W^2 -/+ Jp W^2 = kTheta -> W = sqrt(kTheta/(Jd -/+ Jp))
    Jp, Jd, kT = 0.04, 0.07, 3e4
    r = _CentredDisc(Jp=Jp, Jd=Jd, kTheta=kT)
    cr = Campbell(r, np.linspace(0.0, 2000.0, 11), nModes=4)
    crit = CriticalSpeeds(cr, system=r, refine=True)
    wF, wB = math.sqrt(kT / (Jd - Jp)), math.sqrt(kT / (Jd + Jp))
    byWhirl = {c.whirl: c.speed for c in crit if abs(c.speed - math.sqrt(2e5)) > 1.0}
    # secant refinement to 1e-10 relative on the dense solver
    np.testing.assert_allclose(byWhirl["forward"], wF, rtol=1e-8)
    np.testing.assert_allclose(byWhirl["backward"], wB, rtol=1e-8)
    # without refinement, linear interpolation on a 200 rad/s grid of a curved branch: ~1 %
    rough = {c.whirl: c.speed for c in CriticalSpeeds(cr) if abs(c.speed - math.sqrt(2e5)) > 1.0}
    assert abs(rough["forward"] - wF) < 0.02 * wF


def test_campbell_to_dict_layout():
    r = _AnisotropicRigidRotor()
    cr = Campbell(r, [0.0, 500.0, 1000.0], nModes=4)
    d = cr.ToDict()
    assert list(d) == ["speeds_rpm", "naturalFrequencies_Hz", "dampedFrequencies_Hz", "dampingRatios", "logDecrements",
                       "whirl"]
    np.testing.assert_allclose(d["speeds_rpm"], np.array([0.0, 500.0, 1000.0]) * 30 / math.pi, rtol=1e-15)
    for i, s in enumerate([0.0, 500.0, 1000.0]):
        res = ModalAnalysis(r, s)
        # per speed sorted by damped frequency, equal to the single-speed dense analysis
        np.testing.assert_allclose(d["dampedFrequencies_Hz"][i], res.dampedFrequenciesHz, rtol=1e-8)
        np.testing.assert_allclose(d["naturalFrequencies_Hz"][i], res.naturalFrequenciesHz, rtol=1e-8)
        assert d["whirl"][i] == res.whirl or s == 0.0
    assert all(w in ("forward", "backward", "mixed") for row in d["whirl"] for w in row)


def test_mac_of_orthogonal_circular_shapes():
    fw = np.array([1.0, -1j])
    bw = np.array([1.0, 1j])
    np.testing.assert_allclose(ModalAssuranceCriterion(np.c_[fw, bw], np.c_[fw, bw]), np.eye(2), atol=1e-15)


def test_bad_arguments_raise_input_error():
    r = _AnisotropicRigidRotor()
    with pytest.raises(InputError, match="method"):
        Campbell(r, [0.0], method="fast")
    with pytest.raises(InputError, match="nModes"):
        Campbell(r, [0.0], nModes=0)
    with pytest.raises(InputError, match="speeds"):
        Campbell(r, [])
    with pytest.raises(InputError, match="speed"):
        ModalAnalysis(r, float("nan"))
    with pytest.raises(InputError, match="ndof"):
        ModalAnalysis(object(), 0.0)
    with pytest.raises(InputError, match="refine"):
        CriticalSpeeds(Campbell(r, [0.0, 1.0]), refine=True)


def test_free_free_beam_rigid_modes_left_out_and_first_bending_mode():
    # uniform free-free Euler-Bernoulli beam: (beta L)_1 = 4.730040745, w1 = (beta L)^2 sqrt(EI/(rho A L^4))
    L, d, nE = 1.0, 0.04, 20
    shaft = [ShaftElement(L / nE, d, STEEL, shearDeformation=False, rotaryInertia=False,
                          gyroscopic=False) for _ in range(nE)]
    rotor = RotorModel(shaft)
    res = ModalAnalysis(rotor, 0.0, nModes=4)
    A, I = math.pi * d ** 2 / 4, math.pi * d ** 4 / 64
    w1 = 4.730040745 ** 2 * math.sqrt(STEEL.youngsModulus * I / (STEEL.density * A * L ** 4))
    # rigid-body zeros (returned by eig as ~1e-4 rad/s noise) are not modes; cubic Hermite
    # elements converge as h^4: 20 elements give the first frequency to ~1e-7
    np.testing.assert_allclose(res.dampedFrequencies[:2], w1, rtol=1e-5)
    # spinning free rotor with gyroscopic shaft and a disc (a rigid nutation mode appears):
    # the reduced path agrees with the dense one
    spinning = RotorModel([ShaftElement(L / nE, d, STEEL) for _ in range(nE)],
                          discs=[Disc(5, 4.0, 0.03, 0.016)])
    speeds = [0.0, 1000.0, 3000.0]
    ref = Campbell(spinning, speeds, nModes=8, method="dense", track=False)
    red = Campbell(spinning, speeds, nModes=8, track=False)
    assert _Compare(ref, red) < 1e-4
