"""Reduced-order (Craig–Bampton) FE rotor in Exudyn against the full FE model.

``CreateFlexibleRotor(reducedModes=N)`` on the 17-element benchmark rig (models/fe17_benchmark.toml,
stations at the bearings, nodes 0 and 17, and the disc, node 6): eigenvalues, the steady unbalance
orbit, a cubic support and a DC-motor run-up with the Sommerfeld coupling, each against the full
FE model (its matrix path, or the same Exudyn run with the full model).
"""

import math

import numpy as np

from ..base import ValidationCase

__all__ = ["TITLE", "ValidationCases"]

TITLE = "Reduced-order (Craig–Bampton) FE rotor in Exudyn vs the full FE model"

_SPEED = 2 * math.pi * 100.0   # rad/s
_DISC = 6


def _Rig():
    from ...model.modelio import LoadRotorModel
    from ...modelfiles import ModelFile
    return LoadRotorModel(ModelFile("fe17_benchmark.toml"))


def _Forward(model, W, count):
    """Lowest ``count`` eigenvalues with positive imaginary part of the matrix path (dense)."""
    from ...analysis.statespace import DampedEigenvalues
    S = model.Matrices(W).Dense()
    lam = DampedEigenvalues(S.M, S.K, S.C + W * S.G, vectors=False)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(lam.imag)][:count]


def _Harmonic(model, W):
    """Steady unbalance response at the spin speed W (matrix path)."""
    from ...analysis.response import HarmonicResponse
    return HarmonicResponse(model, W, model.UnbalanceForce(W), W)


def EigenvalueCases():
    """Exudyn eigenvalues of the reduced rotor vs the full matrix path; error estimate vs true error."""
    import scipy.linalg as sl
    from ...builders.eigen import ExudynEigenvalues
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.system import NewSystem
    rig = _Rig()
    SC, mbs = NewSystem()
    items = CreateFlexibleRotor(mbs, rig, speed=_SPEED, reducedModes=32)
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    lam = lam[np.argsort(lam.imag)][:4]
    full = _Forward(rig, _SPEED, 4)
    err = float(np.max(np.abs(lam - full) / np.abs(full)))
    S = rig.Matrices(0.0)
    K = S.K.toarray()
    lamFull = sl.eigh(0.5 * (K + K.T), S.M.toarray(), eigvals_only=True)[0]
    from ...model.reduction import ReducedRotorModel
    red = ReducedRotorModel(rig, [0, 6, 17], 16)
    est = red.ErrorEstimate(1)
    true = abs((2 * math.pi * est.frequencies[0]) ** 2 - lamFull) / lamFull
    return [
        ValidationCase("reduced rotor N = 32: Exudyn eigenvalues vs full FE matrix path (lowest 4 modes, 100 Hz spin)",
                       err, 0.0, 1e-6, "second method", "-",
                       f"44 of 72 coordinates; retained fixed-interface modes up to {items.rotorModel.cutoffFrequency:.0f} Hz"),
        ValidationCase("reduced rotor N = 16: error estimate of the first undamped mode vs its true error",
                       float(est.relativeEstimate[0]), float(true), 0.05, "second method", "-",
                       "quadratic residual estimate (Kato-Temple type) vs the full model's eigenvalue"),
    ]


def OrbitCases(quick):
    """Steady unbalance orbit of the reduced rotor (RK44) vs the full model's harmonic solution."""
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.simulate import HarmonicComponent, SimulateTime
    from ...builders.system import NewSystem
    rig = _Rig()
    end = 0.02 if quick else 0.05
    Xf = _Harmonic(rig, _SPEED)

    def Amplitude(slopes, h):
        SC, probeMbs = NewSystem()
        probe = CreateFlexibleRotor(probeMbs, rig, speed=_SPEED, reducedModes=8, reducedSlopes=slopes).rotorModel
        X0 = probe.Expand(_Harmonic(probe, _SPEED))
        SC, mbs = NewSystem()
        items = CreateFlexibleRotor(mbs, rig, speed=_SPEED, reducedModes=8, reducedSlopes=slopes, sensorNodes=[_DISC],
                                    useSparse=False, initialDisplacement=X0.real,
                                    initialVelocity=(1j * _SPEED * X0).real)
        mbs.Assemble()
        SimulateTime(mbs, end, stepSize=h, solver="RK44", progress=False)
        t, x, y = items.Displacement(_DISC)
        return abs(HarmonicComponent(t, x, _SPEED, window=(end / 2, end)))
    return [ValidationCase("reduced rotor N = 8, RK44 h = 40 us: disc x amplitude at 100 Hz vs full harmonic solution",
                           Amplitude("all", 4e-5), abs(Xf[4 * _DISC]), 1e-4, "second method", "m",
                           "reduction error (measured 2.6e-5) plus RK44 error (1e-8); the full model needs h < 7.6 us with RK44"),
            ValidationCase("reduced rotor N = 8, slopes at the disc only, RK44 h = 160 us: disc x amplitude at 100 Hz vs "
                           "full harmonic solution", Amplitude("discs", 1.6e-4), abs(Xf[4 * _DISC]), 1e-4,
                           "second method", "m", "reducedSlopes='discs': highest frequency 2.4 kHz (8.2 kHz with all "
                           "slopes); reduction error 3.5e-5 (matrix path) plus RK44 error (~1e-6)")]


def CubicSupportCases(quick):
    """A cubic support (connector on station 17): reduced vs full Exudyn time history."""
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.simulate import SimulateTime
    from ...builders.system import NewSystem
    from ...laws.cubic import CubicSupport
    from ...model.components import Unbalance
    from ...model.rotor import RotorModel
    rig = _Rig()
    model = RotorModel(rig.shaft, discs=rig.discs, bearings=[rig.bearings[0]], unbalances=[Unbalance(_DISC, 2e-2)])
    law = CubicSupport(1e6, 1.5e6, cubicStiffness=5e11, damping=300.0, cubicDamping=1e3, form="radial")
    end = 0.03 if quick else 0.1
    out = {}
    for N in (None, 16):
        SC, mbs = NewSystem()
        items = CreateFlexibleRotor(mbs, model, speed=_SPEED, stationLaws=[(17, law)], sensorNodes=[17],
                                    reducedModes=N)
        mbs.Assemble()
        SimulateTime(mbs, end, stepSize=5e-5, solver="GeneralizedAlpha", progress=False)
        out[N] = items.Displacement(17)
    (_, x, y), (_, xr, yr) = out[16], out[None]
    dev = float(np.max(np.hypot(x - xr, y - yr)) / np.max(np.hypot(xr, yr)))
    return [ValidationCase(f"cubic support at node 17: reduced (N = 16) vs full Exudyn history, {end:g} s at 100 Hz",
                           dev, 0.0, 5e-4, "second method", "-",
                           "max orbit deviation / max orbit radius (~1.8 mm); same GA steps (h = 50 us)")]


def RunUpCases(quick):
    """A DC-motor free run-up with the Sommerfeld coupling: reduced vs full Exudyn run."""
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.simulate import SimulateTime
    from ...builders.system import NewSystem
    from ...laws.dcmotor import DCMotor
    from ...model.components import Unbalance
    from ...model.rotor import RotorModel
    rig = _Rig()
    model = RotorModel(rig.shaft, discs=rig.discs, bearings=rig.bearings, unbalances=[Unbalance(_DISC, 2e-3)])
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=1.0, voltage=300.0)
    end = 0.1 if quick else 0.3
    out = {}
    for N in (None, 16):
        SC, mbs = NewSystem()
        items = CreateFlexibleRotor(mbs, model, speed=50.0, driveTorque=motor, sensorNodes=[_DISC], reducedModes=N)
        mbs.Assemble()
        SimulateTime(mbs, end, stepSize=5e-5, solver="GeneralizedAlpha", progress=False)
        out[N] = (items.Spin()[2], items.Displacement(_DISC))
    (w, (_, x, y)), (wr, (_, xr, yr)) = out[16], out[None]
    dev = float(np.max(np.hypot(x - xr, y - yr)) / np.max(np.hypot(xr, yr)))
    return [
        ValidationCase(f"DC-motor run-up (Sommerfeld coupling): spin speed at {end:g} s, reduced (N = 16) vs full",
                       float(w[-1]), float(wr[-1]), 1e-7, "second method", "rad/s",
                       "same GA steps (h = 50 us); measured 8e-10"),
        ValidationCase("DC-motor run-up: disc orbit deviation, reduced (N = 16) vs full",
                       dev, 0.0, 1e-4, "second method", "-", "max orbit deviation / max orbit radius; measured 5e-6"),
    ]


def ValidationCases(quick=False):
    """The rows of this suite."""
    return EigenvalueCases() + OrbitCases(quick) + CubicSupportCases(quick) + RunUpCases(quick)
