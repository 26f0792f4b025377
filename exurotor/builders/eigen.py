"""Eigenvalues of an assembled Exudyn rotor model, and changing its operating speed.

``mbs.ComputeODE2Eigenvalues(computeComplexEigenvalues=True)`` linearises the mbs at its *initial*
state: the spin speed of the linearisation is the initial spin velocity. :func:`SetRotorSpeed`
therefore changes the initial spin velocity (and the speed-dependent C++ matrices and drive
references of the exurotor items) and re-assembles, without which Exudyn silently keeps the old
operating point.
"""

import numpy as np

from ..checks import CheckFinite
from ..errors import InputError, NumericalError
from .flexible import FlexibleRotorItems
from .linearmodel import Container, ExtendedMatrices
from .registry import NonLateralIndices

__all__ = ["ExudynEigenvalues", "SetRotorSpeed"]


def ExudynEigenvalues(mbs, dropRigid=True, returnVectors=False, positiveOnly=True):
    """Complex eigenvalues of the linearised mbs, sorted by imaginary part.

    Args:
        mbs: the MainSystem with exurotor items (assembled or not).
        dropRigid: drop the eigenvalues whose eigenvector lies mainly (> 50 % of its norm) in the
            spin, drive and axial coordinates registered by the exurotor builders (the zero spin
            pair, the motor and prescribed-speed drive poles, the axial bearing mode).
        returnVectors: also return the eigenvectors (columns, state [q, q_t] of all ODE2 coordinates).
        positiveOnly: keep only Im(lambda) > 0 (one of each conjugate pair; drops real poles).

    Returns:
        ndarray of complex eigenvalues (1/s), or (values, vectors).

    Example:
        >>> import exudyn as exu
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.builders.flexible import CreateFlexibleRotor
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> r = RigidRotorModel(10.0, 0.05, 0.025, b)
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> items = CreateFlexibleRotor(mbs, r, speed=0.0)
        >>> mbs.Assemble()
        >>> lam = ExudynEigenvalues(mbs)
        >>> round(float(lam[0].imag), 3), len(lam)
        (447.214, 4)
    """
    if not mbs.systemIsConsistent:
        mbs.Assemble()
    nl = NonLateralIndices(mbs) if dropRigid else []
    hasAE = len(mbs.systemData.GetAECoordinates()) > 0
    if hasAE:
        # constraints (ideal joint, velocity-constrained spin): Exudyn's projection returns no
        # usable eigenvectors (and fails with constrainedCoordinates in complex mode); remove the
        # registered spin/axial coordinates from the linearised system instead (they are
        # decoupled from the lateral ones at the operating point). The ideal-joint constraint
        # itself is ignored here: use a penalty joint (sphericalJointStiffness) for eigen-analyses.
        import scipy.linalg as sl
        M, K, D = mbs.ComputeLinearizedSystem()[:3]
        free = np.setdiff1d(np.arange(M.shape[0]), nl)
        M, K, D = (np.asarray(A)[np.ix_(free, free)] for A in (M, K, D))
        nf = free.size
        A = np.block([[np.zeros((nf, nf)), np.eye(nf)],
                      [-np.linalg.solve(M, K), -np.linalg.solve(M, D)]])
        values, vectors = sl.eig(A)
        nl = []
    else:
        values, vectors = mbs.ComputeODE2Eigenvalues(computeComplexEigenvalues=True,
                                                     useAbsoluteValues=False)
    values = np.asarray(values, dtype=complex)
    vectors = np.asarray(vectors)
    if not np.all(np.isfinite(values)):
        raise NumericalError("ExudynEigenvalues: the linearised system has NaN/inf eigenvalues")
    keep = np.ones(values.size, dtype=bool)
    if dropRigid and nl:
        n = vectors.shape[0] // 2
        rows = np.array(nl + [i + n for i in nl])
        share = np.sum(np.abs(vectors[rows, :]) ** 2, axis=0) / np.sum(np.abs(vectors) ** 2, axis=0)
        keep &= share < 0.5
    if positiveOnly:
        keep &= values.imag > 1e-9 * np.maximum(np.abs(values), 1.0)
    values = values[keep]
    vectors = vectors[:, keep]
    order = np.argsort(values.imag, kind="stable")
    if returnVectors:
        return values[order], vectors[:, order]
    return values[order]


def SetRotorSpeed(mbs, items, speed):
    """Change the operating (prescribed / initial) spin speed of exurotor items and re-assemble.

    For :class:`~exurotor.builders.flexible.FlexibleRotorItems` the C++ matrices K(speed) and
    C(speed) + speed*G, the force function's reference speed and the initial spin velocity are
    updated; for :class:`~exurotor.builders.rigid.RigidRotorItems` the initial angular velocity, the
    drive's speed reference and the bearing laws' speed.

    Args:
        mbs: the MainSystem.
        items: the items returned by CreateFlexibleRotor / CreateRigidRotor.
        speed: new speed (rad/s).
    """
    speed = CheckFinite("speed", speed, where="SetRotorSpeed")
    if isinstance(items, FlexibleRotorItems):
        if items.state.get("source") is not None:
            raise InputError("SetRotorSpeed: the spin follows an IdealSource schedule; build a new "
                             "model for another schedule")
        J = items.state["spinInertia"]
        _, Kx, Dx, _ = ExtendedMatrices(items.rotorModel, speed, J)
        mbs.SetObjectParameter(items.object, "stiffnessMatrix", Container(Kx, items.useSparse))
        mbs.SetObjectParameter(items.object, "dampingMatrix", Container(Dx, items.useSparse))
        items.state["speedRef"] = speed
        items.state["bearingCache"] = {}
        mbs.SetNodeParameter(items.spinNode, "initialCoordinates_t", [speed])
        if "unbalanceSpeed" in items.state:
            items.state["unbalanceSpeed"].SetValue(speed)
        for update in items.state.get("speedUpdates", []):  # connectors that follow the speed
            update(speed)
        items.speed = speed
    elif hasattr(items, "SetSpeed"):
        items.SetSpeed(speed)
    else:
        raise InputError(f"SetRotorSpeed: items = {type(items).__name__}: must be FlexibleRotorItems "
                         "or RigidRotorItems")
    mbs.Assemble()
