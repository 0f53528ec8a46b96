"""The deep propagator: the impulse response of the linearized chain [HJK eq. 3] at any depth,
from the frequency domain.

With U_n(omega) = int u_n(t) e^(i omega t) dt (Im omega > 0: the response is causal), the
impulse v_i on the free top grain 1 at t = 0 gives

    k_{n-1} (U_n - U_{n-1}) + k_n (U_n - U_{n+1}) - m omega^2 U_n = m v_i delta_{n1},

k_0 = 0, k_n the stiffness of contact n below grain n (numerics/chain.py).  Grains 1..h0:
the exact backward recursion for the ratios r_n = U_{n+1}/U_n,

    r_{n-1} = k_{n-1} / (k_{n-1} + k_n - m omega^2 - k_n r_n),
    U_1 = m v_i / (k_1 (1 - r_1) - m omega^2),

started at h0 from the outgoing wave of numerics/lattice_wkb.py (errors of the start decay
upwards: the outgoing wave is the minimal solution for Im omega > 0).  Below h0 the product
of ratios is exp of the Euler-Maclaurin sum of the same outgoing log-ratio, whose cost does
not grow with depth.  In the frame of the front, s = t - tau_h, tau_h = sum_{j<h} 1/c_j, the
transfer is W_h = U_h e^(-i omega tau_h) = U_1 exp(sum_{j<h} (ln r_j - i omega/c_j)): t and
tau_h (1e9..1e11 at h = 1e12) are never formed.

Time signal: u_h(tau_h + s) = (1/pi) Re int_0^Omega W_h(xi + i sigma) e^(-i (xi + i sigma) s) dxi,
the Bromwich line Im omega = sigma > 0 (exact for any sigma > 0: analyticity; u real makes
W(-conj w) = conj W(w)).  On it the dispersive factor exp(i omega^3 D_h), D_h = sum 1/(24 c^3),
is a Gaussian in xi of width ~ (3 sigma D_h)^(-1/2): with sigma = SIGMA omega_h,
omega_h = D_h^(-1/3), a few hundred Clenshaw-Curtis nodes (DLMF 3.5.v) reach roundoff; the
half rule on every other node is the error estimate.  v, a and da/dt are the same integral
with (-i omega)^k.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from numba import njit

from numerics.chain import contact_stiffness
from numerics.lattice_wkb import GradedLattice, GradientTerms, grain_sum, log_ratio
from numerics.scene import Scene
from numerics.trajectory import NumericalFailure

H0 = 100_000  # default matching depth (p = 1.5: moving it x 1/2 moves exponents at 1e12 by 5e-9)
H0_LADDER = (12_500, 25_000, 50_000, 100_000, 200_000)  # matching_depth's choices
Z_MATCH = 100.0  # omega_h(h_max) h0 / c(h0) >= 100: the neglected L4 sum ~ z^-3 ~ 1e-6 of a
# 1e-1 correction; measured: peaks at 1e12 move by <= 1e-7 (p = 1.25 .. 2: matching_shift)
ORDER = 3  # gradient order of the outgoing wave below h0 (theory/lattice_wkb.py)
START_FACTOR = 8  # a depth h < h0 starts its recursion at min(h0, max(8 h, START_MIN))
START_MIN = 2000
SIGMA = 1.0  # sigma = SIGMA omega_h: e^(sigma s) at the leading peaks <= e^4
PROBE = tuple(4.0 * 1.5**j for j in range(12))  # Omega candidates / omega_h, up to 345
TAIL = 1e-17  # |integrand| at Omega relative to its largest: truncation below roundoff
NODES = (256, 512, 1024, 2048)  # Clenshaw-Curtis intervals tried in turn
H_MAX = 2.0**53 / 8  # beyond: h +- 1/2 and n^-3 terms no longer resolved in double (~1e15)
H_MIN = 2  # grain 1 is the kicked grain itself


class TransformFailure(NumericalFailure):
    """The inverse transform's error estimate exceeds its budget at every resolution."""


LOG_EVERY = 32  # ratios multiplied between logarithms (|r|^32 stays far from underflow)


@njit(cache=True)
def _recursion(k, m, v_i, omega, r_start, depths):
    """(len(depths), len(omega)): sum_{j<h} ln r_j + ln U_1 for each h of ``depths`` (sorted,
    each <= n_start = len(k)), the recursion (module doc) started at n_start.

    Grains outside, frequency nodes inside: the inner loop has no dependency and vectorizes
    (3.8x the node-outer loop at p = 1.25, h0 = 1e5; each node's operations and their order
    are the same, so the results are the same to the bit).  ln of products of LOG_EVERY
    ratios: the 2 pi i ambiguity of each is harmless (W = exp).
    """
    n_start, width = k.size, omega.size
    out = np.empty((depths.size, width), dtype=np.complex128)
    below = np.zeros((depths.size, width), dtype=np.complex128)
    w2m = m * omega * omega
    r = r_start.copy()
    total = np.zeros(width, dtype=np.complex128)
    prod = np.ones(width, dtype=np.complex128)
    count = 0
    d = depths.size - 1
    while d >= 0 and depths[d] >= n_start:
        d -= 1
    for n in range(n_start, 1, -1):
        ka, kb = k[n - 2], k[n - 1]
        for i in range(width):
            r[i] = ka / (ka + kb - w2m[i] - kb * r[i])  # r_{n-1}
            prod[i] *= r[i]
        count += 1
        hit = d >= 0 and n - 1 == depths[d]
        if count == LOG_EVERY or hit:
            for i in range(width):
                total[i] += np.log(prod[i])
                prod[i] = 1.0 + 0j
            count = 0
        while d >= 0 and n - 1 == depths[d]:
            below[d] = total
            d -= 1
    for i in range(width):
        total[i] += np.log(prod[i])
        lu = np.log(m * v_i / (k[0] * (1.0 - r[i]) - w2m[i]))
        for j in range(depths.size):
            out[j, i] = lu + total[i] - below[j, i]
    return out


@lru_cache(maxsize=8)
def _cc_rule(intervals: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Clenshaw-Curtis nodes on [0, 1] (intervals + 1), full weights, half-rule weights (on
    every other node, zero elsewhere): the nested pair of DLMF 3.5.v."""

    def weights(n: int) -> np.ndarray:
        theta = np.pi * np.arange(n + 1) / n
        j = np.arange(1, n // 2 + 1)
        b = np.where(2 * j == n, 1.0, 2.0) / (4.0 * j * j - 1.0)
        w = (1.0 - np.cos(2.0 * np.outer(theta, j)) @ b) * 2.0 / n
        w[0] /= 2.0
        w[-1] /= 2.0
        return w / 2.0  # [-1, 1] -> [0, 1]

    x = (1.0 - np.cos(np.pi * np.arange(intervals + 1) / intervals)) / 2.0
    half = np.zeros(intervals + 1)
    half[::2] = weights(intervals // 2)
    return x, weights(intervals), half


@dataclass(frozen=True)
class Propagator:
    """The linearized chain of one p (program units of numerics/scene.py) and its matching."""

    scene: Scene
    h0: int
    order: int
    lattice: GradedLattice
    terms: GradientTerms = field(repr=False)
    k: np.ndarray = field(repr=False)  # k_1..k_h0 (numerics/chain.py)
    c: np.ndarray = field(repr=False)

    @classmethod
    def of(cls, p: float, v_i: float = 1.0, h0: int | None = H0, order: int = ORDER,
           g: float = 1.0, h_max: float | None = None) -> Propagator:
        """``h0=None``: the matching depth for ``h_max`` (matching_depth)."""
        check_input(p, v_i, g)
        if h0 is None:
            h0 = matching_depth(p, h_max or 1e12, g)
        if not isinstance(h0, int) or h0 < 16:
            raise ValueError(f"h0 must be an integer >= 16, got {h0!r}")
        scene = Scene(p=p, v_i=v_i, g=g, N=h0)
        k = contact_stiffness(scene)
        K = scene.p * scene.eta ** (1 / p) * (scene.m * g) ** (1 - 1 / p)  # k(n) = K n^a
        lattice = GradedLattice(K=K, a=1.0 - 1.0 / p, m=scene.m)
        terms = GradientTerms.of(lattice.a, order)
        return cls(scene, h0, order, lattice, terms, k, np.sqrt(k / scene.m))

    def dispersion(self, h: float) -> float:
        """D_h = sum_{j<h} 1/(24 c_j^3): exact sum to h0, Euler-Maclaurin integral below."""
        m = min(int(h), self.h0)
        d = float(np.sum(self.c[: m - 1] ** -3.0)) / 24.0
        if h > self.h0:
            e = 1.0 - 1.5 * self.lattice.a
            pre = (self.lattice.m / self.lattice.K) ** 1.5 / 24.0
            lo, hi = self.h0 - 0.5, h - 0.5
            d += pre * (math.log(hi / lo) if abs(e) < 1e-12 else (hi**e - lo**e) / e)
        return d

    def front_time(self, h: float) -> float:
        """tau_h = sum_{j<h} 1/c_j (informational deep down: never subtracted from)."""
        m = min(int(h), self.h0)
        t = float(np.sum(1.0 / self.c[: m - 1]))
        if h > self.h0:
            e = 1.0 - 0.5 * self.lattice.a
            pre = math.sqrt(self.lattice.m / self.lattice.K)
            t += pre * ((h - 0.5) ** e - (self.h0 - 0.5) ** e) / e
        return t

    def scale_analytic(self, h: float) -> float:
        """omega_h from D_h as the integral of 1/(24 c^3) from 1/2 (any h: for matching_depth)."""
        e = 1.0 - 1.5 * self.lattice.a
        pre = (self.lattice.m / self.lattice.K) ** 1.5 / 24.0
        d = pre * (math.log(2 * h) if abs(e) < 1e-12 else ((h - 0.5) ** e - 0.5**e) / e)
        return min(d ** (-1.0 / 3.0), 2.0 * float(self.c[0]))

    def scale(self, h: float) -> float:
        """omega_h = min(D_h^(-1/3), 2 c_1): the pulse's frequency, capped at the top's band."""
        return min(self.dispersion(h) ** (-1.0 / 3.0), 2.0 * float(self.c[0]))

    def log_transfer(self, depths, omega: np.ndarray) -> np.ndarray:
        """ln W_h(omega), (len(depths), len(omega)), for complex omega, Im omega > 0 (module
        doc): one recursion for all depths <= h0, the grain sums below h0 cumulated."""
        omega = np.asarray(omega, dtype=complex)
        hs = np.atleast_1d(np.asarray(depths, dtype=np.int64))
        if hs.min() < H_MIN or hs.max() > H_MAX or np.any(np.diff(hs) <= 0):
            raise ValueError(f"depths must be increasing integers in [{H_MIN}, {H_MAX:.3g}], "
                             f"got {hs.min()} .. {hs.max()}")
        top_h = hs[hs <= self.h0]
        start = self.h0 if hs.max() >= self.h0 or not top_h.size else min(
            self.h0, max(START_FACTOR * int(top_h.max()), START_MIN))
        r0 = np.exp(log_ratio(self.lattice, self.terms, float(start), omega))
        inner = np.minimum(hs, start)
        unique = np.unique(inner)
        top = _recursion(self.k[:start], self.scene.m, self.scene.v_i, omega, r0, unique)
        # the front phase: |omega tau| <~ 1e4, so 1e-12 absolute in ln W
        tau = np.array([self.front_time(int(h)) for h in unique])
        top = top - 1j * tau[:, None] * omega[None, :]
        out = top[np.searchsorted(unique, inner)]
        prev, acc = float(self.h0), np.zeros_like(omega)
        for i in np.flatnonzero(hs > self.h0):
            acc = acc + grain_sum(self.lattice, self.terms, prev, float(hs[i]), omega)
            prev = float(hs[i])
            out[i] = out[i] + acc
        return out

    def group(self, depths, budget: float = 1e-11, factor=None) -> PulseGroup:
        """The pulses of several depths on one set of frequency nodes (one recursion);
        ``factor(omega)``: a spectrum multiplying every member's transfer (a finite impulse's
        injected spectrum, numerics/finite_impulse.py)."""
        depths = np.atleast_1d(np.asarray(depths, dtype=np.int64))
        return PulseGroup(self, depths, budget, factor)

    def pulse(self, h: float, budget: float = 1e-11) -> Pulse:
        """The time signal at depth h near its arrival (module doc)."""
        return self.group([int(h)], budget).pulse(0)


class PulseGroup:
    """Depths that share one Bromwich line and one node set: sigma from the deepest's omega_h
    (SIGMA omega_h), Omega where every member's integrand has fallen below TAIL."""

    def __init__(self, prop: Propagator, depths: np.ndarray, budget: float,
                 factor=None) -> None:
        self.prop, self.depths, self.budget, self.factor = prop, depths, budget, factor
        self.omega_h = np.array([prop.scale(float(h)) for h in depths])
        self.sigma = SIGMA * float(self.omega_h.min())
        ref = float(self.omega_h.max())
        probe = ref * np.array(PROBE) + 1j * self.sigma
        lw = prop.log_transfer(depths, probe).real + 3 * np.log(np.abs(probe) / ref)
        mag = lw - lw.max(axis=1, keepdims=True)
        last = max(int(np.flatnonzero(row > math.log(TAIL))[-1]) for row in mag)
        if last == len(PROBE) - 1:
            raise TransformFailure(f"h = {depths[0]}..{depths[-1]}: the integrand does not fall "
                                   f"below {TAIL:g} of its largest by {PROBE[-1]:g} omega_h")
        self.omega_cut = ref * PROBE[last + 1]
        self.resolve(NODES[0])

    def resolve(self, intervals: int) -> None:
        x, w, half = _cc_rule(intervals)
        self.intervals = intervals
        self.nodes = self.omega_cut * x + 1j * self.sigma
        self.weights, self.half = self.omega_cut * w, self.omega_cut * half
        self.transfer = np.exp(self.prop.log_transfer(self.depths, self.nodes))
        if self.factor is not None:
            self.transfer = self.transfer * self.factor(self.nodes)[None, :]

    def finer(self) -> bool:
        """Double the nodes of every member; False when NODES is exhausted."""
        nxt = [n for n in NODES if n > self.intervals]
        if not nxt:
            return False
        self.resolve(nxt[0])
        return True

    def pulse(self, i: int) -> Pulse:
        return Pulse(self, i)


@dataclass
class Pulse:
    """u, v, a, da/dt of one depth of a PulseGroup, at any s = t - tau_h (module doc)."""

    group: PulseGroup
    row: int

    @property
    def h(self) -> int:
        return int(self.group.depths[self.row])

    @property
    def omega_h(self) -> float:
        return float(self.group.omega_h[self.row])

    @property
    def intervals(self) -> int:
        return self.group.intervals

    def finer(self) -> bool:
        return self.group.finer()

    def series(self, s, k: int = 0, half: bool = False) -> np.ndarray:
        """d^k u/dt^k at s (k = 0: u, 1: v, 2: a, 3: da/dt), the full or the half rule."""
        g = self.group
        s = np.atleast_1d(np.asarray(s, dtype=float))
        w = g.half if half else g.weights
        amp = w * g.transfer[self.row] * (-1j * g.nodes) ** k
        return (np.exp(-1j * np.outer(s, g.nodes)) @ amp).real / np.pi

    def grid_series(self, s: np.ndarray, count: int) -> list[np.ndarray]:
        """[u, v, a, ...][:count] on a uniform grid s: the exponentials e^(-i omega s_j) as
        powers of e^(-i omega ds) (cumulative products: relative roundoff ~ j eps)."""
        g = self.group
        s = np.asarray(s, dtype=float)
        step = np.exp(-1j * (s[1] - s[0]) * g.nodes)
        e = np.empty((s.size, g.nodes.size), dtype=complex)
        e[0] = np.exp(-1j * s[0] * g.nodes)
        e[1:] = step
        e = np.cumprod(e, axis=0)
        amp = g.weights * g.transfer[self.row]
        out = []
        for _ in range(count):
            out.append((e @ amp).real / np.pi)
            amp = amp * (-1j * g.nodes)
        return out

    def scale_of_error(self, s, k: int = 0) -> np.ndarray:
        """|full - half| at s: the transform's error estimate (an overestimate of the full's)."""
        return np.abs(self.series(s, k) - self.series(s, k, half=True))


def matching_depth(p: float, h_max: float, g: float = 1.0) -> int:
    """The smallest h0 of H0_LADDER with omega_h(h_max) h0 / c(h0) >= Z_MATCH (the pulse's
    deepest frequency resolves the grading at h0 to the third order's accuracy)."""
    lat = Propagator.of(p, h0=16, g=g)
    if lat.lattice.a == 0:  # p = 1: the uniform lattice, the outgoing wave is exact
        return H0_LADDER[0]
    for h0 in H0_LADDER:
        z = lat.scale_analytic(h_max) * h0 / float(lat.lattice.c(h0))
        if z >= Z_MATCH:
            return h0
    return H0_LADDER[-1]


def check_input(p, v_i, g=1.0) -> None:
    """Bad input refused before any work, with one line naming the problem."""
    for name, val in (("p", p), ("v_i", v_i), ("g", g)):
        if not isinstance(val, (int, float)) or isinstance(val, bool) or not math.isfinite(val):
            raise ValueError(f"{name} must be a finite number, got {val!r}")
    if p < 1:
        raise ValueError(f"p must be >= 1 for the deep propagator, got p = {p:g} (for p < 1 the "
                         "linearized chain's stiffness falls with depth)")
    if not v_i > 0:
        raise ValueError(f"v_i must be > 0 (an impulse down the chain), got {v_i!r}")
    if g == 0:
        raise ValueError("g = 0 has no grading: the impulse is a solitary wave "
                         "(theory/solitary_wave.py), not a linear pulse for this propagator")
    if g < 0:
        raise ValueError(f"g must be > 0, got {g!r}")
