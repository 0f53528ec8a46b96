"""The window that follows the front at both ends, and the grains' recording windows.

Ahead of the leading pulse the chain is at rest: grains whose |u| and |v| are below
AHEAD_TOL of the impulse's scale are not integrated (with tolerance 0, the exact window of
numerics/kernels.py).  Behind it, for p >= 1 the long-wave speed of [HJK eq. 3],
c(h) = sqrt(mu(h)/m) ~ h^((1-1/p)/2), does not decrease with depth, so a disturbance W
grains behind the leading pulse travels no faster than the pulse and reaches it only
through the lattice's dispersive precursor, ~exp(-(2/3) (W/l)^(3/2)) for a pulse of width
l (the Airy front of the discrete chain).  The grains more than W behind the front are
frozen: no longer integrated.

The pulse width l(h) = c(h) tau(h) grows like the period times c; measured (granaudit's
pefrl, p = 3/2, v_i = 1e-3, leading velocity lobe above 1% of its peak): 42 grains at
h = 2000, 67 at h = 8000, l = LOBE_COEF h^(1/3) (the lattice's Airy spreading, h^(1/3)
in grains whatever p).  W = MARGIN l: exp(-(2/3) 12^(3/2)) ~ 1e-12 of the tail's size.

The front's position is the linear estimate n_f(t), t_front(n) = t1 n^expo
(numerics/plan.py).  A compressive pulse at p >= 1 is at least as fast (the contacts
stiffen), so the cut never lands on it; a pulling impulse (v_i < 0) is refused.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from numerics.scene import Scene

LOBE_COEF = 3.4  # l(h) = 3.4 h^(1/3) grains (measured: 42 at h = 2000, 67 at h = 8000)
LOBE_EXP = 1 / 3
MARGIN = 12.0  # W = 12 l: the dispersive precursor from the cut is ~1e-12 at the pulse
W_MIN = 200  # grains: near the top the estimate of l is rough; never cut closer
AHEAD_TOL = 1e-30  # of the impulse's scale (|v_i|, |v_i|/omega_1): ~1e-30 of any peak
PRE_LOBES = 6.0  # recording starts 6 pulse times before the front's estimated arrival
POST_LOBES = 8.0  # ... and ends 8 after it: the v peak trails the estimate by ~0.2 pulse
# widths (measured, 6 grains at h = 2000, 11 at h = 8000), the u peak a quarter period more
ROWS = 4000  # samples per recorded grain: >= ~40 per pulse time at N = 1e6


@dataclass(frozen=True)
class FrontWindow:
    """What the kernel needs to follow the front (numerics/kernels.advance_following)."""

    t1: float  # t_front(n) = t1 n^expo
    expo: float
    w0: float  # W(n) = max(w_min, w0 n^w_exp); w0 = 0: no trailing cut
    w_exp: float
    w_min: float
    tol_u: float
    tol_v: float

    def width(self, n: float) -> float:
        """W(n) in grains (inf without a trailing cut)."""
        return max(self.w_min, self.w0 * n ** self.w_exp) if self.w0 > 0 else math.inf

    def passes(self, n: float) -> float:
        """When the trailing edge passes grain n: t_front(n + W)."""
        return self.t1 * (n + self.width(n)) ** self.expo

    def as_tuple(self) -> tuple[float, float, float, float, float]:
        return (self.t1, self.expo, self.w0, self.w_exp, self.w_min)


@dataclass(frozen=True)
class GrainWindows:
    """Per recorded grain: first step recorded, steps between samples, samples needed to
    cover the pulse's passage (at most ``rows``; later ones are recorded while the grain is
    integrated, NaN after)."""

    start: tuple[int, ...]
    every: tuple[int, ...]
    needed: tuple[int, ...]
    rows: int

    def last_step(self, j: int) -> int:
        """The step of grain j's last needed sample."""
        return self.start[j] + self.every[j] * (self.needed[j] - 1)


def front_law(scene: Scene) -> tuple[float, float]:
    """(t1, expo) of t_front(n) = t1 n^expo, the linear estimate of numerics/plan.py."""
    c_coef = scene.p * scene.eta ** (1 / scene.p) * (scene.m * scene.g) ** (1 - 1 / scene.p)
    expo = (1 + 1 / scene.p) / 2
    return math.sqrt(scene.m / c_coef) / expo, expo


def pulse_time(scene: Scene, n: float) -> float:
    """tau(n) = l(n)/c(n): how long the leading pulse takes to pass grain n."""
    t1, expo = front_law(scene)
    c = 1.0 / (t1 * expo * n ** (expo - 1))
    return LOBE_COEF * n ** LOBE_EXP / c


def trailing_refusal(scene: Scene, t_end: float, snapshots_asked: bool) -> str | None:
    """Why the trailing cut is not valid for this run (None: it is)."""
    t1, expo = front_law(scene)
    if scene.p < 1:
        return f"p = {scene.p:g} < 1: c(h) decreases with depth, the tail catches the front"
    if scene.v_i <= 0:
        return "v_i <= 0: a pulling pulse is slower than the linear front estimate"
    if snapshots_asked:
        return "snapshots of the whole chain are asked: every grain must be integrated"
    if t_end >= t1 * scene.N ** expo:
        return "the run reaches the wall: its echo travels back into the frozen grains"
    return None


def choose(scene: Scene, t_end: float, snapshots_asked: bool,
           omega_1: float) -> tuple[FrontWindow, list[str]]:
    """The window for a depth study of ``scene`` up to ``t_end``, and why."""
    t1, expo = front_law(scene)
    tol_v = AHEAD_TOL * abs(scene.v_i)
    tol_u = tol_v / omega_1
    refused = trailing_refusal(scene, t_end, snapshots_asked)
    why = [f"ahead: grains below {AHEAD_TOL:g} of the impulse's scale are not integrated"]
    if refused:
        return FrontWindow(t1, expo, 0.0, LOBE_EXP, 0.0, tol_u, tol_v), why + [
            f"no trailing cut: {refused}"]
    w0 = MARGIN * LOBE_COEF
    window = FrontWindow(t1, expo, w0, LOBE_EXP, W_MIN, tol_u, tol_v)
    why.append(f"behind: grains more than W(h) = max({W_MIN}, {MARGIN:g} x {LOBE_COEF:g} "
               f"h^(1/3)) behind the front are frozen (W = {window.width(scene.N):.0f} at "
               f"h = N): p >= 1, c(h) non-decreasing, pulse width {LOBE_COEF:g} h^(1/3) "
               f"measured, margin {MARGIN:g} pulse widths")
    return window, why


def grain_windows(scene: Scene, record: tuple[int, ...], dt: float) -> GrainWindows:
    """Each grain recorded from PRE_LOBES pulse times before its estimated arrival to
    POST_LOBES after it, ROWS samples (fewer where the step is coarser)."""
    t1, expo = front_law(scene)
    start, every, needed = [], [], []
    for n in record:
        arrive, tau = t1 * n ** expo, pulse_time(scene, n)
        t_a = max(0.0, arrive - PRE_LOBES * tau)
        t_b = arrive + POST_LOBES * tau
        start.append(int(t_a / dt))
        every.append(max(1, math.ceil((t_b - t_a) / (dt * (ROWS - 1)))))
        needed.append(min(ROWS, math.ceil((t_b - t_a) / (dt * every[-1])) + 1))
    return GrainWindows(tuple(start), tuple(every), tuple(needed), ROWS)
