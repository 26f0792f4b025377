"""Unbalance and harmonic response against the Jeffcott closed form and the dense solve."""

import math
from pathlib import Path

import numpy as np
import pytest

from exurotor.analysis.jeffcott import JeffcottCriticalSpeed, JeffcottResponse
from exurotor.analysis.response import HarmonicResponse, UnbalanceResponse
from exurotor.errors import InputError
from exurotor.model.components import Disc, LinearBearing, Unbalance
from exurotor.model.material import STEEL
from exurotor.model.rigidrotor import RigidRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement

BENCH = Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml"
EPS = np.finfo(float).eps


def _JeffcottAsRigidRotor(m, kx, ky, cx, cy, U, phase):
    # a rigid rotor with its unbalance at the centre of mass between two equal bearings at +-a:
    # translation decouples from tilt and is exactly the Jeffcott rotor
    b = [LinearBearing(axialPosition=-0.2, kxx=kx / 2, kyy=ky / 2, cxx=cx / 2, cyy=cy / 2),
         LinearBearing(axialPosition=0.2, kxx=kx / 2, kyy=ky / 2, cxx=cx / 2, cyy=cy / 2)]
    return RigidRotorModel(mass=m, polarInertia=0.3, diametralInertia=0.2, bearings=b,
                           unbalanceMagnitude=U, unbalancePhase=phase)


def _Fe17():
    from exurotor.model.modelio import LoadRotorModel
    return LoadRotorModel(BENCH)


def _DenseReference(system, speeds, nodes):
    """Plain dense solve of (K - w^2 M + i w (C + w G)) q = F, independent of the module."""
    out = []
    for s in speeds:
        S = system.Matrices(s).Dense()
        Z = S.K - s * s * S.M + 1j * s * (S.C + s * S.G)
        q = np.linalg.solve(Z, system.UnbalanceForce(s))
        out.append((q, np.linalg.cond(Z)))
    return out


def test_jeffcott_amplitude_and_phase():
    m, kx, ky, cx, cy, U, ph = 15.0, 2e6, 3e6, 400.0, 900.0, 3e-4, 0.7
    r = _JeffcottAsRigidRotor(m, kx, ky, cx, cy, U, ph)
    speeds = np.linspace(20.0, 1200.0, 200)
    res = UnbalanceResponse(r, speeds)
    X, Y = JeffcottResponse(m, kx, ky, cx, cy, U, speeds, phase=ph)
    # closed form vs a 4x4 LU solve: both are a few roundings of the same expression
    np.testing.assert_allclose(res.ResponseX(0), X, rtol=1e-10)
    np.testing.assert_allclose(res.ResponseY(0), Y, rtol=1e-10)
    np.testing.assert_allclose(res.AmplitudeX(0), abs(X), rtol=1e-10)
    np.testing.assert_allclose(res.AmplitudeY(0), abs(Y), rtol=1e-10)
    # phases in degrees (1e-8 deg: the angle of a 1e-10-accurate complex number)
    np.testing.assert_allclose(res.PhaseX(0), np.degrees(np.angle(X)), atol=1e-8)
    np.testing.assert_allclose(res.PhaseY(0), np.degrees(np.angle(Y)), atol=1e-8)


def test_jeffcott_phase_lag_at_critical_speed():
    # at w = sqrt(k/m) the response lags the force by exactly 90 deg (phase of Fx is ph = 0)
    m, k, c, U = 10.0, 1e6, 200.0, 1e-4
    r = _JeffcottAsRigidRotor(m, k, k, c, c, U, 0.0)
    wc = JeffcottCriticalSpeed(m, k)
    res = UnbalanceResponse(r, [wc])
    np.testing.assert_allclose(res.PhaseX(0)[0], -90.0, atol=1e-9)
    # amplitude there: U wc^2 / (c wc) = U wc / c
    np.testing.assert_allclose(res.AmplitudeX(0)[0], U * wc / c, rtol=1e-10)


def test_fast_path_equals_dense_solve_on_fe17_model():
    rotor = _Fe17()
    speeds = np.linspace(10.0, 3000.0, 120)
    res = UnbalanceResponse(rotor, speeds)
    assert res.info["solver"] == "banded"
    ref = _DenseReference(rotor, speeds, res.nodes)
    ld = rotor.lateralDofs
    for i, (q, cond) in enumerate(ref):
        got = np.concatenate([res.X[i], res.Y[i]])
        want = np.concatenate([q[ld[:, 0]], q[ld[:, 1]]])
        err = np.linalg.norm(got - want) / np.linalg.norm(want)
        # two backward-stable LU solves of the same matrix differ by <= ~cond * eps; the model's
        # lightly damped cross-coupled mode makes cond reach ~1e8 near its critical speed
        assert err < max(1e-10, 10.0 * cond * EPS), (speeds[i], err, cond)


def test_fast_path_equals_dense_solve_well_damped():
    shaft = [ShaftElement(1.0 / 17, 0.04, STEEL) for _ in range(17)]
    rotor = RotorModel(shaft, discs=[Disc(6, 8.0, 0.08, 0.045)],
                       bearings=[LinearBearing(0, kxx=2e7, kyy=3e7, cxx=3e3, cyy=3e3),
                                 LinearBearing(17, kxx=1e6, kyy=1.5e6, kxy=2e5, kyx=-2e5, cxx=3e3, cyy=3e3)],
                       unbalances=[Unbalance(6, 2e-4), Unbalance(12, 1e-4, phase=1.0)])
    speeds = np.linspace(10.0, 3000.0, 150)
    fast = UnbalanceResponse(rotor, speeds, nodes=[0, 6, 12, 17])
    dense = UnbalanceResponse(rotor, speeds, nodes=[0, 6, 12, 17], method="dense")
    err = np.abs(np.c_[fast.X, fast.Y] - np.c_[dense.X, dense.Y]).max(axis=1) / \
        np.abs(np.c_[dense.X, dense.Y]).max(axis=1)
    # well-damped (cond < 1e6): the band and dense LU agree to ~1e-12
    assert err.max() < 1e-10


def test_speed_dependent_bearings_fast_equals_dense():
    shaft = [ShaftElement(0.1, 0.04, STEEL) for _ in range(10)]
    tab = [0.0, 1500.0, 3000.0]
    b0 = LinearBearing(0, speeds=tab, kxx=[1e7, 2e7, 3e7], kyy=[1e7, 1.8e7, 2.4e7],
                       kxy=[0, 2e6, 5e6], kyx=[0, -2e6, -5e6], cxx=[2e3, 1.5e3, 1e3], cyy=[2e3, 1.5e3, 1e3])
    rotor = RotorModel(shaft, discs=[Disc(5, 5.0, 0.04, 0.02)],
                       bearings=[b0, LinearBearing(10, kxx=1e7, kyy=1e7, cxx=2e3, cyy=2e3)],
                       unbalances=[Unbalance(5, 1e-4)])
    assert rotor.isSpeedDependent
    speeds = np.linspace(50.0, 3000.0, 60)
    fast = UnbalanceResponse(rotor, speeds, nodes=[5])
    dense = UnbalanceResponse(rotor, speeds, nodes=[5], method="dense")
    np.testing.assert_allclose(fast.X, dense.X, rtol=1e-10)
    np.testing.assert_allclose(fast.Y, dense.Y, rtol=1e-10)


def test_orbit_and_semi_axes():
    m, kx, ky, c, U = 10.0, 1e6, 2e6, 300.0, 1e-4
    r = _JeffcottAsRigidRotor(m, kx, ky, c, c, U, 0.3)
    speeds = np.array([200.0, 380.0, 600.0])
    res = UnbalanceResponse(r, speeds)
    X, Y = JeffcottResponse(m, kx, ky, c, c, U, speeds, phase=0.3)
    for i in range(3):
        x, y = res.Orbit(0, i, nPoints=2001)
        th = np.linspace(0, 2 * math.pi, 2001)
        np.testing.assert_allclose(x, abs(X[i]) * np.cos(th + np.angle(X[i])), atol=1e-12 * abs(X[i]))
        np.testing.assert_allclose(y, abs(Y[i]) * np.cos(th + np.angle(Y[i])), atol=1e-12 * abs(Y[i]))
    major, minor, forward = res.SemiAxes(0)
    for i in range(3):
        # ellipse semi-axes from the eigenvalues of the orbit's second-moment form:
        # [x y] = Re(P e^{i th}), P = [X, Y]; axes^2 = eigenvalues of Re(P P^H)... via SVD of [Re P, Im P]
        A = np.array([[X[i].real, -X[i].imag], [Y[i].real, -Y[i].imag]])
        s = np.linalg.svd(A, compute_uv=False)
        np.testing.assert_allclose([major[i], minor[i]], s, rtol=1e-10)
        # turning direction: sign of the orbit's signed area (x dy - y dx)
        assert forward[i] == (np.linalg.det(A) > 0)


def test_harmonic_response_static_and_synchronous():
    rotor = _Fe17()
    F = np.zeros(rotor.ndof, complex)
    F[4 * 6] = 100.0
    q = HarmonicResponse(rotor, 0.0, F, 0.0)
    K = rotor.Matrices(0.0).K.toarray()
    qs = np.linalg.solve(K, F.real)
    # norm-wise (entries that vanish by symmetry are rounding noise ~1e-20)
    np.testing.assert_allclose(q, qs, rtol=0, atol=1e-10 * np.abs(qs).max())
    # synchronous with the unbalance force: equals the unbalance response at that speed
    s = 700.0
    q = HarmonicResponse(rotor, s, rotor.UnbalanceForce(s), s)
    res = UnbalanceResponse(rotor, [s], nodes=[6])
    np.testing.assert_allclose(q[24], res.X[0, 0], rtol=1e-10)
    np.testing.assert_allclose(q[25], res.Y[0, 0], rtol=1e-10)


def test_unbalance_to_dict_layout():
    r = _JeffcottAsRigidRotor(10.0, 1e6, 1e6, 100.0, 100.0, 1e-4, 0.0)
    speeds = [100.0, 200.0]
    d = UnbalanceResponse(r, speeds).ToDict()
    assert list(d) == ["speeds_rpm", "0"]
    assert list(d["0"]) == ["amplitudeX_m", "amplitudeY_m", "phaseX_deg", "phaseY_deg"]
    np.testing.assert_allclose(d["speeds_rpm"], np.array(speeds) * 30 / math.pi, rtol=1e-15)
    X, Y = JeffcottResponse(10.0, 1e6, 1e6, 100.0, 100.0, 1e-4, np.array(speeds))
    np.testing.assert_allclose(d["0"]["amplitudeX_m"], abs(X), rtol=1e-10)
    np.testing.assert_allclose(d["0"]["phaseY_deg"], np.degrees(np.angle(Y)), atol=1e-8)


def test_memory_of_500_speed_run_is_small():
    import tracemalloc
    rotor = _Fe17()
    speeds = np.linspace(10.0, 3000.0, 500)
    UnbalanceResponse(rotor, speeds[:2])         # imports and caches outside the measurement
    tracemalloc.start()
    res = UnbalanceResponse(rotor, speeds)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    # result: 500 x 18 x 2 complex = 0.29 MB; the banded path holds one 22 x 72 band at a time
    assert res.X.shape == (500, 18)
    assert peak < 20e6


def test_bad_arguments():
    r = _JeffcottAsRigidRotor(10.0, 1e6, 1e6, 100.0, 100.0, 1e-4, 0.0)
    with pytest.raises(InputError, match="nodes"):
        UnbalanceResponse(r, [1.0], nodes=[3])
    with pytest.raises(InputError, match="method"):
        UnbalanceResponse(r, [1.0], method="modal")
    with pytest.raises(InputError, match="speeds"):
        UnbalanceResponse(r, [])
    with pytest.raises(InputError, match="force"):
        HarmonicResponse(r, 0.0, [1.0, 0.0], 10.0)
    with pytest.raises(InputError, match="node"):
        UnbalanceResponse(r, [1.0]).AmplitudeX(2)


class _GrowingCoupling:
    """fe17 rotor plus a cross-coupling k*speed between node 0 and node 17 (absent at speed 0)."""

    def __init__(self, far):
        self.rotor = _Fe17()
        self.ndof, self.lateralDofs = self.rotor.ndof, self.rotor.lateralDofs
        self.i, self.j = (0, 4 * 17 + 1) if far else (0, 1)

    def Matrices(self, speed=0.0):
        import scipy.sparse as sps
        S = self.rotor.Matrices(speed)
        if speed > 0:
            E = sps.csr_matrix(([2e3 * speed, -2e3 * speed], ([self.i, self.j], [self.j, self.i])),
                               shape=S.K.shape)
            S.K = (S.K + E).tocsr()
        return S

    def UnbalanceForce(self, speed):
        return self.rotor.UnbalanceForce(speed)


@pytest.mark.parametrize("far", [False, True])
def test_sparsity_pattern_growing_with_speed(far):
    # a coupling that appears only above speed 0: the pattern is widened (the far entry closes
    # the chain of nodes into a ring, RCM then needs a wider band); the result equals the dense solve
    sys_ = _GrowingCoupling(far)
    speeds = np.linspace(0.0, 2000.0, 41)
    fast = UnbalanceResponse(sys_, speeds, nodes=[6])
    dense = UnbalanceResponse(sys_, speeds, nodes=[6], method="dense")
    assert fast.info["solver"] == "banded"
    assert (fast.info["kl"] + fast.info["ku"] > 14) == far     # fe17 alone: kl = ku = 7
    np.testing.assert_allclose(fast.X, dense.X, rtol=1e-9, atol=1e-12 * np.abs(dense.X).max())


def test_identify_damping_recovers_two_mode_decay():
    from exurotor.analysis.identification import IdentifyDamping
    t = np.linspace(0.0, 0.5, 5001)
    w1, z1, w2, z2 = 2 * np.pi * 40.0, 0.021, 2 * np.pi * 97.0, 0.08
    x = (np.exp(-z1 * w1 * t) * np.cos(w1 * np.sqrt(1 - z1 ** 2) * t + 0.3)
         + 0.4 * np.exp(-z2 * w2 * t) * np.sin(w2 * np.sqrt(1 - z2 ** 2) * t))
    zeta, wd = IdentifyDamping(t, x, [(0.05, 0.9 * w1), (0.1, w2)])
    # exact model of the signal: the fit recovers the closed-form values to round-off
    assert zeta == pytest.approx(z1, rel=1e-8) and wd == pytest.approx(w1 * np.sqrt(1 - z1 ** 2), rel=1e-10)
    with pytest.raises(InputError, match="guesses\\[0\\].w"):
        IdentifyDamping(t, x, [(0.05, -1.0)])


def test_identify_damping_needs_a_real_term_for_a_real_pole():
    """The rig's closed loop (case D, vertical): a mode of 107 Hz, zeta 0.078, and a real pole of 115 1/s of
    equal amplitude (the film's extra coordinates). Fitted after 15 ms by the sinusoid alone, the real pole
    biases the damping by about -10 %; with one real term the fit is exact."""
    from exurotor.analysis.identification import IdentifyDamping
    t = np.linspace(0.0, 0.08, 8001)
    wn, z = 2 * np.pi * 107.0, 0.078
    wd = wn * np.sqrt(1 - z ** 2)
    x = np.exp(-z * wn * t) * np.sin(wd * t) + np.exp(-115.0 * t)
    biased, _ = IdentifyDamping(t, x, [(0.05, wd)], tStart=0.015)
    assert (biased - z) / z < -0.05
    zeta, w = IdentifyDamping(t, x, [(0.05, wd)], tStart=0.015, realDecays=[50.0])
    assert zeta == pytest.approx(z, rel=1e-8) and w == pytest.approx(wd, rel=1e-10)
    with pytest.raises(InputError, match="realDecays\\[0\\]"):
        IdentifyDamping(t, x, [(0.05, wd)], realDecays=[-1.0])
