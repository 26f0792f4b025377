"""What a study returns, and the validation-row type shared by studies and ``exurotor validate``.

A study is a module in :mod:`exurotor.studies` with::

    NAME = "blower_mrf"          # the --study name
    TITLE = "..."                # one line for the report
    def Run(outDir, quick=False) -> StudyResult

``Run`` writes its PNG figures into ``outDir`` and returns a :class:`StudyResult`; the runner
(:mod:`exurotor.reproduce`) writes ``summary.json``, ``validation.json``, ``validation.md``
atomically next to the figures and builds the report. Long loops inside a study use
:func:`exurotor.progress.Progress`.
"""

import math
from dataclasses import dataclass, field
from typing import Any

__all__ = ["ValidationCase", "StudyResult", "RelativeError"]


def RelativeError(computed, reference):
    """|computed - reference| / |reference| (absolute error if the reference is 0)."""
    c, r = float(computed), float(reference)
    if r == 0.0:
        return abs(c - r)
    return abs(c - r) / abs(r)


@dataclass
class ValidationCase:
    """One row of a V&V table: a computed number against an independent reference.

    Attributes:
        name: what is compared (short, unique within a study).
        computed: the value exurotor computed.
        reference: the independent value (closed form, published number, second method).
        tolerance: allowed relative error (absolute if reference == 0).
        referenceKind: where the reference comes from, e.g. 'closed form', 'paper', 'second method'.
        unit: unit of computed/reference, for the table.
        note: why this tolerance, or anything a reader needs.
    """
    name: str
    computed: float
    reference: float
    tolerance: float
    referenceKind: str = "closed form"
    unit: str = ""
    note: str = ""

    @property
    def relError(self):
        return RelativeError(self.computed, self.reference)

    @property
    def passed(self):
        e = self.relError
        return bool(math.isfinite(e) and e <= self.tolerance)

    def AsDict(self):
        return {"name": self.name, "computed": float(self.computed), "reference": float(self.reference),
                "relError": float(self.relError), "tolerance": float(self.tolerance),
                "passed": self.passed, "referenceKind": self.referenceKind, "unit": self.unit,
                "note": self.note}


@dataclass
class StudyResult:
    """Everything a study produced.

    Attributes:
        name: the study's NAME.
        title: one-line title.
        summary: key numbers (JSON-able dict), written to summary.json.
        figures: list of (fileName, caption) for PNGs written into the study folder.
        validation: list of ValidationCase.
        provenance: list of provenance rows (dicts in the schema of :mod:`exurotor.model.provenance`).
        notes: Markdown text for the report (what the study shows, honest remarks).
    """
    name: str
    title: str
    summary: dict = field(default_factory=dict)
    figures: list = field(default_factory=list)
    validation: list = field(default_factory=list)
    provenance: list = field(default_factory=list)
    notes: str = ""
    extra: Any = None
