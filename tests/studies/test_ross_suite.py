"""The 'ross' validation suite that `exurotor validate` prints: every row must pass."""

import pytest

from exurotor.studies.suites import ross


@pytest.mark.slow
def test_ross_suite_all_pass():
    cases = ross.ValidationCases(quick=False)
    assert len(cases) >= 14
    failed = [(c.name, c.computed, c.reference, c.relError, c.tolerance) for c in cases if not c.passed]
    assert not failed


def test_ross_suite_quick_rows_pass():
    cases = ross.ValidationCases(quick=True)
    failed = [(c.name, c.computed, c.reference, c.relError, c.tolerance) for c in cases if not c.passed]
    assert not failed
    names = " ".join(c.name for c in cases)
    for topic in ("tapered", "static sag", "UCS Jeffcott", "half-power AF", "level I", "ROSS rotor file"):
        assert topic in names
