"""The foundation validation suite that `exurotor validate` prints: every case must pass."""

import pytest

from exurotor.studies.validation import FoundationCases, ShaftConvergence


def test_foundation_cases_all_pass():
    cases = FoundationCases(quick=True)
    assert len(cases) >= 8
    failed = [(c.name, c.computed, c.reference, c.relError, c.tolerance) for c in cases if not c.passed]
    assert not failed


def test_shaft_convergence_orders():
    conv = ShaftConvergence(meshes=(8, 16, 32))
    # Hermite cubics: O(h^4) for Euler-Bernoulli; Nelson Timoshenko element: O(h^2) (constant shear strain)
    assert conv.orderEB[0] == pytest.approx(4.0, abs=0.05)
    assert conv.orderTimoshenko[0] == pytest.approx(2.0, abs=0.1)
