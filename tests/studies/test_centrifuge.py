"""Seed 001 study: the quick run writes every figure and summary key, and its validation rows pass."""

import json
import math

import pytest

pytest.importorskip("exudyn")

from exurotor.analysis.averaging import IdealInstabilityThreshold, NonIdealInstabilityThreshold
from exurotor.analysis.centrifuge import CentrifugeCriticalSpeeds, DimensionlessParameters
from exurotor.machines.centrifuge import LoadCentrifugeModel
from exurotor.studies import centrifuge as study

PASSAGE_KEYS = ("aMax", "OmegaAtMax", "u1AtJump")


@pytest.fixture(scope="module")
def quickRun(tmp_path_factory):
    out = tmp_path_factory.mktemp("centrifuge")
    return out, study.Run(out, quick=True)


def test_study_identity():
    assert study.NAME == "centrifuge" and study.TITLE


def test_quick_run_summary_keys_and_values(quickRun):
    out, res = quickRun
    s = json.loads(json.dumps(res.summary))          # JSON-able
    m = LoadCentrifugeModel("centrifuge")
    d = DimensionlessParameters(m, isotropic=True)
    w1, w2 = CentrifugeCriticalSpeeds(m)
    # top-level numbers equal an independent evaluation of the analytic modules (exact) and the paper
    assert s["omega1_rad_s"] == pytest.approx(w1, rel=1e-12) and s["omega1_rad_s"] == pytest.approx(64.94, abs=0.005)
    assert s["omega2_rad_s"] == pytest.approx(w2, rel=1e-12) and s["omega2_rad_s"] == pytest.approx(71.34, abs=0.005)
    assert s["e_over_r"] == pytest.approx(0.0346, abs=5e-5)       # printed digits
    assert s["JP1"] == pytest.approx(0.021, abs=5e-4)              # paper rounds 0.02143
    base = d.Averaged(je=0.0)
    assert s["mu3VanishIdeal"] == pytest.approx(IdealInstabilityThreshold(base), rel=1e-9)
    assert s["mu3VanishIdeal"] == pytest.approx(0.03788, rel=0.01)   # paper, 0.6 % convention offset
    assert s["mu3VanishNonideal"] == pytest.approx(NonIdealInstabilityThreshold(base, "A"), rel=1e-9)
    assert s["mu3VanishNonideal"] == pytest.approx(0.0565, rel=0.01)
    # the paper's numbers under its own readings: Appendix A drops the gravity moments from the equations
    # while the time scale keeps them (w0^2 = c1 l0^2 / (c1 l0^2 - m g L), closed form here)
    conv = {c["reading"][:40]: c for c in s["idealThresholdConventions"]}
    appA = next(c for c in s["idealThresholdConventions"] if not c["gravityInEquations"] and c["timeScale"] != 65.0)
    kc = m.stiffnessX * m.supportHeight ** 2
    assert appA["omega0Sq"] == pytest.approx(kc / (kc - m.mass * m.gravity * m.diskHeight), rel=1e-14)
    assert appA["mu3Star"] == pytest.approx(IdealInstabilityThreshold(base.With(omega0Sq=appA["omega0Sq"])), rel=1e-9)
    assert len(conv) == 5
    # hypothesis A: a band over the window and lambda; its unbounded, lambda = 1 corner is C3 / sqrt(3)
    sens = s["nonIdealThresholdSensitivity"]
    corner = [r for r in sens["hypothesisA"] if r["speedWindow"] == "unbounded" and r["lambdaLabel"] == "1"][0]
    assert corner["mu3Star"] == pytest.approx(base.C3 / math.sqrt(3.0), rel=1e-12)
    lo, hi = sens["hypothesisABand"]
    assert lo <= s["mu3VanishNonideal"] <= hi
    # hypothesis B at the model's chi = 1, in the summary as in the prose
    assert s["hypothesisB"]["mu3Star_chi1"] == pytest.approx(s["mu3VanishNonidealHypothesisB_chi1"], rel=1e-12)
    assert f"{s['hypothesisB']['mu3Star_chi1']:.4f}" in res.notes
    for key in ("passageUp", "passageDown"):
        for src in ("ideal", "nonideal"):
            entry = s[key][src]
            for k in PASSAGE_KEYS:
                assert math.isfinite(entry[k])
                for method in ("full", "averaged", "exudyn"):
                    assert math.isfinite(entry["byMethod"][method][k])
            # the three methods describe the same passage: aMax within 3 % (averaged: first approximation),
            # Exudyn within 1 % of the full equations (geometric nonlinearity of the 0.1 rad tilt)
            assert entry["byMethod"]["exudyn"]["aMax"] == pytest.approx(entry["aMax"], rel=1e-2)
            assert entry["byMethod"]["averaged"]["aMax"] == pytest.approx(entry["aMax"], rel=3e-2)
    # the run-up passes the resonance: the hard support carries the whirl beyond the linear natural
    # frequency wn = 1/sqrt(1 - j) before it escapes, and the run-down jumps at a lower speed (hysteresis)
    up, dn = s["passageUp"]["nonideal"], s["passageDown"]["nonideal"]
    wn = 1.0 / math.sqrt(1.0 - d.j)
    assert up["OmegaAtMax"] > wn + 0.05
    assert up["u1AtJump"] > dn["u1AtJump"] + 0.05


def test_quick_run_figures_and_validation(quickRun):
    out, res = quickRun
    assert len(res.figures) >= 6
    for name, caption in res.figures:
        assert (out / name).stat().st_size > 10_000 and caption
    assert len(res.validation) >= 10
    failed = [c.name for c in res.validation if not c.passed]
    assert not failed, failed
    assert any(r["source"] == "paper" for r in res.provenance)
    assert any("eps" in r["quantity"] for r in res.provenance)


def test_validation_cases_standalone():
    rows = study.ValidationCases(quick=True)
    names = [r.name for r in rows]
    assert len(names) == len(set(names))
    assert all(r.passed for r in rows), [(r.name, r.computed, r.reference) for r in rows if not r.passed]


def test_linearised_exudyn_centrifuge_gives_its_critical_speeds_as_response_peaks():
    """CentrifugeLinearSystem (Exudyn's linearisation mapped onto support and disc stations): its
    eigenvalues are Exudyn's hinged-rotor eigenvalues, and its unbalance response peaks at the
    closed-form critical speeds (x at omega1 with c11, y at omega2 with c12)."""
    import numpy as np
    from scipy.optimize import minimize_scalar
    from exurotor.analysis.centrifuge import CentrifugeCriticalSpeeds
    from exurotor.analysis.modalanalysis import ModalAnalysis
    from exurotor.analysis.response import UnbalanceResponse
    from exurotor.machines.centrifuge import LoadCentrifugeModel
    from exurotor.studies.centrifuge_mbs import CentrifugeEigenvalues, CentrifugeLinearSystem
    model = LoadCentrifugeModel("centrifuge")
    system = CentrifugeLinearSystem(model)
    np.testing.assert_allclose(ModalAnalysis(system, 50.0, nModes=2).eigenvalues, CentrifugeEigenvalues(model, 50.0),
                               rtol=1e-9)
    w1, w2 = CentrifugeCriticalSpeeds(model)
    for w, amplitude in ((w1, "AmplitudeX"), (w2, "AmplitudeY")):
        peak = minimize_scalar(lambda s: -getattr(UnbalanceResponse(system, [s], nodes=[0]), amplitude)(0)[0],
                               bounds=(0.98 * w, 1.02 * w), method="bounded", options={"xatol": 1e-6 * w})
        # damping ratio 0.005 moves the peak by about zeta^2 = 2.5e-5; the joint compliance by 1e-7
        assert peak.x == pytest.approx(w, rel=1e-4)
