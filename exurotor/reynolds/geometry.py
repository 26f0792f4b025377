"""Description of a hybrid (injection-fed) gas journal bearing: gas, injectors, bearing.

All quantities SI. The film angle theta is measured from +x toward +y (the spin direction), the
axial coordinate z runs from 0 to L along the bearing. The film thickness of a journal at (X, Y) is
``h = C - X cos(theta) - Y sin(theta)`` (see docs/gas_bearing.md).

Injector model (paper's Eq. 2, reconstructed geometry): gas flows from the supply through an annular
passage of outer diameter ``orificeDiameter`` (d0) and inner diameter d_int = d0 - 2*gap (the pin),
of length ``feedLength``; the flow is fully developed annular Hagen-Poiseuille flow driven by
(p_sup - p)/feedLength, scaled by the discharge coefficient. The actuator input u (V) changes the
radial pin gap of each injector by ``gapPerInput * inputMap[k, m] * u_m``.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ..checks import CheckFinite, CheckPositive, CheckRange
from ..errors import InputError

__all__ = ["Gas", "Injector", "GasBearing", "AnnularFlowFactor"]


def AnnularFlowFactor(outerDiameter, innerDiameter):
    """Integral of the annular Poiseuille profile bracket of paper's Eq. 2 over the annulus (m^4).

    Q_hat = (pi/2) [ro^4 - ri^4 - (ro^2 - ri^2)^2 / ln(ro/ri)], so that the volumetric flow is
    Q = C_d/(4 mu) * dp/dx * Q_hat. Accepts complex innerDiameter (for complex-step derivatives).

    Example:
        >>> q = AnnularFlowFactor(2e-3, 2e-3 - 2 * 45e-6)
        >>> bool(abs(q / (math.pi * 2e-3 * 45e-6 ** 3 / 3) - 1) < 0.05)   # narrow-gap limit pi d0 g^3 / 3
        True
    """
    ro = outerDiameter / 2.0
    ri = innerDiameter / 2.0
    a = ro * ro - ri * ri
    lnr = np.log(ro / ri)
    return (math.pi / 2.0) * (ro ** 4 - ri ** 4 - a * a / lnr)


@dataclass
class Gas:
    """Isothermal ideal gas and the pressures of the bearing.

    Args:
        viscosity: dynamic viscosity mu (Pa s), > 0.
        ambientPressure: p_a, absolute (Pa), > 0.
        supplyPressure: injector supply pressure, absolute (Pa), >= ambientPressure.
        gasConstant: specific gas constant R_gas (J/(kg K)), > 0 (only for mass flows).
        temperature: film temperature T (K), > 0 (only for mass flows).

    Example:
        >>> g = Gas(viscosity=1.8e-5, ambientPressure=1.01325e5, supplyPressure=9.01325e5)
        >>> round(g.supplyRatio, 3)
        8.895
    """
    viscosity: float = 1.8e-5
    ambientPressure: float = 1.01325e5
    supplyPressure: float = 1.01325e5
    gasConstant: float = 287.05
    temperature: float = 293.15

    def __post_init__(self):
        w = "Gas"
        self.viscosity = CheckPositive("viscosity", self.viscosity, w)
        self.ambientPressure = CheckPositive("ambientPressure", self.ambientPressure, w)
        self.supplyPressure = CheckFinite("supplyPressure", self.supplyPressure, w)
        if self.supplyPressure < self.ambientPressure:
            raise InputError(f"{w}: supplyPressure = {self.supplyPressure!r} Pa: must be >= ambientPressure "
                             f"= {self.ambientPressure!r} Pa (allowed range [{self.ambientPressure:g}, inf), absolute)")
        self.gasConstant = CheckPositive("gasConstant", self.gasConstant, w)
        self.temperature = CheckPositive("temperature", self.temperature, w)

    @property
    def supplyRatio(self):
        """P_s = p_sup / p_a (-)."""
        return self.supplyPressure / self.ambientPressure


@dataclass
class Injector:
    """One injector (orifice with an actuated pin) in the bearing sleeve.

    Args:
        angle: angular position theta (rad), measured from +x toward +y.
        axialPosition: z of the orifice centre (m), 0 <= z - d0/2 and z + d0/2 <= L.
        orificeDiameter: d0, outer diameter of the annular passage = orifice diameter (m), > 0.
        gap: radial pin-to-bore gap g at u = 0 (m), 0 < g < d0/2; d_int = d0 - 2 g.
        feedLength: length of the annular feed passage l (m), > 0; dp/dx = (p_sup - p)/l.
        dischargeCoefficient: C_d (-), in (0, 2].

    Example:
        >>> inj = Injector(angle=0.0, axialPosition=0.02, orificeDiameter=2e-3, gap=45e-6)
        >>> round(inj.innerDiameter * 1e3, 3)
        1.91
    """
    angle: float
    axialPosition: float
    orificeDiameter: float = 2e-3
    gap: float = 45e-6
    feedLength: float = 5e-3
    dischargeCoefficient: float = 0.8

    def __post_init__(self):
        w = "Injector"
        self.angle = CheckFinite("angle", self.angle, w)
        self.axialPosition = CheckFinite("axialPosition", self.axialPosition, w)
        self.orificeDiameter = CheckPositive("orificeDiameter", self.orificeDiameter, w)
        self.gap = CheckRange("gap", self.gap, 0.0, self.orificeDiameter / 2.0, lowOpen=True, highOpen=True,
                              where=w)
        self.feedLength = CheckPositive("feedLength", self.feedLength, w)
        self.dischargeCoefficient = CheckRange("dischargeCoefficient", self.dischargeCoefficient, 0.0, 2.0,
                                               lowOpen=True, where=w)

    @property
    def innerDiameter(self):
        """d_int = d0 - 2 g (m)."""
        return self.orificeDiameter - 2.0 * self.gap

    def FlowFactor(self, gap=None):
        """Q_hat(g) of :func:`AnnularFlowFactor` (m^4) for the given (possibly complex) gap."""
        g = self.gap if gap is None else gap
        return AnnularFlowFactor(self.orificeDiameter, self.orificeDiameter - 2.0 * g)


@dataclass
class GasBearing:
    """Plain or hybrid gas journal bearing.

    Args:
        radius: journal radius R (m), > 0.
        length: bearing length L (m), > 0.
        clearance: radial clearance C (m), > 0 and < radius.
        gas: :class:`Gas`.
        injectors: list of :class:`Injector` (empty for a plain self-acting bearing).
        inputMap: (nInjectors, nInputs) weights: the gap of injector k is
            ``gap_k + gapPerInput * sum_m inputMap[k, m] * u_m``. Default: no inputs.
        gapPerInput: actuator sensitivity (m of radial pin gap per unit input, e.g. m/V).
        inputNames: names of the inputs (e.g. ['ux', 'uy']).
        name: label.

    Example:
        >>> b = GasBearing(radius=0.02, length=0.04, clearance=25e-6, gas=Gas())
        >>> round(b.BearingNumber(1000.0), 4)
        0.6822
    """
    radius: float
    length: float
    clearance: float
    gas: Gas = field(default_factory=Gas)
    injectors: list = field(default_factory=list)
    inputMap: object = None
    gapPerInput: float = 0.0
    inputNames: list = field(default_factory=list)
    name: str = "gas bearing"

    def __post_init__(self):
        w = "GasBearing"
        self.radius = CheckPositive("radius", self.radius, w)
        self.length = CheckPositive("length", self.length, w)
        self.clearance = CheckPositive("clearance", self.clearance, w)
        if self.clearance >= self.radius:
            raise InputError(f"{w}: clearance = {self.clearance!r} m: must be < radius = {self.radius!r} m")
        if not isinstance(self.gas, Gas):
            raise InputError(f"{w}: gas = {self.gas!r}: must be a Gas")
        self.injectors = list(self.injectors)
        for k, inj in enumerate(self.injectors):
            if not isinstance(inj, Injector):
                raise InputError(f"{w}: injectors[{k}] = {inj!r}: must be an Injector")
            half = inj.orificeDiameter / 2.0
            if inj.axialPosition - half < 0.0 or inj.axialPosition + half > self.length:
                raise InputError(f"{w}: injectors[{k}].axialPosition = {inj.axialPosition!r} m: the orifice "
                                 f"(diameter {inj.orificeDiameter:g} m) must lie inside the bearing, allowed range "
                                 f"[{half:g}, {self.length - half:g}] m")
            if inj.orificeDiameter > 2.0 * math.pi * self.radius / 4.0:
                raise InputError(f"{w}: injectors[{k}].orificeDiameter = {inj.orificeDiameter!r} m: larger than a "
                                 f"quarter of the circumference")
        if self.injectors and self.gas.supplyPressure <= self.gas.ambientPressure:
            raise InputError(f"{w}: gas.supplyPressure = {self.gas.supplyPressure!r} Pa: an injection-fed bearing "
                             f"needs supplyPressure > ambientPressure = {self.gas.ambientPressure!r} Pa")
        nInj = len(self.injectors)
        if self.inputMap is None:
            self.inputMap = np.zeros((nInj, 0))
        m = np.array(self.inputMap, dtype=float)
        if m.ndim == 1:
            m = m.reshape(nInj, -1) if nInj else np.zeros((0, 0))
        if m.ndim != 2 or m.shape[0] != nInj or not np.all(np.isfinite(m)):
            raise InputError(f"{w}: inputMap of shape {m.shape}: must be finite with shape (nInjectors={nInj}, nInputs)")
        self.inputMap = m
        self.gapPerInput = CheckFinite("gapPerInput", self.gapPerInput, w)
        self.inputNames = list(self.inputNames) or [f"u{i}" for i in range(m.shape[1])]
        if len(self.inputNames) != m.shape[1]:
            raise InputError(f"{w}: inputNames has {len(self.inputNames)} names for {m.shape[1]} inputs")

    # --- dimensionless groups -----------------------------------------------------------------------
    @property
    def nInputs(self):
        """Number of actuator inputs."""
        return self.inputMap.shape[1]

    @property
    def forceScale(self):
        """p_a L D (N): load normalisation W_bar = W/(p_a L D)."""
        return self.gas.ambientPressure * self.length * 2.0 * self.radius

    def BearingNumber(self, speed):
        """Lambda = 6 mu Omega R^2 / (p_a C^2) for the spin speed Omega (rad/s)."""
        g = self.gas
        return 6.0 * g.viscosity * float(speed) * self.radius ** 2 / (g.ambientPressure * self.clearance ** 2)

    def SpeedForBearingNumber(self, bearingNumber):
        """Spin speed Omega (rad/s) giving the bearing number Lambda."""
        return float(bearingNumber) / self.BearingNumber(1.0)

    def SqueezeNumber(self, frequency):
        """sigma = 12 mu omega R^2 / (p_a C^2) for the excitation frequency omega (rad/s)."""
        return 2.0 * self.BearingNumber(frequency)

    def MassFlowScale(self):
        """M0 = p_a^2 C^3 / (12 mu R_gas T) (kg/s): dimensional mass flow per unit dimensionless flux."""
        g = self.gas
        return g.ambientPressure ** 2 * self.clearance ** 3 / (12.0 * g.viscosity * g.gasConstant * g.temperature)

    def InjectorGaps(self, inputs=None):
        """Gaps (m) of all injectors for actuator inputs u (length nInputs; None = zeros)."""
        g = np.array([inj.gap for inj in self.injectors], dtype=float)
        if inputs is None or self.nInputs == 0:
            return g
        u = np.asarray(inputs, dtype=float).reshape(-1)
        if u.size != self.nInputs:
            raise InputError(f"inputs = {inputs!r}: must have length nInputs = {self.nInputs}")
        g = g + self.gapPerInput * (self.inputMap @ u)
        for k, inj in enumerate(self.injectors):
            if not 0.0 < g[k] < inj.orificeDiameter / 2.0:
                raise InputError(f"inputs = {inputs!r}: injector {k} gap becomes {g[k]:g} m, allowed range "
                                 f"(0, {inj.orificeDiameter / 2:g}) m")
        return g

    def SourceStrengths(self, gaps):
        """Dimensionless total source strength Gamma_k = 3 C_d Q_hat(g_k) / (C^3 l) of each injector."""
        out = []
        for inj, g in zip(self.injectors, gaps):
            out.append(3.0 * inj.dischargeCoefficient * inj.FlowFactor(g) / (self.clearance ** 3 * inj.feedLength))
        return np.array(out)

    def SourceStrengthDerivatives(self, gaps):
        """d Gamma_k / d gap_k (1/m), by complex step (exact to round-off)."""
        h = 1e-30
        out = []
        for inj, g in zip(self.injectors, gaps):
            q = inj.FlowFactor(complex(g, h * g))
            out.append(3.0 * inj.dischargeCoefficient * q.imag / (h * g) / (self.clearance ** 3 * inj.feedLength))
        return np.array(out)

    def Describe(self):
        """Plain dict of all parameters (JSON-able), used for cache keys and reports."""
        g = self.gas
        return {
            "radius": self.radius, "length": self.length, "clearance": self.clearance,
            "gas": {"viscosity": g.viscosity, "ambientPressure": g.ambientPressure,
                    "supplyPressure": g.supplyPressure, "gasConstant": g.gasConstant, "temperature": g.temperature},
            "injectors": [{"angle": i.angle, "axialPosition": i.axialPosition, "orificeDiameter": i.orificeDiameter,
                           "gap": i.gap, "feedLength": i.feedLength, "dischargeCoefficient": i.dischargeCoefficient}
                          for i in self.injectors],
            "inputMap": self.inputMap.tolist(), "gapPerInput": self.gapPerInput, "inputNames": list(self.inputNames),
        }
