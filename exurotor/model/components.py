"""Rotor components that are not shaft elements: rigid discs, point masses, linear bearings,
unbalances. Pure numpy/scipy; units SI; see docs/conventions.md for signs.
"""

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..checks import CheckFinite, CheckInteger, CheckNonNegative, CheckPositive, CheckIncreasing
from ..errors import InputError

__all__ = ["Disc", "PointMass", "LinearBearing", "Unbalance", "Support", "BEARING_COEFFICIENTS",
           "SupportCoordinates", "CheckBearingSupports"]

#: names of the eight linear bearing coefficients, row = force direction, column = displacement
BEARING_COEFFICIENTS = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")


@dataclass
class Disc:
    """Rigid disc attached to a shaft node.

    Args:
        node: shaft node index (0-based).
        mass: mass (kg), > 0.
        polarInertia: polar moment of inertia about the rotor axis Jp (kg m^2), >= 0.
        diametralInertia: diametral (transverse) moment of inertia about the disc centre Jd (kg m^2), >= 0.

    Example:
        >>> d = Disc(node=2, mass=32.59, polarInertia=0.3296, diametralInertia=0.1781)
        >>> round(d.polarInertia / d.diametralInertia, 3)
        1.851
    """
    node: int
    mass: float
    polarInertia: float
    diametralInertia: float

    def __post_init__(self):
        w = "Disc"
        self.node = CheckInteger("node", self.node, low=0, where=w)
        self.mass = CheckPositive("mass", self.mass, where=w)
        self.polarInertia = CheckNonNegative("polarInertia", self.polarInertia, where=w)
        self.diametralInertia = CheckNonNegative("diametralInertia", self.diametralInertia, where=w)

    @classmethod
    def FromGeometry(cls, node, outerDiameter, width, density, innerDiameter=0.0):
        """Disc of a homogeneous hollow cylinder.

        m = rho*pi*w*(Do^2 - Di^2)/4, Jp = m*(Do^2 + Di^2)/8, Jd = Jp/2 + m*w^2/12.

        Args:
            node: shaft node index.
            outerDiameter: Do (m), > innerDiameter.
            width: axial width w (m), > 0.
            density: rho (kg/m^3), > 0.
            innerDiameter: Di (m), >= 0 (bore).

        Example:
            >>> d = Disc.FromGeometry(0, outerDiameter=0.4, width=0.05, density=7810.0)
            >>> round(d.mass, 3)
            49.072
        """
        w = "Disc.FromGeometry"
        Do = CheckPositive("outerDiameter", outerDiameter, where=w)
        Di = CheckNonNegative("innerDiameter", innerDiameter, where=w)
        if Di >= Do:
            raise InputError(f"{w}: innerDiameter = {Di!r}: must be < outerDiameter = {Do!r}")
        b = CheckPositive("width", width, where=w)
        rho = CheckPositive("density", density, where=w)
        m = rho * math.pi * b * (Do ** 2 - Di ** 2) / 4.0
        Jp = m * (Do ** 2 + Di ** 2) / 8.0
        Jd = Jp / 2.0 + m * b ** 2 / 12.0
        return cls(node=node, mass=m, polarInertia=Jp, diametralInertia=Jd)


@dataclass
class PointMass:
    """Translational point mass (kg) at a shaft node, no rotary inertia.

    Example:
        >>> PointMass(node=3, mass=1.5).mass
        1.5
    """
    node: int
    mass: float

    def __post_init__(self):
        self.node = CheckInteger("node", self.node, low=0, where="PointMass")
        self.mass = CheckPositive("mass", self.mass, where="PointMass")


@dataclass
class Unbalance:
    """Unbalance U = m*e at a node, rotating forward with the spin.

    Args:
        node: shaft node index (for a rigid rotor: ignored, see RigidRotorModel).
        magnitude: U (kg m), >= 0.
        phase: angular position at t = 0 (rad).

    The force is Fx = U*Omega^2*cos(Omega t + phase), Fy = U*Omega^2*sin(Omega t + phase).

    Example:
        >>> Unbalance(node=2, magnitude=1e-4).ForceAmplitude(100.0)
        ((1+0j), -1j)
    """
    node: int
    magnitude: float
    phase: float = 0.0

    def __post_init__(self):
        self.node = CheckInteger("node", self.node, low=0, where="Unbalance")
        self.magnitude = CheckNonNegative("magnitude", self.magnitude, where="Unbalance")
        self.phase = CheckFinite("phase", self.phase, where="Unbalance")

    def ForceAmplitude(self, speed):
        """Complex amplitudes (Fx, Fy) in N with f(t) = Re(F e^{i speed t}); speed in rad/s."""
        a = self.magnitude * speed * speed * complex(math.cos(self.phase), math.sin(self.phase))
        return a, -1j * a


class Support:
    """A pedestal: a point mass on its own linear stiffness and damping to ground.

    A :class:`LinearBearing` with ``support = name`` ties its shaft node to this mass instead of to
    ground (as ROSS's ``n_link`` and point mass do). The support adds two coordinates (x, y) to the
    rotor model; its force from ground is ``-K [xs, ys] - C [xs', ys']`` with K, C as for a bearing.

    Args:
        name: identifier the bearings refer to (non-empty str, unique in a model).
        mass: mass (kg), > 0.
        **coefficients: any of BEARING_COEFFICIENTS (constant; N/m and N s/m); missing ones are 0.

    Example:
        >>> s = Support("pedA", mass=2.0, kxx=5e6, kyy=3e6, cxx=400.0, cyy=300.0)
        >>> s.Coefficients()[0].tolist()
        [[5000000.0, 0.0], [0.0, 3000000.0]]
    """

    def __init__(self, name, mass, **coefficients):
        w = "Support"
        if not isinstance(name, str) or not name:
            raise InputError(f"{w}: name = {name!r}: must be a non-empty str")
        unknown = set(coefficients) - set(BEARING_COEFFICIENTS)
        if unknown:
            raise InputError(f"{w}: unknown coefficient(s) {sorted(unknown)}; allowed {list(BEARING_COEFFICIENTS)}")
        self.name = name
        self.mass = CheckPositive("mass", mass, where=w)
        self._values = {c: CheckFinite(c, coefficients.get(c, 0.0), where=w) for c in BEARING_COEFFICIENTS}
        for d in ("cxx", "cyy"):
            if self._values[d] < 0.0:
                raise InputError(f"{w}: {d} = {self._values[d]!r}: direct damping must be >= 0")

    def Value(self, name):
        """One coefficient (N/m or N s/m)."""
        return self._values[name]

    def Coefficients(self):
        """Return (K, C), each a 2x2 ndarray (row = force, column = displacement)."""
        v = [self._values[n] for n in BEARING_COEFFICIENTS]
        return np.array([[v[0], v[1]], [v[2], v[3]]]), np.array([[v[4], v[5]], [v[6], v[7]]])

    def AsDict(self):
        """Plain-data form (for TOML output)."""
        d = {"name": self.name, "mass": self.mass}
        d.update({k: v for k, v in self._values.items() if v != 0.0})
        return d

    def __repr__(self):
        return f"Support({', '.join(f'{k}={v!r}' for k, v in self.AsDict().items())})"


class LinearBearing:
    """Linear bearing between a shaft node and ground: F = -K [x, y] - C [x', y'] on the rotor.

    With ``support`` set, the bearing ties the node to that :class:`Support` instead of to ground:
    x, y are then the displacements relative to the support, which receives the opposite force.

    Each of the eight coefficients (``kxx, kxy, kyx, kyy`` in N/m, ``cxx, cxy, cyx, cyy`` in N s/m)
    is either a constant or, when ``speeds`` (rad/s, strictly increasing) is given, an array of
    values at those speeds, interpolated with PCHIP (shape-preserving, no overshoot) and held
    constant outside the table with a warning.

    Args:
        node: shaft node index (0-based); for a rigid rotor use ``axialPosition`` instead.
        speeds: table speeds in rad/s, or None for constant coefficients.
        axialPosition: z of the bearing (m), used by rigid-rotor models; optional for FE models.
        support: name of the :class:`Support` the bearing sits on, or None (ground).
        name: optional label (e.g. the element tag of an imported file), named in warnings.
        **coefficients: any of BEARING_COEFFICIENTS; missing ones are 0.

    Example:
        >>> b = LinearBearing(node=0, kxx=1e6, kyy=2e6, cxx=100.0)
        >>> K, C = b.Coefficients(0.0)
        >>> K.tolist(), float(C[0, 0])
        ([[1000000.0, 0.0], [0.0, 2000000.0]], 100.0)
    """

    def __init__(self, node=0, speeds=None, axialPosition=None, support=None, name=None, **coefficients):
        w = "LinearBearing"
        if support is not None and (not isinstance(support, str) or not support):
            raise InputError(f"{w}: support = {support!r}: must be None or a support name (non-empty str)")
        self.support = support
        if name is not None and (not isinstance(name, str) or not name):
            raise InputError(f"{w}: name = {name!r}: must be a non-empty string or None")
        self.name = name
        unknown = set(coefficients) - set(BEARING_COEFFICIENTS)
        if unknown:
            raise InputError(f"{w}: unknown coefficient(s) {sorted(unknown)}; allowed {list(BEARING_COEFFICIENTS)}")
        self.node = CheckInteger("node", node, low=0, where=w)
        self.axialPosition = None if axialPosition is None else CheckFinite("axialPosition", axialPosition, where=w)
        self.speeds = None if speeds is None else np.asarray(CheckIncreasing("speeds", speeds, where=w))
        if self.speeds is not None and len(self.speeds) < 2:
            raise InputError(f"{w}: speeds has {len(self.speeds)} entries: a table needs at least 2")
        self._values = {}
        for name in BEARING_COEFFICIENTS:
            v = coefficients.get(name, 0.0)
            if self.speeds is None or np.ndim(v) == 0:
                self._values[name] = CheckFinite(name, v, where=w)
            else:
                arr = np.asarray(v, dtype=float)
                if arr.shape != self.speeds.shape:
                    raise InputError(f"{w}: {name} has {arr.size} values: must have one per speed "
                                     f"({self.speeds.size})")
                if not np.all(np.isfinite(arr)):
                    raise InputError(f"{w}: {name} contains non-finite values")
                self._values[name] = arr
        for d in ("cxx", "cyy"):
            v = self._values[d]
            if np.any(np.asarray(v) < 0.0):
                raise InputError(f"{w}: {d} = {v!r}: direct damping must be >= 0")
        self._interp = {}
        if self.speeds is not None:
            from scipy.interpolate import PchipInterpolator
            for name, v in self._values.items():
                if np.ndim(v) > 0:
                    self._interp[name] = PchipInterpolator(self.speeds, v, extrapolate=False)

    @property
    def isSpeedDependent(self):
        """True if any coefficient is tabulated against speed."""
        return bool(self._interp)

    def _Clamp(self, speed):
        """Speed held inside the table; warns once per bearing and side (below / above the table)."""
        s = float(speed)
        lo, hi = self.speeds[0], self.speeds[-1]
        if s < lo or s > hi:
            side = "below" if s < lo else "above"
            warned = self.__dict__.setdefault("_warnedSides", set())
            if side not in warned:
                warned.add(side)
                label = f"{self.name!r} " if self.name else ""
                warnings.warn(f"LinearBearing {label}(node {self.node}): speed {s:g} rad/s is {side} its "
                              f"coefficient table [{lo:g}, {hi:g}] rad/s; coefficients held at the table "
                              f"end (further speeds {side} the table not reported)", stacklevel=4)
            s = min(max(s, lo), hi)
        return s

    def Value(self, name, speed):
        """One coefficient at ``speed`` (rad/s)."""
        if name not in self._interp:
            return float(self._values[name])
        return float(self._interp[name](self._Clamp(speed)))

    def Coefficients(self, speed=0.0):
        """Return (K, C), each a 2x2 ndarray, at ``speed`` (rad/s)."""
        v = [self.Value(n, speed) for n in BEARING_COEFFICIENTS]
        return np.array([[v[0], v[1]], [v[2], v[3]]]), np.array([[v[4], v[5]], [v[6], v[7]]])

    def AsDict(self):
        """Plain-data form (for TOML output)."""
        d = {"node": self.node}
        if self.name is not None:
            d["name"] = self.name
        if self.axialPosition is not None:
            d["axialPosition"] = self.axialPosition
        if self.support is not None:
            d["support"] = self.support
        if self.speeds is not None:
            d["speeds"] = self.speeds.tolist()
        for n, v in self._values.items():
            if np.ndim(v) > 0 or v != 0.0:
                d[n] = v.tolist() if np.ndim(v) > 0 else v
        return d

    def __repr__(self):
        return f"LinearBearing({', '.join(f'{k}={v!r}' for k, v in self.AsDict().items())})"


def SupportCoordinates(supports, firstDof, where):
    """Two coordinates (x, y) per pedestal support, numbered from ``firstDof``.

    Returns:
        ({name: [ix, iy]}, the dofMap rows [(name, 'x'), (name, 'y'), ...]).

    Raises:
        InputError: an entry that is not a :class:`Support`, or a repeated name.
    """
    dofs, rows = {}, []
    for i, sup in enumerate(supports):
        if not isinstance(sup, Support):
            raise InputError(f"{where}: supports[{i}] = {sup!r}: must be a Support")
        if sup.name in dofs:
            raise InputError(f"{where}: supports[{i}].name = {sup.name!r}: names must be unique")
        dofs[sup.name] = [firstDof + 2 * len(dofs), firstDof + 2 * len(dofs) + 1]
        rows += [(sup.name, "x"), (sup.name, "y")]
    return dofs, rows


def CheckBearingSupports(bearings, supportNames, where):
    """Every bearing's ``support`` names a defined support (or is None); else InputError."""
    for i, b in enumerate(bearings):
        if getattr(b, "support", None) is not None and b.support not in supportNames:
            raise InputError(f"{where}: bearings[{i}].support = {b.support!r}: unknown support; defined: "
                             f"{sorted(supportNames) or 'none'}")
