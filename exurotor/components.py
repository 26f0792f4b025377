"""Third-party machine components, discovered through the package entry-point group
``exurotor.components``.

A package publishes a component (a force law class, a bearing class, a builder function, ...)
by declaring an entry point in its ``pyproject.toml``::

    [project.entry-points."exurotor.components"]
    sfd_short = "mypackage.dampers:ShortSqueezeFilmDamper"

After ``pip install mypackage``, ``LoadComponent("sfd_short")`` returns that class. Nothing is
imported until asked for: :func:`ComponentEntryPoints` lists the names without importing, and a
broken entry point (missing module, error on import, missing attribute) raises
:class:`ComponentError` naming the distribution, its version and the entry point. See
docs/extending.md.
"""

import importlib.metadata as md
import warnings

from .errors import ExurotorError, InputError

__all__ = ["GROUP", "ComponentError", "ComponentEntryPoints", "AvailableComponents", "LoadComponent",
           "DescribeComponents"]

#: the entry-point group exurotor reads
GROUP = "exurotor.components"


class ComponentError(ExurotorError, ImportError):
    """A component entry point exists but cannot be loaded (or two packages claim one name).

    Attributes:
        name: the component (entry point) name.
        distribution: 'name version' of the package that declares it.
    """

    def __init__(self, name, distribution, message):
        self.name = name
        self.distribution = distribution
        super().__init__(message)


def _Distribution(ep):
    dist = getattr(ep, "dist", None)
    if dist is None:
        return "unknown distribution"
    try:
        return f"{dist.metadata['Name']} {dist.version}"
    except Exception:  # noqa: BLE001 - damaged metadata: still name what we can
        return str(getattr(dist, "_path", "unknown distribution"))


def ComponentEntryPoints():
    """Dict name -> ``importlib.metadata.EntryPoint`` of the group, without importing anything.

    Raises:
        ComponentError: two distributions declare the same component name.

    Example:
        >>> isinstance(ComponentEntryPoints(), dict)
        True
    """
    out = {}
    for ep in md.entry_points(group=GROUP):
        old = out.get(ep.name)
        if old is not None and old.value != ep.value:
            raise ComponentError(ep.name, _Distribution(ep),
                                 f"component {ep.name!r} is declared twice in entry-point group {GROUP!r}: "
                                 f"'{old.value}' by {_Distribution(old)} and '{ep.value}' by "
                                 f"{_Distribution(ep)}; uninstall one of them")
        out.setdefault(ep.name, ep)  # the same distribution seen twice on sys.path: keep one
    return dict(sorted(out.items()))


def _Load(ep):
    try:
        return ep.load()
    except Exception as e:  # noqa: BLE001 - any import-time failure of a third-party package
        dist = _Distribution(ep)
        raise ComponentError(ep.name, dist,
                             f"component {ep.name!r} (entry point '{ep.name} = {ep.value}' of distribution "
                             f"{dist}, group {GROUP!r}) cannot be loaded: {type(e).__name__}: {e}") from e


def LoadComponent(name):
    """Import and return the object of component ``name``.

    Raises:
        InputError: no such component (the message lists the installed ones).
        ComponentError: the entry point is broken (message names distribution and entry point).

    Example:
        >>> LoadComponent("no-such-component")  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        exurotor.errors.InputError: component 'no-such-component': not installed ...
    """
    eps = ComponentEntryPoints()
    if name not in eps:
        have = ", ".join(eps) or "none"
        raise InputError(f"component {name!r}: not installed (entry-point group {GROUP!r}; installed: {have})")
    return _Load(eps[name])


def AvailableComponents(strict=True):
    """Dict name -> loaded object of every installed component.

    Args:
        strict: True: a broken entry point raises :class:`ComponentError`. False: it is skipped with
            a warning naming it, and the others are returned.
    """
    out = {}
    for name, ep in ComponentEntryPoints().items():
        try:
            out[name] = _Load(ep)
        except ComponentError as e:
            if strict:
                raise
            warnings.warn(str(e), RuntimeWarning, stacklevel=2)
    return out


def DescribeComponents():
    """List of dicts (name, value, distribution) of the installed components, without importing.

    Example:
        >>> all({"name", "value", "distribution"} <= set(d) for d in DescribeComponents())
        True
    """
    return [{"name": n, "value": ep.value, "distribution": _Distribution(ep)}
            for n, ep in ComponentEntryPoints().items()]
