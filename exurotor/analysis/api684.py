"""API 684 / API 617 evaluation of an unbalance response: critical speeds, amplification factors,
separation margins.

For each peak of the response amplitude over speed (at one station; by default the major
semi-axis of the 1X orbit, the largest amplitude any probe direction sees):

* critical speed Nc: the peak, refined by a parabola through the three grid points around it in
  log amplitude;
* amplification factor by the half-power method, ``AF = Nc / (N2 - N1)``, with N1, N2 the speeds
  on either side where the amplitude is peak/sqrt(2) (linear interpolation between grid points);
  if the response does not fall that low on a side before rising again, AF is not determined;
* separation margin to the operating range [minimum operating speed, maximum continuous speed],
  in % of the nearer limit: (Nmin - Nc)/Nmin below, (Nc - Nmc)/Nmc above, negative inside;
* the margin API 617 requires (as commonly cited from API 617 7th ed. / API 684): none if
  AF < 2.5; otherwise ``min(16, 17 (1 - 1/(AF - 1.5)))`` % below the minimum operating speed and
  ``min(26, 10 + 17 (1 - 1/(AF - 1.5)))`` % above the maximum continuous speed; a critical speed
  inside the operating range with AF >= 2.5 fails.

Example:
    >>> r = np.linspace(0.5, 1.5, 2001); zeta = 0.05
    >>> amp = r**2 / np.sqrt((1 - r**2)**2 + (2 * zeta * r)**2)
    >>> p = CriticalSpeedPeaks(r * 100.0, amp)[0]
    >>> round(p["criticalSpeed"], 2), round(p["amplificationFactor"], 2)
    (100.25, 9.9)
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError

__all__ = ["Api684Result", "CriticalSpeedPeaks", "RequiredSeparationMargin", "Api684Evaluation"]

_HALF_POWER = 1.0 / math.sqrt(2.0)


def RequiredSeparationMargin(amplificationFactor, below):
    """Separation margin (%) API 617 requires for a critical speed with this AF.

    Args:
        amplificationFactor: AF (-); below 2.5 no margin is required (0 is returned).
        below: True for a critical speed below the minimum operating speed, False for one above
            the maximum continuous speed.

    Example:
        >>> RequiredSeparationMargin(2.0, True), round(RequiredSeparationMargin(5.0, True), 3)
        (0.0, 12.143)
        >>> round(RequiredSeparationMargin(5.0, False), 3), RequiredSeparationMargin(100.0, False)
        (22.143, 26.0)
    """
    af = float(amplificationFactor)
    if not math.isfinite(af) or af < 2.5:
        return 0.0
    term = 17.0 * (1.0 - 1.0 / (af - 1.5))
    return min(16.0, term) if below else min(26.0, 10.0 + term)


def _Crossing(speeds, amp, i, level, step):
    """Speed where amp falls to ``level`` walking from index i by step (+1/-1); None if it rises first."""
    j = i
    while 0 <= j + step < len(amp):
        a0, a1 = amp[j], amp[j + step]
        if a1 <= level:
            t = (a0 - level) / (a0 - a1) if a0 != a1 else 0.0
            return float(speeds[j] + t * (speeds[j + step] - speeds[j]))
        if a1 > a0:          # a valley above the half-power level: the next peak takes over
            return None
        j += step
    return None


def CriticalSpeedPeaks(speeds, amplitude):
    """Peaks of an amplitude curve with half-power amplification factors.

    Args:
        speeds: (n,) increasing speeds (any unit; the results are in the same unit).
        amplitude: (n,) amplitudes >= 0 (any unit).

    Returns:
        list of dicts (ascending speed): ``criticalSpeed``, ``peakAmplitude``, ``halfPowerSpeeds``
        (N1, N2, either None if not reached), ``amplificationFactor`` (None if not determined).
    """
    s = np.asarray(speeds, dtype=float).ravel()
    a = np.asarray(amplitude, dtype=float).ravel()
    if s.shape != a.shape or s.size < 3:
        raise InputError(f"CriticalSpeedPeaks: speeds ({s.size}) and amplitude ({a.size}) must have "
                         f"the same length >= 3")
    if np.any(np.diff(s) <= 0.0) or not np.all(np.isfinite(a)):
        raise InputError("CriticalSpeedPeaks: speeds must increase strictly and amplitudes be finite")
    out = []
    for i in range(1, len(a) - 1):
        if not (a[i] > a[i - 1] and a[i] >= a[i + 1]) or a[i] <= 0.0:
            continue
        # parabola through the three points in log amplitude (peak speed and height)
        y0, y1, y2 = np.log(np.maximum(a[i - 1:i + 2], 1e-300))
        x0, x1, x2 = s[i - 1:i + 2]
        den = (x0 - x1) * (x0 - x2) * (x1 - x2)
        A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
        B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den
        if A < 0.0:
            xc = -B / (2.0 * A)
            xc = min(max(xc, x0), x2)
            yc = y1 + A * (xc - x1) ** 2 + (2.0 * A * x1 + B) * (xc - x1)
        else:
            xc, yc = x1, y1
        peak = float(math.exp(yc))
        level = peak * _HALF_POWER
        n1 = _Crossing(s, a, i, level, -1)
        n2 = _Crossing(s, a, i, level, +1)
        af = float(xc / (n2 - n1)) if n1 is not None and n2 is not None and n2 > n1 else None
        out.append({"criticalSpeed": float(xc), "peakAmplitude": peak, "halfPowerSpeeds": (n1, n2),
                    "amplificationFactor": af})
    return out


@dataclass
class Api684Result:
    """API 684 table of one station's unbalance response.

    Attributes:
        node: station evaluated.
        amplitudeKind: "major" (orbit major semi-axis), "x" or "y".
        minimumOperatingSpeed, maximumContinuousSpeed: the operating range (rad/s).
        peaks: one dict per peak: ``criticalSpeed`` (rad/s), ``peakAmplitude`` (m, 0-pk),
            ``halfPowerSpeeds``, ``amplificationFactor``, ``separationMargin`` (%),
            ``requiredMargin`` (%), ``position`` ("below" / "inside" / "above"), ``verdict``
            ("pass" / "fail" / "undetermined").
        warnings: remarks (e.g. an unstable rotor, a peak at the grid end).
    """
    node: int
    amplitudeKind: str
    minimumOperatingSpeed: float
    maximumContinuousSpeed: float
    peaks: list
    warnings: list = field(default_factory=list)

    @property
    def passed(self):
        """True if no peak fails (undetermined ones do not fail)."""
        return all(p["verdict"] != "fail" for p in self.peaks)

    def ToDict(self):
        """Plain-data form for JSON (speeds in rpm)."""
        rpm = 30.0 / math.pi
        rows = []
        for p in self.peaks:
            n1, n2 = p["halfPowerSpeeds"]
            rows.append({"criticalSpeed_rpm": p["criticalSpeed"] * rpm,
                         "peakAmplitude_m": p["peakAmplitude"],
                         "halfPowerSpeeds_rpm": [None if n1 is None else n1 * rpm,
                                                 None if n2 is None else n2 * rpm],
                         "amplificationFactor": p["amplificationFactor"],
                         "separationMargin_percent": p["separationMargin"],
                         "requiredMargin_percent": p["requiredMargin"],
                         "position": p["position"], "verdict": p["verdict"]})
        return {"node": self.node, "amplitude": self.amplitudeKind,
                "minimumOperatingSpeed_rpm": self.minimumOperatingSpeed * rpm,
                "maximumContinuousSpeed_rpm": self.maximumContinuousSpeed * rpm,
                "peaks": rows, "passed": self.passed, "warnings": list(self.warnings)}


def Api684Evaluation(unbalanceResult, node, minimumOperatingSpeed, maximumContinuousSpeed,
                     amplitude="major"):
    """Critical speeds, amplification factors and separation margins of an unbalance response.

    Args:
        unbalanceResult: :class:`~exurotor.analysis.response.UnbalanceResult`.
        node: station to evaluate (one of its nodes).
        minimumOperatingSpeed, maximumContinuousSpeed: operating range (rad/s), 0 <= min <= max.
        amplitude: "major" (major semi-axis of the 1X orbit), "x" or "y".

    Returns:
        :class:`Api684Result`.
    """
    w = "Api684Evaluation"
    if amplitude not in ("major", "x", "y"):
        raise InputError(f"{w}: amplitude = {amplitude!r}: must be one of ['major', 'x', 'y']")
    nmin, nmc = float(minimumOperatingSpeed), float(maximumContinuousSpeed)
    if not (math.isfinite(nmin) and math.isfinite(nmc)) or nmin < 0.0 or nmc < nmin or nmc <= 0.0:
        raise InputError(f"{w}: operating range [{minimumOperatingSpeed!r}, {maximumContinuousSpeed!r}] "
                         f"rad/s: need 0 <= minimum <= maximum, maximum > 0")
    r = unbalanceResult
    if amplitude == "major":
        amp = r.SemiAxes(node)[0]
    elif amplitude == "x":
        amp = r.AmplitudeX(node)
    else:
        amp = r.AmplitudeY(node)
    res = Api684Result(int(node), amplitude, nmin, nmc, [])
    for p in CriticalSpeedPeaks(r.speeds, amp):
        nc, af = p["criticalSpeed"], p["amplificationFactor"]
        if nc < nmin:
            position, margin = "below", 100.0 * (nmin - nc) / nmin
        elif nc > nmc:
            position, margin = "above", 100.0 * (nc - nmc) / nmc
        else:
            position = "inside"
            margin = -100.0 * min(nc - nmin, nmc - nc) / max(nmc, 1e-300)
        if af is None:
            required, verdict = None, "undetermined"
        else:
            required = RequiredSeparationMargin(af, below=(position != "above"))
            if af < 2.5:
                verdict = "pass"
            elif position == "inside":
                verdict = "fail"
            else:
                verdict = "pass" if margin >= required else "fail"
        p.update(separationMargin=margin, requiredMargin=required, position=position, verdict=verdict)
        res.peaks.append(p)
    if len(amp) and amp[-1] >= amp[-2:].max() and len(res.peaks) == 0:
        res.warnings.append("no peak in the speed range: the response still rises at its end")
    return res
