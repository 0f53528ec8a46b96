"""Run a scene: integrate [HJK eq. 1] by its plan and return the recorded Trajectory."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.integrate import DOP853

from numerics import budget, chain, kernels
from numerics.chain import ContactLaw
from numerics.integrators import INTEGRATORS, Integrator
from numerics.plan import Plan
from numerics.planner import make_plan
from numerics.scene import Scene

CHUNK_ROWS = 2000  # samples per compiled call: progress and Ctrl-C between calls
DOP853_ATOL_REL = 1e-14  # absolute tolerance per unit |v_i| (u ~ v_i/omega, v ~ v_i)

Progress = Callable[[int, int], None]


class NumericalFailure(RuntimeError):
    """The integration failed: non-finite values, or energy drift beyond the scene's
    tolerance (an unstable time step).  Never returned as a number."""


def _health(plan: Plan, tol: float, u, v, energy, upto: int) -> None:
    """Stop early when the state is not finite or the energy has drifted beyond ``tol``."""
    if not (np.all(np.isfinite(u)) and np.all(np.isfinite(v))):
        raise NumericalFailure(f"non-finite state in the {plan.integrator} run by t = "
                               f"{upto * plan.sample_dt:.4g} (dt = {plan.dt:.4g}, "
                               f"dt omega_max = {plan.dt * plan.omega_max:.3g}: unstable)")
    e = energy[: upto // plan.energy_every + 1]
    e0 = e[0]
    drift = float(np.max(np.abs(e - e0)) / abs(e0)) if e0 != 0 else float(np.max(np.abs(e)))
    if not drift <= tol:
        raise NumericalFailure(f"energy drift {drift:.3g} beyond the tolerance {tol:g} in the "
                               f"{plan.integrator} run by t = {upto * plan.sample_dt:.4g} "
                               f"(dt = {plan.dt:.4g}, dt omega_max = "
                               f"{plan.dt * plan.omega_max:.3g})")


@dataclass
class Trajectory:
    """Recorded series (rows: t = 0 and each sample; columns: plan.record), snapshots,
    energy above equilibrium, and the cost of the run.  In a depth study ``t`` has a
    column per grain (each grain its own recording window) and the snapshots hold NaN
    outside the integrated window."""

    scene: Scene
    plan: Plan
    t: np.ndarray
    grains: np.ndarray  # 1-based grain numbers, the columns of u, v, a
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray
    energy: np.ndarray  # at energy_t, every plan.energy_every-th sample
    energy_t: np.ndarray
    snapshot_t: np.ndarray
    snapshot_u: np.ndarray  # (snapshots, N)
    snapshot_v: np.ndarray
    wall_s: float
    force_evals: int  # full-chain force evaluations the scheme asked for
    grain_updates: int  # grain accelerations actually computed (the window's cost)

    @property
    def energy_drift_rel(self) -> float:
        """max |E(t) - E(0)| / E(0), E the energy above equilibrium (m v_i^2/2 at t = 0)."""
        e0 = self.energy[0]
        if e0 == 0.0:
            return float(np.max(np.abs(self.energy)))
        return float(np.max(np.abs(self.energy - e0)) / abs(e0))

    @property
    def ns_per_contact_step(self) -> float:
        """Wall time per contact per step over all N contacts, as a full-chain loop counts."""
        return 1e9 * self.wall_s / (self.plan.steps * self.scene.N)

    def to_dict(self) -> dict:
        """Scene, plan and cost: ``granaudit simulate --json`` but its peaks (verification's
        observables); the recorded series stay in the arrays."""
        return {"scene": self.scene.to_dict(), "plan": self.plan.to_dict(),
                "integrator": self.plan.integrator, "dt": self.plan.dt,
                "steps": self.plan.steps, "force_evals": self.force_evals,
                "grain_updates": self.grain_updates, "wall_s": self.wall_s,
                "ns_per_contact_step": self.ns_per_contact_step,
                "energy_drift_rel": self.energy_drift_rel}


def _law_args(law: ContactLaw) -> tuple:
    return (law.kind, law.p, law.m, law.load, law.delta0, law.inv_delta0, law.coef, law.pcoef,
            law.radius)


def _gear_start(plan: Plan, law: ContactLaw, u: np.ndarray, v: np.ndarray) -> tuple:
    """Nordsieck values at t = 0: dt v, dt^2 a/2, dt^3 b/6 with the exact jerk b = J v."""
    dt = plan.dt
    uu = u[:-1]
    a = chain.accelerations(uu, law)
    # dq_n/dt = n g f'(r) de_n/dt / delta0_n, f'(r) = p (1 + r)^(p-1): the exact jerk
    # (g = 0, ABSOLUTE: f'(r) = p max(r, 0)^(p-1), the compressing side at touching)
    r = chain.strains(uu) * law.inv_delta0
    base = np.maximum(r, 0.0) if law.kind == chain.ABSOLUTE else np.maximum(1 + r, 0.0)
    stiff = law.load * law.inv_delta0 * law.p * base ** (law.p - 1)
    dq = stiff * chain.strains(v[:-1])
    b = np.concatenate(([0.0], dq[:-1])) - dq
    pad = lambda x: np.append(x, 0.0)  # noqa: E731
    return pad(dt * v[:-1]), pad(0.5 * dt**2 * a), pad(dt**3 * b / 6)


def _compiled(scheme: Integrator, plan: Plan, law: ContactLaw, v_i: float, out: dict,
              progress: Progress | None, tol: float = np.inf) -> int:
    """Integrate with a compiled kernel, CHUNK_ROWS samples per call; returns the work."""
    n = law.load.shape[0]
    u, v = np.zeros(n + 1), np.zeros(n + 1)
    v[0] = v_i
    gear = _gear_start(plan, law, u, v) if scheme.family == "gear" else None
    rec = np.asarray(plan.record, dtype=np.int64) - 1
    kind, p, m, load, delta0, invd, coef, pcoef, radius = _law_args(law)
    kernels.sample(u, v, 1.0, 0, rec, out["u"], out["v"], out["a"],
                   kind, p, load, invd, coef, radius)
    out["energy"][0] = kernels.energy(u, v, 1.0, n, m, kind, p, load, delta0, invd, pcoef,
                                        radius)
    nonzero = np.flatnonzero(np.any([u, v] + list(gear or ()), axis=0))
    w, work, row = min(int(nonzero.max(initial=-1)) + 1 + scheme.stages, n), 0, 1
    for stop in sorted(set(plan.snapshot_rows) | {plan.samples}):
        while row <= stop:
            rows = min(CHUNK_ROWS, stop - row + 1)
            args = (plan.window, plan.sample_every, rows, row, rec, out["u"], out["v"],
                    out["a"], out["energy"], plan.energy_every, *_law_args(law))
            if gear is not None:
                w, done = kernels.advance_gear(u, *gear, w, plan.dt,
                                               np.array(scheme.corrector), *args)
            else:
                w, done = kernels.advance_splitting(u, v, w, plan.dt, np.array(scheme.drift),
                                                    np.array(scheme.kick), *args)
            work += done
            row += rows
            _health(plan, tol, u, gear[0] if gear else v, out["energy"], row - 1)
            if progress:
                progress(row - 1, plan.samples)
        if stop in plan.snapshot_rows:
            out["snap_u"].append(u[:n].copy())
            out["snap_v"].append((gear[0] / plan.dt if gear else v)[:n].copy())
    return work


def _dop853(plan: Plan, law: ContactLaw, v_i: float, out: dict,
            progress: Progress | None, tol: float = np.inf) -> int:
    """scipy's DOP853 over the whole chain; samples from its dense output."""
    n = law.load.shape[0]
    a, q, upad = np.zeros(n + 1), np.zeros(n + 1), np.zeros(n + 1)
    kind, p, m, load, delta0, invd, coef, pcoef, radius = _law_args(law)

    def rhs(_t, y):
        upad[:n] = y[:n]
        kernels.accelerations(upad, n, a, q, kind, p, load, invd, coef, radius)
        return np.concatenate((y[n:], a[:n]))

    y0 = np.zeros(2 * n)
    y0[n] = v_i
    if plan.rtol is None:  # fixed steps: error control switched off, step capped at dt
        opts = dict(rtol=1e3, atol=1e3, first_step=plan.dt, max_step=plan.dt)
    else:
        opts = dict(rtol=plan.rtol, atol=DOP853_ATOL_REL * max(abs(v_i), 1e-300))
    solver = DOP853(rhs, 0.0, y0, plan.t_end * (1 + 1e-12), **opts)
    rec = np.asarray(plan.record, dtype=np.int64) - 1
    snaps = set(plan.snapshot_rows)
    y = y0
    for row in range(plan.samples + 1):
        t = row * plan.sample_dt
        while solver.t < t:
            solver.step()
            if solver.status == "failed":
                raise NumericalFailure(f"dop853 failed at t = {solver.t:g}: {solver.message}")
        if row > 0:
            y = solver.dense_output()(t)
        upad[:n] = y[:n]
        kernels.sample(upad, np.append(y[n:], 0.0), 1.0, row, rec, out["u"], out["v"],
                       out["a"], kind, p, load, invd, coef, radius)
        if row % plan.energy_every == 0:
            out["energy"][row // plan.energy_every] = chain.energy(y[:n], y[n:], law)
        if row in snaps:
            out["snap_u"].append(y[:n].copy())
            out["snap_v"].append(y[n:].copy())
        if row % CHUNK_ROWS == 0:
            _health(plan, tol, y[:n], y[n:], out["energy"], row)
            if progress:
                progress(row, plan.samples)
    return solver.nfev * n


CHUNK_STEPS = 20000  # steps per compiled call of a depth study: progress and Ctrl-C between
LATE = 1e-3  # a depth study's grain must start recording below 1e-3 of its peak (at rest)


def _following(scheme: Integrator, plan: Plan, law: ContactLaw, v_i: float, out: dict,
               progress: Progress | None, tol: float = np.inf) -> int:
    """A depth study: the window that follows the front, each grain in its own recording
    window (numerics/front_window.py); snapshots hold the integrated grains only."""
    n, win, rec_w = law.load.shape[0], plan.front, plan.recording
    u, v = np.zeros(n + 1), np.zeros(n + 1)
    v[0] = v_i
    rec = np.asarray(plan.record, dtype=np.int64) - 1
    start = np.asarray(rec_w.start, dtype=np.int64)
    every = np.asarray(rec_w.every, dtype=np.int64)
    rec_row = np.zeros(len(rec), dtype=np.int64)
    first = start == 0  # grains recorded from t = 0: the state at rest, the top's kick
    out["u"][0, first], out["v"][0, first], out["a"][0, first] = 0.0, v[rec[first]], 0.0
    rec_row[first] = 1
    kind, p, m, load, delta0, invd, coef, pcoef, radius = _law_args(law)
    out["energy"][0] = kernels.energy(u, v, 1.0, n, m, kind, p, load, delta0, invd, pcoef,
                                        radius)
    w, lo, step, work = min(1 + scheme.stages, n), 0, 0, 0
    drift, kick = np.array(scheme.drift), np.array(scheme.kick)
    for stop in sorted(set(plan.snapshot_rows) | {plan.steps}):
        while step < stop:
            k = min(CHUNK_STEPS, stop - step)
            w, lo, done = kernels.advance_following(
                u, v, w, lo, plan.dt, drift, kick, step, k, win.tol_u, win.tol_v,
                win.as_tuple(), rec, start, every, rec_row, out["u"], out["v"], out["a"],
                plan.energy_every, out["energy"], *_law_args(law))
            work += done
            step += k
            _health(plan, tol, u, v, out["energy"], step)
            if progress:
                progress(step, plan.steps)
        if stop in plan.snapshot_rows:
            k = plan.snapshot_rows.index(stop)
            out["snap_u"][k, lo:w], out["snap_v"][k, lo:w] = u[lo:w], v[lo:w]
    late = [j for j in np.flatnonzero(start > 0) if not (
        abs(out["u"][0, j]) <= LATE * np.nanmax(np.abs(out["u"][:, j]))
        and abs(out["v"][0, j]) <= LATE * np.nanmax(np.abs(out["v"][:, j])))]
    if late:
        raise NumericalFailure(f"grain {plan.record[late[0]]}: the pulse arrived before its "
                               "recording began (faster than the linear front estimate: "
                               "too strong an impulse for a depth study)")
    short = np.flatnonzero(rec_row < np.asarray(rec_w.needed))
    if len(short):
        raise NumericalFailure(f"grain {plan.record[short[0]]} left the integrated window "
                               f"before its recording ended ({rec_row[short[0]]} of "
                               f"{rec_w.needed[short[0]]} samples)")
    return work


def sample_times(plan: Plan) -> np.ndarray:
    """The recorded times: one column (rows) or, in a depth study, one per grain."""
    if plan.recording is None:
        return np.arange(plan.samples + 1) * plan.sample_dt
    r = np.arange(plan.recording.rows)[:, None]
    return (np.asarray(plan.recording.start) + r * np.asarray(plan.recording.every)) * plan.dt


@lru_cache(maxsize=1)
def _warm_up() -> None:
    """Load or compile every kernel on a 2-grain chain (once), so wall_s times the run alone."""
    for name in ("verlet", "gear"):
        plan = make_plan(Scene(N=2, integrator=name, t_end=1e-3, record=(1,), snapshots=()))
        _compiled(INTEGRATORS[name], plan, plan.law, 0.0, _buffers(plan), None)


def _buffers(plan: Plan) -> dict:
    rows, cols = plan.samples + 1, len(plan.record)
    if plan.recording is not None:  # each grain its own window: NaN until recorded
        rows = plan.recording.rows
        snaps = (len(plan.snapshot_rows), plan.scene.N)
        return dict(u=np.full((rows, cols), np.nan), v=np.full((rows, cols), np.nan),
                    a=np.full((rows, cols), np.nan), snap_u=np.full(snaps, np.nan),
                    snap_v=np.full(snaps, np.nan),
                    energy=np.zeros(plan.steps // plan.energy_every + 1))
    return dict(u=np.zeros((rows, cols)), v=np.zeros((rows, cols)), a=np.zeros((rows, cols)),
                energy=np.zeros(plan.samples // plan.energy_every + 1), snap_u=[], snap_v=[])


def simulate(planned: Scene | Plan, progress: Progress | None = None) -> Trajectory:
    """Integrate [HJK eq. 1] by a plan (a Scene is planned as a plain run); the result is
    bit-reproducible.

    Refuses (ValueError) a run beyond this machine's limits before it starts
    (numerics/budget.py); raises NumericalFailure when the integration fails.
    """
    budget.check_size(planned if isinstance(planned, Scene) else planned.scene)
    plan = make_plan(planned) if isinstance(planned, Scene) else planned
    scene, law = plan.scene, plan.law
    budget.check(scene, plan)
    _warm_up()
    scheme = INTEGRATORS[plan.integrator]
    out = _buffers(plan)
    start = time.perf_counter()
    if plan.front is not None:
        work = _following(scheme, plan, law, scene.v_i, out, progress, scene.energy_tol)
        evals = plan.steps * scheme.stages
    elif scheme.family == "dop853":
        work = _dop853(plan, law, scene.v_i, out, progress, scene.energy_tol)
        evals = work // scene.N
    else:
        work = _compiled(scheme, plan, law, scene.v_i, out, progress, scene.energy_tol)
        evals = plan.steps * scheme.stages
    wall = time.perf_counter() - start
    for key in ("u", "v", "a", "energy") if plan.recording is None else ("energy",):
        if not np.all(np.isfinite(out[key])):
            raise NumericalFailure(f"non-finite {key} in the {plan.integrator} run "
                                   f"(dt = {plan.dt:g} too large?)")
    snap_rows = np.asarray(plan.snapshot_rows, dtype=float)
    return Trajectory(
        scene=scene, plan=plan, t=sample_times(plan),
        grains=np.asarray(plan.record), u=out["u"], v=out["v"], a=out["a"],
        energy=out["energy"], energy_t=np.arange(len(out["energy"])) * plan.energy_dt,
        snapshot_t=snap_rows * plan.sample_dt,
        snapshot_u=np.asarray(out["snap_u"]).reshape(-1, scene.N),
        snapshot_v=np.asarray(out["snap_v"]).reshape(-1, scene.N),
        wall_s=wall, force_evals=int(evals), grain_updates=int(work),
    )
