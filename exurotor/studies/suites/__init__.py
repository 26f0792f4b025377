"""Validation suites beyond the foundation cases, one module per topic.

Each module here has ``TITLE`` (one line) and ``ValidationCases(quick=False)`` returning a list of
:class:`~exurotor.studies.base.ValidationCase`. They are found by name (no registry to edit):
the ``validation`` study and ``exurotor validate`` run every one of them, in name order.
"""

import importlib
import pkgutil

__all__ = ["SuiteModules"]


def SuiteModules():
    """The suite modules (imported), in name order."""
    names = sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))
    return [importlib.import_module(f"{__name__}.{n}") for n in names]
