"""Transient compressible Reynolds equation with injection: the gas film stepped in time with the journal.

Dimensionless form (P = p/p_a, H = h/C, zeta = z/R, t in s), docs/transient_film.md:

    d/dtheta(P H^3 dP/dtheta) + d/dzeta(P H^3 dP/dzeta) - Lambda d(PH)/dtheta + Gamma P (P_s - P)
        = sigma_1 d(PH)/dt,        sigma_1 = 12 mu R^2 / (p_a C^2)  (s)

on the finite volumes of the static solver (:class:`~exurotor.reynolds.static.FilmOperator`: the
same fluxes, Couette schemes and injector footprints), so that its steady state is the static
solution on the same grid and its linearisation is the Lund perturbation of
:mod:`~exurotor.reynolds.perturbation`. Per control volume of area A (the residual R of the static
solver)::

    sigma_1 A (H dP/dt + P dH/dt) = R(P; X, Omega, gaps),   H = 1 - (X cos + Y sin)/C,
                                                            dH/dt = -(X' cos + Y' sin)/C

with the film thickness from the journal position and its rate from the journal velocity.

Time integration (one implicit step per :meth:`TransientFilm.Advance`): the rate is written
dP/dt = alpha P - beta with

* "trapezoidal" (the default): alpha = 2/dt, beta = 2 P_n/dt + (dP/dt)_n (Crank-Nicolson; second
  order, A-stable, no numerical damping: a harmonic motion sees the film impedance at the
  frequency 2 tan(w dt/2)/dt, a pure frequency shift);
* "bdf2": variable-step BDF2 (second order, L-stable, numerically dissipative),

and the nonlinear step equation is solved by a modified Newton method with stored sparse LU
factorisations of the step Jacobian, kept at the journal positions where they were made and
renewed only when Newton converges slowly (docs/transient_film.md, "Newton and the Jacobian reuse
policy").
"""

import math

import numpy as np
import scipy.sparse.linalg as spla

from ..checks import CheckChoice, CheckFinite, CheckInteger, CheckPositive
from ..errors import ConvergenceError, InputError, NumericalError
from .geometry import GasBearing
from .grid import Grid
from .static import SCHEMES, SUPERLU_ORDERING, DefaultGrid, FilmGridFor, SolveStatic
from .transientoperator import FastFilmOperator
from .transientsensitivity import KeptSensitivities

__all__ = ["TransientFilm", "TIME_SCHEMES", "CoarseGrid"]

#: implicit time schemes of :class:`TransientFilm` (module docstring); "trapezoidal" is the default
TIME_SCHEMES = ("trapezoidal", "bdf2")


def CoarseGrid(bearing):
    """The coarse preset for quick runs: 36 x 12 with the clustering of :func:`DefaultGrid`.

    Example:
        >>> from exurotor.reynolds.geometry import GasBearing
        >>> CoarseGrid(GasBearing(radius=0.02, length=0.04, clearance=25e-6))
        Grid(nTheta=36, nZ=12, clustering=0.7)
    """
    return Grid(36, 12, DefaultGrid(bearing).clustering)


class TransientFilm:
    """The gas film of one bearing, stepped in time with the journal motion.

    Args:
        bearing: :class:`~exurotor.reynolds.geometry.GasBearing`.
        grid: :class:`~exurotor.reynolds.grid.Grid`, None (:func:`DefaultGrid`, 72 x 24) or "coarse"
            (:func:`CoarseGrid`, 36 x 12).
        scheme: Couette face value of the static solver (:data:`~exurotor.reynolds.static.SCHEMES`).
        timeScheme: "trapezoidal" (default) or "bdf2" (:data:`TIME_SCHEMES`).
        tolerance: Newton tolerance on the estimated error of P (relative to max P).
        maxIterations: Newton iterations per step before :class:`ConvergenceError`.

    Attributes:
        force: film force on the journal (Fx, Fy) at :attr:`time` (N), docs/conventions.md.
        pressure: P = p/p_a at :attr:`time`, (nZ, nTheta) array (rows zeta, columns theta).
        time: time of the stored state (s), 0 at :meth:`Start`.
        position, velocity: journal position (m) and velocity (m/s) of the stored state.
        eccentricityRatio: |position| / C.
        stats: counters: steps (since Start); evaluations (calls of Advance), iterations (Newton),
            factorisations, sensitivityRefinements, sensitivitySolves (back-substitutions of the
            refinements), linearCommits (:meth:`CommitLinearised` without Newton), cumulative.

    Example:
        >>> from exurotor.reynolds.geometry import GasBearing
        >>> film = TransientFilm(GasBearing(radius=0.02, length=0.04, clearance=25e-6), grid="coarse")
        >>> f0 = film.Start((0.0, -5e-6), speed=2000.0)
        >>> f1 = film.Advance(1e-5, (0.0, -5e-6), (0.0, 0.0), 2000.0)
        >>> bool(abs(f1[1] - f0[1]) < 1e-6 * abs(f0[1]))
        True
    """

    #: refactor at once when a Newton iteration reduces the residual by less than this factor
    CONTRACTION_LIMIT = 0.5
    #: refactor when a factorisation has cost this many Newton iterations beyond one per step (about the
    #: cost of a factorisation in back-substitutions and residuals, measured on 72 x 24)
    EXCESS_ITERATIONS = 20
    #: factorisations kept (at different journal positions); the nearest to the journal is used
    CACHE_SIZE = 16

    def __init__(self, bearing, grid=None, scheme="auto", timeScheme="trapezoidal", tolerance=1e-6,
                 maxIterations=25):
        if not isinstance(bearing, GasBearing):
            raise InputError(f"TransientFilm: bearing = {bearing!r}: must be a GasBearing")
        if grid is None:
            grid = DefaultGrid(bearing)
        elif isinstance(grid, str) and grid == "coarse":
            grid = CoarseGrid(bearing)
        if not isinstance(grid, Grid):
            raise InputError(f"TransientFilm: grid = {grid!r}: must be a Grid, None (72 x 24) or 'coarse' (36 x 12)")
        CheckChoice("scheme", scheme, SCHEMES, "TransientFilm")
        CheckChoice("timeScheme", timeScheme, TIME_SCHEMES, "TransientFilm")
        self.tolerance = CheckPositive("tolerance", tolerance, "TransientFilm")
        self.maxIterations = CheckInteger("maxIterations", maxIterations, low=1, where="TransientFilm")
        self.bearing, self.grid, self.scheme, self.timeScheme = bearing, grid, scheme, timeScheme
        self.fg = FilmGridFor(bearing, grid)
        fg = self.fg
        inter = fg.interior
        self._area = fg.areaFlat[inter]
        self._cos, self._sin = fg.nodeCos[inter], fg.nodeSin[inter]
        self._sigma1 = bearing.SqueezeNumber(1.0)                       # s
        self._forceScale = bearing.gas.ambientPressure * bearing.radius ** 2
        self._op = FastFilmOperator(bearing, self.fg, scheme)
        self._kept, self._forceRows = KeptSensitivities(), None
        self._nominalGaps = bearing.InjectorGaps()
        self._lu, self._active, self._cache = None, None, []
        self._last = None
        self._state = None
        self.stats = {"steps": 0, "evaluations": 0, "iterations": 0, "factorisations": 0, "sensitivitySolves": 0,
                      "sensitivityRefinements": 0, "linearCommits": 0}

    # --- state ------------------------------------------------------------------------------------
    @property
    def force(self):
        self._Started("force")
        return self._state["force"].copy()

    @property
    def pressure(self):
        self._Started("pressure")
        fg = self.fg
        p = np.ones(fg.nZ * fg.nT)
        p[fg.interior] = self._state["P"]
        return p.reshape(fg.nZ, fg.nT)

    @property
    def time(self):
        self._Started("time")
        return self._state["time"]

    @property
    def position(self):
        self._Started("position")
        return self._state["position"].copy()

    @property
    def velocity(self):
        self._Started("velocity")
        return self._state["velocity"].copy()

    @property
    def eccentricityRatio(self):
        self._Started("eccentricityRatio")
        return float(np.hypot(*self._state["position"])) / self.bearing.clearance

    def _Started(self, what):
        if self._state is None:
            raise InputError(f"TransientFilm.{what}: call Start(position, speed) first")

    # --- input checks -------------------------------------------------------------------------------
    def _Vector(self, name, value, where):
        if isinstance(value, np.ndarray) and value.shape == (2,) and value.dtype == float:
            v = value.copy()                                     # the common case, checked cheaply
        else:
            try:
                v = np.asarray(value, dtype=float).reshape(-1)
            except (TypeError, ValueError):
                v = np.zeros(0)
        if v.size != 2 or not (math.isfinite(v[0]) and math.isfinite(v[1])):
            raise InputError(f"TransientFilm.{where}: {name} = {value!r}: must be two finite numbers (x, y)")
        return v

    def _Gaps(self, gaps, where):
        b = self.bearing
        if gaps is None:
            return self._nominalGaps
        g = np.asarray(gaps, dtype=float).reshape(-1)
        if g.size != len(b.injectors):
            raise InputError(f"TransientFilm.{where}: gaps has {g.size} values: the bearing has "
                             f"{len(b.injectors)} injectors")
        for k, inj in enumerate(b.injectors):
            if not (math.isfinite(g[k]) and 0.0 < g[k] < inj.orificeDiameter / 2.0):
                raise InputError(f"TransientFilm.{where}: gaps[{k}] = {g[k]!r} m: allowed range "
                                 f"(0, {inj.orificeDiameter / 2.0:g}) m")
        return g

    def _Eccentricity(self, position, where):
        eps = math.hypot(position[0], position[1]) / self.bearing.clearance
        if eps >= 1.0:
            t = self._state["time"] if self._state is not None else 0.0
            raise NumericalError(f"TransientFilm.{where}: journal at or beyond the clearance: eccentricity ratio "
                                 f"{eps:.6g} >= 1 at position {tuple(position)} m (t = {t:.6g} s)")
        return eps

    # --- API ------------------------------------------------------------------------------------------
    def Start(self, position, speed, gaps=None):
        """Set the state to the static solution at a journal position and spin speed (time 0).

        Args:
            position: journal centre (X_J, Y_J) relative to the bearing centre (m), |position| < C.
            speed: spin Omega (rad/s).
            gaps: injector gaps (m), default the bearing's nominal gaps.

        Returns:
            The film force on the journal (N), shape (2,).
        """
        pos = self._Vector("position", position, "Start")
        eps = math.hypot(pos[0], pos[1]) / self.bearing.clearance
        if eps >= 1.0:
            raise InputError(f"TransientFilm.Start: position = {tuple(pos)} m: eccentricity ratio {eps:.6g}, "
                             f"allowed range [0, 1)")
        speed = CheckFinite("speed", speed, "TransientFilm.Start")
        g = self._Gaps(gaps, "Start")
        sol = SolveStatic(self.bearing, pos, speed, self.grid, scheme=self.scheme, tolerance=1e-12)
        pInt = sol.pressure.ravel()[self.fg.interior].copy()
        if len(g) and not np.array_equal(g, self._nominalGaps):  # other gaps: Newton from the nominal field
            pInt = self._StaticWithGaps(pInt, pos, speed, g)
        n = pInt.size
        self._state = {"P": pInt, "rate": np.zeros(n), "rateOld": np.zeros(n), "Pold": pInt.copy(), "dtOld": None,
                       "time": 0.0,
                       "position": pos, "velocity": np.zeros(2), "speed": speed, "gaps": g,
                       "force": self._Force(pInt), "pMax": max(1.0, float(pInt.max())), "pMin": float(pInt.min())}
        self._lu, self._active, self._cache = None, None, []
        self._last, self._kept = None, KeptSensitivities()
        self.stats["steps"] = 0
        return self._state["force"].copy()

    def _StaticWithGaps(self, pInt, pos, speed, gaps):
        """Static field for other injector gaps: damped Newton on R(P) = 0 from a nearby field."""
        op = self._op
        c = self.bearing.clearance
        op.Update(self.bearing.BearingNumber(speed), pos[0] / c, pos[1] / c, gaps)
        r = op.Residual(pInt)
        hist = [float(np.max(np.abs(r)))]
        for _ in range(40):
            dp = spla.splu(op.Matrix(op.JacobianData(pInt)), permc_spec=SUPERLU_ORDERING).solve(-r)
            neg = dp < 0
            scale = min(1.0, 0.8 * float(np.min(pInt[neg] / -dp[neg]))) if np.any(neg) else 1.0
            pInt = pInt + scale * dp
            r = op.Residual(pInt)
            hist.append(float(np.max(np.abs(r))))
            if scale == 1.0 and float(np.max(np.abs(dp))) < 1e-12 * float(np.max(pInt)):
                return pInt
        raise ConvergenceError("TransientFilm.Start: the static field for the given gaps did not converge", hist)

    def Advance(self, dt, position, velocity, speed, gaps=None, commit=True):
        """One implicit time step.

        Args:
            dt: time step (s), > 0.
            position: journal centre at the end of the step (m), shape (2,).
            velocity: journal velocity at the end of the step (m/s), shape (2,).
            speed: spin Omega during the step (rad/s).
            gaps: injector gaps during the step (m), default nominal. Like the position, spin and gaps
                enter the residual at the end of the step (the trapezoidal rule averages it with the
                start's): give their end-of-step values, for a value held during the step the same.
            commit: store the new state (False: evaluate only, e.g. inside the rotor's Newton iterations).

        Returns:
            The film force on the journal at t + dt (N), shape (2,).

        Raises:
            NumericalError: eccentricity ratio >= 1, P <= 0, or a non-finite field.
            ConvergenceError: Newton did not converge.
        """
        self._Started("Advance")
        dt = CheckPositive("dt", dt, "TransientFilm.Advance")
        pos = self._Vector("position", position, "Advance")
        vel = self._Vector("velocity", velocity, "Advance")
        speed = CheckFinite("speed", speed, "TransientFilm.Advance")
        g = self._Gaps(gaps, "Advance")
        self._Eccentricity(pos, "Advance")
        st = self._state
        c = self.bearing.clearance
        op = self._op
        op.Update(self.bearing.BearingNumber(speed), pos[0] / c, pos[1] / c, g)
        self.stats["evaluations"] += 1
        alpha, beta = self._History(dt)
        h = op.hNode
        hDot = -(vel[0] * self._cos + vel[1] * self._sin) / c
        sa = self._sigma1 * self._area
        diag = sa * (alpha * h + hDot)
        shb = sa * h * beta

        def Residual(p):
            r = diag * p
            r -= shb
            r -= op.Residual(p)
            return r

        last = self._last
        if last is not None and last["base"] == self.stats["steps"] and last["dt"] == dt:
            guess = last["P"]                                    # the previous evaluation of this step
        else:
            guess = st["P"] + dt * st["rate"]
            if st["dtOld"] is not None:                          # quadratic extrapolation of the history
                guess = guess + (0.5 * dt * dt / st["dtOld"]) * (st["rate"] - st["rateOld"])
        self._Select(op.x, op.y, alpha, guess, diag)
        pInt = self._Newton(Residual, diag, guess, dt)
        force = self._Force(pInt)
        self._last = {"base": self.stats["steps"], "dt": dt, "P": pInt, "diag": diag, "sa": sa, "alpha": alpha,
                      "rate": alpha * pInt - beta, "force": force, "position": pos, "velocity": vel, "speed": speed,
                      "lam": op.lam, "gaps": g, "sensitivity": None,
                      "evaluation": self.stats["evaluations"]}
        if commit:
            self._Commit(self._last)
        return force.copy()

    def _Commit(self, step):
        """Store an evaluated step (a dict as ``_last``) as the new state."""
        st = self._state
        p = step["P"]
        st["Pold"], st["dtOld"], st["rateOld"] = st["P"], step["dt"], st["rate"]
        st.update(P=p, rate=step["rate"], time=st["time"] + step["dt"], position=step["position"],
                  velocity=step["velocity"], pMax=max(1.0, float(p.max())), pMin=float(p.min()),
                  speed=step["speed"], gaps=step["gaps"], force=step["force"])
        self.stats["steps"] += 1
        self._last = dict(step, base=self.stats["steps"], dt=None)    # the next step starts from the history

    def _History(self, dt):
        """(alpha, beta) of dP/dt = alpha P - beta at the end of the step."""
        st = self._state
        if self.timeScheme == "trapezoidal":
            return 2.0 / dt, 2.0 / dt * st["P"] + st["rate"]
        # variable-step BDF2; after Start the history is steady (P_{n-1} = P_n) and any ratio is exact
        w = dt / (st["dtOld"] or dt)
        a0, a1, a2 = (1.0 + 2.0 * w) / (1.0 + w), -(1.0 + w), w * w / (1.0 + w)
        return a0 / dt, -(a1 * st["P"] + a2 * st["Pold"]) / dt

    def _Newton(self, Residual, diag, p, dt):
        """Modified Newton on the step equation with the stored LU (the Jacobian reuse policy).

        Each iteration measures the contraction rho = |r_new| / |r| of the residual (max norm). The
        LU is refactored (at the current iterate) only when rho exceeds CONTRACTION_LIMIT; a step
        that raises the residual is undone first. Converged when the estimated remaining error
        rho/(1 - rho) |dP| is below the tolerance (one solve per step while the Jacobian is good).
        """
        hist = []
        tol = self.tolerance * self._state["pMax"]
        r = Residual(p)
        rn = self._Norm(r, dt)
        hist.append(rn)
        pMin = self._state["pMin"]
        fresh = False
        for it in range(1, self.maxIterations + 1):
            dp = self._lu.solve(-r)
            step = max(dp.max(), -dp.min())
            pNew = p + dp
            scale = 1.0
            if pNew.min() <= 0.2 * pMin:                         # keep P > 0: at most 80 % of the way to zero
                neg = dp < 0
                scale = min(1.0, 0.8 * float(np.min(p[neg] / -dp[neg])))
                pNew = p + scale * dp
            rNew = Residual(pNew)
            rnNew = self._Norm(rNew, dt)
            self.stats["iterations"] += 1
            rho = rnNew / rn if rn > 0.0 else 0.0
            if rho >= 1.0 and not fresh and step > tol:          # the stale Jacobian fails: undo, refactor
                self._Refactor(p, diag)
                fresh = True
                continue
            p, r, rn = pNew, rNew, rnNew
            hist.append(rn)
            # converged: the step is negligible, or the estimated remaining error is below the tolerance
            if scale == 1.0 and (step < 1e-2 * tol or (rho < 1.0 and rho / (1.0 - rho) * step < tol)):
                if np.min(p) <= 0.0:
                    raise NumericalError(f"TransientFilm.Advance: pressure P = {np.min(p):.3g} <= 0 at t = "
                                         f"{self._state['time'] + dt:.6g} s (eccentricity ratio {self._EpsNow():.4g})")
                self._active["excess"] += it - 1
                return p
            if rho > self.CONTRACTION_LIMIT and not fresh:        # convergence slowed: refresh the Jacobian
                self._Refactor(p, diag)
            fresh = False
        raise ConvergenceError(f"TransientFilm.Advance: Newton did not converge in {self.maxIterations} iterations "
                               f"at t = {self._state['time'] + dt:.6g} s (dt = {dt:g} s, eccentricity ratio "
                               f"{self._EpsNow():.4g})", hist)

    def _Norm(self, r, dt):
        rn = max(r.max(), -r.min())
        if not math.isfinite(rn):
            raise NumericalError(f"TransientFilm.Advance: non-finite film residual at t = "
                                 f"{self._state['time'] + dt:.6g} s (eccentricity ratio {self._EpsNow():.4g})")
        return rn

    def _EpsNow(self):
        return math.hypot(self._op.x, self._op.y)

    def _Select(self, x, y, alpha, p, diag):
        """Use the stored factorisation nearest to the journal (same time step within 25 %); factor a new
        one here when that has cost more than EXCESS_ITERATIONS extra Newton iterations."""
        best, dist = None, math.inf
        for e in self._cache:
            d = math.hypot(e["x"] - x, e["y"] - y)
            if abs(e["alpha"] / alpha - 1.0) < 0.25 and d < dist:
                best, dist = e, d
        if best is None or best["excess"] > self.EXCESS_ITERATIONS:
            if best is not None:
                best["excess"] = 0                                # it stays good near its own position
            self._Factor(p, diag, alpha)
        else:
            self._cache.remove(best)                              # most recently used last
            self._cache.append(best)
            self._active, self._lu = best, best["lu"]

    def _Refactor(self, p, diag):
        """A new factorisation at the current iterate (same time step) when the active one converges slowly."""
        self._Factor(p, diag, self._active["alpha"])

    def _Factor(self, p, diag, alpha):
        op = self._op
        data = -op.JacobianData(p, -diag)                        # step Jacobian diag(sigma A (alpha H + H')) - dR/dP
        try:
            lu = spla.splu(op.Matrix(data), permc_spec=SUPERLU_ORDERING)
        except RuntimeError as exc:
            raise NumericalError(f"TransientFilm.Advance: singular step Jacobian ({exc}) at eccentricity ratio "
                                 f"{self._EpsNow():.4g}") from None
        self._active = {"lu": lu, "x": op.x, "y": op.y, "alpha": alpha, "excess": 0}
        self._cache.append(self._active)
        if len(self._cache) > self.CACHE_SIZE:                    # drop the least recently used
            self._cache.pop(0)
        self._lu = lu
        self.stats["factorisations"] += 1

    def _Force(self, pInt):
        q = self._area * (pInt - 1.0)
        return -self._forceScale * np.array([q @ self._cos, q @ self._sin])

    def Sensitivity(self, tolerance=1e-2):
        """Derivatives of the force of the last :meth:`Advance` with respect to its end position and velocity.

        The derivatives of the discrete step (implicit function theorem on the step equation G(P) = 0):
        the four field sensitivities S = dP/d(X, Y, V_X, V_Y) solve J S = -dG/d(X, V) (J = dG/dP),
        and dF = (dF/dP) S. S is refined against the current Jacobian with the stored LU to a tenth
        of ``tolerance``, starting from its extrapolation; between refinements it is extrapolated
        linearly in time while the estimated error of the extrapolation (measured by the refinements,
        :class:`~exurotor.reynolds.transientsensitivity.KeptSensitivities`) stays below ``tolerance``
        and the time step is the same (docs/transient_film.md, "Sensitivities and the linear commit").
        The same S gives :meth:`CommitLinearised` its correction.

        Args:
            tolerance: estimated relative error of the field sensitivities (each field, max norm). The
                default 1e-2 is what the linear force correction inside a rotor step needs (its error
                is this times the correction, itself at most 1.5e-4 of the dynamic film force on
                whirl orbits with the coupling's journal prediction); 1e-10 for finite-difference-grade
                derivatives (refined at every call).

        Returns:
            (dF/dposition (N/m), dF/dvelocity (N s/m)), each 2x2 (row = force, column = motion).
        """
        if self._last is None:
            raise InputError("TransientFilm.Sensitivity: call Advance first")
        tol = CheckPositive("tolerance", tolerance, "TransientFilm.Sensitivity")
        L = self._last
        if self._kept.Error(L["base"], L["evaluation"], self._SensitivityKey(L)) > tol:
            self._RefineSensitivity(L, tol)
        L["sensitivity"] = self._kept.At(L["base"])
        dF = self._ForceRows() @ L["sensitivity"].T              # (2, 4)
        return dF[:, :2], dF[:, 2:]

    @staticmethod
    def _SensitivityKey(step):
        return step["alpha"], step["lam"], step["gaps"]

    def _ForceRows(self):
        """dF/dP, shape (2, n) (F = -p_a R^2 sum A (P - 1) n)."""
        if self._forceRows is None:
            self._forceRows = -self._forceScale * np.vstack([self._area * self._cos, self._area * self._sin])
        return self._forceRows

    def _RefineSensitivity(self, L, tol):
        """Refine the field sensitivities at the evaluated step L (rows: d/dX, d/dY, d/dV_X, d/dV_Y)."""
        op = self._op
        c = self.bearing.clearance
        x, y = L["position"][0] / c, L["position"][1] / c
        if (op.x, op.y, op.lam) != (x, y, L["lam"]):
            op.Update(L["lam"], x, y, L["gaps"])
        p, sa, diag = L["P"], L["sa"], L["diag"]
        # -dG/dX_j (1/m) and -dG/dV_j (s/m) at fixed P (dH/dx_j = -n_j)
        dR = op.PositionDerivatives(p)
        sr, sp = (sa * L["rate"]) / c, (sa * p) / c
        rhs = np.vstack([dR[:, 0] / c + sr * self._cos, dR[:, 1] / c + sr * self._sin,
                         sp * self._cos, sp * self._sin])
        scale = np.max(np.abs(rhs), axis=1)
        jac = -op.JacobianData(p, -diag)                          # values of the step Jacobian
        kept = self._kept
        rows = kept.At(L["base"]).copy() if kept.rows is not None else self._lu.solve(rhs.T).T
        limit = 0.1 * tol
        for k in range(1, 31):
            res = rhs - op.MatrixProduct(jac, rows.T).T
            if float(np.max(np.max(np.abs(res), axis=1) / scale)) <= limit:
                break
            if k == 8:                                            # slow: factor the current Jacobian
                self._Refactor(p, diag)
            rows += self._lu.solve(np.asfortranarray(res.T)).T
            self.stats["sensitivitySolves"] += 1
        else:
            raise ConvergenceError("TransientFilm.Sensitivity: the refinement of the field sensitivities did not "
                                   "converge")
        kept.Refined(np.ascontiguousarray(rows), L["base"], L["evaluation"], self._SensitivityKey(L), limit)
        self.stats["sensitivityRefinements"] += 1

    def CommitLinearised(self, position, velocity):
        """Commit the last uncommitted :meth:`Advance` at a nearby end state by its linear correction.

        The step evaluated with ``Advance(..., commit=False)`` at a predicted journal state q_p is
        stored at the actual end state q (position, velocity) as P = P(q_p) + S (q - q_p), with the
        field sensitivities S of :meth:`Sensitivity` (call it first): the force of the stored state is
        then exactly the linearised force the rotor was given. Used when the estimated error of P,
        the second-order remainder 4 |S dq|^2 / max P plus the kept sensitivities' estimated error
        times |S| |dq|, is below the film's tolerance; otherwise the step is solved by Newton at
        (position, velocity) from that corrected field (docs/transient_film.md).

        Args:
            position: journal centre at the end of the step (m), shape (2,).
            velocity: journal velocity at the end of the step (m/s), shape (2,).

        Returns:
            The film force on the journal at the end of the step (N), shape (2,).
        """
        self._Started("CommitLinearised")
        L = self._last
        if L is None or L["dt"] is None or L["base"] != self.stats["steps"] or L["sensitivity"] is None:
            raise InputError("TransientFilm.CommitLinearised: call Advance(..., commit=False) and then Sensitivity() "
                             "for the step first")
        pos = self._Vector("position", position, "CommitLinearised")
        vel = self._Vector("velocity", velocity, "CommitLinearised")
        self._Eccentricity(pos, "CommitLinearised")
        rows = L["sensitivity"]
        dq = np.concatenate([pos - L["position"], vel - L["velocity"]])
        s = dq @ rows
        pMax = self._state["pMax"]
        ds = float(np.max(np.abs(s)))
        error = self._kept.Error(L["base"], L["evaluation"], self._SensitivityKey(L))
        estimate = 4.0 * ds * ds / pMax + error * float(np.max(np.abs(rows), axis=1) @ np.abs(dq))
        p = L["P"] + s
        if estimate > self.tolerance * pMax or float(p.min()) <= 0.2 * self._state["pMin"]:
            L["P"] = p                                            # Newton from the corrected field
            return self.Advance(L["dt"], pos, vel, L["speed"], gaps=L["gaps"], commit=True)
        step = dict(L, P=p, rate=L["rate"] + L["alpha"] * s, force=self._Force(p), position=pos, velocity=vel)
        self._Commit(step)
        self.stats["linearCommits"] += 1
        return step["force"].copy()
