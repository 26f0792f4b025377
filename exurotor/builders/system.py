"""A fresh Exudyn system for studies and scripts that should not touch exudyn themselves."""

import exudyn as exu

__all__ = ["NewSystem", "NodeCoordinates"]


def NewSystem():
    """Return ``(SC, mbs)``: a new ``exudyn.SystemContainer`` and its first ``MainSystem``.

    Keep ``SC`` alive as long as ``mbs`` is used (the container owns the system).

    Example:
        >>> SC, mbs = NewSystem()
        >>> mbs.systemData.NumberOfNodes()
        0
    """
    SC = exu.SystemContainer()
    return SC, SC.AddSystem()


def NodeCoordinates(mbs, node, configuration="current"):
    """Coordinates of ``node`` as a 1-D float array (also for one-coordinate nodes).

    Args:
        mbs: the MainSystem.
        node: node index.
        configuration: 'current' or 'initial'.
    """
    import numpy as np
    cfg = {"current": exu.ConfigurationType.Current, "initial": exu.ConfigurationType.Initial}[configuration]
    q = mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates, configuration=cfg)
    return np.atleast_1d(np.asarray(q, dtype=float))
