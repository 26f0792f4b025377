"""Property test of the command line's argument handling: any mix of tokens for campbell and
unbalance gives a result (status 0) or a one-line error (status 1 or 2), never a traceback
(bounded number of examples; small grids so that the valid ones run fast)."""

import warnings
from pathlib import Path

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

from exurotor.cli import main  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MODELS = [str(ROOT / "models" / "example_rotor.toml"), str(ROOT / "models" / "centrifuge.toml"),
          str(ROOT / "models" / "gas_bearing.toml"), "missing.toml", str(ROOT / "README.md")]
_NUMBERS = ["0", "1", "3000", "-1", "nan", "inf", "1e309", "1e12", "x", "", "2.5", "1e-300", "0x10"]
_COUNTS = ["0", "1", "2", "3", "-1", "x", "2.5", "100001", ""]
_OUTPUTS = ["{tmp}/a.json", "{tmp}", "{tmp}/f.txt/x.json", "/proc/x.json", "{tmp}/p.png", "{tmp}/p.gif",
            "{tmp}/p.svg", "{tmp}/new/sub/p.pdf"]


def _Options(cmd):
    opts = [st.tuples(st.just("--modes"), st.one_of(st.integers(-3, 40).map(str), st.sampled_from(_NUMBERS))),
            st.tuples(st.just("--units"), st.sampled_from(["rpm", "rad/s", "Hz", ""])),
            st.tuples(st.just("--json"), st.sampled_from(_OUTPUTS)),
            st.tuples(st.just("--plot"), st.sampled_from(_OUTPUTS))]
    if cmd == "unbalance":
        opts = opts[1:] + [st.tuples(st.just("--nodes"), st.lists(st.integers(-2, 9).map(str), min_size=0, max_size=3)
                                     .map(" ".join))]
    return st.lists(st.one_of(opts), max_size=4)


@st.composite
def _Argv(draw):
    cmd = draw(st.sampled_from(["campbell", "unbalance"]))
    argv = [cmd, draw(st.sampled_from(MODELS))]
    if draw(st.booleans()) or cmd == "campbell":
        argv += ["--rpm", draw(st.sampled_from(_NUMBERS)), draw(st.sampled_from(_NUMBERS)),
                 draw(st.sampled_from(_COUNTS))]
    for name, value in draw(_Options(cmd)):
        argv += [name] + (value.split() if name == "--nodes" else [value])
    return argv


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                 HealthCheck.too_slow])
@given(argv=_Argv())
def test_any_arguments_give_a_result_or_a_one_line_error(tmp_path, capsys, argv):
    (tmp_path / "f.txt").write_text("x")
    argv = [a.format(tmp=tmp_path) for a in argv]
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            status = main(argv)
    except SystemExit as e:  # argparse: usage errors
        status = e.code
    err = capsys.readouterr().err.strip()
    assert status in (0, 1, 2), (argv, err)
    assert "Traceback" not in err, (argv, err)
    if status != 0:
        assert len(err.splitlines()) == 1 and err.startswith("exurotor"), (argv, err)
