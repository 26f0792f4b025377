"""Seed 001 force laws: CubicSupport and DCMotor / IdealSource (Python form vs linearisation vs finite
differences vs symbolic recording), and bad-input errors."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from exurotor.errors import InputError
from exurotor.laws.cubic import CubicSupport, KappaOfForm
from exurotor.laws.dcmotor import CheckRampReachesSpeed, DCMotor, IdealSource, Schedule


def _Support(form):
    return CubicSupport(stiffnessX=2e4, stiffnessY=2.4e4, cubicStiffness=1.8e7, damping=3.0,
                        cubicDamping=40.0, form=form)


class _Sym:
    """A number that allows arithmetic only: any branch on it (bool, float, comparison) fails."""

    def __init__(self, v):
        self.v = v

    def _o(self, other):
        return other.v if isinstance(other, _Sym) else other

    def __add__(self, o): return _Sym(self.v + self._o(o))
    __radd__ = __add__
    def __sub__(self, o): return _Sym(self.v - self._o(o))
    def __rsub__(self, o): return _Sym(self._o(o) - self.v)
    def __mul__(self, o): return _Sym(self.v * self._o(o))
    __rmul__ = __mul__
    def __truediv__(self, o): return _Sym(self.v / self._o(o))
    def __rtruediv__(self, o): return _Sym(self._o(o) / self.v)
    def __neg__(self): return _Sym(-self.v)
    def __pow__(self, o): return _Sym(self.v ** self._o(o))

    def __bool__(self):
        raise TypeError("branch on a symbolic value")

    def __float__(self):
        raise TypeError("float() of a symbolic value")

    __lt__ = __le__ = __gt__ = __ge__ = lambda self, o: (_ for _ in ()).throw(TypeError("comparison"))


class _SymOps:
    @staticmethod
    def min(a, b):
        va, vb = (a.v if isinstance(a, _Sym) else a), (b.v if isinstance(b, _Sym) else b)
        return _Sym(min(va, vb))

    @staticmethod
    def max(a, b):
        va, vb = (a.v if isinstance(a, _Sym) else a), (b.v if isinstance(b, _Sym) else b)
        return _Sym(max(va, vb))


@pytest.mark.parametrize("form", ["perAxis", "radial"])
def test_cubic_force_closed_form(form):
    # hand-computed force at one state, both forms (exact arithmetic; tolerance = rounding)
    s = _Support(form)
    x, y, vx, vy = 0.01, -0.004, 0.2, 0.05
    fx, fy = s.Force(x, y, vx, vy)
    if form == "perAxis":
        ex = -2e4 * x - 1.8e7 * x ** 3 - 3.0 * vx - 40.0 * vx ** 3
        ey = -2.4e4 * y - 1.8e7 * y ** 3 - 3.0 * vy - 40.0 * vy ** 3
    else:
        r2, v2 = x * x + y * y, vx * vx + vy * vy
        ex = -2e4 * x - 1.8e7 * r2 * x - 3.0 * vx - 40.0 * v2 * vx
        ey = -2.4e4 * y - 1.8e7 * r2 * y - 3.0 * vy - 40.0 * v2 * vy
    assert fx == pytest.approx(ex, rel=1e-14)
    assert fy == pytest.approx(ey, rel=1e-14)


@pytest.mark.parametrize("form", ["perAxis", "radial"])
def test_cubic_linearization_vs_finite_differences(form):
    # closed-form tangent vs central differences of Force about a displaced, moving state;
    # central differences with h = 1e-7 have truncation O(h^2 k3) ~ 1e-7 relative
    s = _Support(form)
    x0, y0, vx0, vy0 = 0.008, -0.005, 0.3, -0.1
    K, C = s.Linearization(x0=x0, y0=y0, vx0=vx0, vy0=vy0)
    base = [x0, y0, vx0, vy0]
    Kfd = np.zeros((2, 2))
    Cfd = np.zeros((2, 2))
    for jdx in range(4):
        h = 1e-7 if jdx < 2 else 1e-6
        p, m = list(base), list(base)
        p[jdx] += h
        m[jdx] -= h
        col = -(np.array(s.Force(*p)) - np.array(s.Force(*m))) / (2 * h)
        (Kfd if jdx < 2 else Cfd)[:, jdx % 2] = col
    assert np.allclose(K, Kfd, rtol=1e-6, atol=1e-6 * np.abs(K).max())
    assert np.allclose(C, Cfd, rtol=1e-6, atol=1e-6 * np.abs(C).max())


def test_cubic_linearization_at_rest_is_linear_part():
    # about the origin the tangent must be diag(kx, ky), c1 I exactly; the base-class finite
    # differences (a second method) agree to 1e-6
    s = _Support("radial")
    K, C = s.Linearization()
    assert np.array_equal(K, np.diag([2e4, 2.4e4]))
    assert np.array_equal(C, 3.0 * np.eye(2))
    Kb, Cb = super(CubicSupport, s).Linearization()
    assert np.allclose(Kb, K, rtol=1e-6) and np.allclose(Cb, C, rtol=1e-6)


@pytest.mark.parametrize("form", ["perAxis", "radial"])
def test_cubic_force_is_arithmetic_only(form):
    # recording with a value type that forbids branches gives the same numbers as floats (exact)
    s = _Support(form)
    args = (0.01, -0.004, 0.2, 0.05)
    fs = s.Force(*[_Sym(a) for a in args], ops=_SymOps())
    ff = s.Force(*args)
    assert [f.v for f in fs] == list(ff)


def test_cubic_symbolic_exudyn_matches_python():
    esym = pytest.importorskip("exudyn").symbolic
    s = _Support("radial")
    args = (0.01, -0.004, 0.2, 0.05)
    fs = s.Force(*[esym.Real(a) for a in args], ops=esym)
    ff = s.Force(*args)
    # C++ double evaluation of the same tree: equal to rounding
    assert [float(f.Evaluate()) for f in fs] == pytest.approx(list(ff), rel=1e-13)


def test_kappa_first_harmonic():
    # kappa = first Fourier coefficient of the cubic term on a circular whirl, by quadrature
    for form in ("perAxis", "radial"):
        s = CubicSupport(1.0, cubicStiffness=1.0, form=form)
        c = quad(lambda th: -(s.Force(math.cos(th), math.sin(th), 0, 0)[0] + math.cos(th)) * math.cos(th),
                 0, 2 * math.pi)[0] / math.pi
        assert c == pytest.approx(KappaOfForm(form), rel=1e-10)


@pytest.mark.parametrize("kw", [dict(stiffnessX=0.0), dict(stiffnessX=-1.0), dict(stiffnessX=1.0, stiffnessY=0.0),
                                dict(stiffnessX=1.0, damping=-0.1), dict(stiffnessX=1.0, cubicDamping=-1e-3),
                                dict(stiffnessX=1.0, form="round"), dict(stiffnessX=float("nan"))])
def test_cubic_bad_input(kw):
    with pytest.raises(InputError):
        CubicSupport(**kw)


# ----------------------------------------------------------------------------------- motor

def _Motor(voltage=50.0):
    return DCMotor(torqueConstant=0.5, backEmfConstant=0.4, resistance=2.0, voltage=voltage, lossTorque=0.1,
                   viscousLoss=0.002)


def test_motor_characteristic_closed_form():
    m = _Motor()
    w = 37.0
    # (c_m/R)(U - c_e w) - h0 - h1 w by hand
    assert m.Torque(0.0, 0.0, w) == pytest.approx(0.25 * (50 - 0.4 * w) - 0.1 - 0.002 * w, rel=1e-14)
    assert m.StallTorque() == pytest.approx(0.25 * 50 - 0.1, rel=1e-14)
    w0 = m.NoLoadSpeed()
    assert m.Torque(0.0, 0.0, w0) == pytest.approx(0.0, abs=1e-12)
    # closed-form slope vs the base class's central difference (linear law: exact to rounding)
    from exurotor.laws.base import TorqueLaw
    assert m.SpeedSlope(0.0, w) == pytest.approx(TorqueLaw.SpeedSlope(m, 0.0, w), rel=1e-8)


def test_schedule_value_integral_and_symbolic():
    s = Schedule([1.0, 3.0, 6.0, 8.0], [10.0, 30.0, 30.0, 0.0], name="voltage")
    for t in (-1.0, 0.5, 2.0, 4.5, 7.0, 9.0):
        ref = np.interp(t, s.times, s.values)
        assert s.Value(t) == pytest.approx(ref, rel=1e-14)
        # exact piecewise-quadratic integral vs adaptive quadrature of the values
        integ = quad(lambda u: np.interp(u, s.times, s.values), 0.0, t, points=[1, 3, 6, 8], limit=200)[0]
        assert s.Integral(t) == pytest.approx(integ, rel=1e-10, abs=1e-10)
        assert s.Value(_Sym(t), ops=_SymOps()).v == pytest.approx(ref, rel=1e-14)


def test_motor_voltage_ramp_symbolic_exudyn():
    esym = pytest.importorskip("exudyn").symbolic
    m = _Motor(voltage=([0.0, 10.0, 20.0], [0.0, 60.0, 20.0]))
    for t in (3.0, 15.0, 25.0):
        tq = m.Torque(esym.Real(t), 0.0, esym.Real(40.0), ops=esym)
        assert float(tq.Evaluate()) == pytest.approx(m.Torque(t, 0.0, 40.0), rel=1e-13)


def test_ideal_source_angle_is_integral_of_speed():
    src = IdealSource(([0.0, 10.0, 30.0], [0.0, 100.0, 20.0]), initialAngle=0.5)
    for t in (2.0, 12.0, 40.0):
        ref = 0.5 + quad(src.Speed, 0, t, points=[10, 30])[0]
        assert src.Angle(t) == pytest.approx(ref, rel=1e-10)
        h = 1e-5
        assert (src.Angle(t + h) - src.Angle(t - h)) / (2 * h) == pytest.approx(src.Speed(t), rel=1e-8)
    assert src.Acceleration(5.0) == pytest.approx(10.0, rel=1e-14)


def test_ramp_reaches_speed_and_error_names_ramp():
    m = DCMotor(0.5, 0.5, 1.0, voltage=([0.0, 10.0], [0.0, 40.0]))
    # no-load speed = U/c_e = 8 t rad/s -> 65 rad/s at t = 65/8
    assert CheckRampReachesSpeed(m, 65.0) == pytest.approx(65.0 / 8.0, rel=1e-14)
    with pytest.raises(InputError, match="voltage ramp .* never reaches the requested speed 90"):
        CheckRampReachesSpeed(m, 90.0)
    # a load torque of 2 N m costs 2/0.25 = 8 rad/s: 80 - 8 = 72 < 75
    with pytest.raises(InputError, match="never reaches"):
        CheckRampReachesSpeed(m, 75.0, loadTorque=2.0)


@pytest.mark.parametrize("kw", [dict(torqueConstant=0.0), dict(backEmfConstant=-1.0), dict(resistance=0.0),
                                dict(voltage=float("inf")), dict(lossTorque=-0.1), dict(viscousLoss=-1.0),
                                dict(voltage=([0.0, 0.0], [1.0, 2.0])), dict(voltage=([0.0, 1.0], [1.0]))])
def test_motor_bad_input(kw):
    base = dict(torqueConstant=0.5, backEmfConstant=0.5, resistance=1.0, voltage=10.0)
    base.update(kw)
    with pytest.raises(InputError):
        DCMotor(**base)
