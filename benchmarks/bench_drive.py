"""The DC-motor drive of the 17-element rotor as a connector on the spin coordinate: three forms.

A free-spin run-up (DC motor at constant voltage, unbalance at node 6, Sommerfeld coupling, GA,
h = 1e-4) with the motor as (a) a Python connector user function (the baseline), (b) a recorded
symbolic user function, (c) Exudyn's built-in CoordinateSpringDamperExt (damping with a velocity
offset, no user function). Prints the wall time per simulated second, the ratio to the baseline
run in the same process, and the largest spin-speed difference to the baseline (the forms are the
same law, so it must be at rounding level). The free-spin rotor's own force and mass-matrix user
functions dominate the run, so the drive form changes the wall time by a few per cent only. A
one-off comparison with the former in-object form (the torque inside the rotor's force function,
no longer in the code) gave 1.9-2.5 s against 1.6-2.2 s for the connectors (0.2 s simulated,
shared machine), with the same spin speed to 2e-15.

Run: .venv/bin/python benchmarks/bench_drive.py [simulatedSeconds]
"""

import sys
from pathlib import Path

from timing import QuietEnvironment  # noqa: E402  (standard library only: numpy is not loaded yet)

QuietEnvironment(oneBlasThread=False)

import numpy as np  # noqa: E402

import exudyn as exu  # noqa: E402

from exurotor.builders.drive import AddFlexibleSpinDrive  # noqa: E402
from exurotor.builders.flexible import CreateFlexibleRotor  # noqa: E402
from exurotor.builders.simulate import SimulateTime  # noqa: E402
from exurotor.laws.dcmotor import DCMotor  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
MOTOR = DCMotor(torqueConstant=1.0, backEmfConstant=1.0, resistance=0.38, voltage=154.0)


def Run(model, form, endTime):
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateFlexibleRotor(mbs, model, speed=0.0, drive="none", show=False)
    AddFlexibleSpinDrive(mbs, rotor, MOTOR, form=form)
    mbs.Assemble()
    res = SimulateTime(mbs, endTime, stepSize=1e-4, solver="GeneralizedAlpha", progress=False)
    return res.wallTimePerSimulatedSecond, rotor.Spin()[2]


def main():
    endTime = float(sys.argv[1]) if len(sys.argv) > 1 else 0.2
    model = LoadRotorModel(MODEL)
    rows = {form: Run(model, form, endTime) for form in ("python", "symbolic", "builtin")}
    base, wBase = rows["python"]
    print(f"fe17 DC-motor run-up, {endTime:g} s, GA h = 1e-4 (wall times pessimistic on a shared machine)")
    print(f"{'form':10s} {'s/s':>8s} {'ratio':>7s} {'max |dw| (rad/s)':>18s}")
    for form, (wall, w) in rows.items():
        print(f"{form:10s} {wall:8.3f} {base / wall:6.2f}x {float(np.max(np.abs(w - wBase))):18.3g}")


if __name__ == "__main__":
    main()
