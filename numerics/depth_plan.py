"""The plan of a depth study: a long chain, integrated only where the leading pulse is.

Per recorded grain a recording window around the pulse's passage, a window of integrated
grains that follows the front at both ends (numerics/front_window.py), the step of the
integrator's "depth study" entry, and the linearized force [HJK eq. 3] where the impulse
is weak enough.  Rows of a depth study's plan are steps (sample_every = 1): snapshot_rows
and energy_every count steps; each grain has its own sample times.
"""

from __future__ import annotations

import math

from numerics import front_window
from numerics.chain import ContactLaw
from numerics.integrators import INTEGRATORS
from numerics.plan import (
    Plan,
    default_record,
    front_snapshots,
    front_time,
    omega_max,
    top_compression,
)
from numerics.purpose import DepthStudy
from numerics.scene import Scene

ENERGY_CHECKS = 1000  # energy over the integrated grains ~1000 times a run (O(N) each)
LINEAR_SAFETY = 4.0  # measured: the peaks move by 0.15-0.27 x the estimate (p = 1.5, 4, N = 4000)


def nonlinearity(scene: Scene, law: ContactLaw) -> float:
    """Relative size of the first neglected term of f(r) = (1 + r)^p - 1 against p r at
    the largest strain, r_top (the top contact holding all of m v_i^2/2):
    |binom(p, 2) r^2| / |p r| = |p - 1| r_top / 2 [HJK eq. 3]."""
    return abs(scene.p - 1) * top_compression(scene, law) / 2


def choose_model(scene: Scene, law: ContactLaw) -> tuple[ContactLaw, str, str]:
    """(law, model, why): linearized where |p - 1| r_top/2 <= accuracy/LINEAR_SAFETY."""
    size = nonlinearity(scene, law)
    if scene.accuracy is not None and size * LINEAR_SAFETY <= scene.accuracy:
        return law.linearized(), "linearized", (
            f"linearized force [HJK eq. 3]: nonlinearity |p-1| r_top/2 = {size:.2g} <= "
            f"accuracy {scene.accuracy:g}/{LINEAR_SAFETY:g}")
    why = ("nonlinear force [HJK eq. 1]" + (f": nonlinearity {size:.2g} > accuracy "
           f"{scene.accuracy:g}/{LINEAR_SAFETY:g}" if scene.accuracy is not None else
           " (no accuracy asked)"))
    return law, "nonlinear", why


def depth_record(scene: Scene, purpose: DepthStudy) -> tuple[int, ...]:
    if scene.record is not None:
        return scene.record
    top = purpose.deepest * scene.N
    return tuple(n for n in default_record(scene.N) if purpose.shallowest_grain <= n <= top)


def depth_study_plan(scene: Scene, purpose: DepthStudy) -> Plan:
    """The plan of a depth study of ``scene`` (numerics/purpose.DepthStudy)."""
    scheme = INTEGRATORS[scene.integrator]
    if scene.g == 0:
        raise ValueError("a depth study follows the linear front of the precompressed chain "
                         "[HJK eq. 3]; at g = 0 there is none: run the plain plan (its active "
                         "window, exact, follows the solitary wave)")
    if scheme.family != "splitting":
        raise ValueError(f"a depth study steps with a splitting scheme (verlet, forest_ruth, "
                         f"pefrl), got {scene.integrator!r}")
    law = ContactLaw.of(scene)
    w_max = omega_max(scene, law)
    law, model, model_why = choose_model(scene, law)
    record = depth_record(scene, purpose)
    if scene.dt is not None:
        dt, dt_why = scene.dt, f"dt = {scene.dt:g} as asked"
    else:
        factor = scheme.steps.get(purpose.name, scheme.dt_factor)
        dt, dt_why = factor / w_max, (f"dt = {factor:g}/omega_max, omega_max = {w_max:.4g} "
                                      f"({scheme.name} {purpose.name!r} step)")
    grains = front_window.grain_windows(scene, record, dt)
    last = max(grains.last_step(j) for j in range(len(record)))
    steps = last if scene.t_end is None else max(last, int(math.ceil(scene.t_end / dt)))
    t_end = steps * dt
    omega_1 = 2.0 * math.sqrt(float(law.load[0] * law.inv_delta0[0] * scene.p) / scene.m)
    window, why = front_window.choose(scene, t_end, scene.snapshots is not None, omega_1)
    behind = [n for j, n in enumerate(record) if grains.last_step(j) * dt >= window.passes(n)]
    if behind:
        window, why = front_window.choose(scene, math.inf, True, omega_1)
        why[-1] = (f"no trailing cut: recorded grain {behind[0]} would be frozen before its "
                   "recording ends")
    snaps = scene.snapshots or front_snapshots(scene, purpose.shallowest_grain,
                                               purpose.deepest * scene.N, purpose.snapshots)
    rows = tuple(sorted({min(steps, int(round(t / dt))) for t in snaps}))
    reasons = [f"purpose: {purpose.name}", model_why, dt_why,
               f"t_end = {t_end:.4g}: the last recorded grain's window ends ({steps} steps)",
               f"{len(record)} grains recorded, {grains.rows} samples each, while the leading "
               "pulse passes (from 6 pulse times before its estimated arrival to 8 after)",
               "snapshots of the integrated grains only (NaN elsewhere)", *why]
    return Plan(
        integrator=scheme.name, dt=dt, steps=steps, sample_every=1, samples=steps,
        energy_every=max(1, steps // ENERGY_CHECKS), t_end=t_end, record=record,
        snapshots=tuple(snaps), snapshot_rows=rows, window=True, omega_max=w_max,
        t_front_deepest=front_time(scene, record[-1]), rtol=None, purpose=purpose.name,
        reasons=tuple(reasons), scene=scene, law=law, front=window, recording=grains,
        model=model,
    )
