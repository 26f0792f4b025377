"""Digital PD law, actuator law and the directional mode filter against closed forms."""

import math

import numpy as np
import pytest

from exurotor.control.digital import ActuatorForce, DigitalPD
from exurotor.control.modefilter import ClosedLoopDamping, DirectionalModes
from exurotor.control.pd import PDController
from exurotor.errors import InputError


def test_digital_pd_step_response_equals_the_continuous_law_at_the_samples():
    # continuous u(t) for a step e: Kp e + Kd N e exp(-N t); the exact one-step filter update
    # reproduces it at every sample t_k = k h (round-off only)
    c, h, e = PDController(-2e5, 30.0, 8e3), 1e-5, 3e-6
    pd = DigitalPD(c, h)
    u = np.array([pd.Step(e) for _ in range(200)])
    tk = np.arange(200) * h
    ref = c.Kp * e + c.Kd * c.N * e * np.exp(-c.N * tk)
    assert np.max(np.abs(u - ref)) <= 1e-12 * np.max(np.abs(ref))
    assert not pd.saturated


def test_digital_pd_limit_and_bad_input():
    pd = DigitalPD(PDController(1e5), 1e-5, uLimit=0.5)
    assert pd.Step(1e-4) == 0.5 and pd.Step(-1e-4) == -0.5 and pd.saturated
    with pytest.raises(InputError, match="uLimit"):
        DigitalPD(PDController(1e5), 1e-5, uLimit=0.0)
    with pytest.raises(InputError, match="samplePeriod"):
        DigitalPD(PDController(1e5), -1.0)
    with pytest.raises(InputError, match="axis"):
        ActuatorForce(1.0, "z")
    assert ActuatorForce(9.2, "x").Force(0, 0, 0, 0, u=-2.0) == (-18.4, 0.0)


def _TwoAxisOscillator(kx, ky, c, m=2.0):
    """A point mass on springs kx, ky (N/m) and damper c (N s/m), as a LinearRotorSystem-like object."""
    class Mats:
        def __init__(self):
            self.M, self.K = m * np.eye(2), np.diag([kx, ky])
            self.C, self.G = c * np.eye(2), np.zeros((2, 2))

        def Dense(self):
            return self

    class System:
        def Matrices(self, speed):
            return Mats()
    return System()


def test_directional_modes_closed_form_damping_and_direction():
    # zeta = c / (2 sqrt(k m)) per axis; the stiffer axis is x here, so the first (lowest) mode is y
    kx, ky, c, m = 4e6, 1e6, 300.0, 2.0
    sysm = _TwoAxisOscillator(kx, ky, c, m)
    modes = ClosedLoopDamping(sysm, 0.0, np.eye(2), np.eye(2))
    assert modes.vertical == pytest.approx(c / (2 * math.sqrt(ky * m)), rel=1e-10)
    assert modes.horizontal == pytest.approx(c / (2 * math.sqrt(kx * m)), rel=1e-10)
    assert modes.stable
    # proportional feedback u = Kp (0 - y) with F = u adds stiffness Kp on each axis
    fb = ClosedLoopDamping(sysm, 0.0, np.eye(2), np.eye(2), Kp=1e6)
    assert fb.vertical == pytest.approx(c / (2 * math.sqrt((ky + 1e6) * m)), rel=1e-8)
    # negative feedback beyond the stiffness of y: the y mode diverges statically (real eigenvalue > 0);
    # there is no vertical oscillatory mode, and the error says the loop is unstable
    from exurotor.errors import NumericalError
    with pytest.raises(NumericalError, match="unstable"):
        ClosedLoopDamping(sysm, 0.0, np.eye(2), np.eye(2), Kp=-2e6)
    # below the divergence, the y mode is softened: zeta from the reduced stiffness
    soft = ClosedLoopDamping(sysm, 0.0, np.eye(2), np.eye(2), Kp=-5e5)
    assert soft.vertical == pytest.approx(c / (2 * math.sqrt((ky - 5e5) * m)), rel=1e-8) and soft.stable


def test_directional_modes_needs_both_directions():
    from exurotor.errors import NumericalError
    with pytest.raises(NumericalError, match="vertical"):
        DirectionalModes(np.array([-1 + 100j]), np.array([[1.0], [0.0]], complex), np.eye(2))


def test_sampled_loop_tends_to_the_continuous_loop_at_first_order():
    # a 1-DOF oscillator (100 Hz, zeta 0.02) under the PD law: the zero-order hold delays the law by about
    # h/2, so the sampled eigenvalue differs from the continuous one (ClosedLoopModes) by O(h): halving h
    # halves the difference (ratio 2 +- 5 %), and at h = 1e-5 s it is below 0.1 % of |lambda|
    from exurotor.control.pd import ClosedLoopModes, SampledClosedLoopModes
    wn, z, m = 2 * math.pi * 100.0, 0.02, 2.0
    A = np.array([[0.0, 1.0], [-wn ** 2, -2 * z * wn]])
    B = np.array([[0.0], [1.0 / m]])
    C = np.array([[1.0, 0.0]])
    c = PDController(-2e5, 40.0, 1e3)
    lam, _ = ClosedLoopModes(A, B, C, c.Kp, c.Kd, c.N)
    ref = lam[np.argmax(lam.imag)]
    err = []
    for h in (4e-5, 2e-5, 1e-5):
        ls = SampledClosedLoopModes(A, B, C, c, h)
        err.append(abs(ls[np.argmin(np.abs(ls - ref))] - ref))
    assert err[0] / err[1] == pytest.approx(2.0, rel=0.05) and err[1] / err[2] == pytest.approx(2.0, rel=0.05)
    assert err[2] / abs(ref) < 1e-3
    with pytest.raises(InputError, match="samplePeriod"):
        SampledClosedLoopModes(A, B, C, c, 0.0)
