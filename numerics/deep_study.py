"""The depth series in the linear limit (v_i -> 0) from the deep propagator: the leading peaks
on a geometric grid h = 10 .. h_max, ten depths per decade, and the matching-depth study that
bounds the propagator's own error there [HJK eq. 3].  What the series says as h -> infinity
(running exponents, X_inf with free corrections) is verification/measure/extrapolation.py's.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from numerics.propagator import H_MAX, Propagator, TransformFailure, check_input
from numerics.pulse_lobe import leading_lobe
from numerics.pulse_peaks import LeadingPeaks, leading_peaks

H_MIN = 10.0  # past the top's transient, as verification/depth.py
PER_DECADE = 10  # grid points per decade (the minimum)
H_MAX_MIN = 1e3  # a study needs two decades above H_MIN for running exponents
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


def decade_pulses(prop: Propagator, depths, factor=None):
    """The pulses at increasing ``depths``, one node set (one recursion) per decade: a node
    set resolves depths whose omega_h differ by a decade's worth, not more."""
    depths = np.asarray(depths, dtype=np.int64)
    decade = np.floor(np.log10(depths) + 1e-9).astype(int)
    for d in np.unique(decade):
        group = prop.group(depths[decade == d], factor=factor)
        for i in range(len(group.depths)):
            yield group.pulse(i)


def deep_series(p: float, h_max: float = 1e12, per_decade: int = PER_DECADE,
                propagator: Propagator | None = None, progress=None,
                lobes: bool = True, factor=None, h_min: float = H_MIN) -> DeepSeries:
    """The leading peaks on ``depth_grid(h_max)`` at v_i -> 0 (v_i = 1: the chain is linear);
    ``lobes``: N_lead too (numerics/pulse_lobe.py), at the grains where the lobes peak;
    ``factor``: a finite impulse's injected spectrum (numerics/finite_impulse.py), valid at
    depths from its h0 = ``h_min`` down."""
    check_input(p, 1.0)
    grid = depth_grid(h_max, per_decade, h_min)
    t0 = time.perf_counter()
    prop = propagator or Propagator.of(p, h0=None, h_max=float(grid[-1]))
    t1 = time.perf_counter()
    peaks, lobe_list, lobe_failed = [], [], []
    for pulse in decade_pulses(prop, grid, factor):
        peaks.append(leading_peaks(pulse))
        try:
            lobe = leading_lobe(pulse, peaks[-1].s_v_max) if lobes else None
        except TransformFailure as exc:  # N_lead alone is lost at this depth, not A, v, T
            lobe_failed.append((pulse.h, str(exc)))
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
