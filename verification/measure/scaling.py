"""Estimators of a law's exponent on a series (h, X): running exponents d ln X / d ln h in
one-decade windows, and the exponent as h -> infinity from a correction-to-scaling fit
(design.md: the paper's laws are statements as h -> infinity) [HJK eq. 10] [HJK eq. 15].

Local exponent: the power-law slope (verification/measure/fits.py) over ``[h0, 10 h0]``, windows
geometric from h = H_MIN up to ``TOP N``, at least MIN_WINDOWS of them.  Its error is the
regression error with, in quadrature, the largest shift of that slope in the variant series
(other readings, resolution, step: verification/measure/depth.py makes them).

Asymptotic exponent: ``X_eff(h) = X_inf + C h^-w``, integrated, is
``ln X = a + X_inf ln h - (C/w) h^-w``, fitted linearly by least squares on all points in
``[H_MIN, TOP N]`` (no overlapping windows: independent residuals).  w is given by the caller
where positive; w = 0 means a logarithmic correction, ``X_eff = X_inf + C/ln h``, i.e. ``ln X =
a + X_inf ln h + C ln ln h``, and the method says so.  The error is the regression's with, in
quadrature, the largest shift under each of: w fitted freely (profile over W_GRID; for the
logarithm a free power in its place), the lower end of the fit raised (H_MIN_VARIANTS) and the
variant series.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from verification.measure.fits import FitError, fit_power_law

H_MIN = 10.0  # past the top's transient (the first grains are not yet a pulse)
TOP = 1 / 2  # of N: well before the wall's echo can reach the recorded grains
WINDOW = 10.0  # a window spans one decade in h
MIN_WINDOWS = 8
WINDOWS_PER_DECADE = 4  # window starts per decade beyond the minimum
H_MIN_VARIANTS = (3.0, 10.0)  # x H_MIN: the lower end of the asymptotic fit raised
W_GRID = tuple(np.round(np.geomspace(0.05, 2.0, 60), 6))  # free-w profile
MIN_N = int(2 * WINDOW * H_MIN)  # one decade above H_MIN must fit below TOP N


@dataclass(frozen=True)
class RunningExponent:
    """The local exponent of one observable over ``[h_lo, h_hi]``, at geometric centre h."""

    observable: str
    h: float
    h_lo: float
    h_hi: float
    exponent: float
    stat_err: float
    sys_err: float

    @property
    def err(self) -> float:
        return math.hypot(self.stat_err, self.sys_err)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"err": self.err}


@dataclass(frozen=True)
class AsymptoticFit:
    """X_inf with its error, the correction model used and the shifts that make the error."""

    exponent: float
    stat_err: float
    sys_err: float
    method: str
    w: float | None
    points: int
    shifts: dict

    @property
    def err(self) -> float:
        return math.hypot(self.stat_err, self.sys_err)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"err": self.err}


def check_length(N: int) -> None:
    """A chain long enough for one-decade windows in [H_MIN, TOP N]; ValueError otherwise."""
    if not isinstance(N, int) or N < MIN_N:
        raise ValueError(f"N must be an integer >= {MIN_N} for one-decade windows in "
                         f"[{H_MIN:g}, N/2], got {N!r}")


def windows(N: int) -> list[tuple[float, float]]:
    """One-decade windows ``(h0, 10 h0)`` from H_MIN to TOP N, at least MIN_WINDOWS."""
    check_length(N)
    last = TOP * N / WINDOW
    count = max(MIN_WINDOWS, int(math.ceil(WINDOWS_PER_DECADE * math.log10(last / H_MIN))) + 1)
    return [(float(h0), float(h0 * WINDOW)) for h0 in np.geomspace(H_MIN, last, count)]


def _slope(h, y, lo, hi) -> tuple[float, float]:
    try:
        fit = fit_power_law(h, y, lo, hi)
        return fit.exponent, fit.stat_err
    except FitError:
        return math.nan, math.nan


def running_exponents(name: str, spans, base, variants=()) -> list[RunningExponent]:
    """Local exponents of ``base = (h, X)`` per window of ``spans`` (``windows(N)``);
    ``variants``: other (h, X) series of the same observable (readings, resolution, dt) whose
    slope shifts make the sys error."""
    h, y = base
    out = []
    for lo, hi in spans:
        k, stat = _slope(h, y, lo, hi)
        shifts = [abs(_slope(vh, vy, lo, hi)[0] - k) for vh, vy in variants]
        sys = math.sqrt(sum(s * s for s in shifts if math.isfinite(s)))
        out.append(RunningExponent(name, math.sqrt(lo * hi), lo, hi, k, stat, sys))
    return out


def _design(h: np.ndarray, w: float | None) -> np.ndarray:
    x = np.log(h)
    corr = np.log(x) if w is None else h ** (-w)
    return np.column_stack([np.ones_like(x), x, corr])


def correction_fit(h, y, w: float | None, h_min: float = H_MIN, h_max: float = math.inf):
    """(X_inf, its regression error, SSR, points) of ln X = a + X_inf ln h + b f(h).

    ``f = h^-w``; ``w = None``: ``f = ln ln h`` (the logarithmic correction C/ln h).
    """
    h, y = np.asarray(h, dtype=float), np.asarray(y, dtype=float)
    keep = (h >= h_min) & (h <= h_max) & np.isfinite(y) & (y > 0)
    n = int(np.count_nonzero(keep))
    if n < 6:  # three parameters and an error need a few more points
        raise FitError(f"{n} usable points in h = [{h_min:g}, {h_max:g}]; need 6")
    A, z = _design(h[keep], w), np.log(y[keep])
    coef, *_ = np.linalg.lstsq(A, z, rcond=None)
    resid = z - A @ coef
    ssr = float(resid @ resid)
    cov = ssr / (n - 3) * np.linalg.pinv(A.T @ A)
    return float(coef[1]), math.sqrt(max(cov[1, 1], 0.0)), ssr, n


def free_w(h, y, h_min: float = H_MIN, h_max: float = math.inf) -> float:
    """The w of W_GRID with the smallest residual (profile likelihood)."""
    best = min(W_GRID, key=lambda w: correction_fit(h, y, float(w), h_min, h_max)[2])
    return float(best)


def asymptotic(base, variants=(), w_theory: float = 0.0, h_max: float = math.inf,
               ) -> AsymptoticFit:
    """X_inf of ``base = (h, X)``; ``w_theory`` > 0: h^-w correction, 0: logarithmic."""
    h, y = base
    w0 = w_theory if w_theory > 0 else None
    k, stat, _, n = correction_fit(h, y, w0, H_MIN, h_max)

    def shift(fn) -> float:
        try:
            return abs(fn() - k)
        except FitError:
            return math.nan

    shifts = {
        "h_min": [shift(lambda f=f: correction_fit(h, y, w0, f * H_MIN, h_max)[0])
                  for f in H_MIN_VARIANTS],
        "series": [shift(lambda vh=vh, vy=vy: correction_fit(vh, vy, w0, H_MIN, h_max)[0])
                   for vh, vy in variants],
    }
    wf = free_w(h, y, H_MIN, h_max)
    shifts["w"] = [shift(lambda: correction_fit(h, y, wf, H_MIN, h_max)[0])]
    if w0 is not None:
        method = f"X_inf + C h^-w, w = {w0:.4g} from theory (leading_pulse); w fitted: {wf:.3g}"
    else:
        method = (f"logarithmic: X_inf + C/ln h (theory: J(h) ~ ln h at p = 3, no power); "
                  f"a power h^-w fitted instead: w = {wf:.3g}")
    parts = {f: max((s for s in v if math.isfinite(s)), default=0.0) for f, v in shifts.items()}
    sys = math.sqrt(sum(x * x for x in parts.values()))
    return AsymptoticFit(k, stat, sys, method, w0, n, parts)
