"""Digital PD law for time-domain runs and the actuator force law it drives.

:class:`DigitalPD` is the sampled form of :class:`~exurotor.control.pd.PDController`: once per
sample (zero-order hold) it forms ``u = Kp e + Kd N (e - z)`` from the error ``e`` and the filtered
error ``z`` (``z' = N (e - z)``, updated exactly over one sample, ``z += (1 - exp(-N h)) (e - z)``)
and limits ``|u|`` to ``uLimit``. :class:`ActuatorForce` is the station law ``F = gain * u`` on one
axis that applies the voltage to the rotor (a controlled law: the builders read ``u`` each step).
"""

import math

from ..checks import CheckChoice, CheckFinite, CheckPositive
from ..errors import InputError
from ..laws.base import FLOAT_OPS, LateralLaw
from .pd import PDController

__all__ = ["DigitalPD", "ActuatorForce"]


class DigitalPD:
    """Sampled PD law with filtered derivative and output limit, one axis.

    Args:
        controller: :class:`PDController` (Kp V/m, Kd V s/m, N rad/s).
        samplePeriod: h (s), > 0.
        uLimit: output limit (V), > 0 (``math.inf``: none).

    Attributes:
        saturated: True once the limit has been reached.

    Example:
        >>> pd = DigitalPD(PDController(-1e5, 0.0, 1e4), 1e-5, uLimit=2.0)
        >>> pd.Step(-1e-5), pd.Step(-1e-4), pd.saturated
        (1.0, 2.0, True)
    """

    def __init__(self, controller, samplePeriod, uLimit=math.inf):
        if not isinstance(controller, PDController):
            raise InputError(f"DigitalPD: controller = {controller!r}: must be a PDController")
        self.controller = controller
        self.samplePeriod = CheckPositive("samplePeriod", samplePeriod, where="DigitalPD")
        u = float(uLimit)
        if not u > 0.0:
            raise InputError(f"DigitalPD: uLimit = {uLimit!r}: allowed range (0, inf] V")
        self.uLimit = u
        self.alpha = 1.0 - math.exp(-controller.N * self.samplePeriod)
        self.z = 0.0
        self.saturated = False

    def Step(self, error):
        """Output u (V) for the sampled error e (m); advances the filter by one sample."""
        c = self.controller
        e = float(error)
        u = c.Kp * e + c.Kd * c.N * (e - self.z)
        self.z += self.alpha * (e - self.z)
        if abs(u) > self.uLimit:
            self.saturated = True
            u = math.copysign(self.uLimit, u)
        return u


class ActuatorForce(LateralLaw):
    """Actuator force ``F = gain * u`` (N) on one axis of a station, u the control input (V).

    Args:
        gain: N per unit input (the actuator's B, N/V), finite.
        axis: 'x' or 'y'.

    Example:
        >>> ActuatorForce(11.0, "y").Force(0.0, 0.0, 0.0, 0.0, u=2.0)
        (0.0, 22.0)
    """
    symbolic = False
    usesControl = True

    def __init__(self, gain, axis):
        self.gain = CheckFinite("gain", gain, where="ActuatorForce")
        self.axis = CheckChoice("axis", axis, ("x", "y"), "ActuatorForce")

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        f = self.gain * u
        return (f, 0.0) if self.axis == "x" else (0.0, f)

