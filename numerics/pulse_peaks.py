"""The leading-pulse observables of the paper (text before Fig. 2 of [HJK]) read from the deep
propagator's pulse (numerics/propagator.py), where u, v, a and da/dt are known at any time.

The readings are those of verification/observables.py, without its sampling:

* A_max: the first maximum of u after u first exceeds ARRIVAL_FRACTION of its largest value
  in the window; v_max: the same for v.  Here each maximum is the root of the derivative
  (v for u, a for v), bracketed on a grid of the window and solved by Brent's method to
  double precision (the time domain refines between samples with a cubic Hermite step);
* T_max ("rise_1pct"): from u first reaching 1% of A_max to the peak of u (the time
  domain interpolates the crossing linearly between samples: within one sample of this).

The window is s = t - tau_h in [WINDOW_LO, WINDOW_HI] / omega_h, the pulse's own time scale.
The error of each value is the half rule's shift (Pulse.scale_of_error), an overestimate; the
nodes are doubled until it is below the budget, and a pulse that never gets there is a
TransformFailure with its reason, never a number.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy.optimize import brentq

from numerics.propagator import Pulse, TransformFailure

ARRIVAL_FRACTION = 0.01  # as verification/observables.py
RISE_FRACTION = 0.01  # T_max's "rise_1pct" reading
WINDOW_LO, WINDOW_HI = -10.0, 12.0  # x 1/omega_h: the Airy precursor is < 1e-5 of the peak
GRID = 160  # window samples that bracket the roots (the leading lobe spans ~20 of them)
BUDGET = 1e-8  # relative error of A_max, v_max: local exponents to ~4e-8 (Delta ln h = 0.46)
T_BUDGET = 1e2  # T_max to 1e-6 of itself: a time, read in the time domain to a sample


@dataclass(frozen=True)
class LeadingPeaks:
    """One depth's leading peaks; times s are from the front tau_h (numerics/propagator.py)."""

    h: int
    A_max: float
    s_u_max: float
    v_max: float
    s_v_max: float
    T_max: float
    err_A: float
    err_v: float
    err_T: float
    intervals: int
    omega_h: float

    def to_dict(self) -> dict:
        return asdict(self)


def _first_max(pulse: Pulse, s: np.ndarray, k: int, x: np.ndarray, dx: np.ndarray) -> float:
    """s of the first maximum of x = d^k u/dt^k (dx its derivative, on the grid s) after it
    exceeds ARRIVAL_FRACTION of its largest."""
    top = float(np.max(x))
    if not top > 0:
        raise TransformFailure(f"h = {pulse.h}: no positive signal in the window")
    start = int(np.argmax(x > ARRIVAL_FRACTION * top))
    falling = np.flatnonzero((dx[start:-1] > 0) & (dx[start + 1:] <= 0))
    if len(falling) == 0:
        raise TransformFailure(f"h = {pulse.h}: no maximum of d^{k}u/dt^{k} in the window")
    i = start + int(falling[0])

    def deriv(t: float) -> float:
        return float(pulse.series(t, k + 1)[0])

    return brentq(deriv, s[i], s[i + 1], xtol=1e-14 * abs(s[i + 1] - s[i]), rtol=1e-15)


def _rise(pulse: Pulse, s: np.ndarray, u_grid: np.ndarray, s_peak: float, level: float) -> float:
    """The first s at which u reaches ``level`` (before the peak)."""
    keep = s <= s_peak
    grid, u = s[keep], u_grid[keep]
    above = np.flatnonzero(u >= level)
    i = int(above[0]) if len(above) else len(grid) - 1
    if i == 0:
        raise TransformFailure(f"h = {pulse.h}: u is above {level:g} at the window's start")

    def f(t: float) -> float:
        return float(pulse.series(t, 0)[0]) - level

    return brentq(f, grid[i - 1], min(grid[i], s_peak), xtol=1e-14 * abs(grid[i] - grid[i - 1]),
                  rtol=1e-15)


def _read(pulse: Pulse) -> LeadingPeaks:
    s = np.linspace(WINDOW_LO, WINDOW_HI, GRID) / pulse.omega_h
    u, v, a = pulse.grid_series(s, 3)
    su, sv = _first_max(pulse, s, 0, u, v), _first_max(pulse, s, 1, v, a)
    A, V = float(pulse.series(su, 0)[0]), float(pulse.series(sv, 1)[0])
    s_rise = _rise(pulse, s, u, su, RISE_FRACTION * A)
    err_A = float(pulse.scale_of_error(su, 0)[0])
    err_v = float(pulse.scale_of_error(sv, 1)[0])
    # crossing time error: value error over the slope there
    slope = abs(float(pulse.series(s_rise, 1)[0]))
    curvature = abs(float(pulse.series(su, 2)[0]))  # v' at the peak of u: time from v's error
    err_T = (float(pulse.scale_of_error(s_rise, 0)[0]) / slope
             + float(pulse.scale_of_error(su, 1)[0]) / curvature)
    return LeadingPeaks(pulse.h, A, su, V, sv, su - s_rise, err_A, err_v, err_T,
                        pulse.intervals, pulse.omega_h)


def leading_peaks(pulse: Pulse, budget: float = BUDGET) -> LeadingPeaks:
    """The leading peaks at the pulse's depth, nodes doubled until within ``budget``."""
    while True:
        peaks = _read(pulse)
        ok = (peaks.err_A <= budget * abs(peaks.A_max) and peaks.err_v <= budget * abs(peaks.v_max)
              and peaks.err_T <= T_BUDGET * budget * peaks.T_max)
        if ok:
            return peaks
        if not pulse.finer():
            raise TransformFailure(
                f"h = {pulse.h}: transform error A {peaks.err_A / abs(peaks.A_max):.2g}, v "
                f"{peaks.err_v / abs(peaks.v_max):.2g} (relative) beyond the budget {budget:g} "
                f"at {pulse.intervals} Clenshaw-Curtis intervals")
