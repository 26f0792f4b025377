"""K(w), D(w) of the paper's hybrid gas bearing (8 bar, 0 rpm) from the Reynolds solver, and its rational fit.

Headless, about 2 s.
"""

from pathlib import Path

import numpy as np

from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.rationalfit import RationalFit
from exurotor.reynolds.static import EquilibriumPosition
from exurotor.reynolds.perturbation import DynamicCoefficients

b = LoadGasBearing(Path(__file__).resolve().parents[1] / "models" / "gas_bearing.toml")
eq = EquilibriumPosition(b, load=(0.0, -20.0), speed=0.0)           # 20 N along -y
w = 2 * np.pi * np.linspace(0.0, 1000.0, 21)
r = DynamicCoefficients(eq.solution, w)
for k in (0, 10, 20):
    print(f"{w[k] / 2 / np.pi:6.0f} Hz: Kyy = {r.stiffness[k, 1, 1]:.4e} N/m, Dyy = {r.damping[k, 1, 1]:.1f} N s/m")
fit = RationalFit.Fit(w, r.impedance, nPoles=3)
print(f"3-pole fit: poles {np.round(fit.poles)} rad/s, max rel. error {fit.fitError:.1e}")
# gas compressibility: stiffness rises and damping falls with frequency
assert r.stiffness[-1, 1, 1] > r.stiffness[0, 1, 1] and r.damping[-1, 1, 1] < r.damping[0, 1, 1]
assert fit.fitError < 1e-4
