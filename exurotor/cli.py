"""The ``exurotor`` command.

    exurotor campbell MODEL.toml --rpm START STOP N [--modes K] [--units rpm|rad/s] [--json FILE] [--plot FILE]
    exurotor unbalance MODEL.toml --rpm START STOP N --nodes I [J ...] [--units rpm|rad/s] [--operating-range MIN MAX] [--json FILE] [--plot FILE]
    exurotor static MODEL.toml [--gravity GX GY GZ] [--speed-rpm RPM] [--supports I ...] [--json FILE] [--plot FILE]
    exurotor ucs MODEL.toml [--stiffness KMIN KMAX N] [--modes K] [--bearings I ...] [--json FILE] [--plot FILE]
    exurotor level1 MODEL.toml --rpm MCS --stations I [J ...] [--qa Q | --stage P DC HC [RATIO] ...] [--json FILE] [--plot FILE]
    exurotor convert ROSS.toml OUT.toml
    exurotor validate [--json FILE] [--markdown FILE.md] [--quick]
    exurotor reproduce [--study NAME ...] [--out DIR] [--quick]
    exurotor sweep SPEC.toml [--out FILE.csv] [--executor serial|processes|dask] [--workers N] ...

MODEL.toml is an exurotor model file (docs/models.md), a shipped machine file (linearised at its
operating point) or a rotor file saved by ROSS (docs/ross.md), told apart by its content. A model
file's nonlinear laws are linearised at their operating point; its gas bearings get their Reynolds
coefficients at every speed of --rpm (progress shown, each speed cached). The Campbell table and
JSON list the poles of frequency-dependent bearings' extra coordinates ("film states") apart from
the vibration modes.
Bad input (wrong file, missing key, out-of-range value, an output path that cannot be written)
prints one line naming the file or argument, the value and the allowed range, and exits with
status 2 (no traceback) before any computation starts. Numerical trouble prints one line and exits
with 1; an interruption (Ctrl-C or SIGTERM) prints "interrupted" and exits with 130 (143 for
SIGTERM). ``--units`` chooses speeds in rpm and frequencies in Hz (default) or both in rad/s for
the table, the JSON field names and the plot. ``--plot`` writes the format of its file ending
(.png, .pdf, .svg, .eps, .ps).
"""

import argparse
import math
import signal
import sys
import warnings

from .errors import ExurotorError, InputError
from .units import RPM, TWO_PI

__all__ = ["main", "MAX_RPM"]

from .checks import MAX_SPEED_RPM as MAX_RPM  # noqa: E402 - the highest speed accepted (rpm)

_PLOT_SUFFIXES = (".png", ".pdf", ".svg", ".eps", ".ps")  # = plots.FIGURE_SUFFIXES (no matplotlib import here)


def _Log(msg):
    print(msg, file=sys.stderr, flush=True)


def _SpeedGrid(rpmArgs):
    """--rpm START STOP N -> the speed grid (rpm), each part checked and blamed by name."""
    import numpy as np
    names = ("START", "STOP")
    values = []
    for name, text in zip(names, rpmArgs[:2]):
        try:
            v = float(text)
        except ValueError:
            raise InputError(f"--rpm {name} = {text!r}: must be a number (rpm)") from None
        if not math.isfinite(v) or not 0.0 <= v <= MAX_RPM:
            raise InputError(f"--rpm {name} = {text!r}: allowed range [0, {MAX_RPM:g}] rpm")
        values.append(v)
    start, stop = values
    try:
        n = int(rpmArgs[2])
    except ValueError:
        raise InputError(f"--rpm N = {rpmArgs[2]!r}: must be an integer in [1, 100000]") from None
    if stop < start:
        raise InputError(f"--rpm STOP = {stop!r}: must be >= START = {start!r}")
    if n < 1 or n > 100000:
        raise InputError(f"--rpm N = {n!r}: allowed range [1, 100000]")
    if n > 1 and stop == start:
        raise InputError(f"--rpm: STOP = START = {start!r} with N = {n}: give N = 1 or a range")
    return np.linspace(start, stop, n)


def _CheckOutputs(a):
    """--json and --plot: writable, and --plot of a known figure type (before any work)."""
    from .checks import CheckOutputFile
    if getattr(a, "json", None):
        CheckOutputFile("--json", a.json)
    if getattr(a, "plot", None):
        CheckOutputFile("--plot", a.plot, _PLOT_SUFFIXES)


def _LoadModel(path, rpm):
    """The rotor model of a model file (a machine file linearised at its operating point), or the
    one-line pointer to the loader a machine file needs."""
    from .machinefiles import LoadLinearModel
    return LoadLinearModel(path, speedRangeRpm=(float(rpm[0]), float(rpm[-1])), log=_Log,
                           speedsRpm=[float(v) for v in rpm], progress=True)


class _SpeedTicker:
    """A rotor model that ticks a progress bar each time an analysis asks for its speed-dependent
    part (one call per speed of a grid); everything else is the model's own."""

    def __init__(self, model, bar):
        self._model = model
        self._bar = bar

    def __getattr__(self, name):
        return getattr(self._model, name)

    @property
    def isSpeedDependent(self):
        return True  # ask per speed: the bearing part is cheap, and it drives the bar

    def BearingMatrices(self, speed=0.0):
        self._bar.update(1)
        return self._model.BearingMatrices(speed)


def _Campbell(model, speeds, nModes):
    """Campbell diagram with progress for long grids (a tick per speed where the model allows)."""
    from .analysis.campbell import Campbell
    from .progress import Progress
    if len(speeds) < 50 or not callable(getattr(model, "BearingMatrices", None)):
        return Campbell(model, speeds, nModes=nModes, keepShapes=False)
    bar = Progress(total=len(speeds), desc=f"campbell ({len(speeds)} speeds, {model.ndof} coordinates)")
    bar.update(1)  # the first speed's matrices come from Matrices(), not from the ticking part
    try:
        return Campbell(_SpeedTicker(model, bar), speeds, nModes=nModes, keepShapes=False)
    finally:
        bar.close()


def _CmdCampbell(a):
    from .errors import NumericalError
    rpm = _SpeedGrid(a.rpm)
    if a.modes < 1 or a.modes > 10 ** 6:
        raise InputError(f"--modes = {a.modes}: allowed range [1, {10**6}]")
    _CheckOutputs(a)
    model = _LoadModel(a.model, rpm)
    if a.modes > model.ndof:
        raise InputError(f"--modes = {a.modes}: allowed range [1, {model.ndof}] for {a.model} ({model.ndof} coordinates)")
    nFilm = _FilmCoordinates(model)
    res = _Campbell(model, rpm * RPM, min(a.modes + nFilm, model.ndof))
    if res.nModes == 0 or not (res.dampedFrequencies == res.dampedFrequencies).any():
        raise NumericalError(f"{a.model}: no oscillatory mode at any speed of the grid (all eigenvalues "
                             f"real): nothing to draw in a Campbell diagram")

    _WarnUnstable(res)  # film states included: negative damping is flagged wherever it is
    extra = None
    if nFilm:
        from .analysis.resultio import ResultToDict
        from .plots import FILM_STATE_DAMPING_RATIO, SplitFilmStates
        res, film = SplitFilmStates(res, nModes=a.modes)
        filmData = ResultToDict(film, units=a.units)
        filmData.pop("criticalSpeeds", None)  # a film state crossing 1X is no critical speed
        extra = {"filmStates": filmData, "filmStateDampingRatio": FILM_STATE_DAMPING_RATIO}

    def Plot(path):
        from .plots import PlotCampbell
        PlotCampbell(res, path=path, units=a.units, damping="logdec" if a.color == "logdec" else "ratio")
    return _Output(a, res, Plot, _PrintCampbell, extra=extra)


def _FilmCoordinates(model):
    """Number of extra (rational-fit) coordinates of the model's frequency-dependent bearings."""
    return sum(len(b.ExtraCoordinates()) for b in getattr(model, "bearings", [])
               if callable(getattr(b, "ExtraCoordinates", None)))


def _Output(a, res, Plot, Print, extra=None):
    """--json FILE (else the table ``Print(data)`` on stdout) and --plot FILE (``Plot(path)``).

    ``res`` is a result object (written by the lossless result writer) or a ready dict; ``extra``
    entries are added to it."""
    from .analysis.resultio import ResultToDict
    from .io import WriteTextAtomic
    import json
    data = dict(res) if isinstance(res, dict) else ResultToDict(res, units=getattr(a, "units", "rpm"))
    data.update(extra or {})
    if a.json:
        WriteTextAtomic(a.json, json.dumps(data, indent=1, allow_nan=False) + "\n")
    if a.plot:
        Plot(a.plot)
    if not a.json:
        Print(data)
    return 0


def _Cell(v, fmt):
    return "-".rjust(int(fmt.split(".")[0])) if v is None or isinstance(v, str) else format(v, fmt)


def _PrintCampbell(d, label="mode"):
    """One row per speed, one column group per tracked mode (a column follows one mode branch)."""
    sN = "rpm" if d["units"] == "rpm" else "rad_s"
    fN = "Hz" if d["units"] == "rpm" else "rad_s"
    f = d[f"dampedFrequencies_{fN}"]
    nCols = len(f[0]) if f else 0
    print(f"speed_{sN:<5} " + " ".join(f"| {label}{j + 1}_{fN:<5} damping_ratio log_dec whirl " for j in range(nCols)))
    for k, s in enumerate(d[f"speeds_{sN}"]):
        cells = []
        for j in range(nCols):
            w = d["whirl"][k][j]
            cells.append(f"| {_Cell(f[k][j], '11.4f')} {_Cell(d['dampingRatios'][k][j], '13.5f')} "
                         f"{_Cell(d['logDecrements'][k][j], '7.4f')} {(w or '-'):<8}"
                         + (" UNSTABLE" if _IsUnstable(d['logDecrements'][k][j]) else ""))
        print(f"{s:11.2f} " + " ".join(cells))
    for c in d.get("criticalSpeeds", []):
        print(f"critical speed (1X): {c[f'speed_{sN}']:.2f} {sN.replace('_', '/')}, mode {c['mode'] + 1}, "
              f"{c['whirl']} whirl")
    film = d.get("filmStates")
    if film and film[f"dampedFrequencies_{fN}"] and film[f"dampedFrequencies_{fN}"][0]:
        print(f"film states: poles of the gas bearings' rational-fit coordinates (tracked branches of median "
              f"damping ratio >= {d['filmStateDampingRatio']:g}, and single values >= it), not vibration modes:")
        _PrintCampbell(dict(film, criticalSpeeds=[], filmStates=None), label="state")


def _IsUnstable(logDecrement):
    """Negative damping beyond rounding (exurotor.analysis.stability.IsUnstable) for one table cell."""
    from .analysis.stability import IsUnstable
    return logDecrement is not None and bool(IsUnstable(logDecrement))


def _WarnUnstable(campbellResult):
    """One warning line on stderr if a mode has negative damping at a requested speed."""
    from .analysis.stability import UnstableModes
    bad = UnstableModes(campbellResult)
    if bad:
        worst = min(bad, key=lambda b: b[2])
        speeds = sorted({b[0] for b in bad})
        _Log(f"exurotor: warning: UNSTABLE: a mode has negative damping at {len(speeds)} speed(s), "
             f"{speeds[0] / RPM:.0f}-{speeds[-1] / RPM:.0f} rpm (least stable: "
             f"{worst[1] / TWO_PI:.3f} Hz, log dec {worst[2]:.4f} at {worst[0] / RPM:.0f} rpm)")
    return bad


def _CmdUnbalance(a):
    rpm = _SpeedGrid(a.rpm)
    _CheckOutputs(a)
    model = _LoadModel(a.model, rpm)
    from .analysis.response import UnbalanceResponse
    nStations = len(model.lateralDofs)
    for n in a.nodes:
        if n < 0 or n >= nStations:
            raise InputError(f"--nodes: node {n}: allowed range [0, {nStations - 1}] for {a.model}")
    if not getattr(model, "unbalances", None) and not getattr(model, "unbalanceMagnitude", 0.0):
        raise InputError(f"{a.model}: unbalance: the model has no [[unbalance]] entry: nothing excites the rotor")
    nodes = list(dict.fromkeys(a.nodes))  # each station once, in the order given
    api = _Api684Range(a)
    _WarnUnstableUnbalance(model, rpm * RPM)
    res = UnbalanceResponse(model, rpm * RPM, nodes=nodes)
    tables = []
    if api is not None:
        from .analysis.api684 import Api684Evaluation
        tables = [Api684Evaluation(res, n, api[0], api[1]) for n in nodes]

    def Plot(path):
        if tables:
            from .apiplots import PlotBodeApi684
            PlotBodeApi684(res, nodes[0], tables[0], path=path)
        else:
            from .plots import PlotBode
            PlotBode(res, nodes, path=path, units=a.units)

    def Print(d):
        _PrintUnbalance(d)
        for t in tables:
            _PrintApi684(t.ToDict())
    return _Output(a, res, Plot, Print, extra={"api684": [t.ToDict() for t in tables]} if tables else None)


def _Api684Range(a):
    """--operating-range MIN MAX (rpm) -> (min, max) in rad/s, or None."""
    if not getattr(a, "operating_range", None):
        return None
    lo, hi = a.operating_range
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo < 0 or hi <= 0 or hi < lo:
        raise InputError(f"--operating-range MIN MAX = {lo!r} {hi!r} rpm: need 0 <= MIN <= MAX, MAX > 0")
    return lo * RPM, hi * RPM


def _WarnUnstableUnbalance(model, speeds):
    """Warn if the rotor has a mode with negative damping at a speed of the unbalance response."""
    import numpy as np
    from .analysis.campbell import Campbell
    from .sweeps.blasthreads import BlasThreadLimit
    check = speeds if len(speeds) <= 60 else np.linspace(speeds[0], speeds[-1], 60)
    with BlasThreadLimit(1):   # many small eigen-problems: threads only oversubscribe the cores
        cr = Campbell(model, check, nModes=min(12, max(1, model.ndof // 2)), track=False, keepShapes=False)
    from .analysis.stability import UnstableModes
    bad = UnstableModes(cr)
    if bad:
        s = sorted({b[0] for b in bad})
        _Log(f"exurotor: warning: UNSTABLE rotor at {s[0] / RPM:.0f}-{s[-1] / RPM:.0f} rpm (a mode has "
             f"negative damping): the steady unbalance response does not exist there")


def _PrintApi684(t):
    print(f"API 684, node {t['node']} ({t['amplitude']} amplitude), operating range "
          f"{t['minimumOperatingSpeed_rpm']:.0f}-{t['maximumContinuousSpeed_rpm']:.0f} rpm:")
    print("  Nc_rpm   peak_um_0pk      AF   SM_%  required_SM_%  position  verdict")
    for p in t["peaks"]:
        af = "    n/a" if p["amplificationFactor"] is None else f"{p['amplificationFactor']:7.2f}"
        req = "     n/a" if p["requiredMargin_percent"] is None else f"{p['requiredMargin_percent']:8.1f}"
        print(f"{p['criticalSpeed_rpm']:8.0f} {p['peakAmplitude_m'] * 1e6:13.3f} {af} "
              f"{p['separationMargin_percent']:6.1f} {req}       {p['position']:8s}  {p['verdict'].upper()}")
    print(f"  verdict: {'PASS' if t['passed'] else 'FAIL'}")


def _PrintUnbalance(data):
    sN = "rpm" if data["units"] == "rpm" else "rad_s"
    for c, n in enumerate(data["nodes"]):
        print(f"node {n}: speed_{sN} amplitudeX_m amplitudeY_m phaseX_deg phaseY_deg")
        for k, s in enumerate(data[f"speeds_{sN}"]):
            print(f"{s:11.2f} {data['amplitudeX_m'][k][c]:.6e} {data['amplitudeY_m'][k][c]:.6e} "
                  f"{data['phaseX_deg'][k][c]:8.2f} {data['phaseY_deg'][k][c]:8.2f}")


def _CmdStatic(a):
    from .model.rossio import LoadRotorFile
    from .analysis.static import StaticAnalysis
    if not all(math.isfinite(g) for g in a.gravity):
        raise InputError(f"--gravity GX GY GZ = {a.gravity}: must be finite numbers (m/s^2)")
    if not math.isfinite(a.speed_rpm) or a.speed_rpm < 0:
        raise InputError(f"--speed-rpm = {a.speed_rpm!r}: allowed range [0, inf) rpm")
    _CheckOutputs(a)
    model = LoadRotorFile(a.model)
    res = StaticAnalysis(model, gravity=a.gravity, speed=a.speed_rpm * RPM, supports=a.supports)

    def Plot(path):
        from .apiplots import PlotStatic
        PlotStatic(res, path=path)
    return _Output(a, res.ToDict(), Plot, _PrintStatic)


def _PrintStatic(d):
    print(f"gravity {d['gravity_m_s2']} m/s^2, bearings at {d['speed_rpm']:.0f} rpm")
    print(f"max deflection {d['maxDeflection_m'] * 1e6:.3f} um at z = {d['maxDeflectionAt_m']:.4f} m; "
          f"max bending moment {d['maxBendingMoment_Nm']:.4g} N m at z = {d['maxBendingMomentAt_m']:.4f} m")
    print("bearing reactions (force on the rotor):")
    for r in d["reactions"]:
        extra = (f"  (to ground: {r['groundForce_N'][0]:.4g}, {r['groundForce_N'][1]:.4g} N)"
                 if "groundForce_N" in r else "")
        print(f"  {r['name']:30s} node {r['node']:3d}: Fx = {r['force_N'][0]:11.4g} N, "
              f"Fy = {r['force_N'][1]:11.4g} N{extra}")
    for n in d["notes"]:
        print(f"note: {n}")


def _CmdUcs(a):
    import numpy as np
    from .model.rossio import LoadRotorFile
    from .analysis.ucs import UndampedCriticalSpeedMap
    kmin, kmax, n = a.stiffness
    try:
        kmin, kmax, n = float(kmin), float(kmax), int(n)
    except ValueError:
        raise InputError(f"--stiffness KMIN KMAX N = {a.stiffness}: two numbers (N/m) and an integer") from None
    if not (0 < kmin < kmax < math.inf) or not 2 <= n <= 10000:
        raise InputError(f"--stiffness KMIN KMAX N = {kmin!r} {kmax!r} {n!r}: need 0 < KMIN < KMAX (N/m), "
                         f"N in [2, 10000]")
    if a.modes < 1:
        raise InputError(f"--modes = {a.modes}: allowed range [1, inf)")
    _CheckOutputs(a)
    model = LoadRotorFile(a.model)
    from .sweeps.blasthreads import BlasThreadLimit
    with BlasThreadLimit(1):   # many small eigen-problems: threads only oversubscribe the cores
        res = UndampedCriticalSpeedMap(model, np.logspace(math.log10(kmin), math.log10(kmax), n),
                                       nModes=a.modes, bearings=a.bearings)

    def Plot(path):
        from .apiplots import PlotUcs
        PlotUcs(res, path=path)
    return _Output(a, res.ToDict(), Plot, _PrintUcs)


def _PrintUcs(d):
    nM = len(d["criticalSpeeds_rpm"][0])
    print("stiffness_N_m  " + "  ".join(f"mode{i + 1}_rpm" for i in range(nM)))
    for k, row in zip(d["stiffnesses_N_m"], d["criticalSpeeds_rpm"]):
        print(f"{k:13.4e}  " + "  ".join(f"{v:9.1f}" for v in row))
    if d["intersections"]:
        print("intersections with the bearing stiffness curves:")
        for i in d["intersections"]:
            print(f"  {i['name']} {i['coefficient']}: mode {i['mode'] + 1} at {i['speed_rpm']:.0f} rpm, "
                  f"k = {i['stiffness_N_m']:.4g} N/m")


def _CmdLevel1(a):
    from .model.rossio import LoadRotorFile
    from .analysis.stability import AnticipatedCrossCoupling, LevelOneStability
    if not math.isfinite(a.rpm) or a.rpm <= 0:
        raise InputError(f"--rpm = {a.rpm!r}: allowed range (0, inf) rpm (the maximum continuous speed)")
    if a.qa is not None and a.stage:
        raise InputError("--qa and --stage: give one of them (QA directly, or the stages to compute it)")
    if a.qa is not None and not (math.isfinite(a.qa) and a.qa > 0):
        raise InputError(f"--qa = {a.qa!r}: allowed range (0, inf) N/m")
    _CheckOutputs(a)
    model = LoadRotorFile(a.model)
    for s in a.stations:
        if not 0 <= s < model.nNodes:
            raise InputError(f"--stations: node {s}: allowed range [0, {model.nNodes - 1}] for {a.model}")
    qA = a.qa
    if a.stage:
        rows = []
        for st in a.stage:
            if len(st) not in (3, 4):
                raise InputError(f"--stage {' '.join(map(str, st))}: give P_W DC_m HC_m [DENSITY_RATIO]")
            rows.append(list(st) + [1.0] * (4 - len(st)))
        qA = AnticipatedCrossCoupling([r[0] for r in rows], a.rpm * RPM, [r[1] for r in rows],
                                      [r[2] for r in rows], [r[3] for r in rows])
    from .sweeps.blasthreads import BlasThreadLimit
    with BlasThreadLimit(1):   # many small eigen-problems: threads only oversubscribe the cores
        res = LevelOneStability(model, a.rpm * RPM, a.stations, qA=qA)

    def Plot(path):
        from .apiplots import PlotLevelOne
        PlotLevelOne(res, path=path)
    return _Output(a, res.ToDict(), Plot, _PrintLevel1)


def _PrintLevel1(d):
    print(f"API 617 level I at {d['speed_rpm']:.0f} rpm, cross-coupling at nodes {d['stations']}")
    print("  Q_N_m          logdec   freq_Hz")
    for q, ld, f in zip(d["crossCouplings_N_m"], d["logDecrements"], d["frequencies_Hz"]):
        print(f"  {q:12.5g} {ld:9.4f} {f:9.3f}" + ("  UNSTABLE" if _IsUnstable(ld) else ""))
    q0 = "not reached" if d["Q0_N_m"] is None else f"{d['Q0_N_m']:.5g} N/m"
    print(f"Q0 (log dec = 0): {q0}")
    if d["QA_N_m"] is not None:
        ratio = "n/a" if d["Q0_over_QA"] is None else f"{d['Q0_over_QA']:.3f}"
        print(f"QA = {d['QA_N_m']:.5g} N/m, log dec at QA = {d['logDecAtQA']:.4f}, Q0/QA = {ratio}: "
              f"{'LEVEL II REQUIRED' if d['levelTwoRequired'] else 'level I passed'}")
    for n in d["notes"]:
        print(f"note: {n}")


def _CmdConvert(a):
    from pathlib import Path
    from .model.modelio import SaveRotorModel
    from .model.rossio import LoadRossRotor
    if Path(a.output).suffix.lower() != ".toml":
        raise InputError(f"convert: OUT.toml = {a.output!r}: must end in .toml")
    if Path(a.output).resolve() == Path(a.ross).resolve():
        raise InputError(f"convert: OUT.toml = {a.output!r} is the input file: give another path")
    from .checks import CheckOutputFile
    from .model.rossio import RossPedestal
    CheckOutputFile("OUT.toml", a.output)
    model = LoadRossRotor(a.ross)
    pedestals = [b.name for b in model.bearings if isinstance(b, RossPedestal)]
    if pedestals:
        raise InputError(f"convert: {a.ross}: pedestals (n_link) {pedestals} cannot be written: exurotor's "
                         f"model files have no pedestal table on this version (LoadRossRotor reads them)")
    SaveRotorModel(model, a.output)
    _Log(f"exurotor: wrote {a.output} ({model.nElements} shaft spans, {len(model.discs)} discs, "
         f"{len(model.bearings)} bearings and seals)")
    return 0


def _CmdValidate(a):
    from .checks import CheckOutputFile
    if a.json:
        CheckOutputFile("--json", a.json)
    if a.markdown:
        CheckOutputFile("--markdown", a.markdown)
    from .studies.validation import AllValidationCases
    from .report import ValidationTableMarkdown
    from .io import WriteJsonAtomic
    cases = AllValidationCases(quick=a.quick, log=_Log)
    print(ValidationTableMarkdown(cases))
    nPass = sum(c.passed for c in cases)
    print(f"{nPass} of {len(cases)} validation cases pass")
    if a.json:
        WriteJsonAtomic(a.json, {"cases": [c.AsDict() for c in cases]})
    if a.markdown:
        from . import __version__
        from .io import WriteTextAtomic
        WriteTextAtomic(a.markdown, "# Validation (V&V table)\n\nWritten by `exurotor validate --markdown"
                        + (" --quick" if a.quick else "") + f"` (exurotor {__version__}). Each row compares a computed number with an independent "
                        "reference (closed form, published value or a second method); the relative error is "
                        "absolute where the reference is 0. Tolerances and their reasons are in the code of "
                        "each case (`exurotor/studies/`).\n\n" + ValidationTableMarkdown(cases)
                        + f"\n{nPass} of {len(cases)} validation cases pass.\n")
    return 0 if nPass == len(cases) else 1


def _CmdReproduce(a):
    from .checks import CheckOutputFolder
    CheckOutputFolder("--out", a.out)
    from .reproduce import RunStudies
    outcomes = RunStudies(names=a.study or None, outDir=a.out, quick=a.quick, log=_Log)
    failed = [n for n, r, e in outcomes if r is None]
    bad = [n for n, r, e in outcomes if r is not None and not all(c.passed for c in r.validation)]
    if failed:
        _Log(f"failed studies: {', '.join(failed)}")
    if bad:
        _Log(f"studies with failing validation cases: {', '.join(bad)}")
    return 1 if failed else 0


def _CmdSweep(a):
    from .sweeps.spec import SweepMain
    return SweepMain(a.spec, a.out, executor=a.executor, workers=a.workers, address=a.scheduler,
                     cacheDir=a.cache, noCache=a.no_cache, log=_Log)


class _OneLineParser(argparse.ArgumentParser):
    """argparse with a one-line error (no usage block): 'exurotor campbell: error: ...'."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _ModelCommand(sub, name, help, func):
    """Subcommand on a rotor model file over a speed grid, with --units, --json and --plot."""
    c = sub.add_parser(name, help=help)
    c.add_argument("model", help="rotor model (TOML, see docs/models.md)")
    c.add_argument("--rpm", nargs=3, required=True, metavar=("START", "STOP", "N"),
                   help=f"speed grid in rpm, 0 <= START <= STOP <= {MAX_RPM:g}, N in [1, 100000]")
    c.add_argument("--units", choices=["rpm", "rad/s"], default="rpm",
                   help="rpm: speeds in rpm, frequencies in Hz (default); rad/s: both in rad/s "
                        "(table, JSON field names, plot)")
    c.add_argument("--json", metavar="FILE", help="write the results as JSON (instead of the table)")
    c.add_argument("--plot", metavar="FILE", help="figure; the format follows the ending: "
                   + ", ".join(_PLOT_SUFFIXES))
    c.set_defaults(func=func)
    return c


def _AddRossCommands(sub):
    """static, ucs, level1, convert."""
    def Outputs(c):
        c.add_argument("--json", metavar="FILE", help="write the results as JSON (instead of the table)")
        c.add_argument("--plot", metavar="FILE", help="figure; the format follows the ending: "
                       + ", ".join(_PLOT_SUFFIXES))

    st = sub.add_parser("static", help="static sag, bearing reactions, shear force and bending moment under gravity")
    st.add_argument("model", help="rotor model (exurotor or ROSS TOML)")
    st.add_argument("--gravity", nargs=3, type=float, default=[0.0, -9.80665, 0.0],
                    metavar=("GX", "GY", "GZ"), help="gravity (m/s^2), default 0 -9.80665 0")
    st.add_argument("--speed-rpm", type=float, default=0.0, help="speed of the bearing stiffness (rpm)")
    st.add_argument("--supports", nargs="+", type=int, metavar="I",
                    help="indices of the bearings that carry the load (default all, seals included)")
    Outputs(st)
    st.set_defaults(func=_CmdStatic)

    uc = sub.add_parser("ucs", help="undamped critical speed map against bearing stiffness")
    uc.add_argument("model", help="rotor model (exurotor or ROSS TOML)")
    uc.add_argument("--stiffness", nargs=3, default=["1e5", "1e10", "50"], metavar=("KMIN", "KMAX", "N"),
                    help="log-spaced stiffness grid (N/m), default 1e5 1e10 50")
    uc.add_argument("--modes", type=int, default=4, help="number of modes (default 4)")
    uc.add_argument("--bearings", nargs="+", type=int, metavar="I",
                    help="indices of the bearings to vary (default all)")
    Outputs(uc)
    uc.set_defaults(func=_CmdUcs)

    l1 = sub.add_parser("level1", help="API 617 level I stability (cross-coupling swept to zero log dec)")
    l1.add_argument("model", help="rotor model (exurotor or ROSS TOML)")
    l1.add_argument("--rpm", type=float, required=True, help="maximum continuous speed (rpm)")
    l1.add_argument("--stations", nargs="+", type=int, required=True, metavar="I",
                    help="nodes where the cross-coupling acts (impellers)")
    l1.add_argument("--qa", type=float, help="anticipated cross-coupling QA (N/m)")
    l1.add_argument("--stage", nargs="+", type=float, action="append", metavar="V",
                    help="one stage: power P (W), impeller diameter DC (m), width HC (m) [, density ratio]")
    Outputs(l1)
    l1.set_defaults(func=_CmdLevel1)

    cv = sub.add_parser("convert", help="convert a ROSS rotor file into an exurotor model file")
    cv.add_argument("ross", help="rotor file saved by ROSS (TOML)")
    cv.add_argument("output", help="exurotor model file to write (TOML)")
    cv.set_defaults(func=_CmdConvert)


def _Parser():
    p = _OneLineParser(prog="exurotor", description="Rotordynamics for Exudyn.")
    from . import __version__
    p.add_argument("--version", action="version", version=f"exurotor {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_OneLineParser)

    c = _ModelCommand(sub, "campbell", "Campbell diagram of a rotor model file", _CmdCampbell)
    c.add_argument("--modes", type=int, default=8, help="lowest lateral modes to keep (default 8)")

    u = _ModelCommand(sub, "unbalance", "unbalance response over speed", _CmdUnbalance)
    u.add_argument("--nodes", nargs="+", type=int, required=True, metavar="I",
                   help="stations (node numbers) to report and plot")
    c.add_argument("--color", choices=["zeta", "logdec"], default="zeta",
                   help="colour of the plot markers: damping ratio or log decrement (unstable marked)")
    u.add_argument("--operating-range", nargs=2, type=float, metavar=("MIN", "MAX"),
                   help="operating speed range (rpm): API 684 critical speeds, AF, separation margins")
    _AddRossCommands(sub)

    v = sub.add_parser("validate", help="run the analytic validation suite, print the V&V table")
    v.add_argument("--json", metavar="FILE")
    v.add_argument("--markdown", metavar="FILE.md", help="also write the table as Markdown")
    v.add_argument("--quick", action="store_true", help="coarser grids")
    v.set_defaults(func=_CmdValidate)

    s = sub.add_parser("sweep", help="run a parameter study from a TOML spec (docs/sweeps.md)")
    s.add_argument("spec", help="sweep spec (TOML), e.g. examples/sweep_bearing_montecarlo.toml")
    s.add_argument("--out", metavar="FILE.csv", help="default: the spec's sweep.output")
    s.add_argument("--executor", choices=["serial", "processes", "dask"])  # = sweepspec.EXECUTOR_KINDS
    s.add_argument("--workers", type=int, metavar="N")
    s.add_argument("--scheduler", metavar="ADDRESS", help="dask: 'local' or tcp://host:8786")
    s.add_argument("--cache", metavar="DIR")
    s.add_argument("--no-cache", action="store_true")
    s.set_defaults(func=_CmdSweep)

    r = sub.add_parser("reproduce", help="run every study into results/ and write the report")
    r.add_argument("--study", action="append", metavar="NAME", help="only this study (repeatable)")
    r.add_argument("--out", default="results", metavar="DIR")
    r.add_argument("--quick", action="store_true", help="coarser grids for a fast look")
    r.set_defaults(func=_CmdReproduce)
    return p


class _Terminated(KeyboardInterrupt):
    """SIGTERM, handled like Ctrl-C (pending work cancelled, one line, no traceback)."""


def _OnSigterm(signum, frame):
    raise _Terminated()


def _ShowWarning(message, category, filename, lineno, file=None, line=None):
    """Warnings as one line each ('exurotor: warning: ...'), without the source line."""
    print(f"exurotor: warning: {message}", file=sys.stderr, flush=True)


def main(argv=None):
    """Entry point of the ``exurotor`` console script; returns the exit status."""
    import threading
    onMain = threading.current_thread() is threading.main_thread()
    oldTerm = signal.signal(signal.SIGTERM, _OnSigterm) if onMain else None
    oldShow = warnings.showwarning
    warnings.showwarning = _ShowWarning
    try:
        args = _Parser().parse_args(argv)
        return args.func(args)
    except InputError as e:  # bad input: one line naming file/key/range, no traceback
        print(f"exurotor: error: {e}", file=sys.stderr)
        return 2
    except ExurotorError as e:  # numerical trouble: say what happened
        print(f"exurotor: failed: {e}", file=sys.stderr)
        return 1
    except MemoryError:
        print("exurotor: failed: out of memory (the model or the grid is too large for this machine)",
              file=sys.stderr)
        return 1
    except Exception as e:  # noqa: BLE001 - LAPACK failures are numerical trouble, the rest a bug
        import numpy as np
        if not isinstance(e, np.linalg.LinAlgError):
            raise
        print(f"exurotor: failed: linear algebra: {e}", file=sys.stderr)
        return 1
    except _Terminated:
        print("exurotor: interrupted (SIGTERM)", file=sys.stderr)
        return 143
    except KeyboardInterrupt:
        print("exurotor: interrupted", file=sys.stderr)
        return 130
    finally:
        warnings.showwarning = oldShow
        if onMain:
            signal.signal(signal.SIGTERM, oldTerm)


if __name__ == "__main__":
    sys.exit(main())
