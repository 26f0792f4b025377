"""Static equilibrium of an Exudyn rotor model (gravity sag, bearing loads) with Exudyn's static solver.

``mbs.SolveStatic`` alone fails on an exurotor rotor: the spin angle has no stiffness (a free or
prescribed spin), so the static Jacobian is singular. :func:`SolveStaticRotor` holds the spin of
every exurotor rotor in ``mbs`` at its initial angle with a coordinate spring for the solve (and
switches the spin drives off meanwhile, so a motor's stall torque does not twist it), runs
``mbs.SolveStatic``, and switches everything back. User items stay as they are, so a housing on
springs or a second shaft take part. The solve is at rest (all velocities zero for the solve,
the symbolic unbalance off): the equilibrium under the constant loads (gravity, user loads) with
the bearing coefficients of the reference speed (a free spin with speed-tabulated bearings: of
speed 0).

:func:`AddRotorGravity` adds gravity to an FE rotor as the consistent load M r g (r: the rigid
translation field), in the C++ ``forceVector`` of the rotor object.
"""

from dataclasses import dataclass, field
from typing import Any

import numpy as np

import exudyn as exu
from exudyn.itemInterface import LoadMassProportional, MarkerBodyMass, ObjectConnectorCoordinateSpringDamper

from ..checks import CheckPositive
from ..errors import ConvergenceError, InputError, NumericalError
from .linearmodel import BearingStations, Dense
from .registry import ROTORS_KEY

__all__ = ["StaticState", "SolveStaticRotor", "AddRotorGravity", "RotorGravityLoad"]


@dataclass
class StaticState:
    """Outcome of :func:`SolveStaticRotor`.

    Attributes:
        coordinates: all ODE2 coordinates of the mbs at equilibrium (m, rad).
    """
    mbs: Any = field(repr=False)
    coordinates: np.ndarray

    def RotorCoordinates(self, items):
        """The rotor's own coordinates at equilibrium: FE rotor: the coordinates of its object
        (``items.rotorModel.ndof``: the model's, less those of supports realised as connectors);
        rigid rotor: the node coordinates [x, y, z, angle1, angle2, angle3]."""
        mbs = self.mbs
        if hasattr(items, "body"):
            i0 = int(mbs.GetNodeODE2Index(items.node))
            return self.coordinates[i0:i0 + 6].copy()
        return np.array([self.coordinates[int(mbs.GetNodeODE2Index(nd)) + int(local)]
                         for nd, local in items.coordinateLocations])

    def BearingLoads(self, items, speed=None):
        """Static force (N) of each model bearing of an FE rotor on the rotor, as (fx, fy) rows.

        F = -K_b(speed) T q for the bearings in the model's K (T: the station's displacement map);
        ``speed`` defaults to the rotor's reference speed.
        """
        if hasattr(items, "body"):
            raise InputError("StaticState.BearingLoads: items is a rigid rotor; read its bearing "
                             "connectors with mbs.GetObjectOutput(..., OutputVariableType.Force)")
        q = self.RotorCoordinates(items)
        s = items.state["speedRef"] if speed is None else float(speed)
        rows = []
        for bearing, T in BearingStations(items.rotorModel):
            K, _ = bearing.Coefficients(s)
            rows.append(-(K @ (T @ q)))
        return np.array(rows).reshape(-1, 2)


def RotorGravityLoad(rotorModel, gravity):
    """Consistent gravity load M r (N) of a linear rotor model: r the rigid translation g_x, g_y.

    Exact for any element whose shape functions contain the rigid translation (Hermite beams, rigid
    discs, point masses); pedestal masses of ``[[support]]`` tables are included. The axial
    component of ``gravity`` has no coordinate in the lateral model.

    Args:
        rotorModel: ``ndof``, ``Matrices``, ``lateralDofs``.
        gravity: [gx, gy, gz] (m/s^2).
    """
    g = np.asarray(gravity, dtype=float).ravel()
    if g.shape != (3,) or not np.all(np.isfinite(g)):
        raise InputError(f"RotorGravityLoad: gravity = {gravity!r}: must be 3 finite values (m/s^2)")
    M = Dense(rotorModel.Matrices(0.0).M)
    r = np.zeros(rotorModel.ndof)
    for ix, iy in np.asarray(rotorModel.lateralDofs, dtype=int):
        r[ix], r[iy] = g[0], g[1]
    for sup in getattr(rotorModel, "supports", None) or []:   # pedestal masses ([[support]])
        ix, iy = (int(i) for i in rotorModel.SupportDofs(sup.name))
        r[ix], r[iy] = g[0], g[1]
    return M @ r


def AddRotorGravity(mbs, items, gravity):
    """Gravity on an exurotor rotor: FE rotor: the consistent load in the object's ``forceVector``
    (pedestals inside the object included; pedestals realised as mass points get a
    ``LoadMassProportional``); rigid rotor: a ``LoadMassProportional`` on the body.

    Args:
        mbs: the MainSystem.
        items: FlexibleRotorItems or RigidRotorItems.
        gravity: [gx, gy, gz] (m/s^2), e.g. [0, -9.81, 0] for a horizontal rotor.

    Returns:
        The load (rigid rotor) or None (FE: the forceVector is set).

    Example:
        >>> import exudyn as exu
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.builders.flexible import CreateFlexibleRotor
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> rotor = CreateFlexibleRotor(mbs, RigidRotorModel(10.0, 0.05, 0.025, b))
        >>> AddRotorGravity(mbs, rotor, [0.0, -9.81, 0.0])
        >>> mbs.Assemble()
        >>> q = SolveStaticRotor(mbs).RotorCoordinates(rotor)
        >>> round(float(q[1]) * 1e6, 4)    # -m g / (2 k) in um
        -49.05
    """
    if hasattr(items, "body"):
        g = [float(v) for v in np.asarray(gravity, dtype=float).ravel()]
        mk = mbs.AddMarker(MarkerBodyMass(bodyNumber=items.body))
        return mbs.AddLoad(LoadMassProportional(markerNumber=mk, loadVector=g))
    f = RotorGravityLoad(items.rotorModel, gravity)
    fv = np.asarray(mbs.GetObjectParameter(items.object, "forceVector"), dtype=float)
    fv[:f.size] += f
    mbs.SetObjectParameter(items.object, "forceVector", fv.tolist())
    g = [float(v) for v in np.asarray(gravity, dtype=float).ravel()]
    for sup in getattr(items, "supports", {}).values():   # pedestals realised as mass points
        mk = mbs.AddMarker(MarkerBodyMass(bodyNumber=sup.body))
        mbs.AddLoad(LoadMassProportional(markerNumber=mk, loadVector=g))
    return None


def _SpinMarkers(mbs):
    from .drive import SpinMarker
    out = []
    for entry in mbs.variables.get(ROTORS_KEY, []):
        items = entry["items"]
        rigid = hasattr(items, "body")
        J = (float(mbs.GetObjectParameter(items.body, "inertia")[2]) if rigid
             else float(items.state.get("spinInertia", 1.0)))
        drives = [d for d in ([items.drive] if rigid else [items.state.get("driveItem")]) if d is not None]
        out.append((items, SpinMarker(mbs, items), J, drives))
    return out


def SolveStaticRotor(mbs, holdStiffness=None, settings=None, setInitial=False):
    """Static equilibrium of ``mbs`` with the spins of its exurotor rotors held (module docstring).

    Args:
        mbs: the MainSystem (assembled or not).
        holdStiffness: stiffness (N m/rad) of the spin holds; default 1e8 J per rotor (J the spin
            inertia in kg m^2; any positive value gives the same lateral equilibrium).
        settings: an ``exu.SimulationSettings`` for the static solver (its output is switched off).
        setInitial: make the equilibrium the initial state of every node (so that time runs and
            ``ExudynEigenvalues`` start from it).

    Returns:
        StaticState.

    Raises:
        InputError: an item loads the spin of a prescribed-speed FE rotor.
        ConvergenceError: the static solver did not converge.
        NumericalError: NaN/inf in the equilibrium.
    """
    from .drive import CheckSpinLoads, GroundCoordinateMarker, HiddenVisualization, RotorOwnItems
    w = "SolveStaticRotor"
    if holdStiffness is not None:
        holdStiffness = CheckPositive("holdStiffness", holdStiffness, where=w)
    if not mbs.systemIsConsistent:
        mbs.Assemble()
    CheckSpinLoads(mbs)
    holds = mbs.variables.setdefault("exurotor.spinHolds", {})
    switched, restoreNodes, restoreSymbols = [], [], []
    for items, marker, J, drives in _SpinMarkers(mbs):
        key = int(marker)
        k = holdStiffness if holdStiffness is not None else 1e8 * J
        if key not in holds:
            holds[key] = mbs.AddObject(ObjectConnectorCoordinateSpringDamper(
                name=f"exurotor:spinHold{len(holds)}", markerNumbers=[GroundCoordinateMarker(mbs), marker],
                stiffness=k, damping=0.0, activeConnector=False, visualization=HiddenVisualization()))
            RotorOwnItems(items).append(holds[key])
        hold = holds[key]
        node = mbs.GetMarker(marker)["nodeNumber"]
        coord = int(mbs.GetMarker(marker)["coordinate"])
        phi0 = float(np.atleast_1d(mbs.GetNodeParameter(node, "initialCoordinates"))[coord])
        mbs.SetObjectParameter(hold, "stiffness", k)
        mbs.SetObjectParameter(hold, "offset", phi0)
        mbs.SetObjectParameter(hold, "activeConnector", True)
        switched.append((hold, False))
        for d in drives:
            if bool(mbs.GetObjectParameter(d, "activeConnector")):
                mbs.SetObjectParameter(d, "activeConnector", False)
                switched.append((d, True))
    # at rest: the static solver keeps the initial velocities (unbalance and gyroscopic forces
    # would enter); the symbolic unbalance loads follow their own speed variable
    for k in range(mbs.systemData.NumberOfNodes()):
        for par in ("initialCoordinates_t", "initialVelocities"):
            try:
                v = np.atleast_1d(mbs.GetNodeParameter(k, par)).astype(float)
            except Exception:  # this node has the other name, or no velocities
                continue
            if np.any(v != 0.0):
                mbs.SetNodeParameter(k, par, [0.0] * v.size)
                restoreNodes.append((k, par, v.tolist()))
            break
    for entry in mbs.variables.get(ROTORS_KEY, []):
        var = entry["items"].state.get("unbalanceSpeed")
        if var is not None:
            restoreSymbols.append((var, var.Evaluate()))
            var.SetValue(0.0)
    s = settings if settings is not None else exu.SimulationSettings()
    s.solution.file.write = False
    s.staticSolver.verboseMode = 0
    try:
        mbs.Assemble()
        try:
            ok = mbs.SolveStatic(s)
        except Exception as err:  # Exudyn raises its own error types on solver failure
            raise ConvergenceError(f"{w}: the static solver stopped: {err}") from err
        if not ok:
            raise ConvergenceError(f"{w}: the static solver did not converge")
        q = np.asarray(mbs.systemData.GetODE2Coordinates(), dtype=float)
        if not np.all(np.isfinite(q)):
            raise NumericalError(f"{w}: the static equilibrium has NaN/inf coordinates")
        if setInitial:
            mbs.systemData.SetODE2Coordinates(q.tolist(), configuration=exu.ConfigurationType.Initial)
            _CopyToNodeParameters(mbs)
    finally:
        for item, active in switched:
            mbs.SetObjectParameter(item, "activeConnector", active)
        for k, par, v in restoreNodes:
            mbs.SetNodeParameter(k, par, v)
        for var, value in restoreSymbols:
            var.SetValue(value)
        mbs.Assemble()
    return StaticState(mbs=mbs, coordinates=q)


def _CopyToNodeParameters(mbs):
    """The current initial ODE2 coordinates into each node's ``initialCoordinates`` (survives Assemble)."""
    q = np.asarray(mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial))
    for k in range(mbs.systemData.NumberOfNodes()):
        try:
            i0 = int(mbs.GetNodeODE2Index(k))
            old = np.atleast_1d(mbs.GetNodeParameter(k, "initialCoordinates"))
        except Exception:  # ground nodes and nodes without ODE2 coordinates
            continue
        mbs.SetNodeParameter(k, "initialCoordinates", q[i0:i0 + old.size].tolist())
