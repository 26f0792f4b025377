"""Exudyn multibody model of the Iskakov et al. 2022 centrifuge, and its comparison in dimensionless variables.

The model (:func:`CreateCentrifugeMbs`) is the scaled studied rig built with the centrifuge builder
(:func:`exurotor.builders.centrifuge.CreateCentrifugeRotor`, on the generic hinged-rotor builder);
this module maps the dimensionless ramps and initial whirl onto it:

* one rigid body (``NodeRigidBodyRxyz``, spin = body z) with mass m, transverse inertia JT about the
  disc centre, polar inertia JP, its node at the disc height L; the unbalance is the centre-of-mass
  offset e (so that the spin feels the whirl: Sommerfeld effect);
* a spherical joint at the lower end z = 0 (ideal, for the implicit generalized-alpha solver; or a
  stiff penalty spring for explicit solvers);
* the rubber support at z = l0 as a ``CartesianSpringDamper`` carrying
  :class:`~exurotor.laws.cubic.CubicSupport` (recorded as an ``exudyn.symbolic`` user function);
* gravity -z: by default the weight m g acts at the disc centre on the axis, which gives exactly the
  reconstruction's destiffening -m g L (``gravityAt='centerOfMass'`` adds the rotating moment m g e
  of the eccentric weight, 0.5 % of the unbalance forcing, that the paper's equations do not have);
* the spin driven by :class:`~exurotor.laws.dcmotor.DCMotor` (``TorsionalSpringDamper``, symbolic) or
  prescribed by an :class:`~exurotor.laws.dcmotor.IdealSource` (stiff PD drive).

**Scale.** The dimensionless study has whirl amplitudes a ~ 1-1.4, i.e. tilt angles of about one
radian if taken literally, where the small-angle reconstruction means nothing. The dimensionless
equations have an exact scaling: with x = eps X, the rig with

    e -> eps e,  c3 -> c3 / eps^2,  b3 -> b3 / eps^2,  R -> R / eps^2 (chi -> eps^2 chi)

has tilt angles eps X, where X solves the *same* dimensionless equations (q, j, mu1, mu3, C3, chi of
the study) except that the motor equation's inertia becomes ``I' = j / eps^2 + je`` instead of
``j + je`` (a single rigid body cannot have a gyroscopic polar inertia JP and a spin inertia
eps^2 JP at once). The stationary regimes, their stability determinant and the jump points do not
depend on I; in a slow passage (nu = 0.00025) the passage numbers change by about 1e-4 in aMax and
1e-3 in u1 at the jump for eps = 0.1 (measured, docs/centrifuge.md). :func:`EquivalentParameters`
gives the parameters of the X-equations *with* I', so the Exudyn model and the dimensionless
equations describe the same physics; the remaining difference is the geometric nonlinearity of the
multibody model (sin alpha vs alpha, ~alpha^2/6 = 0.3 % at alpha = 0.13 rad for eps = 0.1).

The scaled rig (:func:`~exurotor.machines.centrifuge.ScaledCentrifugeModel`) and its parameters
(:func:`~exurotor.analysis.centrifuge.EquivalentParameters`) live in the model and analysis layers and
are re-exported here; this module maps the paper's data and dimensionless ramps onto the builder
and reads the runs back in dimensionless variables.

Default eps = 0.1: the largest tilt in the study's passages is 0.128 rad (support deflection 42 mm);
the Exudyn passage aMax then agrees with the full equations to 0.3 %, the jump to 4e-4 in u1.

Example:
    >>> from exurotor.machines.centrifuge import LoadCentrifugeModel
    >>> m = LoadCentrifugeModel("centrifuge")
    >>> run = SimulateCentrifugeMbs(m, tauEnd=50.0, source="ideal", speedStart=0.9)  # doctest: +SKIP
    >>> run.passage.amplitude.max() < 0.2                                             # doctest: +SKIP
    True
"""

import math
import time
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from ..analysis.centrifuge import EquivalentParameters
from ..checks import CheckChoice, CheckFinite, CheckPositive
from ..errors import InputError
from ..machines.centrifuge import DEFAULT_SCALE, ScaledCentrifugeModel

__all__ = ["DEFAULT_SCALE", "ScaledCentrifugeModel", "EquivalentParameters", "CentrifugeMbs",
           "CreateCentrifugeMbs", "MbsPassage", "SimulateCentrifugeMbs", "CentrifugeEigenvalues",
           "CentrifugeCriticalSpeedsMbs", "CentrifugeLinearSystem"]


@dataclass
class CentrifugeMbs:
    """The assembled Exudyn centrifuge and what is needed to read it in dimensionless variables.

    Attributes:
        mbs: the MainSystem (assembled).
        items: :class:`~exurotor.builders.rigid.RigidRotorItems` (from
            :func:`~exurotor.builders.hinged.CreateHingedRotor`).
        model: the scaled :class:`CentrifugeModel` that was built.
        scale: eps.
        timeScale: p (1/s), tau = p t.
        source: 'ideal' or 'nonIdeal'.
        u1Start, rate, speedStart: the dimensionless ramp (u1 = u1Start + rate tau, or W = speedStart + rate tau).
        motor: the DCMotor (non-ideal) or IdealSource.
        systemContainer: the SystemContainer owning ``mbs`` when :func:`SimulateCentrifugeMbs` made it
            (kept alive with the result), else None.
    """
    mbs: Any = field(repr=False)
    items: Any = field(repr=False)
    model: Any
    scale: float
    timeScale: float
    source: str
    u1Start: float
    rate: float
    speedStart: float
    motor: Any = None
    systemContainer: Any = field(default=None, repr=False)


def CreateCentrifugeMbs(mbs, model, scale=DEFAULT_SCALE, source="nonIdeal", u1Start=None, speedStart=None,
                        rate=0.0, tauEnd=None, form=None, isotropic=True, initial=None,
                        jointStiffness=None, symbolic=True, driveBandwidth=2000.0, gravityAt="axis"):
    """Add the hinged centrifuge rotor (module docstring) to ``mbs`` and assemble it.

    Args:
        mbs: an Exudyn MainSystem.
        model: :class:`~exurotor.machines.centrifuge.CentrifugeModel` with the paper's data (unscaled).
        scale: eps (tilt angle = eps * dimensionless amplitude), in (0, 1]; 1 builds the paper's rig.
        source: 'nonIdeal' (DC motor, voltage ramp u1(tau) = u1Start + rate tau) or 'ideal'
            (speed W(tau) = speedStart + rate tau).
        u1Start: dimensionless voltage at tau = 0 (non-ideal); U = c_e p u1.
        speedStart: dimensionless speed at tau = 0 (ideal source), or initial W (non-ideal; default the
            stationary speed of the averaged model at u1Start).
        rate: nu = du1/dtau or dW/dtau.
        tauEnd: end of the ramp (-), required when rate != 0 (the schedule is constant afterwards).
        form: support form override ('perAxis' or 'radial').
        isotropic: c12 = c11 (the study's passages); False uses the model's c12.
        initial: dimensionless X-state [x, x', y, y'] at tau = 0 (tilts alpha = eps x, beta = eps y);
            default the stable stationary averaged whirl (:func:`~exurotor.analysis.centrifuge.StationaryStart`).
        jointStiffness: None for an ideal spherical joint (implicit solvers), or the stiffness (N/m) of a
            penalty joint with 1 % damping that explicit solvers can integrate (RK44 needs
            h < 2.8 / sqrt(kj J0 / (m JT)), 5.2e-4 s for kj = 1e7; a compliance of 1e7 N/m lowers the
            tilt frequency by 3e-4).
        symbolic: record the support law and the motor torque as exudyn.symbolic user functions.
        driveBandwidth: bandwidth (rad/s) of the prescribed-spin PD drive (ideal source).
        gravityAt: 'axis' (default): the weight m g acts at the disc centre on the geometric axis, which
            gives exactly the reconstruction's destiffening -m g L; 'centerOfMass': at the eccentric
            centre of mass (the true rig), which adds a rotating moment m g e, i.e. a forcing
            g / (L Omega^2) = 0.5 % stronger at Omega = 65 1/s, absent from the paper's equations.

    Returns:
        :class:`CentrifugeMbs`.

    Raises:
        InputError: bad arguments (also negative damping or zero stiffness in ``model``), or a run-up
            voltage ramp (rate > 0) whose no-load speed never reaches the critical speed (the forward
            one for an isotropic support, the lower one otherwise).
    """
    from ..analysis.centrifuge import CentrifugeCriticalSpeeds, StationaryStart, WhirlState
    from ..builders.centrifuge import CreateCentrifugeRotor
    from ..laws.dcmotor import CheckRampReachesSpeed, IdealSource, Schedule
    w = "CreateCentrifugeMbs"
    CheckChoice("source", source, ("ideal", "nonIdeal"), where=w)
    CheckChoice("gravityAt", gravityAt, ("axis", "centerOfMass"), where=w)
    rate = CheckFinite("rate", rate, where=w)
    kj = None if jointStiffness is None else CheckPositive("jointStiffness", jointStiffness, where=w)
    if rate != 0.0:
        if tauEnd is None:
            raise InputError(f"{w}: rate = {rate!r} needs tauEnd (end of the ramp)")
        tauEnd = CheckPositive("tauEnd", tauEnd, where=w)
    rig = ScaledCentrifugeModel(model, scale)
    if form is not None:
        rig = replace(rig, supportForm=CheckChoice("form", form, ("perAxis", "radial"), where=w))
    rig.Support(isotropic=isotropic)             # checks stiffness > 0, damping >= 0 before any work
    rig.Motor(1.0)                                # checks the motor constants
    par, d = EquivalentParameters(model, scale, form=rig.supportForm, isotropic=isotropic)
    p = d.timeScale
    eps = float(scale)
    if source == "nonIdeal":
        u1s = CheckPositive("u1Start", u1Start, where=w)
        u1e = u1s + rate * (tauEnd or 0.0)
        if u1e <= 0.0:
            raise InputError(f"{w}: the voltage ramp u1 = {u1s} + {rate} tau ends at u1 = {u1e:.4g} <= 0")
        volt = Schedule([0.0, (tauEnd or 1.0) / p], [rig.backEmfConstant * p * u1s, rig.backEmfConstant * p * u1e],
                        name="voltage")
        drive = rig.Motor(volt)
        if rate > 0.0:   # a run-up is meant to pass the resonance: the ramp must get there
            # isotropic: the unbalance excites the forward one
            cs = CentrifugeCriticalSpeeds(rig, isotropic=isotropic)
            CheckRampReachesSpeed(drive, cs[1] if isotropic else cs[0])
        if initial is None or speedStart is None:
            a, psi, W0 = StationaryStart(par, u1=u1s)
        W0 = CheckPositive("speedStart", speedStart, where=w) if speedStart is not None else W0
        speed, driveTorque = W0 * p, drive
    else:
        W0 = CheckPositive("speedStart", speedStart, where=w)
        We = W0 + rate * (tauEnd or 0.0)
        if We <= 0.0:
            raise InputError(f"{w}: the speed ramp W = {W0} + {rate} tau ends at W = {We:.4g} <= 0")
        drive = IdealSource(([0.0, (tauEnd or 1.0) / p], [W0 * p, We * p]))
        if initial is None:
            a, psi, _ = StationaryStart(par, W=W0)
        speed, driveTorque = drive, None
    if initial is None:
        initial = WhirlState(a, psi, W0)
    if len(initial) != 4:
        raise InputError(f"{w}: initial = {initial!r}: must be [x, x', y, y'] (dimensionless)")
    x, vx, y, vy = (CheckFinite("initial[]", v, where=w) * eps for v in initial)
    items = CreateCentrifugeRotor(mbs, rig, speed=speed, driveTorque=driveTorque, isotropic=isotropic,
                                  initialTilt=[x, y], initialTiltRate=[vx * p, vy * p], jointStiffness=kj,
                                  symbolic=symbolic, driveBandwidth=driveBandwidth, gravityAt=gravityAt)
    mbs.Assemble()
    return CentrifugeMbs(mbs=mbs, items=items, model=rig, scale=eps, timeScale=p, source=source,
                         u1Start=float(u1Start) if u1Start is not None else math.nan, rate=rate,
                         speedStart=float(W0), motor=drive)


@dataclass
class MbsPassage:
    """Result of :func:`SimulateCentrifugeMbs`.

    Attributes:
        passage: :class:`~exurotor.analysis.centrifuge.Passage` in dimensionless X-variables
            (x = alpha / eps, tau = p t, W = Omega / p), kind 'exudyn'.
        wallTime: wall-clock time of the Exudyn solve (s).
        steps: number of solver steps.
        maxTilt: largest tilt angle of the rig (rad).
        centrifuge: the :class:`CentrifugeMbs`.
    """
    passage: Any
    wallTime: float
    steps: int
    maxTilt: float
    centrifuge: Any = field(repr=False, default=None)


def SimulateCentrifugeMbs(model, tauEnd, source="nonIdeal", u1Start=None, speedStart=None, rate=0.0,
                          scale=DEFAULT_SCALE, form=None, isotropic=True, initial=None, stepSize=None,
                          solver="GeneralizedAlpha", sampleStep=0.25, jointStiffness=None, symbolic=True,
                          progress=None, gravityAt="axis"):
    """Build the centrifuge in a new mbs, integrate it to ``tauEnd`` and return the dimensionless passage.

    Args:
        model, scale, source, u1Start, speedStart, rate, form, isotropic, initial, jointStiffness,
            symbolic, gravityAt: as in :func:`CreateCentrifugeMbs`.
        tauEnd: dimensionless end time (-), > 0.
        stepSize: solver step (s); default 5e-4 s (about 190 steps per revolution at 65 1/s).
        solver: an Exudyn solver name of :func:`~exurotor.builders.simulate.SimulateTime`.
        sampleStep: output spacing in tau (as :func:`~exurotor.analysis.centrifuge.SimulateFull`).
        progress: show a progress bar (default: for long runs).

    Returns:
        :class:`MbsPassage`.
    """
    from ..analysis.centrifuge import Passage, RevolutionEnvelope
    from ..builders.simulate import SimulateTime
    tauEnd = CheckPositive("tauEnd", tauEnd, where="SimulateCentrifugeMbs")
    from ..builders.system import NewSystem  # lazy: importing this module stays free of exudyn
    SC, mbs = NewSystem()
    cm = CreateCentrifugeMbs(mbs, model, scale=scale, source=source, u1Start=u1Start, speedStart=speedStart,
                             rate=rate, tauEnd=tauEnd, form=form, isotropic=isotropic, initial=initial,
                             jointStiffness=jointStiffness, symbolic=symbolic, gravityAt=gravityAt)
    cm.systemContainer = SC
    p = cm.timeScale
    h = 5e-4 if stepSize is None else CheckPositive("stepSize", stepSize, where="SimulateCentrifugeMbs")
    t0 = time.perf_counter()
    res = SimulateTime(mbs, tauEnd / p, stepSize=h, solver=solver, sampleTime=sampleStep / p / 4, progress=progress)
    wall = time.perf_counter() - t0
    l0, eps = cm.model.supportHeight, cm.scale
    t, xs, ys = cm.items.Displacement(l0)
    ts, ang, om = cm.items.Spin()
    # small-angle reading: x = alpha / eps with alpha = asin(x_s / l0) (support point on the tilted axis)
    tau = t * p
    tEval = np.arange(0.0, tauEnd + 0.5 * sampleStep, sampleStep)
    tEval = tEval[tEval <= tau[-1] + 1e-9]
    X = np.interp(tEval, tau, np.arcsin(np.clip(xs / l0, -1, 1)) / eps)
    Y = np.interp(tEval, tau, np.arcsin(np.clip(ys / l0, -1, 1)) / eps)
    if source == "ideal":   # the prescribed speed
        W = cm.speedStart + rate * np.minimum(tEval, tauEnd)
    else:
        # W = phi' from the third Rxyz angle, averaged over one revolution: the angle and omega_z of the
        # tilted body carry whirl terms of second order in the tilt (eps^2 a^2 W, ~1 % at 0.13 rad)
        from scipy.ndimage import uniform_filter1d
        keep = np.concatenate([[True], np.diff(ts) > 0.0])
        W = np.interp(tEval, ts[keep] * p, np.gradient(ang[keep], ts[keep]) / p)
        n = max(1, int(round(2 * math.pi / max(float(np.median(W)), 1e-3) / sampleStep)))
        W = uniform_filter1d(W, size=n, mode="nearest")
    if source == "nonIdeal":
        u1 = cm.u1Start + rate * np.minimum(tEval, tauEnd)
    else:
        u1 = cm.speedStart + rate * tEval
    amp = np.hypot(X, Y)
    pas = Passage(tau=tEval, amplitude=amp, envelope=RevolutionEnvelope(amp, tEval, W), speed=W, controlParameter=u1,
                  x=X, y=Y, kind="exudyn", source=source)
    return MbsPassage(passage=pas, wallTime=wall, steps=res.numberOfSteps, maxTilt=float(np.max(amp) * eps),
                      centrifuge=cm)


def CentrifugeEigenvalues(model, speed=0.0, isotropic=False, jointStiffness=1e9):
    """Exudyn eigenvalues (1/s) of the hinged rotor linearised upright at spin ``speed`` (rad/s).

    The rig of ``model`` itself (no scaling, no unbalance) through
    :func:`~exurotor.builders.hinged.HingedRotorEigenvalues`: penalty joint of stiffness
    ``jointStiffness`` (N/m) prestressed by m g (so that the linearisation has the gravity
    destiffening -m g L); the two tilt modes, sorted by Im(lambda).

    Example:
        >>> from exurotor.machines.centrifuge import LoadCentrifugeModel
        >>> lam = CentrifugeEigenvalues(LoadCentrifugeModel("centrifuge"))   # doctest: +SKIP
        >>> [round(float(v.imag), 2) for v in lam]                            # doctest: +SKIP
        [65.01, 71.24]
    """
    from ..builders.hinged import HingedRotorEigenvalues
    w = "CentrifugeEigenvalues"
    speed = CheckFinite("speed", speed, where=w)
    kj = CheckPositive("jointStiffness", jointStiffness, where=w)
    m = model
    return HingedRotorEigenvalues(m.mass, m.polarInertia, m.transverseInertia, m.diskHeight, m.supportHeight,
                                  m.Support(isotropic=isotropic), speed=speed, gravity=[0.0, 0.0, -m.gravity],
                                  jointStiffness=kj)


def CentrifugeCriticalSpeedsMbs(model, isotropic=False, jointStiffness=1e9, tol=1e-10):
    """Synchronous critical speeds (rad/s) from Exudyn eigenvalues: fixed points Im(lambda_k(Omega)) = Omega.

    Forward whirl frequencies rise with speed (gyroscopic stiffening) slowly, so the fixed-point
    iteration Omega <- Im(lambda_k(Omega)) converges fast (factor ~ JP/J0 per step).

    Returns:
        (omega1, omega2) in rad/s.
    """
    out = []
    for k in (0, 1):
        W = float(CentrifugeEigenvalues(model, 0.0, isotropic, jointStiffness)[k].imag)
        for _ in range(40):
            lam = CentrifugeEigenvalues(model, W, isotropic, jointStiffness)
            # the whirl branch that meets Omega: the k-th after sorting (forward branch is the upper one)
            Wn = float(lam[k].imag)
            if abs(Wn - W) < tol * W:
                W = Wn
                break
            W = Wn
        out.append(W)
    return tuple(out)


class CentrifugeLinearSystem:
    """The Exudyn hinged rotor of ``model`` linearised upright at each speed, as a linear rotor
    system (:mod:`exurotor.model.base`) for the matrix-path analyses and the standard rotor figures.

    At each speed Omega the rig (no unbalance; penalty joint prestressed by m g, as
    :func:`CentrifugeEigenvalues`) is built with the spin prescribed at Omega and linearised by
    Exudyn (``mbs.ComputeLinearizedSystem``): M, K and D (the gyroscopic terms of the spinning body
    included; ``G`` is zero). The body node's coordinates q = [x, y, z, thetaX, thetaY, phi] (at the
    disc centre z_c) are mapped onto p = [x_s, y_s, x_c, y_c, z, phi], the axis points at the support
    height z_s and at the disc (stations 0 and 1, ``nodePositions`` = [z_s, z_c]):
    x(z) = x + (z - z_c) thetaY, y(z) = y - (z - z_c) thetaX. The axial coordinate (the stiff joint)
    and the prescribed spin (its stiff drive) do not couple to the tilt in the upright linearisation
    and are left out: the system has the 4 lateral coordinates. The unbalance m e acts at the disc
    centre: F = m e Omega^2 (1, -i) on (x_c, y_c), its phase reference t = 0 along +x.

    Args:
        model: a :class:`~exurotor.machines.centrifuge.CentrifugeModel`.
        isotropic: support with c12 = c11 (else the rig's anisotropic support).
        jointStiffness: penalty stiffness of the hinge (N/m).

    Example:
        >>> from exurotor.machines.centrifuge import LoadCentrifugeModel
        >>> from exurotor.analysis.modalanalysis import ModalAnalysis
        >>> s = CentrifugeLinearSystem(LoadCentrifugeModel("centrifuge"))
        >>> [round(float(f), 2) for f in ModalAnalysis(s, 0.0, nModes=2).dampedFrequencies]
        [65.01, 71.24]
    """

    def __init__(self, model, isotropic=False, jointStiffness=1e9):
        w = "CentrifugeLinearSystem"
        if not all(hasattr(model, a) for a in ("mass", "polarInertia", "transverseInertia", "Support")):
            raise InputError(f"{w}: model = {model!r}: must be a CentrifugeModel")
        self.model = model
        self.isotropic = bool(isotropic)
        self.jointStiffness = CheckPositive("jointStiffness", jointStiffness, where=w)
        self.ndof = 4
        self.lateralDofs = np.array([[0, 1], [2, 3]])
        self.nodePositions = np.array([float(model.supportHeight), float(model.diskHeight)])
        self.isSpeedDependent = True
        arm = float(model.supportHeight) - float(model.diskHeight)
        # q = T p: x = x_c, y = y_c, thetaY = (x_s - x_c) / arm, thetaX = -(y_s - y_c) / arm
        T = np.zeros((6, 6))
        T[0, 2] = T[1, 3] = T[2, 4] = T[5, 5] = 1.0
        T[4, 0], T[4, 2] = 1.0 / arm, -1.0 / arm
        T[3, 1], T[3, 3] = -1.0 / arm, 1.0 / arm
        self._T = T
        self._cache = {}

    def Matrices(self, speed):
        """:class:`~exurotor.model.base.SystemMatrices` of Exudyn's linearisation at ``speed`` (rad/s)."""
        from ..builders.hinged import CreateHingedRotor
        from ..builders.system import NewSystem
        from ..model.base import SystemMatrices
        speed = CheckFinite("speed", speed, where="CentrifugeLinearSystem.Matrices")
        if speed not in self._cache:
            m = self.model
            SC, mbs = NewSystem()
            items = CreateHingedRotor(mbs, m.mass, m.polarInertia, m.transverseInertia, m.diskHeight,
                                      m.supportHeight, m.Support(isotropic=self.isotropic), speed=speed,
                                      gravity=[0.0, 0.0, -m.gravity], gravityAt="centerOfMass",
                                      jointStiffness=self.jointStiffness, name="centrifuge")
            mbs.Assemble()
            M, K, D = (np.asarray(A, dtype=float) for A in mbs.ComputeLinearizedSystem()[:3])
            i0 = int(mbs.GetNodeODE2Index(items.node))
            if M.shape != (6, 6) or i0 != 0:
                raise InputError(f"CentrifugeLinearSystem: the Exudyn model has {M.shape[0]} coordinates, "
                                 f"expected the 6 of its one rigid body")
            T = self._T
            mats = [T.T @ A @ T for A in (M, K, D)]
            for A, what in zip(mats, ("mass", "stiffness", "damping")):
                # the left-out axial and spin coordinates must not couple to the lateral ones
                scale = np.max(np.abs(A[:4, :4]))
                if np.max(np.abs(A[:4, 4:])) > 1e-9 * scale or np.max(np.abs(A[4:, :4])) > 1e-9 * scale:
                    raise InputError(f"CentrifugeLinearSystem: the {what} matrix couples the tilt to the axial "
                                     f"or spin coordinate at {speed:g} rad/s: not an upright linearisation")
            self._cache[speed] = SystemMatrices(*(A[:4, :4] for A in mats), np.zeros((4, 4)))
        return self._cache[speed]

    def UnbalanceForce(self, speed):
        """Complex (4,) unbalance force (N) of f(t) = Re(F e^{i speed t}) on (x_s, y_s, x_c, y_c)."""
        U = float(self.model.mass) * float(self.model.eccentricity)
        f = np.zeros(6, dtype=complex)
        f[0], f[1] = U * speed ** 2, -1j * U * speed ** 2   # on the node (disc centre): q coordinates
        return (self._T.T @ f)[:4]
