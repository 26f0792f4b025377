"""State matrix, damped eigenvalues and the whirl rule against closed forms and second methods."""

import math

import numpy as np
import pytest

from exurotor.analysis.complexmodes import ComplexModes
from exurotor.analysis.jeffcott import CentredDiscFrequencies
from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.analysis.statespace import DampedEigenvalues, StateMatrix
from exurotor.analysis.whirl import ForwardRatio, WhirlLabels, WhirlStations
from exurotor.errors import InputError, NumericalError
from exurotor.model.components import LinearBearing
from exurotor.model.rigidrotor import RigidRotorModel, StationMatrix


def test_sdof_eigenvalues_match_closed_form():
    m, c, k = 2.0, 3.0, 800.0
    wn, zeta = math.sqrt(k / m), c / (2.0 * math.sqrt(k * m))
    ref = -zeta * wn + 1j * wn * math.sqrt(1.0 - zeta ** 2)
    S = StateMatrix([[m]], [[k]], [[c]])
    lam = DampedEigenvalues([[m]], [[k]], [[c]], vectors=False)
    # 2x2 eigen-problems: round-off only
    for got in (np.linalg.eigvals(S), lam):
        np.testing.assert_allclose(sorted(got, key=lambda v: v.imag), [ref.conjugate(), ref], rtol=1e-13)


def test_gyroscopic_term_enters_with_the_speed():
    # disc tilt (Jd thetaX'' + Jp W thetaY' + kt thetaX = 0, ...): w = (+-Jp W + sqrt((Jp W)^2 + 4 Jd kt)) / 2 Jd
    Jp, Jd, kt, W = 0.12, 0.07, 3e4, 900.0
    M, K = Jd * np.eye(2), kt * np.eye(2)
    G = np.array([[0.0, Jp], [-Jp, 0.0]])
    f = CentredDiscFrequencies(1.0, Jp, Jd, 1.0, kt, W)
    lam = np.linalg.eigvals(StateMatrix(M, K, np.zeros((2, 2)), G, speed=W))
    # undamped 4x4 problem: eigenvalues on the imaginary axis to round-off
    np.testing.assert_allclose(np.sort(lam.imag[lam.imag > 0]), sorted([f.tiltBackward, f.tiltForward]),
                               rtol=1e-12)


def test_massless_coordinate_uses_the_generalised_problem():
    # mass m on ground spring k0, linked by spring k to a massless point held by damper c:
    # (m l^2 + k0 + k)(k + c l) - k^2 = 0, i.e. c m l^3 + k m l^2 + c (k0 + k) l + k0 k = 0
    m, k0, k, c = 3.0, 2e4, 5e4, 40.0
    M = np.diag([m, 0.0])
    K = np.array([[k0 + k, -k], [-k, k]])
    D = np.diag([0.0, c])
    lam, Phi = DampedEigenvalues(M, K, D)
    ref = np.roots([c * m, k * m, c * (k0 + k), k0 * k])
    # one infinite eigenvalue dropped; the three finite ones agree with the cubic to round-off
    assert len(lam) == 3 and Phi.shape == (2, 3)
    np.testing.assert_allclose(np.sort_complex(lam), np.sort_complex(ref), rtol=1e-9)
    for j in range(3):
        r = (lam[j] ** 2 * M + lam[j] * D + K) @ Phi[:, j]
        assert np.linalg.norm(r) <= 1e-9 * np.linalg.norm(K) * np.linalg.norm(Phi[:, j])


def test_non_symmetric_mass_gives_the_same_eigenvalues():
    # premultiplying the equation by an invertible T changes M, K, D but not the eigenvalues:
    # LU path (T M not symmetric) vs Cholesky path (M symmetric positive definite)
    rng = np.random.default_rng(3)
    n = 4
    A = rng.normal(size=(n, n))
    M = A @ A.T + n * np.eye(n)
    K = np.diag([4.0, 9.0, 16.0, 25.0]) * 1e3
    D = 0.5 * np.eye(n) + np.triu(np.ones((n, n)), 1) - np.tril(np.ones((n, n)), -1)
    T = np.eye(n) + 0.3 * rng.normal(size=(n, n))
    ref = np.sort_complex(DampedEigenvalues(M, K, D, vectors=False))
    got = np.sort_complex(np.linalg.eigvals(StateMatrix(T @ M, T @ K, T @ D)))
    # 8x8, condition of T ~ 10: relative agreement far below 1e-10
    np.testing.assert_allclose(got, ref, rtol=1e-10)


def test_bad_matrices():
    with pytest.raises(InputError):
        StateMatrix(np.eye(2), np.eye(3), np.eye(2))
    with pytest.raises(NumericalError):
        StateMatrix(np.array([[1.0, 2.0], [1.0, 2.0]]), np.eye(2), np.eye(2))


def _CentredDisc(m=10.0, Jp=0.12, Jd=0.07, k=2e6, kTheta=3e4):
    a = math.sqrt(kTheta / k)
    b = [LinearBearing(axialPosition=z, kxx=k / 2, kyy=k / 2) for z in (-a, a)]
    return RigidRotorModel(mass=m, polarInertia=Jp, diametralInertia=Jd, bearings=b)


def test_complex_modes_whirl_of_tilt_modes_at_the_bearings():
    # centred disc: the tilt modes are circular; the upper (stiffened) one is forward
    r, W = _CentredDisc(), 1500.0
    f = CentredDiscFrequencies(10.0, 0.12, 0.07, 2e6, 3e4, W)
    cm = ComplexModes(r, W)
    w = 2 * math.pi * cm.frequencyHz[:cm.nPairs]
    jF, jB = int(np.argmin(abs(w - f.tiltForward))), int(np.argmin(abs(w - f.tiltBackward)))
    assert cm.whirl[jF] == "forward" and cm.whirl[jB] == "backward"
    # a circular whirl is all forward / all backward: ratio 1 / 0 to round-off
    assert cm.forwardRatio[jF] == pytest.approx(1.0, abs=1e-9)
    assert cm.forwardRatio[jB] == pytest.approx(0.0, abs=1e-9)
    # second method: ModalAnalysis classifies the same modes from the centre-of-mass tilt
    res = ModalAnalysis(r, W)
    kF = int(np.argmin(abs(res.dampedFrequencies - f.tiltForward)))
    kB = int(np.argmin(abs(res.dampedFrequencies - f.tiltBackward)))
    assert (res.whirl[kF], res.whirl[kB]) == ("forward", "backward")


def test_whirl_stations_and_forward_ratio():
    b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.35)]
    r = RigidRotorModel(10.0, 0.05, 0.025, b, centerOfMass=0.05)
    T = WhirlStations(r)
    np.testing.assert_array_equal(T, [StationMatrix(-0.25), StationMatrix(0.3)])
    # x = cos, y = sin at station 1 (forward, radius 1) and y = -sin at station 2 (backward, radius 2):
    # forward share 1^2 / (1^2 + 2^2)
    X, Y = np.array([1.0, 2.0]), np.array([-1j, 2j])
    assert float(ForwardRatio(X, Y)) == pytest.approx(0.2, rel=1e-15)
    assert WhirlLabels(np.array([[1.0], [-1j], [2.0], [2j]]), [[0, 1], [2, 3]]) == ["mixed"]
