"""Pedestals (supports) in the matrix path: DOF map, matrices, model files, a closed-form check."""

import math

import numpy as np
import pytest
import scipy.linalg as sl

from exurotor.errors import InputError, ModelFileError
from exurotor.model.components import LinearBearing, Support
from exurotor.model.material import STEEL
from exurotor.model.modelio import RotorModelFromDict, RotorModelToDict
from exurotor.model.rigidrotor import RigidRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement

_FILE = {
    "materials": {"steel": {"density": 7810.0, "youngsModulus": 211e9, "shearModulus": 81.2e9}},
    "shaft": [{"length": 0.25, "outerDiameter": 0.05, "material": "steel", "count": 4}],
    "support": [{"name": "pedA", "mass": 2.0, "kxx": 5e6, "kyy": 3e6, "cxx": 400.0, "cyy": 300.0},
                {"name": "pedB", "mass": 3.0, "kxx": 4e6, "kyy": 4e6}],
    "bearing": [{"node": 0, "support": "pedA", "kxx": 2e6, "kyy": 1.5e6},
                {"node": 4, "support": "pedB", "kxx": 2e6, "kyy": 2e6, "kxy": 1e5}],
}


def test_support_dofs_follow_the_rotor_coordinates():
    m = RotorModelFromDict(_FILE)
    assert m.ndof == 20 + 4
    assert m.dofMap[20:] == [("pedA", "x"), ("pedA", "y"), ("pedB", "x"), ("pedB", "y")]
    assert m.SupportDofs("pedB").tolist() == [22, 23]
    assert m.lateralDofs.shape == (5, 2)


def test_bearing_on_support_is_a_relative_spring():
    m = RotorModelFromDict(_FILE)
    S = m.Matrices(0.0).Dense()
    px, py = m.SupportDofs("pedA")
    assert S.M[px, px] == S.M[py, py] == 2.0
    # pedestal row: its own spring plus the bearing; coupling -kb to the shaft node
    assert S.K[px, px] == pytest.approx(5e6 + 2e6, rel=1e-15)
    assert S.K[py, py] == pytest.approx(3e6 + 1.5e6, rel=1e-15)
    assert S.K[0, px] == S.K[px, 0] == -2e6
    assert S.C[px, px] == 400.0
    qx, _ = m.SupportDofs("pedB")
    # cross-coupled bearing: force on the rotor x from the relative y is -kxy
    assert S.K[16, 23] == -1e5 and S.K[qx, 17] == -1e5


def test_rigid_rotor_on_pedestal_matches_two_mass_closed_form():
    # a rigid rotor on one central bearing (no tilt coupling) on a pedestal: the x motion is the
    # two-mass chain m1 - kb - m2 - ks - ground with eigenvalues from the 2x2 problem
    m1, m2, kb, ks = 10.0, 2.0, 2e6, 5e6
    b = [LinearBearing(axialPosition=0.0, kxx=kb, kyy=kb, support="p"),
         LinearBearing(axialPosition=0.3, kxx=0.0, kyy=0.0)]
    r = RigidRotorModel(m1, 0.05, 0.025, b, supports=[Support("p", m2, kxx=ks, kyy=ks)])
    S = r.Matrices(0.0)
    i = [0, 4]
    w2 = np.sort(sl.eigvals(S.K[np.ix_(i, i)], S.M[np.ix_(i, i)]).real)
    # closed form: m1 m2 w^4 - (kb (m1 + m2) + ks m1) w^2 + kb ks = 0
    a, bq, c = m1 * m2, -(kb * (m1 + m2) + ks * m1), kb * ks
    ref = np.sort([(-bq - math.sqrt(bq * bq - 4 * a * c)) / (2 * a), (-bq + math.sqrt(bq * bq - 4 * a * c)) / (2 * a)])
    assert np.allclose(w2, ref, rtol=1e-12)


def test_model_file_round_trip_keeps_supports():
    m = RotorModelFromDict(_FILE)
    m2 = RotorModelFromDict(RotorModelToDict(m))
    assert m2.dofMap == m.dofMap
    S, S2 = m.Matrices(10.0).Dense(), m2.Matrices(10.0).Dense()
    for k in "MKCG":
        assert np.array_equal(getattr(S, k), getattr(S2, k))


def test_bad_support_references_are_named():
    bad = dict(_FILE, bearing=[{"node": 0, "support": "pedC", "kxx": 1e6}])
    with pytest.raises(ModelFileError, match=r"bearing\[0\]\.support.*pedC"):
        RotorModelFromDict(bad)
    with pytest.raises(ModelFileError, match=r"support\[0\]\.mass"):
        RotorModelFromDict(dict(_FILE, support=[{"name": "pedA", "mass": 0.0}]))
    with pytest.raises(InputError, match="unknown support"):
        RotorModel([ShaftElement(0.5, 0.05, STEEL)], bearings=[LinearBearing(0, kxx=1e6, support="x")])
