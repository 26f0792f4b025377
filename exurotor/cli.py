"""The ``exurotor`` command.

    exurotor campbell MODEL.toml --rpm START STOP N [--modes K] [--json FILE] [--plot FILE.png]
    exurotor unbalance MODEL.toml --rpm START STOP N --nodes I [J ...] [--json FILE] [--plot FILE.png]
    exurotor validate [--json FILE] [--markdown FILE.md] [--quick]
    exurotor reproduce [--study NAME ...] [--out DIR] [--quick]
    exurotor sweep SPEC.toml [--out FILE.csv] [--executor serial|processes|dask] [--workers N] ...

Bad input (wrong file, missing key, out-of-range value) prints one line naming the file, key and
allowed range, and exits with status 2 (no traceback).
"""

import argparse
import math
import sys

from .errors import ExurotorError, InputError

__all__ = ["main"]

RPM = math.pi / 30.0  # rad/s per rpm


def _Log(msg):
    print(msg, file=sys.stderr, flush=True)


def _SpeedGrid(rpmArgs):
    import numpy as np
    start, stop, n = rpmArgs
    try:
        start, stop = float(start), float(stop)
    except ValueError:
        raise InputError(f"--rpm START STOP N: START = {rpmArgs[0]!r}, STOP = {rpmArgs[1]!r}: must be numbers") from None
    try:
        n = int(n)
    except ValueError:
        raise InputError(f"--rpm START STOP N: N = {rpmArgs[2]!r}: must be an integer >= 1") from None
    if not (math.isfinite(start) and math.isfinite(stop)) or start < 0:
        raise InputError(f"--rpm START = {start!r}: allowed range [0, inf)")
    if stop < start:
        raise InputError(f"--rpm STOP = {stop!r}: must be >= START = {start!r}")
    if n < 1 or n > 100000:
        raise InputError(f"--rpm N = {n!r}: allowed range [1, 100000]")
    if n > 1 and stop == start:
        raise InputError(f"--rpm: STOP = START = {start!r} with N = {n}: give N = 1 or a range")
    return np.linspace(start, stop, n)


def _CmdCampbell(a):
    from .model.modelio import LoadRotorModel
    from .analysis.campbell import Campbell
    rpm = _SpeedGrid(a.rpm)
    if a.modes < 1:
        raise InputError(f"--modes = {a.modes}: allowed range [1, {10**6}]")
    model = LoadRotorModel(a.model)
    if a.modes > model.ndof:
        raise InputError(f"--modes = {a.modes}: allowed range [1, {model.ndof}] for {a.model} ({model.ndof} coordinates)")
    res = Campbell(model, rpm * RPM, nModes=a.modes)

    def Plot(path):
        from .plots import PlotCampbell
        PlotCampbell(res, path=path)
    return _Output(a, res.ToDict(), Plot, _PrintCampbell)


def _Output(a, data, Plot, Print):
    """--json FILE (else the table ``Print(data)`` on stdout) and --plot FILE.png (``Plot(path)``)."""
    from .io import WriteJsonAtomic
    if a.json:
        WriteJsonAtomic(a.json, data)
    if a.plot:
        Plot(a.plot)
    if not a.json:
        Print(data)
    return 0


def _PrintCampbell(d):
    print("speed_rpm  " + "  ".join(f"f{i+1}_Hz(zeta,whirl)" for i in range(len(d["dampedFrequencies_Hz"][0]))))
    for k, s in enumerate(d["speeds_rpm"]):
        cells = [f"{f:9.3f}({z:.3f},{w[0]})" for f, z, w in
                 zip(d["dampedFrequencies_Hz"][k], d["dampingRatios"][k], d["whirl"][k])]
        print(f"{s:9.1f}  " + "  ".join(cells))


def _CmdUnbalance(a):
    from .model.modelio import LoadRotorModel
    from .analysis.response import UnbalanceResponse
    rpm = _SpeedGrid(a.rpm)
    model = LoadRotorModel(a.model)
    for n in a.nodes:
        if n < 0 or n >= model.nNodes:
            raise InputError(f"--nodes: node {n}: allowed range [0, {model.nNodes - 1}] for {a.model}")
    if not getattr(model, "unbalances", None):
        raise InputError(f"{a.model}: unbalance: the model has no [[unbalance]] entry: nothing excites the rotor")
    res = UnbalanceResponse(model, rpm * RPM, nodes=a.nodes)

    def Plot(path):
        from .plots import PlotBode
        PlotBode(res, a.nodes[0], path=path)
    return _Output(a, res.ToDict(), Plot, lambda data: _PrintUnbalance(data, a.nodes))


def _PrintUnbalance(data, nodes):
    for n in nodes:
        d = data[str(n)]
        print(f"node {n}: speed_rpm amplitudeX_m amplitudeY_m phaseX_deg phaseY_deg")
        for k, s in enumerate(data["speeds_rpm"]):
            print(f"{s:9.1f} {d['amplitudeX_m'][k]:.6e} {d['amplitudeY_m'][k]:.6e} "
                  f"{d['phaseX_deg'][k]:8.2f} {d['phaseY_deg'][k]:8.2f}")


def _CmdValidate(a):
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


def _ModelCommand(sub, name, help, func):
    """Subcommand on a rotor model file over a speed grid, with --json and --plot."""
    c = sub.add_parser(name, help=help)
    c.add_argument("model", help="rotor model (TOML, see docs/models.md)")
    c.add_argument("--rpm", nargs=3, required=True, metavar=("START", "STOP", "N"))
    c.add_argument("--json", metavar="FILE", help="write the results as JSON (instead of the table)")
    c.add_argument("--plot", metavar="FILE.png")
    c.set_defaults(func=func)
    return c


def _Parser():
    p = argparse.ArgumentParser(prog="exurotor", description="Rotordynamics for Exudyn.")
    from . import __version__
    p.add_argument("--version", action="version", version=f"exurotor {__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    c = _ModelCommand(sub, "campbell", "Campbell diagram of a rotor model file", _CmdCampbell)
    c.add_argument("--modes", type=int, default=8, help="lowest lateral modes to keep (default 8)")

    u = _ModelCommand(sub, "unbalance", "unbalance response over speed", _CmdUnbalance)
    u.add_argument("--nodes", nargs="+", type=int, required=True, metavar="I")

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


def main(argv=None):
    """Entry point of the ``exurotor`` console script; returns the exit status."""
    args = _Parser().parse_args(argv)
    try:
        return args.func(args)
    except InputError as e:  # bad input: one line naming file/key/range, no traceback
        print(f"exurotor: error: {e}", file=sys.stderr)
        return 2
    except ExurotorError as e:  # numerical trouble: say what happened
        print(f"exurotor: failed: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("exurotor: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
