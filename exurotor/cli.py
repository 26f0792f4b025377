"""The ``exurotor`` command.

    exurotor campbell MODEL.toml --rpm START STOP N [--modes K] [--units rpm|rad/s] [--json FILE] [--plot FILE]
    exurotor unbalance MODEL.toml --rpm START STOP N --nodes I [J ...] [--units rpm|rad/s] [--json FILE] [--plot FILE]
    exurotor validate [--json FILE] [--markdown FILE.md] [--quick]
    exurotor reproduce [--study NAME ...] [--out DIR] [--quick]
    exurotor sweep SPEC.toml [--out FILE.csv] [--executor serial|processes|dask] [--workers N] ...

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

__all__ = ["main", "MAX_RPM"]

from .checks import MAX_SPEED_RPM as MAX_RPM  # noqa: E402 - the highest speed accepted (rpm)

RPM = math.pi / 30.0  # rad/s per rpm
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
    return LoadLinearModel(path, speedRangeRpm=(float(rpm[0]), float(rpm[-1])), log=_Log)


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
    from .analysis.modal import Campbell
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
    res = _Campbell(model, rpm * RPM, a.modes)
    if res.nModes == 0 or not (res.dampedFrequencies == res.dampedFrequencies).any():
        raise NumericalError(f"{a.model}: no oscillatory mode at any speed of the grid (all eigenvalues "
                             f"real): nothing to draw in a Campbell diagram")

    def Plot(path):
        from .plots import PlotCampbell
        PlotCampbell(res, path=path, units=a.units)
    return _Output(a, res, Plot, _PrintCampbell)


def _Output(a, res, Plot, Print):
    """--json FILE (else the table ``Print(data)`` on stdout) and --plot FILE (``Plot(path)``)."""
    from .analysis.resultio import ResultToDict
    from .io import WriteTextAtomic
    import json
    data = ResultToDict(res, units=a.units)
    if a.json:
        WriteTextAtomic(a.json, json.dumps(data, indent=1, allow_nan=False) + "\n")
    if a.plot:
        Plot(a.plot)
    if not a.json:
        Print(data)
    return 0


def _Cell(v, fmt):
    return "-" if v is None or isinstance(v, str) else format(v, fmt)


def _PrintCampbell(d):
    """One row per speed, one column group per tracked mode (a column follows one mode branch)."""
    sN = "rpm" if d["units"] == "rpm" else "rad_s"
    fN = "Hz" if d["units"] == "rpm" else "rad_s"
    f = d[f"dampedFrequencies_{fN}"]
    nCols = len(f[0]) if f else 0
    print(f"speed_{sN:<5} " + " ".join(f"| mode{j + 1}_{fN:<5} damping_ratio log_dec whirl " for j in range(nCols)))
    for k, s in enumerate(d[f"speeds_{sN}"]):
        cells = []
        for j in range(nCols):
            w = d["whirl"][k][j]
            cells.append(f"| {_Cell(f[k][j], '11.4f')} {_Cell(d['dampingRatios'][k][j], '13.5f')} "
                         f"{_Cell(d['logDecrements'][k][j], '7.4f')} {(w or '-'):<8}")
        print(f"{s:11.2f} " + " ".join(cells))
    for c in d.get("criticalSpeeds", []):
        print(f"critical speed (1X): {c[f'speed_{sN}']:.2f} {sN.replace('_', '/')}, mode {c['mode'] + 1}, "
              f"{c['whirl']} whirl")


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
    res = UnbalanceResponse(model, rpm * RPM, nodes=nodes)

    def Plot(path):
        from .plots import PlotBode
        PlotBode(res, nodes, path=path, units=a.units)
    return _Output(a, res, Plot, _PrintUnbalance)


def _PrintUnbalance(data):
    sN = "rpm" if data["units"] == "rpm" else "rad_s"
    for c, n in enumerate(data["nodes"]):
        print(f"node {n}: speed_{sN} amplitudeX_m amplitudeY_m phaseX_deg phaseY_deg")
        for k, s in enumerate(data[f"speeds_{sN}"]):
            print(f"{s:11.2f} {data['amplitudeX_m'][k][c]:.6e} {data['amplitudeY_m'][k][c]:.6e} "
                  f"{data['phaseX_deg'][k][c]:8.2f} {data['phaseY_deg'][k][c]:8.2f}")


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
        WriteTextAtomic(a.markdown, "# Validation (V&V table)\n\nWritten by `exurotor validate --markdown` "
                        f"(exurotor {__version__}). Each row compares a computed number with an independent "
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
