"""Modal damping identified from a measured or simulated free decay (impulse response)."""

import math

import numpy as np

from ..checks import CheckFinite
from ..errors import ConvergenceError, InputError

__all__ = ["IdentifyDamping"]


def IdentifyDamping(t, x, guesses, tStart=0.0, realDecays=()):
    """Damping ratio and frequency of the first mode of a free decay, by a damped-sinusoid fit.

    Fits ``x(t) = sum_k exp(-sigma_k t) (a_k cos(w_k t) + b_k sin(w_k t)) + sum_m c_m exp(-r_m t)``, one
    oscillatory term per guess and one real exponential per ``realDecays`` entry, by nonlinear least
    squares in (sigma_k, w_k, r_m) with the amplitudes solved linearly; this is the log decrement
    delta = 2 pi zeta / sqrt(1 - zeta^2) of each term, using the whole record instead of two peaks
    (robust against a second mode in the signal). A non-oscillatory part of the decay (e.g. a real pole
    of a frequency-dependent film or of a controller) must be given a real term: fitted by sinusoids
    only, it biases the damping of the mode it overlaps.

    Args:
        t: sample times (s), increasing.
        x: signal samples (any unit), same length.
        guesses: list of (zeta, w) starting values, one per mode in the signal (w in rad/s, > 0); the
            first is the mode whose result is returned.
        tStart: samples before this time (s) are ignored (e.g. the impulse itself).
        realDecays: starting decay rates r_m (1/s, > 0) of real exponential terms (default none).

    Returns:
        (zeta, w): damping ratio (-) and damped frequency (rad/s) of the first term.

    Example:
        >>> t = np.linspace(0.0, 1.0, 2001)
        >>> x = np.exp(-0.03 * 60.0 * t) * np.cos(60.0 * math.sqrt(1 - 0.03**2) * t)
        >>> zeta, w = IdentifyDamping(t, x, [(0.05, 55.0)])
        >>> round(zeta, 6), round(w, 4)
        (0.03, 59.973)
    """
    from scipy.optimize import least_squares
    w_ = "IdentifyDamping"
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if t.ndim != 1 or t.shape != x.shape or t.size < 8:
        raise InputError(f"{w_}: t and x must be 1-D of the same length >= 8 (got {t.shape}, {x.shape})")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise InputError(f"{w_}: t and x must be finite")
    if len(guesses) == 0:
        raise InputError(f"{w_}: guesses is empty: give one (zeta, w) per mode in the signal")
    for i, (z, w) in enumerate(guesses):
        CheckFinite(f"guesses[{i}].zeta", z, where=w_)
        if not w > 0:
            raise InputError(f"{w_}: guesses[{i}].w = {w!r}: must be > 0 (rad/s)")
    realDecays = list(realDecays)
    for i, r in enumerate(realDecays):
        if not (isinstance(r, (int, float, np.floating)) and math.isfinite(r) and r > 0):
            raise InputError(f"{w_}: realDecays[{i}] = {r!r}: must be a finite decay rate > 0 (1/s)")
    keep = t >= CheckFinite("tStart", tStart, where=w_)
    t, x = t[keep] - t[keep][0], x[keep]
    scale = np.max(np.abs(x)) if x.size else 0.0
    if not scale > 0:
        raise InputError(f"{w_}: the signal is zero after tStart = {tStart!r}")
    xs = x / scale
    p0 = []
    for z, w in guesses:
        p0 += [z * w, w]
    p0 += realDecays
    nOsc = len(guesses)

    def Basis(p):
        cols = []
        for k in range(nOsc):
            s, w = p[2 * k], p[2 * k + 1]
            e = np.exp(-s * t)
            cols += [e * np.cos(w * t), e * np.sin(w * t)]
        cols += [np.exp(-r * t) for r in p[2 * nOsc:]]
        return np.column_stack(cols)

    def Residual(p):
        Phi = Basis(p)
        c, *_ = np.linalg.lstsq(Phi, xs, rcond=None)
        return Phi @ c - xs

    sol = least_squares(Residual, p0, x_scale=np.abs(p0) + 1.0, xtol=1e-12, ftol=1e-12)
    if not sol.success or not np.all(np.isfinite(sol.x)):
        raise ConvergenceError(f"{w_}: the damped-sinusoid fit did not converge ({sol.message})")
    s, w = sol.x[0], sol.x[1]
    return float(s / math.hypot(s, w)), float(w)
