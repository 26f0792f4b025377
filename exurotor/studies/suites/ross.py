"""Validation of the analyses ROSS users bring along: tapered elements, static sag, the undamped
critical speed map, the API 684 amplification factor, API 617 level I, and a ROSS-saved rotor
against ROSS's own modes.

Each case compares a computed number with a closed form or with ROSS 3.1.0 (numbers stored from
a ROSS run, see tests/model/data/make_ross_fixtures.py and docs/ross.md).
"""

import json
import math
import warnings
from pathlib import Path

import numpy as np

from ..base import ValidationCase

__all__ = ["TITLE", "ValidationCases", "TaperedCantileverTipDeflection", "BeamOnSpringsSag",
           "JeffcottRotor", "SingleDofAmplificationFactor", "LevelOneJeffcott"]

TITLE = "ROSS users: tapered shaft, static sag, UCS map, API 684 AF, API 617 level I, ROSS rotor file"

_DATA = Path(__file__).resolve().parents[3] / "tests" / "model" / "data"
_G = 9.80665


def TaperedCantileverTipDeflection(nElements, tapered=True, d0=0.08, d1=0.04, length=1.0, load=1000.0):
    """Tip deflection (m) of a solid conical cantilever (Euler-Bernoulli) under a tip load, and the
    closed form ``(64 P / (pi E)) int_0^L (L - z)^2 / d(z)^4 dz`` with d linear from d0 to d1.

    Args:
        nElements: elements of the FE model.
        tapered: tapered elements (exact geometry) or uniform ones at the mid-element diameter.

    Returns:
        (computed, closed form) in m.
    """
    from ...model.material import STEEL
    from ...model.rotor import RotorModel
    from ...model.shaft import ShaftElement
    L, E = length, STEEL.youngsModulus
    d = np.linspace(d0, d1, nElements + 1)
    h = L / nElements
    if tapered:
        shaft = [ShaftElement(h, d[i], STEEL, outerDiameterRight=d[i + 1], shearDeformation=False)
                 for i in range(nElements)]
    else:
        shaft = [ShaftElement(h, 0.5 * (d[i] + d[i + 1]), STEEL, shearDeformation=False)
                 for i in range(nElements)]
    K = RotorModel(shaft).ConstantMatrices().K.toarray()
    free = np.arange(4, K.shape[0])                 # node 0 clamped
    f = np.zeros(K.shape[0])
    f[4 * nElements] = load
    q = np.linalg.solve(K[np.ix_(free, free)], f[free])
    # closed form: substitute u = d(z); int (d1 - u)^2 / u^4 du = -d1^2/(3u^3) + d1/u^2 - 1/u
    F = lambda u: -d1 ** 2 / (3.0 * u ** 3) + d1 / u ** 2 - 1.0 / u
    integral = L ** 3 / (d1 - d0) ** 3 * (F(d1) - F(d0))
    return float(q[4 * nElements - 4]), float(64.0 * load / (math.pi * E) * integral)


def TaperedFirstFrequency(nElements, tapered=True, d0=0.08, d1=0.04, length=1.0, shearDeformation=True):
    """First natural frequency (rad/s) of the conical cantilever (with rotary inertia)."""
    from scipy.linalg import eigh
    from ...model.material import STEEL
    from ...model.rotor import RotorModel
    from ...model.shaft import ShaftElement
    d = np.linspace(d0, d1, nElements + 1)
    h = length / nElements
    f = {"shearDeformation": shearDeformation}
    shaft = [ShaftElement(h, d[i], STEEL, outerDiameterRight=d[i + 1], **f) if tapered
             else ShaftElement(h, 0.5 * (d[i] + d[i + 1]), STEEL, **f) for i in range(nElements)]
    c = RotorModel(shaft).ConstantMatrices()
    idx = np.array([4 * n + k for n in range(1, nElements + 1) for k in (0, 3)])   # x-z plane
    K = c.K.toarray()[np.ix_(idx, idx)]
    M = c.M.toarray()[np.ix_(idx, idx)]
    return float(np.sqrt(eigh(K, M, eigvals_only=True, subset_by_index=[0, 0])[0]))


def BeamOnSpringsSag(nElements=10, length=1.0, diameter=0.05, stiffness=1e7):
    """Static sag at mid-span of a uniform Timoshenko shaft on two end springs under gravity.

    Closed form: W/(2k) + 5 w L^4/(384 E I) + w L^2/(8 kappa G A), w = rho A g, W = w L.

    Returns:
        (StaticResult, closed-form sag (m), closed-form mid-span moment w L^2/8 (N m), W/2 (N)).
    """
    from ...analysis.static import StaticAnalysis
    from ...model.components import LinearBearing
    from ...model.material import STEEL
    from ...model.rotor import RotorModel
    from ...model.shaft import ShaftElement
    e = ShaftElement(length / nElements, diameter, STEEL)
    rotor = RotorModel([e] * nElements, bearings=[LinearBearing(0, kxx=stiffness, kyy=stiffness),
                                                  LinearBearing(nElements, kxx=stiffness, kyy=stiffness)])
    res = StaticAnalysis(rotor)
    w = STEEL.density * e.area * _G
    EI = STEEL.youngsModulus * e.areaMoment
    kGA = e.shearCoefficient * STEEL.shearModulus * e.area
    sag = w * length / (2.0 * stiffness) + 5.0 * w * length ** 4 / (384.0 * EI) + w * length ** 2 / (8.0 * kGA)
    return res, sag, w * length ** 2 / 8.0, w * length / 2.0


def JeffcottRotor(nElements=8, length=1.0, diameter=0.03, mass=10.0):
    """FE Jeffcott rotor: a near-massless Euler-Bernoulli shaft (density 1 kg/m^3) with a central
    disc, and its closed-form UCS curve ``w(k) = 1 / sqrt(m/(2k) + m/ks)``, ks = 48 E I / L^3.

    Returns:
        (rotor, callable k -> w (rad/s), ks (N/m)).
    """
    from ...model.components import Disc, LinearBearing
    from ...model.material import Material
    from ...model.rotor import RotorModel
    from ...model.shaft import ShaftElement
    light = Material("light", 1.0, 211e9, 81.2e9)
    shaft = [ShaftElement(length / nElements, diameter, light, shearDeformation=False)] * nElements
    rotor = RotorModel(shaft, discs=[Disc(nElements // 2, mass, 0.1, 0.05)],
                       bearings=[LinearBearing(0, kxx=1e6, kyy=1e6), LinearBearing(nElements, kxx=1e6, kyy=1e6)])
    ks = 48.0 * light.youngsModulus * math.pi * diameter ** 4 / 64.0 / length ** 3
    return rotor, (lambda k: 1.0 / np.sqrt(mass / (2.0 * np.asarray(k)) + mass / ks)), ks


def SingleDofAmplificationFactor(mass=10.0, stiffness=1e6, damping=200.0, nSpeeds=3001):
    """Half-power AF of a rigid rotor's bounce mode (a single-DOF unbalance response) and its
    closed form: peak r_p = 1/sqrt(1 - 2 zeta^2); half-power r^2 roots of
    (c-1) u^2 - c (2 - 4 zeta^2) u + c = 0, c = A_p^2/2, A_p = 1/(2 zeta sqrt(1 - zeta^2)).

    Returns:
        (Api684Result, closed-form AF, closed-form critical speed (rad/s), zeta).
    """
    from ...analysis.api684 import Api684Evaluation
    from ...analysis.response import UnbalanceResponse
    from ...model.components import LinearBearing
    from ...model.rigidrotor import RigidRotorModel
    b = [LinearBearing(axialPosition=z, kxx=stiffness, kyy=stiffness, cxx=damping, cyy=damping)
         for z in (-0.2, 0.2)]
    rotor = RigidRotorModel(mass=mass, polarInertia=0.05, diametralInertia=0.5, bearings=b,
                            unbalanceMagnitude=1e-4)
    wn = math.sqrt(2.0 * stiffness / mass)
    zeta = 2.0 * damping / (2.0 * math.sqrt(2.0 * stiffness * mass))
    res = UnbalanceResponse(rotor, np.linspace(0.5 * wn, 1.5 * wn, nSpeeds), nodes=[0])
    api = Api684Evaluation(res, 0, 0.0, 0.2 * wn)
    Ap2 = 1.0 / (4.0 * zeta ** 2 * (1.0 - zeta ** 2))
    c = Ap2 / 2.0
    B = c * (2.0 - 4.0 * zeta ** 2)
    D = math.sqrt(B * B - 4.0 * (c - 1.0) * c)
    u1, u2 = (B - D) / (2.0 * (c - 1.0)), (B + D) / (2.0 * (c - 1.0))
    rp = 1.0 / math.sqrt(1.0 - 2.0 * zeta ** 2)
    return api, rp / (math.sqrt(u2) - math.sqrt(u1)), rp * wn, zeta


def LevelOneJeffcott(mass=10.0, stiffness=1e6, damping=200.0):
    """Level I on a rigid rotor's bounce mode: Q0 closed form = c_total sqrt(k_total / m).

    With F = iQ z on z = x + iy, m z'' + c z' + k z - iQ z = 0 loses damping at s = i w with
    w^2 = k/m and Q0 = c w (c, k the totals of both bearings).

    Returns:
        (LevelOneResult, closed-form Q0 (N/m)).
    """
    from ...analysis.stability import LevelOneStability
    from ...model.components import LinearBearing
    from ...model.rigidrotor import RigidRotorModel
    b = [LinearBearing(axialPosition=z, kxx=stiffness, kyy=stiffness, cxx=damping, cyy=damping)
         for z in (-0.2, 0.2)]
    # a small diametral inertia keeps the tilt modes (~900 rad/s) above the bounce mode (447 rad/s)
    rotor = RigidRotorModel(mass=mass, polarInertia=0.05, diametralInertia=0.1, bearings=b)
    res = LevelOneStability(rotor, 0.0, [0], qA=0.2 * 2.0 * damping * math.sqrt(2.0 * stiffness / mass))
    return res, 2.0 * damping * math.sqrt(2.0 * stiffness / mass)


def _RossCases():
    from ...analysis.modalanalysis import ModalAnalysis
    from ...model.rossio import LoadRossRotor, RossImportWarning
    ref = json.loads((_DATA / "ross_compressor_modes.json").read_text())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RossImportWarning)
        rotor = LoadRossRotor(_DATA / ref["file"])
    cases = []
    for entry in ref["modes"]:
        res = ModalAnalysis(rotor, entry["speed_rad_s"])
        worstF, worstD = 0.0, 0.0
        for wd, ld in zip(entry["dampedFrequencies_rad_s"], entry["logDecrements"]):
            j = int(np.argmin(np.abs(res.dampedFrequencies - wd)))
            worstF = max(worstF, abs(res.dampedFrequencies[j] - wd) / wd)
            if abs(ld) < 2.0:
                worstD = max(worstD, abs(res.logDecrements[j] - ld))
        s = entry["speed_rad_s"]
        note = (f"ROSS {ref['ross_version']} {ref['method']}; compressor-like rotor, 20 spans (4 layered, "
                f"2 tapered), seals and bearings with speed tables, a pedestal")
        cases.append(ValidationCase(f"ROSS rotor file: 10 damped frequencies at {s:.0f} rad/s (max rel. error)",
                                    worstF, 0.0, 1e-7, "second method (ROSS)", "-", note))
        cases.append(ValidationCase(f"ROSS rotor file: log dec of lightly damped modes at {s:.0f} rad/s "
                                    f"(max abs. error)", worstD, 0.0, 1e-6, "second method (ROSS)", "-", note))
    return cases


def ValidationCases(quick=False):
    """The V&V rows of this suite."""
    cases = []
    tip, tipRef = TaperedCantileverTipDeflection(20)
    cases.append(ValidationCase("tapered cantilever tip deflection, 20 tapered elements (EB)", tip, tipRef,
                                1e-4, "closed form", "m",
                                "solid cone d 80 -> 40 mm, L = 1 m, tip load 1 kN; int (L-z)^2/EI(z) dz"))
    # the stepped uniform mesh converges as h^2: Richardson extrapolation of two meshes
    nU = (100, 200) if quick else (200, 400)

    def Richardson(f, n, **kw):
        a, b = f(n[0], **kw), f(n[1], **kw)
        return b + (b - a) / 3.0

    fEB = TaperedFirstFrequency(20, shearDeformation=False)
    fU = Richardson(lambda n, **kw: TaperedFirstFrequency(n, tapered=False, **kw), nU, shearDeformation=False)
    cases.append(ValidationCase("tapered cantilever 1st frequency (EB): 20 tapered elements vs uniform mesh",
                                fEB, fU, 1e-5, "second method (fine uniform mesh)", "rad/s",
                                f"uniform meshes {nU[0]}, {nU[1]} Richardson-extrapolated (h^2); the tapered "
                                f"element converges as h^4"))
    fT = Richardson(lambda n, **kw: TaperedFirstFrequency(n), (40, 80))
    fUT = Richardson(lambda n, **kw: TaperedFirstFrequency(n, tapered=False), nU)
    cases.append(ValidationCase("tapered cantilever 1st frequency (Timoshenko): tapered vs uniform mesh",
                                fT, fUT, 2e-5, "second method (fine uniform mesh)", "rad/s",
                                f"both Richardson-extrapolated (tapered 40, 80; uniform {nU[0]}, {nU[1]}): "
                                f"with shear both converge as h^2"))
    res, sag, mom, half = BeamOnSpringsSag()
    cases.append(ValidationCase("static sag, uniform Timoshenko shaft on springs (mid-span)",
                                -res.nodeDisplacements[5, 1], sag, 1e-9, "closed form", "m",
                                "W/2k + 5wL^4/384EI + wL^2/8kGA; nodal values of the Nelson element are exact"))
    cases.append(ValidationCase("static bending moment at mid-span, shaft on springs", res.maxMoment[0], mom,
                                1e-9, "closed form", "N m", "w L^2 / 8 by equilibrium"))
    cases.append(ValidationCase("static bearing reaction, shaft on springs", res.reactions[0]["force_N"][1],
                                half, 1e-12, "closed form", "N", "W/2"))
    from ...analysis.ucs import UndampedCriticalSpeedMap
    rotor, curve, ks = JeffcottRotor()
    k = np.array([10.0, 1e5, 2.0 * ks, 1e11])
    ucs = UndampedCriticalSpeedMap(rotor, k, nModes=1)
    note = "FE Jeffcott rotor, shaft density 1 kg/m^3 (its mass 7e-4 kg against the 10 kg disc)"
    cases.append(ValidationCase("UCS Jeffcott, soft-bearing asymptote sqrt(2k/m) at k = 10 N/m",
                                ucs.frequencies[0, 0], math.sqrt(2.0 * 10.0 / 10.0), 1e-4, "closed form",
                                "rad/s", note + "; the asymptote is 2.5e-5 below the full curve there"))
    cases.append(ValidationCase("UCS Jeffcott, stiff-bearing asymptote sqrt(48EI/L^3 m) at k = 1e11 N/m",
                                ucs.frequencies[-1, 0], math.sqrt(ks / 10.0), 1e-4, "closed form", "rad/s", note))
    cases.append(ValidationCase("UCS Jeffcott, series springs 1/sqrt(m/2k + m/ks) at k = 2 ks",
                                ucs.frequencies[2, 0], float(curve(k[2])), 1e-4, "closed form", "rad/s", note))
    api, af, nc, zeta = SingleDofAmplificationFactor()
    p = api.peaks[0]
    cases.append(ValidationCase(f"API 684 half-power AF, single-DOF unbalance response (zeta = {zeta:.4f})",
                                p["amplificationFactor"], af, 1e-4, "closed form", "-",
                                "3001 speeds over 0.5..1.5 wn; linear interpolation of the half-power points"))
    cases.append(ValidationCase("API 684 critical speed (peak), single-DOF unbalance response",
                                p["criticalSpeed"], nc, 1e-5, "closed form", "rad/s", "wn / sqrt(1 - 2 zeta^2)"))
    l1, q0 = LevelOneJeffcott()
    cases.append(ValidationCase("API 617 level I: Q0 of a rigid rotor's bounce mode", l1.q0, q0, 1e-6,
                                "closed form", "N/m", "Q0 = c sqrt(k/m) (m z'' + c z' + k z - iQz = 0)"))
    cases += _RossCases()
    return cases
