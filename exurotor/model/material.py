"""Isotropic linear-elastic materials for shaft elements and discs.

A material is given by density and Young's modulus plus either the shear modulus or Poisson's
ratio; the missing one follows from ``G = E / (2 (1 + nu))``.
"""

from ..checks import CheckPositive, CheckRange
from ..errors import InputError

__all__ = ["Material", "STEEL"]

#: relative tolerance when both shearModulus and poissonRatio are given (data sheets round them)
_CONSISTENCY_TOLERANCE = 0.01


class Material:
    """Isotropic material (immutable).

    Args:
        name: label used in model files (str, not empty).
        density: rho (kg/m^3), > 0.
        youngsModulus: E (Pa), > 0.
        shearModulus: G (Pa), > 0; derived from poissonRatio if omitted.
        poissonRatio: nu, -1 < nu < 0.5; derived as E/(2G) - 1 if omitted.

    At least one of shearModulus and poissonRatio is required. If both are given they must
    satisfy G = E/(2(1+nu)) to within 1 %.

    Example:
        >>> m = Material("steel", density=7810.0, youngsModulus=211e9, shearModulus=81.2e9)
        >>> round(m.poissonRatio, 4)
        0.2993
        >>> round(Material("al", 2700.0, 70e9, poissonRatio=0.33).shearModulus / 1e9, 3)
        26.316
    """

    __slots__ = ("_name", "_density", "_youngsModulus", "_shearModulus", "_poissonRatio", "_given")

    def __init__(self, name, density, youngsModulus, shearModulus=None, poissonRatio=None):
        w = f"Material({name!r})"
        if not isinstance(name, str) or not name:
            raise InputError(f"Material: name = {name!r}: must be a non-empty string")
        rho = CheckPositive("density", density, where=w)
        E = CheckPositive("youngsModulus", youngsModulus, where=w)
        if shearModulus is None and poissonRatio is None:
            raise InputError(f"{w}: shearModulus and poissonRatio are both missing: give at least one "
                             f"(shearModulus in (0, inf) Pa or poissonRatio in (-1, 0.5))")
        given = []
        if shearModulus is not None:
            G = CheckPositive("shearModulus", shearModulus, where=w)
            given.append("shearModulus")
        if poissonRatio is not None:
            nu = CheckRange("poissonRatio", poissonRatio, -1.0, 0.5, lowOpen=True, highOpen=True, where=w)
            given.append("poissonRatio")
        if shearModulus is None:
            G = E / (2.0 * (1.0 + nu))
        elif poissonRatio is None:
            nu = E / (2.0 * G) - 1.0
            if not (-1.0 < nu < 0.5):
                raise InputError(f"{w}: shearModulus = {G!r} with youngsModulus = {E!r} gives "
                                 f"poissonRatio = E/(2G) - 1 = {nu:.6g}: allowed range (-1, 0.5), "
                                 f"i.e. shearModulus must be in ({E / 3.0:.6g}, inf) Pa")
        else:
            Gnu = E / (2.0 * (1.0 + nu))
            if abs(G - Gnu) > _CONSISTENCY_TOLERANCE * Gnu:
                raise InputError(f"{w}: shearModulus = {G!r} and poissonRatio = {nu!r} disagree: "
                                 f"E/(2(1+nu)) = {Gnu:.6g}; they must agree within "
                                 f"{_CONSISTENCY_TOLERANCE:.0%} (or give only one)")
        self._name = name
        self._density = rho
        self._youngsModulus = E
        self._shearModulus = G
        self._poissonRatio = nu
        self._given = tuple(given)

    name = property(lambda self: self._name, doc="label (str)")
    density = property(lambda self: self._density, doc="rho (kg/m^3)")
    youngsModulus = property(lambda self: self._youngsModulus, doc="E (Pa)")
    shearModulus = property(lambda self: self._shearModulus, doc="G (Pa)")
    poissonRatio = property(lambda self: self._poissonRatio, doc="nu (-)")

    def AsDict(self):
        """Plain-data form for model files: density, youngsModulus and the moduli that were given."""
        d = {"density": self._density, "youngsModulus": self._youngsModulus}
        for k in self._given:
            d[k] = getattr(self, k)
        return d

    def _Key(self):
        return (self._name, self._density, self._youngsModulus, self._shearModulus, self._poissonRatio)

    def __eq__(self, other):
        return isinstance(other, Material) and self._Key() == other._Key()

    def __hash__(self):
        return hash(self._Key())

    def __repr__(self):
        extra = "".join(f", {k}={getattr(self, k)!r}" for k in self._given)
        return (f"Material({self._name!r}, density={self._density!r}, "
                f"youngsModulus={self._youngsModulus!r}{extra})")


#: structural steel as used in the classical rotordynamics examples (Friswell et al. 2010)
STEEL = Material("steel", 7810.0, 211e9, 81.2e9)
