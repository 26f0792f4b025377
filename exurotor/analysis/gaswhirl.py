"""Onset of self-excited whirl of a rigid rotor on gas bearings with frequency-dependent coefficients.

Rigid rotor, coordinates q = [x, y, thetaX, thetaY] of the centre of mass (docs/conventions.md),
bearing b at arm a_b from the centre of mass with the station matrix T_b
(:func:`~exurotor.model.rigidrotor.StationMatrix`); each film gives ``dF_b = -Z_b(w) dx_b`` with
``Z_b(w) = K_b(w) + i w D_b(w)`` from the perturbation solver
(:func:`~exurotor.reynolds.perturbation.DynamicCoefficients`) at the bearing's static operating
point for the spin Omega. The dynamic stiffness of the rotor for motion ``q e^{i w t}`` is

    S(w, Omega) = -w^2 M + i w Omega G + sum_b T_b^T Z_b(w; Omega) T_b

and the onset of instability is the spin Omega_s at which a whirl mode has zero damping:
``det S(w_s, Omega_s) = 0`` with w_s real. Two steps find it:

1. scan: at each speed of a grid the film impedance is fitted by a rational model
   (:class:`~exurotor.reynolds.rationalfit.RationalFit`, the realisation the gas-bearing connector
   uses) and the eigenvalues of the rotor + fit state space give the growth rate of the least
   damped whirl mode; its sign change brackets the onset;
2. refinement: ``det S = 0`` is solved for (w_s, Omega_s) with the impedances computed directly at
   each trial (no fit), starting from the bracket's interpolated crossing. The whirl frequency ratio
   w_s / |Omega_s| and the whirl direction of the null vector (forward = toward the spin) are reported.

The static load of each bearing (e.g. its share of the weight of a horizontal rotor) sets the
eccentricity through :func:`~exurotor.reynolds.static.EquilibriumPosition`; a zero load (a vertical
rotor) gives the centred journal. Unbalance forcing does not enter a stability analysis.

The film can also be any callable ``impedance(speed, frequencies) -> (n, 2, 2)`` (N/m), e.g. a
linear bearing with speed-proportional cross-coupling, which has a closed-form threshold.
"""

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq, fsolve

from ..checks import CheckFinite, CheckInteger, CheckNonNegative, CheckPositive
from ..errors import ConvergenceError, InputError
from ..model.rigidrotor import StationMatrix
from ..units import RadPerSToRpm
from .whirl import ForwardRatio

__all__ = ["GasRotor", "FilmImpedance", "DynamicStiffness", "WhirlEigenvalues", "GrowthRate",
           "OnsetResult", "WhirlOnset", "OrbitGrowth", "ZeroCrossing"]


class FilmImpedance:
    """Z(w) = K(w) + i w D(w) of a gas bearing at the static operating point for a spin speed.

    Args:
        bearing: :class:`~exurotor.reynolds.geometry.GasBearing`.
        load: static load on the journal (W_x, W_y) (N); (0, 0) = centred journal.
        grid: Reynolds grid (default the solver's).
        inputs: actuator inputs (default zeros).

    Calling it with (speed (rad/s), frequencies (rad/s)) returns Z (n, 2, 2) complex (N/m); the
    static solution of the last speed is kept (warm start and reuse for several frequency lists).
    """

    def __init__(self, bearing, load=(0.0, 0.0), grid=None, inputs=None):
        from ..reynolds.geometry import GasBearing
        if not isinstance(bearing, GasBearing):
            raise InputError(f"FilmImpedance: bearing = {bearing!r}: must be a GasBearing")
        w = np.asarray(load, dtype=float).reshape(-1)
        if w.size != 2 or not np.all(np.isfinite(w)):
            raise InputError(f"FilmImpedance: load = {load!r}: must be two finite numbers (W_x, W_y) in N")
        self.bearing, self.load, self.grid, self.inputs = bearing, w, grid, inputs
        self._speed, self._solution = None, None

    def Solution(self, speed):
        """The static solution at ``speed`` (rad/s): at the equilibrium position under the load."""
        from ..reynolds.static import EquilibriumPosition, SolveStatic
        speed = CheckFinite("speed", speed, "FilmImpedance")
        if self._speed != speed:
            if np.any(self.load != 0.0):
                start = None if self._solution is None else self._solution.position
                sol = EquilibriumPosition(self.bearing, self.load, speed, self.grid, self.inputs,
                                          initialPosition=start).solution
            else:
                sol = SolveStatic(self.bearing, (0.0, 0.0), speed, self.grid, self.inputs)
            self._speed, self._solution = speed, sol
        return self._solution

    def __call__(self, speed, frequencies):
        from ..reynolds.perturbation import DynamicCoefficients
        w = np.atleast_1d(np.asarray(frequencies, dtype=float))
        Z = DynamicCoefficients(self.Solution(speed), np.abs(w), includeInputs=False).impedance
        return np.where((w < 0)[:, None, None], Z.conj(), Z)        # a real film: Z(-w) = conj Z(w)


@dataclass
class GasRotor:
    """Rigid rotor on bearings whose films have frequency-dependent impedances.

    Args:
        mass: m (kg), > 0.
        polarInertia: Jp (kg m^2), >= 0.
        diametralInertia: Jd about a transverse axis through the centre of mass (kg m^2), > 0.
        bearingPositions: axial positions z_b (m) of the bearings.
        films: one impedance callable per bearing (:class:`FilmImpedance` or
            ``f(speed, frequencies) -> (n, 2, 2)`` N/m).
        centerOfMass: z of the centre of mass (m).

    Example:
        >>> def Film(speed, w):                     # k = 1e6 N/m, c = 100 N s/m, cross-coupling c*Omega/2
        ...     w = np.atleast_1d(w)
        ...     return np.array([[[1e6 + 100j * x, 50.0 * speed], [-50.0 * speed, 1e6 + 100j * x]] for x in w])
        >>> r = GasRotor(2.0, 0.001, 0.01, [-0.1, 0.1], [Film, Film])
        >>> bool(abs(np.linalg.det(DynamicStiffness(r, 0.0, 1000.0))) > 0)
        True
    """
    mass: float
    polarInertia: float
    diametralInertia: float
    bearingPositions: list
    films: list
    centerOfMass: float = 0.0

    def __post_init__(self):
        w = "GasRotor"
        self.mass = CheckPositive("mass", self.mass, w)
        self.polarInertia = CheckNonNegative("polarInertia", self.polarInertia, w)
        self.diametralInertia = CheckPositive("diametralInertia", self.diametralInertia, w)
        self.centerOfMass = CheckFinite("centerOfMass", self.centerOfMass, w)
        self.bearingPositions = [CheckFinite(f"bearingPositions[{i}]", z, w)
                                 for i, z in enumerate(self.bearingPositions)]
        self.films = list(self.films)
        if len(self.films) != len(self.bearingPositions) or not self.films:
            raise InputError(f"{w}: {len(self.films)} films for {len(self.bearingPositions)} bearing positions: "
                             "give one film per bearing (at least one)")
        for i, f in enumerate(self.films):
            if not callable(f):
                raise InputError(f"{w}: films[{i}] = {f!r}: must be callable (speed, frequencies) -> Z")
        self.stations = [StationMatrix(z - self.centerOfMass) for z in self.bearingPositions]
        self.M = np.diag([self.mass, self.mass, self.diametralInertia, self.diametralInertia])
        self.G = np.zeros((4, 4))
        self.G[2, 3], self.G[3, 2] = self.polarInertia, -self.polarInertia

    def Impedances(self, speed, frequencies):
        """Z_b (nBearings, n, 2, 2) complex (N/m) at the spin ``speed`` (rad/s)."""
        w = np.atleast_1d(np.asarray(frequencies, dtype=float))
        return np.array([np.asarray(f(speed, w), dtype=complex).reshape(w.size, 2, 2) for f in self.films])


def DynamicStiffness(rotor, speed, frequency, impedances=None):
    """S(w, Omega) (4x4 complex) of the module docstring for motion q e^{i w t}.

    Args:
        rotor: :class:`GasRotor`.
        speed: spin Omega (rad/s).
        frequency: w (rad/s), real.
        impedances: Z_b (nBearings, 2, 2) at (w, Omega); default computed by the rotor's films.
    """
    w = float(frequency)
    Z = rotor.Impedances(speed, [w])[:, 0] if impedances is None else np.asarray(impedances, dtype=complex)
    S = -w * w * rotor.M + 1j * w * speed * rotor.G
    for T, Zb in zip(rotor.stations, Z):
        S = S + T.T @ Zb @ T
    return S


def _FitStateMatrix(rotor, speed, fits):
    """First-order matrix of [q, q', fit states of every bearing] (RationalFit realisation)."""
    Minv = np.linalg.inv(rotor.M)
    nW = sum(f.nStates for f in fits)
    n = 8 + nW
    A = np.zeros((n, n))
    A[:4, 4:8] = np.eye(4)
    A[4:8, 4:8] = -speed * Minv @ rotor.G
    k = 8
    for T, fit in zip(rotor.stations, fits):
        ss = fit.StateSpace()                          # w' = Aw w + Bw x, F = Cw w + Dw x
        m = fit.nStates
        A[4:8, :4] += Minv @ T.T @ ss["D"] @ T
        A[4:8, k:k + m] += Minv @ T.T @ ss["C"]
        A[k:k + m, k:k + m] = ss["A"]
        A[k:k + m, :4] = ss["B"] @ T
        k += m
    return A


def WhirlEigenvalues(rotor, speed, frequencies, nPoles=3):
    """Eigenvalues (rad/s) of the rotor with each film's rational fit, whirl modes only (Im > 0).

    Args:
        rotor: :class:`GasRotor`.
        speed: spin Omega (rad/s).
        frequencies: fit frequencies (rad/s, >= nPoles + 2 distinct values >= 0), spanning the whirl
            frequencies of interest.
        nPoles: poles of each fit.

    Returns:
        (eigenvalues with Im > 0 sorted by decreasing real part, largest fit error of the films (-)).
    """
    from ..reynolds.rationalfit import RationalFit
    w = np.asarray(frequencies, dtype=float)
    Z = rotor.Impedances(speed, w)
    fits = [RationalFit.Fit(w, Zb, nPoles=nPoles) for Zb in Z]
    lam = np.linalg.eigvals(_FitStateMatrix(rotor, speed, fits))
    # the fit's internal states give real eigenvalues: a whirl mode oscillates
    osc = lam[lam.imag > 1e-6 * np.maximum(np.abs(lam), 1.0)]
    return osc[np.argsort(-osc.real)], max(f.fitError for f in fits)


def _FitFrequencies(rotor, speed, nFrequencies):
    """Fit frequencies 0 .. 1.5 max(|Omega|, rigid-body natural frequency) (rad/s)."""
    k = np.linalg.norm(rotor.Impedances(speed, [0.0])[:, 0], axis=(1, 2)).sum()
    wn = math.sqrt(k / rotor.mass)
    return np.linspace(0.0, 1.5 * max(abs(speed), 2.0 * wn), nFrequencies)


def GrowthRate(rotor, speed, nPoles=3, nFrequencies=16):
    """(growth rate Re(lambda) (1/s), whirl frequency Im(lambda) (rad/s)) of the least damped whirl mode."""
    lam, _ = WhirlEigenvalues(rotor, speed, _FitFrequencies(rotor, speed, nFrequencies), nPoles)
    if lam.size == 0:
        raise ConvergenceError(f"GrowthRate: no oscillating mode at speed {speed:g} rad/s")
    return float(lam[0].real), float(lam[0].imag)


@dataclass
class OnsetResult:
    """Result of :func:`WhirlOnset`.

    Attributes:
        speed: onset spin Omega_s (rad/s; the sign of the scan's speeds); rpm: the same in rpm.
        whirlFrequency: w_s (rad/s, > 0) of the mode with zero damping at onset.
        whirlFrequencyRatio: w_s / |Omega_s| (-).
        direction: 'forward' or 'backward' whirl relative to the spin (from the null vector).
        forwardRatio: forward / (forward + backward) circle radius of that motion at the first bearing (-).
        fitSpeed: the onset interpolated from the rational-fit scan (rad/s), before refinement.
        scanSpeeds, scanGrowthRates, scanWhirlFrequencies: the scan (rad/s, 1/s, rad/s).
        fitError: largest rational-fit error of the scan (-).
        residual: |det S| at the solution relative to the product of the diagonal magnitudes (-).
    """
    speed: float
    whirlFrequency: float
    whirlFrequencyRatio: float
    direction: str
    forwardRatio: float
    fitSpeed: float
    scanSpeeds: np.ndarray = field(repr=False)
    scanGrowthRates: np.ndarray = field(repr=False)
    scanWhirlFrequencies: np.ndarray = field(repr=False)
    fitError: float = 0.0
    residual: float = 0.0

    @property
    def rpm(self):
        return RadPerSToRpm(self.speed)


def _Det(rotor, speed, w):
    S = DynamicStiffness(rotor, speed, w)
    scale = np.prod(np.abs(np.diag(S)))
    return np.linalg.det(S) / scale, S


def WhirlOnset(rotor, speeds, nPoles=3, nFrequencies=16, tolerance=1e-9):
    """Onset speed of self-excited whirl (module docstring) and the whirl frequency ratio there.

    Args:
        rotor: :class:`GasRotor`.
        speeds: scan speeds (rad/s), all of one sign, strictly monotone in magnitude (>= 2); the
            onset must lie between two of them (stable at the first).
        nPoles: poles of the rational fits of the scan.
        nFrequencies: fit frequencies per scan speed.
        tolerance: of the refinement (relative, on the normalised determinant).

    Returns:
        :class:`OnsetResult`.

    Raises:
        InputError: bad speeds; no sign change of the growth rate in the scan (stable or unstable
            everywhere: the message gives the growth rates).
        ConvergenceError: the refinement does not converge.
    """
    wh = "WhirlOnset"
    sp = np.array([CheckFinite(f"speeds[{i}]", s, wh) for i, s in enumerate(np.ravel(speeds))])
    CheckInteger("nPoles", nPoles, low=1, high=8, where=wh)
    CheckInteger("nFrequencies", nFrequencies, low=nPoles + 2, where=wh)
    if sp.size < 2 or not (np.all(sp > 0) or np.all(sp < 0)) or np.any(np.diff(np.abs(sp)) <= 0):
        raise InputError(f"{wh}: speeds = {sp.tolist()}: need >= 2 nonzero values of one sign, increasing in "
                         "magnitude (rad/s)")
    rates, freqs, err = [], [], 0.0
    for s in sp:
        lam, e = WhirlEigenvalues(rotor, s, _FitFrequencies(rotor, s, nFrequencies), nPoles)
        rates.append(lam[0].real)
        freqs.append(lam[0].imag)
        err = max(err, e)
    rates, freqs = np.array(rates), np.array(freqs)
    cross = np.nonzero((rates[:-1] < 0) & (rates[1:] >= 0))[0]
    if cross.size == 0:
        raise InputError(f"{wh}: no onset in speeds [{sp[0]:g}, {sp[-1]:g}] rad/s: growth rates of the least "
                         f"damped whirl mode {np.round(rates, 4).tolist()} 1/s (need a change from < 0 to >= 0)")
    i = int(cross[0])
    a = -rates[i] / (rates[i + 1] - rates[i])
    s0 = sp[i] + a * (sp[i + 1] - sp[i])
    w0 = freqs[i] + a * (freqs[i + 1] - freqs[i])

    def F(v):
        d, _ = _Det(rotor, s0 * v[0], w0 * v[1])
        return [d.real, d.imag]
    v, info, ok, msg = fsolve(F, [1.0, 1.0], full_output=True, xtol=tolerance)
    res = float(np.hypot(*F(v)))
    # the films' static solves are converged to ~1e-9: fsolve may stop there short of xtol (ok != 1)
    if res > 1e-6 or not np.all(np.isfinite(v)):
        raise ConvergenceError(f"{wh}: det S(w, Omega) = 0 not solved near Omega = {s0:g} rad/s, "
                               f"w = {w0:g} rad/s ({msg.strip()}; residual {res:.3g})")
    speed, wS = s0 * v[0], abs(w0 * v[1])
    _, S = _Det(rotor, speed, wS)
    _, _, vh = np.linalg.svd(S)
    q = vh[-1].conj()
    xy = rotor.stations[0] @ q
    fr = float(ForwardRatio(np.array([xy[0]]), np.array([xy[1]])))
    # forward about +z for w > 0; relative to the spin it flips with the sign of Omega
    direction = "forward" if (fr > 0.5) == (speed > 0) else "backward"
    return OnsetResult(speed=float(speed), whirlFrequency=float(wS), whirlFrequencyRatio=float(wS / abs(speed)),
                       direction=direction, forwardRatio=fr, fitSpeed=float(s0), scanSpeeds=sp,
                       scanGrowthRates=rates, scanWhirlFrequencies=freqs, fitError=float(err), residual=res)


def OrbitGrowth(t, x, y, start=0.25):
    """Growth rate and whirl frequency of a (nearly circular or elliptic) orbit about its centre.

    The growth rate is the slope of log r at the local maxima of the radius r = |(x, y)| (the
    envelope), by least squares; the whirl frequency is the mean rate of the unwrapped angle
    atan2(y, x) (positive = counter-clockwise about +z, i.e. forward for a spin about +z).

    Args:
        t: times (s), increasing; x, y: orbit about the equilibrium (m).
        start: fraction of the record skipped at the beginning (the transient of faster modes), [0, 1).

    Returns:
        (growth rate (1/s), whirl frequency (rad/s, signed)).

    Example:
        >>> t = np.linspace(0.0, 1.0, 4001)
        >>> g, w = OrbitGrowth(t, np.exp(2 * t) * np.cos(60 * t), np.exp(2 * t) * 0.5 * np.sin(60 * t))
        >>> round(g, 2), round(w, 1)
        (2.0, 60.0)
    """
    from scipy.signal import find_peaks
    t, x, y = (np.asarray(v, dtype=float).reshape(-1) for v in (t, x, y))
    if not (t.size == x.size == y.size) or t.size < 16 or np.any(np.diff(t) <= 0):
        raise InputError(f"OrbitGrowth: t, x, y must have the same length >= 16 with t increasing (got {t.size}, "
                         f"{x.size}, {y.size})")
    if not 0.0 <= start < 1.0:
        raise InputError(f"OrbitGrowth: start = {start!r}: allowed range [0, 1)")
    sel = t >= t[0] + start * (t[-1] - t[0])
    t, x, y = t[sel], x[sel], y[sel]
    r = np.hypot(x, y)
    k, _ = find_peaks(r)
    if k.size < 3 or np.any(r[k] <= 0):
        raise InputError(f"OrbitGrowth: only {k.size} envelope maxima in the analysed record: run longer")
    growth = float(np.polyfit(t[k], np.log(r[k]), 1)[0])
    ang = np.unwrap(np.arctan2(y, x))
    whirl = float(np.polyfit(t, ang, 1)[0])
    return growth, whirl


def ZeroCrossing(speeds, rates):
    """Speed where the growth rate changes sign from < 0 to >= 0, by linear interpolation (rad/s or rpm).

    Example:
        >>> ZeroCrossing([1.0, 2.0, 3.0], [-2.0, -1.0, 1.0])
        2.5
    """
    s, r = np.asarray(speeds, float), np.asarray(rates, float)
    i = np.nonzero((r[:-1] < 0) & (r[1:] >= 0))[0]
    if s.size < 2 or s.size != r.size or i.size == 0:
        raise InputError(f"ZeroCrossing: no sign change from < 0 to >= 0 in rates {r.tolist()} at speeds {s.tolist()}")
    i = int(i[0])
    return float(s[i] - r[i] * (s[i + 1] - s[i]) / (r[i + 1] - r[i]))
