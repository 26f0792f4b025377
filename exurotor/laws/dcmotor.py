"""DC motor with a rectilinear characteristic (non-ideal source) and a prescribed-speed ideal source.

DC motor (Kononenko): armature emf E = c_e*omega, U = E + R*I, torque c_m*I, so that::

    T(t, omega) = (c_m / R) * (U(t) - c_e * omega) - lossTorque - viscousLoss * omega     (N m)

with stall torque T(omega=0) and no-load speed T = 0 at ``omega0 = U / c_e`` (without losses). The
voltage U(t) is a constant or a piecewise-linear :class:`Schedule` (slow ramps up and down). The
schedule is written with ``ops.min``/``ops.max`` only, so the torque can be recorded as an
``exudyn.symbolic`` expression.

Ideal source: :class:`IdealSource` prescribes the spin speed Omega(t) (rad/s) and its integral, the
spin angle phi(t). A builder uses it instead of a torque law: it constrains the spin coordinate to
``Angle(t)`` (e.g. a coordinate constraint whose offset user function returns ``Angle(t)``, or a
velocity-level constraint with ``Speed(t)``), so the drive supplies whatever torque the whirl needs.
"""

import numpy as np

from ..checks import CheckFinite, CheckIncreasing, CheckNonNegative, CheckPositive
from ..errors import InputError
from .base import FLOAT_OPS, TorqueLaw

__all__ = ["Schedule", "DCMotor", "IdealSource", "CheckRampReachesSpeed"]


class Schedule:
    """Piecewise-linear function of time, constant before the first and after the last knot.

    ``v(t) = v0 + sum_i s_i (clip(t, t_i, t_{i+1}) - t_i)``, with s_i the slope on segment i. Written
    with ``ops.min``/``ops.max`` so it records symbolically; :meth:`Integral` is exact (piecewise
    quadratic).

    Args:
        times: knot times (s), strictly increasing; a single knot means a constant.
        values: values at the knots (unit of the quantity), same length.
        name: label used in error messages (e.g. 'voltage').

    Example:
        >>> s = Schedule([0.0, 10.0, 20.0], [0.0, 100.0, 100.0], name="voltage")
        >>> s.Value(5.0), s.Value(30.0), s.Integral(10.0)
        (50.0, 100.0, 500.0)
    """

    def __init__(self, times, values, name="schedule"):
        w = f"Schedule({name})"
        if np.ndim(times) == 0:
            times, values = [times], [values]
        if len(times) != len(values) or len(times) == 0:
            raise InputError(f"{w}: times and values must have the same length >= 1 "
                             f"(got {len(times)} and {len(values)})")
        self.name = name
        self.times = CheckIncreasing("times", times, where=w)
        self.values = [CheckFinite(f"values[{i}]", v, where=w) for i, v in enumerate(values)]
        self.slopes = [(self.values[i + 1] - self.values[i]) / (self.times[i + 1] - self.times[i])
                       for i in range(len(self.times) - 1)]

    @classmethod
    def Constant(cls, value, name="schedule"):
        """A constant schedule."""
        return cls([0.0], [value], name=name)

    @property
    def isConstant(self):
        return all(s == 0.0 for s in self.slopes)

    def Value(self, t, ops=FLOAT_OPS):
        """Value at time t (s); plain arithmetic and ops.min/ops.max only."""
        v = self.values[0]
        for i, s in enumerate(self.slopes):
            if s != 0.0:
                a, b = self.times[i], self.times[i + 1]
                v = v + s * (ops.min(ops.max(t, a), b) - a)
        return v

    def Slope(self, t):
        """dv/dt at time t (float t; right-sided at knots)."""
        for i, s in enumerate(self.slopes):
            if self.times[i] <= t < self.times[i + 1]:
                return s
        return 0.0

    def Integral(self, t, ops=FLOAT_OPS):
        """Integral of the schedule from 0 to t (exact; the value before t_0 is v_0)."""
        out = self.values[0] * t
        for i, s in enumerate(self.slopes):
            if s != 0.0:
                a, b = self.times[i], self.times[i + 1]
                r = ops.min(ops.max(t, a), b) - a
                out = out + s * (0.5 * r * r + (b - a) * ops.max(t - b, 0.0))
        return out

    def Range(self):
        """(min, max) of the schedule over all t."""
        return min(self.values), max(self.values)

    def FirstTimeReaching(self, level):
        """Earliest knot-or-later time at which the schedule reaches ``level`` (s); None if never.

        A schedule already at or above ``level`` at its first knot returns that knot's time.
        """
        if self.values[0] >= level:
            return self.times[0]
        for i, s in enumerate(self.slopes):
            v0, v1 = self.values[i], self.values[i + 1]
            if v1 >= level > v0:
                return self.times[i] + (level - v0) / s
        return None

    def __repr__(self):
        return f"Schedule(times={self.times!r}, values={self.values!r}, name={self.name!r})"


def _AsSchedule(value, name):
    if isinstance(value, Schedule):
        return value
    if isinstance(value, (tuple, list)) and len(value) == 2 and np.ndim(value[0]) == 1:
        return Schedule(value[0], value[1], name=name)
    return Schedule.Constant(CheckFinite(name, value, where="DCMotor"), name=name)


class DCMotor(TorqueLaw):
    """DC motor with a rectilinear characteristic, T = (c_m/R)(U(t) - c_e omega) - losses.

    Args:
        torqueConstant: c_m (N m/A), > 0.
        backEmfConstant: c_e (V s/rad), > 0.
        resistance: armature resistance R (Ohm), > 0.
        voltage: U (V): a float, a :class:`Schedule`, or ``(times, voltages)`` for a
            piecewise-linear ramp (s, V).
        lossTorque: constant resistance torque h0 (N m), >= 0, valid for omega > 0 (no sign
            switch, so the law stays smooth and symbolic).
        viscousLoss: viscous resistance h1 (N m s/rad), >= 0.

    Example:
        >>> m = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=1.0, voltage=50.0)
        >>> m.Torque(0.0, 0.0, 20.0), m.NoLoadSpeed(), m.StallTorque(), m.SpeedSlope(0.0, 20.0)
        (20.0, 100.0, 25.0, -0.25)
    """
    symbolic = True

    def __init__(self, torqueConstant, backEmfConstant, resistance, voltage, lossTorque=0.0,
                 viscousLoss=0.0):
        w = "DCMotor"
        self.torqueConstant = CheckPositive("torqueConstant", torqueConstant, where=w)
        self.backEmfConstant = CheckPositive("backEmfConstant", backEmfConstant, where=w)
        self.resistance = CheckPositive("resistance", resistance, where=w)
        self.voltage = _AsSchedule(voltage, "voltage")
        self.lossTorque = CheckNonNegative("lossTorque", lossTorque, where=w)
        self.viscousLoss = CheckNonNegative("viscousLoss", viscousLoss, where=w)

    def Voltage(self, t, ops=FLOAT_OPS):
        """U(t) (V)."""
        return self.voltage.Value(t, ops)

    def Torque(self, t, angle, speed, ops=FLOAT_OPS):
        """Drive torque (N m) about +z at time t (s), spin angle (rad, unused), speed (rad/s)."""
        g = self.torqueConstant / self.resistance
        return g * (self.voltage.Value(t, ops) - self.backEmfConstant * speed) - self.lossTorque \
            - self.viscousLoss * speed

    def SpeedSlope(self, t, speed):
        """dT/domega = -(c_m c_e / R) - h1 (N m s), closed form."""
        return -self.torqueConstant * self.backEmfConstant / self.resistance - self.viscousLoss

    def StallTorque(self, t=0.0):
        """Torque at omega = 0 (N m) at time t (s)."""
        return self.Torque(t, 0.0, 0.0)

    def NoLoadSpeed(self, t=0.0, loadTorque=0.0):
        """Speed (rad/s) at which the drive torque equals ``loadTorque`` (N m) at time t (s).

        With no losses and no load this is U(t)/c_e.
        """
        loadTorque = CheckFinite("loadTorque", loadTorque, where="DCMotor.NoLoadSpeed")
        return (self.StallTorque(t) - loadTorque) / (-self.SpeedSlope(t, 0.0))

    def SpeedSchedule(self, loadTorque=0.0):
        """The quasi-static speed omega(t) = NoLoadSpeed(t, loadTorque) as a :class:`Schedule`."""
        sp = [self.NoLoadSpeed(t, loadTorque) for t in self.voltage.times]
        return Schedule(self.voltage.times, sp, name="voltage ramp -> quasi-static speed")

    def __repr__(self):
        return (f"DCMotor(torqueConstant={self.torqueConstant!r}, backEmfConstant={self.backEmfConstant!r}, "
                f"resistance={self.resistance!r}, voltage={self.voltage!r}, lossTorque={self.lossTorque!r}, "
                f"viscousLoss={self.viscousLoss!r})")


def CheckRampReachesSpeed(motor, speed, loadTorque=0.0):
    """Time (s) at which the quasi-static speed of ``motor``'s voltage ramp first reaches ``speed``.

    The quasi-static speed is the speed at which the drive torque equals ``loadTorque``; a ramp whose
    maximum never gets there cannot pass the resonance at ``speed``.

    Args:
        motor: :class:`DCMotor`.
        speed: requested speed (rad/s), > 0 (e.g. a critical speed).
        loadTorque: resistance torque assumed at that speed (N m), >= 0.

    Raises:
        InputError: naming the ramp and the highest speed it reaches, if it never reaches ``speed``.

    Example:
        >>> m = DCMotor(0.5, 0.5, 1.0, voltage=([0.0, 10.0], [0.0, 40.0]))
        >>> CheckRampReachesSpeed(m, 65.0)
        8.125
    """
    w = "CheckRampReachesSpeed"
    if not isinstance(motor, DCMotor):
        raise InputError(f"{w}: motor = {motor!r}: must be a DCMotor")
    speed = CheckPositive("speed", speed, where=w)
    loadTorque = CheckNonNegative("loadTorque", loadTorque, where=w)
    sched = motor.SpeedSchedule(loadTorque)
    t = sched.FirstTimeReaching(speed)
    if t is None:
        raise InputError(f"{w}: the voltage ramp (times {motor.voltage.times}, voltages "
                         f"{motor.voltage.values}) reaches at most {max(sched.values):.6g} rad/s at load "
                         f"torque {loadTorque:g} N m: it never reaches the requested speed {speed:.6g} rad/s")
    return t


class IdealSource:
    """Ideal energy source: the spin speed Omega(t) is prescribed, whatever torque it takes.

    Args:
        speed: Omega (rad/s): a float, a :class:`Schedule`, or ``(times, speeds)`` (s, rad/s).
        initialAngle: phi(0) (rad).

    Builders constrain the spin coordinate to :meth:`Angle` (offset user function of a coordinate
    constraint) or its velocity to :meth:`Speed`; both use only ops.min/ops.max (symbolic).

    Example:
        >>> src = IdealSource(([0.0, 10.0], [0.0, 20.0]))
        >>> src.Speed(5.0), src.Angle(10.0), src.Acceleration(5.0)
        (10.0, 100.0, 2.0)
    """
    symbolic = True

    def __init__(self, speed, initialAngle=0.0):
        if isinstance(speed, Schedule):
            self.schedule = speed
        elif isinstance(speed, (tuple, list)) and len(speed) == 2 and np.ndim(speed[0]) == 1:
            self.schedule = Schedule(speed[0], speed[1], name="speed")
        else:
            self.schedule = Schedule.Constant(CheckFinite("speed", speed, where="IdealSource"), name="speed")
        self.initialAngle = CheckFinite("initialAngle", initialAngle, where="IdealSource")

    def Speed(self, t, ops=FLOAT_OPS):
        """Omega(t) (rad/s)."""
        return self.schedule.Value(t, ops)

    def Angle(self, t, ops=FLOAT_OPS):
        """phi(t) = phi(0) + integral_0^t Omega (rad)."""
        return self.initialAngle + self.schedule.Integral(t, ops)

    def Acceleration(self, t):
        """dOmega/dt (rad/s^2) at float time t."""
        return self.schedule.Slope(t)

    def __repr__(self):
        return f"IdealSource(speed={self.schedule!r}, initialAngle={self.initialAngle!r})"
