"""Finite-element rotor: assembly of shaft elements, discs, point masses and bearings.

Global coordinates follow docs/conventions.md: node n owns ``4n + [0, 1, 2, 3]`` =
``[x, y, thetaX, thetaY]``; coordinates that components add (see below) follow after all shaft
coordinates, in the order discs, point masses, bearings, each list in its given order, and then
the (x, y) of each :class:`~exurotor.model.components.Support` (pedestal), in its order. The model
gives ``M q'' + (C + Omega G) q' + K q = f`` as ``scipy.sparse`` CSR matrices and satisfies
:class:`exurotor.model.base.LinearRotorSystem`.

Constant and speed-dependent parts are kept apart: :meth:`RotorModel.ConstantMatrices` (shaft,
discs, point masses) and :meth:`RotorModel.BearingMatrices` (bearing K and C at a speed), so that
a time-domain builder can put the first into constant C++ matrices and evaluate only the second
in a user function. ``Matrices(speed)`` is their sum.

Extension hook (components with their own coordinates or matrices). Besides the built-in
:class:`~exurotor.model.components.Disc`, :class:`~exurotor.model.components.PointMass` and
:class:`~exurotor.model.components.LinearBearing`, the lists ``discs``, ``pointMasses`` and
``bearings`` accept any object with an integer ``node`` and a method::

    AddToMatrices(add, nodeDofs, extraDofs, speed)

which calls ``add(name, rows, cols, block)`` with ``name`` in ``"M", "K", "C", "G"`` to add the
2-D array ``block`` at global ``rows`` x ``cols``; ``nodeDofs`` are the 4 global coordinates of its
node and ``extraDofs`` the global indices of its own coordinates. Such an object may also define

* ``ExtraCoordinates() -> list of str``: names of internal coordinates it adds (e.g. the states
  of a rational fit of a frequency-dependent bearing); they are appended after the shaft
  coordinates and listed in ``dofMap`` as ``(node, name)``;
* ``isSpeedDependent`` (bool): whether its K, C depend on the speed.

Its M and G entries must not depend on the speed. K and C of objects in ``bearings`` go to
``BearingMatrices(speed)``, those of the other lists to ``ConstantMatrices()`` (evaluated at speed 0).
"""

import numpy as np

from ..checks import CheckFinite
from ..errors import InputError
from .base import SystemMatrices
from .components import (CheckBearingSupports, Disc, LinearBearing, PointMass, SupportCoordinates,
                         Unbalance)
from .material import Material
from .shaft import LayeredShaftElement, ShaftElement
from .size import CheckModelSize

__all__ = ["RotorModel", "COORDINATE_NAMES"]

#: names of the four coordinates of a shaft node, in order
COORDINATE_NAMES = ("x", "y", "thetaX", "thetaY")

_BLOCK = np.arange(8)


class _Triplets:
    """COO accumulator for several global matrices; ``accept`` filters by matrix name."""

    def __init__(self, accept):
        self.accept = set(accept)
        self.data = {k: ([], [], []) for k in self.accept}

    def __call__(self, name, rows, cols, block):
        if name not in ("M", "K", "C", "G"):
            raise InputError(f"AddToMatrices: matrix name {name!r}: must be one of 'M', 'K', 'C', 'G'")
        if name not in self.accept:
            return
        rows = np.asarray(rows, dtype=int).ravel()
        cols = np.asarray(cols, dtype=int).ravel()
        block = np.asarray(block, dtype=float).reshape(len(rows), len(cols))
        r, c, v = self.data[name]
        r.append(np.repeat(rows, len(cols)))
        c.append(np.tile(cols, len(rows)))
        v.append(block.ravel())

    def Matrix(self, name, n):
        import scipy.sparse as sp  # here, not at module level: keeps importing the model cheap

        r, c, v = self.data[name]
        if not r:
            return sp.csr_matrix((n, n))
        A = sp.coo_matrix((np.concatenate(v), (np.concatenate(r), np.concatenate(c))),
                          shape=(n, n)).tocsr()
        A.eliminate_zeros()
        return A


class RotorModel:
    """FE rotor model (matrix path); a :class:`~exurotor.model.base.LinearRotorSystem`.

    Args:
        shaft: list of :class:`~exurotor.model.shaft.ShaftElement` (or
            :class:`~exurotor.model.shaft.LayeredShaftElement`) in axial order; element e joins
            nodes e and e+1, so there are ``len(shaft) + 1`` nodes, numbered from 0.
        discs: :class:`~exurotor.model.components.Disc` objects (or hook components, module docstring).
        bearings: :class:`~exurotor.model.components.LinearBearing` objects (or hook components).
        unbalances: :class:`~exurotor.model.components.Unbalance` objects.
        pointMasses: :class:`~exurotor.model.components.PointMass` objects (or hook components).
        name: label.
        materials: optional dict name -> Material; the materials of the elements are added. Kept for
            model files (unused materials are written too).
        axialOffset: z of node 0 (m).
        provenance: optional list of provenance rows (dicts in the schema of
            :mod:`exurotor.model.provenance`), kept for model files.
        supports: :class:`~exurotor.model.components.Support` objects (pedestals); a LinearBearing
            with ``support = name`` ties its node to that support instead of to ground.

    The shaft, discs and point masses are read once (their matrices are assembled on first use and
    kept); the bearing list is read on every ``BearingMatrices``/``Matrices`` call, so a
    ``LinearBearing`` in ``model.bearings`` may be replaced by another one (same coordinates).

    Attributes:
        ndof, nNodes, nElements: sizes; nShaftDofs = 4 nNodes (extra coordinates follow).
        lateralDofs: int array (nNodes, 2), global indices of x and y of each node.
        nodePositions: z of each node (m).
        dofMap: list of (node, name) per global coordinate.

    Example:
        >>> from exurotor.model.material import STEEL
        >>> from exurotor.model.shaft import ShaftElement
        >>> from exurotor.model.components import Disc, LinearBearing
        >>> shaft = [ShaftElement(0.25, 0.05, STEEL) for _ in range(6)]
        >>> rotor = RotorModel(shaft, discs=[Disc(2, 32.59, 0.3296, 0.1781)],
        ...                    bearings=[LinearBearing(0, kxx=1e6, kyy=1e6), LinearBearing(6, kxx=1e6, kyy=1e6)])
        >>> rotor.ndof, rotor.NodeDofs(2).tolist(), float(rotor.Matrices(0.0).K[24, 24]) > 1e6
        (28, [8, 9, 10, 11], True)
    """

    def __init__(self, shaft, discs=(), bearings=(), unbalances=(), pointMasses=(), name="rotor",
                 materials=None, axialOffset=0.0, provenance=None, supports=()):
        w = "RotorModel"
        shaft = list(shaft)
        if not shaft:
            raise InputError(f"{w}: shaft is empty: give at least one ShaftElement")
        # refuse a model that cannot be assembled before any per-element work (size guard)
        CheckModelSize(4 * (len(shaft) + 1), "assembly", where=w)
        for i, e in enumerate(shaft):
            if not isinstance(e, (ShaftElement, LayeredShaftElement)):
                raise InputError(f"{w}: shaft[{i}] = {e!r}: must be a ShaftElement or a "
                                 f"LayeredShaftElement")
        self.shaft = shaft
        self.nElements = len(shaft)
        self.nNodes = self.nElements + 1
        self.name = str(name)
        self.axialOffset = CheckFinite("axialOffset", axialOffset, where=w)
        self.provenance = [dict(r) for r in provenance] if provenance else []
        self.discs = list(discs)
        self.pointMasses = list(pointMasses)
        self.bearings = list(bearings)
        self.unbalances = list(unbalances)
        kinds = (("discs", self.discs, Disc), ("pointMasses", self.pointMasses, PointMass),
                 ("bearings", self.bearings, LinearBearing), ("unbalances", self.unbalances, Unbalance))
        for listName, items, cls in kinds:
            for i, c in enumerate(items):
                isHook = listName != "unbalances" and callable(getattr(c, "AddToMatrices", None))
                if not isinstance(c, cls) and not isHook:
                    raise InputError(f"{w}: {listName}[{i}] = {c!r}: must be a {cls.__name__}"
                                     + ("" if listName == "unbalances" else
                                        " or an object with AddToMatrices (see exurotor.model.rotor)"))
                node = getattr(c, "node", None)
                if isinstance(node, bool) or not isinstance(node, (int, np.integer)):
                    raise InputError(f"{w}: {listName}[{i}].node = {node!r}: must be an integer")
                if not 0 <= node < self.nNodes:
                    raise InputError(f"{w}: {listName}[{i}].node = {node!r}: allowed range "
                                     f"[0, {self.nNodes - 1}] (the shaft has {self.nElements} elements, "
                                     f"{self.nNodes} nodes)")
        self.materials = self._CollectMaterials(materials)

        # coordinates: shaft, then extra coordinates of hook components in list order
        nShaft = 4 * self.nNodes
        self.dofMap = [(n, k) for n in range(self.nNodes) for k in COORDINATE_NAMES]
        self._extra = {}
        nextDof = nShaft
        for items in (self.discs, self.pointMasses, self.bearings):
            for c in items:
                f = getattr(c, "ExtraCoordinates", None)
                names = list(f()) if callable(f) else []
                self._extra[id(c)] = np.arange(nextDof, nextDof + len(names))
                self.dofMap += [(int(c.node), str(s)) for s in names]
                nextDof += len(names)
        self.supports = list(supports)
        dofs, rows = SupportCoordinates(self.supports, nextDof, w)
        self._supportDofs = {name: np.array(d) for name, d in dofs.items()}
        self.dofMap += rows
        nextDof += len(rows)
        CheckBearingSupports(self.bearings, self._supportDofs, w)
        self.ndof = nextDof
        self.nShaftDofs = nShaft
        self.lateralDofs = np.arange(nShaft).reshape(self.nNodes, 4)[:, :2].copy()
        z = np.concatenate([[0.0], np.cumsum([e.length for e in shaft])])
        self.nodePositions = self.axialOffset + z
        self._constant = None

    # ------------------------------------------------------------------ helpers
    def _CollectMaterials(self, materials):
        out = {}
        if materials is not None:
            if not isinstance(materials, dict):
                raise InputError(f"RotorModel: materials = {materials!r}: must be a dict name -> Material")
            for k, m in materials.items():
                if not isinstance(m, Material):
                    raise InputError(f"RotorModel: materials[{k!r}] = {m!r}: must be a Material")
                if m.name != k:
                    raise InputError(f"RotorModel: materials[{k!r}] has name {m.name!r}: key and name must agree")
                out[k] = m
        for i, e in enumerate(self.shaft):
            for m in (layer.material for layer in e.layers):
                if m.name in out and out[m.name] != m:
                    raise InputError(f"RotorModel: shaft[{i}].material = {m!r} differs from another "
                                     f"material of the same name {out[m.name]!r}: names must be unique")
                out.setdefault(m.name, m)
        return out

    def NodeDofs(self, node):
        """Global indices of [x, y, thetaX, thetaY] of a shaft node (int array of 4)."""
        if isinstance(node, bool) or not isinstance(node, (int, np.integer)) or not 0 <= node < self.nNodes:
            raise InputError(f"RotorModel.NodeDofs: node = {node!r}: allowed range [0, {self.nNodes - 1}]")
        return np.arange(4 * node, 4 * node + 4)

    def SupportDofs(self, name):
        """Global indices of (x, y) of the support ``name`` (int array of 2)."""
        try:
            return self._supportDofs[name].copy()
        except KeyError:
            raise InputError(f"RotorModel.SupportDofs: name = {name!r}: unknown support; defined: "
                             f"{sorted(self._supportDofs) or 'none'}") from None

    def ExtraDofs(self, component):
        """Global indices of the extra coordinates of a component of this model (may be empty)."""
        try:
            return self._extra[id(component)].copy()
        except KeyError:
            raise InputError(f"RotorModel.ExtraDofs: {component!r} is not a disc, point mass or "
                             f"bearing of this model") from None

    @property
    def isSpeedDependent(self):
        """True if any bearing's coefficients depend on the speed."""
        return any(bool(getattr(b, "isSpeedDependent", False)) for b in self.bearings)

    @property
    def mass(self):
        """Total mass of shaft, discs and point masses (kg) (hook components not included)."""
        return (sum(e.mass for e in self.shaft) + sum(d.mass for d in self.discs if isinstance(d, Disc))
                + sum(p.mass for p in self.pointMasses if isinstance(p, PointMass)))

    def _Hook(self, c, add, speed):
        extra = self._extra.get(id(c), np.arange(0))
        c.AddToMatrices(add, self.NodeDofs(int(c.node)), extra.copy(), speed)

    # ------------------------------------------------------------------ assembly
    def _AssembleConstant(self):
        n = self.ndof
        nE = self.nElements
        Me = np.empty((nE, 8, 8))
        Ke = np.empty((nE, 8, 8))
        Ge = np.empty((nE, 8, 8))
        for i, e in enumerate(self.shaft):
            Me[i], Ke[i], Ge[i] = e._Matrices()
        dofs = 4 * np.arange(nE)[:, None] + _BLOCK[None, :]
        rows = np.broadcast_to(dofs[:, :, None], (nE, 8, 8)).ravel()
        cols = np.broadcast_to(dofs[:, None, :], (nE, 8, 8)).ravel()
        acc = _Triplets("MKCG")
        for name, E in (("M", Me), ("K", Ke), ("G", Ge)):
            r, c, v = acc.data[name]
            r.append(rows)
            c.append(cols)
            v.append(E.ravel())
        for d in self.discs:
            if isinstance(d, Disc):
                k = 4 * d.node
                acc("M", [k, k + 1, k + 2, k + 3], [k, k + 1, k + 2, k + 3],
                    np.diag([d.mass, d.mass, d.diametralInertia, d.diametralInertia]))
                acc("G", [k + 2, k + 3], [k + 2, k + 3],
                    [[0.0, d.polarInertia], [-d.polarInertia, 0.0]])
            else:
                self._Hook(d, acc, 0.0)
        for p in self.pointMasses:
            if isinstance(p, PointMass):
                k = 4 * p.node
                acc("M", [k, k + 1], [k, k + 1], np.diag([p.mass, p.mass]))
            else:
                self._Hook(p, acc, 0.0)
        for sup in self.supports:
            d = self._supportDofs[sup.name]
            acc("M", d, d, np.diag([sup.mass, sup.mass]))
        mg = _Triplets("MG")
        for b in self.bearings:
            if not isinstance(b, LinearBearing):
                self._Hook(b, mg, 0.0)
        for name in "MG":
            for part in range(3):
                acc.data[name][part].extend(mg.data[name][part])
        self._constant = SystemMatrices(*(acc.Matrix(k, n) for k in "MKCG"))

    def ConstantMatrices(self):
        """SystemMatrices (sparse CSR) of shaft, discs and point masses only (no bearing K, C).

        Example:
            >>> from exurotor.model.material import STEEL
            >>> from exurotor.model.shaft import ShaftElement
            >>> m = RotorModel([ShaftElement(0.5, 0.05, STEEL)])
            >>> round(float(m.ConstantMatrices().M[[0, 4], :][:, [0, 4]].sum()), 4) == round(m.mass, 4)
            True
        """
        if self._constant is None:
            self._AssembleConstant()
        c = self._constant
        return SystemMatrices(c.M.copy(), c.K.copy(), c.C.copy(), c.G.copy())

    def BearingMatrices(self, speed=0.0, bearings=None, supports=True):
        """(K_b, C_b): sparse CSR stiffness and damping of the bearings only, at ``speed`` (rad/s).

        Args:
            speed: spin speed (rad/s).
            bearings: the bearings to assemble (a subset of ``self.bearings``); None: all.
            supports: include the supports' own stiffness and damping to ground.

        A bearing on a support acts on the relative displacement: K_b enters as
        [[K_b, -K_b], [-K_b, K_b]] on (node x, y; support x, y).
        """
        speed = CheckFinite("speed", speed, where="RotorModel.BearingMatrices")
        acc = _Triplets("KC")
        for b in (self.bearings if bearings is None else bearings):
            if isinstance(b, LinearBearing):
                Kb, Cb = b.Coefficients(speed)
                k = 4 * b.node
                if b.support is None:
                    acc("K", [k, k + 1], [k, k + 1], Kb)
                    acc("C", [k, k + 1], [k, k + 1], Cb)
                else:
                    d = [k, k + 1] + self._supportDofs[b.support].tolist()
                    acc("K", d, d, np.block([[Kb, -Kb], [-Kb, Kb]]))
                    acc("C", d, d, np.block([[Cb, -Cb], [-Cb, Cb]]))
            else:
                self._Hook(b, acc, speed)
        if supports:
            for sup in self.supports:
                Ks, Cs = sup.Coefficients()
                d = self._supportDofs[sup.name]
                acc("K", d, d, Ks)
                acc("C", d, d, Cs)
        return acc.Matrix("K", self.ndof), acc.Matrix("C", self.ndof)

    def Matrices(self, speed=0.0):
        """SystemMatrices (sparse CSR) at ``speed`` (rad/s): M, K, C with bearings; G not times speed.

        Example:
            >>> from exurotor.model.material import STEEL
            >>> from exurotor.model.shaft import ShaftElement
            >>> from exurotor.model.components import LinearBearing
            >>> m = RotorModel([ShaftElement(0.5, 0.05, STEEL)], bearings=[LinearBearing(1, cxx=50.0)])
            >>> float(m.Matrices(100.0).C[4, 4])
            50.0
        """
        if self._constant is None:
            self._AssembleConstant()
        c = self._constant
        Kb, Cb = self.BearingMatrices(speed)
        return SystemMatrices(c.M.copy(), (c.K + Kb).tocsr(), (c.C + Cb).tocsr(), c.G.copy())

    def UnbalanceForce(self, speed):
        """Complex force amplitude (ndof,) of all unbalances, f(t) = Re(F e^{i speed t}) (N).

        At the node of an unbalance U with phase phi: Fx = U speed^2 e^{i phi}, Fy = -i Fx
        (docs/conventions.md).
        """
        speed = CheckFinite("speed", speed, where="RotorModel.UnbalanceForce")
        F = np.zeros(self.ndof, dtype=complex)
        for u in self.unbalances:
            fx, fy = u.ForceAmplitude(speed)
            F[4 * u.node] += fx
            F[4 * u.node + 1] += fy
        return F

    def __repr__(self):
        return (f"RotorModel({self.name!r}: {self.nElements} elements, {len(self.discs)} discs, "
                f"{len(self.bearings)} bearings, {len(self.supports)} supports, "
                f"{len(self.unbalances)} unbalances, ndof={self.ndof})")
