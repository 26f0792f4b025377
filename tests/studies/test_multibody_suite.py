"""The multibody validation rows (exurotor validate): every case must pass."""

from exurotor.studies.suites import multibody


def test_multibody_cases_all_pass():
    cases = multibody.ValidationCases(quick=True)
    assert len(cases) == 9
    failed = [(c.name, c.computed, c.reference, c.relError, c.tolerance) for c in cases if not c.passed]
    assert not failed
