"""Tapered and layered shaft elements: quadrature against the closed forms, a conical cantilever
against its closed-form tip deflection, layers as sums, and the [[shaft]] span key of model files."""

import numpy as np
import pytest

from exurotor.errors import InputError, ModelFileError
from exurotor.model.material import STEEL, Material
from exurotor.model.modelio import RotorModelFromDict, RotorModelToDict
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import LayeredShaftElement, PlaneMatrices, PlaneMatricesByQuadrature, ShaftElement
from exurotor.studies.suites.ross import TaperedCantileverTipDeflection, TaperedFirstFrequency


def test_quadrature_reproduces_the_uniform_closed_forms():
    # 6-point Gauss integrates the degree <= 8 integrands exactly: rounding-level agreement
    e = ShaftElement(0.2, 0.05, STEEL, innerDiameter=0.01)
    A, I = e.area, e.areaMoment
    c = lambda v: (lambda x: np.full_like(x, v))
    q = PlaneMatricesByQuadrature(0.2, c(STEEL.density * A), c(STEEL.density * I), c(STEEL.youngsModulus * I),
                                  c(e.shearCoefficient * STEEL.shearModulus * A), e.phi)
    p = PlaneMatrices(0.2, STEEL.density * A, STEEL.density * I, STEEL.youngsModulus * I, e.phi)
    for a, b in zip(q, p):
        assert np.abs(a - b).max() <= 1e-13 * np.abs(b).max()


def test_tapered_mass_and_mid_section():
    e = ShaftElement(0.3, 0.08, STEEL, innerDiameter=0.02, outerDiameterRight=0.04, innerDiameterRight=0.01)
    # frustum volume pi L/12 (Do_l^2 + Do_l Do_r + Do_r^2 - (Di_l^2 + Di_l Di_r + Di_r^2))
    vol = np.pi * 0.3 / 12 * ((0.08**2 + 0.08 * 0.04 + 0.04**2) - (0.02**2 + 0.02 * 0.01 + 0.01**2))
    assert e.mass == pytest.approx(STEEL.density * vol, rel=1e-14)
    assert e.isTapered and e.areaMoment == pytest.approx(np.pi * (0.06**4 - 0.015**4) / 64, rel=1e-14)
    M = e.MassMatrix()
    r = np.zeros(8)
    r[[0, 4]] = 1.0          # rigid translation in x picks the element mass
    assert r @ M @ r == pytest.approx(e.mass, rel=1e-13)


def test_tapered_cantilever_against_closed_form_tip_deflection():
    # Euler-Bernoulli cone d 80 -> 40 mm, L = 1 m, 1 kN tip load; closed form by integrating
    # (L - z)^2 / EI(z). The tapered element is not exact for a varying EI (cubic interpolation):
    # measured 2.1e-5 (10 elements), 1.2e-6 (20); a stepped uniform mesh of 20 is 100x worse.
    tip, ref = TaperedCantileverTipDeflection(20)
    assert tip == pytest.approx(ref, rel=5e-6)
    stepped, _ = TaperedCantileverTipDeflection(20, tapered=False)
    assert abs(stepped / ref - 1) > 30 * abs(tip / ref - 1)
    t10, _ = TaperedCantileverTipDeflection(10)
    assert abs(t10 / ref - 1) > 8 * abs(tip / ref - 1)        # converges (about h^4)


def test_tapered_frequency_against_fine_uniform_mesh():
    # Euler-Bernoulli, with rotary inertia: 20 tapered elements vs uniform 100/200 extrapolated (h^2);
    # measured 1.6e-7 apart; a wrong taper (e.g. the left diameter all along) is off by ~10 %
    fT = TaperedFirstFrequency(20, shearDeformation=False)
    a = TaperedFirstFrequency(100, tapered=False, shearDeformation=False)
    b = TaperedFirstFrequency(200, tapered=False, shearDeformation=False)
    assert fT == pytest.approx(b + (b - a) / 3.0, rel=2e-6)


def test_layers_sum_and_a_split_section_equals_the_whole():
    core = ShaftElement(0.1, 0.05, STEEL, shearDeformation=False)
    sleeve = ShaftElement(0.1, 0.07, STEEL, innerDiameter=0.05, shearDeformation=False)
    whole = ShaftElement(0.1, 0.07, STEEL, shearDeformation=False)
    span = LayeredShaftElement([core, sleeve])
    # without shear, A and I add: the two layers are exactly the solid section
    for X, Y in ((span.MassMatrix(), whole.MassMatrix()), (span.StiffnessMatrix(), whole.StiffnessMatrix()),
                 (span.GyroscopicMatrix(), whole.GyroscopicMatrix())):
        assert np.abs(X - Y).max() <= 1e-12 * np.abs(Y).max()
    # a mass-only layer adds mass but (almost) no stiffness
    soft = Material("hub", 7850.0, 6894.75, shearModulus=6894.75)
    hub = LayeredShaftElement([core, ShaftElement(0.1, 0.12, soft, innerDiameter=0.05)])
    assert hub.mass > 4 * core.mass
    assert np.abs(hub.StiffnessMatrix() - core.StiffnessMatrix()).max() < 1e-6 * np.abs(core.StiffnessMatrix()).max()
    with pytest.raises(InputError, match=r"layers\[1\].length"):
        LayeredShaftElement([core, ShaftElement(0.2, 0.07, STEEL)])


_FILE = {"materials": {"steel": {"density": 7810.0, "youngsModulus": 211e9, "shearModulus": 81.2e9}},
         "shaft": [{"length": 0.25, "outerDiameter": 0.05, "material": "steel", "count": 4},
                   {"length": 0.25, "outerDiameter": 0.09, "innerDiameter": 0.05, "material": "steel",
                    "span": 1, "count": 2},
                   {"length": 0.25, "outerDiameter": 0.05, "outerDiameterRight": 0.03, "material": "steel"}],
         "bearing": [{"node": 0, "kxx": 1e6, "kyy": 1e6}, {"node": 4, "kxx": 1e6, "kyy": 1e6, "name": "NDE"}]}


def test_model_file_span_key_and_round_trip():
    m = RotorModelFromDict(_FILE)
    assert [type(e).__name__ for e in m.shaft] == ["ShaftElement", "LayeredShaftElement",
                                                    "LayeredShaftElement", "ShaftElement", "ShaftElement"]
    assert m.shaft[4].isTapered and m.bearings[1].name == "NDE"
    back = RotorModelFromDict(RotorModelToDict(m))
    for X, Y in zip(m.Matrices(0.0).Dense().__dict__.values(), back.Matrices(0.0).Dense().__dict__.values()):
        assert np.array_equal(X, Y)


def test_model_file_span_errors():
    bad = dict(_FILE, shaft=_FILE["shaft"][:1] + [dict(_FILE["shaft"][1], span=3)])
    with pytest.raises(ModelFileError, match=r"shaft\[1\].span = 3 with count = 2: allowed range \[0, 2\]"):
        RotorModelFromDict(bad)
    bad = dict(_FILE, shaft=_FILE["shaft"][:1] + [dict(_FILE["shaft"][1], length=0.3)])
    with pytest.raises(ModelFileError, match=r"shaft\[1\].length = 0.3: a layer must have the length"):
        RotorModelFromDict(bad)
