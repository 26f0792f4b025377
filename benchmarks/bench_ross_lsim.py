"""ROSS's linear time response (``Rotor.time_response``: scipy ``lsim``) against the reduced Exudyn rotor.

1 s at 100 Hz unbalance on the 17-element rig (models/fe17_benchmark.toml), both started on their
own model's harmonic solution (steady state from t = 0); the disc amplitude error is the
harmonic component of the last 0.1 s against that harmonic solution. ROSS (a second method, never
a dependency) is built with the same shaft, disc, bearings and unbalance (its own FE element,
6 coordinates per node) and runs in its own interpreter (ROSS_PYTHON, default /tmp/ross/bin/python,
e.g. ``python3.13 -m venv /tmp/ross && /tmp/ross/bin/pip install ross-rotordynamics``); the script
skips with a message when it is not there. ROSS's sample step is the largest of SAMPLES meeting
the amplitude error 2e-4 (lsim interpolates the force linearly between samples, an amplitude error
of about (Omega dt)^2 / 12). Times: the time-response call alone (ROSS) and ``SimulateTime``
alone (Exudyn: the reduced rotor with GA, and with reducedSlopes='discs' and RK44; the full
model), CPU (``time.process_time``, one BLAS thread on both sides) and wall; set-up times apart.
Ratios in the same run are the robust figures on a shared machine.

Run: .venv/bin/python benchmarks/bench_ross_lsim.py
"""

import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")   # one BLAS thread, as for the ROSS process

SPEED = 2 * math.pi * 100.0
DISC = 6
UNBALANCE = 2e-4          # kg m, at the disc (models/fe17_benchmark.toml)
SIMULATED = 1.0
TOLERANCE = 2e-4
SAMPLES = (1e-4, 7.5e-5, 6.25e-5, 5e-5, 4e-5, 2.5e-5)


def RossRun(outFile, dt):
    """In the ROSS interpreter: build the rotor, run the time response, save t, x, y and the timings."""
    import numpy as np
    import ross as rs
    c0, w0 = time.process_time(), time.perf_counter()
    steel = rs.Material(name="steel_fe17", rho=7810.0, E=211e9, G_s=81.2e9)
    shaft = [rs.ShaftElement(L=1.0 / 17, idl=0.0, odl=0.04, material=steel, shear_effects=True,
                             rotary_inertia=True, gyroscopic=True) for _ in range(17)]
    disc = [rs.DiskElement(n=DISC, m=8.0, Id=0.045, Ip=0.08)]
    bearings = [rs.BearingElement(n=0, kxx=2e7, kyy=3e7, cxx=200.0, cyy=200.0),
                rs.BearingElement(n=17, kxx=1e6, kyy=1.5e6, kxy=1e5, kyx=-1e5, cxx=600.0, cyy=600.0)]
    rotor = rs.Rotor(shaft, disc, bearings)
    n, nd = rotor.ndof, rotor.number_dof
    ix, iy = nd * DISC, nd * DISC + 1
    # harmonic solution of ROSS's own matrices: M q'' + (C + Omega G) q' + K q = F
    M, K, C, G = rotor.M(SPEED), rotor.K(SPEED), rotor.C(SPEED), rotor.G()
    F = np.zeros(n, dtype=complex)
    F[ix], F[iy] = UNBALANCE * SPEED ** 2, -1j * UNBALANCE * SPEED ** 2
    X = np.linalg.solve(K - SPEED ** 2 * M + 1j * SPEED * (C + SPEED * G), F)
    t = np.linspace(0.0, SIMULATED, int(round(SIMULATED / dt)) + 1)
    Ft = np.zeros((t.size, n))
    Ft[:, ix] = UNBALANCE * SPEED ** 2 * np.cos(SPEED * t)
    Ft[:, iy] = UNBALANCE * SPEED ** 2 * np.sin(SPEED * t)
    ic = np.r_[X.real, (1j * SPEED * X).real]
    setupCpu, setupWall = time.process_time() - c0, time.perf_counter() - w0
    c, w = time.process_time(), time.perf_counter()
    _, y, _ = rotor.time_response(SPEED, Ft, t, ic=ic)
    cpu, wall = time.process_time() - c, time.perf_counter() - w
    np.savez(outFile, t=t, x=y[:, ix], y=y[:, iy], X=np.array([X[ix], X[iy]]))
    print(json.dumps({"cpu": cpu, "wall": wall, "setupCpu": setupCpu, "setupWall": setupWall, "ndof": n,
                      "version": rs.__version__}))


def _Ross(python, dt, folder):
    """(timings dict, amplitude error) of one ROSS run in its interpreter."""
    import numpy as np
    from exurotor.builders.simulate import HarmonicComponent
    out = Path(folder) / f"ross_{dt:g}.npz"
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    proc = subprocess.run([python, __file__, "--ross", str(out), repr(dt)], capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"ROSS run failed: {proc.stderr.strip().splitlines()[-1:]}")
    info = json.loads(proc.stdout.strip().splitlines()[-1])
    d = np.load(out)
    win = (d["t"][-1] - 0.1, d["t"][-1])
    err = max(abs(abs(HarmonicComponent(d["t"], s, SPEED, window=win)) / abs(X) - 1)
              for s, X in ((d["x"], d["X"][0]), (d["y"], d["X"][1])))
    return info, err


def _Exudyn(N, h, useSparse, solver="GeneralizedAlpha", slopes="all"):
    """(CPU s, wall s, amplitude error) of 1 s of the Exudyn rotor (N: reduced modes, None: full)."""
    import exudyn as exu
    import scipy.sparse.linalg as spl
    from exurotor.builders.flexible import CreateFlexibleRotor
    from exurotor.builders.simulate import HarmonicComponent, SimulateTime
    from exurotor.model.modelio import LoadRotorModel
    model = LoadRotorModel(Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml")

    def Harmonic(m):
        S = m.Matrices(SPEED)
        return spl.spsolve((S.K - SPEED ** 2 * S.M + 1j * SPEED * (S.C + SPEED * S.G)).tocsc(),
                           m.UnbalanceForce(SPEED))
    Xf = Harmonic(model)
    X0 = Xf
    if N is not None:
        probe = CreateFlexibleRotor(exu.SystemContainer().AddSystem(), model, speed=SPEED, reducedModes=N,
                                    reducedSlopes=slopes)
        X0 = probe.rotorModel.Expand(Harmonic(probe.rotorModel))
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=SPEED, sensorNodes=[DISC], useSparse=useSparse, reducedModes=N,
                                reducedSlopes=slopes, initialDisplacement=X0.real,
                                initialVelocity=(1j * SPEED * X0).real)
    mbs.Assemble()
    c, w = time.process_time(), time.perf_counter()
    SimulateTime(mbs, SIMULATED, stepSize=h, solver=solver,
                 linearSolver="EigenSparse" if useSparse else "EXUdense", progress=False)
    cpu, wall = time.process_time() - c, time.perf_counter() - w
    t, x, y = items.Displacement(DISC)
    win = (SIMULATED - 0.1, SIMULATED)
    err = max(abs(abs(HarmonicComponent(t, s, SPEED, window=win)) / abs(Xf[4 * DISC + k]) - 1)
              for k, s in enumerate((x, y)))
    return cpu, wall, err


def main():
    python = os.environ.get("ROSS_PYTHON", "/tmp/ross/bin/python")
    found = Path(python).exists() and subprocess.run([python, "-c", "import ross"], capture_output=True).returncode == 0
    if not found:
        print(f"ROSS not found (ROSS_PYTHON = {python}): skipped")
        return
    os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
    os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")
    with tempfile.TemporaryDirectory() as folder:
        chosen = None
        print(f"1 s at 100 Hz unbalance, fe17 rig, amplitude error <= {TOLERANCE:g}")
        print(f"{'variant':52s} {'CPU s':>7s} {'wall s':>7s} {'amp. err':>9s}")
        for dt in SAMPLES:
            info, err = _Ross(python, dt, folder)
            label = f"ROSS {info['version']} time_response (lsim), dt = {dt * 1e6:g} us"
            print(f"{label:52s} {info['cpu']:7.3f} "
                  f"{info['wall']:7.3f} {err:9.2e}   ({info['ndof']} coordinates; set-up {info['setupCpu']:.3f} s CPU)",
                  flush=True)
            if err <= TOLERANCE:
                chosen = (dt, info, err)
                break
        runs = [("Exudyn reduced N = 8, GA h = 40 us, dense", (8, 4e-5, False)),
                ("Exudyn reduced N = 8 discs, RK44 h = 160 us, dense", (8, 1.6e-4, False, "RK44", "discs")),
                ("Exudyn full, GA h = 40 us, sparse", (None, 4e-5, True)),
                ("Exudyn full, GA h = 25 us, sparse", (None, 2.5e-5, True))]
        ex = {}
        for label, args in runs:
            ex[label] = _Exudyn(*args)
            cpu, wall, err = ex[label]
            print(f"{label:52s} {cpu:7.3f} {wall:7.3f} {err:9.2e}", flush=True)
    if chosen is None:
        print("ROSS met the tolerance at none of the sample steps")
        return
    dt, info, err = chosen
    print(f"ROSS lsim at dt = {dt * 1e6:g} us against each Exudyn run (CPU ratio ROSS / Exudyn, wall ratio):")
    for label, _ in runs:
        cpu, wall, _ = ex[label]
        print(f"  {label:52s} CPU {info['cpu'] / cpu:5.2f}x, wall {info['wall'] / wall:5.2f}x")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--ross":
        RossRun(sys.argv[2], float(sys.argv[3]))
    else:
        main()
