"""The planner: the smallest run that answers a scene, and why (design.md, "Model only what
a scene needs").

The plan is made for a purpose (numerics/purpose.py: a plain run, a depth fit, a
work-precision point, a depth study in numerics/depth_plan.py) from the time scales of
numerics/plan.py; the steps come from the integrator registry (numerics/integrators.py),
or from the measured frontier (numerics/frontier.py) when the scene asks for an accuracy.
"""

from __future__ import annotations

from numerics import budget
from numerics.chain import ABSOLUTE, ContactLaw
from numerics.depth_plan import depth_study_plan
from numerics.integrators import INTEGRATORS, Integrator
from numerics.plan import (
    ENERGY_EVERY,
    PASS_FACTOR,
    SAMPLES_PER_FAST_PERIOD,
    SNAPSHOTS,
    Plan,
    absolute_reason,
    commensurate_step,
    default_record,
    front_snapshots,
    front_time,
    omega_max,
    sampling,
)
from numerics.purpose import RUN, DepthFit, DepthStudy, Purpose, WorkPrecisionPoint
from numerics.scene import Scene


def frontier_choice(scene: Scene):
    """The frontier's (integrator, step) for ``scene.accuracy`` (numerics/frontier.py);
    None without an accuracy, or when integrator and dt are both given (they win)."""
    if scene.accuracy is None or (scene.integrator != "auto" and scene.dt is not None):
        return None
    if scene.g == 0:
        raise ValueError("accuracy at g = 0 is refused: the frontier (numerics/frontier.json) "
                         "was measured on the precompressed chain, and at g = 0 the force is "
                         "only C^1 at touching (the schemes' orders drop): give dt instead")
    from numerics.frontier import choose

    return choose(scene.accuracy, None if scene.integrator == "auto" else scene.integrator)


def choose_record(scene: Scene, purpose: Purpose) -> tuple[int, ...]:
    """The scene's grains, else geometric in depth (down to ``deepest`` N for a depth fit)."""
    if scene.record is not None:
        return scene.record
    if isinstance(purpose, DepthFit):
        return tuple(n for n in default_record(scene.N) if n <= purpose.deepest * scene.N)
    return default_record(scene.N)


def choose_snapshots(scene: Scene, purpose: Purpose, t_end: float) -> tuple[float, ...]:
    """The scene's times, else geometric between the front's arrivals (depth fit), else
    SNAPSHOTS evenly spaced up to the front's arrival at the wall (or t_end)."""
    if scene.snapshots is not None:
        return scene.snapshots
    if isinstance(purpose, DepthFit):
        return front_snapshots(scene, scene.N * purpose.shallowest_fraction,
                               purpose.deepest * scene.N, purpose.snapshots)
    last = min(front_time(scene, scene.N), t_end)
    return tuple(last * k / SNAPSHOTS for k in range(1, SNAPSHOTS + 1))


def choose_step(scene: Scene, purpose: Purpose, scheme: Integrator, choice, w_max: float,
                t_end: float) -> tuple[float, list[str]]:
    """dt and why: as asked, the frontier's, the purpose's registered step, or the
    work-precision knob shrunk onto the common grid."""
    if scene.dt is not None:
        return scene.dt, [f"dt = {scene.dt:g} as asked"]
    if choice is not None and choice.knob == "dt_omega":
        return choice.value / w_max, [f"dt = {choice.value:.4g}/omega_max, omega_max = "
                                      f"{w_max:.4g} (from the frontier)"]
    if isinstance(purpose, WorkPrecisionPoint) and scheme.family != "dop853":
        dt = commensurate_step(purpose.knob / w_max, w_max, t_end, purpose.K)
        return dt, [f"dt = {dt:g}: dt omega_max = {purpose.knob:g} shrunk onto "
                    f"{purpose.K} common intervals ({purpose.name})"]
    which = purpose.name if choice is None and purpose.name in scheme.steps else "run"
    factor = scheme.steps[which]
    label = "default" if which == "run" else f"{which!r} step"
    return factor / w_max, [f"dt = {factor:g}/omega_max, omega_max = 2 sqrt(mu_max/m) = "
                            f"{w_max:.4g} ({scheme.name} {label})"]


def choose_rtol(scene: Scene, purpose: Purpose, scheme: Integrator, choice) -> float | None:
    """dop853's adaptive tolerance (None: fixed steps, or not dop853)."""
    if scheme.family != "dop853" or scene.dt is not None:
        return None
    if choice is not None and choice.knob == "rtol":
        return choice.value
    return purpose.knob if isinstance(purpose, WorkPrecisionPoint) else scheme.rtol


def make_plan(scene: Scene, purpose: Purpose = RUN) -> Plan:
    """Choose dt, end time, sampling, recorded grains and window for ``scene`` used for
    ``purpose`` (numerics/purpose.py); what the scene gives explicitly wins.  A chain
    whose arrays alone exceed the memory limit is refused first (numerics/budget.py)."""
    budget.check_size(scene)
    if isinstance(purpose, DepthStudy):
        return depth_study_plan(scene, purpose)
    law = ContactLaw.of(scene)
    choice = frontier_choice(scene)
    scheme = INTEGRATORS[choice.method if choice else scene.integrator]
    record = choose_record(scene, purpose)
    w_max = omega_max(scene, law)
    reasons = [choice.reason] if choice else []
    if law.kind == ABSOLUTE:
        reasons.append(absolute_reason(scene, law, w_max))
    if purpose.name != RUN.name:
        reasons.append(f"purpose: {purpose.name}")
    t_front = front_time(scene, record[-1])
    if isinstance(purpose, WorkPrecisionPoint) and scene.t_end is None:
        raise ValueError("a work-precision point needs the scene's t_end (its common grid)")
    t_end = scene.t_end if scene.t_end is not None else (1 + PASS_FACTOR) * t_front
    dt, why = choose_step(scene, purpose, scheme, choice, w_max, t_end)
    reasons += why
    if scene.dt is not None and dt * w_max >= 2.0 and scheme.family != "dop853":
        reasons.append(f"warning: dt omega_max = {dt * w_max:.3g} >= 2, beyond the linear "
                       "stability limit of explicit schemes")
    if scene.t_end is not None:
        reasons.append(f"t_end = {t_end:g} as asked")
    else:
        reasons.append(f"t_end = {1 + PASS_FACTOR:g} t_front(grain {record[-1]}) = {t_end:.4g}: "
                       "the leading pulse has passed the deepest recorded grain")
    every, samples = sampling(dt, w_max, t_end)
    steps = samples * every
    if scene.t_end is not None:  # end exactly at the asked time: shrink dt by < 1 sample
        dt = t_end / steps
        reasons.append(f"dt adjusted to {dt:.6g} so that {steps} steps end at t_end exactly")
    reasons.append(f"{steps} steps, a sample every {every} steps "
                   f"({SAMPLES_PER_FAST_PERIOD} per fastest period)")
    snaps = choose_snapshots(scene, purpose, t_end)
    rows = tuple(sorted({min(samples, int(round(t / (dt * every)))) for t in snaps}))
    window = scene.window and scheme.family != "dop853"
    reasons.append("active window: only grains the front has reached are integrated"
                   if window else "all grains integrated at every step")
    return Plan(
        integrator=scheme.name, dt=dt, steps=steps, sample_every=every, samples=samples,
        energy_every=ENERGY_EVERY, t_end=steps * dt, record=tuple(record), snapshots=snaps,
        snapshot_rows=rows, window=window, omega_max=w_max, t_front_deepest=t_front,
        rtol=choose_rtol(scene, purpose, scheme, choice), purpose=purpose.name,
        reasons=tuple(reasons), scene=scene, law=law,
    )
