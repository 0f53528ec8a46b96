"""Errors of a run against the converged reference of its study scene (work precision).

* err_traj - max over recorded grains at the common times and over all grains at the
  snapshots (on the grid) of |u - u_ref|, divided by max |u_ref|;
* err_obs  - max over recorded grains of the relative error of the leading peaks u_max,
  v_max (verification/observables.leading_peaks);
* err_exp  - max over A_max, v_max, T_max of |k - k_ref|, k the baseline exponent fitted
  over FIT_RANGE [HJK eq. 10] [HJK eq. 15] [HJK eq. 17]; N_lead (an integer count of
  grains, whose exponent moves in steps) is reported apart as err_exp_n_lead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from numerics.trajectory import Trajectory
from verification.measure.exponents import FIT_RANGE, reflection_times
from verification.measure.fits import FitError, fit_power_law
from verification.measure.observables import READINGS, leading_peaks, measure
from verification.precision.common_grid import on_grid

CONTINUOUS = ("A_max", "v_max", "T_max")  # exponents that move continuously with the data


def base_exponents(traj: Trajectory) -> dict[str, float]:
    """The baseline exponent per observable: first reading, FIT_RANGE [HJK eq. 10]
    [HJK eq. 15] [HJK eq. 17] [HJK eq. 18]."""
    obs = measure(traj, reflection_times(traj))
    N = traj.scene.N
    out = {}
    for name, readings in READINGS.items():
        try:
            h, y = obs.series(name, readings[0])
            out[name] = fit_power_law(h, y, FIT_RANGE[0] * N, FIT_RANGE[1] * N).exponent
        except FitError:
            out[name] = math.nan
    return out


@dataclass
class Reference:
    """What every run of a study scene is compared with."""

    traj: Trajectory
    u_grid: np.ndarray
    peaks: list[dict]
    exponents: dict[str, float]
    scale: float

    @classmethod
    def of(cls, traj: Trajectory, K: int) -> Reference:
        u = on_grid(traj, K)
        scale = max(float(np.max(np.abs(u))), float(np.max(np.abs(traj.snapshot_u))))
        return cls(traj, u, leading_peaks(traj), base_exponents(traj), scale)


def _rel(x: float, ref: float) -> float:
    return abs(x - ref) / abs(ref) if math.isfinite(x) else math.inf


def errors(traj: Trajectory, ref: Reference, K: int) -> dict[str, float]:
    """err_traj, err_obs, err_exp, err_exp_n_lead of one run (module docstring)."""
    du = float(np.max(np.abs(on_grid(traj, K) - ref.u_grid)))
    ds = float(np.max(np.abs(traj.snapshot_u - ref.traj.snapshot_u)))
    obs = 0.0
    for row, rr in zip(leading_peaks(traj), ref.peaks, strict=True):
        for key in ("u_max", "v_max"):
            if math.isfinite(rr[key]) and rr[key] != 0.0:
                obs = max(obs, _rel(row[key], rr[key]))
    k = base_exponents(traj)
    exp = max(abs(k[n] - ref.exponents[n]) for n in CONTINUOUS)
    return dict(err_traj=max(du, ds) / ref.scale, err_obs=obs,
                err_exp=exp if math.isfinite(exp) else math.inf,
                err_exp_n_lead=abs(k["N_lead"] - ref.exponents["N_lead"]))

