"""Lazy re-exports for package ``__init__`` files: names resolve on first use, so that
``import exurotor`` stays cheap (no scipy, exudyn or matplotlib until needed)."""

import importlib

__all__ = ["LazyExports"]


def LazyExports(packageName, table):
    """Return (__getattr__, __dir__, __all__) for a package that re-exports ``table``.

    Args:
        packageName: the package's ``__name__``.
        table: dict mapping submodule name (relative, e.g. '.static') to the list of names it exports.
    """
    where = {name: mod for mod, names in table.items() for name in names}

    def __getattr__(name):
        mod = where.get(name)
        if mod is None:
            raise AttributeError(f"module {packageName!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(mod, packageName), name)
        globals_ = importlib.import_module(packageName).__dict__
        globals_[name] = value  # cache: next access is a plain attribute
        return value

    def __dir__():
        return sorted(where)

    return __getattr__, __dir__, sorted(where)
