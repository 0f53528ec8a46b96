"""The phase-velocity law [HJK eq. 11] tested on the simulated chain: the front's speed against
its depth, from the snapshots of the Fig. 1 run.

The front in a snapshot is the deepest grain whose velocity exceeds a fraction of the
snapshot's largest |v| (the arrival rule of verification/measure/observables.py).  Between
consecutive snapshots the front moves at c = dh/dt, taken at the geometric mean depth; the
exponent e of c ~ h^e is a power-law fit over h >= H_MIN_FRACTION N, below the strongly
nonlinear top.  (Fitting h(t) ~ t^(1/(1-e)) instead is biased by the time the pulse spends in
the nonlinear top.)  The systematic error adds in quadrature the shifts of e under a ten times
larger fraction and under half and twice the lower end of the fit.  ``across_p`` joins the
fits at several p (one run each) into one chi^2 against the law.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import chi2 as chi2_dist

from theory.verdict import Z_AGREE, Z_TENSION
from verification.measure.fits import FitError, fit_power_law
from verification.measure.observables import ARRIVAL_FRACTION

FRACTION_VARIANT = 10.0  # x ARRIVAL_FRACTION: the other reading of "the front"
H_MIN_FRACTION = 0.05  # of N: below the nonlinear top (~16 grains at the paper's impulse)
H_MIN_VARIANTS = (0.5, 2.0)  # x the lower end


def front_depths(snapshot_v, fraction: float) -> np.ndarray:
    """Per snapshot, the depth (grain number, 1 at the top) of its deepest grain above
    ``fraction`` of the snapshot's largest |v|."""
    v = np.abs(np.asarray(snapshot_v, dtype=float))
    above = v >= fraction * v.max(axis=1, keepdims=True)
    last = v.shape[1] - 1 - np.argmax(above[:, ::-1], axis=1)
    return last + 1.0


def front_speeds(snapshot_t, snapshot_v, fraction: float) -> tuple[np.ndarray, np.ndarray]:
    """(depth, speed) of the front between consecutive snapshots where it moved."""
    t = np.asarray(snapshot_t, dtype=float)
    h = front_depths(snapshot_v, fraction)
    dh, dt = np.diff(h), np.diff(t)
    moved = (dh > 0) & (dt > 0)
    return np.sqrt(h[1:] * h[:-1])[moved], (dh / np.where(dt > 0, dt, 1.0))[moved]


def _fit(t, v, fraction: float, h_min: float):
    h, c = front_speeds(t, v, fraction)
    return fit_power_law(h, c, h_min, math.inf)


def phase_velocity_from_front(snapshot_t, snapshot_v, theory: float, N: int) -> dict:
    """{exponent, stat_err, sys_err, err, theory, z, points, h_min} of the front's speed law,
    or {"failed": why} when too few snapshots lie below the top."""
    h_min = H_MIN_FRACTION * N
    try:
        base = _fit(snapshot_t, snapshot_v, ARRIVAL_FRACTION, h_min)
        shifts = [abs(_fit(snapshot_t, snapshot_v, ARRIVAL_FRACTION * FRACTION_VARIANT,
                           h_min).exponent - base.exponent)]
        shifts += [abs(_fit(snapshot_t, snapshot_v, ARRIVAL_FRACTION, f * h_min).exponent
                       - base.exponent) for f in H_MIN_VARIANTS]
    except FitError as exc:
        return {"failed": str(exc)}
    sys = math.sqrt(sum(s * s for s in shifts))
    err = math.hypot(base.stat_err, sys)
    return {"exponent": base.exponent, "stat_err": base.stat_err, "sys_err": sys, "err": err,
            "theory": theory, "z": (base.exponent - theory) / err if err > 0 else math.nan,
            "points": base.points, "h_min": h_min}


def across_p(rows: list[dict]) -> dict:
    """{chi2, points, upper, agree, tension, disagree} of the front-speed fits at several p
    against [HJK eq. 11]: each p a separate run, so the z are independent; the p split by one
    point's thresholds; failed fits are left out (and counted)."""
    fits = [r for r in rows if "failed" not in r and math.isfinite(r["z"])]
    chi2 = float(sum(r["z"] ** 2 for r in fits))
    return {"chi2": chi2, "points": len(fits), "failed": len(rows) - len(fits),
            "upper": float(chi2_dist.sf(chi2, len(fits))) if fits else math.nan,
            "agree": [r["p"] for r in fits if abs(r["z"]) < Z_AGREE],
            "tension": [r["p"] for r in fits if Z_AGREE <= abs(r["z"]) < Z_TENSION],
            "disagree": [r["p"] for r in fits if abs(r["z"]) >= Z_TENSION]}
