"""Provenance of model parameters: where each number of a model file comes from.

Every model file records its parameters' origin as an array of tables, one row per quantity::

    [[provenance]]
    quantity = "bearing[0].kxx"     # dotted key of the value in this file, or a named quantity
    value = 2.0e6                   # the number (or a short string for a choice)
    unit = "N/m"                    # SI unit; "-" for dimensionless
    source = "paper"                # paper | reconstructed | calibrated | defined
    reference = "Szolc et al., Sec. 2"   # where in the paper, or what it was calibrated to
    note = "why / how it was chosen"

``source``: "paper" = stated in the paper; "reconstructed" = chosen or derived here because the
paper does not give it; "calibrated" = fitted to the data named in ``reference`` (never then
reported as a prediction); "defined" = a validation model of our own. :func:`ReadProvenance` is
the one reader; loaders and studies show provenance only through it.
"""

from ..errors import ModelFileError

__all__ = ["SOURCES", "FIELDS", "ReadProvenance"]

#: allowed values of ``source``
SOURCES = ("paper", "reconstructed", "calibrated", "defined")
#: the keys of a row, in the order they are shown
FIELDS = ("quantity", "value", "unit", "source", "reference", "note")
_REQUIRED = ("quantity", "value", "unit", "source")


def _Value(v):
    """True for the value kinds a row may hold: a number, a short text, or a list of numbers."""
    if isinstance(v, (int, float, str)):
        return True
    return isinstance(v, list) and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)


def ReadProvenance(rows, source):
    """Check provenance rows against the schema and return them as plain dicts.

    Args:
        rows: the ``[[provenance]]`` array of a model file (list of dicts), or None (no rows).
        source: the file (or module) the rows come from, named in errors.

    Returns:
        list of dicts with exactly the keys :data:`FIELDS` (``reference`` and ``note`` default to
        '').

    Raises:
        ModelFileError: a row is not a table, misses a required key, has an unknown key, a value of
            the wrong kind, or a ``source`` outside :data:`SOURCES`; ``reference`` is empty for a
            'paper' or 'calibrated' row. The message names the file and the row's key.

    Example:
        >>> ReadProvenance([{"quantity": "rotor.mass", "value": 60.13, "unit": "kg", "source": "paper",
        ...                  "reference": "Sec. 4"}], "m.toml")[0]["note"]
        ''
        >>> ReadProvenance([{"quantity": "k", "value": 1.0, "unit": "N/m", "source": "seed"}], "m.toml")
        Traceback (most recent call last):
        ...
        exurotor.errors.ModelFileError: m.toml: provenance[0].source = 'seed': must be one of paper, reconstructed, calibrated, defined
    """
    if rows is None:
        return []
    if not isinstance(rows, list):
        raise ModelFileError(source, "provenance", f"must be an array of tables [[provenance]] with keys "
                                                   f"{', '.join(FIELDS)}; got a {type(rows).__name__}")
    out = []
    for i, row in enumerate(rows):
        key = f"provenance[{i}]"
        if not isinstance(row, dict):
            raise ModelFileError(source, key, f"must be a table, got {type(row).__name__}")
        unknown = sorted(set(row) - set(FIELDS))
        if unknown:
            raise ModelFileError(source, f"{key}.{unknown[0]}", f"unknown key; allowed: {', '.join(FIELDS)}")
        for k in _REQUIRED:
            if k not in row:
                raise ModelFileError(source, f"{key}.{k}", f"missing (required: {', '.join(_REQUIRED)})")
        for k in ("quantity", "unit", "source", "reference", "note"):
            if not isinstance(row.get(k, ""), str):
                raise ModelFileError(source, f"{key}.{k}", f"= {row[k]!r}: must be a string")
        if not row["quantity"] or not row["unit"]:
            k = "quantity" if not row["quantity"] else "unit"
            raise ModelFileError(source, f"{key}.{k}", "must not be empty (use '-' for a dimensionless unit)")
        if row["source"] not in SOURCES:
            raise ModelFileError(source, f"{key}.source", f"= {row['source']!r}: must be one of {', '.join(SOURCES)}")
        if isinstance(row["value"], bool) or not _Value(row["value"]):
            raise ModelFileError(source, f"{key}.value", f"= {row['value']!r}: must be a number, a string or a "
                                                         f"list of numbers")
        if row["source"] in ("paper", "calibrated") and not row.get("reference"):
            raise ModelFileError(source, f"{key}.reference", f"missing: a '{row['source']}' row names where in the "
                                                             f"paper (or what data) it comes from")
        out.append({k: row.get(k, "") for k in FIELDS})
    return out
