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
from numerics.plan import Plan, make_plan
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
    energy above equilibrium, and the cost of the run."""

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
    r = chain.strains(uu) * law.inv_delta0
    stiff = law.load * law.inv_delta0 * law.p * np.maximum(1 + r, 0.0) ** (law.p - 1)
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
    out["energy"][0] = kernels.energy(u, v, 1.0, n, m, p, load, delta0, invd, pcoef, radius)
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


@lru_cache(maxsize=1)
def _warm_up() -> None:
    """Load or compile every kernel on a 2-grain chain (once), so wall_s times the run alone."""
    for name in ("verlet", "gear"):
        tiny = Scene(N=2, integrator=name, t_end=1e-3, record=(1,), snapshots=())
        _compiled(INTEGRATORS[name], make_plan(tiny), ContactLaw.of(tiny), 0.0,
                  _buffers(make_plan(tiny)), None)


def _buffers(plan: Plan) -> dict:
    rows, cols = plan.samples + 1, len(plan.record)
    return dict(u=np.zeros((rows, cols)), v=np.zeros((rows, cols)), a=np.zeros((rows, cols)),
                energy=np.zeros(plan.samples // plan.energy_every + 1), snap_u=[], snap_v=[])


def simulate(scene: Scene, progress: Progress | None = None) -> Trajectory:
    """Integrate [HJK eq. 1] for ``scene`` by its plan; the result is bit-reproducible.

    Refuses (ValueError) a run beyond this machine's limits before it starts
    (numerics/budget.py); raises NumericalFailure when the integration fails.
    """
    budget.check_size(scene)
    plan = make_plan(scene)
    budget.check(scene, plan)
    _warm_up()
    law = ContactLaw.of(scene)
    scheme = INTEGRATORS[plan.integrator]
    out = _buffers(plan)
    rows = plan.samples + 1
    start = time.perf_counter()
    if scheme.family == "dop853":
        work = _dop853(plan, law, scene.v_i, out, progress, scene.energy_tol)
        evals = work // scene.N
    else:
        work = _compiled(scheme, plan, law, scene.v_i, out, progress, scene.energy_tol)
        evals = plan.steps * scheme.stages
    wall = time.perf_counter() - start
    for key in ("u", "v", "a", "energy"):
        if not np.all(np.isfinite(out[key])):
            raise NumericalFailure(f"non-finite {key} in the {plan.integrator} run "
                                   f"(dt = {plan.dt:g} too large?)")
    snap_rows = np.asarray(plan.snapshot_rows, dtype=float)
    return Trajectory(
        scene=scene, plan=plan, t=np.arange(rows) * plan.sample_dt,
        grains=np.asarray(plan.record), u=out["u"], v=out["v"], a=out["a"],
        energy=out["energy"], energy_t=np.arange(len(out["energy"])) * plan.energy_dt,
        snapshot_t=snap_rows * plan.sample_dt,
        snapshot_u=np.array(out["snap_u"]).reshape(-1, scene.N),
        snapshot_v=np.array(out["snap_v"]).reshape(-1, scene.N),
        wall_s=wall, force_evals=int(evals), grain_updates=int(work),
    )
