"""Import cost of exurotor (target: `import exurotor` <= 1 s), against `import numpy` and the
bare interpreter measured in the same run, each in a fresh process (best of 5)."""

import subprocess
import sys
import time


def _Best(code, repeat=5):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True)
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    bare = _Best("pass")
    rows = [("python -c pass (baseline)", bare),
            ("import numpy", _Best("import numpy")),
            ("import exurotor", _Best("import exurotor")),
            ("import exurotor; exurotor.LoadRotorModel (model layer)", _Best("import exurotor; exurotor.LoadRotorModel")),
            ("import exurotor; exurotor.CreateFlexibleRotor (pulls in exudyn)",
             _Best("import exurotor; exurotor.CreateFlexibleRotor"))]
    print(f"{'what':62s} {'wall (s)':>9s} {'minus bare':>11s} {'ratio to bare':>14s}")
    for name, t in rows:
        print(f"{name:62s} {t:9.3f} {t - bare:11.3f} {t / bare:14.2f}")
    t = dict(rows)["import exurotor"]
    print(f"\nimport exurotor: {t:.3f} s (target <= 1 s): {'met' if t <= 1.0 else 'NOT met'}")


if __name__ == "__main__":
    main()
