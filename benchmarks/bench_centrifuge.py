"""Benchmark: Iskakov et al. 2022 centrifuge -- a 500-point frequency response and one slow passage in Exudyn.

1. Frequency response: reuses benchmarks/bench_averaging.py (FrequencyResponseCurve vs a scan +
   brentq baseline). Target <= 0.5 s.
2. Slow passage through the resonance at the paper's rate nu = 0.00025 (u1 0.9 -> 1.3, 1600 tau,
   24.6 s of rig time), DC motor, radial support: the Exudyn multibody model
   (exurotor.studies.centrifuge_mbs, generalized-alpha, h = 5e-4 s, symbolic user functions) against
   the scipy integration (DOP853) of the same passage in the full dimensionless equations (the
   baseline, measured in the same run), plus the Python-user-function variant of the Exudyn model.
   Accuracy: aMax and u1 at the escape jump of each against the full equations. Target <= 30 s wall.

Run: .venv/bin/python benchmarks/bench_centrifuge.py
"""

import os
import sys
import time
from pathlib import Path

os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parent))

from exurotor.analysis.centrifuge import PassageSummary, SimulateFull  # noqa: E402
from exurotor.machines.centrifuge import LoadCentrifugeModel  # noqa: E402
from exurotor.studies.centrifuge_mbs import EquivalentParameters, SimulateCentrifugeMbs  # noqa: E402


def Passage():
    model = LoadCentrifugeModel("centrifuge")
    par, _ = EquivalentParameters(model, 0.1, form="radial")
    nu, tauEnd = 2.5e-4, 1600.0
    SimulateFull(par, 10.0, form="radial", u1Start=0.9, rate=nu)      # warm-up (imports)
    t = time.perf_counter()
    full = SimulateFull(par, tauEnd, form="radial", u1Start=0.9, rate=nu)
    tFull = time.perf_counter() - t
    ref = PassageSummary(full)
    print(f"slow passage nu = {nu:g}, u1 0.9 -> 1.3 ({tauEnd:g} tau = {tauEnd / 65.01:.1f} s of rig time), radial")
    print(f"  baseline scipy DOP853, full dimensionless eqs : {tFull:7.2f} s   aMax {ref['aMax']:.5f}  "
          f"u1 at jump {ref['u1AtJump']:.5f}")
    for symbolic in (True, False):
        t = time.perf_counter()
        r = SimulateCentrifugeMbs(model, tauEnd, source="nonIdeal", u1Start=0.9, rate=nu, form="radial",
                                  symbolic=symbolic, progress=False)
        tAll = time.perf_counter() - t
        s = PassageSummary(r.passage)
        tag = "symbolic" if symbolic else "Python  "
        print(f"  Exudyn multibody, {tag} user functions      : {r.wallTime:7.2f} s solve ({tAll:.2f} s with build) "
              f"{r.steps} steps, target <= 30 s; ratio to scipy {r.wallTime / tFull:.2f}x   "
              f"aMax {s['aMax']:.5f} ({s['aMax'] / ref['aMax'] - 1:+.2e})  "
              f"u1 at jump {s['u1AtJump']:.5f} ({s['u1AtJump'] - ref['u1AtJump']:+.1e})  max tilt {r.maxTilt:.3f} rad")


def main():
    import bench_averaging
    bench_averaging.main()
    print()
    Passage()


if __name__ == "__main__":
    main()
