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

from numerics.lobe import lobe_edges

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


def grain_series(traj, j: int, sign: float = 1.0) -> tuple[np.ndarray, ...]:
    """(t, u, v, a) of recorded grain j, signed along v_i: the run's times, or in a depth
    study the grain's own (numerics/front_window.py), up to its last recorded sample."""
    u, v, a = (sign * x[:, j] for x in (traj.u, traj.v, traj.a))
    if traj.t.ndim == 1:
        return traj.t, u, v, a
    n = int(np.count_nonzero(np.isfinite(u)))  # recorded rows first, NaN after
    return traj.t[:n, j], u[:n], v[:n], a[:n]


def leading_peaks(traj) -> list[dict]:
    """{grain, u_max, t_u_max, v_max, t_v_max} per recorded grain (signs: along v_i)."""
    sign = 1.0 if traj.scene.v_i >= 0 else -1.0
    rows = []
    for j, grain in enumerate(traj.grains):
        t, u, v, a = grain_series(traj, j, sign)
        pu, pv = first_peak(t, u, v), first_peak(t, v, a)
        rows.append(dict(grain=int(grain), u_max=sign * pu.value, t_u_max=pu.t,
                         v_max=sign * pv.value, t_v_max=pv.t))
    return rows


# ---------------------------------------------------------------------------------------
# The four observables of the paper's Fig. 2 and text, with their readings.
#
# A_max(h), v_max(h): "the leading amplitudes of displacement and velocity signal".
#   first   - the first maximum after arrival (above),
#   largest - the largest value before the wall's reflection can arrive.
# T_max(h): "the elapsed time to reach to maximum amplitude ... which describes the
#   period".  A duration of the oscillation, so measured from the signal's arrival:
#   rise_1pct / rise_10pct - from u first exceeding 1% / 10% of A_max to the peak,
#   v_to_u   - from the velocity peak to the displacement peak (a quarter period).
#   (The time since the impulse is a travel time, ~h^((1+1/p)/2), not a period: the
#   text's "describes the period" excludes that reading.)
# N_lead(h): "the number of particles participating at the leading part of velocity
#   signal ... which describes the wavelength", from snapshots of v along the chain:
#   lobe - grains of the leading positive velocity lobe above 1% of the snapshot's peak,
#   fwhm - grains of that lobe at or above half its peak;
#   its depth is the grain where the lobe peaks.
# ---------------------------------------------------------------------------------------

READINGS = {
    "A_max": ("first", "largest"),
    "v_max": ("first", "largest"),
    "T_max": ("rise_1pct", "rise_10pct", "v_to_u"),
    "N_lead": ("lobe", "fwhm"),
}


@dataclass
class Observables:
    """Per observable and reading: depths h (grain numbers) and values, finite only."""

    depth: dict[tuple[str, str], np.ndarray]
    value: dict[tuple[str, str], np.ndarray]

    def series(self, name: str, reading: str) -> tuple[np.ndarray, np.ndarray]:
        return self.depth[(name, reading)], self.value[(name, reading)]

    def to_dict(self) -> dict:
        """{observable: {reading: {"h": [...], "value": [...]}}}, JSON-able."""
        out: dict = {}
        for (name, reading), h in self.depth.items():
            out.setdefault(name, {})[reading] = {
                "h": h.tolist(), "value": self.value[(name, reading)].tolist()}
        return out


def crossing_time(t: np.ndarray, x: np.ndarray, level: float, stop: int) -> float:
    """First time x reaches ``level`` before index ``stop``, linearly interpolated."""
    above = np.flatnonzero(x[: stop + 1] >= level)
    if len(above) == 0:
        return math.nan
    k = int(above[0])
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - x[k - 1]) / (x[k] - x[k - 1]) * (t[k] - t[k - 1]))


def leading_lobe(v: np.ndarray, fraction: float = ARRIVAL_FRACTION) -> tuple[int, int, int]:
    """(back, peak, front) grain indices of the leading positive lobe of a v snapshot
    (NaN, grains a depth study did not integrate, counts as no signal)."""
    if not np.any(np.isfinite(v)):
        return (-1, -1, -1)
    top = float(np.nanmax(v))
    if not top > 0.0:
        return (-1, -1, -1)
    return lobe_edges(np.nan_to_num(v, nan=0.0), fraction)


def _time_readings(traj, sign: float, reflection: np.ndarray) -> dict:
    out = {(name, r): [] for name in ("A_max", "v_max", "T_max") for r in READINGS[name]}
    for j in range(len(traj.grains)):
        t, u, v, a = grain_series(traj, j, sign)
        before = t <= reflection[j]
        pu, pv = first_peak(t, u, v), first_peak(t, v, a)
        out[("A_max", "first")].append(pu.value)
        out[("v_max", "first")].append(pv.value)
        out[("A_max", "largest")].append(float(np.max(u[before])) if before.any() else math.nan)
        out[("v_max", "largest")].append(float(np.max(v[before])) if before.any() else math.nan)
        stop = int(np.searchsorted(t, pu.t)) if math.isfinite(pu.t) else 0
        for name, frac in (("rise_1pct", 0.01), ("rise_10pct", 0.1)):
            out[("T_max", name)].append(pu.t - crossing_time(t, u, frac * pu.value, stop))
        out[("T_max", "v_to_u")].append(pu.t - pv.t)
    return out


def _lobe_readings(traj, sign: float) -> dict:
    depth = {("N_lead", r): [] for r in READINGS["N_lead"]}
    value = {("N_lead", r): [] for r in READINGS["N_lead"]}
    for snap in traj.snapshot_v:
        v = sign * snap
        back, peak, front = leading_lobe(v)
        if peak <= 0 or back <= 0:  # no lobe, or it still touches the top grain
            continue
        half = np.count_nonzero(v[back:front + 1] >= 0.5 * v[peak])
        for reading, count in (("lobe", front - back + 1), ("fwhm", half)):
            depth[("N_lead", reading)].append(peak + 1)
            value[("N_lead", reading)].append(float(count))
    return depth, value


def measure(traj, reflection: np.ndarray) -> Observables:
    """All observables and readings of one Trajectory.

    ``reflection[j]``: the earliest time the wall's echo can reach recorded grain j.
    """
    sign = 1.0 if traj.scene.v_i >= 0 else -1.0
    grains = np.asarray(traj.grains, dtype=float)
    depth, value = {}, {}
    for key, vals in _time_readings(traj, sign, reflection).items():
        vals = np.asarray(vals, dtype=float)
        ok = np.isfinite(vals) & (vals > 0)
        depth[key], value[key] = grains[ok], vals[ok]
    lobe_depth, lobe_value = _lobe_readings(traj, sign)
    for key in lobe_depth:
        d, v = np.asarray(lobe_depth[key], dtype=float), np.asarray(lobe_value[key])
        depth[key], value[key] = d, v
    return Observables(depth=depth, value=value)
