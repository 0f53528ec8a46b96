"""The paper's observables from a recorded Trajectory: the leading peaks.

"The leading amplitudes of displacement and velocity signal" (text before Fig. 2 of
[HJK]): at each recorded grain, the first maximum of u(t) and of v(t) after the signal
arrives.  Arrival: the first sample above ARRIVAL_FRACTION of the series' largest
value (the precursor ahead of the front rises monotonically, so the first local maximum
past it is the leading peak; a series that starts falling, as the kicked top grain's
velocity does, peaks at its first sample).  Each maximum is refined between samples by the cubic
Hermite interpolant built from the series and its recorded derivative (u with v, v with
a), whose error is O(sample_dt^4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

ARRIVAL_FRACTION = 0.01  # of max |x|: well above roundoff, well below the leading peak


@dataclass(frozen=True)
class Peak:
    t: float
    value: float


def hermite_max(t0: float, h: float, x0: float, x1: float, d0: float, d1: float) -> Peak:
    """Maximum of the cubic Hermite interpolant on [t0, t0 + h] with d0 > 0 >= d1.

    H(s) = x0 h00 + h d0 h10 + x1 h01 + h d1 h11; H'(s)/h is the quadratic
    A s^2 + B s + C below, with C = d0 > 0 and A + B + C = d1 <= 0: one root in (0, 1].
    """
    delta = (x1 - x0) / h
    a = 3.0 * (d0 + d1 - 2.0 * delta)
    b = 2.0 * (3.0 * delta - 2.0 * d0 - d1)
    c = d0
    if abs(a) < 1e-14 * (abs(b) + abs(c)):
        s = -c / b
    else:
        disc = math.sqrt(max(b * b - 4.0 * a * c, 0.0))
        q = -0.5 * (b + math.copysign(disc, b))  # stable roots: q/a and c/q
        roots = [r for r in (q / a, c / q if q != 0.0 else math.inf) if 0.0 <= r <= 1.0]
        s = min(roots) if roots else (0.0 if d0 <= 0.0 else 1.0)
    h00 = (1 + 2 * s) * (1 - s) ** 2
    h10 = s * (1 - s) ** 2
    h01 = s * s * (3 - 2 * s)
    h11 = s * s * (s - 1)
    return Peak(t0 + s * h, x0 * h00 + h * d0 * h10 + x1 * h01 + h * d1 * h11)


def first_peak(t: np.ndarray, x: np.ndarray, dx: np.ndarray,
               fraction: float = ARRIVAL_FRACTION) -> Peak:
    """First maximum of x after it first exceeds ``fraction * max(x)``; NaN if none."""
    top = float(np.max(x)) if len(x) else 0.0
    if not top > 0.0:
        return Peak(math.nan, math.nan)
    start = int(np.argmax(x > fraction * top))
    if dx[start] <= 0.0:  # the series starts at its maximum (the kicked top grain)
        return Peak(float(t[start]), float(x[start]))
    falling = np.flatnonzero((dx[start:-1] > 0.0) & (dx[start + 1:] <= 0.0))
    if len(falling) == 0:
        return Peak(math.nan, math.nan)
    k = start + int(falling[0])
    return hermite_max(t[k], t[k + 1] - t[k], x[k], x[k + 1], dx[k], dx[k + 1])


def leading_peaks(traj) -> list[dict]:
    """{grain, u_max, t_u_max, v_max, t_v_max} per recorded grain (signs: along v_i)."""
    sign = 1.0 if traj.scene.v_i >= 0 else -1.0
    rows = []
    for j, grain in enumerate(traj.grains):
        pu = first_peak(traj.t, sign * traj.u[:, j], sign * traj.v[:, j])
        pv = first_peak(traj.t, sign * traj.v[:, j], sign * traj.a[:, j])
        rows.append(dict(grain=int(grain), u_max=sign * pu.value, t_u_max=pu.t,
                         v_max=sign * pv.value, t_v_max=pv.t))
    return rows
