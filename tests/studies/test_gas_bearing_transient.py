"""Study gas_bearing_transient: the validation model and the linear-vs-nonlinear onset rows."""

import numpy as np
import pytest

from exurotor.model.provenance import SOURCES
from exurotor.studies import STUDIES
from exurotor.studies import gas_bearing_transient as study


def test_model_file_and_registration():
    m = study.LoadWhirlModel()
    assert "gas_bearing_transient" in STUDIES
    assert m.bearingLoad == pytest.approx((0.0, -4.0 * 9.81 / 2))
    assert not m.plain.injectors and len(m.hybrid.injectors) == 4
    assert m.hybrid.gas.supplyPressure == pytest.approx(1.5e5)
    assert {r["source"] for r in m.provenance} <= set(SOURCES)
    assert {"rotor.mass", "hybrid.supplyPressure"} <= {r["quantity"] for r in m.provenance}


@pytest.mark.slow
def test_quick_validation_rows_pass():
    rows = study.ValidationCases(quick=True)
    assert len(rows) == 5
    failed = [(r.name, r.computed, r.reference) for r in rows if not r.passed]
    assert not failed, failed


@pytest.mark.slow
def test_far_above_onset_the_orbit_is_bounded_or_stops_cleanly():
    from exurotor.reynolds.transient import CoarseGrid
    from exurotor.units import RpmToRadPerS
    m = study.LoadWhirlModel()
    run = study.SimulateWhirl(m, m.plain, RpmToRadPerS(11000.0), 0.12, CoarseGrid(m.plain), perturbation=5e-3)
    t, eps = run.eccentricity
    assert np.all(np.isfinite(eps)) and np.all(np.isfinite(run.x))
    if run.stopped:
        assert eps[-1] >= m.simulation["stopFraction"] > eps[-2]
        assert "eccentricity ratio" in run.message
    else:
        assert eps.max() < m.simulation["stopFraction"]
