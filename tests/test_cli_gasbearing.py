"""`exurotor campbell` on a rotor file with a [[gasBearing]]: the Reynolds coefficients solved per
speed of the grid give the eigenvalues of the gas-bearing rig study's loader on the same rig, and
the rational-fit coordinates' poles (film states) are listed apart from the vibration modes."""

import json

import numpy as np
import pytest

from exurotor.analysis.campbell import Campbell
from exurotor.cli import main
from exurotor.machines.gasbearingrig import LoadGasBearingRig
from exurotor.reynolds.grid import Grid
from exurotor.studies.suites.modelfiles import WriteRigAsRotorFile
from exurotor.units import RPM

RPM_GRID = [0.0, 2000.0, 4000.0]
GRID = (36, 12)  # coarse Reynolds grid: a fast test; both paths use it


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    """The study's rig and the same rig as a plain rotor file with a [[gasBearing]] entry."""
    tmp = tmp_path_factory.mktemp("rig")
    mp = pytest.MonkeyPatch()
    mp.setenv("EXUROTOR_CACHE_DIR", str(tmp / "cache"))
    ref = LoadGasBearingRig(speedsRpm=RPM_GRID, grid=Grid(*GRID, 0.0))
    path = WriteRigAsRotorFile(tmp, ref.staticLoad, GRID)
    yield ref, path, tmp
    mp.undo()


def _Campbell(path, tmp, modes, capsys):
    out = tmp / f"campbell{modes}.json"
    assert main(["campbell", str(path), "--rpm", "0", "4000", "3", "--modes", str(modes), "--json", str(out)]) == 0
    return json.loads(out.read_text()), capsys.readouterr().err


def _Cells(d):
    """All (speed index, eigenvalue) of a JSON Campbell result."""
    re, im = d["eigenvalues_1_s"]["real"], d["eigenvalues_1_s"]["imag"]
    return [(k, complex(a, b)) for k in range(len(re)) for a, b in zip(re[k], im[k]) if a is not None]


def test_cli_gas_bearing_entry_gives_the_rig_loaders_eigenvalues(rig, capsys):
    ref, path, tmp = rig
    d, err = _Campbell(path, tmp, 6, capsys)
    assert "gasBearing[0] (node 6): Reynolds coefficients at 3 speed(s)" in err
    exact = Campbell(ref.rotor, np.array(RPM_GRID) * RPM, nModes=14, method="dense", track=False).eigenvalues
    cells = _Cells(d) + _Cells(dict(d["filmStates"]))
    assert len(cells) >= 3 * 7
    for k, lam in cells:
        # the same Reynolds solutions (per speed instead of one table) and fit; the command's Campbell
        # takes the reduced modal path (accepted eigenvalue error 1e-5), the reference the dense one
        assert np.min(np.abs(exact[k] - lam)) < 1e-5 * abs(lam)


def test_film_states_are_listed_apart_from_the_modes(rig, capsys):
    ref, path, tmp = rig
    d, _ = _Campbell(path, tmp, 4, capsys)
    z = np.array([[np.nan if v is None else v for v in row] for row in d["dampingRatios"]])
    assert np.all(z < 0.5) and z.shape == (3, 4)
    film = np.array([[np.nan if v is None else v for v in row] for row in d["filmStates"]["dampingRatios"]])
    assert np.nanmax(film) >= 0.5 and np.isfinite(film).sum() >= 4
    # every heavily damped pole (damping ratio >= 0.5) of the loader's dense solution at 4000 rpm that lies
    # among the listed modes' frequencies is a film state of the table (a nearly real one enters there)
    fHz = np.array([[np.nan if v is None else v for v in row] for row in d["filmStates"]["dampedFrequencies_Hz"]])
    lam = Campbell(ref.rotor, np.array(RPM_GRID) * RPM, nModes=14, method="dense", track=False).eigenvalues[2]
    lam = lam[lam.imag > 0]
    top = np.nanmax(d["dampedFrequencies_Hz"][2])
    heavy = lam.imag[(-lam.real / np.abs(lam) >= 0.5) & (lam.imag / (2 * np.pi) < top)] / (2 * np.pi)
    assert heavy.size >= 1
    for f in heavy:
        assert np.nanmin(np.abs(fHz[2] - f)) < 1e-4 * f
    # and what is left are the rotor's modes: every lightly damped pole of the dense solution up to the
    # highest listed mode is listed as a mode (the partition is complete in both directions)
    light = lam.imag[(-lam.real / np.abs(lam) < 0.5) & (lam.imag / (2 * np.pi) <= top * (1 + 1e-9))] / (2 * np.pi)
    np.testing.assert_allclose(np.sort(light), np.sort(d["dampedFrequencies_Hz"][2]), rtol=1e-4)
    assert main(["campbell", str(path), "--rpm", "0", "4000", "3", "--modes", "4"]) == 0
    table = capsys.readouterr().out
    assert "film states: poles of the gas bearings' rational-fit coordinates" in table and "state1_Hz" in table
