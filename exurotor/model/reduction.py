"""Craig–Bampton reduction of a linear FE rotor model that keeps its stations physical.

The coordinates q of the model are split into boundary coordinates q_b (the four coordinates of
the station nodes, i.e. the nodes that carry connectors, sensors, supports, bearings or laws, or
only their (x, y) for stations whose slopes are not kept, and the model's extra coordinates after
the shaft's) and interior coordinates q_i. The basis
(Craig and Bampton 1968)

    q = T [q_b; eta],   T = [[I, 0], [Psi, Phi]]   (rows: boundary, interior)

holds the static constraint modes Psi = -K_ii^-1 K_ib and the N lowest fixed-interface modes Phi
(K_ii Phi = M_ii Phi diag(omega^2), mass-normalised; sparse shift-invert about 0 for large models).
The boundary rows of T are the identity, so a force or connector acting on a station acts on the
same coordinate of the reduced model, and every matrix is projected by the same congruence
A_r = T^T A T (M, K, C and the gyroscopic G; the unbalance f_r = T^T f): the gyroscopic term
Omega G_r and the unbalance/spin (Sommerfeld) coupling, which is linear in the unbalance vector,
are the exact projections of the full model's. The stiffness used for the interior modes is the
non-rotating one; bearings sit on stations, so K_ii does not depend on the speed.

Accuracy: :meth:`ReducedRotorModel.ErrorEstimate` gives, for the lowest undamped non-rotating
modes of the reduced model, bounds from the residual r = K x - lambda_r M x of the expanded mode
x = T y, measured in the K^-1 norm (the Krylov–Weinstein theorem applied to the inverse problem
K^-1 M): eta = ||r||_{K^-1} / ||x||_K bounds |1/lambda_full - 1/lambda_r| lambda_r for some
eigenvalue of the full model (a rigorous first-order bound on the relative eigenvalue error), and
eta^2 / (1 - lambda_r / lambda_{N+1}) (Kato–Temple type, with the gap to the first neglected
fixed-interface mode, where the error comes from) estimates the actual relative error.
"""

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spl

from ..checks import CheckInteger
from ..errors import InputError, NumericalError
from .base import SystemMatrices

__all__ = ["CraigBamptonBasis", "CraigBampton", "ReducedRotorModel", "ReductionErrorEstimate", "AutoModeCount",
           "AUTO_CUTOFF_FACTOR", "AUTO_MIN_FREQUENCY"]

#: below this many interior coordinates the fixed-interface modes come from a dense eigen-solution
DENSE_LIMIT = 400
#: shift (rad^2/s^2) of K in the error estimate, (2 pi 0.1 Hz)^2: negligible against any flexible mode
ESTIMATE_SHIFT = (2 * np.pi * 0.1) ** 2
#: the automatic rule keeps fixed-interface modes up to this multiple of the frequency of interest:
#: on the 17-element rig a cut-off of 15x the 100 Hz spin (N = 8) gives the unbalance amplitude to
#: 2.6e-5 and the lowest four eigenvalues to 8.6e-5 (docs/exudyn_layer.md)
AUTO_CUTOFF_FACTOR = 15.0
#: lowest frequency of interest (Hz) of the automatic rule, so that a rotor at rest (impulse
#: responses, run-ups from 0) keeps a cut-off of at least 1.5 kHz
AUTO_MIN_FREQUENCY = 100.0


@dataclass
class CraigBamptonBasis:
    """A Craig–Bampton basis (module docstring).

    Attributes:
        T: sparse CSR (n, nb + N): q = T [q_b; eta].
        boundaryDofs: model coordinate of each boundary coordinate (reduced coordinate k < nb).
        interiorDofs: the other model coordinates.
        modeFrequencies: angular frequencies (rad/s) of the N retained fixed-interface modes.
        firstNeglectedFrequency: the next fixed-interface frequency (rad/s), or inf if none is left.
    """
    T: object
    boundaryDofs: np.ndarray
    interiorDofs: np.ndarray
    modeFrequencies: np.ndarray
    firstNeglectedFrequency: float

    @property
    def nBoundary(self):
        """Number of boundary coordinates nb."""
        return int(self.boundaryDofs.size)

    @property
    def nModes(self):
        """Number of fixed-interface modes N."""
        return int(self.modeFrequencies.size)


@dataclass
class ReductionErrorEstimate:
    """Accuracy of a reduced model on its lowest undamped, non-rotating modes.

    Attributes:
        frequencies: the reduced model's natural frequencies (Hz).
        relativeBound: first-order bound eta on the relative eigenvalue error (lambda = omega^2):
            an eigenvalue of the full model lies this close, relative (rigorous, module docstring).
        relativeEstimate: quadratic estimate eta^2 / (1 - lambda_r / lambda_{N+1}) of the same error.
    """
    frequencies: np.ndarray
    relativeBound: np.ndarray
    relativeEstimate: np.ndarray


def _Symmetric(A):
    A = sp.csr_matrix(A)
    return ((A + A.T) * 0.5).tocsr()


def CraigBampton(M, K, boundaryDofs, nModes, where="CraigBampton"):
    """Craig–Bampton basis of (M, K) with the given boundary coordinates and N fixed-interface modes.

    Args:
        M, K: (n, n) mass and stiffness (sparse or dense; the symmetric parts are used).
        boundaryDofs: model coordinates kept physical (in the order of the reduced coordinates).
        nModes: N >= 0 fixed-interface modes, at most the number of interior coordinates.
        where: function name for error messages.

    Returns:
        CraigBamptonBasis.

    Example:
        >>> import numpy as np
        >>> K = np.array([[2.0, -1, 0], [-1, 2, -1], [0, -1, 2]])
        >>> b = CraigBampton(np.eye(3), K, [0], 2)
        >>> b.T.shape, round(float(b.modeFrequencies[0] ** 2), 6)
        ((3, 3), 1.0)
    """
    M = _Symmetric(M)
    K = _Symmetric(K)
    n = M.shape[0]
    bd = np.asarray(boundaryDofs, dtype=int).ravel()
    if bd.size == 0 or len(set(bd.tolist())) != bd.size or bd.min() < 0 or bd.max() >= n:
        raise InputError(f"{where}: boundaryDofs = {bd.tolist()!r}: need at least one, distinct, in [0, {n - 1}]")
    mask = np.ones(n, dtype=bool)
    mask[bd] = False
    ii = np.flatnonzero(mask)
    N = CheckInteger("nModes", nModes, low=0, high=ii.size, where=where)
    Kii = K[ii][:, ii].tocsc()
    Mii = M[ii][:, ii].tocsc()
    Kib = K[ii][:, bd].toarray()
    try:
        lu = spl.splu(Kii)
    except RuntimeError as e:
        raise NumericalError(f"{where}: the interior stiffness K_ii is singular ({e}): the boundary coordinates "
                             "do not hold the shaft (give a station on every free shaft part)") from None
    Psi = -lu.solve(Kib)
    lam = np.zeros(0)
    Phi = np.zeros((ii.size, 0))
    lamNext = np.inf
    want = min(N + 1, ii.size)
    if want > 0:
        if ii.size <= DENSE_LIMIT or want >= ii.size - 1:
            w, V = sla.eigh(Kii.toarray(), Mii.toarray(), subset_by_index=[0, want - 1])
        else:
            # shift-invert about 0: the lowest modes converge first; the LU above is reused
            op = spl.LinearOperator(Kii.shape, matvec=lu.solve, dtype=float)
            w, V = spl.eigsh(Kii, k=want, M=Mii, sigma=0.0, which="LM", OPinv=op)
            order = np.argsort(w)
            w, V = w[order], V[:, order]
        if np.any(w <= 0.0):
            raise NumericalError(f"{where}: a fixed-interface eigenvalue is <= 0 ({w.min():.3e} rad^2/s^2): "
                                 "the interior is not held by the boundary coordinates")
        lam, Phi = w[:N], V[:, :N]
        if want > N:
            lamNext = float(w[N])
    nb = bd.size
    T = sp.lil_matrix((n, nb + N))
    T[bd, np.arange(nb)] = 1.0
    T = sp.csr_matrix(T)
    Ti = sp.csr_matrix(np.hstack([Psi, Phi]))
    P = sp.csr_matrix((np.ones(ii.size), (ii, np.arange(ii.size))), shape=(n, ii.size))
    T = (T + P @ Ti).tocsr()
    return CraigBamptonBasis(T=T, boundaryDofs=bd, interiorDofs=ii, modeFrequencies=np.sqrt(lam),
                             firstNeglectedFrequency=float(np.sqrt(lamNext)))


def AutoModeCount(modeFrequencies, frequencyOfInterest, factor=AUTO_CUTOFF_FACTOR):
    """The automatic choice of N: the fewest fixed-interface modes whose highest one reaches
    ``factor * frequencyOfInterest``, with a pair of equal frequencies (the x/y planes of an axisymmetric
    shaft) kept whole.

    Args:
        modeFrequencies: ascending fixed-interface frequencies (any unit, the same as the next).
        frequencyOfInterest: the highest frequency that drives the rotor or that is looked at.
        factor: cut-off over frequency of interest.

    Returns:
        N, or None if even all given modes stay below the cut-off.

    Example:
        >>> AutoModeCount([434.0, 434.0, 1170.0, 1170.0, 2233.0, 2233.0, 3585.0], 100.0)
        6
    """
    f = np.asarray(modeFrequencies, dtype=float)
    target = factor * float(frequencyOfInterest)
    above = np.flatnonzero(f >= target)
    if above.size == 0:
        return None
    n = int(above[0]) + 1
    while n < f.size and abs(f[n] - f[n - 1]) <= 1e-6 * f[n - 1]:
        n += 1
    return n


class ReducedRotorModel:
    """A linear rotor model in a Craig–Bampton basis that keeps its station nodes physical.

    A linear rotor system (``ndof``, ``lateralDofs``, ``Matrices``, ``UnbalanceForce``): the reduced
    coordinates are, per station node (ascending node), [x, y, thetaX, thetaY], or [x, y] for a
    station whose slopes are not kept, then the model's extra coordinates (supports, bearing
    states), then the N modal coordinates.

    Args:
        model: an FE rotor model (``nNodes``, ``NodeDofs``, ``Matrices``, ``UnbalanceForce``), e.g.
            :class:`~exurotor.model.rotor.RotorModel`.
        stationNodes: FE nodes kept physical (those with bearings, connectors, sensors, laws...).
        nModes: number N of fixed-interface modes.
        slopeNodes: the station nodes whose slopes (thetaX, thetaY) stay physical; None: all. The
            slopes of the other stations become interior coordinates: right for stations that
            take lateral forces only (bearings, lateral laws, sensors, unbalance), and it removes
            the stiff interface modes of the slopes (on the 17-element rig with N = 8 the highest
            frequency of the reduced model drops from 8.2 kHz to 2.4 kHz when only the disc
            station keeps its slopes).

    Attributes:
        model: the full model.
        basis: the :class:`CraigBamptonBasis`.
        stationNodes: the physical FE nodes (ascending).
        ndof: nb + N.
        nNodes: the full model's number of FE nodes (node numbers stay the full model's).
        lateralDofs: (nStations, 2) reduced indices of (x, y) of each station node.
        nodePositions: z of each FE node (m).
        cutoffFrequency: the highest retained fixed-interface frequency (Hz; 0 for N = 0).
        firstNeglectedFrequency: the first dropped fixed-interface frequency (Hz; inf if none).

    Example:
        >>> from exurotor.model.material import STEEL
        >>> from exurotor.model.shaft import ShaftElement
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rotor import RotorModel
        >>> m = RotorModel([ShaftElement(0.1, 0.05, STEEL)] * 10,
        ...                bearings=[LinearBearing(0, kxx=1e7, kyy=1e7), LinearBearing(10, kxx=1e7, kyy=1e7)])
        >>> r = ReducedRotorModel(m, [0, 10], 6)
        >>> r.ndof, r.NodeDofs(10).tolist()
        (14, [4, 5, 6, 7])
        >>> ReducedRotorModel(m, [0, 10], 6, slopeNodes=[]).NodeDofs(10).tolist()
        [2, 3]
    """

    def __init__(self, model, stationNodes, nModes, slopeNodes=None):
        w = "ReducedRotorModel"
        nNodes = getattr(model, "nNodes", None)
        if nNodes is None or not hasattr(model, "NodeDofs"):
            raise InputError(f"{w}: model = {type(model).__name__}: needs FE nodes (nNodes, NodeDofs)")
        nodes = sorted({CheckInteger("stationNodes[]", k, low=0, high=int(nNodes) - 1, where=w)
                        for k in stationNodes})
        if not nodes:
            raise InputError(f"{w}: stationNodes = {list(stationNodes)!r}: need at least one station node")
        slopes = set(nodes) if slopeNodes is None else {int(k) for k in slopeNodes}
        if not slopes <= set(nodes):
            raise InputError(f"{w}: slopeNodes = {sorted(slopes)!r}: must be station nodes {nodes}")
        self.model = model
        self.nNodes = int(nNodes)
        self.stationNodes = nodes
        self.slopeNodes = sorted(slopes)
        self.nodePositions = getattr(model, "nodePositions", None)
        n = int(model.ndof)
        extra = list(range(4 * self.nNodes, n))
        self._dofs = {}
        boundary = []
        for k in nodes:
            d = [int(i) for i in model.NodeDofs(k)][:4 if k in slopes else 2]
            self._dofs[k] = np.arange(len(boundary), len(boundary) + len(d))
            boundary += d
        boundary += extra
        c = model.Matrices(0.0)
        self.basis = CraigBampton(c.M, c.K, boundary, nModes, where=w)
        self.ndof = self.basis.nBoundary + self.basis.nModes
        self._rank = {k: r for r, k in enumerate(nodes)}
        self.lateralDofs = np.array([self._dofs[k][:2] for k in nodes], dtype=int)
        self.nExtra = len(extra)
        self.cutoffFrequency = float(self.basis.modeFrequencies.max(initial=0.0)) / (2 * np.pi)
        self.firstNeglectedFrequency = self.basis.firstNeglectedFrequency / (2 * np.pi)
        for attr in ("discs", "pointMasses", "unbalances", "supports"):
            setattr(self, attr, list(getattr(model, attr, [])))
        self.bearings = list(getattr(model, "bearings", []))

    @property
    def nModes(self):
        """Number of fixed-interface modes N."""
        return self.basis.nModes

    @property
    def isSpeedDependent(self):
        """True if the full model's matrices depend on the speed."""
        return bool(getattr(self.model, "isSpeedDependent", False))

    def HasNode(self, node):
        """True if FE ``node`` is a station node (has physical coordinates here)."""
        return int(node) in self._rank

    def NodeDofs(self, node):
        """Reduced indices of [x, y, thetaX, thetaY] of station node ``node`` (FE numbering), or of
        [x, y] if its slopes are not kept (``slopeNodes``)."""
        if not isinstance(node, (int, np.integer)) or int(node) not in self._rank:
            raise InputError(f"ReducedRotorModel.NodeDofs: node = {node!r}: not a station node; "
                             f"station nodes are {self.stationNodes}")
        return self._dofs[int(node)].copy()

    def _Project(self, A):
        T = self.basis.T
        return sp.csr_matrix(T.T @ (sp.csr_matrix(A) @ T))

    def Matrices(self, speed=0.0):
        """SystemMatrices (sparse CSR, reduced) at ``speed`` (rad/s): T^T (M, K, C, G) T."""
        s = self.model.Matrices(speed)
        return SystemMatrices(*(self._Project(A) for A in (s.M, s.K, s.C, s.G)))

    def BearingMatrices(self, speed=0.0):
        """(K_b, C_b) of the full model's bearings, projected (sparse CSR, reduced)."""
        Kb, Cb = self.model.BearingMatrices(speed)
        return self._Project(Kb), self._Project(Cb)

    def UnbalanceForce(self, speed):
        """Complex unbalance force T^T f (reduced coordinates, N)."""
        f = np.asarray(self.model.UnbalanceForce(speed), dtype=complex)
        return self.basis.T.T @ f

    def Expand(self, qr):
        """Full-model coordinates T qr of reduced coordinates ``qr`` (last axis or vector)."""
        return self.basis.T @ np.asarray(qr)

    def Project(self, q):
        """Reduced coordinates of full-model coordinates q: the M-orthogonal projection onto the basis
        (exact for q in the basis; boundary values are kept only approximately otherwise)."""
        M = sp.csr_matrix(self.model.Matrices(0.0).M)
        T = self.basis.T
        Mr = (T.T @ (M @ T)).toarray()
        return np.linalg.solve(Mr, T.T @ (M @ np.asarray(q)))

    def ErrorEstimate(self, count=6):
        """ReductionErrorEstimate of the ``count`` lowest undamped non-rotating modes (module docstring)."""
        count = CheckInteger("count", count, low=1, high=self.ndof, where="ReducedRotorModel.ErrorEstimate")
        full = self.model.Matrices(0.0)
        M = _Symmetric(full.M)
        # a small shift keeps K regular for a rotor free on connector bearings (rigid modes)
        K = (_Symmetric(full.K) + ESTIMATE_SHIFT * M).tocsr()
        T = self.basis.T
        lam, Y = sla.eigh((T.T @ (K @ T)).toarray(), (T.T @ (M @ T)).toarray())
        lu = spl.splu(K.tocsc())
        lamNext = self.basis.firstNeglectedFrequency ** 2 + ESTIMATE_SHIFT
        bound, est = [], []
        for j in range(count):
            x = T @ Y[:, j]
            r = K @ x - lam[j] * (M @ x)
            eta = float(np.sqrt(max(r @ lu.solve(r), 0.0) / (x @ (K @ x))))
            bound.append(eta)
            # the error comes from the dropped modes: their gap, not that of a near-equal x/y pair
            gap = 1.0 - lam[j] / lamNext
            est.append(eta ** 2 / gap if gap > 0 else np.inf)
        return ReductionErrorEstimate(frequencies=np.sqrt(np.maximum(lam[:count] - ESTIMATE_SHIFT, 0.0)) / (2 * np.pi),
                                      relativeBound=np.array(bound), relativeEstimate=np.array(est))
