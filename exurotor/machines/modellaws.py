"""The nonlinear parts of a rotor model file as law objects, and the rotor linearised about them.

A model file (docs/models.md) may give nonlinear support laws (``[[law]]``: cubic support, MRF
damper, squeeze-film damper), a drive motor (``[motor]``) and gas bearings by reference to their
bearing file (``[[gasBearing]]``). :func:`exurotor.model.modelio.LoadRotorModel` reads them as
checked plain records (``model.laws``, ``model.motor``, ``model.gasBearings``); here they become
:mod:`exurotor.laws` objects, and :func:`LinearisedRotor` adds each law as a linear bearing with
its tangent stiffness and damping at the operating point written in the file (``x0``, ``y0`` in m,
``current`` in A for the MRF damper; default the centred position and zero current), for the
matrix-path analyses (Campbell diagram, unbalance response).

A ``[[gasBearing]]`` becomes a frequency-dependent bearing (:func:`GasBearingComponents`): the
Reynolds solver gives its coefficient table at the static load of the entry over the speeds of
the analysis, one table per speed (each cached on disk by itself, so a finer or longer speed grid
reuses the speeds computed before), realised as a rational fit with extra coordinates
(``model = "frequency"``) or as synchronous coefficients (``"synchronous"``).
"""

import numpy as np

from ..errors import InputError, ModelFileError
from ..model.components import LinearBearing
from ..model.rotor import RotorModel
from ..units import HzToRadPerS, RpmToRadPerS

__all__ = ["BuildLaw", "BuildMotor", "LinearisedRotor", "GasBearingComponents", "GAS_BEARING_DEFAULTS"]

#: defaults of the optional [[gasBearing]] keys: fit range of the rational model (Hz: start, stop,
#: count) and its number of poles, as the gas-bearing rig loader
GAS_BEARING_DEFAULTS = {"frequenciesHz": [0.0, 1500.0, 31], "nPoles": 3}


def _LawClass(kind):
    if kind == "cubicSupport":
        from ..laws.cubic import CubicSupport
        return CubicSupport
    if kind == "mrf":
        from ..laws.mrf import MRFDamper
        return MRFDamper
    if kind == "sfd":
        from ..laws.sfd import SqueezeFilmDamper
        return SqueezeFilmDamper
    raise InputError(f"law kind = {kind!r}: must be one of ['cubicSupport', 'mrf', 'sfd']")


def BuildLaw(entry, source="<model>"):
    """The law object of one ``model.laws`` record.

    Raises:
        ModelFileError: the law refuses a parameter (naming ``law[i]`` of ``source``).
    """
    try:
        return _LawClass(entry["kind"])(**entry["parameters"])
    except InputError as e:
        raise ModelFileError(source, entry.get("key", "law"), str(e)) from None


def BuildMotor(record, source="<model>"):
    """The :class:`~exurotor.laws.dcmotor.DCMotor` of a ``model.motor`` record (or None)."""
    if record is None:
        return None
    from ..laws.dcmotor import DCMotor
    try:
        return DCMotor(**record["parameters"])
    except InputError as e:
        raise ModelFileError(source, "motor", str(e)) from None


def _StaticLoad(entry, raw, source):
    """The static load (Wx, Wy) (N) of a [[gasBearing]]: its own, else the bearing file's operating point."""
    if "staticLoad" in entry:
        return tuple(float(v) for v in entry["staticLoad"])
    op = raw.get("operatingPoint", {}) if isinstance(raw.get("operatingPoint"), dict) else {}
    load = op.get("staticLoad")
    if not (isinstance(load, list) and len(load) == 2 and all(isinstance(v, (int, float)) for v in load)):
        raise ModelFileError(source, f"{entry.get('key', 'gasBearing')}.staticLoad",
                             f"missing: give staticLoad = [Wx, Wy] (N) here or [operatingPoint] staticLoad in "
                             f"{entry['file']}")
    return float(load[0]), float(load[1])


def _TableAtSpeeds(bearing, frequencies, speeds, load, grid, cacheDir, bar):
    """CoefficientTable over ``speeds`` (rad/s), solved (or read from the cache) one speed at a time."""
    from ..reynolds.tables import CoefficientTable
    rows = []
    for s in speeds:
        rows.append(CoefficientTable.Compute(bearing, frequencies, speeds=[float(s)], load=load, grid=grid,
                                             cacheDir=cacheDir))
        if bar is not None:
            bar.update(1)
    stack = lambda name: np.concatenate([getattr(t, name) for t in rows])
    return CoefficientTable(frequencies=rows[0].frequencies, speeds=np.asarray(speeds, float),
                            stiffness=stack("stiffness"), damping=stack("damping"),
                            activeForce=stack("activeForce"), positions=stack("positions"),
                            key="+".join(t.key[:12] for t in rows), fromCache=all(t.fromCache for t in rows))


def GasBearingComponents(model, speedsRpm, source="<model>", cacheDir=None, progress=False, log=None):
    """The bearing components of a model's ``[[gasBearing]]`` entries over the speeds of an analysis.

    Args:
        model: a RotorModel from :func:`~exurotor.model.modelio.LoadRotorModel`.
        speedsRpm: spin speeds (rpm) of the coefficient tables (those of the analysis); between
            them the coefficients are interpolated linearly.
        source: the file name for error messages.
        cacheDir: Reynolds table cache (default $EXUROTOR_CACHE_DIR or ~/.cache/exurotor).
        progress: progress over the Reynolds solutions (one per gas bearing and speed).
        log: function taking one line, told what is solved (or None).

    Returns:
        list of (entry, component): a
        :class:`~exurotor.machines.gasbearingelement.FrequencyDependentBearing` (``model =
        "frequency"``) or a speed-tabulated LinearBearing (``"synchronous"``) per entry.

    Raises:
        ModelFileError: a bad bearing file or a missing static load; InputError: bad speeds, or a
            synchronous model whose fit range does not reach the top speed.
    """
    from ..reynolds.grid import Grid
    from ..reynolds.modelfile import ReadGasBearingFile
    from .gasbearingelement import FrequencyDependentBearing, SynchronousGasBearing
    entries = list(getattr(model, "gasBearings", None) or [])
    rpm = np.unique(np.asarray(speedsRpm, float).ravel())
    if not entries:
        return []
    if rpm.size == 0 or not np.all(np.isfinite(rpm)):
        raise InputError(f"GasBearingComponents: speedsRpm = {list(speedsRpm)!r}: give finite speeds (rpm)")
    speeds = RpmToRadPerS(rpm)
    bar = None
    if progress:
        from ..progress import Progress
        bar = Progress(total=len(entries) * rpm.size, desc=f"gas bearing coefficients ({rpm.size} speeds)")
    out = []
    try:
        for i, e in enumerate(entries):
            key = e.get("key", f"gasBearing[{i}]")
            bearing, raw = ReadGasBearingFile(e["file"])
            load = _StaticLoad(dict(e, key=key), raw, source)
            f0, f1, nf = e.get("frequenciesHz", GAS_BEARING_DEFAULTS["frequenciesHz"])
            w = HzToRadPerS(np.linspace(float(f0), float(f1), int(nf)))
            grid = Grid(*e["grid"], 0.0 if bearing.injectors else 0.7) if "grid" in e else None
            if log is not None:
                log(f"{source}: {key} (node {e['node']}): Reynolds coefficients at {rpm.size} speed(s), "
                    f"static load ({load[0]:g}, {load[1]:g}) N, {e['model']} model")
            table = _TableAtSpeeds(bearing, w, speeds, load, grid, cacheDir, bar)
            if e["model"] == "frequency":
                comp = FrequencyDependentBearing.FromTable(e["node"], table,
                                                           nPoles=int(e.get("nPoles", GAS_BEARING_DEFAULTS["nPoles"])))
            else:
                if speeds[-1] > w[-1]:
                    raise InputError(f"{source}: {key}: the synchronous model needs coefficients up to the top "
                                     f"speed {rpm[-1]:g} rpm; frequenciesHz stops at {f1:g} Hz")
                comp = SynchronousGasBearing(e["node"], table)
            out.append((e, comp))
    finally:
        if bar is not None:
            bar.close()
    return out


def LinearisedRotor(model, source="<model>", speedsRpm=None, cacheDir=None, progress=False, log=None):
    """The rotor with each ``[[law]]`` replaced by its linearisation (a LinearBearing at its node)
    and each ``[[gasBearing]]`` by its Reynolds coefficients over ``speedsRpm``.

    Args:
        model: a RotorModel from :func:`~exurotor.model.modelio.LoadRotorModel`.
        source: the file name for error messages.
        speedsRpm: speeds (rpm) of the gas bearings' coefficient tables (needed only with gas bearings).
        cacheDir, progress, log: as :func:`GasBearingComponents`.

    Returns:
        ``model`` itself if it has no laws and no gas bearings, else a new RotorModel.

    Raises:
        ModelFileError: a bad law parameter; InputError: gas bearings without ``speedsRpm``.

    Example:
        >>> from exurotor.model.modelio import RotorModelFromDict
        >>> d = {"materials": {"s": {"density": 7810.0, "youngsModulus": 2.1e11, "shearModulus": 8.1e10}},
        ...      "shaft": [{"length": 0.25, "outerDiameter": 0.05, "material": "s", "count": 2}],
        ...      "law": [{"node": 0, "kind": "cubicSupport", "stiffnessX": 1e6, "cubicStiffness": 1e12,
        ...               "x0": 1e-3}, {"node": 2, "kind": "mrf", "maxCurrent": 2.0,
        ...               "coefficientSlope": 500.0, "current": 1.0}]}
        >>> r = LinearisedRotor(RotorModelFromDict(d))
        >>> [b.AsDict()["kxx"] for b in r.bearings[:1]], r.bearings[1].AsDict()["cxx"]
        ([4000000.0], 500.0)
    """
    gas = getattr(model, "gasBearings", None) or []
    if gas and speedsRpm is None:
        raise InputError(f"{source}: gas bearings ([[gasBearing]]) need the speeds of the analysis for their "
                         f"Reynolds coefficients: give speedsRpm")
    laws = getattr(model, "laws", None) or []
    if not laws and not gas:
        return model
    extra = []
    for e in laws:
        law = BuildLaw(e, source)
        op = e["operatingPoint"]
        K, C = law.Linearization(u=op.get("current", 0.0), x0=op.get("x0", 0.0), y0=op.get("y0", 0.0))
        coeff = {f"{t}{a}{b}": float(M[i, j]) for t, M in (("k", K), ("c", C))
                 for i, a in enumerate("xy") for j, b in enumerate("xy")}
        try:
            extra.append(LinearBearing(node=e["node"], **coeff))
        except InputError as err:
            raise ModelFileError(source, e.get("key", "law"), f"linearisation: {err}") from None
    if gas:
        extra += [c for _, c in GasBearingComponents(model, speedsRpm, source, cacheDir=cacheDir,
                                                     progress=progress, log=log)]
    out = RotorModel(model.shaft, discs=model.discs, bearings=list(model.bearings) + extra,
                     unbalances=model.unbalances, pointMasses=model.pointMasses, name=model.name,
                     materials=model.materials, axialOffset=model.axialOffset, provenance=model.provenance,
                     supports=model.supports)
    out.laws, out.motor, out.gasBearings = [], getattr(model, "motor", None), []
    return out
