"""The runnable examples in the docstrings stay runnable (and their printed numbers right)."""

import doctest
import importlib
import pkgutil

import pytest

import exurotor

pytest.importorskip("exudyn")  # imported once here: its start-up notes are not part of any example

MODULES = sorted(m.name for m in pkgutil.walk_packages(exurotor.__path__, "exurotor."))


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # examples that write files write them here
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} docstring examples failed in {name}"
