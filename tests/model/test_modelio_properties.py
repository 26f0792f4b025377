"""Property test of the model-file reader: any value of any type at any key of a valid file gives a
model or a ModelFileError naming the file, never another exception (bounded number of examples)."""

import copy
import warnings
from pathlib import Path

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

from exurotor.errors import ModelFileError  # noqa: E402
from exurotor.io import ReadTomlFile  # noqa: E402
from exurotor.model.modelio import RotorModelFromDict  # noqa: E402

EXAMPLE = ReadTomlFile(Path(__file__).resolve().parents[2] / "models" / "example_rotor.toml")

_FLOATS = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                    st.sampled_from([0.0, -0.0, 1e-320, 1e-300, 1e200, 1e308, -1e6, 5e-324]))
_SCALARS = st.one_of(_FLOATS, st.integers(-10 ** 20, 10 ** 20), st.booleans(), st.text(max_size=8))
_VALUES = st.one_of(_SCALARS, st.lists(_SCALARS, max_size=4),
                    st.dictionaries(st.text(max_size=6), _SCALARS, max_size=3))


def _Paths(d, prefix=()):
    """Every (path) to a value in the nested dict/list structure."""
    out = []
    items = d.items() if isinstance(d, dict) else enumerate(d)
    for k, v in items:
        out.append(prefix + (k,))
        if isinstance(v, (dict, list)):
            out += _Paths(v, prefix + (k,))
    return out


PATHS = _Paths(EXAMPLE)


def _Set(d, path, value):
    for k in path[:-1]:
        d = d[k]
    if value is _DELETE:
        del d[path[-1]]
    else:
        d[path[-1]] = value


_DELETE = object()


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(PATHS), st.one_of(_VALUES, st.just(_DELETE))), min_size=1, max_size=3))
def test_any_value_gives_a_model_or_a_model_file_error(changes):
    data = copy.deepcopy(EXAMPLE)
    for path, value in changes:
        try:
            _Set(data, path, value)
        except (KeyError, IndexError, TypeError):
            pass  # an earlier change removed or replaced the parent
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            model = RotorModelFromDict(data, source="m.toml")
    except ModelFileError as e:
        assert str(e).startswith("m.toml") and "\n" not in str(e)
        return
    # a model that loads has finite matrices
    S = model.Matrices(0.0).Dense()
    for A in (S.M, S.K, S.C, S.G):
        assert np.all(np.isfinite(A))


@settings(max_examples=40, deadline=None)
@given(st.dictionaries(st.sampled_from(["name", "shaft", "disc", "bearing", "materials", "unbalance", "pointMass",
                                        "gyroscopic", "axialOffset", "provenance", "other"]), _VALUES, max_size=4))
def test_random_top_level_tables_give_a_model_file_error(data):
    with pytest.raises(ModelFileError):
        RotorModelFromDict(data, source="m.toml")


@settings(max_examples=40, deadline=None)
@given(st.text(max_size=200))
def test_random_text_files(tmp_path_factory, text):
    from exurotor.model.modelio import LoadRotorModel
    p = tmp_path_factory.mktemp("t") / "m.toml"
    p.write_text(text, encoding="utf-8")
    with pytest.raises(ModelFileError):
        LoadRotorModel(p)  # no text of 200 characters is a rotor (it has no [[shaft]] with material)
