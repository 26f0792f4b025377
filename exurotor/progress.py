"""Progress display for long runs (tqdm on stderr; silent when disabled)."""

import os
import sys

__all__ = ["Progress", "ProgressEnabled"]


def ProgressEnabled():
    """Progress bars are shown unless EXUROTOR_NO_PROGRESS is set."""
    return not os.environ.get("EXUROTOR_NO_PROGRESS")


def Progress(iterable=None, desc="", total=None, enabled=None, **kw):
    """Wrap an iterable in a tqdm progress bar on stderr.

    Args:
        iterable: what to iterate over.
        desc: label shown before the bar.
        total: number of items, if ``iterable`` has no len().
        enabled: force on/off; default from :func:`ProgressEnabled`.
        **kw: further ``tqdm`` arguments.

    Returns:
        the tqdm bar (iterate over it, or call ``update(n)`` and ``close()``).

    Example:
        >>> [x for x in Progress(range(3), desc="cases", enabled=False)]
        [0, 1, 2]
    """
    from tqdm.auto import tqdm
    if enabled is None:
        enabled = ProgressEnabled()
    return tqdm(iterable, desc=desc, total=total, disable=not enabled, file=sys.stderr,
                leave=False, dynamic_ncols=True, **kw)
