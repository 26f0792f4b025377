"""The reduced-order rotor validation rows (exurotor validate): every case must pass."""

import pytest

from exurotor.studies.suites import reduced


@pytest.mark.slow
def test_reduced_cases_all_pass():
    cases = reduced.ValidationCases(quick=True)
    assert len(cases) == 7
    failed = [(c.name, c.computed, c.reference, c.relError, c.tolerance) for c in cases if not c.passed]
    assert not failed
