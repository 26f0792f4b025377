"""Steady compressible Reynolds equation with injection: residual, analytic Jacobian, Newton, forces.

Dimensionless form (P = p/p_a, H = h/C, zeta = z/R), see docs/gas_bearing.md:

    d/dtheta(P H^3 dP/dtheta) + d/dzeta(P H^3 dP/dzeta) - Lambda d(PH)/dtheta + Gamma P (P_s - P) = 0

Finite volumes with the diffusive fluxes written in P^2, so that they are linear in P^2 and exactly
conservative. The Couette flux uses the face value P_f = w P_left + (1-w) P_right:

* "auto" (the default): central (w = 1/2, second order), and the solution is checked for the
  node-to-node oscillation that central convection produces when it is under-resolved (then
  :class:`~exurotor.errors.NumericalError`, never a silently wrong field). Measured against
  grid-converged solutions, it stays monotone and within 0.5 % in load and 0.25 deg in attitude for
  L/D in [0.5, 2], eps <= 0.8, Lambda <= 100 on the default grid (docs/gas_bearing.md);
* "central": the same without the check;
* "hybrid": upwind only on faces whose cell Peclet number Lambda dtheta / H_f^2 exceeds 2 (the
  criterion ignores that P H, not P, is convected, so it upwinds far too early: errors of a few
  percent and ~2 deg at Lambda >= 10 on 72 x 24);
* "upwind": first-order upwind everywhere.

Newton on P with the analytic sparse Jacobian and a step limiter that keeps P > 0, plus
backtracking on the residual norm.
"""

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..checks import CheckChoice, CheckFinite, CheckInteger, CheckPositive
from ..errors import ConvergenceError, InputError, NumericalError
from .geometry import GasBearing
from .grid import FilmGrid, Grid

__all__ = ["StaticSolution", "SolveStatic", "EquilibriumPosition", "EquilibriumResult", "StaticStiffness",
           "FilmGridFor", "SCHEMES", "OscillationCount", "DefaultGrid"]

#: Couette face-value schemes (module docstring); "auto" is the default
SCHEMES = ("auto", "central", "hybrid", "upwind")

_FILMGRID_CACHE = {}
SUPERLU_ORDERING = "MMD_AT_PLUS_A"  # fastest SuperLU ordering on these periodic 5-point matrices (measured)


def DefaultGrid(bearing):
    """The solver's default grid: 72 x 24, axially clustered (0.7) toward the ends for a self-acting
    bearing (its end boundary layers), uniform for an injection-fed one (its mid-length orifices).

    Example:
        >>> from exurotor.reynolds.geometry import GasBearing
        >>> DefaultGrid(GasBearing(radius=0.02, length=0.04, clearance=25e-6))
        Grid(nTheta=72, nZ=24, clustering=0.7)
    """
    return Grid(72, 24, 0.0 if bearing.injectors else 0.7)


def FilmGridFor(bearing, grid):
    """FilmGrid of (bearing, grid), reused while the same bearing object and grid are used."""
    key = (id(bearing), grid)
    fg = _FILMGRID_CACHE.get(key)
    if fg is None or fg[0] is not bearing:
        if len(_FILMGRID_CACHE) > 16:
            _FILMGRID_CACHE.clear()
        fg = (bearing, FilmGrid(bearing, grid))
        _FILMGRID_CACHE[key] = fg
    return fg[1]


class FilmOperator:
    """Discrete residual R(P), Jacobian dR/dP and dR/dx_j (x_j = X_J/C, Y_J/C) of one operating point.

    Args:
        bearing: :class:`GasBearing`.
        fg: :class:`FilmGrid`.
        bearingNumber: Lambda.
        x, y: journal position / C.
        gaps: injector gaps (m).
        scheme: one of :data:`SCHEMES`.
    """

    def __init__(self, bearing, fg, bearingNumber, x, y, gaps, scheme="auto"):
        self.bearing, self.fg = bearing, fg
        self.lam = float(bearingNumber)
        self.x, self.y = float(x), float(y)
        self.ps = bearing.gas.supplyRatio
        self.hFace = 1.0 - self.x * fg.faceCos - self.y * fg.faceSin
        self.hNode = 1.0 - self.x * fg.nodeCos - self.y * fg.nodeSin
        if np.min(self.hFace) <= 0 or np.min(self.hNode) <= 0:
            raise InputError(f"position (x, y) = ({x:g}, {y:g}) C: film thickness <= 0 (eccentricity ratio must be < 1)")
        h3 = self.hFace ** 3
        self.A = fg.faceCoef * h3 / (2.0 * fg.faceSpacing)
        self.B = np.where(fg.isTheta, fg.faceCoef * self.lam * self.hFace, 0.0)
        # derivatives of A, B with respect to x and y (dH/dx = -cos, dH/dy = -sin)
        d3 = fg.faceCoef * 3.0 * self.hFace ** 2 / (2.0 * fg.faceSpacing)
        self.Ax, self.Ay = -d3 * fg.faceCos, -d3 * fg.faceSin
        bl = np.where(fg.isTheta, fg.faceCoef * self.lam, 0.0)
        self.Bx, self.By = -bl * fg.faceCos, -bl * fg.faceSin
        wUp = 1.0 if self.lam >= 0 else 0.0
        if scheme in ("auto", "central"):
            w = np.full(self.hFace.size, 0.5)
        elif scheme == "upwind":
            w = np.full(self.hFace.size, wUp)
        else:
            pe = abs(self.lam) * fg.faceSpacing / self.hFace ** 2
            w = np.where(pe > 2.0, wUp, 0.5)
        self.w = w
        self.SetGaps(gaps)
        ua, ub = fg.unknownIndex[fg.faceA], fg.unknownIndex[fg.faceB]
        rows = np.concatenate([ua, ua, ub, ub])
        cols = np.concatenate([ua, ub, ua, ub])
        self._mask = (rows >= 0) & (cols >= 0)
        n = fg.grid.nUnknowns
        diag = np.arange(n)
        self._rows = np.concatenate([rows[self._mask], diag])
        self._cols = np.concatenate([cols[self._mask], diag])
        self.n = n

    def SetGaps(self, gaps):
        fg = self.fg
        self.gaps = np.asarray(gaps, dtype=float)
        nCells = fg.nZ * fg.nT
        if len(self.bearing.injectors):
            self.gammaK = self.bearing.SourceStrengths(self.gaps)
            self.gammaPer = fg.gammaWeights.reshape(len(self.gammaK), nCells) * self.gammaK[:, None]
            self.gamma = self.gammaPer.sum(axis=0)
        else:
            self.gammaK = np.zeros(0)
            self.gammaPer = np.zeros((0, nCells))
            self.gamma = np.zeros(nCells)

    def Full(self, pInt):
        """Full nodal field (ends = 1) from the interior unknowns."""
        fg = self.fg
        p = np.ones(fg.nZ * fg.nT, dtype=np.result_type(pInt, float))
        p[fg.interior] = pInt
        return p

    def Flux(self, p):
        fg = self.fg
        pa, pb = p[fg.faceA], p[fg.faceB]
        return self.A * (pb * pb - pa * pa) - self.B * (self.w * pa + (1.0 - self.w) * pb)

    def Residual(self, pInt):
        fg = self.fg
        p = self.Full(pInt)
        phi = self.Flux(p)
        n = fg.nZ * fg.nT
        r = np.bincount(fg.faceA, phi, n) - np.bincount(fg.faceB, phi, n) + self.gamma * p * (self.ps - p)
        return r[fg.interior]

    def Jacobian(self, pInt):
        fg = self.fg
        p = self.Full(pInt)
        pa, pb = p[fg.faceA], p[fg.faceB]
        da = -2.0 * self.A * pa - self.B * self.w
        db = 2.0 * self.A * pb - self.B * (1.0 - self.w)
        data = np.concatenate([da, db, -da, -db])[self._mask]
        src = (self.gamma * (self.ps - 2.0 * p))[fg.interior]
        data = np.concatenate([data, src])
        return sp.csc_matrix((data, (self._rows, self._cols)), shape=(self.n, self.n))

    def AerostaticStart(self):
        """Interior start field above the solution: sqrt(Q), L(Q) + (Gamma/2)(P_s^2 - Q) = 0.

        Since P (P_s - P) <= (P_s^2 - P^2)/2, the comparison principle makes this Q an upper bound
        of P^2 for the aerostatic problem; Newton on the concave source then approaches the physical
        root from above instead of falling into the spurious root with P < 0 at the orifices.
        """
        fg = self.fg
        ua, ub = fg.unknownIndex[fg.faceA], fg.unknownIndex[fg.faceB]
        rows = np.concatenate([ua, ua, ub, ub])
        cols = np.concatenate([ua, ub, ua, ub])
        data = np.concatenate([-self.A, self.A, self.A, -self.A])
        m = (rows >= 0) & (cols >= 0)
        g = self.gamma[fg.interior]
        L = sp.csc_matrix((np.concatenate([data[m], -0.5 * g]),
                           (np.concatenate([rows[m], np.arange(self.n)]), np.concatenate([cols[m], np.arange(self.n)]))),
                          shape=(self.n, self.n))
        q = np.ones(fg.nZ * fg.nT)
        q[fg.interior] = 0.0
        phi = self.A * (q[fg.faceB] - q[fg.faceA])
        n = fg.nZ * fg.nT
        r0 = (np.bincount(fg.faceA, phi, n) - np.bincount(fg.faceB, phi, n))[fg.interior] + 0.5 * g * self.ps ** 2
        Q = spla.splu(L, permc_spec=SUPERLU_ORDERING).solve(-r0)
        return np.sqrt(np.maximum(Q, 1.0))

    def PositionDerivatives(self, pInt):
        """dR/dx and dR/dy at fixed P (columns of the displacement right-hand sides)."""
        fg = self.fg
        p = self.Full(pInt)
        pa, pb = p[fg.faceA], p[fg.faceB]
        d2 = pb * pb - pa * pa
        pf = self.w * pa + (1.0 - self.w) * pb
        n = fg.nZ * fg.nT
        out = []
        for Ad, Bd in ((self.Ax, self.Bx), (self.Ay, self.By)):
            phi = Ad * d2 - Bd * pf
            r = np.bincount(fg.faceA, phi, n) - np.bincount(fg.faceB, phi, n)
            out.append(r[fg.interior])
        return np.column_stack(out)

    def Leakage(self, p):
        """Dimensionless mass outflow through the two ends (bottom, top)."""
        fg = self.fg
        phi = self.Flux(p)
        return float(np.sum(phi[fg.bottomFaces])), float(-np.sum(phi[fg.topFaces]))

    def Injection(self, p):
        """Dimensionless mass inflow of each injector."""
        s = p * (self.ps - p)
        return self.gammaPer @ s


@dataclass
class StaticSolution:
    """Result of :func:`SolveStatic`.

    Attributes:
        pressure: (nZ, nTheta) dimensionless P = p/p_a (rows: zeta, columns: theta).
        theta (nTheta,) rad, z (nZ,) m: node coordinates.
        force: film force on the journal (Fx, Fy) (N).
        loadCapacity: |F| (N); loadCapacityBar: |F|/(p_a L D).
        attitudeAngle: angle between the load line (-F) and the line of centres (deg, in [0, 180]);
            nan for the centred journal.
        position: (X_J, Y_J) (m); eccentricityRatio: |(X_J, Y_J)|/C.
        bearingNumber: Lambda; speed: Omega (rad/s).
        massFlowInjected, massFlowLeaked: (kg/s); injectorMassFlows: (kg/s) per injector;
            massBalanceError: |in - out| / max(in, out) (or absolute when both are 0).
        iterations, residualHistory: Newton record.
    """
    bearing: GasBearing
    grid: Grid
    speed: float
    bearingNumber: float
    position: tuple
    inputs: np.ndarray
    gaps: np.ndarray
    pressure: np.ndarray
    theta: np.ndarray
    z: np.ndarray
    force: np.ndarray
    iterations: int
    residualHistory: list
    massFlowInjected: float
    massFlowLeaked: float
    injectorMassFlows: np.ndarray
    scheme: str
    operator: object = field(repr=False, default=None)
    jacobian: object = field(repr=False, default=None)

    @property
    def pressurePa(self):
        """Absolute pressure field (Pa)."""
        return self.pressure * self.bearing.gas.ambientPressure

    @property
    def loadCapacity(self):
        return float(np.hypot(*self.force))

    @property
    def loadCapacityBar(self):
        return self.loadCapacity / self.bearing.forceScale

    @property
    def eccentricityRatio(self):
        return float(np.hypot(*self.position)) / self.bearing.clearance

    @property
    def attitudeAngle(self):
        e = np.asarray(self.position, float)
        w = -np.asarray(self.force, float)
        ne, nw = np.linalg.norm(e), np.linalg.norm(w)
        if ne == 0 or nw == 0:
            return float("nan")
        return math.degrees(math.acos(max(-1.0, min(1.0, float(e @ w) / (ne * nw)))))

    @property
    def massBalanceError(self):
        a, b = self.massFlowInjected, self.massFlowLeaked
        m = max(abs(a), abs(b))
        return abs(a - b) / m if m > 0 else abs(a - b)

    @property
    def ellipticInvariant(self):
        """max_j |sum_i H^3 (P^2 - 1) dtheta| over axial stations (Elrod-Burgdorfer; 0 for a plain bearing)."""
        op = self.operator
        h = op.hNode.reshape(op.fg.nZ, op.fg.nT)
        return float(np.max(np.abs((h ** 3 * (self.pressure ** 2 - 1.0)) @ op.fg.cvTheta)))


def OscillationCount(pressure, exclude=None):
    """Number of node-to-node wiggles of a pressure field (nZ, nTheta): places where three consecutive
    circumferential differences alternate in sign (two neighbouring extrema). A resolved field has none:
    its extrema (the film's maximum and minimum) are separated by monotone runs. ``exclude`` (nZ, nTheta
    bool) marks nodes not checked (an orifice footprint spread over a few cells has extrema of its own).

    Example:
        >>> th = np.linspace(0, 2 * np.pi, 72, endpoint=False)
        >>> OscillationCount(np.array([1 + 0.3 * np.cos(th)])), OscillationCount(np.array([1 + 0.01 * (-1.0) ** np.arange(72)]))
        (0, 72)
    """
    d = np.diff(np.asarray(pressure, float), axis=1, append=np.asarray(pressure, float)[:, :1])
    scale = np.max(np.abs(d)) if d.size else 0.0
    sgn = np.sign(np.where(np.abs(d) > max(1e-6 * scale, 1e-9), d, 0.0))   # round-off is not a wiggle
    a, b, c = sgn, np.roll(sgn, -1, axis=1), np.roll(sgn, -2, axis=1)
    hit = (a * b < 0) & (b * c < 0)
    if exclude is not None:
        ex = np.asarray(exclude, bool)
        near = ex | np.roll(ex, -1, axis=1) | np.roll(ex, -2, axis=1) | np.roll(ex, -3, axis=1)
        hit &= ~near
    return int(np.sum(hit))


def _ForceFromField(bearing, fg, p):
    pa = bearing.gas.ambientPressure
    q = fg.areaFlat * (p - 1.0)
    return -pa * bearing.radius ** 2 * np.array([q @ fg.nodeCos, q @ fg.nodeSin])


def _CheckPosition(bearing, position):
    if position is None:
        position = (0.0, 0.0)
    pos = np.asarray(position, dtype=float).reshape(-1)
    if pos.size != 2 or not np.all(np.isfinite(pos)):
        raise InputError(f"position = {position!r}: must be two finite numbers (X_J, Y_J) in m")
    eps = float(np.hypot(*pos)) / bearing.clearance
    if eps >= 1.0:
        raise InputError(f"position = {tuple(pos)} m: eccentricity ratio eps = {eps:.6g} must be < 1 "
                         f"(allowed range [0, 1); clearance C = {bearing.clearance:g} m)")
    return pos


def SolveStatic(bearing, position=(0.0, 0.0), speed=0.0, grid=None, inputs=None, scheme="auto", initial=None,
                tolerance=1e-10, maxIterations=60, bearingNumber=None):
    """Solve the steady compressible Reynolds equation (with injection) by Newton's method.

    Args:
        bearing: :class:`GasBearing`.
        position: journal centre (X_J, Y_J) in the fixed frame (m); |position| < C.
        speed: spin Omega (rad/s) about +z; the journal surface moves toward +theta.
        grid: :class:`Grid` (default :func:`DefaultGrid`: 72 x 24, clustered toward the ends without injection).
        inputs: actuator inputs u (length bearing.nInputs), default zeros.
        scheme: Couette face value (module docstring): 'auto' (central, checked for oscillation; the
            default), 'central', 'hybrid' or 'upwind'.
        initial: starting field (nZ, nTheta) P, e.g. a previous solution's pressure (warm start).
        tolerance: Newton step tolerance on max |dP|.
        maxIterations: Newton iterations before :class:`ConvergenceError`.
        bearingNumber: give Lambda directly instead of ``speed`` (then speed = Lambda-equivalent).

    Returns:
        :class:`StaticSolution`.

    Raises:
        InputError: eccentricity >= 1, bad grid/scheme/inputs.
        ConvergenceError: Newton did not converge (with the residual history).
        NumericalError: scheme 'auto' and the central solution oscillates (under-resolved convection).

    Example:
        >>> from exurotor.reynolds.geometry import GasBearing, Gas
        >>> b = GasBearing(radius=0.02, length=0.04, clearance=25e-6, gas=Gas())
        >>> s = SolveStatic(b, position=(0.0, -12.5e-6), bearingNumber=1.0, grid=Grid(36, 13))
        >>> s.eccentricityRatio
        0.5
    """
    if not isinstance(bearing, GasBearing):
        raise InputError(f"bearing = {bearing!r}: must be a GasBearing")
    pos = _CheckPosition(bearing, position)
    grid = grid or DefaultGrid(bearing)
    if not isinstance(grid, Grid):
        raise InputError(f"grid = {grid!r}: must be a Grid")
    CheckChoice("scheme", scheme, SCHEMES, "SolveStatic")
    CheckPositive("tolerance", tolerance, "SolveStatic")
    CheckInteger("maxIterations", maxIterations, low=1, where="SolveStatic")
    if bearingNumber is None:
        speed = CheckFinite("speed", speed, "SolveStatic")
        lam = bearing.BearingNumber(speed)
    else:
        lam = CheckFinite("bearingNumber", bearingNumber, "SolveStatic")
        speed = bearing.SpeedForBearingNumber(lam)
    u = np.zeros(bearing.nInputs) if inputs is None else np.asarray(inputs, dtype=float).reshape(-1)
    gaps = bearing.InjectorGaps(u)
    fg = FilmGridFor(bearing, grid)
    x, y = pos / bearing.clearance
    op = FilmOperator(bearing, fg, lam, x, y, gaps, scheme)
    if initial is not None:
        p0 = np.asarray(initial, dtype=float)
        if p0.shape != (fg.nZ, fg.nT):
            raise InputError(f"initial: shape {p0.shape}, expected (nZ, nTheta) = ({fg.nZ}, {fg.nT})")
        pInt = p0.ravel()[fg.interior].copy()
    elif len(bearing.injectors):
        pInt = op.AerostaticStart()
    else:
        pInt = np.ones(grid.nUnknowns)
        # bearing-number continuation (30, 100, 300, ...) for high Lambda from the ambient start
        lamK = 30.0
        while abs(lam) > 1.5 * lamK:
            opK = FilmOperator(bearing, fg, math.copysign(lamK, lam), x, y, gaps, scheme)
            pInt = _Newton(opK, pInt, 1e-6, maxIterations)[0]
            lamK *= math.sqrt(10.0)
    pInt, hist, it, jac = _Newton(op, pInt, tolerance, maxIterations)
    p = op.Full(pInt)
    # only where convection can make central wiggle (cell Peclet number > 2; never without rotation):
    # wiggles of an injection footprint spread over a few cells are not convective
    pe = float(np.max(abs(lam) * fg.faceSpacing[fg.isTheta] / op.hFace[fg.isTheta] ** 2))
    if scheme == "auto" and pe > 2.0:
        src = (op.gamma > 0).reshape(fg.nZ, fg.nT)
        src = src | np.roll(src, 1, axis=1) | np.roll(src, -1, axis=1)
        nOsc = OscillationCount(p.reshape(fg.nZ, fg.nT), exclude=src)
        if nOsc:
            raise NumericalError(f"SolveStatic: the central Couette scheme oscillates at {nOsc} nodes (bearing number "
                                 f"{lam:g}, largest cell Peclet number {pe:.3g} on grid {grid.nTheta} x {grid.nZ}): "
                                 "refine the grid, or choose scheme='upwind' (first order) knowingly")
    force = _ForceFromField(bearing, fg, p)
    m0 = bearing.MassFlowScale()
    inj = op.Injection(p) * m0
    leak = sum(op.Leakage(p)) * m0
    return StaticSolution(bearing=bearing, grid=grid, speed=float(speed), bearingNumber=lam,
                          position=(float(pos[0]), float(pos[1])), inputs=u, gaps=gaps,
                          pressure=p.reshape(fg.nZ, fg.nT), theta=fg.theta.copy(), z=fg.zeta * bearing.radius,
                          force=force, iterations=it, residualHistory=hist,
                          massFlowInjected=float(np.sum(inj)), massFlowLeaked=float(leak),
                          injectorMassFlows=inj, scheme=scheme, operator=op, jacobian=jac)


def _Newton(op, pInt, tol, maxIt):
    """Damped Newton; near convergence (step < 1e-2) the last factorisation is reused (chord steps)
    as long as each chord step cuts the residual at least tenfold, else it refactors."""
    hist = []
    r = op.Residual(pInt)
    rFirst = max(float(np.linalg.norm(r, np.inf)), 1e-300)
    lu, chord, lastStep, stalled = None, False, np.inf, 0
    for it in range(1, maxIt + 1):
        rn = float(np.linalg.norm(r, np.inf))
        hist.append(rn)
        if not math.isfinite(rn):
            raise ConvergenceError("Reynolds Newton: residual is not finite", hist)
        chord = lu is not None and lastStep < 1e-2
        if not chord:
            try:
                lu = spla.splu(op.Jacobian(pInt), permc_spec=SUPERLU_ORDERING)
            except RuntimeError as exc:
                raise ConvergenceError(f"Reynolds Newton: singular Jacobian ({exc})", hist) from None
        dp = lu.solve(-r)
        if not np.all(np.isfinite(dp)):
            raise ConvergenceError("Reynolds Newton: non-finite Newton step", hist)
        alpha = 1.0
        neg = dp < 0
        if np.any(neg):  # keep P > 0: at most 80 % of the way to zero
            alpha = min(1.0, 0.8 * float(np.min(pInt[neg] / -dp[neg])))
        r2norm = float(np.linalg.norm(r))
        if chord:
            rTry = op.Residual(pInt + dp)
            if np.linalg.norm(rTry) > 0.1 * r2norm and r2norm > 1e-13:   # chord too slow: refactor
                lu, lastStep = None, np.inf
                continue
            pTry, alpha = pInt + dp, 1.0
        else:
            while True:
                pTry = pInt + alpha * dp
                rTry = op.Residual(pTry)
                if np.linalg.norm(rTry) <= (1.0 - 1e-4 * alpha) * r2norm or alpha < 1e-3 or r2norm < 1e-13:
                    break
                alpha *= 0.5
        pInt, r = pTry, rTry
        step = alpha * float(np.max(np.abs(dp)))
        lastStep = step if alpha == 1.0 else np.inf
        rNew = float(np.linalg.norm(r, np.inf))
        # converged: a full step below tol, or the residual fell 1e-13 below the start with a small step
        if alpha == 1.0 and (step < tol * max(1.0, float(np.max(pInt))) or (rNew < 1e-13 * rFirst and step < 1e-6)):
            hist.append(rNew)
            return pInt, hist, it, op.Jacobian(pInt)
        # stalled at the round-off floor of the fluxes (graded grids, warm starts: the floor can lie above
        # 1e-13 of the first residual): three fresh Newton steps below 1e-6 that no longer reduce it
        faceA = getattr(op, "A", None)     # diffusive face coefficients (an operator without them: no stall test)
        floor = -1.0 if faceA is None else \
            1e3 * np.finfo(float).eps * float(np.max(np.abs(faceA))) * max(1.0, float(np.max(pInt))) ** 2
        stalled = stalled + 1 if (not chord and rNew >= 0.9 * rn and rn < floor
                                  and float(np.max(np.abs(dp))) < 1e-6) else 0
        if stalled >= 3:
            hist.append(rNew)
            return pInt, hist, it, op.Jacobian(pInt)
    hist.append(float(np.linalg.norm(r, np.inf)))
    raise ConvergenceError(f"Reynolds Newton did not converge in {maxIt} iterations (step tolerance {tol:g})", hist)


def StaticStiffness(solution):
    """Static (omega = 0) stiffness K_ij = -dF_i/dX_j (N/m) of a :class:`StaticSolution`.

    This is the zero-frequency Lund perturbation, i.e. the exact derivative of the discrete film force.

    Example:
        >>> from exurotor.reynolds.geometry import GasBearing, Gas
        >>> b = GasBearing(radius=0.02, length=0.04, clearance=25e-6, gas=Gas())
        >>> K = StaticStiffness(SolveStatic(b, bearingNumber=1.0, grid=Grid(36, 13)))
        >>> bool(K[0, 1] > 0 and K[1, 0] < 0)
        True
    """
    op = solution.operator
    pInt = solution.pressure.ravel()[op.fg.interior]
    rhs = -op.PositionDerivatives(pInt)
    pj = spla.splu(solution.jacobian, permc_spec=SUPERLU_ORDERING).solve(rhs)
    return IntegrateCoefficients(solution.bearing, op.fg, pj).real


def IntegrateCoefficients(bearing, fg, pj):
    """Z_ij = (p_a R^2 / C) sum area * P_j * n_i over interior nodes (N/m)."""
    a = fg.areaFlat[fg.interior]
    c = fg.nodeCos[fg.interior] * a
    s = fg.nodeSin[fg.interior] * a
    scale = bearing.gas.ambientPressure * bearing.radius ** 2 / bearing.clearance
    return scale * np.stack([c @ pj, s @ pj])


@dataclass
class EquilibriumResult:
    """Result of :func:`EquilibriumPosition`: the position (m), its static solution, iterations and history."""
    position: np.ndarray
    solution: StaticSolution
    iterations: int
    residualHistory: list

    @property
    def eccentricityRatio(self):
        return self.solution.eccentricityRatio

    @property
    def attitudeAngle(self):
        return self.solution.attitudeAngle


def EquilibriumPosition(bearing, load, speed=0.0, grid=None, inputs=None, scheme="auto", initialPosition=None,
                        tolerance=1e-9, maxIterations=40, bearingNumber=None):
    """Journal position where the film force balances a static load, by Newton in the fixed frame.

    Solves F(X) + W = 0 with the Jacobian -K(X) from the zero-frequency perturbation (no finite
    differences); steps are damped so that the eccentricity ratio stays below 0.95.

    Args:
        bearing: :class:`GasBearing`.
        load: external static load on the journal (W_x, W_y) (N), e.g. (0, -m g).
        speed, grid, inputs, scheme, bearingNumber: as in :func:`SolveStatic`.
        initialPosition: start (m), default 0.1 C along the load direction.
        tolerance: on |F + W| / (p_a L D).
        maxIterations: Newton iterations before :class:`ConvergenceError`.

    Returns:
        :class:`EquilibriumResult`.

    Example:
        >>> from exurotor.reynolds.geometry import GasBearing, Gas
        >>> b = GasBearing(radius=0.02, length=0.04, clearance=25e-6, gas=Gas())
        >>> r = EquilibriumPosition(b, load=(0.0, -50.0), bearingNumber=1.0, grid=Grid(36, 13))
        >>> bool(abs(r.solution.force[1] - 50.0) < 1e-6)
        True
    """
    w = np.asarray(load, dtype=float).reshape(-1)
    if w.size != 2 or not np.all(np.isfinite(w)):
        raise InputError(f"load = {load!r}: must be two finite numbers (W_x, W_y) in N")
    c = bearing.clearance
    if initialPosition is None:
        nw = np.linalg.norm(w)
        x = 0.1 * c * w / nw if nw > 0 else np.zeros(2)
    else:
        x = _CheckPosition(bearing, initialPosition).copy()
    scale = bearing.forceScale
    hist = []
    sol = None
    for it in range(1, maxIterations + 1):
        sol = SolveStatic(bearing, x, speed, grid, inputs, scheme, None if sol is None else sol.pressure,
                          bearingNumber=bearingNumber)
        r = sol.force + w
        rn = float(np.linalg.norm(r)) / scale
        hist.append(rn)
        if rn < tolerance:
            return EquilibriumResult(position=x, solution=sol, iterations=it, residualHistory=hist)
        K = StaticStiffness(sol)
        try:
            dx = np.linalg.solve(K, r)
        except np.linalg.LinAlgError:
            raise ConvergenceError("EquilibriumPosition: singular film stiffness", hist) from None
        alpha = 1.0
        while np.linalg.norm(x + alpha * dx) / c > 0.95 and alpha > 1e-6:  # damp: stay below 0.95 C
            alpha *= 0.5
        xn = x + alpha * dx
        x = xn
    raise ConvergenceError(f"EquilibriumPosition did not converge in {maxIterations} iterations "
                           f"(|F + W|/(p_a L D) tolerance {tolerance:g})", hist)
