"""First-approximation (Bogolyubov / Kononenko) averaged equations of a gyroscopic rotor with cubic
stiffness and cubic damping, driven by an ideal or a non-ideal (rectilinear DC motor) source.

Dimensionless model (docs/centrifuge.md; time tau = p t, primes d/dtau, W = spin speed)::

    x'' + j W y' + w0^2 x + mu1 x' + mu3 x'^3 + C3 x^3 = q (W^2 cos phi + W' sin phi)
    y'' - j W x' + w0^2 y + mu1 y' + mu3 y'^3 + C3 y^3 = q (W^2 sin phi - W' cos phi)
    (j + je) W' = chi (u1 - W) + q (x'' sin phi - y'' cos phi)

(per-axis cubic terms; the radial form uses C3 (x^2+y^2) x and mu3 (x'^2+y'^2) x'). With the forward
whirl x = a cos(phi + psi), y = a sin(phi + psi) and K = kappa C3, M3 = kappa mu3 (kappa = 3/4 per
axis, 1 radial), the averaged equations are::

    a'   = -(a/2)(mu1 + M3 W^2 a^2) - (q W/2) sin psi
    psi' = [D(W) a + K a^3 - q W^2 cos psi] / (2 W a),        D(W) = w0^2 - (1 - j) W^2
    I W' = chi (u1 - W) + q a W^2 sin psi,                     I = j + je

Stationary regimes (s = a^2): ``G(s, W) = s[(D + K s)^2 + W^2 (mu1 + M3 W^2 s)^2] = q^2 W^4``; for
fixed s this is a cubic in X = W^2, so the frequency response is traced by amplitude, through the
folds. Stability: Jacobian of (a, psi, W) and Routh-Hurwitz; the ideal source is stable iff dG/ds > 0,
the non-ideal one (det condition) iff dG/ds * du1/dW > 0 along the curve.

Validity: the first approximation assumes weak nonlinearity, weak damping and a near-resonant,
slowly varying phase. Every returned point carries ``valid`` (see :class:`ValidityCriterion`);
points outside are flagged, not dropped.

Modules (all public names are re-exported here):

* :mod:`.parameters` -- :class:`AveragedRotorParameters`;
* :mod:`.stationary` -- the response function G and its roots, peak, backbone, phase, load torque;
* :mod:`.response` -- :func:`FrequencyResponseCurve` (the traced curve with stability and validity);
* :mod:`.rates` -- right-hand sides of the averaged equations (polar and Cartesian);
* :mod:`.stability` -- analytic Jacobian and Routh-Hurwitz;
* :mod:`.thresholds` -- instability regions and the thresholds at which they vanish (two hypotheses);
* :mod:`.jumps` -- jump points of a slow passage;
* :mod:`.validity` -- :class:`ValidityCriterion`, :func:`CheckValidity`.
"""

from .jumps import JumpPoint, JumpPoints
from .parameters import AveragedRotorParameters
from .rates import AveragedCartesianRates, AveragedRates
from .response import FrequencyResponse, FrequencyResponseCurve
from .stability import AveragedJacobian, RouthHurwitz
from .stationary import (AmplitudesAtSpeed, Backbone, BackbonePeak, ControlParameter, DampingPower,
                         FrequencyResponseDerivatives, FrequencyResponseFunction, LoadTorque, PeakAmplitude, Phase,
                         SpeedsAtAmplitude)
from .thresholds import (BistabilityThreshold, IdealInstabilityThreshold, IdealStabilityBoundary,
                         KononenkoThresholdClosedForm, NonIdealInstabilityThreshold, NonIdealStabilityFunction,
                         NonIdealThresholdSensitivity, ThresholdSensitivityRow)
from .validity import CheckValidity, ValidityCriterion

__all__ = [
    "NonIdealThresholdSensitivity", "ThresholdSensitivityRow",
    "AveragedRotorParameters", "ValidityCriterion", "FrequencyResponse", "JumpPoint",
    "FrequencyResponseFunction", "FrequencyResponseDerivatives", "SpeedsAtAmplitude",
    "AmplitudesAtSpeed", "PeakAmplitude", "BackbonePeak", "Backbone", "Phase", "LoadTorque",
    "ControlParameter", "DampingPower", "FrequencyResponseCurve", "AveragedRates",
    "AveragedCartesianRates", "AveragedJacobian", "RouthHurwitz", "IdealStabilityBoundary",
    "NonIdealStabilityFunction", "IdealInstabilityThreshold", "NonIdealInstabilityThreshold",
    "KononenkoThresholdClosedForm", "BistabilityThreshold", "JumpPoints", "CheckValidity",
]
