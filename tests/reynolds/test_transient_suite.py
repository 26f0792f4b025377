"""The transient-film validation rows (exurotor validate) pass; quick mode on the coarse grid."""

import pytest

from exurotor.studies.suites import transient_film


def test_quick_rows_pass():
    rows = transient_film.ValidationCases(quick=True)
    names = [r.name for r in rows]
    assert len(names) == len(set(names))
    assert sum("impedance transient" in n for n in names) == 4
    assert sum("steady transient" in n for n in names) == 6
    failed = [(r.name, r.computed, r.tolerance) for r in rows if not r.passed]
    assert not failed


@pytest.mark.slow
def test_full_rows_pass():
    rows = transient_film.ValidationCases(quick=False)
    assert sum("impedance transient" in r.name for r in rows) == 10     # five whirl ratios, two bearings
    failed = [(r.name, r.computed, r.tolerance) for r in rows if not r.passed]
    assert not failed
