"""Closed-form natural frequencies of a uniform simply supported (pinned-pinned) beam.

The references the FE shaft is validated against. All frequencies in rad/s. For the pinned-pinned
beam every theory has the exact mode shape ``w = sin(n pi z / L)`` (the section rotation
``psi ~ cos(n pi z / L)``), so each frequency follows from the wavenumber ``k = n pi / L``:

* Euler-Bernoulli:  omega^2 = E I k^4 / (rho A)
* Rayleigh (rotary inertia):  omega^2 = E I k^4 / (rho A + rho I k^2)
* Timoshenko (shear and rotary inertia): the lower root of

      rho^2 A I omega^4 - (rho I kappa G A k^2 + rho A E I k^2 + rho A kappa G A) omega^2
          + kappa G A E I k^4 = 0,

  obtained by inserting ``w = W sin(kz)``, ``psi = Psi cos(kz)`` into
  ``rho A w'' = kappa G A (w_zz - psi_z)``, ``rho I psi'' = E I psi_zz + kappa G A (w_z - psi)``.

Sources: S. M. Han, H. Benaroya, T. Wei, "Dynamics of transversely vibrating beams using four
engineering theories", J. Sound Vib. 225 (1999) 935-988 (simply supported case, sections 3-6);
R. D. Blevins, Formulas for Natural Frequency and Mode Shape (1979), table 8-1 (Euler-Bernoulli).

Example:
    >>> import math
    >>> A, I = math.pi * 0.05**2 / 4, math.pi * 0.05**4 / 64
    >>> round(SimplySupportedEulerBernoulli(1, 1.0, 7810.0, 211e9, A, I), 2)
    641.25
"""

import math

from ..checks import CheckInteger, CheckPositive, CheckRange

__all__ = ["SimplySupportedEulerBernoulli", "SimplySupportedRayleigh", "SimplySupportedTimoshenko"]


def _Common(where, modeNumber, length, density, youngsModulus, area, areaMoment):
    n = CheckInteger("modeNumber", modeNumber, low=1, where=where)
    L = CheckPositive("length", length, where=where)
    rho = CheckPositive("density", density, where=where)
    E = CheckPositive("youngsModulus", youngsModulus, where=where)
    A = CheckPositive("area", area, where=where)
    I = CheckPositive("areaMoment", areaMoment, where=where)
    return n * math.pi / L, rho, E, A, I


def SimplySupportedEulerBernoulli(modeNumber, length, density, youngsModulus, area, areaMoment):
    """omega_n = (n pi / L)^2 sqrt(E I / (rho A)) (rad/s), Euler-Bernoulli beam, pinned-pinned.

    Args:
        modeNumber: n >= 1.
        length: L (m).
        density: rho (kg/m^3).
        youngsModulus: E (Pa).
        area: A (m^2).
        areaMoment: second moment of area I (m^4).

    Example:
        >>> round(SimplySupportedEulerBernoulli(2, 2.0, 1.0, 1.0, 1.0, 1.0) / math.pi**2, 12)
        1.0
    """
    k, rho, E, A, I = _Common("SimplySupportedEulerBernoulli", modeNumber, length, density,
                              youngsModulus, area, areaMoment)
    return k * k * math.sqrt(E * I / (rho * A))


def SimplySupportedRayleigh(modeNumber, length, density, youngsModulus, area, areaMoment):
    """omega_n = sqrt(E I k^4 / (rho A + rho I k^2)), k = n pi / L (rad/s): Rayleigh beam, pinned-pinned.

    Arguments as :func:`SimplySupportedEulerBernoulli`.

    Example:
        >>> eb = SimplySupportedEulerBernoulli(1, 1.0, 7810.0, 211e9, 1e-3, 1e-7)
        >>> bool(SimplySupportedRayleigh(1, 1.0, 7810.0, 211e9, 1e-3, 1e-7) < eb)
        True
    """
    k, rho, E, A, I = _Common("SimplySupportedRayleigh", modeNumber, length, density,
                              youngsModulus, area, areaMoment)
    return math.sqrt(E * I * k ** 4 / (rho * A + rho * I * k * k))


def SimplySupportedTimoshenko(modeNumber, length, density, youngsModulus, shearModulus, area,
                              areaMoment, shearCoefficient):
    """Lowest (flexural) root omega_n (rad/s) of the Timoshenko frequency equation, pinned-pinned.

    omega^2 = 2 c / (b + sqrt(b^2 - 4 a c)) with a = rho^2 A I,
    b = rho I kappa G A k^2 + rho A E I k^2 + rho A kappa G A, c = kappa G A E I k^4, k = n pi / L
    (the lower root of the quadratic of the module docstring, written without cancellation).

    Args:
        modeNumber, length, density, youngsModulus, area, areaMoment: as
            :func:`SimplySupportedEulerBernoulli`.
        shearModulus: G (Pa).
        shearCoefficient: kappa in (0, 1].

    Example:
        >>> A, I = math.pi * 0.1**2 / 4, math.pi * 0.1**4 / 64
        >>> wt = SimplySupportedTimoshenko(1, 1.0, 7810.0, 211e9, 81.2e9, A, I, 0.886)
        >>> bool(wt < SimplySupportedRayleigh(1, 1.0, 7810.0, 211e9, A, I))
        True
    """
    w = "SimplySupportedTimoshenko"
    k, rho, E, A, I = _Common(w, modeNumber, length, density, youngsModulus, area, areaMoment)
    G = CheckPositive("shearModulus", shearModulus, where=w)
    kappa = CheckRange("shearCoefficient", shearCoefficient, 0.0, 1.0, lowOpen=True, where=w)
    kGA = kappa * G * A
    b = rho * I * kGA * k * k + rho * A * E * I * k * k + rho * A * kGA
    c = kGA * E * I * k ** 4
    # with b = p + q + r and a c = p q the discriminant is (p - q)^2 + r^2 + 2 r (p + q) > 0
    p, q, r = rho * I * kGA * k * k, rho * A * E * I * k * k, rho * A * kGA
    disc = (p - q) ** 2 + r * r + 2.0 * r * (p + q)
    return math.sqrt(2.0 * c / (b + math.sqrt(disc)))

