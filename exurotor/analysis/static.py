"""Static analysis of a FE rotor under gravity: sag, bearing reactions, shear force, bending moment.

The gravity load is the consistent one, ``F = M r`` with r the rigid translation by the lateral
gravity components (gx, gy) (the axial component gz does not load the lateral model and is
reported), and ``K(speed) q = F`` is solved with the bearing stiffness at ``speed`` (0 by
default). Bearing reactions are the bearing forces on the rotor, ``-K_b q``. Shear force and
bending moment along the shaft follow from equilibrium of the part of the shaft to the left of a
section (towards node 0): the shaft's own weight (rho A(z) g, integrated exactly per element) and
the forces that discs, point masses and bearings put on the shaft nodes
(``K_shaft q - F_shaft`` at each node), so they are exact for the FE solution and both vanish past
the right end.

Sign convention, in each lateral direction d = x, y: ``shear[d](z)`` is the resultant (N) of the
external forces in +d on the shaft left of z; ``moment[d](z)`` (N m) is their moment about the
section, sum F_i (z - z_i): for a shaft on two bearings with gravity in -y the moment in y is
positive (sagging) between the bearings.

Example:
    >>> from exurotor.model.material import STEEL
    >>> from exurotor.model.shaft import ShaftElement
    >>> from exurotor.model.components import LinearBearing
    >>> from exurotor.model.rotor import RotorModel
    >>> rotor = RotorModel([ShaftElement(0.25, 0.05, STEEL)] * 4,
    ...                    bearings=[LinearBearing(0, kxx=1e8, kyy=1e8), LinearBearing(4, kxx=1e8, kyy=1e8)])
    >>> res = StaticAnalysis(rotor)
    >>> round(sum(r["force_N"][1] for r in res.reactions) / (rotor.mass * 9.80665), 9)
    1.0
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ..checks import CheckFinite, CheckInteger
from ..errors import InputError, NumericalError

__all__ = ["StaticResult", "StaticAnalysis", "STANDARD_GRAVITY"]

#: standard acceleration of gravity (m/s^2)
STANDARD_GRAVITY = 9.80665

_GL_X, _GL_W = np.polynomial.legendre.leggauss(6)


@dataclass
class StaticResult:
    """Static deflection and loads of a rotor under gravity.

    Attributes:
        gravity: (gx, gy, gz) in m/s^2 as given.
        speed: speed of the bearing coefficients (rad/s).
        nodePositions: z of the shaft nodes (m).
        nodeDisplacements: (nNodes, 2) x, y of the shaft nodes (m).
        stations: z of the stations of the diagrams (m), several per element.
        deflection: (nStations, 2) x, y along the shaft (m), from the element interpolation.
        shear: (nStations, 2) shear force in x, y (N); at a node the value just right of it.
        moment: (nStations, 2) bending moment in x, y (N m).
        reactions: one dict per bearing: ``name``, ``node``, ``force_N`` [Fx, Fy] on the rotor;
            a pedestal also gives ``groundForce_N``, the force of its supports on the pedestal.
        nodeForces: (nNodes, 2) forces of discs, point masses and bearings on the shaft nodes (N).
        notes: remarks (e.g. the axial gravity component that the lateral model does not carry).
    """
    gravity: tuple
    speed: float
    nodePositions: np.ndarray
    nodeDisplacements: np.ndarray
    stations: np.ndarray
    deflection: np.ndarray
    shear: np.ndarray
    moment: np.ndarray
    reactions: list
    nodeForces: np.ndarray
    notes: list = field(default_factory=list)

    @property
    def maxDeflection(self):
        """(largest |deflection| (m), z where it occurs (m))."""
        mag = np.hypot(self.deflection[:, 0], self.deflection[:, 1])
        i = int(np.argmax(mag))
        return float(mag[i]), float(self.stations[i])

    @property
    def maxMoment(self):
        """(largest bending-moment magnitude (N m), z (m))."""
        mag = np.hypot(self.moment[:, 0], self.moment[:, 1])
        i = int(np.argmax(mag))
        return float(mag[i]), float(self.stations[i])

    def ToDict(self):
        """Plain-data form for JSON (SI units in the key names)."""
        d, zd = self.maxDeflection
        mm, zm = self.maxMoment
        return {"gravity_m_s2": [float(g) for g in self.gravity],
                "speed_rpm": self.speed * 30.0 / math.pi,
                "maxDeflection_m": d, "maxDeflectionAt_m": zd,
                "maxBendingMoment_Nm": mm, "maxBendingMomentAt_m": zm,
                "reactions": [{k: (v if not isinstance(v, np.ndarray) else v.tolist())
                               for k, v in r.items()} for r in self.reactions],
                "nodes_z_m": self.nodePositions.tolist(),
                "nodeDisplacementX_m": self.nodeDisplacements[:, 0].tolist(),
                "nodeDisplacementY_m": self.nodeDisplacements[:, 1].tolist(),
                "stations_z_m": self.stations.tolist(),
                "shearX_N": self.shear[:, 0].tolist(), "shearY_N": self.shear[:, 1].tolist(),
                "momentX_Nm": self.moment[:, 0].tolist(), "momentY_Nm": self.moment[:, 1].tolist(),
                "notes": list(self.notes)}


def _GravityVector(model, gx, gy):
    """Rigid translation by (gx, gy) of every coordinate named x / y (shaft) or *_x / *_y (extra)."""
    r = np.zeros(model.ndof)
    for i, (_, name) in enumerate(model.dofMap):
        if name == "x" or name.endswith("_x"):
            r[i] = gx
        elif name == "y" or name.endswith("_y"):
            r[i] = gy
    return r


def _Solve(K, F):
    import scipy.sparse.linalg as spla
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error", spla.MatrixRankWarning)
        try:
            q = spla.splu(K.tocsc()).solve(F)
        except (RuntimeError, spla.MatrixRankWarning):
            q = None
    if q is None or not np.all(np.isfinite(q)) or \
            np.linalg.norm(K @ q - F) > 1e-6 * max(np.linalg.norm(F), 1e-300):
        raise NumericalError("StaticAnalysis: the stiffness matrix is singular: the rotor is not "
                             "held against rigid-body motion (give bearings with non-zero direct "
                             "stiffness)")
    return q


def _Reactions(model, q, speed):
    from ..model.components import LinearBearing
    out = []
    for i, b in enumerate(model.bearings):
        name = getattr(b, "name", None) or f"bearing[{i}]"
        node = int(b.node)
        xy = q[4 * node:4 * node + 2]
        if isinstance(b, LinearBearing):
            K, _ = b.Coefficients(speed)
            out.append({"name": name, "node": node, "force_N": (-K @ xy).tolist()})
        elif hasattr(b, "bearing") and hasattr(b, "supports"):   # a pedestal (RossPedestal)
            p = q[model.ExtraDofs(b)[:2]]
            K, _ = b.bearing.Coefficients(speed)
            ground = sum((-s.Coefficients(speed)[0] @ p for s in b.supports), np.zeros(2))
            out.append({"name": name, "node": node, "force_N": (-K @ (xy - p)).tolist(),
                        "groundForce_N": np.asarray(ground).tolist()})
    return out


def StaticAnalysis(model, gravity=(0.0, -STANDARD_GRAVITY, 0.0), speed=0.0, pointsPerElement=9):
    """Static sag, reactions, shear force and bending moment of a FE rotor under gravity.

    Args:
        model: a :class:`~exurotor.model.rotor.RotorModel`.
        gravity: (gx, gy, gz) acceleration of gravity in m/s^2, any direction (default -y, 1 g);
            gz (along the rotor axis) does not load the lateral model and is noted.
        speed: speed (rad/s) at which speed-dependent bearing stiffness is taken (default 0).
        pointsPerElement: stations per element for the diagrams (int >= 2, both ends included).

    Returns:
        :class:`StaticResult`.

    Raises:
        InputError: bad arguments. NumericalError: the rotor is not supported (singular stiffness).
    """
    from ..model.rotor import RotorModel
    w = "StaticAnalysis"
    if not isinstance(model, RotorModel):
        raise InputError(f"{w}: model = {type(model).__name__}: must be a RotorModel (FE rotor)")
    g = np.asarray(gravity, dtype=float)
    if g.shape != (3,) or not np.all(np.isfinite(g)):
        raise InputError(f"{w}: gravity = {gravity!r}: must be three finite numbers (gx, gy, gz) in m/s^2")
    speed = CheckFinite("speed", speed, where=w)
    nP = CheckInteger("pointsPerElement", pointsPerElement, low=2, high=1000, where=w)
    gx, gy, gz = (float(v) for v in g)
    notes = []
    if gz != 0.0:
        notes.append(f"axial gravity component gz = {gz:g} m/s^2 not applied (lateral model)")
    mats = model.Matrices(speed)
    F = mats.M @ _GravityVector(model, gx, gy)
    q = _Solve(mats.K, F)

    # forces of the non-shaft parts on the shaft nodes: K_shaft q - F_shaft (equilibrium per node)
    nN = model.nNodes
    shaftOnly = type(model)(model.shaft, materials=model.materials)
    sm = shaftOnly.ConstantMatrices()
    nS = model.nShaftDofs
    rS = _GravityVector(shaftOnly, gx, gy)
    nodal = (sm.K @ q[:nS]) - (sm.M @ rS)
    nodeForces = nodal.reshape(nN, 4)[:, :2].copy()

    z = model.nodePositions
    stations, defl, shear, moment = [], [], [], []
    V = np.zeros(2)          # resultant of the forces left of the current node
    Mz = np.zeros(2)         # their first moment sum F_i z_i
    xis = np.linspace(0.0, 1.0, nP)
    for e, elem in enumerate(model.shaft):
        z0, L = z[e], elem.length
        V = V + nodeForces[e]
        Mz = Mz + nodeForces[e] * z0
        H = elem.ShapeFunctions(xis)
        qe = q[4 * e:4 * e + 8]
        u = H[:, :2, :] @ qe
        for k, xi in enumerate(xis):
            if e > 0 and k == 0:
                continue  # the node was the last station of the previous element
            part = _PartialWeight(elem, xi, gx, gy)
            Vk = V + part[0]
            Mk = Vk * (z0 + xi * L) - (Mz + part[0] * z0 + part[1])
            stations.append(z0 + xi * L)
            defl.append(u[k])
            shear.append(Vk)
            moment.append(Mk)
        W, S = _PartialWeight(elem, 1.0, gx, gy)
        Mz = Mz + W * z0 + S
        V = V + W
    # the right end node's forces close the balance (shear and moment return to zero there)
    shear[-1] = shear[-1] + nodeForces[-1]
    reactions = _Reactions(model, q, speed)
    return StaticResult((gx, gy, gz), speed, z.copy(), q[:nS].reshape(nN, 4)[:, :2].copy(),
                        np.array(stations), np.array(defl), np.array(shear), np.array(moment),
                        reactions, nodeForces, notes)


def _PartialWeight(element, xi, gx, gy):
    """Weight of the element part [0, xi L] (N) and its first moment about the left node (N m)."""
    if xi <= 0.0:
        return np.zeros(2), np.zeros(2)
    L = element.length * xi
    s = 0.5 * (_GL_X + 1.0) * xi
    w = 0.5 * _GL_W * L
    m = element.MassPerLength(s)
    W = float(np.sum(w * m))
    S = float(np.sum(w * m * s * element.length))
    return np.array([W * gx, W * gy]), np.array([S * gx, S * gy])
