"""Semi-active optimal control (Pontryagin) of a harmonically forced SDOF oscillator: public names.

Problem (seed 000, §3): ``m q'' + c q' + k q = f cos(nu t) - u(t) q'`` with ``u in [0, uMax]`` (an
MRF damper coefficient), minimising ``J = int (1/2 (k q^2 + m q'^2) + r u^2) dt``; the dimensionless
form, its costate and the control law are written in :mod:`exurotor.control.oct.model`.

Where each piece lives (package :mod:`exurotor.control.oct`):

* ``model`` -- :func:`PassiveEnergy`, :func:`PassiveAmplitude`, :func:`CostateGains` (closed forms),
  :func:`OptimalControlLaw`, :func:`StateCostateRhs`;
* ``periodic`` -- :func:`PeriodicOCT` (direct method + :func:`PeriodicPMPShooting` polish),
  :func:`PeriodicEnergy`, :func:`ReplayControl`, :class:`PeriodicResult`;
* ``finite`` -- :func:`FiniteHorizonOCT` (direct), :func:`FiniteHorizonBVP` (solve_bvp continuation),
  :func:`SingleShootingOCT` (the paper's shooting, with its conditioning diagnostic),
  :class:`FiniteHorizonResult`;
* ``baseline`` -- :func:`NumericalOptimisationBaseline` (no Pontryagin principle);
* ``dimensional`` -- :class:`SdofOscillator` (SI units in and out);
* ``pieces`` / ``flow`` -- the exact piecewise-constant evaluation and the exact bang-bang flow
  that the solvers share.

Example:
    >>> from exurotor.control.optimal import PeriodicOCT
    >>> round(PeriodicOCT(0.02, 1.0, 0.15, nPieces=16, polish=False).duty, 6)   # resonance: u = uMax
    1.0
"""

from .oct.baseline import NumericalOptimisationBaseline
from .oct.dimensional import SdofOscillator
from .oct.finite import FiniteHorizonBVP, FiniteHorizonOCT, FiniteHorizonResult, SingleShootingOCT
from .oct.model import CostateGains, OptimalControlLaw, PassiveAmplitude, PassiveEnergy, StateCostateRhs
from .oct.periodic import PeriodicEnergy, PeriodicOCT, PeriodicPMPShooting, PeriodicResult, ReplayControl

__all__ = ["PassiveEnergy", "PassiveAmplitude", "CostateGains", "OptimalControlLaw", "StateCostateRhs",
           "PeriodicEnergy", "PeriodicOCT", "PeriodicPMPShooting", "FiniteHorizonOCT", "FiniteHorizonBVP",
           "SingleShootingOCT", "NumericalOptimisationBaseline", "ReplayControl", "PeriodicResult",
           "FiniteHorizonResult", "SdofOscillator"]
