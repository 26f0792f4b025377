"""A constant lateral force at a rotor station (e.g. the static load a bearing carries), in Exudyn.

One ``LoadForceVector`` on the station's position marker: evaluated in C++, no user function in the
step. Used where a bearing's operating point is set by a load of the machine (the share of the
rotor weight on a gas bearing) and the rest of the static load is linear and left out.
"""

import numpy as np

from exudyn.itemInterface import LoadForceVector

from ..errors import InputError
from .stations import StationItems

__all__ = ["CreateStationForce"]


def CreateStationForce(mbs, station, force, name=None):
    """A constant force (Fx, Fy) (N) on a rotor station.

    Args:
        mbs: the MainSystem.
        station: :class:`~exurotor.builders.stations.StationItems` (``FlexibleRotorItems.stations[node]``).
        force: (Fx, Fy) (N), finite.
        name: load name (default Exudyn's).

    Returns:
        The LoadIndex.
    """
    if not isinstance(station, StationItems):
        raise InputError(f"CreateStationForce: station = {station!r}: must be StationItems "
                         "(FlexibleRotorItems.stations[node])")
    f = np.asarray(force, dtype=float).reshape(-1)
    if f.size != 2 or not np.all(np.isfinite(f)):
        raise InputError(f"CreateStationForce: force = {force!r}: must be two finite numbers (N)")
    kw = {} if name is None else {"name": str(name)}
    return mbs.AddLoad(LoadForceVector(markerNumber=station.markerPosition, loadVector=[f[0], f[1], 0.0], **kw))
