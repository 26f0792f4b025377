"""Hinged vertical rotor builder (exurotor.builders.hinged) against closed forms."""

import math

import numpy as np
import pytest

pytest.importorskip("exudyn")

from exurotor.builders.hinged import CreateHingedRotor, HingedRotorEigenvalues
from exurotor.builders.simulate import SimulateTime
from exurotor.builders.system import NewSystem
from exurotor.errors import InputError
from exurotor.laws.linear import LinearBearingLaw

# a rotor hinged above z = 0 (so that every length is measured from the hinge, not the origin)
M, JP, JD, G = 12.0, 0.04, 0.15, 9.81
ZH, ZC, ZS = 0.1, 0.5, 0.4          # hinge, disc centre, support (m)
JH = JD + M * (ZC - ZH) ** 2        # transverse inertia about the hinge


def TiltStiffness(k):
    """k (z_s - z_h)^2 - m g (z_c - z_h): support moment minus gravity destiffening (N m/rad)."""
    return k * (ZS - ZH) ** 2 - M * G * (ZC - ZH)


def test_tilt_frequencies_at_rest_vs_closed_form():
    # sqrt((k l^2 - m g a) / J_h) per axis; the gravity term is 2.7 % of K (1.3 % of the frequency),
    # a hinge mistaken for z = 0 would be 8 %. Measured 1.1e-7 / 1.5e-7: the joint compliance
    # (1e10 N/m, scales as 1/kj), so 1e-6 discriminates both
    kx, ky = 2e4, 3e4
    lam = HingedRotorEigenvalues(M, JP, JD, ZC, ZS, LinearBearingLaw(kxx=kx, kyy=ky), hingePosition=ZH,
                                 gravity=[0.0, 0.0, -G], jointStiffness=1e10)
    ref = np.array([math.sqrt(TiltStiffness(k) / JH) for k in (kx, ky)])
    assert len(lam) == 2
    assert np.max(np.abs(lam.imag / ref - 1)) < 1e-6
    assert np.max(np.abs(lam.real)) < 1e-8 * ref[0]   # undamped support, 1 % joint damping decoupled


@pytest.mark.parametrize("speed", [50.0, 300.0])
def test_gyroscopic_split_vs_closed_form(speed):
    # isotropic support: J_h w^2 -/+ Jp Omega w - K = 0 gives the backward and forward whirl
    # w = (sqrt((Jp Omega)^2 + 4 J_h K) -/+ Jp Omega) / (2 J_h); the split is 3 % / 20 % of w.
    # Measured <= 2.3e-7 (joint compliance as at rest)
    k = 2e4
    lam = HingedRotorEigenvalues(M, JP, JD, ZC, ZS, LinearBearingLaw(kxx=k, kyy=k), speed=speed,
                                 hingePosition=ZH, gravity=[0.0, 0.0, -G], jointStiffness=1e10)
    d = math.sqrt((JP * speed) ** 2 + 4 * JH * TiltStiffness(k))
    ref = np.array([d - JP * speed, d + JP * speed]) / (2 * JH)
    assert np.max(np.abs(lam.imag / ref - 1)) < 1e-6


def test_free_tilt_oscillation_weight_on_axis():
    # time history of the built rotor (ideal joint, weight as a load at the disc centre, initial tilt):
    # the support point oscillates at sqrt(K / J_h) with amplitude (z_s - z_h) theta0
    k, theta = 2e4, 1e-4
    omega = math.sqrt(TiltStiffness(k) / JH)
    SC, mbs = NewSystem()
    items = CreateHingedRotor(mbs, M, JP, JD, ZC, ZS, LinearBearingLaw(kxx=k, kyy=k), hingePosition=ZH,
                              gravity=[0.0, 0.0, -G], gravityAt="axis", initialTilt=[theta, 0.0], sensorPositions=[ZS])
    mbs.Assemble()
    SimulateTime(mbs, 0.8, stepSize=1e-4, solver="GeneralizedAlpha", spectralRadius=1.0, progress=False)
    t, x, y = items.Displacement(ZS)
    s = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    tc = t[s] - x[s] * (t[s + 1] - t[s]) / (x[s + 1] - x[s])
    measured = 2 * math.pi * (len(tc) - 1) / (tc[-1] - tc[0])
    # measured 7e-7: GA period error (omega h)^2 / 12 and the crossing interpolation; the gravity
    # term is 1.3e-2 of omega, so 2e-5 discriminates
    assert len(tc) >= 3
    assert abs(measured / omega - 1) < 2e-5
    # amplitude (z_s - z_h) theta0: measured -1.7e-9 = sin(theta0)/theta0 - 1; an arm from z = 0
    # would be 33 % off
    assert abs(np.max(np.abs(x)) / ((ZS - ZH) * theta) - 1) < 1e-6


def test_bad_arguments_raise_before_building():
    SC, mbs = NewSystem()
    law = LinearBearingLaw(kxx=2e4, kyy=2e4)
    with pytest.raises(InputError, match="supportPosition"):
        CreateHingedRotor(mbs, M, JP, JD, ZC, ZH, law, hingePosition=ZH)
    with pytest.raises(InputError, match="gravityAt"):
        CreateHingedRotor(mbs, M, JP, JD, ZC, ZS, law, gravity=[0.0, 0.0, -G], gravityAt="below")
    with pytest.raises(InputError, match="initialTilt"):
        CreateHingedRotor(mbs, M, JP, JD, ZC, ZS, law, initialTilt=[0.1])
    assert mbs.systemData.NumberOfObjects() == 0
