"""Exact periodic steady state of scheduled dampers (exurotor.analysis.periodicresponse)."""

import math

import numpy as np
import pytest

from exurotor.analysis.response import HarmonicResponse
from exurotor.analysis.periodicresponse import PeriodicScheduleResponse
from exurotor.model.rigidrotor import StationMatrix
from exurotor.studies.blower_mrf import ConventionModel, DamperInputs
from exurotor.units import RpmToRadPerS

OMEGA_B = RpmToRadPerS(6600.0)


@pytest.fixture(scope="module")
def r2():
    from exurotor.machines.blower import LoadBlowerModel
    return LoadBlowerModel("R2")


def test_ltp_constant_coefficient_equals_harmonic_solution(r2):
    # a constant schedule in the LTP reference is the harmonic solution (exact exponentials vs solve)
    b = ConventionModel(r2, "consistent")
    for c in (0.0, 750.0):
        ltp = PeriodicScheduleResponse(b.rotor, OMEGA_B, DamperInputs(b, 1), np.full(16, c))
        Q = HarmonicResponse(b.rotor, OMEGA_B, b.rotor.UnbalanceForce(OMEGA_B), OMEGA_B,
                             extraDamping=b.MrfDampingMatrix(c))
        assert np.max(np.abs(ltp.initialState[:4] - Q.real)) < 1e-9 * np.max(np.abs(Q))
        for i, z in enumerate(ltp.stations):
            X = StationMatrix(b.rotor.Arm(z)) @ Q
            assert ltp.rms[i] == pytest.approx(math.sqrt(0.5 * np.sum(np.abs(X) ** 2)), rel=1e-9)
        # mean energy of the harmonic state: 1/4 (Q^H K Q + Omega^2 Q^H M Q) (1e-9)
        m = b.rotor.Matrices(OMEGA_B).Dense()
        Eref = 0.25 * float(np.real(Q.conj() @ m.K @ Q + OMEGA_B ** 2 * Q.conj() @ m.M @ Q))
        assert ltp.meanEnergy == pytest.approx(Eref, rel=1e-9)
        # two inputs with the same schedule are the one-current damper (1e-12)
        two = PeriodicScheduleResponse(b.rotor, OMEGA_B, DamperInputs(b, 2), np.full((2, 16), c))
        assert two.rms[0] == pytest.approx(ltp.rms[0], rel=1e-12)
