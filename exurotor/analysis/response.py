"""Steady-state harmonic and unbalance response of a linear rotor (matrix path).

With ``q(t) = Re(Q e^{i w t})`` the equation ``M q'' + (C + speed*G) q' + K q = Re(F e^{i w t})``
becomes ``Z Q = F`` with the dynamic stiffness ``Z = K - w^2 M + i w (C + speed*G)``. For the
unbalance response ``w = speed`` at every speed of a grid.

The fast path solves Z exactly (no modal truncation): the union sparsity pattern of M, K, C, G is
reordered once (reverse Cuthill-McKee) to a narrow band, and every speed is one banded LU
solve with partial pivoting (LAPACK ``gbsv``) on a matrix filled straight from the stored
non-zeros. Sparse systems whose band is not narrow (e.g. bearings joining distant nodes) use a
sparse LU per speed, systems given as dense matrices a dense LU. ``method="dense"`` is the plain
dense reference (refused up front where it would not fit in memory, :mod:`exurotor.model.size`).

The model is asked for its matrices as little as needed: once if it is not speed dependent
(``system.isSpeedDependent`` False, or ``speedDependent=False``), and for a model with the
RotorModel split (``ConstantMatrices()`` + ``BearingMatrices(speed)``) only the bearing part per
speed. On the 72-DOF reference rotor 500 speeds take ~15-25 ms (about 7-10x faster than a dense
LU per speed) with ~0.5 MB of extra memory.
"""

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps

from ..checks import CheckChoice, CheckFinite, CheckInteger
from ..errors import InputError, NumericalError
from ..model.base import SystemMatrices
from ..model.size import CheckModelSize
from ..progress import Progress
from .sparselinalg import FactorSparse
from ..units import TWO_PI
from .resultio import LosslessResult
from .speedgrid import CheckSpeeds, CheckSystem, MatrixFeed

__all__ = ["UnbalanceResult", "UnbalanceResponse", "HarmonicResponse"]

#: seconds before a progress bar appears (short analyses stay silent)
_PROGRESS_DELAY = 2.0


@dataclass
class UnbalanceResult(LosslessResult):
    """Unbalance response over a speed grid at selected stations.

    Attributes:
        speeds: (nSpeeds,) rad/s.
        nodes: station indices (rows of ``system.lateralDofs``; for a RotorModel, node numbers).
        X, Y: complex amplitudes (nSpeeds, nNodes) in m, ``x(t) = Re(X e^{i speed t})``.
        info: solver details (method, bandwidths).
    """
    speeds: np.ndarray
    nodes: list
    X: np.ndarray
    Y: np.ndarray
    info: dict = field(default_factory=dict)

    @property
    def speedsRpm(self):
        return self.speeds * 60.0 / TWO_PI


    def _Col(self, node):
        try:
            return self.nodes.index(int(node))
        except (ValueError, TypeError):
            raise InputError(f"UnbalanceResult: node = {node!r}: not computed; available "
                             f"{self.nodes}") from None

    def ResponseX(self, node):
        """Complex X(speed) at a station (m)."""
        return self.X[:, self._Col(node)]

    def ResponseY(self, node):
        """Complex Y(speed) at a station (m)."""
        return self.Y[:, self._Col(node)]

    def AmplitudeX(self, node):
        """0-peak amplitude |X| (m)."""
        return np.abs(self.ResponseX(node))

    def AmplitudeY(self, node):
        """0-peak amplitude |Y| (m)."""
        return np.abs(self.ResponseY(node))

    def PhaseX(self, node):
        """Phase arg(X) in degrees, (-180, 180]: x(t) = |X| cos(speed t + phase)."""
        return np.degrees(np.angle(self.ResponseX(node)))

    def PhaseY(self, node):
        """Phase arg(Y) in degrees, (-180, 180]."""
        return np.degrees(np.angle(self.ResponseY(node)))

    def SemiAxes(self, node):
        """Orbit ellipse (major, minor) semi-axes (m) and whirl sign per speed.

        ``x + i y = a_f e^{i w t} + a_b e^{-i w t}`` with ``|a_f| = |X + iY|/2``,
        ``|a_b| = |X - iY|/2``; major = |a_f| + |a_b|, minor = ||a_f| - |a_b||.

        Returns:
            (major, minor, forward) arrays; forward is True where the orbit turns with the spin.
        """
        X, Y = self.ResponseX(node), self.ResponseY(node)
        af = 0.5 * np.abs(X + 1j * Y)
        ab = 0.5 * np.abs(X - 1j * Y)
        return af + ab, np.abs(af - ab), af >= ab

    def Orbit(self, node, speedIndex, nPoints=101):
        """x(t), y(t) over one revolution, t = k T/(nPoints-1), T = 2 pi/speed, k = 0..nPoints-1.

        Returns:
            (x, y) arrays (m); the first and last points coincide.
        """
        i = CheckInteger("speedIndex", speedIndex, low=-len(self.speeds), high=len(self.speeds) - 1,
                         where="UnbalanceResult.Orbit")
        nPoints = CheckInteger("nPoints", nPoints, low=3, where="UnbalanceResult.Orbit")
        c = self._Col(node)
        th = np.linspace(0.0, TWO_PI, nPoints)
        e = np.exp(1j * th)
        return (self.X[i, c] * e).real, (self.Y[i, c] * e).real

    def ToDict(self):
        """Plain-data form for JSON.

        Layout::

            {"speeds_rpm": [...],
             "<node>": {"amplitudeX_m": [...], "amplitudeY_m": [...],   # 0-peak
                        "phaseX_deg": [...], "phaseY_deg": [...]},
             ...}
        """
        out = {"speeds_rpm": [float(v) for v in self.speedsRpm]}
        for node in self.nodes:
            out[str(node)] = {"amplitudeX_m": [float(v) for v in self.AmplitudeX(node)],
                              "amplitudeY_m": [float(v) for v in self.AmplitudeY(node)],
                              "phaseX_deg": [float(v) for v in self.PhaseX(node)],
                              "phaseY_deg": [float(v) for v in self.PhaseY(node)]}
        return out


class _BandedSolver:
    """Z(w, speed) Q = F on a fixed union sparsity pattern, RCM-reordered, banded LU per solve."""

    def __init__(self, matrices, n):
        self.n = n
        pattern = sps.csr_matrix((n, n))
        for A in matrices:
            pattern = pattern + abs(sps.csr_matrix(A))
        pattern.data[:] = 1.0
        self.pattern = sps.csr_matrix(pattern)
        S = sps.csr_matrix(pattern + pattern.T + sps.eye(n))
        from scipy.sparse.csgraph import reverse_cuthill_mckee
        U = sps.coo_matrix(pattern)

        def Bandwidth(inv):
            d = inv[U.row] - inv[U.col]
            return int(max(0, d.max(initial=0))) + int(max(0, (-d).max(initial=0)))

        # keep the given order if RCM does not narrow the band
        natural = np.arange(n, dtype=np.int64)
        perm = np.asarray(reverse_cuthill_mckee(S, symmetric_mode=True), dtype=np.int64)
        inv = np.empty(n, dtype=np.int64)
        inv[perm] = natural
        if Bandwidth(natural) <= Bandwidth(inv):
            perm, inv = natural, natural
        self.perm, self.inv = perm, inv
        # union pattern in the reordered numbering, as sorted linear indices
        r, c = inv[U.row], inv[U.col]
        lin = np.unique(r * n + c)
        self.lin = lin
        r, c = lin // n, lin % n
        self.kl = int(max(0, (r - c).max(initial=0)))
        self.ku = int(max(0, (c - r).max(initial=0)))
        self.nrow = 2 * self.kl + self.ku + 1
        # position of each pattern entry in the Fortran-ordered (nrow, n) band array
        self.flat = (self.kl + self.ku + r - c) + self.nrow * c
        self._posCache = {}
        self.gbsv = sla.get_lapack_funcs("gbsv", dtype=np.complex128)

    @property
    def isNarrow(self):
        """Banded LU (~ n kl (kl+ku) flops) clearly cheaper than dense LU (~ n^3/3)."""
        return 12 * self.kl * (self.kl + self.ku + 1) < self.n * self.n

    def Values(self, A):
        """Entries of A on the union pattern (raises KeyError if A has entries outside it)."""
        if not (sps.issparse(A) and A.format == "csr"):
            A = sps.csr_matrix(A)
        key = (A.indptr.tobytes(), A.indices.tobytes())
        hit = self._posCache.get(key)
        if hit is None:
            row = np.repeat(np.arange(self.n), np.diff(A.indptr))
            li = self.inv[row] * self.n + self.inv[A.indices]
            pos = np.searchsorted(self.lin, li)
            pos = np.minimum(pos, len(self.lin) - 1)
            if not np.array_equal(self.lin[pos], li):
                raise KeyError("pattern changed")
            unique = len(np.unique(pos)) == len(pos)
            hit = (pos, unique)
            if len(self._posCache) > 16:
                self._posCache = {}
            self._posCache[key] = hit
        pos, unique = hit
        v = np.zeros(len(self.lin))
        if unique:
            v[pos] = A.data
        else:
            np.add.at(v, pos, A.data)   # duplicate entries of a non-canonical matrix add up
        return v

    def Solve(self, values, F):
        ab = np.zeros((self.nrow, self.n), dtype=np.complex128, order="F")
        ab.T.flat[self.flat] = values  # Fortran order: flat index = row + nrow*col
        b = F[self.perm].astype(np.complex128)
        _, _, x, info = self.gbsv(self.kl, self.ku, ab, b, overwrite_ab=1, overwrite_b=1)
        if info != 0:
            raise NumericalError(f"dynamic stiffness matrix is singular (LAPACK gbsv info={info}): "
                                 f"undamped resonance at this speed?")
        return x[self.inv]


def _PatternValues(solver, base, feed, speed):
    """(M, K, C, G) values on the solver's pattern at this speed: constant part plus bearings.

    Raises KeyError if a coefficient lies outside the pattern (see :meth:`_BandedSolver.Values`).
    """
    vm, vk, vc, vg = (b.copy() for b in base)
    if feed.varies:
        Kv, Cv = feed.VariableParts(speed)
        vk += solver.Values(Kv)
        vc += solver.Values(Cv)
    return vm, vk, vc, vg


def DynamicStiffness(mats, w, speed):
    """Dense dynamic stiffness K - w^2 M + i w (C + speed G)."""
    d = mats.Dense()
    return d.K - w * w * d.M + 1j * w * (d.C + speed * d.G)


def _SparseSolve(mats, w, speed, F):
    """Sparse LU solve of the dynamic stiffness K - w^2 M + i w (C + speed G)."""
    Z = mats.K - (w * w) * mats.M + 1j * w * (mats.C + speed * mats.G)
    try:
        return FactorSparse(Z.tocsc(), "dynamic stiffness").Solve(F)
    except NumericalError as e:
        raise NumericalError(f"{e}: undamped resonance at this speed?") from None


def SolveDense(Z, F):
    try:
        x = sla.solve(Z, F, check_finite=False)
    except sla.LinAlgError:
        raise NumericalError("dynamic stiffness matrix is singular: undamped resonance?") from None
    if not np.all(np.isfinite(x)):
        raise NumericalError("response is not finite: dynamic stiffness (nearly) singular")
    return x


def UnbalanceResponse(system, speeds, nodes=None, method="fast", speedDependent=None):
    """Synchronous unbalance response at each speed of a grid.

    Solves ``(K - w^2 M + i w (C + w G)) Q = F(w)`` with ``w = speed`` and
    ``F = system.UnbalanceForce(speed)``, and keeps the (x, y) coordinates of the stations.

    Args:
        system: a LinearRotorSystem.
        speeds: spin speeds (rad/s).
        nodes: station indices (rows of ``system.lateralDofs``; RotorModel: node numbers), or
            None for all stations.
        method: "fast" (exact banded/sparse solve, see module docstring) or "dense" (reference).
        speedDependent: False if ``system.Matrices`` does not depend on the speed (evaluated
            once); default: ``system.isSpeedDependent`` if the system has it, else True.

    Returns:
        :class:`UnbalanceResult`.

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1e6, cxx=50.0, cyy=50.0),
        ...      LinearBearing(axialPosition=0.2, kxx=1e6, kyy=1e6, cxx=50.0, cyy=50.0)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=b,
        ...                     unbalanceMagnitude=1e-4)
        >>> res = UnbalanceResponse(r, [100.0, 2000.0])
        >>> round(float(res.AmplitudeX(0)[-1]) / 1e-5, 2)   # far above critical: ~ U/m = 1e-5 m
        1.05
    """
    w = "UnbalanceResponse"
    n = CheckSystem(system, w, needForce=True)
    speeds = CheckSpeeds(speeds, w)
    method = CheckChoice("method", method, ("fast", "dense"), where=w)
    ld = np.asarray(system.lateralDofs, dtype=int).reshape(-1, 2)
    if nodes is None:
        nodes = list(range(len(ld)))
    else:
        nodes = [CheckInteger(f"nodes[{i}]", v, low=0, high=len(ld) - 1, where=w)
                 for i, v in enumerate(np.atleast_1d(nodes).tolist())]
    if speedDependent is None:
        speedDependent = bool(getattr(system, "isSpeedDependent", True))
    dofs = ld[nodes]
    nS = len(speeds)
    X = np.empty((nS, len(nodes)), dtype=complex)
    Y = np.empty((nS, len(nodes)), dtype=complex)
    info = {"method": method}
    CheckModelSize(n, "unbalance", where=w, nSpeeds=nS, dense=method == "dense")
    feed = MatrixFeed(system, speedDependent, speeds[0])

    solver = None
    if method == "fast" and feed.sparse:
        solver = _BandedSolver(feed.PatternMatrices(speeds[0]), n)
        if solver.isNarrow:
            info.update({"solver": "banded", "kl": solver.kl, "ku": solver.ku})
        else:
            solver = None
    if method == "fast" and solver is None:
        info["solver"] = "sparse-lu" if feed.sparse else "dense-lu"
    base = None
    # the bar appears only if the sweep takes more than a few seconds
    bar = Progress(total=nS, desc="unbalance response: speeds", delay=_PROGRESS_DELAY)
    for i, s in enumerate(speeds):
        F = np.asarray(system.UnbalanceForce(s), dtype=complex)
        if F.shape != (n,):
            raise InputError(f"{w}: system.UnbalanceForce({s:g}) has shape {F.shape}: must be ({n},)")
        q = None
        if solver is not None:
            try:
                if base is None:
                    base = [solver.Values(A) for A in feed.const]
                vm, vk, vc, vg = _PatternValues(solver, base, feed, s)
            except KeyError:
                # a coefficient appeared outside the pattern seen so far: widen the pattern
                # (or go dense if the band is no longer narrow) and redo this speed
                solver = _BandedSolver([solver.pattern] + feed.PatternMatrices(s), n)
                base = None
                if solver.isNarrow:
                    info.update({"kl": solver.kl, "ku": solver.ku})
                    base = [solver.Values(A) for A in feed.const]
                    vm, vk, vc, vg = _PatternValues(solver, base, feed, s)
                else:
                    solver = None
                    info["solver"] = "sparse-lu"
            if solver is not None:
                z = vk - s * s * vm + 1j * s * (vc + s * vg)
                q = solver.Solve(z, F)
        if q is None and method == "fast" and feed.sparse:
            q = _SparseSolve(feed.Full(s), s, s, F)
        elif q is None:
            q = SolveDense(DynamicStiffness(feed.Full(s), s, s), F)
        X[i] = q[dofs[:, 0]]
        Y[i] = q[dofs[:, 1]]
        bar.update(1)
    bar.close()
    if not (np.all(np.isfinite(X)) and np.all(np.isfinite(Y))):
        raise NumericalError(f"{w}: response is not finite (undamped resonance on the grid?)")
    return UnbalanceResult(speeds, nodes, X, Y, info)


def HarmonicResponse(system, speed, force, frequency, extraDamping=None):
    """Steady response to a harmonic force ``f(t) = Re(F e^{i w t})`` at a given spin speed.

    Args:
        system: a LinearRotorSystem.
        speed: spin speed (rad/s) (enters C + speed*G and speed-dependent bearings).
        force: complex amplitude vector F (ndof,) in N (N m on rotations).
        frequency: excitation frequency w (rad/s).
        extraDamping: optional (ndof x ndof) damping matrix added to C (N s/m ...), e.g. a passive damper.

    Returns:
        complex amplitude vector Q (ndof,), ``q(t) = Re(Q e^{i w t})``.

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=0.0, kxx=1e6, kyy=1e6)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025,
        ...                     bearings=b + [LinearBearing(axialPosition=0.5, kxx=1e6, kyy=1e6)])
        >>> q = HarmonicResponse(r, 0.0, [1.0, 0, 0, 0], 0.0)   # static
        >>> q.shape
        (4,)
    """
    w = "HarmonicResponse"
    n = CheckSystem(system, w)
    speed = CheckFinite("speed", speed, where=w)
    om = CheckFinite("frequency", frequency, where=w)
    F = np.asarray(force, dtype=complex)
    if F.shape != (n,) or not np.all(np.isfinite(F)):
        raise InputError(f"{w}: force has shape {F.shape}: must be finite with shape ({n},)")
    mats = system.Matrices(speed)
    if extraDamping is not None:   # a dense addition: the system is solved dense
        d, D = mats.Dense(), np.asarray(extraDamping.toarray() if sps.issparse(extraDamping) else extraDamping,
                                        dtype=float)
        if D.shape != (n, n):
            raise InputError(f"{w}: extraDamping has shape {D.shape}: must be ({n}, {n})")
        mats = SystemMatrices(d.M, d.K, d.C + D, d.G)
    if all(sps.issparse(getattr(mats, k)) for k in ("M", "K", "C", "G")) and n > 200:
        CheckModelSize(n, "harmonic", where=w)
        return _SparseSolve(mats, om, speed, F)
    CheckModelSize(n, "harmonic", where=w, dense=True)
    return SolveDense(DynamicStiffness(mats, om, speed), F)
