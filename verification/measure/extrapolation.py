"""The exponent as h -> infinity from a precise series on a geometric grid (the deep
propagator's, numerics/deep_study.py): running exponents d ln X / d ln h and X_inf with the
correction exponents fitted freely (design.md: a correction exponent is measured, not borrowed
from the theory under test) [HJK eq. 10] [HJK eq. 15] [HJK eq. 17].

Running exponent at grid point i: the centred difference of ln X in ln h over points i -+ 1
(geometric grid: second order in the spacing, error k'' (Delta ln h)^2/6 ~ 1e-8 at 10 points
per decade for corrections ~ h^-w, w <= 1).

Asymptotic exponent: k(h) = X_inf + C h^-w on the deepest decades (FIT_RANGE), w free (least
squares in (X_inf, C) at each w, w by a bounded scalar search).  Its error: the fit's
regression error with, in quadrature, the shifts of X_inf under the model's variants:
(a) the fit started two decades deeper, (b) a second correction term C2 h^-2w, (c) a second
term with an exponent of its own, k = X_inf + C1 h^-w1 + C2 h^-w2, both free, on a range two
decades wider.  (c) is what sees two corrections of opposite sign whose sum turns beyond the
deepest point: at p = 17/8 the running T_max exponents fall to 0.068523 at h = 3e12 and rise
after it (0.068548 at 3e14, the law 0.068627); a single power fitted to h <= 1e12 lands at
0.068472 +- 3.2e-5 (z = -4.9), the two-power variant at 0.06869, and the error with (c) covers
the law.  In the two-power variant an exponent is resolvable only where w ln(h_hi/h_lo) >= 1
(smaller ones are indistinguishable from the constant) and w2 - w1 is held as large.

``respects_trend``: where the running exponents are monotone over the range, X_inf must lie
beyond the deepest of them in the trend's direction (within its error).  At p = 3 the
correction is logarithmic (D_h ~ ln h): X_inf + C/ln h is fitted beside and its shift counted.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from scipy.optimize import minimize, minimize_scalar

FIT_RANGE = (1e6, 1e12)  # the deepest decades: the correction fit
DEEPER = 100.0  # variant (a): the fit started two decades deeper
WIDER = 100.0  # variant (c): its range starts two decades shallower
W_BOUNDS = (0.01, 3.0)  # the single free correction exponent searched in this range
W_MAX = W_BOUNDS[1]  # and both of the two-power variant up to here
MIN_POINTS = 8
EXPONENT_FLOOR = 5e-8  # the propagator's error in a running exponent at 1e12: matching_shift
# (<= 3e-8 at p = 1.25 .. 2 with matching_depth's h0) plus the peaks' budget over the spacing


def running_exponents(h, x, err=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(h_i, k_i, err_i): centred differences of ln X in ln h at interior grid points."""
    lh, lx = np.log(np.asarray(h, dtype=float)), np.log(np.asarray(x, dtype=float))
    span = lh[2:] - lh[:-2]
    k = (lx[2:] - lx[:-2]) / span
    e = np.zeros_like(k) if err is None else (np.asarray(err)[2:] + np.asarray(err)[:-2]) / span
    return np.asarray(h)[1:-1], k, e


@dataclass(frozen=True)
class CorrectionFit:
    """X_inf with its error from running exponents (module doc)."""

    x_inf: float
    err: float
    w: float
    w_err: float
    stat_err: float
    shifts: dict
    points: int
    h_range: tuple[float, float]
    respects_trend: bool | None
    log_fit: float | None = None  # X_inf of X_inf + C/ln h (p = 3)
    two_power: dict | None = None  # variant (c): {"x_inf", "w": [w1, w2], "h_range"}

    def to_dict(self) -> dict:
        return asdict(self)


def _fit(h, k, ws):
    """(A, coef, ssr) of the least squares k = X_inf + sum_j C_j h^(-w_j)."""
    A = np.column_stack([np.ones_like(h)] + [h ** (-w) for w in ws])
    coef = np.linalg.lstsq(A, k, rcond=None)[0]
    r = k - A @ coef
    return A, coef, float(r @ r)


def _linear(h, k, ws):
    """``_fit`` with the coefficients' covariance: (coef, ssr, cov)."""
    A, coef, ssr = _fit(h, k, ws)
    dof = max(len(k) - A.shape[1] - len(ws), 1)
    cov = max(ssr / dof, 1e-300) * np.linalg.pinv(A.T @ A)
    return coef, ssr, cov


def _ssr(h, k, ws) -> float:
    """The residual sum of squares alone (the searches' objective: no covariance per trial)."""
    return _fit(h, k, ws)[2]


def w_min(h) -> float:
    """The smallest correction exponent the range resolves: w ln(h_hi/h_lo) = 1."""
    return 1.0 / math.log(float(h[-1]) / float(h[0]))


def free_w_fit(h, k, terms: int = 1) -> tuple[float, float, float, float]:
    """(X_inf, its regression error, w, w's error) with w free; ``terms`` = 2 adds C2 h^-2w."""
    h, k = np.asarray(h, dtype=float), np.asarray(k, dtype=float)
    scale = h / h[0]  # h^-w relative to the range's start: conditioning

    def ssr(lw: float) -> float:
        w = math.exp(lw)
        return _ssr(scale, k, [(j + 1) * w for j in range(terms)])

    bounds = tuple(math.log(b) for b in W_BOUNDS)
    best = minimize_scalar(ssr, bounds=bounds, method="bounded", options={"xatol": 1e-10})
    w = math.exp(best.x)
    coef, s0, cov = _linear(scale, k, [(j + 1) * w for j in range(terms)])
    # w's error from the curvature of the SSR profile (Gauss: var = 2 sigma^2 / SSR'')
    sigma2 = max(s0 / max(len(k) - terms - 2, 1), 1e-300)
    d = 1e-3
    curv = (ssr(best.x + d) - 2 * s0 + ssr(best.x - d)) / d**2
    w_err = w * math.sqrt(2 * sigma2 / curv) if curv > 0 else math.inf
    return float(coef[0]), math.sqrt(max(cov[0, 0], 0.0)), w, w_err


def two_power_fit(h, k) -> tuple[float, list[float]]:
    """(X_inf, [w1, w2]) of k = X_inf + C1 h^-w1 + C2 h^-w2, both exponents free and
    resolvable (w_min <= w1, w1 + w_min <= w2 <= W_MAX): a coarse grid, then Nelder-Mead."""
    h, k = np.asarray(h, dtype=float), np.asarray(k, dtype=float)
    scale, lo = h / h[0], w_min(h)

    def clip(ws):
        w1 = min(max(ws[0], lo), W_MAX - lo)
        return [w1, min(max(ws[1], w1 + lo), W_MAX)]

    def ssr(lws) -> float:
        return _ssr(scale, k, clip(np.exp(lws)))

    grid = np.geomspace(lo, W_MAX, 30)
    start = min(((a, b) for i, a in enumerate(grid) for b in grid[i + 1:] if b >= a + lo),
                key=lambda ab: _ssr(scale, k, ab))
    res = minimize(ssr, np.log(start), method="Nelder-Mead",
                   options={"xatol": 1e-7, "fatol": 1e-40, "maxiter": 2000})
    ws = clip(np.exp(res.x))
    return float(_linear(scale, k, ws)[0][0]), [float(w) for w in ws]


def _log_fit(h, k) -> float:
    """X_inf of k = X_inf + C/ln h (the logarithmic correction at p = 3)."""
    A = np.column_stack([np.ones_like(h), 1.0 / np.log(h)])
    return float(np.linalg.lstsq(A, k, rcond=None)[0][0])


def _trend(ks, x: float, err: float) -> bool | None:
    """Where ks is monotone: does x lie beyond its deepest point in the trend's direction?"""
    dk = np.diff(ks)
    if not (np.all(dk < 0) or np.all(dk > 0)):
        return None
    return bool((x - ks[-1]) * np.sign(dk[-1]) >= -err)


def correction_fit(h, k, h_range=FIT_RANGE, logarithmic: bool = False,
                   floor: float = 0.0) -> CorrectionFit:
    """X_inf and a free w from running exponents (h, k) over ``h_range`` (module doc);
    ``floor``: the propagator's own error in the running exponents, added in quadrature."""
    h, k = np.asarray(h, dtype=float), np.asarray(k, dtype=float)
    sel = (h >= h_range[0]) & (h <= h_range[1])
    if np.count_nonzero(sel) < MIN_POINTS:
        raise ValueError(f"{np.count_nonzero(sel)} running exponents in h = [{h_range[0]:g}, "
                         f"{h_range[1]:g}]; need {MIN_POINTS}")
    hs, ks = h[sel], k[sel]
    x, stat, w, w_err = free_w_fit(hs, ks)
    shifts = {}
    deep = hs >= h_range[0] * DEEPER
    if np.count_nonzero(deep) >= 6:
        shifts["deeper_start"] = abs(free_w_fit(hs[deep], ks[deep])[0] - x)
    if len(hs) >= 10:
        shifts["second_term"] = abs(free_w_fit(hs, ks, terms=2)[0] - x)
    wide = (h >= h_range[0] / WIDER) & (h <= h_range[1])
    two = None
    if np.count_nonzero(wide) >= 2 * MIN_POINTS:
        x2, ws = two_power_fit(h[wide], k[wide])
        two = {"x_inf": x2, "w": ws, "h_range": (float(h[wide][0]), float(h[wide][-1]))}
        shifts["two_powers"] = abs(x2 - x)
    log_x = None
    if logarithmic:
        log_x = _log_fit(hs, ks)
        shifts["logarithmic"] = abs(log_x - x)
    shifts["propagator"] = floor
    err = math.sqrt(stat**2 + sum(v * v for v in shifts.values()))
    return CorrectionFit(x, err, w, w_err, stat, shifts, int(len(hs)),
                         (float(hs[0]), float(hs[-1])), _trend(ks, x, err), log_x, two)
