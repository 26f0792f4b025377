"""The results report: ``report.md`` (links to the study folders) and ``report.html``
(self-contained: figures embedded as base64 PNG), built from the studies' outcomes.

The report is written for the engineer who signs it: one unit convention (SI; speeds in rpm and
frequencies in Hz in figures), provenance values with their units (dimensionless ones said so),
one damping vocabulary (damping ratio, log decrement), and papers named by their authors. Text
coming from the studies passes :func:`PublicText`, which names the papers instead of internal
labels and drops paths to files that are not part of the repository.
"""

import base64
import datetime
import html
import re
from pathlib import Path

from .io import WriteTextAtomic
from .model.provenance import FIELDS as PROVENANCE_COLUMNS

__all__ = ["WriteReport", "ValidationTableMarkdown", "ProvenanceTableMarkdown", "PublicText", "PAPERS"]

#: the papers behind the studies, as an engineer cites them (internal source labels -> authors, year).
#: Szolc et al.: Vibrations in Physical Systems 27 (2016), the journal header of the paper's text;
#: Pierart & Santos: no year in the paper's text (DTU, about 2015-16), so none is given.
PAPERS = {"000": "Szolc et al. 2016", "001": "Iskakov et al. 2022", "002": "Pierart & Santos"}

_PUBLIC = [
    # a numbered source: the paper's authors
    (re.compile(r"\(?\b[Ss]eeds?[ -_]?(0\d\d)\b\)?"), lambda m: _Paper(m.group(1), m.group(0))),
    # paths to files outside the repository (source texts, a developer's machine)
    (re.compile(r"(?:\.\./)*(?:/work/)?shared/seeds/(0\d\d)_[0-9a-f]+\.txt"), lambda m: PAPERS.get(m.group(1), "the paper")),
    (re.compile(r"(?:/work|/tmp|/home|/root)/[^\s,;)]+"), lambda m: "(file not in the repository)"),
    # confidence tags of the reconstruction notes
    (re.compile(r"\bpaper \(TEXT\)"), lambda m: "paper"),
    (re.compile(r"\s*\b(?:TEXT|RECON)\b"), lambda m: ""),
    # the remaining word: the paper (not a random-number seed)
    (re.compile(r"\b[Tt]he seed's\b"), lambda m: m.group(0)[0] + "he paper's"),
    (re.compile(r"\b[Tt]he seed\b"), lambda m: m.group(0)[0] + "he paper"),
    (re.compile(r"\b[Ss]eed(?= text| Fig| Table| Sec| Eq|:| value| bearing| rig| measured| data|'s)"), lambda m: "paper" if m.group(0)[0] == "s" else "Paper"),
]


def _Paper(number, text):
    name = PAPERS.get(number, "the paper")
    return f"({name})" if text.startswith("(") and text.endswith(")") else name


def PublicText(text):
    """Text for the report: papers named by their authors instead of internal source labels, no paths
    to files outside the repository.

    Example:
        >>> PublicText("Centrifuge (seed 001): the seed's Table 2, see shared/seeds/001_c4f1b4ba64269e8c.txt")
        "Centrifuge (Iskakov et al. 2022): the paper's Table 2, see Iskakov et al. 2022"
    """
    out = str(text)
    for pattern, repl in _PUBLIC:
        out = pattern.sub(repl, out)
    return out


def _Fmt(v):
    if isinstance(v, float):
        return f"{v:.6g}"
    return _Cell(v)


def _Cell(text):
    """Table-cell text: a '|' inside a cell would end it."""
    return str(text).replace("|", "\\|")


def ValidationTableMarkdown(cases):
    """Markdown table of ValidationCase rows."""
    lines = ["| case | computed | reference | rel. error | tolerance | reference kind | pass |",
             "|---|---|---|---|---|---|---|"]
    for c in cases:
        lines.append(f"| {_Cell(PublicText(c.name))} | {_Fmt(float(c.computed))} {c.unit} | "
                     f"{_Fmt(float(c.reference))} {c.unit} | {c.relError:.2e} | {c.tolerance:.1e} | "
                     f"{_Cell(PublicText(c.referenceKind))} | "
                     f"{'yes' if c.passed else '**NO**'} |")
    return "\n".join(lines) + "\n"


def _Unit(row):
    """The unit cell of a provenance row: 'dimensionless' for a number with unit '-' (a choice or a
    text keeps '-'), '' if not given."""
    u = str(row.get("unit", "") or "")
    if u.strip() in ("-", "1"):
        v = row.get("value")
        number = isinstance(v, (int, float)) and not isinstance(v, bool) or (
            isinstance(v, list) and v and all(isinstance(x, (int, float)) for x in v))
        return "dimensionless" if number else "-"
    return u


def _ProvenanceCells(r):
    """The cells of one provenance row as text, in the order of PROVENANCE_COLUMNS."""
    return (PublicText(r.get("quantity", r.get("key", ""))), PublicText(_Fmt(r.get("value", ""))), _Unit(r),
            PublicText(r.get("source", "")), PublicText(r.get("reference", "")), PublicText(r.get("note", "")))


def ProvenanceTableMarkdown(rows):
    """Markdown table of provenance rows (dicts in the schema of :mod:`exurotor.model.provenance`)."""
    if not rows:
        return "(no parameters)\n"
    lines = ["| " + " | ".join(PROVENANCE_COLUMNS) + " |", "|" + "---|" * len(PROVENANCE_COLUMNS)]
    for r in rows:
        lines.append("| " + " | ".join(_Cell(c) for c in _ProvenanceCells(r)) + " |")
    return "\n".join(lines) + "\n"


def _Plain(v):
    """Number or text for an HTML cell (escaped by the caller)."""
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def _MdStudy(name, res, err):
    out = []
    if res is None:
        out.append(f"<a id=\"{name}\"></a>\n\n## {name}: FAILED\n\nThe study raised an error; see `{name}/error.txt`.\n\n```\n"
                   f"{err.strip().splitlines()[-1] if err else ''}\n```\n")
        return "\n".join(out)
    nPass = sum(c.passed for c in res.validation)
    out.append(f"<a id=\"{name}\"></a>\n\n## {PublicText(res.title)}\n\nStudy `{name}` — folder [`{name}/`]({name}/), "
               f"validation {nPass}/{len(res.validation)} pass, key numbers in "
               f"[`{name}/summary.json`]({name}/summary.json).\n")
    if res.notes:
        out.append(PublicText(res.notes).strip() + "\n")
    for fname, caption in res.figures:
        caption = PublicText(caption)
        out.append(f"![{caption}]({name}/{fname})\n\n*{caption}*\n")
    out.append("### Validation\n")
    out.append(ValidationTableMarkdown(res.validation) if res.validation else "(no validation cases)\n")
    out.append("### Provenance of the parameters\n")
    out.append(ProvenanceTableMarkdown(res.provenance))
    return "\n".join(out)


def _HtmlTable(header, rows):
    h = "".join(f"<th>{html.escape(str(c))}</th>" for c in header)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>"


def _InlineMd(text):
    """Very small Markdown subset for study notes: paragraphs, `code`, **bold**, lists."""
    esc = html.escape(text.strip())
    esc = re.sub(r"`([^`]+)`", r"<code>\1</code>", esc)
    esc = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", esc)
    blocks = []
    for para in re.split(r"\n\s*\n", esc):
        lines = para.splitlines()
        if lines and all(l.lstrip().startswith(("- ", "* ")) for l in lines):
            blocks.append("<ul>" + "".join(f"<li>{l.lstrip()[2:]}</li>" for l in lines) + "</ul>")
        else:
            blocks.append(f"<p>{' '.join(lines)}</p>")
    return "\n".join(blocks)


def _HtmlStudy(outDir, name, res, err):
    if res is None:
        last = err.strip().splitlines()[-1] if err else ""
        return (f"<h2>{html.escape(name)}: FAILED</h2><p>The study raised an error "
                f"(see <code>{name}/error.txt</code>):</p><pre>{html.escape(last)}</pre>")
    parts = [f"<h2 id='{name}'>{html.escape(PublicText(res.title))}</h2>"]
    nPass = sum(c.passed for c in res.validation)
    parts.append(f"<p>Study <code>{name}</code>: validation {nPass}/{len(res.validation)} pass.</p>")
    if res.notes:
        parts.append(_InlineMd(PublicText(res.notes)))
    for fname, caption in res.figures:
        caption = PublicText(caption)
        p = Path(outDir) / name / fname
        if p.exists():
            b64 = base64.b64encode(p.read_bytes()).decode("ascii")
            parts.append(f"<figure><img src='data:image/png;base64,{b64}' alt='{html.escape(caption)}'>"
                         f"<figcaption>{html.escape(caption)}</figcaption></figure>")
    rows = [[html.escape(PublicText(c.name)), f"{_Plain(float(c.computed))} {html.escape(c.unit)}",
             f"{_Plain(float(c.reference))} {html.escape(c.unit)}", f"{c.relError:.2e}", f"{c.tolerance:.1e}",
             html.escape(PublicText(c.referenceKind)), "yes" if c.passed else "<b class='fail'>NO</b>"]
            for c in res.validation]
    parts.append("<h3>Validation</h3>" + _HtmlTable(
        ["case", "computed", "reference", "rel. error", "tolerance", "reference kind", "pass"], rows))
    prow = [[html.escape(c) for c in _ProvenanceCells(r)] for r in res.provenance]
    parts.append("<h3>Provenance of the parameters</h3>" +
                 (_HtmlTable(list(PROVENANCE_COLUMNS), prow)
                  if prow else "<p>(none)</p>"))
    return "\n".join(parts)


_CSS = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em;font-size:0.9em}td,th{border:1px solid #ccc;
padding:3px 6px;text-align:left}th{background:#f0f0f0}img{max-width:100%}figure{margin:1em 0}
figcaption{font-style:italic;font-size:0.9em}.fail{color:#b00}code{background:#f4f4f4;padding:0 2px}"""


def WriteReport(outDir, outcomes, quick=False):
    """Write report.md and report.html into ``outDir`` from ``[(name, StudyResult|None, err)]``."""
    outDir = Path(outDir)
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    from . import __version__
    mode = " (quick mode: coarse grids)" if quick else ""
    head = [f"# exurotor results{mode}\n", f"exurotor {__version__}, {stamp}.\n", "| study | status | validation |",
            "|---|---|---|"]
    for name, res, err in outcomes:
        if res is None:
            head.append(f"| {name} | FAILED | — |")
        else:
            n = sum(c.passed for c in res.validation)
            head.append(f"| [{name}](#{name}) | ok | {n}/{len(res.validation)} pass |")
    md = "\n".join(head) + "\n\n" + "\n\n".join(_MdStudy(n, r, e) for n, r, e in outcomes)
    WriteTextAtomic(outDir / "report.md", md)
    rows = []
    for name, res, err in outcomes:
        if res is None:
            rows.append([html.escape(name), "<b class='fail'>FAILED</b>", "—"])
        else:
            n = sum(c.passed for c in res.validation)
            rows.append([f"<a href='#{name}'>{html.escape(name)}</a>", "ok", f"{n}/{len(res.validation)} pass"])
    body = "\n".join(_HtmlStudy(outDir, n, r, e) for n, r, e in outcomes)
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>exurotor results</title>"
            f"<style>{_CSS}</style></head><body><h1>exurotor results{html.escape(mode)}</h1>"
            f"<p>exurotor {__version__}, {stamp}.</p>{_HtmlTable(['study', 'status', 'validation'], rows)}"
            f"{body}</body></html>\n")
    WriteTextAtomic(outDir / "report.html", page)
