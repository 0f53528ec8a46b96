"""The depth study in the linear limit (v_i -> 0) from the deep propagator: the leading peaks
on a geometric grid h = 10 .. h_max, their running exponents d ln X / d ln h, and X_inf with a
correction exponent w fitted freely (design.md: a correction exponent is measured, not borrowed
from the theory under test) [HJK eq. 10] [HJK eq. 15] [HJK eq. 17].

Running exponent at grid point i: the centred difference of ln X in ln h over points i -+ 1
(the grid is geometric: second order in the spacing, error k'' (Delta ln h)^2/6 ~ 1e-8 at
10 points per decade for corrections ~ h^-w, w <= 1).

Asymptotic exponent: X_eff(h) = X_inf + C h^-w on the deepest decades (FIT_RANGE), w free
(least squares in (X_inf, C) at each w, w by a bounded scalar search).  Its error: the fit's
regression error with, in quadrature, the shifts under (a) the fit started two decades deeper
and (b) a second correction term C2 h^-2w.  ``respects_trend``: where the running exponents are
monotone over the range, X_inf must lie beyond the deepest of them in the trend's direction.
At p = 3 the correction is logarithmic (J(h) ~ ln h): X_eff = X_inf + C/ln h is fitted
beside the free power and the difference is reported.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy.optimize import minimize_scalar

from numerics.propagator import H_MAX, Propagator, TransformFailure, check_input
from numerics.pulse_lobe import leading_lobe
from numerics.pulse_peaks import LeadingPeaks, leading_peaks

H_MIN = 10.0  # past the top's transient, as verification/depth.py
PER_DECADE = 10  # grid points per decade (the minimum)
H_MAX_MIN = 1e3  # a study needs two decades above H_MIN for running exponents
FIT_RANGE = (1e6, 1e12)  # the deepest decades: the correction fit
DEEPER = 100.0  # variant (a): the fit started two decades deeper
W_BOUNDS = (0.01, 3.0)  # free correction exponent searched in this range
OBSERVABLES = ("A_max", "v_max", "T_max")  # on the grid h; N_lead at its lobes' peak grains


def depth_grid(h_max: float, per_decade: int = PER_DECADE, h_min: float = H_MIN) -> np.ndarray:
    """Integer depths geometric from h_min to h_max, ``per_decade`` per decade."""
    check_h_max(h_max)
    count = int(round(per_decade * math.log10(h_max / h_min))) + 1
    return np.unique(np.round(np.geomspace(h_min, h_max, count)).astype(np.int64))


def check_h_max(h_max) -> None:
    """h_max within [H_MAX_MIN, H_MAX] (numerics/propagator.py), refused before any work."""
    if not isinstance(h_max, (int, float)) or isinstance(h_max, bool) or not math.isfinite(h_max):
        raise ValueError(f"h_max must be a finite number, got {h_max!r}")
    if h_max < H_MAX_MIN:
        raise ValueError(f"h_max = {h_max:g} is below {H_MAX_MIN:g}: the deep propagator's study "
                         "needs two decades above h = 10 (the time domain covers shallower chains)")
    if h_max > H_MAX:
        raise ValueError(f"h_max = {h_max:g} is beyond {H_MAX:.3g}, what double precision "
                         "resolves (grain numbers and their half-grain Euler-Maclaurin shifts)")


@dataclass(frozen=True)
class DeepSeries:
    """The leading peaks per depth, in the linear limit, per unit impulse v_i = 1."""

    p: float
    h: np.ndarray
    A_max: np.ndarray
    v_max: np.ndarray
    T_max: np.ndarray
    err: dict  # observable -> relative error estimate per depth
    peaks: tuple[LeadingPeaks, ...] = field(repr=False)
    lobe_h: np.ndarray = field(default=None, repr=False)  # N_lead's depths (lobe peak grains)
    N_lead: np.ndarray = field(default=None, repr=False)
    wall_s: dict = field(default_factory=dict)
    lobe_failed: tuple = ()  # (h, reason) where N_lead could not be read: left out, said so

    def series(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        return self.h, getattr(self, name)

    def to_dict(self) -> dict:
        """{"p", "peaks": {observable: [{h, value, err}]}, "wall_s"}, JSON-able."""
        peaks = {name: [{"h": int(h), "value": float(x), "err": float(e)}
                        for h, x, e in zip(self.h, getattr(self, name), self.err[name],
                                           strict=True)]
                 for name in OBSERVABLES}
        if self.N_lead is not None:
            peaks["N_lead"] = [{"h": int(h), "value": int(n), "err": 0}
                               for h, n in zip(self.lobe_h, self.N_lead, strict=True)]
        return {"p": self.p, "wall_s": self.wall_s, "peaks": peaks}


def deep_series(p: float, h_max: float = 1e12, per_decade: int = PER_DECADE,
                propagator: Propagator | None = None, progress=None,
                lobes: bool = True) -> DeepSeries:
    """The leading peaks on ``depth_grid(h_max)`` at v_i -> 0 (v_i = 1: the chain is linear);
    ``lobes``: N_lead too (numerics/pulse_lobe.py), at the grains where the lobes peak."""
    check_input(p, 1.0)
    grid = depth_grid(h_max, per_decade)
    t0 = time.perf_counter()
    prop = propagator or Propagator.of(p, h0=None, h_max=float(grid[-1]))
    t1 = time.perf_counter()
    peaks, lobe_list, lobe_failed = [], [], []
    decade = np.floor(np.log10(grid) + 1e-9).astype(int)
    for d in np.unique(decade):  # one node set (one recursion) per decade of depths
        group = prop.group(grid[decade == d])
        for i in range(len(group.depths)):
            pulse = group.pulse(i)
            peaks.append(leading_peaks(pulse))
            try:
                lobe = leading_lobe(pulse, peaks[-1].s_v_max) if lobes else None
            except TransformFailure as exc:  # N_lead alone is lost at this depth, not A, v, T
                lobe_failed.append((int(group.depths[i]), str(exc)))
                lobe = None
            if lobe is not None:  # None: the lobe still touches the top grain
                lobe_list.append(lobe)
            if progress:
                progress(len(peaks), len(grid))
    t2 = time.perf_counter()
    arr = {name: np.array([getattr(pk, name) for pk in peaks]) for name in OBSERVABLES}
    err = {"A_max": np.array([pk.err_A for pk in peaks]) / np.abs(arr["A_max"]),
           "v_max": np.array([pk.err_v for pk in peaks]) / np.abs(arr["v_max"]),
           "T_max": np.array([pk.err_T for pk in peaks]) / arr["T_max"]}
    wall = {"setup": t1 - t0, "peaks": t2 - t1, "total": t2 - t0}
    lobe_h = np.array([lb.peak for lb in lobe_list], dtype=np.int64) if lobes else None
    n_lead = np.array([lb.count for lb in lobe_list], dtype=float) if lobes else None
    return DeepSeries(float(p), grid, arr["A_max"], arr["v_max"], arr["T_max"], err,
                      tuple(peaks), lobe_h=lobe_h, N_lead=n_lead, wall_s=wall,
                      lobe_failed=tuple(lobe_failed))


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

    def to_dict(self) -> dict:
        return asdict(self)


def _linear(h, k, w: float, terms: int = 1):
    """Least squares of k = X_inf + sum_j C_j h^(-j w): (coef, ssr, cov)."""
    cols = [np.ones_like(h)] + [h ** (-(j + 1) * w) for j in range(terms)]
    A = np.column_stack(cols)
    coef, *_ = np.linalg.lstsq(A, k, rcond=None)
    r = k - A @ coef
    ssr = float(r @ r)
    dof = max(len(k) - len(cols) - 1, 1)
    cov = max(ssr / dof, 1e-300) * np.linalg.pinv(A.T @ A)
    return coef, ssr, cov


def free_w_fit(h, k, terms: int = 1) -> tuple[float, float, float, float]:
    """(X_inf, its regression error, w, w's error) with w free (module doc)."""
    h, k = np.asarray(h, dtype=float), np.asarray(k, dtype=float)
    scale = h / h[0]  # h^-w relative to the range's start: conditioning

    def ssr(lw: float) -> float:
        return _linear(scale, k, math.exp(lw), terms)[1]

    best = minimize_scalar(ssr, bounds=tuple(math.log(b) for b in W_BOUNDS), method="bounded",
                           options={"xatol": 1e-10})
    w = math.exp(best.x)
    coef, s0, cov = _linear(scale, k, w, terms)
    # w's error from the curvature of the SSR profile (Gauss: var = 2 sigma^2 / SSR'')
    dof = max(len(k) - terms - 2, 1)
    sigma2 = max(s0 / dof, 1e-300)
    d = 1e-3
    curv = (ssr(best.x + d) - 2 * s0 + ssr(best.x - d)) / d**2
    w_err = w * math.sqrt(2 * sigma2 / curv) if curv > 0 else math.inf
    return float(coef[0]), math.sqrt(max(cov[0, 0], 0.0)), w, w_err


def correction_fit(h, k, h_range=FIT_RANGE, logarithmic: bool = False,
                   floor: float = 0.0) -> CorrectionFit:
    """X_inf and a free w from running exponents (h, k) over ``h_range`` (module doc);
    ``floor``: the propagator's own error in the running exponents, added in quadrature."""
    h, k = np.asarray(h, dtype=float), np.asarray(k, dtype=float)
    sel = (h >= h_range[0]) & (h <= h_range[1])
    if np.count_nonzero(sel) < 8:
        raise ValueError(f"{np.count_nonzero(sel)} running exponents in h = [{h_range[0]:g}, "
                         f"{h_range[1]:g}]; need 8")
    hs, ks = h[sel], k[sel]
    x, stat, w, w_err = free_w_fit(hs, ks)
    shifts = {}
    deep = hs >= h_range[0] * DEEPER
    if np.count_nonzero(deep) >= 6:
        shifts["deeper_start"] = abs(free_w_fit(hs[deep], ks[deep])[0] - x)
    if len(hs) >= 10:
        shifts["second_term"] = abs(free_w_fit(hs, ks, terms=2)[0] - x)
    log_x = None
    if logarithmic:
        A = np.column_stack([np.ones_like(hs), 1.0 / np.log(hs)])
        log_x = float(np.linalg.lstsq(A, ks, rcond=None)[0][0])
        shifts["logarithmic"] = abs(log_x - x)
    shifts["propagator"] = floor
    err = math.sqrt(stat**2 + sum(v * v for v in shifts.values()))
    dk = np.diff(ks)
    trend = None
    if np.all(dk < 0) or np.all(dk > 0):
        trend = bool((x - ks[-1]) * np.sign(dk[-1]) >= -err)
    return CorrectionFit(x, err, w, w_err, stat, shifts, int(len(hs)),
                         (float(hs[0]), float(hs[-1])), trend, log_x)


EXPONENT_FLOOR = 5e-8  # the propagator's error in a running exponent at 1e12: matching_shift
# (<= 3e-8 at p = 1.25 .. 2 with matching_depth's h0) plus the peaks' budget over the spacing


def analyse(series: DeepSeries, h_range=FIT_RANGE) -> dict:
    """{observable: {"local": [{h, exponent, err}], "asymptotic": CorrectionFit dict}}: the
    running exponents and X_inf with a free w (logarithmic variant at p = 3), JSON-able."""
    out = {}
    names = OBSERVABLES + (("N_lead",) if series.N_lead is not None else ())
    for name in names:
        if name == "N_lead":  # an integer count: its rounding is the error, 0.5 grain
            h, k, e = running_exponents(series.lobe_h, series.N_lead, 0.5 / series.N_lead)
        else:
            h, k, e = running_exponents(series.h, getattr(series, name), series.err[name])
        local = [{"h": float(a), "exponent": float(b), "err": float(math.hypot(c, EXPONENT_FLOOR))}
                 for a, b, c in zip(h, k, e, strict=True)]
        try:
            fit = correction_fit(h, k, h_range, logarithmic=series.p == 3.0,
                                 floor=EXPONENT_FLOOR).to_dict()
        except ValueError as exc:  # too few points in the range: its reason, never a number
            fit = {"x_inf": math.nan, "err": math.nan, "reason": str(exc)}
        out[name] = {"local": local, "asymptotic": fit}
    return out


def matching_shift(p: float, h0s=(25_000, 50_000, 100_000), depths=(10**10, 10**11, 10**12),
                   order: int | None = None) -> dict:
    """The matching-depth study: peaks and running exponents at ``depths`` (and 10^0.1 x each)
    for each h0 against the largest h0; {h0: {"A_max", "v_max", "k_A", "k_v"}: max shift}."""
    from numerics.propagator import ORDER

    grid = sorted({int(h) for d in depths for h in (d, round(d * 10**0.1))})
    out, ref = {}, None
    for h0 in sorted(h0s, reverse=True):
        prop = Propagator.of(p, h0=int(h0), order=ORDER if order is None else order)
        group = prop.group(grid)
        pk = [leading_peaks(group.pulse(i)) for i in range(len(grid))]
        A = np.array([x.A_max for x in pk])
        V = np.array([x.v_max for x in pk])
        lh = np.log(np.array(grid, dtype=float))
        span = np.diff(lh)[::2]  # the pairs (d, 10^0.1 d)
        kA, kV = np.diff(np.log(A))[::2] / span, np.diff(np.log(V))[::2] / span
        if ref is None:
            ref = (A, V, kA, kV)
            continue
        out[int(h0)] = {"A_max": float(np.max(np.abs(A / ref[0] - 1))),
                        "v_max": float(np.max(np.abs(V / ref[1] - 1))),
                        "k_A": float(np.max(np.abs(kA - ref[2]))),
                        "k_v": float(np.max(np.abs(kV - ref[3])))}
    return out
