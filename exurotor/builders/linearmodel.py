"""Helpers on the linear rotor model protocol for the Exudyn builders.

Dense/sparse conversion and Exudyn ``MatrixContainer``s, the per-node coordinate layout, the spin
inertia from the gyroscopic matrix, the station matrices of the bearings, the PCHIP table of a
speed-tabulated bearing, the extended (model + spin coordinate) matrices of
:func:`~exurotor.builders.flexible.CreateFlexibleRotor`, and the check for a speed schedule.
"""

import numpy as np

import exudyn as exu

__all__ = ["Dense", "Csr", "Container", "NodeLayout", "AxialPositions", "SpinInertia", "BearingStations",
           "BearingTable", "ExtendedMatrices", "IsIdealSource", "ZeroJacobianUF"]


def Dense(A):
    """A (dense, sparse or nested list) as a float ndarray."""
    return np.asarray(A.toarray() if hasattr(A, "toarray") else A, dtype=float)


def Csr(A):
    """A as a scipy CSR matrix."""
    import scipy.sparse as sp
    return sp.csr_matrix(A if sp.issparse(A) else np.asarray(A, dtype=float))


def Container(A, sparse):
    """An Exudyn MatrixContainer holding A (sparse or dense)."""
    mc = exu.MatrixContainer()
    if sparse:
        mc.SetWithSparseMatrix(Csr(A))
    else:
        mc.SetWithDenseMatrix(Dense(A))
    return mc


def NodeLayout(model):
    """Return (nodeDofs list or None, nNodes): per-node 4-coordinate blocks if the model has them.

    The blocks are consecutive in node order; a node without coordinates of its own (the interior
    of a reduced model, whose ``HasNode(k)`` is False) has the block None, and a station of a
    reduced model whose slopes are not kept has the 2-coordinate block of (x, y).
    """
    nNodes = getattr(model, "nNodes", None)
    if nNodes is None or not hasattr(model, "NodeDofs"):
        return None, None
    blocks = []
    hasNode = getattr(model, "HasNode", None)  # a reduced model keeps only some nodes physical
    start = 0
    for k in range(int(nNodes)):
        if hasNode is not None and not hasNode(k):
            blocks.append(None)
            continue
        d = [int(i) for i in model.NodeDofs(k)]
        if d != list(range(start, start + len(d))) or len(d) not in ((2, 4) if hasNode is not None else (4,)):
            return None, None
        blocks.append(d)
        start += len(d)
    return blocks, int(nNodes)


def AxialPositions(model, nNodes):
    """z (m) of the first ``nNodes`` nodes, or None if the model gives no ``nodePositions``."""
    pos = getattr(model, "nodePositions", None)
    return None if pos is None else [float(z) for z in np.asarray(pos).ravel()[:nNodes]]


def SpinInertia(rotorModel):
    """Polar inertia J (kg m^2) of a linear rotor model, from its gyroscopic matrix.

    J = v_x^T G v_y with the rigid tilt fields v_x (thetaX = 1, y = -(z - z0)) and v_y
    (thetaY = 1, x = z - z0): exact for any element whose shape functions contain the rigid
    motions (Hermite beams, rigid discs). For a model without per-node layout (the 4-DOF rigid
    rotor) J = G[2, 3].

    Example:
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> r = RigidRotorModel(10.0, 0.05, 0.025, [LinearBearing(axialPosition=0.0, kxx=1e6, kyy=1e6)])
        >>> SpinInertia(r)
        0.05
    """
    G = Csr(rotorModel.Matrices(0.0).G)  # sparse: J costs O(ndof)
    blocks, nNodes = NodeLayout(rotorModel)
    if blocks is None:
        return float(G[2, 3])
    z = AxialPositions(rotorModel, nNodes) or [0.0] * nNodes
    vx = np.zeros(G.shape[0])
    vy = np.zeros(G.shape[0])
    for k, d in enumerate(blocks):
        a = z[k] - z[0]
        vx[d[1]], vx[d[2]] = -a, 1.0
        vy[d[0]], vy[d[3]] = a, 1.0
    return float(vx @ G @ vy)


def BearingStations(model):
    """(bearing, T) pairs: T (2 x ndof, dense) maps the coordinates to the bearing's (x, y) (m),
    relative to its support if it has one."""
    out = []
    n = model.ndof
    lateral = np.asarray(model.lateralDofs)
    for b in getattr(model, "bearings", []):
        T = np.zeros((2, n))
        if getattr(b, "axialPosition", None) is not None and hasattr(model, "Arm"):
            from ..model.rigidrotor import StationMatrix
            T[:, :4] = StationMatrix(model.Arm(b.axialPosition))
        else:
            ix, iy = lateral[b.node]
            T[0, ix] = 1.0
            T[1, iy] = 1.0
        if getattr(b, "support", None) is not None:
            # a bearing on a pedestal acts on the displacement relative to the pedestal
            px, py = model.SupportDofs(b.support)
            T[0, px] = -1.0
            T[1, py] = -1.0
        out.append((b, T))
    return out


def BearingTable(bearing):
    """One PCHIP over the 8 coefficients (BEARING_COEFFICIENTS order) of a speed-tabulated bearing.

    The same interpolant as :class:`~exurotor.model.components.LinearBearing` (a PCHIP is fixed by
    its knot values); callers clamp the speed to the table as LinearBearing does.
    """
    from scipy.interpolate import PchipInterpolator
    from ..model.components import BEARING_COEFFICIENTS
    table = np.array([[bearing.Value(nm, s) for nm in BEARING_COEFFICIENTS] for s in bearing.speeds])
    return PchipInterpolator(bearing.speeds, table)


def ExtendedMatrices(model, speed, spinInertia):
    """M_e, K_e, D_e (csr, ndof + 1) at reference speed ``speed`` (rad/s), and the model's matrices.

    M_e = blockdiag(M, J), K_e = blockdiag(K, 0), D_e = blockdiag(C + speed*G, 0).
    """
    import scipy.sparse as sp
    mats = model.Matrices(speed)
    Mx = sp.block_diag([Csr(mats.M), sp.csr_matrix([[spinInertia]])], format="csr")
    Kx = sp.block_diag([Csr(mats.K), sp.csr_matrix((1, 1))], format="csr")
    Dx = sp.block_diag([Csr(mats.C) + speed * Csr(mats.G), sp.csr_matrix((1, 1))], format="csr")
    return Mx, Kx, Dx, mats


def IsIdealSource(speed):
    """True if ``speed`` is a speed schedule (IdealSource protocol: Speed(t), Angle(t), Acceleration(t))."""
    return all(hasattr(speed, a) for a in ("Speed", "Angle", "Acceleration"))


def ZeroJacobianUF(n, sparse):
    """``jacobianUserFunction`` of an ObjectGenericODE2 whose force user function is absent (zero).

    With it Exudyn takes the object's Jacobian from its constant K and D (added by Exudyn itself)
    instead of differentiating the object numerically (n residual evaluations and a dense n x n
    block per Jacobian). The empty container is built once; ``sparse`` must match the object's
    matrices.
    """
    import scipy.sparse as sp
    zero = Container(sp.csr_matrix((n, n)), sparse)

    def UFjacobian(mbs, t, itemNumber, q, q_t, fODE2, fODE2_t):
        return zero
    return UFjacobian
