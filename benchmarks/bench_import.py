"""Import cost of exurotor (target: `import exurotor` <= 1 s), against `import numpy` and the
bare interpreter measured in the same run, each in a fresh process (best of 5)."""

import subprocess
import sys

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import BestOf


def _ImportTime(code, repeat=5):
    """Best wall time (s) of ``python -c code`` in a fresh process."""
    return BestOf(lambda: subprocess.run([sys.executable, "-c", code], check=True), repeat)[0]


def main():
    bare = _ImportTime("pass")
    rows = [("python -c pass (baseline)", bare),
            ("import numpy", _ImportTime("import numpy")),
            ("import exurotor", _ImportTime("import exurotor")),
            ("import exurotor; exurotor.LoadRotorModel (model layer)", _ImportTime("import exurotor; exurotor.LoadRotorModel")),
            ("import exurotor; exurotor.CreateFlexibleRotor (pulls in exudyn)",
             _ImportTime("import exurotor; exurotor.CreateFlexibleRotor"))]
    print(f"{'what':62s} {'wall (s)':>9s} {'minus bare':>11s} {'ratio to bare':>14s}")
    for name, t in rows:
        print(f"{name:62s} {t:9.3f} {t - bare:11.3f} {t / bare:14.2f}")
    t = dict(rows)["import exurotor"]
    print(f"\nimport exurotor: {t:.3f} s (target <= 1 s): {'met' if t <= 1.0 else 'NOT met'}")


if __name__ == "__main__":
    main()
