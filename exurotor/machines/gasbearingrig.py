"""The gas-bearing test rig (Pierart & Santos): FE rotor, ball bearing and a controllable gas film.

:func:`LoadGasBearingRig` reads ``models/gas_bearing_rig.toml`` (RotorModel schema plus a
``[gasBearingRig]`` section), computes the gas film's coefficient table with the Reynolds solver at
the static load of the rotor weight, and adds the film as a
:class:`~exurotor.machines.gasbearingelement.FrequencyDependentBearing` (rational fit realised with
extra coordinates) or as a synchronous speed-tabulated bearing.

Actuator: the paper's B (N/V, measured) relates the controller's output voltage to the force; the
Reynolds model gives B per volt at the piezo stack (``gapPerInput`` m/V of the bearing file). An
amplifier between the two multiplies the model's B by ``amplifierGain`` (default 1, reconstructed).
"""

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from ..checks import CheckChoice
from ..errors import InputError, ModelFileError
from ..io import ReadTomlFile
from ..modelfiles import ModelFile
from ..units import HzToRadPerS, RpmToRadPerS

__all__ = ["GasBearingRig", "LoadGasBearingRig", "RIG_MODEL", "CoarserGrid"]

#: the shipped rig file
RIG_MODEL = ModelFile("gas_bearing_rig.toml")

#: keys of ``overrides`` that change the ball-bearing support, and the one that changes the feed length
_SUPPORT_KEYS = ("kxx", "kyy")


@dataclass
class GasBearingRig:
    """The assembled rig: rotor model (with the gas bearing) and its data.

    Attributes:
        rotor: RotorModel with the ball bearing and the gas bearing.
        gasBearing: the gas-bearing component in ``rotor.bearings``.
        bearing: the Reynolds :class:`~exurotor.reynolds.geometry.GasBearing` (with the rig's overrides).
        table: :class:`~exurotor.reynolds.tables.CoefficientTable` (speeds x frequencies) at the static load.
        gasNode, sensorNode: nodes (0-based).
        staticLoad: (Wx, Wy) on the gas bearing (N).
        measuredB: the paper's B_xx, B_yy (N/V of controller output).
        reynoldsB: the Reynolds model's B (2 x 2, N/V at the amplifier input: includes ``amplifierGain``),
            0 Hz, first table speed.
        amplifierGain: piezo volts per controller volt (-).
        supportStiffness: (kxx, kyy) of the ball-bearing support (N/m).
        feedLength: injector feed length l (m).
        grid: the Reynolds grid of the table.
        provenance: the file's provenance rows.
        raw: the parsed ``[gasBearingRig]`` table.
    """
    rotor: Any
    gasBearing: Any
    bearing: Any
    table: Any
    gasNode: int
    sensorNode: int
    staticLoad: tuple
    measuredB: np.ndarray
    reynoldsB: np.ndarray
    amplifierGain: float = 1.0
    supportStiffness: tuple = (0.0, 0.0)
    feedLength: float = 0.0
    grid: Any = None
    provenance: list = field(default_factory=list)
    raw: dict = field(default_factory=dict)

    def InputMatrix(self, source="measured"):
        """B* (ndof x 2): force on x, y of the gas-bearing node per volt of (u_x, u_y) (N/V)."""
        CheckChoice("source", source, ("measured", "reynolds"), "GasBearingRig.InputMatrix")
        Bs = np.zeros((self.rotor.ndof, 2))
        d = self.rotor.NodeDofs(self.gasNode)[:2]
        Bs[np.ix_(d, [0, 1])] = self.ActuatorGains(source)
        return Bs

    def ActuatorGains(self, source="measured"):
        """2 x 2 actuator gain (N/V): the paper's diagonal B or the Reynolds model's."""
        CheckChoice("source", source, ("measured", "reynolds"), "GasBearingRig.ActuatorGains")
        return np.diag(self.measuredB) if source == "measured" else np.array(self.reynoldsB, float)

    def WithSupport(self, kxx, kyy):
        """The same rig with the ball-bearing support stiffnesses (kxx, kyy) (N/m); the film is reused."""
        from ..model.components import BEARING_COEFFICIENTS, LinearBearing
        from ..model.rotor import RotorModel
        ball = self.rotor.bearings[0]
        if ball.isSpeedDependent:
            raise InputError("GasBearingRig.WithSupport: the ball bearing has speed-dependent coefficients")
        vals = {n: ball.Value(n, 0.0) for n in BEARING_COEFFICIENTS}
        vals["kxx"], vals["kyy"] = float(kxx), float(kyy)
        r = self.rotor
        rotor = RotorModel(r.shaft, discs=r.discs, bearings=[LinearBearing(node=ball.node, **vals)] + list(r.bearings[1:]),
                           unbalances=r.unbalances, pointMasses=r.pointMasses, name=r.name, materials=r.materials,
                           axialOffset=r.axialOffset, provenance=r.provenance)
        return replace(self, rotor=rotor, supportStiffness=(float(kxx), float(kyy)))

    def OutputMatrix(self):
        """C (2 x ndof): x, y of the sensor node (m)."""
        Cs = np.zeros((2, self.rotor.ndof))
        d = self.rotor.NodeDofs(self.sensorNode)[:2]
        Cs[0, d[0]] = Cs[1, d[1]] = 1.0
        return Cs


def _RigidMass(rotor):
    """Total mass and first moment sum m z (kg, kg m) from the rotor mass matrix (rigid translation)."""
    M = rotor.ConstantMatrices().M.toarray()
    n = rotor.nShaftDofs
    v = np.zeros(M.shape[0])
    v[1:n:4] = 1.0
    vz = np.zeros(M.shape[0])
    vz[1:n:4] = rotor.nodePositions
    # rotation compatible with the rigid tilt about x: y = z, thetaX = -1
    vz[2:n:4] = -1.0
    return float(v @ M @ v), float(v @ M @ vz)


def _Positive(path, key, value, high):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < high:
        raise ModelFileError(path, key, f"= {value!r}: allowed range (0, {high:g})")
    return float(value)


def _Grid(path, raw, grid):
    from ..reynolds.grid import Grid
    if grid is not None:
        if not isinstance(grid, Grid):
            raise InputError(f"LoadGasBearingRig: grid = {grid!r}: must be a reynolds.grid.Grid")
        return grid
    g = raw.get("grid", [72, 24])
    try:
        return Grid(int(g[0]), int(g[1]), float(raw.get("gridClustering", 0.0)),
                    orificeRefinement=float(raw.get("gridOrificeRefinement", 0.0)),
                    orificeSource=str(raw.get("orificeSource", "annulus")))
    except (InputError, TypeError, ValueError, IndexError) as exc:
        raise ModelFileError(path, "gasBearingRig.grid", f"= {g!r}: {exc}") from None


def CoarserGrid(grid):
    """The grid with half the node counts and the same mapping (the coarse grid of a Richardson pair)."""
    if grid.nTheta % 2 or grid.nZ % 2:
        raise InputError(f"CoarserGrid: grid {grid.nTheta} x {grid.nZ}: Richardson extrapolation needs even node counts")
    return replace(grid, nTheta=grid.nTheta // 2, nZ=grid.nZ // 2)


def _StaticLoad(raw, base, gasNode):
    """Gas-bearing load: the rotor weight shared by the two supports (statics), or given (N)."""
    if raw.get("staticLoad", "gravity") != "gravity":
        return tuple(float(v) for v in raw["staticLoad"])
    zb = float(base.nodePositions[base.bearings[0].node])
    zg = float(base.nodePositions[gasNode])
    m, mz = _RigidMass(base)
    g = float(raw.get("gravity", 9.81))
    return (0.0, -m * g * (zb - mz / m) / (zb - zg))


def LoadGasBearingRig(path=None, model="frequency", speedsRpm=None, cacheDir=None, grid=None, overrides=None,
                      progress=False):
    """Load the rig (rotor TOML + ``[gasBearingRig]`` section) and build the gas-bearing component.

    Args:
        path: the rig file (default ``models/gas_bearing_rig.toml``).
        model: 'frequency' (rational fit with extra coordinates) or 'synchronous' (K, D at w = Omega).
        speedsRpm: spin speeds (rpm) of the coefficient table (default [0]); more than one gives a
            speed-dependent component (interpolated between speeds).
        cacheDir: CoefficientTable cache folder (default $EXUROTOR_CACHE_DIR or ~/.cache/exurotor).
        grid: Reynolds Grid (default the file's ``grid``, ``gridClustering``, ``gridOrificeRefinement`` and
            ``orificeSource``; with ``gridRichardson = true`` in the file, the table is the Richardson
            extrapolation (order 2) of the file's grid and the one with half its node counts). A grid given
            here is used alone.
        overrides: dict changing rig unknowns: ``kxx``, ``kyy`` (ball-bearing support, N/m),
            ``feedLength`` (m), ``amplifierGain`` (-) (used by the calibration and the sensitivity study).
        progress: progress bar over the table speeds.

    Returns:
        :class:`GasBearingRig`.

    Raises:
        ModelFileError: a missing or out-of-range key of the file, named with its dotted key.
        InputError: a bad argument (``model``, ``grid``, ``overrides``).

    Example:
        >>> rig = LoadGasBearingRig()                           # doctest: +SKIP
        >>> rig.rotor.ndof, rig.gasNode                         # doctest: +SKIP
        (78, 6)
    """
    from ..model.modelio import RotorModelFromDict
    from ..model.rotor import RotorModel
    from ..reynolds.modelfile import LoadGasBearing
    from ..reynolds.tables import CoefficientTable
    from .gasbearingelement import FrequencyDependentBearing, SynchronousGasBearing

    CheckChoice("model", model, ("frequency", "synchronous"), "LoadGasBearingRig")
    overrides = dict(overrides or {})
    allowed = _SUPPORT_KEYS + ("feedLength", "amplifierGain")
    for k, v in overrides.items():
        if k not in allowed:
            raise InputError(f"LoadGasBearingRig: overrides key {k!r}: allowed keys {allowed}")
        if isinstance(v, bool) or not isinstance(v, (int, float, np.floating)) or not 0 < float(v) < np.inf:
            raise InputError(f"LoadGasBearingRig: overrides[{k!r}] = {v!r}: must be a positive finite number")
    p = Path(path) if path is not None else RIG_MODEL
    data = ReadTomlFile(p)
    raw = data.pop("gasBearingRig", None)
    if not isinstance(raw, dict):
        raise ModelFileError(p, "gasBearingRig", "missing section (gasBearingFile, gasBearingNode, sensorNode)")
    prov = data.pop("provenance", [])
    if isinstance(prov, dict):          # the older one-table form: kept as the rotor's provenance
        data["provenance"] = prov
        prov = []
    for k in _SUPPORT_KEYS:
        if k in overrides:
            data["bearing"][0][k] = float(overrides[k])
    base = RotorModelFromDict(data, source=str(p))
    nNodes = base.nNodes

    def Node(key):
        v = raw.get(key)
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < nNodes:
            raise ModelFileError(p, f"gasBearingRig.{key}", f"= {v!r}: must be an integer in [0, {nNodes - 1}]")
        return v
    gasNode, sensorNode = Node("gasBearingNode"), Node("sensorNode")
    bearing = LoadGasBearing(p.parent / str(raw.get("gasBearingFile", "gas_bearing.toml")))
    if "clearance" in raw:
        bearing = replace(bearing, clearance=_Positive(p, "gasBearingRig.clearance", raw["clearance"], 1e-3))
    feed = float(overrides.get("feedLength", raw.get("feedLength", bearing.injectors[0].feedLength
                                                     if bearing.injectors else 0.0)))
    if "feedLength" in raw:
        _Positive(p, "gasBearingRig.feedLength", raw["feedLength"], 10.0)
    gain = float(overrides.get("amplifierGain", raw.get("amplifierGain", 1.0)))
    if "amplifierGain" in raw:
        _Positive(p, "gasBearingRig.amplifierGain", raw["amplifierGain"], 1e6)
    bearing = replace(bearing, injectors=[replace(i, feedLength=feed) for i in bearing.injectors])
    load = _StaticLoad(raw, base, gasNode)
    gr = _Grid(p, raw, grid)
    f0, f1, nf = raw.get("frequenciesHz", [0.0, 1500.0, 31])
    w = HzToRadPerS(np.linspace(float(f0), float(f1), int(nf)))
    rpm = [0.0] if speedsRpm is None else [float(v) for v in speedsRpm]
    speeds = RpmToRadPerS(np.array(rpm))
    table = CoefficientTable.Compute(bearing, w, speeds=speeds, load=load, grid=gr, cacheDir=cacheDir,
                                     progress=progress)
    if grid is None and raw.get("gridRichardson", False):   # the file's grid, extrapolated with half its nodes
        from ..reynolds.tables import RichardsonTable
        coarse = CoarserGrid(gr)
        table = RichardsonTable(table, CoefficientTable.Compute(bearing, w, speeds=speeds, load=load, grid=coarse,
                                                                cacheDir=cacheDir, progress=progress), 2.0)
    if model == "frequency":
        gb = FrequencyDependentBearing.FromTable(gasNode, table, nPoles=int(raw.get("nPoles", 3)))
    else:
        if speeds.size > 1 and speeds[-1] > w[-1]:
            raise InputError(f"LoadGasBearingRig: synchronous model needs frequencies up to the top speed "
                             f"{speeds[-1]:g} rad/s; the table stops at {w[-1]:g} rad/s")
        gb = SynchronousGasBearing(gasNode, table)
    rotor = RotorModel(base.shaft, discs=base.discs, bearings=list(base.bearings) + [gb],
                       unbalances=base.unbalances, pointMasses=base.pointMasses, name=base.name,
                       materials=base.materials, axialOffset=base.axialOffset, provenance=base.provenance)
    mb = np.asarray(raw.get("measuredInputMatrix", [9.2, 11.0]), float)
    rb = gain * table.activeForce[0, 0].real.copy()
    ball = base.bearings[0]
    return GasBearingRig(rotor=rotor, gasBearing=gb, bearing=bearing, table=table, gasNode=gasNode,
                         sensorNode=sensorNode, staticLoad=load, measuredB=mb, reynoldsB=rb, amplifierGain=gain,
                         supportStiffness=(ball.Value("kxx", 0.0), ball.Value("kyy", 0.0)), feedLength=feed, grid=gr,
                         provenance=prov, raw=raw)
