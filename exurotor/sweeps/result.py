"""Tidy results of a parameter study: one array per parameter and per output, and the CSV file."""

import csv
import io
import json
import math

import numpy as np

from ..io import WriteTextAtomic

__all__ = ["SweepResult"]


class SweepResult:
    """Results of :func:`exurotor.sweeps.RunSweep`, cases in order.

    Attributes:
        taskName: ``module.qualname`` of the task.
        cases: list of the parameter dicts.
        results: list of output dicts (None for failed cases).
        status: (nCases,) str array, 'ok' or 'failed'.
        errors: list of error texts ('' for ok cases).
        cached: (nCases,) bool array, True where the result was read from the cache.
        parameters: dict name -> (nCases,) array of every parameter whose value is a scalar in
            all cases (object array with None where a case lacks it).
        outputs: dict name -> array (nCases, *shape) of every output; numeric outputs of equal
            shape are stacked as float (or complex) arrays with NaN for failed cases, boolean
            outputs (flags such as ``stable``) as bool arrays with False for failed cases (check
            ``status``), others as object arrays with None.

    Example:
        >>> r = SweepResult("t", [{"x": 1.0}, {"x": 2.0}], [{"y": 1.0}, None], ["ok", "failed"],
        ...                 ["", "ValueError: no root"], [False, False])
        >>> r.parameters["x"].tolist(), r.outputs["y"].tolist(), r.failed
        ([1.0, 2.0], [1.0, nan], [1])
    """

    def __init__(self, taskName, cases, results, status, errors, cached):
        self.taskName = taskName
        self.cases = list(cases)
        self.results = list(results)
        self.status = np.array(status, dtype=object).astype(str)
        self.errors = list(errors)
        self.cached = np.asarray(cached, dtype=bool)
        self.parameters = self._Parameters()
        self.outputs = self._Outputs()

    def __len__(self):
        return len(self.cases)

    @property
    def ok(self):
        """(nCases,) bool array: case completed."""
        return self.status == "ok"

    @property
    def failed(self):
        """Indices of failed cases (list of int)."""
        return [i for i, s in enumerate(self.status) if s != "ok"]

    @property
    def nComputed(self):
        """Number of cases computed in this run (not read from the cache)."""
        return int(np.sum(~self.cached))

    def _Parameters(self):
        names = []
        for c in self.cases:
            for k in c:
                if k not in names:
                    names.append(k)
        out = {}
        for k in names:
            vals = [c.get(k) for c in self.cases]
            if any(isinstance(v, (list, dict)) for v in vals):
                continue  # structured fixed data (model tables, speed lists): not a column
            if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
                out[k] = np.array(vals, dtype=float) if any(isinstance(v, float) for v in vals) \
                    else np.array(vals, dtype=int)
            else:
                out[k] = np.array(vals, dtype=object)
        return out

    def _Outputs(self):
        names = []
        for r in self.results:
            if r is not None:
                for k in r:
                    if k not in names:
                        names.append(k)
        out = {}
        n = len(self.results)
        for k in names:
            vals = [None if r is None else r.get(k) for r in self.results]
            present = [v for v in vals if v is not None]
            arrs = [np.asarray(v) for v in present]
            shapes = {a.shape for a in arrs}
            kinds = {a.dtype.kind for a in arrs}
            if len(shapes) == 1 and kinds == {"b"}:
                # flags (e.g. 'stable') stay boolean; a failed case is not known to be True
                shape = shapes.pop()
                a = np.zeros((n,) + shape, dtype=bool)
                for i, v in enumerate(vals):
                    if v is not None:
                        a[i] = np.asarray(v, dtype=bool)
                out[k] = a
                continue
            if len(shapes) == 1 and kinds <= set("biufc"):
                shape = shapes.pop()
                if len(present) == n and len(kinds) == 1 and kinds <= set("biu"):
                    out[k] = np.array(arrs)
                    continue
                dtype = complex if "c" in kinds else float
                a = np.full((n,) + shape, np.nan, dtype=dtype)
                for i, v in enumerate(vals):
                    if v is not None:
                        a[i] = np.asarray(v, dtype=dtype)
                out[k] = a
            else:
                a = np.empty(n, dtype=object)
                for i, v in enumerate(vals):
                    a[i] = v
                out[k] = a
        return out

    def Summary(self):
        """One line: cases, completed, failed, read from cache."""
        nOk = int(np.sum(self.ok))
        return (f"{len(self)} cases: {nOk} completed ({int(np.sum(self.cached))} from cache), "
                f"{len(self) - nOk} failed")

    def Columns(self):
        """List of (column name, list of cell values), in the order :meth:`ToCsv` writes them:
        ``case``, the scalar parameters, the outputs (arrays flattened as ``name[i,j]``),
        ``status``, ``error``."""
        cols = [("case", list(range(len(self))))]
        for k, a in self.parameters.items():
            cols.append((k, list(a)))
        for k, a in self.outputs.items():
            if a.dtype != object and a.ndim > 1:
                for idx in np.ndindex(*a.shape[1:]):
                    label = f"{k}[{','.join(map(str, idx))}]"
                    cols.append((label, [a[(i,) + idx] for i in range(len(self))]))
            else:
                cols.append((k, list(a)))
        cols.append(("status", list(self.status)))
        cols.append(("error", list(self.errors)))
        return cols

    def ToCsv(self, path):
        """Write one row per case (parameters, outputs flattened as ``name[i,j]``, status, error)
        atomically to ``path``; floats with full precision (repr), failed cells empty.

        Args:
            path: the CSV file (its folder is created).

        Returns:
            the Path written.
        """
        cols = self.Columns()
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow([c[0] for c in cols])
        for i in range(len(self)):
            w.writerow([_CsvCell(c[1][i]) for c in cols])
        return WriteTextAtomic(path, buf.getvalue())


def _CsvCell(v):
    """Text of one CSV cell: floats by repr (exact round trip), NaN and None empty, lists as JSON."""
    if v is None:
        return ""
    if isinstance(v, (float, np.floating)):
        return "" if math.isnan(v) else repr(float(v))
    if isinstance(v, (complex, np.complexfloating)):
        return "" if np.isnan(v) else repr(complex(v))
    if isinstance(v, np.ndarray):
        return json.dumps(v.tolist())
    if isinstance(v, (list, dict)):
        return json.dumps(v)
    if isinstance(v, np.generic):
        return str(v.item())
    return str(v)
