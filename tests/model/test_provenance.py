"""The one provenance schema: every shipped model file follows it; bad rows give one-line errors."""

import pytest

from exurotor.errors import ModelFileError
from exurotor.io import ReadTomlFile
from exurotor.model.provenance import FIELDS, SOURCES, ReadProvenance
from exurotor.modelfiles import ModelsFolder

GOOD = {"quantity": "bearing[0].kxx", "value": 2.0e6, "unit": "N/m", "source": "paper", "reference": "Sec. 2"}


@pytest.mark.parametrize("path", sorted(ModelsFolder().glob("*.toml")), ids=lambda p: p.name)
def test_every_model_file_has_rows_in_the_schema(path):
    rows = ReadProvenance(ReadTomlFile(path).get("provenance"), path)
    assert rows, f"{path.name} records no provenance"
    assert all(list(r) == list(FIELDS) and r["source"] in SOURCES and r["unit"] for r in rows)


def test_missing_optional_keys_default_to_empty_text():
    row = ReadProvenance([dict(GOOD)], "m.toml")[0]
    assert row["note"] == "" and row["reference"] == "Sec. 2" and row["value"] == 2.0e6


@pytest.mark.parametrize("change, key, message", [
    ({"source": "seed"}, "provenance[0].source", "must be one of paper, reconstructed, calibrated, defined"),
    ({"unit": None}, "provenance[0].unit", "missing"),
    ({"unit": ""}, "provenance[0].unit", "must not be empty"),
    ({"kind": "x"}, "provenance[0].kind", "unknown key"),
    ({"value": True}, "provenance[0].value", "must be a number, a string or a list of numbers"),
    ({"value": {"a": 1}}, "provenance[0].value", "must be a number, a string or a list of numbers"),
    ({"reference": ""}, "provenance[0].reference", "missing: a 'paper' row"),
    ({"source": "calibrated", "reference": None}, "provenance[0].reference", "missing: a 'calibrated' row"),
    ({"note": 3}, "provenance[0].note", "must be a string"),
])
def test_bad_row_names_file_and_key(change, key, message):
    row = {k: v for k, v in {**GOOD, **change}.items() if v is not None}
    with pytest.raises(ModelFileError) as info:
        ReadProvenance([row], "m.toml")
    assert info.value.key == key and message in str(info.value) and "\n" not in str(info.value)
    assert str(info.value).startswith(f"m.toml: {key}")


@pytest.mark.parametrize("rows, key", [({"source": "x"}, "provenance"), (["text"], "provenance[0]")])
def test_bad_table_form(rows, key):
    with pytest.raises(ModelFileError) as info:
        ReadProvenance(rows, "m.toml")
    assert info.value.key == key


def test_no_rows():
    assert ReadProvenance(None, "m.toml") == []
