"""Frequency-dependent bearing as a RotorModel component with extra coordinates (rational fit).

A gas film has coefficients that depend on the excitation frequency w (compressibility): the film
force on the journal is ``F(s) = -Z(s) x(s)`` with ``Z(i w) = K(w) + i w D(w)`` (row = force,
column = displacement, docs/conventions.md). :class:`~exurotor.reynolds.rationalfit.RationalFit`
writes it as a spring in parallel with Maxwell elements,
``Z(s) = k0 + sum_m k_m s / (s + a_m)``, and this component realises the fit with two extra
second-order coordinates per pole (``RationalFit.SecondOrderBlocks``)::

    rotor rows (x, y of the node):  ... + (k0 + sum k_m) x - sum_m k_m w_m = f
    extra rows (per pole m):        mu (w_m'' + a_m w_m' - a_m x') = 0

(``mu`` a mass scale, 1 kg by default: it only scales the rows). The same blocks go into ``M, K, C``
of the :class:`~exurotor.model.rotor.RotorModel` through its extension hook, so the matrix path
(``ModalAnalysis``, ``Campbell``) and the Exudyn model (``CreateFlexibleRotor``, which takes the
model's matrices) see the same augmented system. Each extra coordinate adds an eigenvalue at 0
(integration constant) and one at ``-a_m``; both are real and are not modes.

Speed dependence: one fit per spin speed (all with the same number of poles); poles, k0 and
residues are interpolated linearly in the speed, and a speed outside the table is refused.
:func:`SynchronousGasBearing` gives the simpler synchronous model (coefficients at w = Omega) as a
speed-tabulated :class:`~exurotor.model.components.LinearBearing`.
"""

import numpy as np

from ..checks import CheckFinite, CheckInteger, CheckPositive
from ..errors import InputError
from ..model.components import LinearBearing

__all__ = ["FrequencyDependentBearing", "SynchronousGasBearing"]


class FrequencyDependentBearing:
    """Bearing with frequency-dependent coefficients realised by extra coordinates (hook component).

    Args:
        node: shaft node (0-based).
        fits: a :class:`~exurotor.reynolds.rationalfit.RationalFit`, or a list of them, one per speed.
        speeds: spin speeds (rad/s) of the fits, strictly increasing (needed for more than one fit).
        massScale: mass of the extra coordinates (kg); scales their rows only.
        name: label of the extra coordinates.

    Example:
        >>> import numpy as np
        >>> from exurotor.reynolds.rationalfit import RationalFit
        >>> w = np.linspace(0, 1e4, 30)
        >>> Z = (1e6 + 5e5 * (1j * w) / (1j * w + 2e3))[:, None, None] * np.eye(2)
        >>> b = FrequencyDependentBearing(3, RationalFit.Fit(w, Z, nPoles=1))
        >>> b.ExtraCoordinates()
        ['gb3.w1x', 'gb3.w1y']
        >>> K, D = b.Coefficients(0.0)
        >>> round(float(K[0, 0]))
        1000000
    """

    def __init__(self, node, fits, speeds=None, massScale=1.0, name=None):
        w = "FrequencyDependentBearing"
        self.node = CheckInteger("node", node, low=0, where=w)
        fits = list(fits) if isinstance(fits, (list, tuple)) else [fits]
        if not fits:
            raise InputError(f"{w}: fits is empty: give at least one RationalFit")
        for i, f in enumerate(fits):
            if not all(hasattr(f, a) for a in ("poles", "k0", "residues")):
                raise InputError(f"{w}: fits[{i}] = {f!r}: must be a RationalFit")
        nP = len(fits[0].poles)
        for i, f in enumerate(fits):
            if len(f.poles) != nP:
                raise InputError(f"{w}: fits[{i}] has {len(f.poles)} poles, fits[0] has {nP}: all fits "
                                 "need the same number of poles")
        if speeds is None:
            if len(fits) != 1:
                raise InputError(f"{w}: {len(fits)} fits need speeds (rad/s), one per fit")
            speeds = [0.0]
        sp = np.asarray([CheckFinite(f"speeds[{i}]", s, where=w) for i, s in enumerate(np.ravel(speeds))])
        if sp.size != len(fits):
            raise InputError(f"{w}: speeds has {sp.size} values, fits has {len(fits)}: one speed per fit")
        if np.any(np.diff(sp) <= 0):
            raise InputError(f"{w}: speeds = {sp.tolist()}: must be strictly increasing (rad/s)")
        self.speeds = sp
        self.fits = fits
        self.nPoles = nP
        self.massScale = CheckPositive("massScale", massScale, where=w)
        self.name = str(name) if name is not None else f"gb{self.node}"
        self._poles = np.array([f.poles for f in fits])            # (nS, M)
        self._k0 = np.array([f.k0 for f in fits])                  # (nS, 2, 2)
        self._res = np.array([f.residues for f in fits])           # (nS, M, 2, 2)

    @property
    def isSpeedDependent(self):
        """True for more than one fit (speed table)."""
        return len(self.fits) > 1

    def ExtraCoordinates(self):
        """Names of the 2 M extra coordinates: w1x, w1y, w2x, ..."""
        return [f"{self.name}.w{m + 1}{c}" for m in range(self.nPoles) for c in "xy"]

    def _Bracket(self, speed, where):
        """(i, a): ``speed`` lies at fraction a between the tabulated speeds i and i + 1 (speed table only)."""
        s = CheckFinite("speed", speed, where=where)
        sp = self.speeds
        if not sp[0] - 1e-9 * max(1.0, abs(sp[0])) <= s <= sp[-1] + 1e-9 * max(1.0, abs(sp[-1])):
            raise InputError(f"FrequencyDependentBearing: speed = {speed!r}: outside the fitted speeds "
                             f"[{sp[0]:g}, {sp[-1]:g}] rad/s")
        i = int(np.clip(np.searchsorted(sp, s) - 1, 0, sp.size - 2))
        return i, (s - sp[i]) / (sp[i + 1] - sp[i])

    def Parameters(self, speed=0.0):
        """(poles (M,), k0 (2, 2), residues (M, 2, 2)) at ``speed`` (rad/s), linear in speed."""
        if self.speeds.size == 1:
            CheckFinite("speed", speed, where="FrequencyDependentBearing.Parameters")
            return self._poles[0], self._k0[0], self._res[0]
        i, a = self._Bracket(speed, "FrequencyDependentBearing.Parameters")

        def Mix(A):
            return (1 - a) * A[i] + a * A[i + 1]
        return Mix(self._poles), Mix(self._k0), Mix(self._res)

    def FitAt(self, speed=0.0):
        """The :class:`~exurotor.reynolds.rationalfit.RationalFit` realised at ``speed`` (rad/s).

        Between tabulated speeds its poles, k0 and residues are interpolated (:meth:`Parameters`);
        its error fields are the larger of the two neighbouring fits' (not re-checked).
        """
        if self.speeds.size == 1:
            CheckFinite("speed", speed, where="FrequencyDependentBearing.FitAt")
            return self.fits[0]
        from ..reynolds.rationalfit import RationalFit
        i, _ = self._Bracket(speed, "FrequencyDependentBearing.FitAt")
        poles, k0, res = self.Parameters(speed)
        lo, hi = self.fits[i], self.fits[i + 1]
        return RationalFit(poles=poles, k0=k0, residues=res, fitError=max(lo.fitError, hi.fitError),
                           coefficientErrors=np.maximum(lo.coefficientErrors, hi.coefficientErrors),
                           frequencies=lo.frequencies)

    def Coefficients(self, frequency, speed=0.0):
        """(K, D) (2x2) of the realised model at excitation frequency w (rad/s) and ``speed``."""
        wf = CheckFinite("frequency", frequency, where="FrequencyDependentBearing.Coefficients")
        poles, k0, res = self.Parameters(speed)
        s = 1j * wf
        Z = k0 + np.einsum("m,mij->ij", s / (s + poles), res)
        D = Z.imag / wf if wf != 0 else np.einsum("m,mij->ij", 1.0 / poles, res)
        return Z.real, D

    def Blocks(self, speed=0.0):
        """Second-order blocks at ``speed`` (RationalFit.SecondOrderBlocks) with the mass scale on the extra rows."""
        b = self.FitAt(speed).SecondOrderBlocks()
        mu = self.massScale
        return {"Kxx": b["Kxx"], "Kxw": b["Kxw"], "Mww": mu * b["Mww"], "Dww": mu * b["Dww"], "Dwx": mu * b["Dwx"]}

    def AddToMatrices(self, add, nodeDofs, extraDofs, speed):
        """RotorModel hook: add the augmented M, K, C blocks (module docstring)."""
        if len(extraDofs) != 2 * self.nPoles:
            raise InputError(f"FrequencyDependentBearing.AddToMatrices: extraDofs has {len(extraDofs)} "
                             f"entries, expected {2 * self.nPoles}")
        b = self.Blocks(speed)
        xy = list(nodeDofs[:2])
        ex = list(extraDofs)
        add("M", ex, ex, b["Mww"])
        add("K", xy, xy, b["Kxx"])
        if ex:
            add("K", xy, ex, b["Kxw"])
            add("C", ex, ex, b["Dww"])
            add("C", ex, xy, b["Dwx"])

    @classmethod
    def FromTable(cls, node, table, nPoles=3, **kwargs):
        """Rational fits of a :class:`~exurotor.reynolds.tables.CoefficientTable`, one per speed.

        The poles are fitted at the first speed and shared by all speeds (residues by linear least
        squares per speed), so that interpolating the residues in speed interpolates Z(s) itself.
        """
        from ..reynolds.rationalfit import RationalFit
        base = RationalFit.Fit(table.frequencies, table.impedance[0], nPoles=nPoles)
        fits = [base] + [RationalFit.FitWithPoles(table.frequencies, Z, base.poles) for Z in table.impedance[1:]]
        return cls(node, fits, speeds=table.speeds if len(fits) > 1 else None, **kwargs)

    def __repr__(self):
        return (f"FrequencyDependentBearing(node={self.node}, nPoles={self.nPoles}, "
                f"speeds={len(self.speeds)})")


def SynchronousGasBearing(node, table):
    """LinearBearing with the synchronous coefficients K(w = Omega), D(w = Omega) vs speed Omega.

    Args:
        node: shaft node.
        table: CoefficientTable whose frequencies cover its speeds (bilinear interpolation).

    Returns:
        :class:`~exurotor.model.components.LinearBearing` (speed table; constant for one speed).
    """
    sp = np.asarray(table.speeds, float)
    vals = {k: [] for k in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")}
    for s in sp:
        K, D = table.Interpolate(abs(float(s)), float(s))
        for i, a in enumerate("xy"):
            for j, b in enumerate("xy"):
                vals["k" + a + b].append(float(K[i, j]))
                vals["c" + a + b].append(float(D[i, j]))
    if sp.size == 1:
        return LinearBearing(node=node, **{k: v[0] for k, v in vals.items()})
    return LinearBearing(node=node, speeds=sp, **vals)
