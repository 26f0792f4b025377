"""Every example script runs headless from a scratch folder and passes its own assertion."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "examples").glob("*.py"))


@pytest.mark.parametrize("script", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_runs(script, tmp_path):
    env = dict(os.environ, EXUDYN_SUPPRESS_UI_WINDOW_OPEN="1", MPLBACKEND="Agg", EXUROTOR_NO_PROGRESS="1",
               EXUROTOR_CACHE_DIR=str(tmp_path / "cache"))
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, f"{script.name} failed:\n{r.stdout[-2000:]}\n{r.stderr[-4000:]}"
    assert not (tmp_path / "solution").exists()  # no Exudyn solution files
    # figures only in the folder the example makes for them
    stray = [p.name for p in tmp_path.iterdir() if p.is_file()]
    assert not stray, f"{script.name} wrote {stray} into the working directory"
