"""The sparse-vs-dense validation rows (exurotor.studies.suites.sparse) all pass."""

import pytest

from exurotor.studies.suites import sparse


@pytest.mark.slow
def test_sparse_suite_rows_pass():
    rows = sparse.ValidationCases(quick=True)
    assert len(rows) == 6
    failed = [(r.name, r.relError, r.tolerance) for r in rows if not r.passed]
    assert not failed
