"""Closed-form limits of the plain (no injection) self-acting gas journal bearing.

Normalisation: W_bar = W/(p_a L D), K_bar = K C/(p_a L D), D_bar = D C Omega/(p_a L D),
Lambda = 6 mu Omega R^2/(p_a C^2), gamma = w/Omega (whirl ratio). Fixed frame of docs/gas_bearing.md
(rotation toward +theta). Derivations in docs/gas_bearing.md.
"""

import math

import numpy as np

from ..checks import CheckFinite, CheckPositive, CheckRange

__all__ = ["SmallEccentricityForce", "SmallEccentricityLoad", "ConcentricImpedance", "OcvirkLoad",
           "OcvirkCoefficients", "SommerfeldLoad", "HighBearingNumberLoad"]


def SmallEccentricityForce(bearingNumber, lengthToDiameter):
    """First-order (eps -> 0) complex force factor F_bar/eps (Ausman / Al-Bender closed form).

    F_bar = (pi/2) i Lambda/(1 + i Lambda) [1 - tanh(s L/D)/(s L/D)], s = sqrt(1 + i Lambda);
    W_bar = eps |F_bar|, tan(phi) = |Im F_bar| / |Re F_bar|.

    Example:
        >>> round(float(abs(SmallEccentricityForce(1.0, 1.0))), 5)
        0.35989
    """
    lam = CheckFinite("bearingNumber", bearingNumber)
    ld = CheckPositive("lengthToDiameter", lengthToDiameter)
    s = np.sqrt(1.0 + 1j * lam)
    return (math.pi / 2.0) * 1j * lam / (1.0 + 1j * lam) * (1.0 - np.tanh(s * ld) / (s * ld))


def SmallEccentricityLoad(bearingNumber, lengthToDiameter):
    """(W_bar/eps, attitude angle in degrees) of the eps -> 0 solution.

    Example:
        >>> w, phi = SmallEccentricityLoad(1.0, 1.0); round(phi, 2)
        74.19
    """
    f = SmallEccentricityForce(bearingNumber, lengthToDiameter)
    return float(abs(f)), math.degrees(math.atan2(abs(f.imag), abs(f.real)))


def ConcentricImpedance(bearingNumber, whirlRatio, lengthToDiameter):
    """Exact concentric (eps = 0) normalised impedance Z_bar = K_bar + i gamma D_bar (2x2 complex).

    Splits cos(theta) into e^{+-i theta}; each part solves f'' - s^2 f = b with f = 0 at both ends,
    s+^2 = 1 + i Lambda(1 + 2 gamma), b+ = -(i Lambda/2)(1 + 2 gamma),
    s-^2 = 1 - i Lambda(1 - 2 gamma), b- = (i Lambda/2)(1 - 2 gamma).

    Returns:
        2x2 complex array, row = force, column = displacement: Z_xx = Z_yy, Z_yx = -Z_xy.

    Example:
        >>> Z = ConcentricImpedance(1.0, 0.0, 1.0); round(float(Z[0, 0].real), 5), round(float(Z[0, 1].real), 5)
        (0.09805, 0.34628)
    """
    lam = CheckFinite("bearingNumber", bearingNumber)
    g = CheckFinite("whirlRatio", whirlRatio)
    ld = CheckPositive("lengthToDiameter", lengthToDiameter)
    lr = 2.0 * ld   # L/R

    def F(s2, b):
        s = np.sqrt(complex(s2))
        return -(b / s2) * (lr - (2.0 / s) * np.tanh(s * lr / 2.0))
    fp = F(1.0 + 1j * lam * (1 + 2 * g), -(1j * lam / 2.0) * (1 + 2 * g))
    fm = F(1.0 - 1j * lam * (1 - 2 * g), (1j * lam / 2.0) * (1 - 2 * g))
    zd = (1.0 / (2.0 * lr)) * math.pi * (fp + fm)   # R/(2L) = 1/(2 L/R)
    zc = (1.0 / (2.0 * lr)) * 1j * math.pi * (fp - fm)
    return np.array([[zd, -zc], [zc, zd]])


def OcvirkLoad(bearingNumber, eccentricityRatio, lengthToDiameter):
    """Short-bearing incompressible full-film (2 pi) load W_bar = (pi/6) Lambda (L/D)^2 eps/(1-eps^2)^1.5.

    Valid for Lambda -> 0 (P = 1 + Lambda P1) and L/D -> 0; attitude angle 90 degrees.

    Example:
        >>> round(OcvirkLoad(1.0, 0.5, 1.0), 5)
        0.40307
    """
    lam = CheckFinite("bearingNumber", bearingNumber)
    e = CheckRange("eccentricityRatio", eccentricityRatio, 0.0, 1.0, highOpen=True)
    ld = CheckPositive("lengthToDiameter", lengthToDiameter)
    return math.pi / 6.0 * lam * ld ** 2 * e / (1.0 - e * e) ** 1.5


def OcvirkCoefficients(eccentricityRatio):
    """Short-bearing full-film coefficients per Lambda (L/D)^2 in the line-of-centres frame.

    r along the displacement, t at +90 degrees (rotation sense). Returns a dict with the magnitudes
    'Ktr' (r-displacement -> t-force), 'Krt' (t-displacement -> r-force), 'Drr', 'Dtt' (D_bar).

    Example:
        >>> round(OcvirkCoefficients(0.5)['Drr'], 5)
        3.22453
    """
    e = CheckRange("eccentricityRatio", eccentricityRatio, 0.0, 1.0, highOpen=True)
    q = 1.0 - e * e
    return {"Ktr": math.pi / 6.0 * (1 + 2 * e * e) / q ** 2.5, "Krt": math.pi / 6.0 / q ** 1.5,
            "Drr": math.pi / 3.0 * (1 + 2 * e * e) / q ** 2.5, "Dtt": math.pi / 3.0 / q ** 1.5}


def SommerfeldLoad(bearingNumber, eccentricityRatio):
    """Long-bearing incompressible full-film load W_bar = pi Lambda eps / ((2 + eps^2) sqrt(1 - eps^2)).

    Example:
        >>> round(SommerfeldLoad(1.0, 0.5), 5)
        0.80613
    """
    lam = CheckFinite("bearingNumber", bearingNumber)
    e = CheckRange("eccentricityRatio", eccentricityRatio, 0.0, 1.0, highOpen=True)
    return math.pi * lam * e / ((2.0 + e * e) * math.sqrt(1.0 - e * e))


def HighBearingNumberLoad(eccentricityRatio):
    """Lambda -> infinity load (Elrod-Burgdorfer invariant): W_bar = sqrt(1 + 1.5 eps^2)(pi/eps)(1/sqrt(1-eps^2) - 1).

    Independent of L/D; attitude angle -> 0.

    Example:
        >>> round(HighBearingNumberLoad(0.5), 4)
        1.1398
    """
    e = CheckRange("eccentricityRatio", eccentricityRatio, 0.0, 1.0, lowOpen=True, highOpen=True)
    return math.sqrt(1.0 + 1.5 * e * e) * (math.pi / e) * (1.0 / math.sqrt(1.0 - e * e) - 1.0)
