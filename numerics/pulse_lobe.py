"""N_lead, "the number of particles participating at the leading part of velocity signal"
(text before Fig. 2 of [HJK]), from the deep propagator: a snapshot of v along the chain.

The reading is verification/observables.py's "lobe": in a snapshot of v, the front is the
deepest grain above ARRIVAL_FRACTION of the snapshot's largest v, the peak the first maximum
walking up from it, the back the shallowest grain of the positive lobe; N_lead = front - back
+ 1, at the depth of the peak grain.  The snapshot is taken at t = tau_h + s_v_max(h), when
the velocity peak passes grain h.

Grains: for h <= EXACT_BELOW every grain of the snapshot from the exact ratio recursion
(numerics/propagator.py); deeper, v_n(t) as a smooth function of n, W_n = W_h exp(int f) over
[h - 1/2, n - 1/2] (Euler-Maclaurin as numerics/lattice_wkb.py; f interpolated at Chebyshev
points across the snapshot and integrated exactly), the edges found by Brent's method and
rounded to the grains they bound.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from numerics.lattice_wkb import excess
from numerics.lobe import lobe_edges
from numerics.propagator import Pulse, TransformFailure

ARRIVAL_FRACTION = 0.01  # as verification/observables.py
EXACT_BELOW = 300  # grain by grain from the recursion up to here; the smooth snapshot gives
# the same (peak, count) at h = 100 .. 2000 for p = 1.25 .. 4 (tests/test_deep_lobe.py)
AHEAD, BEHIND = 10.0, 14.0  # the snapshot spans c_h x these / omega_h grains around h
SAMPLES = 160  # samples of the smooth snapshot that bracket its edges (the lobe spans ~45)
CHEB_POINTS = 10  # Chebyshev points for f and 1/c across the snapshot (module doc)


@dataclass(frozen=True)
class LeadingLobe:
    h: int  # the depth whose velocity peak fixes the snapshot time
    peak: int  # the grain where the lobe peaks: N_lead's depth
    count: int  # N_lead ("lobe")


def _exact(pulse: Pulse, s_v: float, c_h: float) -> tuple[np.ndarray, np.ndarray]:
    prop, g, h = pulse.group.prop, pulse.group, pulse.h
    lo = max(2, int(h - BEHIND * c_h / pulse.omega_h))
    hi = int(h + AHEAD * c_h / pulse.omega_h) + 1
    grains = np.arange(lo, hi + 1)
    lw = prop.log_transfer(grains, g.nodes)
    tau = np.array([prop.front_time(int(n)) for n in grains]) - prop.front_time(h)
    s = s_v - tau
    amp = g.weights * (-1j * g.nodes)
    e = np.exp(lw - 1j * s[:, None] * g.nodes[None, :])
    return grains, (e @ amp).real / np.pi


class _SmoothSnapshot:
    """v at real grain offsets m from h (module doc): f and 1/c interpolated on CHEB_POINTS
    Chebyshev points of the snapshot's span (they vary on the scale h; the span is < 0.1 h,
    so the interpolation error is < 0.05^8 ~ 4e-11 of f) and integrated exactly."""

    def __init__(self, pulse: Pulse, s_v: float, lo: float, hi: float) -> None:
        from numpy.polynomial import chebyshev as C

        prop, g, h = pulse.group.prop, pulse.group, float(pulse.h)
        self.C, self.s_v, self.g, self.row, self.h = C, s_v, g, pulse.row, h
        self.a, self.b = h - 0.5 + lo, h - 0.5 + hi  # n - 1/2 over the snapshot
        x = np.cos(np.pi * (np.arange(CHEB_POINTS) + 0.5) / CHEB_POINTS)
        n = 0.5 * (self.a + self.b) + 0.5 * (self.b - self.a) * x
        f = excess(prop.lattice, prop.terms, n[:, None], g.nodes[None, :])  # (points, omega)
        half = 0.5 * (self.b - self.a)
        self.cf = C.chebint(C.chebfit(x, f, CHEB_POINTS - 1)) * half
        self.cc = C.chebint(C.chebfit(x, 1.0 / prop.lattice.c(n), CHEB_POINTS - 1)) * half
        self.x0 = self._x(np.array([h - 0.5]))[0]  # F and tau counted from n = h

    def _x(self, n_half: np.ndarray) -> np.ndarray:
        return (2 * n_half - self.a - self.b) / (self.b - self.a)

    def v(self, m) -> np.ndarray:
        """v_{h+m}(t) for real offsets m: W_n = W_h exp(int_{h-1/2}^{n-1/2} f)."""
        C, g = self.C, self.g
        x = self._x(self.h - 0.5 + np.atleast_1d(np.asarray(m, dtype=float)))
        F = C.chebval(x, self.cf).T - C.chebval(self.x0, self.cf)[None, :]  # (m, omega)
        dtau = C.chebval(x, self.cc) - C.chebval(self.x0, self.cc)
        s = self.s_v - dtau
        amp = g.weights * g.transfer[self.row] * (-1j * g.nodes)
        e = np.exp(F - 1j * s[:, None] * g.nodes[None, :])
        return (e @ amp).real / np.pi


def _count(grains, v) -> tuple[int, int] | None:
    """(peak grain, count) of the leading positive lobe of a snapshot (observables.py); None
    where the lobe still touches the top grain (observables.py skips those snapshots)."""
    back, peak, front = lobe_edges(v, ARRIVAL_FRACTION)
    if back == 0:
        if grains[0] <= 2:
            return None
        raise TransformFailure("the lobe reaches the snapshot's top edge: widen BEHIND")
    return int(grains[peak]), front - back + 1


def leading_lobe(pulse: Pulse, s_v: float) -> LeadingLobe | None:
    """N_lead of the snapshot at t = tau_h + s_v (s_v: LeadingPeaks.s_v_max); None where the
    lobe still touches the top grain."""
    prop, h = pulse.group.prop, pulse.h
    c_h = float(prop.lattice.c(h))
    if h <= EXACT_BELOW:
        grains, v = _exact(pulse, s_v, c_h)
        read = _count(grains, v)
        return None if read is None else LeadingLobe(h, *read)
    span = c_h / pulse.omega_h
    m = np.linspace(-BEHIND * span, AHEAD * span, SAMPLES)
    snap = _SmoothSnapshot(pulse, s_v, m[0] - 1.0, m[-1] + 1.0)
    v = snap.v(m)
    top_i = int(np.argmax(v))
    lo, hi = m[max(top_i - 1, 0)], m[min(top_i + 1, len(m) - 1)]
    best = minimize_scalar(lambda x: -float(snap.v(x)[0]), bounds=(lo, hi), method="bounded",
                           options={"xatol": 1e-2})
    k = np.arange(math.floor(best.x) - 1, math.ceil(best.x) + 2, dtype=float)
    vk = snap.v(k)
    peak, top = h + int(k[int(np.argmax(vk))]), float(np.max(vk))  # the largest grain's v

    def val(x: float, level: float) -> float:
        return float(snap.v(x)[0]) - level

    level = ARRIVAL_FRACTION * top
    ahead = np.flatnonzero(v > level)[-1]
    xtol = 1e-3  # a thousandth of a grain: the rounding to grains below is safe
    front = brentq(val, m[ahead], m[ahead + 1], args=(level,), xtol=xtol)
    behind = np.flatnonzero(v[:top_i] <= 0.0)
    if len(behind) == 0:
        raise TransformFailure(f"h = {h}: the lobe reaches the snapshot's top edge")
    j = int(behind[-1])
    back = brentq(val, m[j], m[j + 1], args=(0.0,), xtol=xtol)
    # grains n = h + k: the front is the last k below the crossing, the back the first above
    count = math.floor(front) - math.ceil(back) + 1
    return LeadingLobe(h, peak, count)
