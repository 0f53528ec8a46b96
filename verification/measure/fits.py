"""Power laws y = C h^k fitted in log-log by least squares, with the regression error."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

MIN_POINTS = 4  # fewer points than this leave no honest error estimate


@dataclass(frozen=True)
class PowerLawFit:
    """Exponent k, its standard error from the regression, and what was fitted."""

    exponent: float
    stat_err: float
    prefactor: float
    points: int
    h_min: float
    h_max: float
    residual_rms: float  # of log(y), the scatter about the line

    def to_dict(self) -> dict:
        return dict(exponent=self.exponent, stat_err=self.stat_err, prefactor=self.prefactor,
                    points=self.points, h_min=self.h_min, h_max=self.h_max,
                    residual_rms=self.residual_rms)


class FitError(ValueError):
    """Too few points, or no signal, in the fit range."""


def fit_power_law(h: np.ndarray, y: np.ndarray, h_min: float, h_max: float) -> PowerLawFit:
    """Ordinary least squares of log y on log h over h_min <= h <= h_max.

    stat_err is the textbook standard error of the slope, s / sqrt(S_xx) with
    s^2 = SSR/(n - 2): what a regression program reports, and what the paper's
    error bars appear to be (their size matches it, see verification/measure/exponents.py).
    """
    h, y = np.asarray(h, dtype=float), np.asarray(y, dtype=float)
    keep = (h >= h_min) & (h <= h_max) & np.isfinite(y) & (y > 0)
    n = int(np.count_nonzero(keep))
    if n < MIN_POINTS:
        raise FitError(f"{n} usable points in h = [{h_min:g}, {h_max:g}]; need {MIN_POINTS}")
    x, z = np.log(h[keep]), np.log(y[keep])
    xm, zm = x.mean(), z.mean()
    sxx = float(np.sum((x - xm) ** 2))
    if sxx == 0.0:
        raise FitError(f"all {n} points at one depth in h = [{h_min:g}, {h_max:g}]")
    slope = float(np.sum((x - xm) * (z - zm)) / sxx)
    resid = z - zm - slope * (x - xm)
    ssr = float(np.sum(resid**2))
    return PowerLawFit(
        exponent=slope, stat_err=math.sqrt(ssr / (n - 2) / sxx),
        prefactor=math.exp(zm - slope * xm), points=n, h_min=float(h[keep].min()),
        h_max=float(h[keep].max()), residual_rms=math.sqrt(ssr / n),
    )
