"""Build an FE (or any linear) rotor model as one Exudyn ``ObjectGenericODE2``.

Coordinates of the object: the model's ``ndof`` coordinates in the model's own order
(docs/conventions.md: node n, local k -> ``4*n + k``; extra coordinates after), then the spin
angle phi as the last coordinate. Exudyn holds the constant part in C++::

    M_e = blockdiag(M, J),   K_e = blockdiag(K(Omega_r), 0),   D_e = blockdiag(C(Omega_r) + Omega_r*G, 0)

with the reference speed Omega_r (the prescribed speed). One Python ``forceUserFunction`` adds

* the unbalance, from the spin state: f = Re(U e^{i phi}) phi_t^2 + Im(U e^{i phi}) phi_tt,
  with U = ``rotorModel.UnbalanceForce(1.0)`` (complex, the conventions' unbalance vector),
* for a free spin only: the gyroscopic correction -(phi_t - Omega_r) G q_t and the speed-dependent
  bearing correction -(K_b(phi_t) - K_b(Omega_r)) q - (C_b(phi_t) - C_b(Omega_r)) q_t,
* the forces of nonlinear station laws (``stationLaws``).

The drive is a connector on the spin coordinate (:mod:`exurotor.builders.drive`).

An analytic ``jacobianUserFunction`` of that force keeps Exudyn's linearisation exact (finite
differences of a force of size U*Omega^2 lose about 7 digits). For a constant prescribed speed the
unbalance is, by default, a set of ``LoadCoordinate`` items with recorded symbolic loads instead
(``unbalanceForm``), which leaves no Python call in the integration loop.

Spin modes:

* **prescribed** (``drive='prescribed'``, the default): no force acts on the spin coordinate, so phi_tt = 0 and
  phi = phi0 + speed*t exactly, with every solver (an ideal source; no constraint, so explicit
  solvers work). The unbalance forcing is then the exact kinematic one. For a speed schedule
  (``speed`` an IdealSource) the force function takes phi, phi_t, phi_tt from t directly.
* **free** (``drive`` 'ideal', 'none' or a TorqueLaw): the spin is a state. With ``sommerfeld=True`` a
  ``massMatrixUserFunction`` adds the exact unbalance coupling M[i, phi] = M[phi, i] = -Im(U_i e^{i phi})
  (reaction torque of the lateral motion on the spin, the Sommerfeld effect). With
  ``sommerfeld=False`` the coupling is one-way: phi_tt in the unbalance force is estimated as
  (drive torque)/J and the spin feels no reaction (cheaper; see docs/exudyn_layer.md for its error).
"""

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import exudyn as exu
from exudyn.itemInterface import (MarkerNodeCoordinate, NodeGenericODE2, ObjectGenericODE2,
                                  SensorNode)

from ..checks import CheckChoice, CheckFinite, CheckInteger, CheckPositive
from ..errors import InputError
from ..laws.base import LateralLaw, TorqueLaw
from .drive import AddFlexibleSpinDrive, ResolveDrive, WarnSpinSampling
from .graphics import AddRotorGraphics, CheckGraphicsArguments
from .linearmodel import (AxialPositions, Container, Csr, Dense, ExtendedMatrices, IsIdealSource,
                          NodeLayout, SpinInertia, ZeroJacobianUF)
from .reduced import REDUCED_SLOPES, AutoReducedRotor, NodeLateralDofs, ReducedRotor, ReductionReport
from .registry import RegisterRotor, UniqueRotorName
from .rotorview import BEARING_FORMS, RotorWithoutConnectors
from .speedbearings import SpeedBearingCorrection
from .stationconnectors import AddStationConnectors
from .stations import AddStationNodes, StationNodes

__all__ = ["FlexibleRotorItems", "CreateFlexibleRotor"]


@dataclass
class FlexibleRotorItems:
    """Item indices created by :func:`CreateFlexibleRotor`.

    Attributes:
        rotorModel: the model the rotor object holds: the given one, or with bearings as connectors
            a :class:`~exurotor.builders.rotorview.RotorWithoutConnectors` view of it (``.model``).
        nodes: the Exudyn nodes of the model coordinates in object order: per FE node a 4-coordinate
            NodeGenericODE2, or for a station its NodePoint2D (x, y) and slope node (thetaX, thetaY);
            or one node for all coordinates (models without the per-node layout).
        extraNode: node of the model's extra coordinates (or None).
        spinNode: 1-coordinate NodeGenericODE2 of the spin angle phi.
        object: the ObjectGenericODE2.
        spinCoordinate: index of phi among the object's coordinates (= rotorModel.ndof).
        markers: dict: 'spin' -> MarkerNodeCoordinate of phi; (node, 'x'/'y') -> coordinate markers
            of the station nodes.
        stations: dict FE node -> :class:`~exurotor.builders.stations.StationItems` (position node,
            coordinate markers, multi-coordinate marker, position marker).
        coordinateLocations: per coordinate i of the rotor object, (nodeIndex, local coordinate).
        connectors: (component, ObjectIndex) of the bearings, gas bearings and station laws made as
            connectors (:mod:`exurotor.builders.connectors`).
        supports: dict support name -> SupportItems of the pedestals made as mass points.
        reduction: the :class:`~exurotor.builders.reduced.ReductionReport` of a reduced rotor, else None.
        sensors: dict node -> SensorNode (node coordinates, stored internally).
        spinSensors: (angle sensor, speed sensor).
        speed: reference (prescribed) speed (rad/s).
        prescribedSpin: True for the ideal source.
        unbalanceLoads: loads of the symbolic unbalance form: a LoadForceVector per unbalanced station,
            a LoadCoordinate per other unbalanced coordinate (empty for 'python').
        useSparse: the MatrixContainers are sparse.
        state: run-time values shared with the user functions (reference speed 'speedRef' in rad/s,
            'spinInertia' in kg m^2, the IdealSource 'source', caches); changed by SetRotorSpeed.
    """
    mbs: Any = field(repr=False)
    rotorModel: Any = field(repr=False)
    nodes: list
    extraNode: Any
    spinNode: Any
    object: Any
    spinCoordinate: int
    markers: dict
    sensors: dict
    spinSensors: tuple
    speed: float
    prescribedSpin: bool
    useSparse: bool = True
    state: dict = field(default_factory=dict, repr=False)
    unbalanceLoads: list = field(default_factory=list)
    stations: dict = field(default_factory=dict)
    coordinateLocations: list = field(default_factory=list, repr=False)
    connectors: list = field(default_factory=list)
    supports: dict = field(default_factory=dict)
    reduction: Any = None

    def NodeCoordinates(self, node):
        """(nodeIndex, [ix, iy]) locating the lateral coordinates of FE ``node`` in the Exudyn nodes."""
        ix, iy = (int(i) for i in NodeLateralDofs(self.rotorModel)[node])
        if ix < 0:
            raise InputError(f"FlexibleRotorItems.NodeCoordinates: node = {node!r}: the reduced rotor keeps only "
                             f"its stations {self.rotorModel.stationNodes} physical")
        (nx, lx), (_, ly) = self.coordinateLocations[ix], self.coordinateLocations[iy]
        return nx, [lx, ly]

    def Station(self, node):
        """The :class:`~exurotor.builders.stations.StationItems` of FE ``node``."""
        if node not in self.stations:
            raise InputError(f"FlexibleRotorItems.Station: node = {node!r}: not a station; stations are "
                             f"{sorted(self.stations)} (ask for more with CreateFlexibleRotor(stations=...))")
        return self.stations[node]

    def Displacement(self, node):
        """Stored (t, x, y) arrays (s, m, m) of a sensor node after a run."""
        if node not in self.sensors:
            raise InputError(f"FlexibleRotorItems.Displacement: node = {node!r}: no sensor; "
                             f"sensor nodes are {sorted(self.sensors)}")
        data = self.mbs.GetSensorStoredData(self.sensors[node])
        _, (i, j) = self.NodeCoordinates(node)
        WarnSpinSampling(self, data[:, 0], "FlexibleRotorItems.Displacement")
        return data[:, 0], data[:, 1 + i], data[:, 1 + j]

    def Spin(self):
        """Stored (t, angle, speed) arrays (s, rad, rad/s) after a run."""
        a = self.mbs.GetSensorStoredData(self.spinSensors[0])
        w = self.mbs.GetSensorStoredData(self.spinSensors[1])
        return a[:, 0], a[:, 1], w[:, 1]


def CreateFlexibleRotor(mbs, rotorModel, speed=0.0, driveTorque=None, stationLaws=(),
                        sensorNodes=(), initialDisplacement=None, initialVelocity=None,
                        initialAngle=0.0, spinInertia=None, sommerfeld=True, name=None,
                        useSparse=True, unbalanceForm="auto", stations=None, bearingForm="auto",
                        stationLawForm="connector", symbolic=False, drive=None, driveBandwidth=1e4,
                        show=True, color=None, reducedModes="auto", reducedBandwidth=None, reducedSlopes="all"):
    """Create the Exudyn items of a linear rotor model (one ObjectGenericODE2, see module docstring).

    Args:
        mbs: the MainSystem.
        rotorModel: a linear rotor system (``RotorModel``, ``RigidRotorModel``, ...): ``ndof``,
            ``Matrices(speed)``, ``UnbalanceForce(speed)``, ``lateralDofs``.
        speed: prescribed spin speed (rad/s) for ``drive='prescribed'``, or an IdealSource
            (exurotor.laws.dcmotor: Speed(t), Angle(t), Acceleration(t)) for a prescribed speed
            schedule (exact kinematic unbalance forcing phi_t^2 and phi_tt from t); with a
            another ``drive`` the initial spin speed. It is the reference speed of the C++ matrices.
        driveTorque: None or a TorqueLaw: the older spelling of ``drive=law``.
        stationLaws: list of ``(node, law)`` or ``(node, law, controlName)``: nonlinear LateralLaws
            between node and ground, added in the force user function; ``controlName`` (default
            'u') is the key in ``mbs.variables`` of the control input (:func:`~exurotor.builders.controls.AddControlInput`).
        sensorNodes: FE nodes with a stored coordinate sensor.
        initialDisplacement, initialVelocity: initial q, q_t of the model coordinates (ndof,), m, rad
            (with supports as mass points the pedestal coordinates of the vector set those nodes).
        initialAngle: initial spin angle phi0 (rad).
        spinInertia: J (kg m^2) of the spin coordinate; default :func:`~exurotor.builders.linearmodel.SpinInertia` (prescribed spin:
            only a scale, it has no effect on the results).
        sommerfeld: free spin only: exact unbalance/spin coupling through a mass-matrix user function.
        name: item name prefix; default 'rotor', 'rotor1', ... (the first one free in ``mbs``).
        useSparse: sparse MatrixContainers (use the EigenSparse linear solver) or dense ones.
        unbalanceForm: 'python' (in the force user function, from the spin state) or 'symbolic'
            (prescribed spin only: recorded symbolic loads U*Omega^2*cos(Omega t + ...), one
            ``LoadForceVector`` per unbalanced station and a ``LoadCoordinate`` per other unbalanced
            coordinate, evaluated in C++; identical forcing since phi = phi0 + Omega t exactly).
            'auto': 'symbolic' for a prescribed spin. Without station laws the symbolic form
            leaves no Python user function in the loop (about 3x faster).
        stations: FE nodes that get station nodes and markers (``FlexibleRotorItems.stations``,
            see :mod:`exurotor.builders.stations`) besides those made anyway (nodes with a disc,
            point mass, bearing, unbalance, sensor or station law); 'all' for every node.
        bearingForm: where the model's bearings go. 'matrix': into the constant K, C of the rotor
            object (fastest; supports become extra coordinates of the object); 'connector': every
            LinearBearing a connector on its station (all C++ for constant coefficients: a built-in
            CartesianSpringDamper, or a constant-matrix ObjectGenericODE2 with cross-coupling; a
            user-function CartesianSpringDamper if tabulated), every FrequencyDependentBearing
            a gas-bearing connector (its states in a node of its own), every support a mass point
            on its own connector to ground (:mod:`exurotor.builders.connectors`); 'auto' (default):
            connectors for the bearings on supports (and the supports), K for the others.
        stationLawForm: 'connector' (default): each station law is a CartesianSpringDamper
            between its station and ground (``FlexibleRotorItems.connectors``); 'object': inside
            the rotor's force user function.
        symbolic: record the connector laws (station laws, cross-coupled bearings) as
            exudyn.symbolic user functions instead of Python ones.
        drive: the spin drive (:mod:`exurotor.builders.drive`): 'prescribed' (default: exact
            kinematics, nothing may load the spin), 'ideal' (stiff ideal-source connector),
            'none' (free spin) or a TorqueLaw (e.g. DCMotor) as a connector on the spin coordinate.
        driveBandwidth: bandwidth wc (rad/s) of the 'ideal' drive connector.
        show, color: graphics in Exudyn's renderer (:mod:`exurotor.builders.graphics`): False hides
            the rotor; color [r, g, b, alpha] of the shaft/body.
        reducedModes: 'auto' (default), None or an integer N >= 0. N: the shaft in a
            Craig–Bampton basis (:class:`~exurotor.model.reduction.ReducedRotorModel`) in which the
            stations keep their physical coordinates (connectors, sensors and laws attach
            unchanged) plus N fixed-interface modes, held in the extra node; ``items.rotorModel``
            is the reduced model (its ``Expand(q)``, ``ErrorEstimate()``) and ``items.reduction``
            a :class:`~exurotor.builders.reduced.ReductionReport` (N, cut-off and first neglected
            frequency in Hz, error estimate of the lowest modes). Initial values are given in the
            full model's coordinates and projected. None: the full FE model. 'auto': reduced
            for a model of at least :data:`~exurotor.builders.reduced.AUTO_MIN_COORDINATES`
            (100) coordinates at a constant prescribed speed, N the fewest modes whose cut-off
            reaches 15x max(spin frequency, ``reducedBandwidth``, 100 Hz); the full model
            otherwise (smaller models keep exactly their full-model results). See
            docs/exudyn_layer.md for choosing N.
        reducedBandwidth: the highest frequency (Hz) of the laws or controllers acting on the
            rotor, covered by the 'auto' rule (None: the spin frequency alone).
        reducedSlopes: which stations of a reduced rotor keep their slopes (thetaX, thetaY) and
            slope node: 'all' (default) or 'discs' (the disc stations and the nodes listed in
            ``stations``; the others, which take lateral forces only, keep (x, y): this drops
            the stiff slope interface modes, so that explicit solvers take larger steps).

    Returns:
        FlexibleRotorItems.

    Example:
        >>> import exudyn as exu
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.builders.simulate import SimulateTime
        >>> b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1.5e6, cxx=200., cyy=200.),
        ...      LinearBearing(axialPosition=0.2, kxx=1e6, kyy=1.5e6, cxx=200., cyy=200.)]
        >>> r = RigidRotorModel(10.0, 0.05, 0.025, b, unbalanceMagnitude=1e-4)
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> items = CreateFlexibleRotor(mbs, r, speed=300.0, sensorNodes=[0])
        >>> mbs.Assemble()
        >>> res = SimulateTime(mbs, 0.05, stepSize=1e-4, progress=False)
        >>> t, x, y = items.Displacement(0)
        >>> bool(abs(x).max() > 0)
        True
    """
    w = "CreateFlexibleRotor"
    _WarnFileEntriesNotBuilt(rotorModel, stationLaws, w)
    name = UniqueRotorName(mbs, name, w)
    drive = ResolveDrive(drive, driveTorque, w)
    CheckGraphicsArguments(show, color, w)
    CheckInteger("rotorModel.ndof", getattr(rotorModel, "ndof", None), low=1, where=w)
    bearingForm = CheckChoice("bearingForm", bearingForm, BEARING_FORMS, where=w)
    stationLawForm = CheckChoice("stationLawForm", stationLawForm, ("connector", "object"), where=w)
    fullModel = rotorModel
    connectorBearings = _ConnectorBearings(rotorModel, bearingForm, w)
    if connectorBearings or (bearingForm != "matrix" and getattr(rotorModel, "supports", None)
                             and hasattr(rotorModel, "ConstantMatrices")):
        rotorModel = RotorWithoutConnectors(rotorModel, connectorBearings)
    n = rotorModel.ndof
    source = speed if IsIdealSource(speed) else None
    if source is not None:
        if drive != "prescribed":
            raise InputError(f"{w}: speed is an IdealSource and drive = {drive!r}: a speed schedule needs "
                             "drive='prescribed'")
        speed = CheckFinite("speed.Speed(0)", source.Speed(0.0), where=w)
    else:
        speed = CheckFinite("speed", speed, where=w)
    prescribed = drive == "prescribed"
    driveLaw = drive if isinstance(drive, TorqueLaw) else None
    varSpeed = (not prescribed) or source is not None  # speed differs from the reference in time
    lateral = np.asarray(rotorModel.lateralDofs, dtype=int)
    nStations = lateral.shape[0]
    laws = _StationLaws(stationLaws, nStations, w)
    # models without the per-node layout have no stations: their laws stay in the object
    connectorLaws = laws if stationLawForm == "connector" and NodeLayout(rotorModel)[0] is not None else []
    if connectorLaws:
        laws = []
    sensorNodes = [CheckInteger(f"sensorNodes[{i}]", s, low=0, high=nStations - 1, where=w)
                   for i, s in enumerate(sensorNodes)]
    q0Full = _Vector(initialDisplacement, fullModel.ndof, "initialDisplacement", w)
    v0Full = _Vector(initialVelocity, fullModel.ndof, "initialVelocity", w)
    keep = getattr(rotorModel, "keep", None)
    q0, v0 = (q0Full, v0Full) if keep is None else (q0Full[keep], v0Full[keep])
    reduced, reduction = _Reduction(rotorModel, fullModel, reducedModes, reducedBandwidth, reducedSlopes, stations,
                                    sensorNodes, laws + connectorLaws, connectorBearings, speed, varSpeed, w)
    if reduced is not None:
        if spinInertia is None:
            spinInertia = SpinInertia(rotorModel)
        rotorModel = reduced
        n = rotorModel.ndof
        lateral = NodeLateralDofs(rotorModel)
        q0, v0 = rotorModel.Project(q0), rotorModel.Project(v0)
    phi0 = CheckFinite("initialAngle", initialAngle, where=w)
    if source is not None:
        phi0 = float(source.Angle(0.0))
    J = SpinInertia(rotorModel) if spinInertia is None else CheckPositive("spinInertia", spinInertia, where=w)
    if not J > 0.0:
        J = 1.0  # no polar inertia in the model: a unit scale keeps the spin row regular
        if not prescribed:
            raise InputError(f"{w}: the model has no polar inertia; give spinInertia (> 0) for a free spin")

    Mx, Kx, Dx, mats = ExtendedMatrices(rotorModel, speed, J)
    if useSparse:
        Mx, Kx, Dx = (_DropRoundOff(A) for A in (Mx, Kx, Dx))
    Gs = Csr(mats.G)
    useCsrGyro = n > 400
    # dense G only where the free-spin force function multiplies with it (small models): an n x n
    # array of a large shaft is O(n^2) time and memory (2.4 GB at 17 412 coordinates)
    Gd = Dense(mats.G) if varSpeed and not useCsrGyro else None
    Gcoo = Gs.tocoo()
    iS = n
    nTot = n + 1

    # unbalance: complex U_i with f = Re(U e^{i phi}) phi_t^2 + Im(U e^{i phi}) phi_tt
    U = np.asarray(rotorModel.UnbalanceForce(1.0), dtype=complex).ravel()
    unbAll = [(int(i), float(U[i].real), float(U[i].imag)) for i in np.flatnonzero(np.abs(U) > 0.0)]
    unbalanceForm = CheckChoice("unbalanceForm", unbalanceForm, ("auto", "python", "symbolic"), where=w)
    if unbalanceForm == "symbolic" and not prescribed:
        raise InputError(f"{w}: unbalanceForm = 'symbolic' needs drive='prescribed'")
    if unbalanceForm == "symbolic" and source is not None:
        raise InputError(f"{w}: unbalanceForm = 'symbolic' needs a constant speed (not an IdealSource)")
    symbolicUnbalance = prescribed and source is None and unbalanceForm != "python" and bool(unbAll)
    unb = [] if symbolicUnbalance else unbAll

    state = {"speedRef": speed, "acc": 0.0, "bearingCache": {}}
    speedDependent = bool(getattr(rotorModel, "isSpeedDependent",
                                  any(getattr(b, "isSpeedDependent", False)
                                      for b in getattr(rotorModel, "bearings", []))))
    bearingCorrection = None
    if speedDependent and varSpeed:
        bearingCorrection = SpeedBearingCorrection(rotorModel, state, where=w)
        if not bearingCorrection.active:
            bearingCorrection = None
    tabulatedOnly = bearingCorrection is not None and not bearingCorrection.generic
    variables = mbs.variables
    cos, sin = math.cos, math.sin
    lateralIdx = [(int(a), int(b)) for a, b in lateral]

    def SpinState(t, q, q_t):
        """(phi, phi_t): the spin coordinate, or the exact kinematics of an ideal source."""
        if source is None:
            return q[iS], q_t[iS]
        return source.Angle(t), source.Speed(t)

    def UFforce(mbs, t, itemNumber, q, q_t):
        f = [0.0] * nTot
        phi, wS = SpinState(t, q, q_t)
        if source is not None:
            # ideal source: the spin coordinate follows the acceleration
            state["acc"] = source.Acceleration(t)
            f[iS] = J * state["acc"]
        if driveLaw is not None and not sommerfeld:
            # one-way estimate of phi_tt from the drive connector's law alone
            state["acc"] = driveLaw.Torque(t, phi, wS) / J
        if unb:
            c = cos(phi)
            s = sin(phi)
            w2 = wS * wS
            acc = state["acc"]
            for i, re, im in unb:
                f[i] += (re * c - im * s) * w2 + (re * s + im * c) * acc
        for node, law, control in laws:
            ix, iy = lateralIdx[node]
            u = variables.get(control, 0.0) if law.usesControl else 0.0
            fx, fy = law.Force(q[ix], q[iy], q_t[ix], q_t[iy], speed=wS, u=u)
            f[ix] += fx
            f[iy] += fy
        if varSpeed:
            dw = wS - state["speedRef"]
            if dw != 0.0:
                fa = np.array(f)
                qt = np.asarray(q_t[:n])
                fa[:n] -= dw * (Gs @ qt if useCsrGyro else Gd @ qt)
                if tabulatedOnly:
                    # tabulated LinearBearings: a few sparse station rows instead of ndof x ndof products
                    for rows, dv in bearingCorrection.StationCorrections(wS):
                        xs = [sum(a * q[j] for j, a in r) for r in rows]
                        vs = [sum(a * q_t[j] for j, a in r) for r in rows]
                        fxs = -(dv[0] * xs[0] + dv[1] * xs[1] + dv[4] * vs[0] + dv[5] * vs[1])
                        fys = -(dv[2] * xs[0] + dv[3] * xs[1] + dv[6] * vs[0] + dv[7] * vs[1])
                        for j, a in rows[0]:
                            fa[j] += a * fxs
                        for j, a in rows[1]:
                            fa[j] += a * fys
                elif bearingCorrection is not None:
                    dK, dC = bearingCorrection.Matrices(wS)
                    fa[:n] -= dK @ np.asarray(q[:n]) + dC @ qt
                return fa
        return f

    def UFjacobian(mbs, t, itemNumber, q, q_t, fODE2, fODE2_t):
        # analytic Jacobian of UFforce (LHS convention: -fODE2*df/dq - fODE2_t*df/dq_t); it keeps
        # the linearisation exact (finite differences of a force of ~U*Omega^2 lose ~7 digits)
        rows, cols, vals = [], [], []

        def Add(i, j, dfdq, dfdqt):
            v = -fODE2 * dfdq - fODE2_t * dfdqt
            if v != 0.0:
                rows.append(i)
                cols.append(j)
                vals.append(v)
        phi, wS = SpinState(t, q, q_t)
        spinCol = source is None  # with an ideal source the forces do not depend on the spin coordinate
        dacc = 0.0
        if driveLaw is not None and not sommerfeld:
            hW = 1e-6 * max(1.0, abs(wS))
            dacc = (driveLaw.Torque(t, phi, wS + hW) - driveLaw.Torque(t, phi, wS - hW)) / (2 * hW * J)
        if unb and spinCol:
            c = cos(phi)
            s = sin(phi)
            w2 = wS * wS
            acc = state["acc"]
            for i, re, im in unb:
                a = re * c - im * s
                b = re * s + im * c
                Add(i, iS, -b * w2 + a * acc, 2.0 * wS * a + b * dacc)
        for node, law, control in laws:
            ix, iy = lateralIdx[node]
            u = variables.get(control, 0.0) if law.usesControl else 0.0
            args = [q[ix], q[iy], q_t[ix], q_t[iy], wS]
            idx = [(ix, 0), (iy, 0), (ix, 1), (iy, 1), (iS, 1)]
            for k in range(5 if spinCol else 4):
                hk = 1e-7 * max(1e-2 if k < 4 else 1.0, abs(args[k]))
                ap = list(args)
                am = list(args)
                ap[k] += hk
                am[k] -= hk
                fp = law.Force(ap[0], ap[1], ap[2], ap[3], speed=ap[4], u=u)
                fm = law.Force(am[0], am[1], am[2], am[3], speed=am[4], u=u)
                j, level = idx[k]
                for r, comp in ((ix, 0), (iy, 1)):
                    d = (fp[comp] - fm[comp]) / (2.0 * hk)
                    if level == 0:
                        Add(r, j, d, 0.0)
                    else:
                        Add(r, j, 0.0, d)
        if varSpeed:
            dw = wS - state["speedRef"]
            qt = np.asarray(q_t[:n])
            if spinCol:
                gq = Gs @ qt
                for i in np.flatnonzero(gq):
                    Add(int(i), iS, 0.0, -float(gq[i]))
            if dw != 0.0:
                for i, j, g in zip(Gcoo.row, Gcoo.col, Gcoo.data):
                    if g != 0.0:
                        Add(int(i), int(j), 0.0, -dw * float(g))
                if bearingCorrection is not None:
                    dK, dC = bearingCorrection.Matrices(wS)
                    for (i, j) in zip(*np.nonzero(dK)):
                        Add(int(i), int(j), -float(dK[i, j]), 0.0)
                    for (i, j) in zip(*np.nonzero(dC)):
                        Add(int(i), int(j), 0.0, -float(dC[i, j]))
        if useSparse:
            import scipy.sparse as sp
            Jm = sp.coo_matrix((vals, (rows, cols)), shape=(nTot, nTot)).tocsr()
            return Container(Jm, True)
        Jm = np.zeros((nTot, nTot))
        for i, j, v in zip(rows, cols, vals):
            Jm[i, j] += v
        return Container(Jm, False)

    blocks, _ = NodeLayout(rotorModel)
    needStations = (set(sensorNodes) | {nd for nd, _, _ in laws + connectorLaws}
                    | {int(b.node) for b in connectorBearings})
    stationNodes = [] if blocks is None and stations is None else StationNodes(
        fullModel, stations, needStations, nStations, w)
    nodes, extraNode, spinNode, stationItems, locations = _AddNodes(mbs, rotorModel, name, q0, v0, phi0,
                                                                    speed, stationNodes)
    massUF = 0
    if not prescribed and sommerfeld and unb:
        massUF = _SommerfeldMassUF(Mx, unb, iS, nTot, useSparse)

    allNodes = list(nodes) + ([extraNode] if extraNode is not None else []) + [spinNode]
    needUF = bool(unb or laws or varSpeed)
    # An analytic Jacobian also without force function: else Exudyn differentiates the object
    # numerically (n residual evaluations, a dense n x n block), which made set-up and steps grow
    # like n^2..n^3. Dense containers keep the numerical one: a dense Jacobian function fails in
    # Exudyn's eigen-solver next to sparse objects (the connectors); dense is for small models.
    jacobianUF = UFjacobian if needUF else (ZeroJacobianUF(nTot, True) if useSparse else 0)
    obj = mbs.AddObject(ObjectGenericODE2(
        name=name, nodeNumbers=allNodes,
        massMatrix=Container(Mx, useSparse), stiffnessMatrix=Container(Kx, useSparse),
        dampingMatrix=Container(Dx, useSparse), forceVector=[0.0] * nTot,
        forceUserFunction=UFforce if needUF else 0, massMatrixUserFunction=massUF,
        jacobianUserFunction=jacobianUF,
        visualization={"show": False, "color": [-1.0, -1.0, -1.0, -1.0], "triangleMesh": [],
                       "showNodes": False, "graphicsDataUserFunction": 0}))

    items = FlexibleRotorItems(mbs=mbs, rotorModel=rotorModel, nodes=nodes, extraNode=extraNode,
                               spinNode=spinNode, object=obj, spinCoordinate=iS, markers={},
                               sensors={}, spinSensors=(), speed=speed, prescribedSpin=prescribed,
                               useSparse=useSparse, state=state, stations=stationItems,
                               coordinateLocations=locations, reduction=reduction)
    items.state["spinInertia"] = J
    items.state["source"] = source
    _AddMarkersAndSensors(mbs, items, sensorNodes, name)
    AddFlexibleSpinDrive(mbs, items, drive, bandwidth=driveBandwidth, name=name)
    if symbolicUnbalance:
        _AddSymbolicUnbalance(mbs, items, unbAll, speed, phi0, name)
    if rotorModel is not fullModel or connectorLaws:
        AddStationConnectors(mbs, items, fullModel, connectorBearings, connectorLaws, symbolic, name,
                             q0Full, v0Full)
    RegisterRotor(mbs, items, [(spinNode, 0)])
    AddRotorGraphics(mbs, items, show=show, color=color)
    return items


def _Reduction(rotorModel, fullModel, reducedModes, bandwidth, slopes, stations, sensorNodes, laws,
               connectorBearings, speed, varSpeed, where):
    """(ReducedRotorModel, ReductionReport) for ``reducedModes`` (None, 'auto' or N), or (None, None)
    for the full model (:mod:`exurotor.builders.reduced`)."""
    if bandwidth is not None:
        CheckPositive("reducedBandwidth", bandwidth, where=where)
    slopes = CheckChoice("reducedSlopes", slopes, REDUCED_SLOPES, where=where)
    if reducedModes is None:
        return None, None
    needStations = set(sensorNodes) | {nd for nd, _, _ in laws} | {int(b.node) for b in connectorBearings}
    if isinstance(reducedModes, str):
        CheckChoice("reducedModes", reducedModes, ("auto",), where=where)
        reduced, f = AutoReducedRotor(rotorModel, fullModel, stations, needStations, speed, varSpeed, bandwidth, where,
                                      slopes)
        return (None, None) if reduced is None else (reduced, ReductionReport.Of(reduced, f))
    reduced = ReducedRotor(rotorModel, fullModel, stations, needStations, reducedModes, varSpeed, where, slopes)
    return reduced, ReductionReport.Of(reduced)


def _WarnFileEntriesNotBuilt(model, stationLaws, where):
    """Warn for a model file's [[law]] / [[gasBearing]] entries that this builder would leave out."""
    import warnings
    left = [k for k, has in (("[[law]]", getattr(model, "laws", None) and not stationLaws),
                             ("[[gasBearing]]", getattr(model, "gasBearings", None))) if has]
    if left:
        warnings.warn(f"{where}: the model's {' and '.join(left)} entries are not built (give stationLaws, or "
                      f"build the file's rotor with mbs.CreateRotorFromModel)", stacklevel=3)


def _ConnectorBearings(model, bearingForm, where):
    """The bearings of ``model`` realised as connectors for ``bearingForm``."""
    from ..model.components import LinearBearing
    if bearingForm == "matrix":
        return []
    bearings = list(getattr(model, "bearings", []))
    if bearingForm == "auto":
        chosen = [b for b in bearings if getattr(b, "support", None) is not None]
    else:
        chosen = [b for b in bearings if isinstance(b, LinearBearing) or callable(getattr(b, "Blocks", None))]
    if chosen and not (hasattr(model, "ConstantMatrices") and hasattr(model, "nNodes")):
        raise InputError(f"{where}: bearingForm = {bearingForm!r}: bearing connectors need an FE RotorModel "
                         f"(stations); this model is a {type(model).__name__}: use bearingForm='matrix'")
    if chosen and any(getattr(b, "node", None) is None for b in chosen):
        raise InputError(f"{where}: bearingForm = {bearingForm!r}: every connector bearing needs a node")
    return chosen


def _StationLaws(stationLaws, nStations, where):
    """Checked [(node, law, controlName)] of the ``stationLaws`` argument."""
    laws = []
    for i, entry in enumerate(stationLaws):
        if not isinstance(entry, (tuple, list)) or len(entry) not in (2, 3):
            raise InputError(f"{where}: stationLaws[{i}] = {entry!r}: must be (node, law) or (node, law, controlName)")
        node = CheckInteger(f"stationLaws[{i}] node", entry[0], low=0, high=nStations - 1, where=where)
        law = entry[1]
        if not isinstance(law, LateralLaw):
            raise InputError(f"{where}: stationLaws[{i}] law = {law!r}: must be a LateralLaw")
        control = entry[2] if len(entry) == 3 else "u"
        laws.append((node, law, str(control)))
    return laws


def _Vector(v, n, name, where):
    """``v`` as n finite floats (zeros for None)."""
    if v is None:
        return np.zeros(n)
    a = np.asarray(v, dtype=float).ravel()
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise InputError(f"{where}: {name} has shape {a.shape}: must be {n} finite values")
    return a


def _AddNodes(mbs, rotorModel, name, q0, v0, phi0, speed, stationNodes):
    """(nodes, extraNode, spinNode, stations, locations): per FE node one 4-coordinate node, or a
    station (NodePoint2D + slope node, see .stations) for the nodes in ``stationNodes``, when the
    model uses the standard layout (else one node for all coordinates); the extra coordinates; the
    spin angle; dict node -> StationItems; per model coordinate (nodeIndex, local coordinate)."""
    n = q0.size
    blocks, nNodes = NodeLayout(rotorModel)
    nodes = []
    stations = {}
    locations = []
    extraNode = None
    if blocks is not None:
        z = AxialPositions(rotorModel, nNodes)
        stationSet = set(stationNodes)
        for k, d in enumerate(blocks):
            if d is None:
                continue  # a node of a reduced rotor without physical coordinates
            if k in stationSet:
                st = AddStationNodes(mbs, name, k, q0[d], v0[d], None if z is None else z[k])
                stations[k] = st
                nodes.append(st.positionNode)
                locations += [(st.positionNode, 0), (st.positionNode, 1)]
                if st.slopeNode is not None:  # None: a reduced rotor's station without its slopes
                    nodes.append(st.slopeNode)
                    locations += [(st.slopeNode, 0), (st.slopeNode, 1)]
                continue
            nd = mbs.AddNode(NodeGenericODE2(
                name=f"{name}:node{k}", referenceCoordinates=[0.0] * 4,
                initialCoordinates=q0[d].tolist(), initialCoordinates_t=v0[d].tolist(),
                numberOfODE2Coordinates=4))
            nodes.append(nd)
            locations += [(nd, j) for j in range(4)]
        nExtra = n - sum(len(d) for d in blocks if d is not None)
        if nExtra > 0:
            sl = slice(n - nExtra, n)
            extraNode = mbs.AddNode(NodeGenericODE2(
                name=f"{name}:extra", referenceCoordinates=[0.0] * nExtra,
                initialCoordinates=q0[sl].tolist(), initialCoordinates_t=v0[sl].tolist(),
                numberOfODE2Coordinates=nExtra))
            locations += [(extraNode, j) for j in range(nExtra)]
    else:
        if stationNodes:
            raise InputError(f"CreateFlexibleRotor: stations = {list(stationNodes)!r}: the model has no "
                             "per-node layout (nNodes, NodeDofs), so it has no stations")
        nodes.append(mbs.AddNode(NodeGenericODE2(
            name=f"{name}:coordinates", referenceCoordinates=[0.0] * n,
            initialCoordinates=q0.tolist(), initialCoordinates_t=v0.tolist(),
            numberOfODE2Coordinates=n)))
        locations = [(nodes[0], j) for j in range(n)]
    spinNode = mbs.AddNode(NodeGenericODE2(
        name=f"{name}:spin", referenceCoordinates=[0.0], initialCoordinates=[phi0],
        initialCoordinates_t=[speed], numberOfODE2Coordinates=1))
    return nodes, extraNode, spinNode, stations, locations


#: entries below this fraction of a matrix's largest one are round-off (a reduced model's
#: projections leave ~1e-18..1e-13 where the exact value is zero; its real entries are > 1e-8)
ROUND_OFF = 1e-12


def _DropRoundOff(A):
    """CSR ``A`` without its round-off entries (|a_ij| <= ROUND_OFF max|A|): every stored entry costs
    a multiply-add in each of Exudyn's two residual evaluations per step."""
    A = A.tocsr(copy=True)
    if A.nnz:
        A.data[np.abs(A.data) <= ROUND_OFF * np.max(np.abs(A.data))] = 0.0
        A.eliminate_zeros()
    return A


def _SommerfeldMassUF(Mx, unb, iS, nTot, useSparse):
    """massMatrixUserFunction: M_e plus the unbalance coupling M[i, phi] = M[phi, i] = -Im(U_i e^{i phi})."""
    cos, sin = math.cos, math.sin
    # constant triplets (row, col, value) of M_e followed by the coupling entries, whose values
    # alone change per call (fast: no scipy matrix is built in the loop)
    coo = Mx.tocoo()
    nBase = coo.nnz
    triplets = np.zeros((nBase + 2 * len(unb), 3))
    triplets[:nBase, 0], triplets[:nBase, 1], triplets[:nBase, 2] = coo.row, coo.col, coo.data
    for k, (i, _, _) in enumerate(unb):
        triplets[nBase + 2 * k] = (i, iS, 0.0)
        triplets[nBase + 2 * k + 1] = (iS, i, 0.0)
    Mdense = None if useSparse else Mx.toarray()

    def UFmass(mbs, t, itemNumber, q, q_t):
        phi = q[iS]
        c = cos(phi)
        s = sin(phi)
        if useSparse:
            for k, (i, re, im) in enumerate(unb):
                m = -(re * s + im * c)
                triplets[nBase + 2 * k, 2] = m
                triplets[nBase + 2 * k + 1, 2] = m
            mc = exu.MatrixContainer()
            mc.SetWithSparseMatrix(triplets, nTot, nTot)
            return mc
        Mm = Mdense.copy()
        for i, re, im in unb:
            m = -(re * s + im * c)
            Mm[i, iS] += m
            Mm[iS, i] += m
        return Mm
    return UFmass


def _AddMarkersAndSensors(mbs, items, sensorNodes, name):
    """Coordinate marker of phi (the station markers are made with the stations); stored sensors of
    the sensor nodes and of the spin angle and speed."""
    items.markers["spin"] = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=items.spinNode, coordinate=0))
    for node, st in items.stations.items():
        items.markers[(node, "x")] = st.markerX
        items.markers[(node, "y")] = st.markerY
    for node in sensorNodes:
        nd, _ = items.NodeCoordinates(node)
        items.sensors[node] = mbs.AddSensor(SensorNode(
            name=f"{name}:sensor{node}", nodeNumber=nd, storeInternal=True, writeToFile=False,
            outputVariableType=exu.OutputVariableType.Coordinates))
    items.spinSensors = tuple(mbs.AddSensor(SensorNode(
        name=f"{name}:spin{kind}", nodeNumber=items.spinNode, storeInternal=True, writeToFile=False,
        outputVariableType=ovt)) for kind, ovt in (("Angle", exu.OutputVariableType.Coordinates),
                                                    ("Speed", exu.OutputVariableType.Coordinates_t)))


def _AddSymbolicUnbalance(mbs, items, unb, speed, phi0, name):
    """Recorded symbolic unbalance loads, f_i = W^2 (re cos(W t + phi0) - im sin(W t + phi0)).

    The (x, y) pair of a station is one LoadForceVector on its position marker (one evaluation of
    the phase per step instead of two; a load costs about as much as its evaluation); any other
    unbalanced coordinate (tilts, a model without stations) a LoadCoordinate.
    """
    from exudyn.itemInterface import LoadCoordinate, LoadForceVector
    from .symbolic import RecordUserFunction, SymbolicVariable
    esym = exu.symbolic
    wVar = SymbolicVariable(mbs, f"{name}.unbalanceSpeed", speed)
    items.state["unbalanceSpeed"] = wVar
    items.unbalanceLoads = []

    def Make(re, im):
        def UFunbalance(mbs, t, load):
            ph = wVar * t + phi0
            return wVar * wVar * (re * esym.cos(ph) - im * esym.sin(ph))
        return UFunbalance

    def MakeVector(ux, uy):
        def UFunbalanceVector(mbs, t, loadVector):
            ph = wVar * t + phi0
            c = esym.cos(ph)
            s = esym.sin(ph)
            w2 = wVar * wVar
            return [w2 * (ux[0] * c - ux[1] * s), w2 * (uy[0] * c - uy[1] * s), 0.0]
        return UFunbalanceVector
    byIndex = {i: (re, im) for i, re, im in unb}
    lateral = NodeLateralDofs(items.rotorModel)
    for node, st in sorted(items.stations.items()):
        ix, iy = (int(v) for v in lateral[node])
        if ix not in byIndex and iy not in byIndex:
            continue
        ux, uy = byIndex.pop(ix, (0.0, 0.0)), byIndex.pop(iy, (0.0, 0.0))
        ld = mbs.AddLoad(LoadForceVector(name=f"{name}:unbalance{node}", markerNumber=st.markerPosition,
                                         loadVector=[0.0, 0.0, 0.0]))
        mbs.SetLoadParameter(ld, "loadVectorUserFunction",
                             RecordUserFunction(mbs, MakeVector(ux, uy), "loadVectorUserFunction", ld))
        items.unbalanceLoads.append(ld)
    for i, (re, im) in sorted(byIndex.items()):
        nd, loc = items.coordinateLocations[i]
        mk = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=nd, coordinate=loc))
        ld = mbs.AddLoad(LoadCoordinate(name=f"{name}:unbalance{i}", markerNumber=mk, load=0.0))
        mbs.SetLoadParameter(ld, "loadUserFunction", RecordUserFunction(mbs, Make(re, im), "loadUserFunction", ld))
        items.unbalanceLoads.append(ld)
