"""The conclusion of [HJK]: a soliton in the horizontal chain, a dispersive signal in the
vertical one, and what "total energy and momentum are conserved" means for each.

The horizontal chain (g = 0, absolute overlaps, numerics/chain.py) and the vertical one
(g = 1) are run at the same p, v_i and N.  At each recorded grain the leading velocity
pulse gives its arrival (the time of its peak), its peak v_max and its width (the
velocity's full width at half maximum in time, times the local speed dn/dt: grains).
Horizontal: speed, peak and width must stay constant after formation, and the speed
must follow V ~ v_m^q with q of theory/solitary_wave.py.  Vertical: the same
measurements give power laws in depth instead.  Energy: its relative drift.  Momentum:
P(t) = sum m v_n against m v_i plus the external impulse; in coordinates relative to the
equilibrium gravity's N m g t and the wall's static reaction cancel, and what is left is
the wall's excess reaction -integral (F_N - F0_N) dt, zero until the pulse reaches it.

The g = 0 chain has no length scale but the amplitude: u -> lambda u, t -> lambda^((1-p)/2) t
maps a run at one v_i onto the run at another, and the plan's step scales with it, so the
fitted q is exact to roundoff; what the fit tests is theory's q, and the long-wave
solution's prefactor and widths are compared, not assumed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from numerics.chain import ABSOLUTE, ContactLaw, relative_force
from numerics.scene import Scene
from numerics.trajectory import Trajectory, simulate
from verification.measure.observables import first_peak, grain_series

V_I_LADDER = (0.01, 0.03, 0.1, 0.3, 1.0)  # two decades of impulse for V ~ v_m^q
FORMED = 0.2  # of N: the wave has formed (p = 3/2: v_max within 3e-6 of its plateau from grain 20)
DEEPEST = 0.8  # of N: the pulse's half-maximum tail is clear of the wall's echo
STRIDE = 5  # record every 5th grain
SNAPSHOTS = 40  # momentum P(t) of the whole chain at 40 times
PAST_WALL = 1.6  # run to 1.6 x the pulse's arrival at the wall: momentum after it too
CONSTANT_TOL = 0.01  # "constant": changes by < 1% over the chain (the vertical chain's peak
# and width change by tens of percent over the same span: the contrast the claim states)
WALL_TOL = 1e-9  # of m v_i: the wall's excess impulse is felt (the pulse has arrived)
INTEGRATOR = "pefrl"  # 4th order (~2.5 at g = 0: the force is only C^1 at touching)
LEVELS = (0.5, 0.01)  # widths at half maximum and at 1% of the peak


@dataclass(frozen=True)
class Fit:
    value: float
    err: float

    def to_dict(self) -> dict:
        return {"value": self.value, "err": self.err}


@dataclass(frozen=True)
class PulseTrack:
    """The leading velocity pulse per recorded grain: arrival, peak and width."""

    grain: np.ndarray
    t_peak: np.ndarray
    v_peak: np.ndarray
    fwhm_t: np.ndarray
    foot_t: np.ndarray  # the width at LEVELS[1] of the peak


def line_fit(x: np.ndarray, y: np.ndarray) -> tuple[Fit, Fit]:
    """(slope, intercept) of y = a + b x with their regression errors."""
    coef, cov = np.polyfit(x, y, 1, cov="unscaled")
    resid = y - np.polyval(coef, x)
    dof = max(len(x) - 2, 1)
    scale = float(np.dot(resid, resid)) / dof
    err = np.sqrt(np.maximum(np.diag(cov) * scale, 0.0))
    return Fit(float(coef[0]), float(err[0])), Fit(float(coef[1]), float(err[1]))


def rel_change(x: np.ndarray, y: np.ndarray) -> Fit:
    """Relative change of y over the span of x: b (x_max - x_min)/mean(y), y = a + b x."""
    slope, _ = line_fit(x, y)
    span = (float(x.max()) - float(x.min())) / float(np.mean(y))
    return Fit(slope.value * span, slope.err * abs(span))


def pulse_widths(t: np.ndarray, v: np.ndarray, a: np.ndarray) -> tuple[float, ...]:
    """(t_peak, v_peak, width in time at each of LEVELS) of the leading velocity pulse."""
    peak = first_peak(t, v, a)
    if not math.isfinite(peak.t):
        return (math.nan,) * (2 + len(LEVELS))
    return (peak.t, peak.value, *(width_time(t, v, peak.t, f * peak.value) for f in LEVELS))


def width_time(t: np.ndarray, v: np.ndarray, t_peak: float, half: float) -> float:
    """Time between v's crossings of ``half`` on either side of the peak at t_peak, linearly
    interpolated (NaN when the series does not fall back below it)."""
    k = int(np.searchsorted(t, t_peak))
    lo = k
    while lo > 0 and v[lo - 1] > half:
        lo -= 1
    hi = min(k, len(v) - 1)
    while hi < len(v) - 1 and v[hi] > half:
        hi += 1
    if lo == 0 or v[hi] > half:
        return math.nan
    t_lo = t[lo - 1] + (half - v[lo - 1]) / (v[lo] - v[lo - 1]) * (t[lo] - t[lo - 1])
    t_hi = t[hi - 1] + (half - v[hi - 1]) / (v[hi] - v[hi - 1]) * (t[hi] - t[hi - 1])
    return float(t_hi - t_lo)


def pulse_track(traj: Trajectory, shallowest: float, deepest: float) -> PulseTrack:
    """The leading pulse at the recorded grains between shallowest N and deepest N."""
    rows = []
    for j, grain in enumerate(traj.grains):
        if not shallowest * traj.scene.N <= grain <= deepest * traj.scene.N:
            continue
        t, _, v, a = grain_series(traj, j)
        rows.append((grain, *pulse_widths(t, v, a)))
    arr = np.array(rows, dtype=float)
    ok = np.all(np.isfinite(arr), axis=1)
    return PulseTrack(*arr[ok].T)


def chain_run(p: float, v_i: float, N: int, g: float, t_end: float | None = None) -> Trajectory:
    """One chain, every STRIDE-th grain and the wall grain recorded, SNAPSHOTS snapshots."""
    record = tuple(sorted(set(range(STRIDE, N + 1, STRIDE)) | {N // 2, N // 2 + 1, N}))
    scene = Scene(p=p, v_i=v_i, N=N, g=g, integrator=INTEGRATOR, record=record)
    if t_end is None:
        from numerics.plan import front_time

        t_end = PAST_WALL * front_time(scene, N)
    times = tuple(t_end * (k + 1) / SNAPSHOTS for k in range(SNAPSHOTS))
    return simulate(Scene(p=p, v_i=v_i, N=N, g=g, integrator=INTEGRATOR, record=record,
                          t_end=t_end, snapshots=times))


def wall_excess(traj: Trajectory) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, q, dq/dt), q = (F_N - F0_N)/m: the wall's reaction above its static value, and
    its rate load f'(r) v_N/delta0_N, from grain N [HJK eq. 1]."""
    law = ContactLaw.of(traj.scene)
    j = int(np.flatnonzero(traj.grains == traj.scene.N)[0])
    r = traj.u[:, j] * law.inv_delta0[-1]
    base = np.maximum(r, 0.0) if law.kind == ABSOLUTE else np.maximum(1.0 + r, 0.0)
    rate = law.load[-1] * law.p * base ** (law.p - 1) * traj.v[:, j] * law.inv_delta0[-1]
    return traj.t, law.load[-1] * relative_force(r, law), rate


def impulse_integral(t: np.ndarray, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """integral_0^t q, cumulative: the trapezoid with its Hermite end correction
    h^2 (q'_0 - q'_1)/12, exact for cubics."""
    h = np.diff(t)
    pieces = 0.5 * h * (q[1:] + q[:-1]) + h**2 * (dq[:-1] - dq[1:]) / 12.0
    return np.concatenate(([0.0], np.cumsum(pieces)))


def momentum_balance(traj: Trajectory) -> dict:
    """P(t) against m v_i + external impulse, and until when P = m v_i holds."""
    scene = traj.scene
    t, q, dq = wall_excess(traj)
    impulse = -scene.m * impulse_integral(t, q, dq)
    p0 = scene.m * scene.v_i
    momentum = scene.m * traj.snapshot_v.sum(axis=1)
    predicted = p0 + np.interp(traj.snapshot_t, t, impulse)
    wall = grain_series(traj, int(np.flatnonzero(traj.grains == scene.N)[0]))
    arrival = first_peak(wall[0], wall[2], wall[3]).t
    felt = np.flatnonzero(np.abs(impulse) > WALL_TOL * p0)
    until = float(t[felt[0]]) if len(felt) else float(t[-1])
    before = traj.snapshot_t < until
    return {
        "p0": p0,
        "gravity_impulse": scene.N * scene.m * scene.g * float(t[-1]),
        "wall_static_impulse": -scene.N * scene.m * scene.g * float(t[-1]),
        "wall_excess_impulse": float(impulse[-1]),
        "balance_residual": float(np.max(np.abs(momentum - predicted)) / p0),
        "conserved_residual": (float(np.max(np.abs(momentum[before] - p0)) / p0)
                               if before.any() else math.nan),
        "change_after": float((momentum[-1] - p0) / p0),
        "conserved_until": until,
        "pulse_peak_at_wall": float(arrival),
    }


def overlap_shape(traj: Trajectory, speed: float) -> dict:
    """The overlap delta = u_n - u_{n+1} at the middle contact n = N/2, the variable of
    theory's long-wave solution: its widths at LEVELS (grains) and v_max/(V delta_max),
    1 in the long-wave limit."""
    n = traj.scene.N // 2
    j, k = (int(np.flatnonzero(traj.grains == x)[0]) for x in (n, n + 1))
    t = traj.t
    d, dd = traj.u[:, j] - traj.u[:, k], traj.v[:, j] - traj.v[:, k]
    peak = first_peak(t, d, dd)
    vpeak = first_peak(t, traj.v[:, j], traj.a[:, j])
    widths = [width_time(t, d, peak.t, f * peak.value) * speed for f in LEVELS]
    return {"contact": n, "width_grains": widths[0], "foot_width_grains": widths[1],
            "v_over_V_delta": vpeak.value / (speed * peak.value)}


def speed_and_shape(traj: Trajectory) -> dict:
    """Horizontal chain: speed (grains per time), and the relative change of speed, peak
    and width over FORMED N .. DEEPEST N, with regression errors."""
    track = pulse_track(traj, FORMED, DEEPEST)
    speed, _ = line_fit(track.t_peak, track.grain)
    half = len(track.grain) // 2
    first, _ = line_fit(track.t_peak[:half], track.grain[:half])
    second, _ = line_fit(track.t_peak[half:], track.grain[half:])
    width = track.fwhm_t * speed.value
    return {
        "speed": speed.to_dict(),
        "speed_rel_change": Fit((second.value - first.value) / speed.value,
                                math.hypot(first.err, second.err) / speed.value).to_dict(),
        "v_peak": float(np.mean(track.v_peak)),
        "peak_rel_change": rel_change(track.grain, track.v_peak).to_dict(),
        "width_grains": float(np.mean(width)),
        "width_rel_change": rel_change(track.grain, width).to_dict(),
        "foot_width_grains": float(np.mean(track.foot_t * speed.value)),
        "overlap": overlap_shape(traj, speed.value),
        "grains": [float(track.grain[0]), float(track.grain[-1])],
    }


def depth_exponents(traj: Trajectory) -> dict:
    """Vertical chain: d ln v_max/d ln h and d ln width/d ln h over FORMED N .. DEEPEST N
    (width: FWHM in time times the local speed dn/dt of the peak)."""
    track = pulse_track(traj, FORMED, DEEPEST)
    local = np.gradient(track.grain, track.t_peak)
    width = track.fwhm_t * local
    h = np.log(track.grain)
    peak, _ = line_fit(h, np.log(track.v_peak))
    wide, _ = line_fit(h, np.log(width))
    return {"peak_exponent": peak.to_dict(), "width_exponent": wide.to_dict(),
            "peak_rel_change": rel_change(track.grain, track.v_peak).to_dict(),
            "width_rel_change": rel_change(track.grain, width).to_dict()}


def speed_amplitude(p: float, v_is: tuple[float, ...], N: int) -> dict:
    """V against v_m over the impulses ``v_is``: q fitted in ln V = ln C + q ln v_m,
    against theory's q and the long-wave prefactor [HJK eq. 1]."""
    from theory.exponents import lambdify_exponent
    from theory.solitary_wave import numeric_speed, speed_exponent, support_width, velocity_width

    rows = [speed_and_shape(chain_run(p, v, N, 0.0)) for v in v_is]
    V = np.array([r["speed"]["value"] for r in rows])
    vm = np.array([r["v_peak"] for r in rows])
    q, lnC = line_fit(np.log(vm), np.log(V))
    scene = Scene(p=p, N=N, g=0.0)
    continuum = np.array([numeric_speed()(p, scene.eta / scene.m, x) for x in vm])
    return {"v_i": list(v_is), "v_peak": vm.tolist(), "speed": V.tolist(),
            "q_fit": q.value, "q_err": q.err,
            "q_theory": float(lambdify_exponent(speed_exponent())(p)),
            "prefactor_rel_diff_continuum": float(np.mean(V / continuum - 1)),
            "width_grains": [r["width_grains"] for r in rows],
            "width_continuum": float(lambdify_exponent(velocity_width(LEVELS[0]))(p)),
            "foot_width_grains": [r["foot_width_grains"] for r in rows],
            "overlap_width_grains": rows[0]["overlap"]["width_grains"],
            "overlap_foot_width_grains": rows[0]["overlap"]["foot_width_grains"],
            "foot_width_continuum": float(lambdify_exponent(velocity_width(LEVELS[1]))(p)),
            "support_continuum": float(lambdify_exponent(support_width())(p))}


def solitary_wave_study(p: float = 1.5, v_i: float = 0.1, N: int = 600,
                        v_is: tuple[float, ...] = V_I_LADDER) -> dict:
    """Horizontal against vertical chain at the same p, v_i, N; the plain dict the audit's
    conclusion claims read."""
    flat, upright = chain_run(p, v_i, N, 0.0), chain_run(p, v_i, N, 1.0)
    horizontal = speed_and_shape(flat)
    vertical = depth_exponents(upright)
    law = speed_amplitude(p, v_is, N // 2)
    momentum = {"horizontal": momentum_balance(flat), "vertical": momentum_balance(upright)}
    return {
        "scene": {"p": p, "v_i": v_i, "N": N, "integrator": INTEGRATOR},
        "horizontal": horizontal,
        "speed_amplitude": law,
        "vertical": vertical,
        "energy_drift": {"horizontal": flat.energy_drift_rel,
                         "vertical": upright.energy_drift_rel},
        "momentum": momentum,
        "summary": summary(horizontal, vertical, law),
    }


def _constant(fit: dict) -> bool:
    return abs(fit["value"]) < CONSTANT_TOL


def summary(horizontal: dict, vertical: dict, law: dict) -> dict:
    """Verdict-ready booleans, each from its own measurement and stated tolerance."""
    q_ok = abs(law["q_fit"] - law["q_theory"]) <= 3 * law["q_err"] + CONSTANT_TOL * law["q_theory"]
    return {
        "horizontal_constant": all(_constant(horizontal[k]) for k in
                                   ("speed_rel_change", "peak_rel_change", "width_rel_change")),
        "speed_law_holds": bool(q_ok),
        "vertical_changes": not (_constant(vertical["peak_rel_change"])
                                 or _constant(vertical["width_rel_change"])),
        "constant_tol": CONSTANT_TOL,
    }


def dispersive_answer(study: dict) -> dict:
    """conclusion:dispersive in the form theory.audit.Audit.with_numerics takes: dispersive
    (the vertical pulse changes, the horizontal one does not), energy conserved, and the
    momentum's conservation qualified by when the wall feels the pulse."""
    s, m, e = study["summary"], study["momentum"], study["energy_drift"]
    vert, flat = study["vertical"], study["horizontal"]
    dispersive = s["vertical_changes"] and s["horizontal_constant"]
    evidence = (
        f"vertical v_max ~ h^({vert['peak_exponent']['value']:.4f} +- "
        f"{vert['peak_exponent']['err']:.4f}), width ~ h^({vert['width_exponent']['value']:.4f}"
        f" +- {vert['width_exponent']['err']:.4f}); horizontal peak and width change by "
        f"{flat['peak_rel_change']['value']:.1e}, {flat['width_rel_change']['value']:.1e}; "
        f"energy drift {e['vertical']:.1e} (vertical), {e['horizontal']:.1e} (horizontal); "
        f"sum m v = m v_i to {m['vertical']['conserved_residual']:.1e} until t = "
        f"{m['vertical']['conserved_until']:.4g}, then changes by "
        f"{m['vertical']['change_after']:+.3g} m v_i (the wall's excess reaction)")
    if not dispersive:
        return {"holds": False, "evidence": evidence}
    return {"holds": True, "verdict": "holds-with-correction", "evidence": evidence,
            "correction": "the chain's momentum is not conserved in general: gravity adds "
                          "N m g t and the wall takes it back; sum m v = m v_i holds only "
                          "until the pulse reaches the wall"}


def no_soliton_answer(study: dict) -> dict:
    """conclusion:no-soliton: the horizontal chain carries a solitary wave of constant speed
    and shape with V ~ v_m^q of theory; the vertical chain's pulse does not."""
    s, flat, law = study["summary"], study["horizontal"], study["speed_amplitude"]
    holds = s["horizontal_constant"] and s["speed_law_holds"] and s["vertical_changes"]
    return {"holds": bool(holds), "evidence": (
        f"g = 0: V = {flat['speed']['value']:.6g} +- {flat['speed']['err']:.1e} grains per "
        f"time, speed, peak and width constant to {s['constant_tol']:g} (changes "
        f"{flat['speed_rel_change']['value']:.1e}, {flat['peak_rel_change']['value']:.1e}, "
        f"{flat['width_rel_change']['value']:.1e}); V ~ v_m^q, q = {law['q_fit']:.6f} +- "
        f"{law['q_err']:.1e} against (p - 1)/(p + 1) = {law['q_theory']:.6f}; g = 1: the peak "
        f"and width change by {study['vertical']['peak_rel_change']['value']:+.2f}, "
        f"{study['vertical']['width_rel_change']['value']:+.2f} over the same grains")}
