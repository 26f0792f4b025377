"""Complex modal analysis, Campbell diagram and critical speeds of a linear rotor (matrix path).

One import place for the modal analyses; each job lives in its own module:

* :mod:`~exurotor.analysis.modalanalysis`: damped modes at one speed (``ModalAnalysis``,
  ``ModalResult``, ``ModalAssuranceCriterion``);
* :mod:`~exurotor.analysis.campbell`: modes over a speed grid, dense or reduced basis, tracked
  (``Campbell``, ``CampbellResult``), with the reduced solver in
  :mod:`~exurotor.analysis.reducedbasis`;
* :mod:`~exurotor.analysis.criticalspeeds`: crossings with an excitation order (``CriticalSpeeds``);
* :mod:`~exurotor.analysis.whirl`: forward/backward whirl (``WhirlDirection``, ``TiltDofs``);
* :mod:`~exurotor.analysis.statespace`: the first-order state matrix and its eigen-solution.

The equation is ``M q'' + (C + speed*G) q' + K q = 0`` (docs/conventions.md).

Example:
    >>> from exurotor.analysis.modal import Campbell, CriticalSpeeds, ModalAnalysis
"""

from .campbell import Campbell, CampbellResult
from .criticalspeeds import CriticalSpeeds
from .modalanalysis import ModalAnalysis, ModalAssuranceCriterion, ModalResult
from .whirl import TiltDofs, WhirlDirection

__all__ = ["ModalResult", "ModalAnalysis", "CampbellResult", "Campbell", "CriticalSpeeds",
           "WhirlDirection", "ModalAssuranceCriterion", "TiltDofs"]
