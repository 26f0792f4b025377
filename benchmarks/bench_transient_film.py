"""Benchmark of the transient gas film (exurotor.reynolds.transient.TransientFilm).

A rigid rotor on two plain gas bearings (L/D = 1, R = 20 mm, C = 25 um) at 20 000 rpm, 64 steps per
revolution: each journal runs a forward whirl orbit (whirl ratio 0.5) around its static position at
eccentricity ratio 0.3, the two in opposite phase (a conical motion). One coupled step = one film step
of each bearing:

* "step": ``Advance`` (commit) of both films at the orbit's states;
* "step + linearised coupling": what the Exudyn connector's default coupling does per rotor step:
  ``Advance`` (commit=False) to the journal state predicted from the previous one
  (``PredictedJournalState``), ``Sensitivity``, and ``CommitLinearised`` at the orbit's state, for both.

Reported as CPU time per coupled step (ms), seconds of CPU per simulated second, and as a ratio to one
sparse LU factorisation (SuperLU, the film's ordering) of the step Jacobian of the same grid measured in
the same run. Target: <= 1 ms per coupled step on 72 x 24. Orbit amplitudes 5 % and 30 % of
the clearance (the Jacobian reuse works less well on a large orbit); the coarse preset 36 x 12 for
comparison. CPU time (time.process_time), best of a few repeats: the machine may be shared.

Then the whole coupled step in Exudyn: the rigid rotor of models/gas_bearing_transient.toml on two
72 x 24 films (linearised coupling, generalized-alpha) at 20 000 rpm (above its whirl onset, so the
orbit grows from the perturbation), 64 steps per revolution: CPU per rotor step of 640 steps (the
difference of a 704- and a 64-step run, so the equilibrium and set-up are not counted), for a
perturbation whose orbit stays small and one whose orbit grows to about half the clearance.

Run:  .venv/bin/python benchmarks/bench_transient_film.py [--quick]
"""

import argparse
import math
import time

from timing import QuietEnvironment  # noqa: E402  (standard library only: numpy is not loaded yet)

QuietEnvironment()

import numpy as np  # noqa: E402
import scipy.sparse.linalg as spla  # noqa: E402

from exurotor.builders.transientfilm import PredictedJournalState  # noqa: E402
from exurotor.reynolds.static import SUPERLU_ORDERING  # noqa: E402
from exurotor.reynolds.transient import TransientFilm  # noqa: E402
from exurotor.reynolds.validation import PlainBearing  # noqa: E402
from exurotor.units import RpmToRadPerS  # noqa: E402

SPEED_RPM = 20000.0
STEPS_PER_REV = 64


def Orbit(bearing, k, dt, speed, amplitude, phase):
    """Journal position and velocity of the forward whirl orbit at step k."""
    w = 0.5 * speed
    a = amplitude * bearing.clearance
    t = k * dt
    x0 = np.array([0.0, -0.3 * bearing.clearance])
    ang = w * t + phase
    pos = x0 + a * np.array([math.cos(ang) - math.cos(phase), math.sin(ang) - math.sin(phase)])
    vel = a * w * np.array([-math.sin(ang), math.cos(ang)])
    return pos, vel


def RunSteps(films, bearing, speed, dt, nSteps, amplitude, linearised):
    """CPU seconds for nSteps coupled steps (after one revolution of warm-up)."""
    phases = (0.0, math.pi)
    x0 = np.array([0.0, -0.3 * bearing.clearance])
    for f in films:
        f.Start(x0, speed)

    def Step(k):
        for f, ph in zip(films, phases):
            pos, vel = Orbit(bearing, k, dt, speed, amplitude, ph)
            if not linearised:
                f.Advance(dt, pos, vel, speed)
                continue
            if k > 1:                                    # the step to k, predicted at k - 1: commit it at k
                f.CommitLinearised(pos, vel)
            acc = (vel - Orbit(bearing, k - 1, dt, speed, amplitude, ph)[1]) / dt if k > 1 else np.zeros(2)
            f.Advance(dt, *PredictedJournalState(pos, vel, acc, dt), speed, commit=False)
            f.Sensitivity()
    for k in range(1, STEPS_PER_REV + 1):
        Step(k)
    stats0 = [dict(f.stats) for f in films]
    t = time.process_time()
    for k in range(STEPS_PER_REV + 1, STEPS_PER_REV + 1 + nSteps):
        Step(k)
    cpu = time.process_time() - t
    it = sum(f.stats["iterations"] - s["iterations"] for f, s in zip(films, stats0)) / (len(films) * nSteps)
    fac = sum(f.stats["factorisations"] - s["factorisations"] for f, s in zip(films, stats0))
    return cpu, it, fac


def LuTime(film, bearing, speed, dt, repeat):
    """Best CPU time of one SuperLU factorisation of the film's step Jacobian (after a warm-up)."""
    x0 = (0.0, -0.3 * bearing.clearance)
    film.Start(x0, speed)
    film.Advance(dt, x0, (0.0, 0.0), speed)
    op = film._op
    p = film.pressure.ravel()[film.fg.interior]
    diag = film._sigma1 * film._area * (2.0 / dt) * op.hNode
    jac = op.Matrix(-op.JacobianData(p, -diag))
    for _ in range(20):               # warm-up: the first factorisations of a process pay for fresh memory pages
        spla.splu(jac, permc_spec=SUPERLU_ORDERING)
    best = math.inf
    for _ in range(repeat):
        t = time.process_time()
        for _ in range(5):
            spla.splu(jac, permc_spec=SUPERLU_ORDERING)
        best = min(best, (time.process_time() - t) / 5)
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    b = PlainBearing(1.0)
    speed = RpmToRadPerS(SPEED_RPM)
    dt = 2.0 * math.pi / speed / STEPS_PER_REV
    stepsPerSecond = 1.0 / dt
    nSteps = 128 if args.quick else 640
    repeat = 2 if args.quick else 3
    print(f"two plain gas bearings, {SPEED_RPM:.0f} rpm, {STEPS_PER_REV} steps per revolution (dt = {dt * 1e6:.2f} us, "
          f"{stepsPerSecond:.0f} steps per simulated second); CPU time, best of {repeat}")
    for label, grid in (("72 x 24", None), ("36 x 12 (coarse)", "coarse")):
        films = [TransientFilm(b, grid=grid), TransientFilm(b, grid=grid)]
        lu = LuTime(TransientFilm(b, grid=grid), b, speed, dt, repeat)
        print(f"\n== {label}: {films[0].grid.nUnknowns} unknowns per film; one sparse LU: {lu * 1e3:.3f} ms ==")
        for amp in (0.05, 0.3):
            for linearised in (False, True):
                best, it, fac = math.inf, 0.0, 0
                for _ in range(repeat):
                    cpu, it, fac = RunSteps(films, b, speed, dt, nSteps, amp, linearised)
                    best = min(best, cpu)
                per = best / nSteps
                what = "step + linearised coupling" if linearised else "step"
                print(f"orbit {amp * 100:.0f} % C, {what:27s}: {per * 1e3:.3f} ms per coupled step "
                      f"({per * stepsPerSecond:.1f} s per simulated second; {per / lu:.3f} LU factorisations); "
                      f"Newton iterations per film step {it:.2f}, factorisations {fac} in {nSteps} steps")
    ExudynRotorRows(repeat)
    print("\ntarget: <= 1 ms per coupled step (two bearings) on 72 x 24")


def ExudynRotorRows(repeat):
    """CPU per rotor step of the Exudyn rigid rotor on two 72 x 24 films (module docstring)."""
    from exurotor.reynolds.static import DefaultGrid
    from exurotor.studies.gas_bearing_transient import LoadWhirlModel, SimulateWhirl
    m = LoadWhirlModel()
    speed = RpmToRadPerS(SPEED_RPM)
    h = 2.0 * math.pi / speed / STEPS_PER_REV
    grid = DefaultGrid(m.plain)
    lu = LuTime(TransientFilm(m.plain, grid=grid), m.plain, speed, h, repeat)

    def Cpu(steps, v0):
        c0 = time.process_time()
        run = SimulateWhirl(m, m.plain, speed, steps * h, grid, perturbation=v0, stepSize=h)
        return time.process_time() - c0, run
    print(f"\n== Exudyn rigid rotor (models/gas_bearing_transient.toml) on two 72 x 24 films, linearised coupling, "
          f"{SPEED_RPM:.0f} rpm; one sparse LU: {lu * 1e3:.3f} ms ==")
    for v0 in (2e-6, 2e-5):
        per, orbit = math.inf, 0.0
        for _ in range(repeat):
            short, _ = Cpu(64, v0)
            full, run = Cpu(704, v0)
            per = min(per, (full - short) / 640)
            orbit = float(np.max(np.hypot(run.x, run.y))) / m.plain.clearance
        print(f"perturbation {v0 * 1e3:.3f} mm/s (orbit grows to {orbit * 100:.1f} % C): {per * 1e3:.3f} ms per "
              f"rotor step ({per / h:.1f} s per simulated second; {per / lu:.3f} LU factorisations)")


if __name__ == "__main__":
    main()
