"""``exurotor reproduce``: run studies into a results folder (per study a folder with figures,
summary.json, validation.json/.md and provenance.md), then write the report. A failing study is
recorded and the others still run."""

import importlib
import time
import traceback
from pathlib import Path

from .errors import InputError
from .io import WriteJsonAtomic, WriteTextAtomic
from .report import ProvenanceTableMarkdown, ValidationTableMarkdown, WriteReport
from .studies import STUDIES, AvailableStudies
from .studies.base import StudyResult

__all__ = ["RunStudies"]


def _WriteStudyFiles(res: StudyResult, folder: Path, seconds: float):
    summary = dict(res.summary)
    summary.setdefault("study", res.name)
    summary["wallTime_s"] = round(seconds, 3)
    WriteJsonAtomic(folder / "summary.json", summary)
    WriteJsonAtomic(folder / "validation.json", {"cases": [c.AsDict() for c in res.validation]})
    WriteTextAtomic(folder / "validation.md", ValidationTableMarkdown(res.validation))
    WriteTextAtomic(folder / "provenance.md", ProvenanceTableMarkdown(res.provenance))


def RunStudies(names=None, outDir="results", quick=False, log=print):
    """Run the named studies (default: all available) and write results and the report.

    Args:
        names: list of study names (see exurotor.studies.STUDIES) or None for all available.
        outDir: results folder (created).
        quick: coarser grids for a fast look.
        log: function taking one line of text (progress messages).

    Returns:
        list of (name, StudyResult or None, error text or '') in run order.
    """
    available = AvailableStudies()
    if names is None:
        names = available
    for n in names:
        if n not in STUDIES:
            raise InputError(f"study = {n!r}: must be one of {list(STUDIES)}")
        if n not in available:
            raise InputError(f"study = {n!r}: not available in this installation (available: {available})")
    out = Path(outDir)
    out.mkdir(parents=True, exist_ok=True)
    outcomes = []
    for i, n in enumerate(names, 1):
        log(f"[{i}/{len(names)}] study {n} ...")
        folder = out / n
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "error.txt").unlink(missing_ok=True)  # from an earlier failed run
        t0 = time.perf_counter()
        try:
            mod = importlib.import_module(STUDIES[n])
            res = mod.Run(folder, quick=quick)
            dt = time.perf_counter() - t0
            _WriteStudyFiles(res, folder, dt)
            nFail = sum(not c.passed for c in res.validation)
            log(f"[{i}/{len(names)}] study {n}: done in {dt:.1f} s, "
                f"{len(res.validation) - nFail}/{len(res.validation)} validation cases pass")
            outcomes.append((n, res, ""))
        except Exception:  # a failed study is reported; the others still run
            err = traceback.format_exc()
            WriteTextAtomic(folder / "error.txt", err)
            log(f"[{i}/{len(names)}] study {n}: FAILED ({err.strip().splitlines()[-1]})")
            outcomes.append((n, None, err))
    WriteReport(out, outcomes, quick=quick)
    log(f"report: {out / 'report.md'} and {out / 'report.html'}")
    return outcomes
