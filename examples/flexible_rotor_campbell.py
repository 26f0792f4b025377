"""Campbell diagram of a flexible FE rotor, from the matrix path and from Exudyn itself.

Loads the 17-element benchmark rotor (models/fe17_benchmark.toml), computes its Campbell diagram
and critical speeds, builds the same rotor as an Exudyn GenericODE2 and checks that Exudyn's own
eigenvalues at 6000 rpm equal the matrix path.
"""

import math
from pathlib import Path

import exudyn as exu
import numpy as np

from exurotor.analysis.campbell import Campbell
from exurotor.analysis.criticalspeeds import CriticalSpeeds
from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.builders.eigen import ExudynEigenvalues, SetRotorSpeed
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.model.modelio import LoadRotorModel
from exurotor.plots import PlotCampbell

# figures go into a folder of their own in the working directory, not next to the sources
FIGURES = Path("example_figures")
FIGURES.mkdir(exist_ok=True)

rotor = LoadRotorModel(Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml")

rpm = np.linspace(0.0, 9000.0, 61)
campbell = Campbell(rotor, rpm * math.pi / 30, nModes=8)
for c in CriticalSpeeds(campbell, refine=True, system=rotor):
    print(f"critical speed {c.rpm:7.0f} rpm  ({c.frequencyHz:6.2f} Hz, {c.whirl})")
PlotCampbell(campbell, path=FIGURES / "fe17_campbell.png")

# the same rotor in Exudyn: one GenericODE2 (FE coordinates + spin angle)
SC = exu.SystemContainer()
mbs = SC.AddSystem()
items = CreateFlexibleRotor(mbs, rotor, speed=0.0)
mbs.Assemble()
speed = 6000.0 * math.pi / 30
SetRotorSpeed(mbs, items, speed)
lamExudyn = ExudynEigenvalues(mbs)[:8]
lamMatrix = ModalAnalysis(rotor, speed).eigenvalues[:8]
err = np.max(np.abs(lamExudyn - lamMatrix) / np.abs(lamMatrix))
print(f"Exudyn vs matrix path at 6000 rpm: max relative eigenvalue difference {err:.2e}")
assert err < 1e-8
