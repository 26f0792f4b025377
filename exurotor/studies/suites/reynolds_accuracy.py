"""Accuracy of the Reynolds solver's defaults for the plain self-acting gas journal bearing.

The default scheme ('auto': central Couette flux, checked for oscillation) on the default grid of a
self-acting bearing (72 x 24, axial end clustering 0.7) against

* grid-converged solutions: Richardson extrapolation (order 2) of the central scheme on 192 x 64 and
  384 x 128 (clustering 0.6), a different grid family from the default; the two fine grids differ by
  at most 0.05 % in load, so the extrapolated values carry about 0.02 %
  (:data:`GRID_CONVERGED`; regenerate with :func:`GridConvergedReference`);
* the classical first-order small-eccentricity solution (Ausman 1957; the concentric form of
  Al-Bender 2021) at eps = 0.01.

Requirement: load within 0.5 % and attitude angle within 0.25 deg for L/D in [0.5, 2], eps <= 0.8,
Lambda <= 100. The published tables of Raimondi (1961) could not be obtained; they are not used.
"""

from ..base import ValidationCase

__all__ = ["TITLE", "ValidationCases", "GRID_CONVERGED", "GridConvergedReference", "LOAD_TOLERANCE",
           "ATTITUDE_TOLERANCE_DEG"]

TITLE = "Reynolds solver defaults: plain gas journal bearing vs grid-converged and small-eccentricity solutions"

LOAD_TOLERANCE = 5e-3          # relative, on W/(p_a L D)
ATTITUDE_TOLERANCE_DEG = 0.25  # absolute

#: (L/D, eps, Lambda): (W/(p_a L D), attitude angle deg), Richardson values of 192 x 64 / 384 x 128
GRID_CONVERGED = {
    (0.5, 0.2, 1): (0.02486529, 83.760494),
    (0.5, 0.2, 10): (0.18035656, 45.254585),
    (0.5, 0.2, 30): (0.25915508, 20.553591),
    (0.5, 0.2, 100): (0.28985131, 9.183811),
    (0.5, 0.5, 1): (0.08240758, 74.479552),
    (0.5, 0.5, 10): (0.55971121, 31.458760),
    (0.5, 0.5, 30): (0.86642185, 14.453301),
    (0.5, 0.5, 100): (0.99345261, 6.304611),
    (0.5, 0.8, 1): (0.32979360, 34.978303),
    (0.5, 0.8, 10): (1.80778972, 13.002382),
    (0.5, 0.8, 30): (2.77949954, 6.495327),
    (0.5, 0.8, 100): (3.23349451, 2.782651),
    (1.0, 0.2, 1): (0.07401530, 72.210601),
    (1.0, 0.2, 10): (0.26284000, 20.420663),
    (1.0, 0.2, 30): (0.29246825, 9.609946),
    (1.0, 0.2, 100): (0.31078050, 4.589253),
    (1.0, 0.5, 1): (0.22122028, 59.371428),
    (1.0, 0.5, 10): (0.87325943, 15.501725),
    (1.0, 0.5, 30): (0.99972508, 7.025814),
    (1.0, 0.5, 100): (1.06510038, 3.254787),
    (1.0, 0.8, 1): (0.67744609, 29.905909),
    (1.0, 0.8, 10): (2.73317085, 8.310389),
    (1.0, 0.8, 30): (3.23388953, 3.609159),
    (1.0, 0.8, 100): (3.44717694, 1.562421),
    (2.0, 0.2, 1): (0.14076400, 57.523176),
    (2.0, 0.2, 10): (0.29449489, 12.073460),
    (2.0, 0.2, 30): (0.31217825, 5.520834),
    (2.0, 0.2, 100): (0.32192661, 2.513037),
    (2.0, 0.5, 1): (0.39357401, 48.505624),
    (2.0, 0.5, 10): (0.99674934, 9.917440),
    (2.0, 0.5, 30): (1.06793196, 4.321307),
    (2.0, 0.5, 100): (1.10207704, 1.873150),
    (2.0, 0.8, 1): (1.00007541, 28.833148),
    (2.0, 0.8, 10): (3.15069244, 6.300820),
    (2.0, 0.8, 30): (3.44268705, 2.547146),
    (2.0, 0.8, 100): (3.55544853, 1.005184),
}


def GridConvergedReference(lengthToDiameter, eccentricity, bearingNumber, grids=((192, 64), (384, 128)),
                           clustering=0.6):
    """(W_bar, attitude deg) extrapolated from two nested central-scheme grids (refinement 2, order 2)."""
    from ...reynolds.grid import Grid
    from ...reynolds.static import SolveStatic
    from ...reynolds.validation import PlainBearing
    b = PlainBearing(lengthToDiameter)
    out = []
    for g in grids:
        s = SolveStatic(b, (0.0, -eccentricity * b.clearance), bearingNumber=bearingNumber,
                        grid=Grid(*g, clustering=clustering), scheme="central")
        out.append((s.loadCapacityBar, s.attitudeAngle))
    (w1, a1), (w2, a2) = out
    return w2 + (w2 - w1) / 3.0, a2 + (a2 - a1) / 3.0


def _Default(ld, eps, lam):
    from ...reynolds.static import SolveStatic
    from ...reynolds.validation import PlainBearing
    b = PlainBearing(ld)
    s = SolveStatic(b, (0.0, -eps * b.clearance), bearingNumber=lam)
    return s.loadCapacityBar, s.attitudeAngle


def ValidationCases(quick=False):
    """Rows: default grid and scheme vs the grid-converged table and the small-eccentricity closed form."""
    from ...reynolds.closedform import SmallEccentricityLoad
    V = ValidationCase
    out = []
    cases = sorted(GRID_CONVERGED) if not quick else [k for k in sorted(GRID_CONVERGED) if k[0] == 1.0]
    for (ld, eps, lam) in cases:
        wRef, aRef = GRID_CONVERGED[(ld, eps, lam)]
        w, a = _Default(ld, eps, lam)
        tag = f"L/D = {ld:g}, eps = {eps:g}, Lambda = {lam:g}"
        out.append(V(f"plain bearing load W/(p_a L D), {tag}", w, wRef, LOAD_TOLERANCE, "grid-converged", "-",
                     "default grid 72 x 24 (clustering 0.7), scheme 'auto'; reference: Richardson of 192 x 64 and "
                     "384 x 128"))
        out.append(V(f"plain bearing attitude angle, {tag} (deviation)", a - aRef, 0.0, ATTITUDE_TOLERANCE_DEG,
                     "grid-converged", "deg", f"reference {aRef:.4f} deg; tolerance absolute"))
    for ld in ((0.5, 1.0, 2.0) if not quick else (1.0,)):
        for lam in (1.0, 10.0, 30.0, 100.0):
            wRef, aRef = SmallEccentricityLoad(lam, ld)
            w, a = _Default(ld, 0.01, lam)
            tag = f"L/D = {ld:g}, Lambda = {lam:g}"
            out.append(V(f"small-eccentricity load W/(eps p_a L D), eps = 0.01, {tag}", w / 0.01, wRef, LOAD_TOLERANCE,
                         "closed form", "-", "first-order perturbation (Ausman 1957); O(eps^2) = 1e-4"))
            out.append(V(f"small-eccentricity attitude, eps = 0.01, {tag} (deviation)", a - aRef, 0.0,
                         ATTITUDE_TOLERANCE_DEG, "closed form", "deg", f"closed form {aRef:.4f} deg"))
    return out
