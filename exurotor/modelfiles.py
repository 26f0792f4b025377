"""Where the shipped machine files (the checkout's ``models/`` folder) are.

In a checkout ``exurotor/_models`` is a link to ``models/``; a wheel carries the files themselves
under that name, so the loaders find them either way.
"""

from pathlib import Path

__all__ = ["ModelsFolder", "ModelFile"]


def ModelsFolder():
    """The folder holding the shipped model files (``models/`` of the checkout)."""
    packaged = Path(__file__).resolve().parent / "_models"
    if packaged.is_dir():
        return packaged
    return Path(__file__).resolve().parents[1] / "models"  # a checkout where the link was not kept


def ModelFile(name):
    """Path of the shipped model file ``name`` (e.g. 'fe17_benchmark.toml').

    Example:
        >>> ModelFile("fe17_benchmark.toml").name
        'fe17_benchmark.toml'
    """
    return ModelsFolder() / name
