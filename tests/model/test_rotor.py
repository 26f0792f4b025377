"""FE rotor assembly: structure, spinning behaviour, rigid-rotor limit, unbalance, extension hook."""

import numpy as np
import pytest
import scipy.linalg as sl

from exurotor.errors import InputError
from exurotor.model.base import LinearRotorSystem
from exurotor.model.components import Disc, LinearBearing, PointMass, Unbalance
from exurotor.model.material import STEEL, Material
from exurotor.model.rigidrotor import RigidRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement


def _StateEigenvalues(S, speed):
    """Eigenvalues of the first-order form of M q'' + (C + speed G) q' + K q = 0 (dense)."""
    n = S.M.shape[0]
    Minv = np.linalg.inv(S.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ S.K, -Minv @ (S.C + speed * S.G)]])
    return sl.eig(A, right=False)


def _SteppedShaft(material=STEEL):
    d = [0.04, 0.05, 0.06, 0.05, 0.04]
    return [ShaftElement(0.1, di, material, innerDiameter=0.01 if i == 2 else 0.0) for i, di in enumerate(d)]


def test_free_shaft_has_four_rigid_body_modes():
    m = RotorModel(_SteppedShaft(), discs=[Disc(2, 5.0, 0.02, 0.011)], pointMasses=[PointMass(4, 1.0)])
    S = m.ConstantMatrices().Dense()
    assert np.linalg.eigvalsh(S.M).min() > 0.0
    ev = np.linalg.eigvalsh(S.K)
    small = np.abs(ev) < 1e-11 * ev.max()            # zero to rounding of the assembled sum
    assert small.sum() == 4
    assert ev[~small].min() > 1e-9 * ev.max()
    # total mass from the x-translation mode: shaft + disc + point mass, by hand
    tx = np.zeros(m.ndof)
    tx[m.lateralDofs[:, 0]] = 1.0
    hand = sum(7810.0 * np.pi / 4 * (e.outerDiameter ** 2 - e.innerDiameter ** 2) * 0.1 for e in m.shaft) + 6.0
    assert tx @ S.M @ tx == pytest.approx(hand, rel=1e-13)


def test_protocol_sizes_and_positions():
    m = RotorModel(_SteppedShaft(), axialOffset=0.2)
    assert isinstance(m, LinearRotorSystem)
    assert (m.ndof, m.nNodes) == (24, 6)
    np.testing.assert_array_equal(m.lateralDofs, [[0, 1], [4, 5], [8, 9], [12, 13], [16, 17], [20, 21]])
    np.testing.assert_allclose(m.nodePositions, [0.2, 0.3, 0.4, 0.5, 0.6, 0.7], rtol=0, atol=1e-15)
    assert m.dofMap[:4] == [(0, "x"), (0, "y"), (0, "thetaX"), (0, "thetaY")]
    assert m.dofMap[-1] == (5, "thetaY")
    np.testing.assert_array_equal(m.NodeDofs(3), [12, 13, 14, 15])


def test_constant_plus_bearing_matrices_equal_matrices():
    table = LinearBearing(5, speeds=[0.0, 100.0, 200.0], kxx=[1e6, 2e6, 4e6], kyy=1e6, cxx=[10.0, 20.0, 30.0])
    m = RotorModel(_SteppedShaft(), bearings=[LinearBearing(0, kxx=3e6, kyy=3e6, kxy=1e5), table])
    assert m.isSpeedDependent
    assert not RotorModel(_SteppedShaft(), bearings=[LinearBearing(0, kxx=1e6)]).isSpeedDependent
    S = m.Matrices(100.0)
    C = m.ConstantMatrices()
    Kb, Cb = m.BearingMatrices(100.0)
    assert abs(S.K - C.K - Kb).max() == 0.0 and abs(S.C - C.C - Cb).max() == 0.0
    # at a table speed the interpolant returns the table value exactly
    assert Kb[20, 20] == 2e6 and Cb[20, 20] == 20.0 and Kb[0, 1] == 1e5 and Kb[1, 0] == 0.0
    assert Kb.nnz == 5 and C.C.nnz == 0                 # bearings only on their nodes


def test_undamped_spinning_rotor_has_imaginary_eigenvalues():
    """Gyroscopic, undamped, symmetric K: the eigenvalues are purely imaginary (conservative
    gyroscopic system). With damping the same rotor decays clearly: the check can tell."""
    shaft = [ShaftElement(0.125, 0.05, STEEL) for _ in range(8)]
    discs = [Disc(2, 20.0, 0.4, 0.21), Disc(6, 10.0, 0.15, 0.08)]
    bearings = [LinearBearing(0, kxx=1e6, kyy=2e6), LinearBearing(8, kxx=1.5e6, kyy=0.8e6)]
    m = RotorModel(shaft, discs=discs, bearings=bearings)
    for speed in (0.0, 500.0, 2000.0):
        lam = _StateEigenvalues(m.Matrices(speed).Dense(), speed)
        # dense eig rounding: observed |Re| <= 1.1e-15 |lambda|max; 1e-12 leaves room for other LAPACKs
        assert np.abs(lam.real).max() < 1e-12 * np.abs(lam).max()
    damped = RotorModel(shaft, discs=discs, bearings=[LinearBearing(0, kxx=1e6, kyy=2e6, cxx=500.0, cyy=500.0),
                                                      bearings[1]])
    lam = _StateEigenvalues(damped.Matrices(500.0).Dense(), 500.0)
    lowest = lam[np.argsort(np.abs(lam))][:8]
    assert np.abs(lowest.real).max() > 1e-4 * np.abs(lowest).max()


def test_stiff_shaft_matches_rigid_rotor_model():
    """A shaft 1000x stiffer than steel on soft bearings behaves as a rigid rotor: the lowest four
    whirl frequencies at 0 and 600 rad/s agree with RigidRotorModel (independent 4-DOF model with
    hand-computed mass, inertias and centre of mass). Observed differences 1.4e-6 .. 7.6e-6, from the
    residual shaft flexibility; tolerance 1e-4, while the gyroscopic shift at 600 rad/s is 37 %."""
    stiff = Material("stiff", 7810.0, 211e12, 81.2e12)
    L, d, n = 0.6, 0.05, 6
    shaft = [ShaftElement(L / n, d, stiff) for _ in range(n)]
    md, Jpd, Jdd, zd = 12.0, 0.12, 0.065, 0.2                       # disc at node 2, z = 0.2
    kb = [(2e5, 3e5), (1.5e5, 1e5)]
    fe = RotorModel(shaft, discs=[Disc(2, md, Jpd, Jdd)],
                    bearings=[LinearBearing(0, kxx=kb[0][0], kyy=kb[0][1]),
                              LinearBearing(n, kxx=kb[1][0], kyy=kb[1][1])])
    ms = 7810.0 * np.pi * d ** 2 / 4 * L
    m = ms + md
    zc = (ms * L / 2 + md * zd) / m
    Jp = ms * d ** 2 / 8 + Jpd
    Jd = ms * (L ** 2 / 12 + d ** 2 / 16) + ms * (L / 2 - zc) ** 2 + Jdd + md * (zd - zc) ** 2
    rigid = RigidRotorModel(m, Jp, Jd, centerOfMass=zc,
                            bearings=[LinearBearing(axialPosition=0.0, kxx=kb[0][0], kyy=kb[0][1]),
                                      LinearBearing(axialPosition=L, kxx=kb[1][0], kyy=kb[1][1])])
    for speed in (0.0, 600.0):
        a = _StateEigenvalues(fe.Matrices(speed).Dense(), speed)
        b = _StateEigenvalues(rigid.Matrices(speed).Dense(), speed)
        a = np.sort(a.imag[a.imag > 0])[:4]
        b = np.sort(b.imag[b.imag > 0])
        np.testing.assert_allclose(a, b, rtol=1e-4)
    # gyroscopic stiffening of forward whirl: the highest rigid mode rises with speed
    assert b[-1] > 1.2 * np.sort(_StateEigenvalues(rigid.Matrices(0.0).Dense(), 0.0).imag)[-1]


def test_unbalance_force_vector():
    m = RotorModel(_SteppedShaft(), unbalances=[Unbalance(2, 1e-4, 0.5), Unbalance(2, 2e-4, 0.0),
                                                Unbalance(4, 3e-4, -1.0)])
    w = 300.0
    F = m.UnbalanceForce(w)
    # conventions: Fx = U w^2 e^{i phi}, Fy = -i Fx, summed per node
    fx2 = w ** 2 * (1e-4 * np.exp(0.5j) + 2e-4)
    fx4 = w ** 2 * 3e-4 * np.exp(-1.0j)
    expected = np.zeros(m.ndof, complex)
    expected[[8, 9, 16, 17]] = [fx2, -1j * fx2, fx4, -1j * fx4]
    np.testing.assert_allclose(F, expected, rtol=1e-15, atol=0)     # same arithmetic, rounding only


@pytest.mark.parametrize("kind", ["discs", "bearings", "unbalances", "pointMasses"])
def test_component_node_out_of_range(kind):
    comp = {"discs": Disc(6, 1.0, 0.0, 0.0), "bearings": LinearBearing(6, kxx=1.0),
            "unbalances": Unbalance(6, 1e-4), "pointMasses": PointMass(6, 1.0)}[kind]
    with pytest.raises(InputError, match=rf"{kind}\[0\]\.node = 6: allowed range \[0, 5\]"):
        RotorModel(_SteppedShaft(), **{kind: [comp]})


def test_rejects_non_elements_and_conflicting_materials():
    with pytest.raises(InputError, match=r"shaft\[1\]"):
        RotorModel([ShaftElement(0.1, 0.05, STEEL), "element"])
    with pytest.raises(InputError, match="shaft is empty"):
        RotorModel([])
    other = Material("steel", 7850.0, 210e9, poissonRatio=0.3)
    with pytest.raises(InputError, match="same name"):
        RotorModel([ShaftElement(0.1, 0.05, STEEL), ShaftElement(0.1, 0.05, other)])


class _Pedestal:
    """Test component with two extra coordinates: a support mass mp on a spring kp to ground,
    carrying the shaft node through a bearing spring kb (isotropic)."""

    def __init__(self, node, kb, mp, kp):
        self.node, self.kb, self.mp, self.kp = node, kb, mp, kp

    def ExtraCoordinates(self):
        return ["pedestalX", "pedestalY"]

    def AddToMatrices(self, add, nodeDofs, extraDofs, speed):
        for i in range(2):
            r = [nodeDofs[i], extraDofs[i]]
            add("K", r, r, [[self.kb, -self.kb], [-self.kb, self.kb + self.kp]])
        add("M", extraDofs, extraDofs, np.eye(2) * self.mp)


def test_extension_hook_extra_coordinates():
    shaft = [ShaftElement(0.2, 0.05, STEEL) for _ in range(2)]
    peds = [_Pedestal(0, 2e6, 5.0, 3e6), _Pedestal(2, 2e6, 5.0, 3e6)]
    m = RotorModel(shaft, bearings=peds)
    assert m.ndof == 12 + 4 and m.nShaftDofs == 12
    assert m.dofMap[12:] == [(0, "pedestalX"), (0, "pedestalY"), (2, "pedestalX"), (2, "pedestalY")]
    np.testing.assert_array_equal(m.ExtraDofs(peds[1]), [14, 15])
    C = m.ConstantMatrices()
    assert C.M[14, 14] == 5.0 and C.K[14, 14] == 0.0      # mass constant, springs in the bearing part
    # statics: equal loads F at both ends of a symmetric shaft give a pure translation of
    # F (1/kb + 1/kp) (springs in series) - independent of the shaft's bending stiffness
    S = m.Matrices(0.0).Dense()
    f = np.zeros(m.ndof)
    f[[0, 8]] = 100.0
    q = np.linalg.solve(S.K, f)
    np.testing.assert_allclose(q[[0, 4, 8]], 100.0 * (1 / 2e6 + 1 / 3e6), rtol=1e-10)  # solve rounding
    np.testing.assert_allclose(q[[12, 14]], 100.0 / 3e6, rtol=1e-10)
