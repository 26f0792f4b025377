"""Film impedance identified from the transient solver: small harmonic journal motion, Fourier of the force.

For the journal motion X = X0 + a cos(w t) e_j (j = x, y), started from the static solution at X0,
the force settles to a periodic response; its first Fourier coefficient over the last period gives
column j of the impedance Z = K(w) + i w D(w) (N/m; F = -Z X, docs/conventions.md), the quantity
:func:`~exurotor.reynolds.perturbation.DynamicCoefficients` computes from the linearised equation.
The difference between the two is the time-discretisation error (steps per period) plus the
nonlinearity of the motion of amplitude a.
"""

import math

import numpy as np

from ..checks import CheckInteger, CheckPositive
from ..errors import InputError
from .transient import TransientFilm

__all__ = ["HarmonicImpedance"]


def HarmonicImpedance(film, position, speed, frequency, amplitude, stepsPerPeriod=64, periods=10, columns=(0, 1)):
    """Impedance Z(w) of the transient film from a small harmonic journal motion (N/m, 2x2 complex).

    Args:
        film: :class:`~exurotor.reynolds.transient.TransientFilm` (restarted for each column).
        position: static journal position X0 (m), shape (2,).
        speed: spin Omega (rad/s).
        frequency: whirl (excitation) frequency w (rad/s), > 0.
        amplitude: a (m), > 0; small against the clearance (the response is linear in a only as a -> 0).
        stepsPerPeriod: time steps per excitation period.
        periods: periods simulated; the last one is Fourier-analysed (the film's transients, with time
            constants of the order of sigma_1 = 12 mu R^2/(p_a C^2), must have decayed by then).
        columns: which displacement directions to excite (0 = x, 1 = y); the others are left 0.

    Returns:
        Z, shape (2, 2) complex (row = force, column = displacement).

    Example:
        >>> from exurotor.reynolds.geometry import GasBearing
        >>> film = TransientFilm(GasBearing(radius=0.02, length=0.04, clearance=25e-6), grid="coarse")
        >>> Z = HarmonicImpedance(film, (0.0, -5e-6), 2000.0, 1000.0, 0.25e-6, periods=4, columns=(0,))
        >>> bool(Z[0, 0].imag > 0)          # positive direct damping
        True
    """
    if not isinstance(film, TransientFilm):
        raise InputError(f"HarmonicImpedance: film = {film!r}: must be a TransientFilm")
    w = CheckPositive("frequency", frequency, "HarmonicImpedance")
    a = CheckPositive("amplitude", amplitude, "HarmonicImpedance")
    n = CheckInteger("stepsPerPeriod", stepsPerPeriod, low=8, where="HarmonicImpedance")
    nP = CheckInteger("periods", periods, low=2, where="HarmonicImpedance")
    if not set(columns) <= {0, 1} or not columns:
        raise InputError(f"HarmonicImpedance: columns = {columns!r}: must be a non-empty subset of (0, 1)")
    x0 = np.asarray(position, dtype=float).reshape(2)
    dt = 2.0 * math.pi / w / n
    Z = np.zeros((2, 2), dtype=complex)
    for j in columns:
        e = np.zeros(2)
        e[j] = 1.0
        film.Start(x0, speed)
        acc = np.zeros(2, dtype=complex)
        for k in range(1, n * nP + 1):
            t = k * dt
            f = film.Advance(dt, x0 + a * math.cos(w * t) * e, -a * w * math.sin(w * t) * e, speed)
            if k > n * (nP - 1):
                acc += f * np.exp(-1j * w * t)
        Z[:, j] = -2.0 * acc / n / a
    return Z
