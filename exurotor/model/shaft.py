"""Rotating Timoshenko shaft element (Nelson 1980) in the coordinate order of docs/conventions.md.

Element coordinates (two nodes, four each)::

    q = [x1, y1, thetaX1, thetaY1, x2, y2, thetaX2, thetaY2],   thetaX = -dy/dz, thetaY = +dx/dz

(for a Timoshenko beam thetaX, thetaY are the rotations of the cross-section, which differ from the
slopes by the shear angle).

Derivation. Each bending plane uses the standard planar element on ``[w1, psi1, w2, psi2]`` with
the rotation psi positive with dw/dz and the *interdependent* interpolation of Nelson (1980): cubic
displacement and quadratic rotation shape functions that solve the static Timoshenko equations
exactly, with the shear parameter ``Phi = 12 E I / (kappa G A L^2)``. With xi = z/L:

    N1 = (1 - 3xi^2 + 2xi^3 + Phi (1 - xi)) / (1+Phi)        Nr1 = 6 (xi^2 - xi) / (L (1+Phi))
    N2 = L (xi - 2xi^2 + xi^3 + Phi (xi - xi^2)/2) / (1+Phi)  Nr2 = (3xi^2 - (4+Phi) xi + 1+Phi) / (1+Phi)
    N3 = (3xi^2 - 2xi^3 + Phi xi) / (1+Phi)                  Nr3 = -Nr1
    N4 = L (xi^3 - xi^2 - Phi (xi - xi^2)/2) / (1+Phi)        Nr4 = (3xi^2 - (2-Phi) xi) / (1+Phi)

    M_T = rho A  int N^T N dz,  M_R = rho I int Nr^T Nr dz,
    K   = E I int Nr'^T Nr' dz + kappa G A int (N' - Nr)^T (N' - Nr) dz

(closed forms in :func:`PlaneMatrices`). In the x-z plane ``[w, psi] = [x, thetaY]``; in the y-z plane
``[w, psi] = [y, -thetaX]``, so the y-plane matrices are the planar ones with the signs of all
translation-rotation couplings flipped (``S K S``, ``S = diag(1, -1, 1, -1)``).

Gyroscopic matrix. The spinning section has polar inertia rho*Ip per length (Ip = 2 I); with the
rotation fields thetaY = Nr T_x q and thetaX = -Nr T_y q (T_x, T_y pick the plane coordinates,
T_y with the signs S) the gyroscopic virtual work of a distributed disc gives

    G = rho Ip int (NthetaX^T NthetaY - NthetaY^T NthetaX) dz = 2 (T_x^T M_R T_y - T_y^T M_R T_x),

which for each node behaves like a disc: ``G[thetaX, thetaY] > 0``, as in docs/conventions.md.

Tapered elements. With ``outerDiameterRight``/``innerDiameterRight`` the diameters vary
linearly from the left to the right node. The same interpolation is used (Phi from the section at
mid-length) and the integrals above are evaluated with the section properties A(z), I(z) of each
point by 6-point Gauss-Legendre quadrature, which is exact here: the integrands are polynomials of
degree <= 8 in z. For a uniform element this reproduces the closed forms to rounding.

Layered sections. :class:`LayeredShaftElement` is several elements over one node span (a sleeve, a
shrunk-on hub, a mass-only layer of negligible stiffness): its matrices are the sums of the layers'
matrices, as ROSS does for elements that share a node span.

References:
    H. D. Nelson, "A finite rotating shaft element using Timoshenko beam theory",
    J. Mech. Design 102 (1980) 793-803.
    G. R. Cowper, "The shear coefficient in Timoshenko's beam theory", J. Appl. Mech. 33 (1966) 335-340.
"""

import math

import numpy as np

from ..checks import CheckNonNegative, CheckPositive, CheckRange
from ..errors import InputError
from .material import Material

__all__ = ["ShaftElement", "LayeredShaftElement", "CowperShearCoefficient", "PlaneMatrices",
           "PlaneShapeFunctions", "PlaneMatricesByQuadrature"]

# element coordinates of the two bending planes, in planar order [w1, psi1, w2, psi2]
_PX = np.array([0, 3, 4, 7])          # x-z plane: [x1, thetaY1, x2, thetaY2], psi = +thetaY
_PY = np.array([1, 2, 5, 6])          # y-z plane: [y1, thetaX1, y2, thetaX2], psi = -thetaX
_S = np.array([1.0, -1.0, 1.0, -1.0])  # sign of the y-plane coordinates in planar form
_SS = np.outer(_S, _S)
_IXX = np.ix_(_PX, _PX)
_IYY = np.ix_(_PY, _PY)
_IXY = np.ix_(_PX, _PY)
_IYX = np.ix_(_PY, _PX)


def CowperShearCoefficient(poissonRatio, diameterRatio=0.0):
    """Shear coefficient kappa of a solid or hollow circular section after Cowper (1966).

    kappa = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu) (1 + m^2)^2 + (20 + 12 nu) m^2),  m = Di/Do;
    for a solid section (m = 0) kappa = 6 (1 + nu) / (7 + 6 nu).

    Args:
        poissonRatio: nu, in (-1, 0.5).
        diameterRatio: m = innerDiameter / outerDiameter, in [0, 1).

    Example:
        >>> round(CowperShearCoefficient(0.3), 4)
        0.8864
    """
    w = "CowperShearCoefficient"
    nu = CheckRange("poissonRatio", poissonRatio, -1.0, 0.5, lowOpen=True, highOpen=True, where=w)
    m = CheckRange("diameterRatio", diameterRatio, 0.0, 1.0, highOpen=True, where=w)
    m2 = m * m
    a = (1.0 + m2) ** 2
    return 6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2)


def PlaneShapeFunctions(xi, length, phi=0.0):
    """Planar shape functions (N, Nr) at xi = z/L (array-like) on ``[w1, psi1, w2, psi2]``.

    Returns two arrays of shape ``(len(xi), 4)``: displacement w = N q and rotation psi = Nr q
    (see the module docstring; phi = 0 gives the Hermite cubics and their derivative).

    Example:
        >>> N, Nr = PlaneShapeFunctions([0.0, 1.0], 2.0)
        >>> (N.round(12) + 0.0).tolist(), (Nr.round(12) + 0.0).tolist()
        ([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]], [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
    """
    x = np.atleast_1d(np.asarray(xi, dtype=float))
    L, p = float(length), float(phi)
    d = 1.0 + p
    x2, x3 = x * x, x * x * x
    N = np.stack([(1.0 - 3.0 * x2 + 2.0 * x3 + p * (1.0 - x)) / d,
                  L * (x - 2.0 * x2 + x3 + 0.5 * p * (x - x2)) / d,
                  (3.0 * x2 - 2.0 * x3 + p * x) / d,
                  L * (x3 - x2 - 0.5 * p * (x - x2)) / d], axis=1)
    r = 6.0 * (x2 - x) / (L * d)
    Nr = np.stack([r, (3.0 * x2 - (4.0 + p) * x + d) / d, -r, (3.0 * x2 - (2.0 - p) * x) / d], axis=1)
    return N, Nr


def PlaneMatrices(length, rhoA, rhoI, EI, phi):
    """Closed-form planar Timoshenko matrices (M_T, M_R, K), each 4x4, on ``[w1, psi1, w2, psi2]``.

    Args:
        length: L (m).
        rhoA: mass per length rho*A (kg/m).
        rhoI: diametral rotary inertia per length rho*I (kg m).
        EI: bending stiffness (N m^2).
        phi: shear parameter 12 E I / (kappa G A L^2), 0 for Euler-Bernoulli.

    Example:
        >>> MT, MR, K = PlaneMatrices(1.0, 420.0, 0.0, 1.0, 0.0)
        >>> float(MT[0, 0]), float(K[0, 0])
        (156.0, 12.0)
    """
    L, p = float(length), float(phi)
    L2 = L * L
    p2 = p * p
    d = 1.0 + p
    m1 = 13.0 / 35.0 + 7.0 * p / 10.0 + p2 / 3.0
    m2 = (11.0 / 210.0 + 11.0 * p / 120.0 + p2 / 24.0) * L
    m3 = 9.0 / 70.0 + 3.0 * p / 10.0 + p2 / 6.0
    m4 = (13.0 / 420.0 + 3.0 * p / 40.0 + p2 / 24.0) * L
    m5 = (1.0 / 105.0 + p / 60.0 + p2 / 120.0) * L2
    m6 = (1.0 / 140.0 + p / 60.0 + p2 / 120.0) * L2
    MT = (rhoA * L / (d * d)) * np.array([[m1, m2, m3, -m4],
                                           [m2, m5, m4, -m6],
                                           [m3, m4, m1, -m2],
                                           [-m4, -m6, -m2, m5]])
    r1 = 6.0 / 5.0
    r2 = (1.0 / 10.0 - p / 2.0) * L
    r3 = (2.0 / 15.0 + p / 6.0 + p2 / 3.0) * L2
    r4 = (1.0 / 30.0 + p / 6.0 - p2 / 6.0) * L2
    MR = (rhoI / (L * d * d)) * np.array([[r1, r2, -r1, r2],
                                           [r2, r3, -r2, -r4],
                                           [-r1, -r2, r1, -r2],
                                           [r2, -r4, -r2, r3]])
    K = (EI / (L2 * L * d)) * np.array([[12.0, 6.0 * L, -12.0, 6.0 * L],
                                         [6.0 * L, (4.0 + p) * L2, -6.0 * L, (2.0 - p) * L2],
                                         [-12.0, -6.0 * L, 12.0, -6.0 * L],
                                         [6.0 * L, (2.0 - p) * L2, -6.0 * L, (4.0 + p) * L2]])
    return MT, MR, K


#: Gauss-Legendre points (on [0, 1]) and weights; 6 points integrate degree 11 exactly
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(6)
_GAUSS_X = 0.5 * (_GAUSS_X + 1.0)
_GAUSS_W = 0.5 * _GAUSS_W


def _PlaneShapeDerivatives(xi, length, phi):
    """d/dz of the planar shape functions (N', Nr'), each (len(xi), 4)."""
    x = np.atleast_1d(np.asarray(xi, dtype=float))
    L, p = float(length), float(phi)
    d = 1.0 + p
    x2 = x * x
    dN = np.stack([(-6.0 * x + 6.0 * x2 - p) / (d * L),
                   (1.0 - 4.0 * x + 3.0 * x2 + 0.5 * p * (1.0 - 2.0 * x)) / d,
                   (6.0 * x - 6.0 * x2 + p) / (d * L),
                   (3.0 * x2 - 2.0 * x - 0.5 * p * (1.0 - 2.0 * x)) / d], axis=1)
    r = 6.0 * (2.0 * x - 1.0) / (L * L * d)
    dNr = np.stack([r, (6.0 * x - (4.0 + p)) / (L * d), -r, (6.0 * x - (2.0 - p)) / (L * d)], axis=1)
    return dN, dNr


def PlaneMatricesByQuadrature(length, rhoA, rhoI, EI, kGA, phi):
    """Planar Timoshenko matrices (M_T, M_R, K) of a section varying along the element.

    The energy integrals of the module docstring evaluated by 6-point Gauss-Legendre quadrature,
    with the section properties given as functions of xi = z/L (each returns an array for an array).

    Args:
        length: L (m).
        rhoA, rhoI, EI, kGA: callables xi -> rho*A (kg/m), rho*I (kg m), E*I (N m^2), kappa*G*A (N).
        phi: shear parameter of the interpolation (0 for Euler-Bernoulli; kGA is then not used).

    Example:
        >>> c = lambda v: (lambda xi: np.full_like(xi, v))
        >>> MT, MR, K = PlaneMatricesByQuadrature(1.0, c(420.0), c(0.0), c(1.0), c(1.0), 0.0)
        >>> round(float(MT[0, 0]), 9), round(float(K[0, 0]), 9)
        (156.0, 12.0)
    """
    L = float(length)
    x, w = _GAUSS_X, _GAUSS_W * L
    N, Nr = PlaneShapeFunctions(x, L, phi)
    dN, dNr = _PlaneShapeDerivatives(x, L, phi)
    MT = np.einsum("q,qi,qj->ij", w * rhoA(x), N, N)
    MR = np.einsum("q,qi,qj->ij", w * rhoI(x), Nr, Nr)
    K = np.einsum("q,qi,qj->ij", w * EI(x), dNr, dNr)
    if phi != 0.0:
        g = dN - Nr
        K = K + np.einsum("q,qi,qj->ij", w * kGA(x), g, g)
    return MT, MR, K


def _ToElement(P):
    """8x8 element matrix of a planar 4x4 matrix P used in both bending planes."""
    E = np.zeros((8, 8))
    E[_IXX] = P
    E[_IYY] = _SS * P
    return E


class ShaftElement:
    """Uniform circular (solid or hollow) rotating shaft element, 2 nodes x 4 coordinates.

    Args:
        length: L (m), > 0.
        outerDiameter: Do (m), > 0.
        material: a :class:`~exurotor.model.material.Material`.
        innerDiameter: Di (m), 0 <= Di < Do.
        shearDeformation: include shear (Timoshenko); False gives Euler-Bernoulli (Phi = 0).
        rotaryInertia: include the diametral rotary inertia rho*I of the section in the mass matrix.
        gyroscopic: include the gyroscopic matrix of the spinning section (rho*Ip, Ip = 2 I).
        shearCoefficient: kappa in (0, 1]; default Cowper (1966) for the hollow circle,
            kappa = 6(1+nu)(1+m^2)^2 / ((7+6nu)(1+m^2)^2 + (20+12nu)m^2), m = Di/Do
            (:func:`CowperShearCoefficient`; for a tapered element at mid-length).
        outerDiameterRight: Do at the right node (m), > 0; default outerDiameter (uniform). With it
            (or innerDiameterRight) the element is tapered: outerDiameter, innerDiameter are then the
            left-node values and both diameters vary linearly along the element.
        innerDiameterRight: Di at the right node (m), 0 <= Di < Do there; default innerDiameter.

    Attributes (read-only): area A (m^2), areaMoment I (m^4), polarAreaMoment Ip = 2I (m^4),
    mass rho*A*L (kg), phi (shear parameter), isTapered, and the arguments above. For a tapered
    element area is the mean area (mass / (rho L)) and areaMoment, phi those of the mid-length section.

    The matrices are in the order of the module docstring and follow ``M q'' + (C + Omega G) q' + K q = f``.

    Example:
        >>> from exurotor.model.material import STEEL
        >>> e = ShaftElement(0.25, 0.05, STEEL)
        >>> e.MassMatrix().shape, round(e.mass, 4)
        ((8, 8), 3.8337)
        >>> bool(e.GyroscopicMatrix()[2, 3] > 0)
        True
    """

    __slots__ = ("_length", "_outerDiameter", "_innerDiameter", "_outerDiameterRight",
                 "_innerDiameterRight", "_material", "_shearDeformation", "_rotaryInertia",
                 "_gyroscopic", "_kappa", "_kappaGiven", "_cache")

    def __init__(self, length, outerDiameter, material, innerDiameter=0.0, shearDeformation=True,
                 rotaryInertia=True, gyroscopic=True, shearCoefficient=None, outerDiameterRight=None,
                 innerDiameterRight=None):
        w = "ShaftElement"
        self._length = CheckPositive("length", length, where=w)
        self._outerDiameter = CheckPositive("outerDiameter", outerDiameter, where=w)
        self._innerDiameter = CheckNonNegative("innerDiameter", innerDiameter, where=w)
        if self._innerDiameter >= self._outerDiameter:
            raise InputError(f"{w}: innerDiameter = {innerDiameter!r}: allowed range "
                             f"[0, outerDiameter = {self._outerDiameter!r})")
        self._outerDiameterRight = (self._outerDiameter if outerDiameterRight is None else
                                    CheckPositive("outerDiameterRight", outerDiameterRight, where=w))
        self._innerDiameterRight = (self._innerDiameter if innerDiameterRight is None else
                                    CheckNonNegative("innerDiameterRight", innerDiameterRight, where=w))
        if self._innerDiameterRight >= self._outerDiameterRight:
            raise InputError(f"{w}: innerDiameterRight = {self._innerDiameterRight!r}: allowed range "
                             f"[0, outerDiameterRight = {self._outerDiameterRight!r})")
        if not isinstance(material, Material):
            raise InputError(f"{w}: material = {material!r}: must be a Material")
        self._material = material
        for n, v in (("shearDeformation", shearDeformation), ("rotaryInertia", rotaryInertia),
                     ("gyroscopic", gyroscopic)):
            if not isinstance(v, (bool, np.bool_)):
                raise InputError(f"{w}: {n} = {v!r}: must be True or False")
        self._shearDeformation = bool(shearDeformation)
        self._rotaryInertia = bool(rotaryInertia)
        self._gyroscopic = bool(gyroscopic)
        self._kappaGiven = shearCoefficient is not None
        if shearCoefficient is None:
            Do, Di = self._Diameters(0.5)
            self._kappa = CowperShearCoefficient(material.poissonRatio, float(Di / Do))
        else:
            self._kappa = CheckRange("shearCoefficient", shearCoefficient, 0.0, 1.0, lowOpen=True, where=w)
        self._cache = None

    length = property(lambda self: self._length, doc="L (m)")
    outerDiameter = property(lambda self: self._outerDiameter, doc="Do (m)")
    innerDiameter = property(lambda self: self._innerDiameter, doc="Di (m)")
    material = property(lambda self: self._material, doc="Material")
    shearDeformation = property(lambda self: self._shearDeformation, doc="Timoshenko shear on/off")
    rotaryInertia = property(lambda self: self._rotaryInertia, doc="rotary inertia on/off")
    gyroscopic = property(lambda self: self._gyroscopic, doc="gyroscopic matrix on/off")
    outerDiameterRight = property(lambda self: self._outerDiameterRight, doc="Do at the right node (m)")
    innerDiameterRight = property(lambda self: self._innerDiameterRight, doc="Di at the right node (m)")
    shearCoefficient = property(lambda self: self._kappa, doc="kappa used (given or Cowper)")
    shearCoefficientGiven = property(lambda self: self._kappaGiven,
                                     doc="True if kappa was given (not the Cowper default)")

    @property
    def isTapered(self):
        """True if a diameter differs between the two nodes."""
        return (self._outerDiameterRight != self._outerDiameter
                or self._innerDiameterRight != self._innerDiameter)

    def _Diameters(self, xi):
        """(Do, Di) at xi = z/L (linear between the nodes)."""
        xi = np.asarray(xi, dtype=float)
        Do = self._outerDiameter + (self._outerDiameterRight - self._outerDiameter) * xi
        Di = self._innerDiameter + (self._innerDiameterRight - self._innerDiameter) * xi
        return Do, Di

    def SectionArea(self, xi):
        """A(xi) = pi (Do^2 - Di^2) / 4 at xi = z/L (m^2; array for an array)."""
        Do, Di = self._Diameters(xi)
        return math.pi * (Do ** 2 - Di ** 2) / 4.0

    def SectionAreaMoment(self, xi):
        """I(xi) = pi (Do^4 - Di^4) / 64 at xi = z/L (m^4)."""
        Do, Di = self._Diameters(xi)
        return math.pi * (Do ** 4 - Di ** 4) / 64.0

    def MassPerLength(self, xi):
        """rho A(xi) (kg/m) at xi = z/L."""
        return self._material.density * self.SectionArea(xi)

    @property
    def area(self):
        """A = pi (Do^2 - Di^2) / 4 (m^2); the mean area for a tapered element."""
        if not self.isTapered:
            return math.pi * (self._outerDiameter ** 2 - self._innerDiameter ** 2) / 4.0
        # A(xi) is quadratic: Simpson's rule is exact
        return float(self.SectionArea(0.0) + 4.0 * self.SectionArea(0.5) + self.SectionArea(1.0)) / 6.0

    @property
    def areaMoment(self):
        """Diametral second moment of area I = pi (Do^4 - Di^4) / 64 (m^4); mid-length if tapered."""
        if not self.isTapered:
            return math.pi * (self._outerDiameter ** 4 - self._innerDiameter ** 4) / 64.0
        return float(self.SectionAreaMoment(0.5))

    @property
    def polarAreaMoment(self):
        """Ip = 2 I (m^4)."""
        return 2.0 * self.areaMoment

    @property
    def mass(self):
        """rho A L (kg)."""
        return self._material.density * self.area * self._length

    @property
    def phi(self):
        """Shear parameter Phi = 12 E I / (kappa G A L^2); 0 without shear deformation.

        For a tapered element A and I are those of the mid-length section.
        """
        if not self._shearDeformation:
            return 0.0
        m = self._material
        A = self.area if not self.isTapered else float(self.SectionArea(0.5))
        return 12.0 * m.youngsModulus * self.areaMoment / (
            self._kappa * m.shearModulus * A * self._length ** 2)

    def _PlaneMatrices(self):
        m = self._material
        if not self.isTapered:
            I = self.areaMoment
            return PlaneMatrices(self._length, m.density * self.area, m.density * I,
                                 m.youngsModulus * I, self.phi)
        kG = self._kappa * m.shearModulus
        return PlaneMatricesByQuadrature(
            self._length, lambda x: m.density * self.SectionArea(x),
            lambda x: m.density * self.SectionAreaMoment(x),
            lambda x: m.youngsModulus * self.SectionAreaMoment(x),
            lambda x: kG * self.SectionArea(x), self.phi)

    def _Matrices(self):
        if self._cache is None:
            MT, MR, K = self._PlaneMatrices()
            M = _ToElement(MT + MR if self._rotaryInertia else MT)
            G = np.zeros((8, 8))
            if self._gyroscopic:
                G[_IXY] = 2.0 * MR * _S[None, :]
                G[_IYX] = -2.0 * _S[:, None] * MR
            self._cache = (M, _ToElement(K), G)
        return self._cache

    def MassMatrix(self):
        """8x8 mass matrix (translational + rotary inertia, both with Phi), kg / kg m / kg m^2."""
        return self._Matrices()[0].copy()

    def StiffnessMatrix(self):
        """8x8 bending stiffness matrix (with Phi), N/m / N / N m."""
        return self._Matrices()[1].copy()

    def GyroscopicMatrix(self):
        """8x8 skew-symmetric gyroscopic matrix, to be multiplied by the spin speed (rad/s)."""
        return self._Matrices()[2].copy()

    def ShapeFunctions(self, xi):
        """Interpolation of the element: array (len(xi), 4, 8) mapping q to [x, y, thetaX, thetaY] at z = xi*L.

        Example:
            >>> from exurotor.model.material import STEEL
            >>> H = ShaftElement(0.5, 0.05, STEEL).ShapeFunctions([0.0])
            >>> (H[0].round(12) + 0.0).tolist()[2]
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        """
        N, Nr = PlaneShapeFunctions(xi, self._length, self.phi)
        H = np.zeros((N.shape[0], 4, 8))
        H[:, 0, _PX] = N
        H[:, 1, _PY] = N * _S
        H[:, 2, _PY] = -Nr * _S
        H[:, 3, _PX] = Nr
        return H

    def AsDict(self):
        """Plain-data form for model files (material by name; default flags and kappa omitted)."""
        d = {"length": self._length, "outerDiameter": self._outerDiameter,
             "innerDiameter": self._innerDiameter, "material": self._material.name}
        if self._outerDiameterRight != self._outerDiameter:
            d["outerDiameterRight"] = self._outerDiameterRight
        if self._innerDiameterRight != self._innerDiameter:
            d["innerDiameterRight"] = self._innerDiameterRight
        for n in ("shearDeformation", "rotaryInertia", "gyroscopic"):
            if not getattr(self, n):
                d[n] = False
        if self._kappaGiven:
            d["shearCoefficient"] = self._kappa
        return d

    def __eq__(self, other):
        return (isinstance(other, ShaftElement) and self.AsDict() == other.AsDict()
                and self._material == other._material)

    def __hash__(self):
        return hash((self._length, self._outerDiameter, self._innerDiameter, self._material))

    @property
    def layers(self):
        """The element itself as the only layer (see :class:`LayeredShaftElement`)."""
        return (self,)

    def __repr__(self):
        return "ShaftElement(" + ", ".join(f"{k}={v!r}" for k, v in self.AsDict().items()) + ")"


class LayeredShaftElement:
    """Several shaft elements over one node span, acting together (matrices summed).

    A sleeve, a shrunk-on hub or a mass-only layer (a material of negligible stiffness that adds
    mass and rotary inertia) lies over the same two nodes as the shaft element it surrounds. Each
    layer keeps its own section, material and flags; the span behaves as the sum of their mass,
    stiffness and gyroscopic matrices (as ROSS assembles elements that share a node span).

    Args:
        layers: two or more :class:`ShaftElement` of equal length (relative 1e-9).

    Attributes: layers (tuple), length (m), mass (kg, sum), material (of the first layer),
    isTapered (any layer tapered).

    Example:
        >>> from exurotor.model.material import STEEL
        >>> core = ShaftElement(0.1, 0.05, STEEL)
        >>> sleeve = ShaftElement(0.1, 0.07, STEEL, innerDiameter=0.05)
        >>> span = LayeredShaftElement([core, sleeve])
        >>> round(span.mass, 6) == round(ShaftElement(0.1, 0.07, STEEL).mass, 6)
        True
    """

    __slots__ = ("_layers", "_cache")

    def __init__(self, layers):
        w = "LayeredShaftElement"
        layers = tuple(layers)
        if len(layers) < 2:
            raise InputError(f"{w}: layers has {len(layers)} element(s): give at least 2 "
                             f"(a single element is a ShaftElement)")
        for i, e in enumerate(layers):
            if not isinstance(e, ShaftElement):
                raise InputError(f"{w}: layers[{i}] = {e!r}: must be a ShaftElement")
            if abs(e.length - layers[0].length) > 1e-9 * layers[0].length:
                raise InputError(f"{w}: layers[{i}].length = {e.length!r}: must equal the span length "
                                 f"{layers[0].length!r} m (layers lie over the same two nodes)")
        self._layers = layers
        self._cache = None

    layers = property(lambda self: self._layers, doc="the layers (tuple of ShaftElement)")
    length = property(lambda self: self._layers[0].length, doc="L (m)")
    material = property(lambda self: self._layers[0].material, doc="material of the first layer")

    @property
    def mass(self):
        """Sum of the layers' masses (kg)."""
        return sum(e.mass for e in self._layers)

    @property
    def isTapered(self):
        """True if any layer is tapered."""
        return any(e.isTapered for e in self._layers)

    def MassPerLength(self, xi):
        """Sum of rho A(xi) of the layers (kg/m)."""
        return sum(e.MassPerLength(xi) for e in self._layers)

    def _Matrices(self):
        if self._cache is None:
            parts = [e._Matrices() for e in self._layers]
            self._cache = tuple(sum(p[k] for p in parts) for k in range(3))
        return self._cache

    def MassMatrix(self):
        """8x8 sum of the layers' mass matrices."""
        return self._Matrices()[0].copy()

    def StiffnessMatrix(self):
        """8x8 sum of the layers' stiffness matrices."""
        return self._Matrices()[1].copy()

    def GyroscopicMatrix(self):
        """8x8 sum of the layers' gyroscopic matrices."""
        return self._Matrices()[2].copy()

    def ShapeFunctions(self, xi):
        """Interpolation of the stiffest layer (largest E I), as :meth:`ShaftElement.ShapeFunctions`."""
        stiffest = max(self._layers, key=lambda e: e.material.youngsModulus * e.areaMoment)
        return stiffest.ShapeFunctions(xi)

    def __eq__(self, other):
        return isinstance(other, LayeredShaftElement) and self._layers == other._layers

    def __hash__(self):
        return hash(self._layers)

    def __repr__(self):
        return "LayeredShaftElement([" + ", ".join(repr(e) for e in self._layers) + "])"
