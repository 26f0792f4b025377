"""Any shipped model file as a linear rotor for the command line's Campbell and unbalance commands.

A rotor model file (docs/models.md) loads with :func:`exurotor.model.modelio.LoadRotorModel`; its
nonlinear laws (``[[law]]``) are linearised at their operating point and its gas bearings
(``[[gasBearing]]``) get their Reynolds coefficients at the speeds of the analysis
(:func:`exurotor.machines.modellaws.LinearisedRotor`). The
machine files of the studies have layouts of their own; this module recognises them by their
tables and either builds the linear rotor at its operating point or says in one line which
loader the file needs:

* blower (``[rotor]``, ``[[bearings]]``, ``[mrf]``): the rigid rotor with the MRF damper
  linearised at zero coil current (its passive coefficient), :func:`LoadBlowerModel`;
* gas-bearing rig (``[gasBearingRig]``): the flexible rotor with the gas bearing as a
  frequency-dependent element whose Reynolds coefficients are tabulated over the speed range
  asked for, :func:`LoadGasBearingRig`;
* centrifuge (``[geometry]``, ``[support]``, ``[motor]``): a hinged rotor on a nonlinear support
  driven by a motor; no matrix-path model: pointer to its loader and study;
* gas-bearing file (``[gas]``, ``[bearing]``, ``[[injectors]]``): a bearing, not a rotor: pointer.
"""

from pathlib import Path

from .errors import InputError
from .io import ReadTomlFile

__all__ = ["LoadLinearModel", "FileKind"]


def FileKind(data):
    """The kind of a parsed model file: 'rotor', 'blower', 'gasBearingRig', 'centrifuge', 'gasWhirl', 'gasBearing'.

    Example:
        >>> FileKind({"shaft": [], "bearing": []}), FileKind({"rotor": {}, "mrf": {}})
        ('rotor', 'blower')
    """
    if "gasBearingRig" in data:
        return "gasBearingRig"
    if "mrf" in data and "rotor" in data:
        return "blower"
    if "geometry" in data and "support" in data and "motor" in data:
        return "centrifuge"
    if "rotor" in data and "hybrid" in data and "gas" in data:
        return "gasWhirl"
    if "gas" in data and isinstance(data.get("bearing"), dict):
        return "gasBearing"
    return "rotor"


# the gas-bearing rig study's table speeds (rpm): the Reynolds solutions there are known to converge
_RIG_TABLE_RPM = (0.0, 2000.0, 4000.0, 6000.0, 9000.0, 12000.0, 15000.0, 18000.0)


def _RigTableSpeeds(topRpm):
    """Table speeds (rpm) covering [0, topRpm]: the study's speeds, ending at or above topRpm."""
    out = [v for v in _RIG_TABLE_RPM if v < topRpm] or [0.0]
    above = [v for v in _RIG_TABLE_RPM if v >= topRpm]
    out.append(above[0] if above else topRpm)
    return out if len(out) > 1 or out[0] > 0 else [0.0]


def LoadLinearModel(path, speedRangeRpm=(0.0, 0.0), log=None, speedsRpm=None, progress=False):
    """A linear rotor system (matrix path) from any shipped kind of model file.

    Args:
        path: the TOML file.
        speedRangeRpm: (lowest, highest) speed (rpm) the model will be analysed at; the gas-bearing
            rig tabulates its bearing coefficients over it.
        log: function taking one line, told how a machine file was linearised (or None).
        speedsRpm: the speeds (rpm) of the analysis: a rotor file's ``[[gasBearing]]`` entries get
            their Reynolds coefficients at each of them (default the two ends of ``speedRangeRpm``).
        progress: progress over those Reynolds solutions.

    Returns:
        a LinearRotorSystem (RotorModel or RigidRotorModel).

    Raises:
        ModelFileError: a problem in the file (naming file and key).
        InputError: a file that has no matrix-path model, naming the loader it needs.
    """
    p = Path(path)
    data = ReadTomlFile(p)
    kind = FileKind(data)
    say = log or (lambda msg: None)
    if kind == "rotor":
        from .machines.modellaws import LinearisedRotor
        from .model.modelio import RotorModelFromDict
        from .model.rossio import IsRossRotorData, LoadRossRotor
        if IsRossRotorData(data):
            return LoadRossRotor(p)
        model = RotorModelFromDict(data, source=str(p))
        for e in getattr(model, "laws", None) or []:
            op = ", ".join(f"{k} = {v:g}" for k, v in e["operatingPoint"].items()) or "centred, zero input"
            say(f"{p}: {e['key']} ({e['kind']}, node {e['node']}) linearised at its operating point ({op})")
        if getattr(model, "gasBearings", None) and speedsRpm is None:
            speedsRpm = sorted({float(speedRangeRpm[0]), float(speedRangeRpm[1])})
        return LinearisedRotor(model, source=str(p), speedsRpm=speedsRpm, progress=progress, log=log)
    if kind == "blower":
        from .machines.blower import LoadBlowerModel
        blower = LoadBlowerModel(p)
        c = float(blower.mrf.Coefficient(0.0))
        say(f"{p}: blower rotor, MRF damper linearised at zero coil current (c = {c:g} N s/m in "
            f"bearing {blower.mrfBearing})")
        return blower.Rotor(mrfCoefficient=c)
    if kind == "gasBearingRig":
        from .studies.gas_bearing_rig import LoadGasBearingRig
        table = _RigTableSpeeds(float(speedRangeRpm[1]))
        say(f"{p}: gas-bearing rig, gas bearing as a frequency-dependent element tabulated at "
            f"{', '.join(f'{v:g}' for v in table)} rpm")
        return LoadGasBearingRig(p, speedsRpm=table).rotor
    if kind == "centrifuge":
        raise InputError(f"{p}: a hinged centrifuge rotor on a nonlinear support with a drive motor: no "
                         f"matrix-path rotor; load it with exurotor.machines.centrifuge.LoadCentrifugeModel "
                         f"(critical speeds: exurotor.analysis.centrifuge.CriticalSpeeds; study: exurotor "
                         f"reproduce --study centrifuge)")
    if kind == "gasWhirl":
        raise InputError(f"{p}: a rigid rotor on transient gas films (no constant-coefficient bearings): load it "
                         f"with exurotor.studies.gas_bearing_transient.LoadWhirlModel (onset of whirl: "
                         f"exurotor.analysis.gaswhirl.WhirlOnset; study: exurotor reproduce --study "
                         f"gas_bearing_transient)")
    raise InputError(f"{p}: a gas-bearing file (a bearing, not a rotor): load it with "
                     f"exurotor.reynolds.modelfile.LoadGasBearing; a rotor refers to it (see "
                     f"models/gas_bearing_rig.toml)")
