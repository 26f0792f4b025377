"""The Reynolds validation rows (for `exurotor validate`) and the gas_bearing study."""

import json

import numpy as np

from exurotor.reynolds.grid import Grid
from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.perturbation import ActiveForceCoefficients
from exurotor.reynolds.static import SolveStatic
from exurotor.studies.gas_bearing import ValidationCases


def test_validation_rows_all_pass():
    rows = ValidationCases(quick=True)
    names = [r.name for r in rows]
    assert len(names) == len(set(names)) and len(rows) >= 20
    bad = [(r.name, r.computed, r.reference, r.relError) for r in rows if not r.passed]
    assert not bad, bad


def test_active_force_is_linear_in_actuator_sensitivity():
    # B must scale exactly with gapPerInput (second evaluation with a doubled sensitivity)
    b = LoadGasBearing("models/gas_bearing.toml")
    pos = (0.0, -0.1 * b.clearance)
    B1 = ActiveForceCoefficients(SolveStatic(b, pos, grid=Grid(36, 12)))[0]
    b.gapPerInput *= 2.0
    B2 = ActiveForceCoefficients(SolveStatic(b, pos, grid=Grid(36, 12)))[0]
    assert np.allclose(B2, 2.0 * B1, rtol=1e-12, atol=1e-14)


def test_study_quick(tmp_path):
    from exurotor.studies import gas_bearing
    res = gas_bearing.Run(tmp_path, quick=True)
    for f, cap in res.figures:
        assert (tmp_path / f).stat().st_size > 10_000 and cap
    assert all(c.passed for c in res.validation)
    op = res.summary["operatingPoint"]
    # equilibrium force balance and mass balance in the summary (second method: end fluxes)
    assert abs(op["massFlowInjected_kg_s"] / op["massFlowLeaked_kg_s"] - 1) < 1e-9
    json.dumps(res.summary, default=float)          # JSON-able (numpy scalars allowed via default)
    assert res.summary["rationalFit"]["fitError"] < 1e-3
