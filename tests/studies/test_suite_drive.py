"""The drive/couplings/static validation rows pass (closed forms and the matrix path; a few seconds)."""

from exurotor.studies.suites import drive


def test_drive_suite_rows_pass():
    cases = drive.ValidationCases(quick=True)
    assert len(cases) == 7
    failed = [(c.name, c.computed, c.reference, c.relError) for c in cases if not c.passed]
    assert not failed
