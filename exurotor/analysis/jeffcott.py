"""Closed-form references for validating the matrix-path analyses.

* Jeffcott (Laval) rotor: point mass on a massless shaft, orthotropic support, unbalance.
* Rigid disc on a massless shaft: gyroscopic forward/backward whirl frequencies.
* Rigid rotor (4 DOF) on two anisotropic undamped bearings: the characteristic polynomial
  ``det(lambda^2 M + lambda Omega G + K)`` written out by hand and solved with ``numpy.roots``
  (a path independent of the state-space eigen-solver).

Signs and coordinates follow docs/conventions.md.
"""

import math
from dataclasses import dataclass

import numpy as np
from numpy.polynomial import polynomial as P

from ..checks import CheckFinite, CheckNonNegative, CheckPositive
from ..errors import InputError

__all__ = ["JeffcottResponse", "JeffcottCriticalSpeed", "CentredDiscFrequencies", "CentredDiscResult",
           "DiscWhirlFrequencies", "CantileverStiffness", "RigidRotorCharacteristicPolynomial",
           "RigidRotorEigenvalues"]


def JeffcottResponse(mass, kx, ky, cx, cy, unbalance, speed, phase=0.0):
    """Steady unbalance response of the Jeffcott rotor (complex amplitudes, 0-peak).

    ``m x'' + cx x' + kx x = U w^2 cos(w t + phase)``, ``m y'' + cy y' + ky y = U w^2 sin(w t + phase)``
    give ``X = U w^2 e^{i phase} / (kx - m w^2 + i cx w)`` and
    ``Y = -i U w^2 e^{i phase} / (ky - m w^2 + i cy w)`` with ``x(t) = Re(X e^{i w t})``.

    Args:
        mass: m (kg), > 0.
        kx, ky: support stiffnesses (N/m), >= 0.
        cx, cy: damping (N s/m), >= 0.
        unbalance: U = m e (kg m), >= 0.
        speed: w (rad/s), scalar or array.
        phase: unbalance angle at t = 0 (rad).

    Returns:
        (X, Y) complex (same shape as speed); amplitude ``abs(X)``, phase ``degrees(angle(X))``.

    Example:
        >>> X, Y = JeffcottResponse(1.0, 1e4, 1e4, 0.0, 0.0, 1e-4, 0.0)
        >>> float(abs(X))
        0.0
    """
    w = "JeffcottResponse"
    m = CheckPositive("mass", mass, where=w)
    kx = CheckNonNegative("kx", kx, where=w)
    ky = CheckNonNegative("ky", ky, where=w)
    cx = CheckNonNegative("cx", cx, where=w)
    cy = CheckNonNegative("cy", cy, where=w)
    U = CheckNonNegative("unbalance", unbalance, where=w)
    ph = CheckFinite("phase", phase, where=w)
    om = np.asarray(speed, dtype=float)
    F = U * om ** 2 * np.exp(1j * ph)
    with np.errstate(divide="ignore", invalid="ignore"):
        X = F / (kx - m * om ** 2 + 1j * cx * om)
        Y = -1j * F / (ky - m * om ** 2 + 1j * cy * om)
    return X, Y


def JeffcottCriticalSpeed(mass, stiffness):
    """Undamped critical speed sqrt(k/m) (rad/s) of the Jeffcott rotor.

    Example:
        >>> JeffcottCriticalSpeed(4.0, 1.6e5)
        200.0
    """
    m = CheckPositive("mass", mass, where="JeffcottCriticalSpeed")
    k = CheckPositive("stiffness", stiffness, where="JeffcottCriticalSpeed")
    return math.sqrt(k / m)


@dataclass(frozen=True)
class CentredDiscResult:
    """Whirl frequencies (rad/s) of a centred disc (see :func:`CentredDiscFrequencies`).

    Attributes:
        translation: sqrt(k/m), forward and backward alike.
        tiltForward, tiltBackward: the forward (stiffened) and backward tilt frequencies.
    """
    translation: float
    tiltForward: float
    tiltBackward: float


def CentredDiscFrequencies(mass, polarInertia, diametralInertia, stiffness, tiltStiffness, speed):
    """Whirl frequencies of a disc at mid-span of a simply supported massless shaft.

    Translation and tilt decouple. Translation: ``w = sqrt(k/m)`` (forward and backward).
    Tilt: ``Jd w^2 - Jp Omega w - k_theta = 0`` (forward) and ``Jd w^2 + Jp Omega w - k_theta = 0``
    (backward), positive roots. For a shaft of length L: k = 48 EI/L^3, k_theta = 12 EI/L.

    Args:
        mass, polarInertia, diametralInertia: m (kg), Jp, Jd (kg m^2).
        stiffness: k (N/m); tiltStiffness: k_theta (N m/rad).
        speed: Omega (rad/s).

    Returns:
        :class:`CentredDiscResult` (rad/s).

    Example:
        >>> f = CentredDiscFrequencies(10.0, 0.1, 0.05, 1e6, 1e4, 0.0)
        >>> round(f.tiltForward, 6) == round(math.sqrt(1e4 / 0.05), 6)
        True
    """
    w = "CentredDiscFrequencies"
    m = CheckPositive("mass", mass, where=w)
    Jp = CheckNonNegative("polarInertia", polarInertia, where=w)
    Jd = CheckPositive("diametralInertia", diametralInertia, where=w)
    k = CheckPositive("stiffness", stiffness, where=w)
    kt = CheckPositive("tiltStiffness", tiltStiffness, where=w)
    Om = CheckFinite("speed", speed, where=w)
    root = math.sqrt((Jp * Om) ** 2 + 4.0 * Jd * kt)
    return CentredDiscResult(translation=math.sqrt(k / m), tiltForward=(Jp * Om + root) / (2.0 * Jd),
                             tiltBackward=(-Jp * Om + root) / (2.0 * Jd))


def CantileverStiffness(youngsModulus, areaMoment, length):
    """2x2 stiffness of the free end of a massless cantilever in one plane, coordinates (x, dx/dz).

    ``K = EI/L^3 [[12, -6L], [-6L, 4L^2]]`` (the inverse of the flexibility
    ``[[L^3/3EI, L^2/2EI], [L^2/2EI, L/EI]]``).

    Example:
        >>> CantileverStiffness(1.0, 1.0, 1.0).tolist()
        [[12.0, -6.0], [-6.0, 4.0]]
    """
    w = "CantileverStiffness"
    E = CheckPositive("youngsModulus", youngsModulus, where=w)
    I = CheckPositive("areaMoment", areaMoment, where=w)
    L = CheckPositive("length", length, where=w)
    return E * I / L ** 3 * np.array([[12.0, -6.0 * L], [-6.0 * L, 4.0 * L * L]])


def DiscWhirlFrequencies(mass, polarInertia, diametralInertia, planeStiffness, speed):
    """Forward and backward whirl frequencies of a rigid disc on a massless isotropic shaft.

    In one plane the shaft holds the disc with the 2x2 stiffness ``planeStiffness`` on
    (x, thetaY = dx/dz); the other plane is the same on (y, -thetaX). With u = x + i y and
    p = thetaY - i thetaX a forward whirl ``e^{i w t}`` (w > 0) or backward one (w < 0) solves

        det [[k11 - m w^2, k12], [k21, k22 - Jd w^2 + Jp Omega w]] = 0,

    a quartic in w; its positive roots are forward, the magnitudes of its negative roots backward.

    Args:
        mass, polarInertia, diametralInertia: m (kg), Jp, Jd (kg m^2).
        planeStiffness: 2x2 (N/m, N/rad; N, N m/rad), e.g. :func:`CantileverStiffness`.
        speed: Omega (rad/s).

    Returns:
        (forward, backward): sorted arrays of frequencies (rad/s).

    Example:
        >>> fw, bw = DiscWhirlFrequencies(1.0, 0.0, 1.0, [[4.0, 0.0], [0.0, 9.0]], 0.0)
        >>> np.round(fw, 9).tolist(), np.round(bw, 9).tolist()
        ([2.0, 3.0], [2.0, 3.0])
    """
    w = "DiscWhirlFrequencies"
    m = CheckPositive("mass", mass, where=w)
    Jp = CheckNonNegative("polarInertia", polarInertia, where=w)
    Jd = CheckPositive("diametralInertia", diametralInertia, where=w)
    Om = CheckFinite("speed", speed, where=w)
    k = np.asarray(planeStiffness, dtype=float)
    if k.shape != (2, 2) or not np.all(np.isfinite(k)):
        raise InputError(f"{w}: planeStiffness has shape {k.shape}: must be a finite 2x2 array")
    # coefficients in increasing powers of w
    a = P.polyadd([k[0, 0]], [0.0, 0.0, -m])                 # k11 - m w^2
    d = [k[1, 1], Jp * Om, -Jd]                               # k22 + Jp Om w - Jd w^2
    poly = P.polysub(P.polymul(a, d), [k[0, 1] * k[1, 0]])
    roots = np.roots(poly[::-1])
    roots = roots[np.abs(roots.imag) <= 1e-9 * np.maximum(np.abs(roots), 1.0)].real
    return np.sort(roots[roots > 0]), np.sort(-roots[roots < 0])


def RigidRotorCharacteristicPolynomial(mass, polarInertia, diametralInertia, bearings, speed,
                                       centerOfMass=0.0):
    """Coefficients of det(lambda^2 M + lambda Omega G + K) of the undamped 4-DOF rigid rotor.

    Ordering the coordinates as [x, thetaY | y, thetaX], the x-plane block is
    ``P = lambda^2 diag(m, Jd) + Kx`` and the y-plane block ``R = lambda^2 diag(m, Jd) + Ky``;
    the gyroscopic terms couple only thetaY and thetaX (entries -lambda Omega Jp and
    +lambda Omega Jp), so by the Schur complement

        det = det(P) det(R) + lambda^2 Omega^2 Jp^2 P00 R00.

    With bearings i at arm a_i = z_i - zCOM: Kx = sum kx_i [[1, a_i], [a_i, a_i^2]],
    Ky = sum ky_i [[1, -a_i], [-a_i, a_i^2]] (on (y, thetaX)).

    Args:
        mass, polarInertia, diametralInertia: m (kg), Jp, Jd (kg m^2).
        bearings: sequence of (z (m), kx (N/m), ky (N/m)) -- no cross-coupling, no damping.
        speed: Omega (rad/s).
        centerOfMass: zCOM (m).

    Returns:
        ndarray of polynomial coefficients in increasing powers of lambda (degree 8).

    Example:
        >>> c = RigidRotorCharacteristicPolynomial(1.0, 0.0, 1.0, [(-1.0, 1.0, 1.0), (1.0, 1.0, 1.0)], 0.0)
        >>> c.tolist()[:1]
        [16.0]
    """
    w = "RigidRotorCharacteristicPolynomial"
    m = CheckPositive("mass", mass, where=w)
    Jp = CheckNonNegative("polarInertia", polarInertia, where=w)
    Jd = CheckPositive("diametralInertia", diametralInertia, where=w)
    Om = CheckFinite("speed", speed, where=w)
    zc = CheckFinite("centerOfMass", centerOfMass, where=w)
    Kx = np.zeros((2, 2))
    Ky = np.zeros((2, 2))
    for i, b in enumerate(bearings):
        if len(b) != 3:
            raise InputError(f"{w}: bearings[{i}] = {b!r}: must be (z, kx, ky)")
        z, kx, ky = (CheckFinite(f"bearings[{i}][{j}]", v, where=w) for j, v in enumerate(b))
        a = z - zc
        Kx += kx * np.array([[1.0, a], [a, a * a]])
        Ky += ky * np.array([[1.0, -a], [-a, a * a]])

    def Block(Kp):
        p00 = [Kp[0, 0], 0.0, m]
        p11 = [Kp[1, 1], 0.0, Jd]
        det = P.polysub(P.polymul(p00, p11), [Kp[0, 1] * Kp[1, 0]])
        return p00, det

    px00, detP = Block(Kx)
    py00, detR = Block(Ky)
    gyro = P.polymul([0.0, 0.0, (Om * Jp) ** 2], P.polymul(px00, py00))
    return P.polyadd(P.polymul(detP, detR), gyro)


def RigidRotorEigenvalues(mass, polarInertia, diametralInertia, bearings, speed, centerOfMass=0.0):
    """Roots of :func:`RigidRotorCharacteristicPolynomial` (8 values, Newton-polished).

    The polynomial is even in lambda (undamped), so it is solved in s = lambda^2 (degree 4) and
    each root polished with Newton steps on the full polynomial. Simple roots come out to about
    1e-14 relative; a root of multiplicity p (isotropic bearings) only to about eps^(1/p).

    Returns:
        complex eigenvalues with Im > 0, sorted by Im (rad/s), purely imaginary for a stable rotor.

    Example:
        >>> lam = RigidRotorEigenvalues(1.0, 0.0, 1.0, [(-1.0, 1.0, 2.0), (1.0, 3.0, 4.0)], 0.0)
        >>> np.round(lam.imag, 6).tolist()   # eig [[4, 2], [2, 4]] = 2, 6; [[6, 2], [2, 6]] = 4, 8
        [1.414214, 2.0, 2.44949, 2.828427]
    """
    c = RigidRotorCharacteristicPolynomial(mass, polarInertia, diametralInertia, bearings, speed,
                                           centerOfMass)
    cs = c[0::2]                                  # coefficients of s^0 .. s^4
    scale = np.abs(cs).max()
    s = np.roots((cs / scale)[::-1])
    lam = np.sqrt(s.astype(complex))
    lam = np.where(lam.imag < 0, -lam, lam)
    dc = P.polyder(c)
    for _ in range(3):
        f = P.polyval(lam, c)
        df = P.polyval(lam, dc)
        with np.errstate(divide="ignore", invalid="ignore"):
            trial = lam - f / df
        # keep a step only where it lowers |f| (repeated roots make df vanish)
        better = np.isfinite(trial) & (np.abs(P.polyval(trial, c)) < np.abs(f))
        lam = np.where(better, trial, lam)
    return lam[np.argsort(lam.imag)]
