"""Forward/backward whirl of complex mode shapes (the rule of docs/conventions.md, one place).

At a station with complex (x, y) amplitudes (X, Y) the motion ``x + i y`` of ``Re(v e^{i w t})``
(w > 0, spin about +z) splits into a forward circle of radius ``|X + iY|/2`` and a backward one of
radius ``|X - iY|/2``. A mode is *forward* if the forward circle is the larger at every station
whose amplitude ``max(|X + iY|, |X - iY|)`` exceeds ``threshold`` (1e-3) of the largest,
*backward* if the backward one is everywhere, else *mixed*. A mode without translation at any
station (a pure tilt mode) is classified by the station tilts, with x -> thetaY, y -> -thetaX.

Stations are either coordinate pairs (``lateralDofs``, int (nStations, 2)) or, for
:class:`~exurotor.analysis.complexmodes.ComplexModes`, (2 x n) matrices that pick the (x, y)
displacement of a point (:func:`WhirlStations`).

Example:
    >>> import numpy as np
    >>> WhirlDirection(np.array([1.0, -1j]), np.array([[0, 1]]))
    'forward'
"""

import numpy as np

from ..errors import InputError

__all__ = ["WhirlDirection", "WhirlLabels", "TiltDofs", "WhirlStations", "ForwardRatio", "ClassifyWhirl"]

#: stations whose amplitude is below this fraction of the largest are ignored for whirl
_WHIRL_THRESHOLD = 1e-3
#: a mode whose largest station translation is below this fraction of its largest entry has none
_NO_TRANSLATION = 1e-8


def ClassifyWhirl(X, Y, threshold=_WHIRL_THRESHOLD):
    """Labels of the columns of X, Y (nStations x nModes complex station amplitudes)."""
    fw = np.abs(X + 1j * Y)
    bw = np.abs(X - 1j * Y)
    size = np.maximum(fw, bw)
    big = size > threshold * size.max(axis=0)
    anyBig = big.any(axis=0)
    allF = np.all(~big | (fw > bw), axis=0) & anyBig
    allB = np.all(~big | (bw > fw), axis=0) & anyBig
    return ["forward" if f else "backward" if b else "mixed" for f, b in zip(allF, allB)]


def WhirlDirection(shape, lateralDofs, threshold=_WHIRL_THRESHOLD):
    """Whirl direction of one complex mode shape: "forward", "backward" or "mixed".

    Args:
        shape: complex displacement vector (ndof,) of a mode with Im lambda > 0.
        lateralDofs: int array (nStations, 2) of (x, y) coordinate indices.
        threshold: relative amplitude below which a station is ignored (-).

    Example:
        >>> WhirlDirection(np.array([1.0, -1j]), np.array([[0, 1]]))
        'forward'
    """
    return WhirlLabels(np.asarray(shape).reshape(-1, 1), lateralDofs, threshold)[0]


def WhirlLabels(Phi, lateralDofs, threshold=_WHIRL_THRESHOLD, tiltDofs=None):
    """:func:`WhirlDirection` of every column of Phi (ndof x nModes), vectorised.

    Args:
        Phi: complex mode shapes (ndof x nModes), modes with Im lambda > 0.
        lateralDofs: int array (nStations, 2) of (x, y) coordinate indices.
        threshold: relative station amplitude below which a station is ignored (-).
        tiltDofs: optional (nStations, 2) (thetaY, thetaX) indices from :func:`TiltDofs`; modes
            without translation at any station (to 1e-8 of their largest entry) are then
            classified by the tilts.

    Returns:
        list of nModes labels.

    Example:
        >>> WhirlLabels(np.array([[1.0, 1.0], [-1j, 1j]]), [[0, 1]])
        ['forward', 'backward']
    """
    Phi = np.asarray(Phi)
    if Phi.shape[1] == 0:
        return []
    ld = np.asarray(lateralDofs, dtype=int).reshape(-1, 2)
    X = Phi[ld[:, 0]]
    Y = Phi[ld[:, 1]]
    if tiltDofs is not None:
        still = np.abs(np.concatenate([X, Y])).max(axis=0) <= _NO_TRANSLATION * np.abs(Phi).max(axis=0)
        if np.any(still):
            X = np.where(still, Phi[tiltDofs[:, 0]], X)
            Y = np.where(still, -Phi[tiltDofs[:, 1]], Y)
    return ClassifyWhirl(X, Y, threshold)


def TiltDofs(system):
    """(thetaY, thetaX) coordinate indices of the stations, from ``system.dofMap`` if it has one.

    Returned as an int array (nStations, 2) (or None if the system has no ``dofMap`` naming
    ``thetaX`` and ``thetaY`` at every station): a station's tilt whirls like its displacement
    with x -> thetaY, y -> -thetaX (docs/conventions.md). Used for the whirl direction of modes
    without translation at any station (a pure tilt mode of a rigid rotor).

    Example:
        >>> from exurotor.model.material import STEEL
        >>> from exurotor.model.rotor import RotorModel
        >>> from exurotor.model.shaft import ShaftElement
        >>> TiltDofs(RotorModel([ShaftElement(0.1, 0.02, STEEL)])).tolist()
        [[3, 2], [7, 6]]
    """
    dm = getattr(system, "dofMap", None)
    if not dm:
        return None
    where = {tuple(e): i for i, e in enumerate(dm) if isinstance(e, (tuple, list)) and len(e) == 2}
    out = []
    for ix, _ in np.asarray(system.lateralDofs, dtype=int).reshape(-1, 2):
        if ix >= len(dm) or not isinstance(dm[ix], (tuple, list)):
            return None
        st = dm[ix][0]
        a, b = where.get((st, "thetaY")), where.get((st, "thetaX"))
        if a is None or b is None:
            return None
        out.append((a, b))
    return np.array(out, dtype=int)


def WhirlStations(system, n=None):
    """(nStations, 2, n) matrices picking the (x, y) displacement of the whirl stations.

    A rigid rotor (``bearings`` and ``Arm``, 4 coordinates) uses its bearing stations
    (``StationMatrix(Arm(z))``); any other system its ``lateralDofs``. Empty (0, 2, n) if
    neither is available.

    Args:
        system: a LinearRotorSystem (or any object with ``lateralDofs``).
        n: number of coordinates (default ``system.ndof``).

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> WhirlStations(RigidRotorModel(10.0, 0.05, 0.025, b)).shape
        (2, 2, 4)
    """
    if n is None:
        n = getattr(system, "ndof", None)
        if n is None:
            raise InputError(f"WhirlStations: system = {system!r}: has no ndof; give n")
    if hasattr(system, "bearings") and hasattr(system, "Arm") and n == 4:
        from ..model.rigidrotor import StationMatrix
        return np.array([StationMatrix(system.Arm(b.axialPosition)) for b in system.bearings],
                        dtype=float).reshape(-1, 2, n)
    lat = getattr(system, "lateralDofs", None)
    if lat is None:
        return np.zeros((0, 2, n))
    ld = np.asarray(lat, dtype=int).reshape(-1, 2)
    T = np.zeros((len(ld), 2, n))
    T[np.arange(len(ld)), 0, ld[:, 0]] = 1.0
    T[np.arange(len(ld)), 1, ld[:, 1]] = 1.0
    return T


def ForwardRatio(X, Y, axis=0):
    """Share of the forward circular motion, ``sum |X + iY|^2 / sum(|X + iY|^2 + |X - iY|^2)``.

    Args:
        X, Y: complex station amplitudes (same shape); the sums run over ``axis`` (the stations).

    Returns:
        ratio in [0, 1] (1 = pure forward, 0 = pure backward), the shape of X without ``axis``.

    Example:
        >>> float(ForwardRatio(np.array([1.0]), np.array([-1j])))
        1.0
    """
    fw = np.sum(np.abs(X + 1j * Y) ** 2, axis=axis)
    bw = np.sum(np.abs(X - 1j * Y) ** 2, axis=axis)
    return fw / (fw + bw)
