"""Damped complex modes of a linear rotor at one speed (dense state space or sparse Arnoldi).

``M q'' + (C + speed*G) q' + K q = 0`` (docs/conventions.md) is solved in first-order form, by
:func:`exurotor.analysis.statespace.DampedEigenvalues` (dense, all modes: the reference) for small
models or when all modes are asked for, else by shift-invert Arnoldi on the sparse pencil
(:func:`exurotor.analysis.sparseeigen.SparseDampedEigenvalues`, cost linear in the model). Only oscillatory modes (Im lambda > 0,
not rigid-body zeros) are kept, sorted by damped frequency, with their modal quantities and
whirl direction (:mod:`exurotor.analysis.whirl`). The helpers here (argument checks, shape
normalisation, MAC) are shared with :mod:`exurotor.analysis.campbell`.

Example:
    >>> from exurotor.model.components import LinearBearing
    >>> from exurotor.model.rigidrotor import RigidRotorModel
    >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
    >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=b)
    >>> round(float(ModalAnalysis(r, 0.0).naturalFrequencies[0]), 3)
    447.214
"""

from dataclasses import dataclass

import numpy as np

from ..checks import CheckChoice, CheckFinite, CheckInteger
from ..errors import InputError
from ..units import TWO_PI
from .sparseeigen import FullDampedModes
from .speedgrid import CheckShapes, CheckSystem
from .statespace import SelectOscillatory, ZeroLevel
from .resultio import LosslessResult
from .whirl import TiltDofs, WhirlLabels

__all__ = ["ModalResult", "ModalAnalysis", "ModalAssuranceCriterion"]


def _GetMatrices(system, speed, n, where):
    return CheckShapes(system.Matrices(speed), speed, n, where)


def ModalAssuranceCriterion(shapesA, shapesB):
    """MAC matrix ``|a_i^H b_j|^2 / (|a_i|^2 |b_j|^2)`` of two sets of complex shapes (columns).

    Example:
        >>> ModalAssuranceCriterion(np.eye(2), np.eye(2)).tolist()
        [[1.0, 0.0], [0.0, 1.0]]
    """
    A = np.asarray(shapesA)
    B = np.asarray(shapesB)
    if A.ndim == 1:
        A = A[:, None]
    if B.ndim == 1:
        B = B[:, None]
    na = np.einsum("ij,ij->j", A.conj(), A).real
    nb = np.einsum("ij,ij->j", B.conj(), B).real
    P = A.conj().T @ B
    with np.errstate(invalid="ignore", divide="ignore"):
        mac = np.abs(P) ** 2 / np.outer(na, nb)
    return np.nan_to_num(mac.real, nan=0.0)


def NormaliseShapes(Phi):
    """Scale each column so that its largest-magnitude entry is exactly 1 (unit max amplitude)."""
    if Phi.shape[1] == 0:
        return Phi
    idx = np.argmax(np.abs(Phi), axis=0)
    piv = Phi[idx, np.arange(Phi.shape[1])]
    piv = np.where(piv == 0, 1.0, piv)
    return Phi / piv


def ModalQuantities(lam):
    wn = np.abs(lam)
    wd = lam.imag
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(wn > 0, -lam.real / np.where(wn > 0, wn, 1.0), 0.0)
        logdec = TWO_PI * zeta / np.sqrt(np.maximum(1.0 - zeta ** 2, 1e-300))
    return wn, wd, zeta, logdec


class FrequenciesInHz:
    """The frequency attributes (rad/s) of a modal result in Hz."""

    @property
    def naturalFrequenciesHz(self):
        """|lambda| / 2 pi (Hz)."""
        return self.naturalFrequencies / TWO_PI

    @property
    def dampedFrequenciesHz(self):
        """Im lambda / 2 pi (Hz)."""
        return self.dampedFrequencies / TWO_PI


@dataclass
class ModalResult(FrequenciesInHz, LosslessResult):
    """Damped complex modes at one speed.

    Attributes:
        speed: spin speed (rad/s).
        eigenvalues: complex lambda (nModes,), Im > 0 only, sorted by damped frequency (1/s).
        naturalFrequencies: |lambda| (rad/s).
        dampedFrequencies: Im lambda (rad/s).
        dampingRatios: -Re lambda / |lambda| (-).
        logDecrements: 2 pi zeta / sqrt(1 - zeta^2) (-).
        whirl: "forward" / "backward" / "mixed" per mode.
        modeShapes: complex displacement shapes (ndof x nModes), unit max amplitude.
        nReal: number of real eigenvalues (overdamped or rigid-body) left out (sparse path:
            those near the origin that the Arnoldi search found).
    """
    speed: float
    eigenvalues: np.ndarray
    naturalFrequencies: np.ndarray
    dampedFrequencies: np.ndarray
    dampingRatios: np.ndarray
    logDecrements: np.ndarray
    whirl: list
    modeShapes: np.ndarray
    nReal: int = 0

    @property
    def nModes(self):
        """Number of oscillatory modes kept."""
        return len(self.eigenvalues)

    @property
    def speedRpm(self):
        """Speed in rpm."""
        return self.speed * 60.0 / TWO_PI



def _BuildModal(speed, lam, Phi, lateralDofs, nModes, tiltDofs=None, zero=0.0):
    idx = SelectOscillatory(lam, zero)
    nReal = len(lam) - 2 * len(idx)
    if nModes is not None:
        idx = idx[:nModes]
    lam = lam[idx]
    Phi = NormaliseShapes(Phi[:, idx])
    wn, wd, zeta, logdec = ModalQuantities(lam)
    whirl = WhirlLabels(Phi, lateralDofs, tiltDofs=tiltDofs)
    return ModalResult(float(speed), lam, wn, wd, zeta, logdec, whirl, Phi, max(nReal, 0))


def ModalAnalysis(system, speed, nModes=None, method="auto"):
    """Damped complex eigen-analysis at one speed.

    Args:
        system: a LinearRotorSystem (exurotor/model/base.py).
        speed: spin speed (rad/s), finite.
        nModes: keep the lowest nModes oscillatory modes (int >= 1), or None for all (dense
            path; refused up front where it would not fit in memory).
        method: "auto" (dense up to ``sparseeigen.DENSE_MODAL_MAX_DOF`` coordinates or with
            nModes None, else sparse), "dense" (the reference) or "sparse" (shift-invert Arnoldi;
            a mode above the highest one kept is missed only with a damping ratio above 0.74).

    Returns:
        :class:`ModalResult`. Real eigenvalues (overdamped modes, rigid-body zeros) are not in the
        mode list; their number is ``nReal``.

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1e6),
        ...      LinearBearing(axialPosition=0.2, kxx=1e6, kyy=1e6)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=b)
        >>> res = ModalAnalysis(r, 0.0)
        >>> round(float(res.naturalFrequencies[0]), 3)  # sqrt(2e6 / 10)
        447.214
    """
    w = "ModalAnalysis"
    n = CheckSystem(system, w)
    speed = CheckFinite("speed", speed, where=w)
    if nModes is not None:
        nModes = CheckInteger("nModes", nModes, low=1, where=w)
    method = CheckChoice("method", method, ("auto", "dense", "sparse"), where=w)
    if method == "sparse" and nModes is None:
        raise InputError(f"{w}: method = 'sparse' needs nModes (int >= 1), got None")
    mats = _GetMatrices(system, speed, n, w)
    zero = ZeroLevel(mats)
    lam, Phi = FullDampedModes(mats, speed, nModes, zero, w, method=method)
    return _BuildModal(speed, lam, Phi, system.lateralDofs, nModes, TiltDofs(system), zero)
