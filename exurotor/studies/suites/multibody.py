"""Multibody validation rows: pedestals, a moving bearing housing, the gas-bearing connector and the
MRF and cubic-support connectors, each against the matrix path or the in-object law.

Every Exudyn model here is built with the library's builders (stations, connectors, supports); the
references are the matrix path of the same model (state-space eigenvalues, the harmonic unbalance
solution) or the same law inside the rotor object, and a direct Reynolds solve for the gas film.
"""

import math
from pathlib import Path

import numpy as np

from ..base import ValidationCase

__all__ = ["TITLE", "ValidationCases"]

TITLE = "Multibody rotor: stations, pedestals, housings and machine components as connectors"

_MODELS = Path(__file__).resolve().parents[3] / "models"
_PEDESTALS = _MODELS / "rotor_on_pedestals.toml"
_DISC = 4
_SPEED = 2 * math.pi * 100.0


def _StateSpaceEigenvalues(model, W):
    import scipy.linalg as sl
    S = model.Matrices(W).Dense()
    n = model.ndof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C + W * S.G)]])
    lam = sl.eigvals(A)
    lam = lam[(lam.imag > 1e-9 * np.abs(lam)) & (np.abs(lam) > 1.0)]
    return lam[np.argsort(lam.imag)]


def _MaxRelativeError(a, b):
    a = a[np.abs(a) > 1.0]
    if a.shape != b.shape:
        return math.inf
    return float(np.max(np.abs(a - b) / np.abs(b)))


def PedestalCases():
    """Rotor on two pedestal housings (mass points on connectors): Exudyn eigenvalues vs matrix path."""
    from ...builders.eigen import ExudynEigenvalues, SetRotorSpeed
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.system import NewSystem
    from ...model.modelio import LoadRotorModel
    model = LoadRotorModel(_PEDESTALS)
    SC, mbs = NewSystem()
    items = CreateFlexibleRotor(mbs, model, speed=0.0)
    mbs.Assemble()
    err = 0.0
    for W in (0.0, _SPEED):
        SetRotorSpeed(mbs, items, W)
        err = max(err, _MaxRelativeError(ExudynEigenvalues(mbs), _StateSpaceEigenvalues(model, W)))
    return [ValidationCase("rotor on two pedestals: Exudyn eigenvalues vs matrix path (0 and 100 Hz, max rel. error)",
                           err, 0.0, 1e-8, "second method", "",
                           "pedestals as MassPoint2D on CartesianSpringDampers; 40 eigenvalues")]


def HousingCases(quick=False):
    """Bearings in moving rigid housing bodies on springs: unbalance steady state vs matrix path."""
    import scipy.sparse.linalg as spl
    from ...builders.connectors import CreateHousingBody, CreateStationConnector
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.simulate import HarmonicComponent, SimulateTime
    from ...builders.system import NewSystem
    from ...model.components import LinearBearing
    from ...model.modelio import LoadRotorModel
    from ...model.rotor import RotorModel
    model = LoadRotorModel(_PEDESTALS)
    W = _SPEED
    S = model.Matrices(W)
    X = spl.spsolve((S.K - W ** 2 * S.M + 1j * W * (S.C + W * S.G)).tocsc(), model.UnbalanceForce(W))
    bare = RotorModel(model.shaft, discs=model.discs, unbalances=model.unbalances)
    n = bare.ndof
    SC, mbs = NewSystem()
    items = CreateFlexibleRotor(mbs, bare, speed=W, sensorNodes=[_DISC], stations=[0, bare.nNodes - 1],
                                initialDisplacement=X[:n].real, initialVelocity=(1j * W * X[:n]).real)
    for b in model.bearings:
        sup = next(s for s in model.supports if s.name == b.support)
        d = model.SupportDofs(sup.name)
        housing = CreateHousingBody(mbs, sup, position=(0.0, 0.0, float(model.nodePositions[b.node])),
                                    initialDisplacement=X[d].real, initialVelocity=(1j * W * X[d]).real,
                                    name=f"housing:{sup.name}")
        ground = LinearBearing(b.node, **{k: b.Value(k, W) for k in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")})
        CreateStationConnector(mbs, items.Station(b.node), ground, support=housing.body, name=f"bearing{b.node}")
    mbs.Assemble()
    h, tol = (5e-5, 6e-4) if quick else (2.5e-5, 2e-4)
    endTime = 0.05
    SimulateTime(mbs, endTime, stepSize=h, solver="GeneralizedAlpha", progress=False)
    t, x, y = items.Displacement(_DISC)
    ix, iy = model.lateralDofs[_DISC]
    note = (f"rigid housing bodies (Rxyz, 6-DOF springs) at the bearings; generalized-alpha h = {h:g} s, "
            "error O((W h)^2)")
    return [
        ValidationCase("rotor in moving housings: disc |X| Exudyn steady state vs matrix path",
                       abs(HarmonicComponent(t, x, W, window=(endTime / 2, endTime))), abs(X[ix]), tol,
                       "second method", "m", note),
        ValidationCase("rotor in moving housings: disc |Y| Exudyn steady state vs matrix path",
                       abs(HarmonicComponent(t, y, W, window=(endTime / 2, endTime))), abs(X[iy]), tol,
                       "second method", "m", note),
    ]


def GasBearingCases():
    """Gas-bearing connector (fit states in its own node) vs matrix path, and the fit vs Reynolds."""
    from ...builders.eigen import ExudynEigenvalues
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.system import NewSystem
    from ...machines.gasbearingrig import CoarserGrid, RigFileGrid
    from ...reynolds.tables import CoefficientTable
    from ..gas_bearing_rig import LoadGasBearingRig
    # the fit is checked on one grid (the file's mapping at half its node counts, no Richardson pair), so
    # the direct solve below sees exactly the film the fit was made from, at a quarter of the file's cost
    rig = LoadGasBearingRig(model="frequency", grid=CoarserGrid(RigFileGrid()))
    SC, mbs = NewSystem()
    CreateFlexibleRotor(mbs, rig.rotor, speed=0.0, bearingForm="connector")
    mbs.Assemble()
    err = _MaxRelativeError(ExudynEigenvalues(mbs), _StateSpaceEigenvalues(rig.rotor, 0.0))
    # impedance between the fit's frequency samples vs a direct Reynolds solve there
    fit = rig.gasBearing.FitAt(0.0)
    w = rig.table.frequencies
    wOff = 0.5 * (w[1:] + w[:-1])
    direct = CoefficientTable.Compute(rig.bearing, wOff, speeds=[0.0], load=rig.staticLoad, grid=rig.grid)
    Zd = direct.impedance[0]
    Zf = fit.Evaluate(wOff)
    scale = np.max(np.abs(Zd), axis=(1, 2))
    offErr = float(np.max(np.abs(Zf - Zd).max(axis=(1, 2)) / scale))
    # the fit must be as good between its samples as at them (within 2x), and never worse than 1e-3
    offTol = max(1e-3, 2.0 * float(fit.fitError))
    return [
        ValidationCase("gas-bearing connector: Exudyn eigenvalues vs matrix path (rig, 0 rpm, max rel. error)",
                       err, 0.0, 1e-8, "second method", "",
                       "rational-fit states in the connector's own NodeGenericODE2, constant matrices in C++"),
        ValidationCase("gas-bearing fit: impedance between fit frequencies vs direct Reynolds solve (max rel. error)",
                       offErr, 0.0, offTol, "second method", "",
                       f"{len(wOff)} frequencies midway between the {len(w)} fit samples; the fit's own error "
                       f"at its samples is {fit.fitError:.1e}; error relative to max |Z| per frequency"),
    ]


def ConnectorLawCases():
    """MRF damper and cubic support as connectors on an FE station vs the same law in the rotor object."""
    from ...builders.controls import AddControlInput
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.simulate import SimulateTime
    from ...builders.system import NewSystem
    from ...laws.cubic import CubicSupport
    from ...laws.mrf import MRFDamper
    from ...model.components import Unbalance
    from ...model.modelio import LoadRotorModel
    from ...model.rotor import RotorModel
    fe17 = LoadRotorModel(_MODELS / "fe17_benchmark.toml")
    model = RotorModel(fe17.shaft, discs=fe17.discs, bearings=[fe17.bearings[0]], unbalances=[Unbalance(6, 2e-2)])
    laws = {"MRF damper": (MRFDamper(maxCurrent=2.0, coefficientSlope=800.0, zeroCurrentCoefficient=50.0),
                           lambda mbs, t: 1.0 + 0.5 * math.sin(400.0 * t)),
            "cubic support": (CubicSupport(1e6, 1.5e6, cubicStiffness=5e11, damping=300.0, cubicDamping=1e3,
                                           form="radial"), None)}

    def Run(law, control, form, symbolic):
        SC, mbs = NewSystem()
        items = CreateFlexibleRotor(mbs, model, speed=_SPEED, stationLaws=[(17, law)], sensorNodes=[17],
                                    stationLawForm=form, symbolic=symbolic)
        if control is not None:
            AddControlInput(mbs, "u", control)
        mbs.Assemble()
        SimulateTime(mbs, 0.004, stepSize=4e-6, solver="RK44", progress=False)
        return items.Displacement(17)

    cases = []
    for label, (law, control) in laws.items():
        _, xr, yr = Run(law, control, "object", False)
        scale = max(np.max(np.abs(xr)), np.max(np.abs(yr)))
        for symbolic in (False, True):
            _, x, y = Run(law, control, "connector", symbolic)
            e = max(np.max(np.abs(x - xr)), np.max(np.abs(y - yr))) / scale
            cases.append(ValidationCase(
                f"{label} connector ({'symbolic' if symbolic else 'Python'}) on FE station vs in-object law "
                "(max deviation / amplitude)", float(e), 0.0, 1e-10, "second method", "",
                "RK44, h = 4e-6 s, 1000 steps, unbalance 2e-2 kg m at 100 Hz; same law, same integrator"))
    return cases


def ValidationCases(quick=False):
    """All rows of this suite (``quick``: the housing run with a coarser step)."""
    return PedestalCases() + HousingCases(quick) + GasBearingCases() + ConnectorLawCases()
