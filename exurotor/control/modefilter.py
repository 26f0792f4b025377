"""The first vertical and horizontal modes of a closed loop (mode filter) and their damping factors.

A rotor on anisotropic supports has, at low speed, modes that move mostly along x (horizontal) or
along y (vertical, gravity -y) at the sensors. :func:`DirectionalModes` takes the two lowest oscillatory
eigenvalues of a closed (or open) loop whose first states are the plant's and calls vertical the one whose
sensor motion leans more to y; the
real poles of a frequency-dependent film's extra coordinates and of the derivative filter are not
modes and are skipped. :func:`ClosedLoopDamping` does this for a rotor model under PD feedback.
A closed loop with an eigenvalue in the right half-plane is reported unstable (damping < 0).
"""

from dataclasses import dataclass

import numpy as np

from ..errors import NumericalError
from .pd import ClosedLoopModes, RotorStateSpace

__all__ = ["DirectionalModes", "DirectionalModeSet", "ClosedLoopDamping"]

DIRECTIONS = ("vertical", "horizontal")


@dataclass
class DirectionalModeSet:
    """The lowest vertical and horizontal mode of a loop.

    Attributes:
        eigenvalues: {'vertical': lambda, 'horizontal': lambda} (1/s, Im > 0).
        stable: True if every eigenvalue of the loop (not only these two) has Re < 0.
    """
    eigenvalues: dict
    stable: bool = True

    def Damping(self, direction):
        """Damping factor -Re(lambda)/|lambda| (-) of the 'vertical' or 'horizontal' mode."""
        lam = self.eigenvalues[direction]
        return float(-lam.real / abs(lam))

    @property
    def vertical(self):
        """Damping factor of the first vertical mode (-)."""
        return self.Damping("vertical")

    @property
    def horizontal(self):
        """Damping factor of the first horizontal mode (-)."""
        return self.Damping("horizontal")

    def Describe(self):
        """JSON-able: damping factors, stability and eigenvalues [Re, Im] (1/s)."""
        return {"vertical": self.vertical, "horizontal": self.horizontal, "stable": self.stable,
                "eigenvalues": {d: [float(v.real), float(v.imag)] for d, v in self.eigenvalues.items()}}


def DirectionalModes(eigenvalues, eigenvectors, outputMatrix, zero=1e-3):
    """The two lowest oscillatory eigenvalues, as the vertical (sensor motion leaning more to y) and horizontal one.

    Args:
        eigenvalues, eigenvectors: of a loop whose first ``outputMatrix.shape[1]`` states are the plant's.
        outputMatrix: sensor matrix (2 x nPlant), rows x, y.
        zero: eigenvalues with |lambda| below this (1/s) are integration constants, not modes.

    Returns:
        :class:`DirectionalModeSet`.

    Raises:
        NumericalError: a direction has no oscillatory mode.

    Example:
        >>> lam = np.array([-1 + 100j, -1 - 100j, -2 + 150j, -2 - 150j])
        >>> vec = np.array([[1, 1, 0, 0], [0, 0, 1, 1]], complex)    # mode 1 moves x, mode 2 moves y
        >>> m = DirectionalModes(lam, vec, np.eye(2))
        >>> round(m.horizontal, 4), round(m.vertical, 4)
        (0.01, 0.0133)
    """
    C = np.asarray(outputMatrix)
    nP = C.shape[1]
    lam = np.asarray(eigenvalues)
    # oscillatory, not the overdamped poles of the extra coordinates and the filter
    osc = np.nonzero((lam.imag > 1.0) & (np.abs(lam) > zero) & (-lam.real < 0.5 * np.abs(lam)))[0]
    osc = osc[np.argsort(lam.imag[osc])]
    out = {}
    if osc.size >= 2:
        # the two lowest modes; the one whose sensor motion leans more to y is the vertical one (at speed
        # the gyroscopic and film coupling can make both lean to the same axis)
        s = [C @ np.asarray(eigenvectors)[:nP, k] for k in osc[:2]]
        ratio = [abs(v[1]) / max(abs(v[0]), 1e-300) for v in s]
        iv = int(np.argmax(ratio))
        out = {"vertical": complex(lam[osc[iv]]), "horizontal": complex(lam[osc[1 - iv]])}
    elif osc.size == 1:
        v = C @ np.asarray(eigenvectors)[:nP, osc[0]]
        out = {"vertical" if abs(v[1]) > abs(v[0]) else "horizontal": complex(lam[osc[0]])}
    live = np.abs(lam) > 1e-9 * np.max(np.abs(lam))
    if len(out) < 2:
        worst = float(np.max(lam.real[live]))
        raise NumericalError(f"DirectionalModes: found oscillatory modes only for {sorted(out)}; need a vertical and "
                             f"a horizontal one (largest Re(lambda) = {worst:.4g} 1/s"
                             + (": unstable, e.g. a static divergence)" if worst > 0 else ")"))
    return DirectionalModeSet(eigenvalues={d: out[d] for d in DIRECTIONS}, stable=bool(np.all(lam.real[live] < 0)))


def ClosedLoopDamping(system, speed, inputMatrix, outputMatrix, Kp=None, Kd=0.0, N=1e4):
    """First vertical and horizontal mode of a rotor model under the PD law (``Kp`` None: open loop).

    Args:
        system: a LinearRotorSystem (e.g. a RotorModel with a gas film).
        speed: spin speed (rad/s).
        inputMatrix: B* (ndof x 2) actuator force per volt (N/V); outputMatrix: C* (2 x ndof).
        Kp, Kd, N: PD gains (V/m, V s/m) and derivative filter corner (rad/s).

    Returns:
        :class:`DirectionalModeSet`.
    """
    A, B, C = RotorStateSpace(system, speed, inputMatrix, outputMatrix)
    lam, vec = ClosedLoopModes(A, B, C, 0.0 if Kp is None else Kp, Kd, N)
    return DirectionalModes(lam, vec, C)
