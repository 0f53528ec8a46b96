"""A finite impulse at any depth: the nonlinear top in the time domain down to a depth h0
where the pulse is linear, the linear transfer below it [HJK eq. 1] [HJK eq. 3].

Below h0 the chain is linear, so the motion there is the outgoing solution psi_n(omega) of
the linearized chain times a coefficient that only the top fixes: U_h = U_h0 psi_h/psi_h0.
The deep propagator (numerics/propagator.py) gives the linear chain's W_h = U_h e^(-i omega
tau_h) for the same top at v_i -> 0, hence the finite impulse's transfer at h >= h0 is

    W_h(omega; v_i) = v_i W_h(omega) S(omega),   S = 1 + dW(omega) / W_h0(omega),

dW(omega) = int du(t) e^(i omega (t - tau_h0)) dt, du = u_h0(t; v_i)/v_i - u_h0(t; v_lin)/v_lin:
the nonlinear top's mark on grain h0, per unit impulse, from two time-domain runs with the same
step (their step errors cancel to first order in the difference).  The record ends before the
wall's echo returns to h0; du's tail beyond it, a power C s^-a fitted on the record's last
half, is integrated in closed form (an incomplete gamma function); the same with the tail fitted
on the record's third quarter is its variant (measured: it moves the mark at 1e12 by < 1e-5 at
p = 3/2, v_i = 0.1; the tail hardly matters because omega_h T_record >> 1).

Linearity at h0: the first nonlinear term of the contact force relative to the linear one is
(p - 1)/2 x strain/delta0 (binomial series of (delta0 + x)^p); ``nonlinearity`` is its
largest value at contact h0 while the pulse passes.  It is not a bound on what the linear
transfer leaves out: the weak nonlinearity below h0 acts over the whole path, and its effect
on the leading peaks converges slowly as h0 grows (measured at p = 3/2, v_i = 0.1, on a
ladder h0 = 512 .. 4096: the mark at h = 1e5 moves by 0.0030, 0.0024, 0.0020 per doubling,
order q ~ 0.3, while the nonlinearity at h0 falls from 4.8e-4 to 4.9e-5).  So the error is
the ladder's (``ladder``): records at three or more h0, the shift of the deepest step times
r/(1 - r), r the ratio of the last two shifts, infinite where the shifts do not shrink.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import mpmath
import numpy as np

from numerics.chain import static_overlap
from numerics.plan import front_time
from numerics.propagator import Propagator, check_input
from numerics.scene import Scene
from numerics.trajectory import simulate

LINEAR_VI = 1e-7  # the linear reference run (its own mark ~1e-7 relative)
CHAIN_FACTOR = 4  # N = 4 h0: the record at h0 lasts ~4 tau_h0 before the echo returns
ECHO_MARGIN = 0.98  # the record ends this fraction of the way to the echo's arrival
DECIMATE = 8  # record every DECIMATE-th sample of the run (its sampling resolves omega_max)


@dataclass(frozen=True)
class TopRecord:
    """The nonlinear top's mark on grain h0 (module doc), per unit impulse, in the front's
    frame s = t - tau_h0 (tau_h0 the propagator's discrete front time)."""

    p: float
    v_i: float
    h0: int
    s: np.ndarray = field(repr=False)
    du: np.ndarray = field(repr=False)
    tail: tuple[float, float]  # (C, a): du ~ C s^-a beyond the record (its last half)
    tail_variant: tuple[float, float]  # the same fitted on the record's third quarter
    nonlinearity: float  # (p - 1)/2 max |strain_h0| / delta0_h0 of the v_i run
    wall_s: float

    def to_dict(self) -> dict:
        return {"p": self.p, "v_i": self.v_i, "h0": self.h0, "tail": list(self.tail),
                "tail_variant": list(self.tail_variant), "nonlinearity": self.nonlinearity,
                "record_s": [float(self.s[0]), float(self.s[-1])], "wall_s": self.wall_s}


def _run(p: float, v_i: float, h0: int, N: int, t_end: float):
    """(t, u_h0, u_h0+1) of the time-domain chain (pefrl, the plan's step)."""
    scene = Scene(p=p, v_i=v_i, N=N, record=(h0, h0 + 1), snapshots=(), integrator="pefrl",
                  t_end=t_end)
    tr = simulate(scene)
    return tr.t, tr.u[:, 0], tr.u[:, 1], scene


def _power_tail(s, du) -> tuple[float, float]:
    """(C, a) of du ~ C s^-a by least squares in ln |du| against ln s (du of one sign)."""
    if not (np.all(du > 0) or np.all(du < 0)):
        raise ValueError("the mark's tail changes sign on the record's end: no power tail")
    a, lnc = np.polyfit(np.log(s), np.log(np.abs(du)), 1)
    return float(np.sign(du[-1]) * math.exp(lnc)), float(-a)


def top_record(p: float, v_i: float, h0: int) -> TopRecord:
    """Two time-domain runs of N = CHAIN_FACTOR h0 grains, recorded at grain h0 (module doc)."""
    check_input(p, v_i)
    N = CHAIN_FACTOR * int(h0)
    ref = Scene(p=p, N=N)
    t_end = ECHO_MARGIN * (2 * front_time(ref, N) - front_time(ref, h0))
    start = time.perf_counter()
    t, u, below, scene = _run(p, v_i, h0, N, t_end)
    _, u_lin, _, _ = _run(p, LINEAR_VI, h0, N, t_end)
    delta0 = float(static_overlap(scene)[h0 - 1])
    nonlin = 0.5 * (p - 1) * float(np.max(np.abs(u - below))) / delta0
    tau = Propagator.of(p, h0=max(int(h0) + 1, 16)).front_time(int(h0))
    s = (t - tau)[::DECIMATE]
    du = (u / v_i - u_lin / LINEAR_VI)[::DECIMATE]
    n = len(s)
    tail = _power_tail(s[n // 2:], du[n // 2:])
    third = _power_tail(s[n // 2: 3 * n // 4], du[n // 2: 3 * n // 4])
    return TopRecord(float(p), float(v_i), int(h0), s, du, tail, third, nonlin,
                     time.perf_counter() - start)


def _tail_integral(tail: tuple[float, float], end: float, omega: complex) -> complex:
    """int_end^inf C s^-a e^(i omega s) ds = C (-i omega)^(a-1) Gamma(1-a, -i omega end),
    convergent for Im omega > 0 (the Bromwich line) at any a."""
    C, a = tail
    z = -1j * omega
    return complex(C * z ** (a - 1) * mpmath.gammainc(1 - a, z * end))


def mark_transform(record: TopRecord, omega: np.ndarray, variant: bool = False) -> np.ndarray:
    """dW(omega) (module doc): the trapezoid rule on the record plus its power tail
    (``variant``: the tail fitted on the record's third quarter)."""
    s, du = record.s, record.du
    w = np.full(s.size, s[1] - s[0])
    w[0] = w[-1] = 0.5 * (s[1] - s[0])
    body = np.exp(1j * np.outer(omega, s)) @ (w * du)
    fit = record.tail_variant if variant else record.tail
    tail = np.array([_tail_integral(fit, float(s[-1]), complex(o)) for o in omega])
    return body + tail


def injected_factor(record: TopRecord, prop: Propagator, variant: bool = False):
    """S(omega) = 1 + dW(omega)/W_h0(omega) as a function of complex node arrays."""

    def factor(omega: np.ndarray) -> np.ndarray:
        w_h0 = np.exp(prop.log_transfer([record.h0], omega)[0])
        return 1.0 + mark_transform(record, omega, variant) / w_h0

    return factor


PEAKS = ("A_max", "v_max")


@dataclass(frozen=True)
class Ladder:
    """The nonlinear top's mark X(v_i)/(v_i X(0)) - 1 at ``depths`` from records at each h0
    of a doubling ladder, and what the ladder says of the error (module doc): the shifts of
    the deepest two steps, their ratio r (the measured convergence per doubling) and the
    remaining error of the deepest record, shift r/(1 - r) (inf where r >= 1: not
    converging)."""

    p: float
    v_i: float
    depths: tuple[int, ...]
    h0s: tuple[int, ...]
    nonlinearity: tuple[float, ...]
    mark: dict  # observable -> (len(h0s), len(depths)) array
    wall_s: float

    def error(self, name: str) -> np.ndarray:
        m = self.mark[name]
        last, before = np.abs(m[-1] - m[-2]), np.abs(m[-2] - m[-3])
        r = last / np.where(before > 0, before, np.nan)
        return np.where(r < 1, last * r / (1 - r), np.inf)

    def order(self, name: str) -> np.ndarray:
        """q = log2 of the ratio of successive shifts: the mark converges as h0^-q."""
        m = self.mark[name]
        return np.log2(np.abs(m[-3] - m[-2]) / np.abs(m[-2] - m[-1]))

    def to_dict(self) -> dict:
        return {"p": self.p, "v_i": self.v_i, "depths": list(self.depths),
                "h0": list(self.h0s), "nonlinearity": list(self.nonlinearity),
                "mark": {k: v.tolist() for k, v in self.mark.items()},
                "error": {k: self.error(k).tolist() for k in self.mark},
                "order": {k: self.order(k).tolist() for k in self.mark}, "wall_s": self.wall_s}


def ladder(p: float, v_i: float, depths, h0s=(512, 1024, 2048)) -> Ladder:
    """The hybrid's mark at ``depths`` (each deeper than every h0) for each h0 (module doc)."""
    from numerics.deep_study import decade_pulses
    from numerics.pulse_peaks import leading_peaks

    check_input(p, v_i)
    depths = tuple(sorted(int(h) for h in depths))
    h0s = tuple(sorted(int(h) for h in h0s))
    if len(h0s) < 3 or depths[0] <= h0s[-1]:
        raise ValueError(f"a ladder needs three h0 below the shallowest depth, got h0 = {h0s}, "
                         f"depths from {depths[0]}")
    start = time.perf_counter()
    prop = Propagator.of(p, h0=None, h_max=float(depths[-1]))
    linear = [leading_peaks(pulse) for pulse in decade_pulses(prop, depths)]
    marks, nonlin = {k: [] for k in PEAKS}, []
    for h0 in h0s:
        rec = top_record(p, v_i, h0)
        nonlin.append(rec.nonlinearity)
        pulses = decade_pulses(prop, depths, injected_factor(rec, prop))
        peaks = [leading_peaks(pulse) for pulse in pulses]
        for k in PEAKS:
            marks[k].append([getattr(a, k) / getattr(b, k) - 1
                             for a, b in zip(peaks, linear, strict=True)])
    return Ladder(float(p), float(v_i), depths, h0s, tuple(nonlin),
                  {k: np.array(v) for k, v in marks.items()}, time.perf_counter() - start)
