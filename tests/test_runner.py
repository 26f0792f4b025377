"""The study runner: a failing study is reported and the others still run; files are complete."""

import json
import sys
import textwrap

import pytest

import exurotor.studies as studies
from exurotor.reproduce import RunStudies
from exurotor.errors import InputError

GOOD = textwrap.dedent('''
    import matplotlib.pyplot as plt
    from exurotor.studies.base import StudyResult, ValidationCase
    NAME = "fake_good"; TITLE = "A fake study"
    def Run(outDir, quick=False):
        fig, ax = plt.subplots(); ax.plot([0, 1], [0, 1]); fig.savefig(outDir / "line.png"); plt.close(fig)
        v = [ValidationCase("sqrt2", 2 ** 0.5, 1.41421356, 1e-8)]
        return StudyResult(NAME, TITLE, summary={"x": 1.0}, figures=[("line.png", "a line")],
                           validation=v, provenance=[{"quantity": "k", "value": 1.0, "source": "paper"}])
''')
BAD = textwrap.dedent('''
    NAME = "fake_bad"; TITLE = "A failing study"
    def Run(outDir, quick=False):
        raise RuntimeError("deliberate failure")
''')


@pytest.fixture
def fakeStudies(tmp_path, monkeypatch):
    pkg = tmp_path / "fakestudies"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "good.py").write_text(GOOD)
    (pkg / "bad.py").write_text(BAD)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setitem(studies.STUDIES, "fake_bad", "fakestudies.bad")
    monkeypatch.setitem(studies.STUDIES, "fake_good", "fakestudies.good")
    yield
    for m in ("fakestudies", "fakestudies.good", "fakestudies.bad"):
        sys.modules.pop(m, None)


def test_failed_study_is_reported_and_others_run(tmp_path, fakeStudies):
    out = tmp_path / "results"
    outcomes = RunStudies(["fake_bad", "fake_good"], outDir=out, log=lambda s: None)
    assert [o[0] for o in outcomes] == ["fake_bad", "fake_good"]
    assert outcomes[0][1] is None and "deliberate failure" in outcomes[0][2]
    assert (out / "fake_bad" / "error.txt").read_text().count("deliberate failure") >= 1
    summary = json.loads((out / "fake_good" / "summary.json").read_text())
    assert summary["x"] == 1.0
    val = json.loads((out / "fake_good" / "validation.json").read_text())["cases"][0]
    # sqrt(2) = 1.41421356237..., so the relative error is 1.68e-9 (below 1e-8)
    assert val["passed"] and abs(val["relError"] - 1.676e-9) < 1e-11
    html = (out / "report.html").read_text()
    assert "data:image/png;base64," in html and "FAILED" in html
    assert "fake_good/line.png" in (out / "report.md").read_text()


def test_unknown_study_is_refused_before_any_work(tmp_path):
    with pytest.raises(InputError, match="study = 'nope': must be one of"):
        RunStudies(["nope"], outDir=tmp_path / "r", log=lambda s: None)
    assert not (tmp_path / "r").exists()
