"""What a planned run will cost, and the refusal of runs too big for this machine.

The estimate is made before anything is allocated or integrated, from the plan alone.
Limits: GRANAUDIT_MAX_SECONDS (default one hour) and GRANAUDIT_MAX_BYTES (default 8 GiB,
a third of this 24 GiB machine).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from numerics.integrators import INTEGRATORS
from numerics.plan import Plan
from numerics.scene import Scene

NS_PER_GRAIN_UPDATE = 10.0  # compiled kernels: 2-7 ns measured (benchmarks/chain_speed.py)
NS_PER_DOP853_UPDATE = 60.0  # scipy's DOP853: Python overhead per stage on top of numba
DOP853_STEPS_PER_RADIAN = 0.3  # adaptive steps per unit of omega_max t at rtol 1e-12
WINDOW_FACTOR = 2.0  # integrated width / W(deepest): mean 0.95 measured (N = 1e5, 1e6)
DEFAULT_SECONDS = 3600.0
DEFAULT_BYTES = 8 * 2**30


@dataclass(frozen=True)
class Estimate:
    seconds: float
    bytes: int


def width(scene: Scene, plan: Plan) -> float:
    """Grains integrated per stage, at most: N, or behind a trailing cut W at the deepest
    front plus the band ahead (WINDOW_FACTOR W there)."""
    front = plan.front
    if front is None or front.w0 <= 0:
        return float(scene.N)
    deepest = (plan.t_end / front.t1) ** (1 / front.expo)
    return min(float(scene.N), WINDOW_FACTOR * front.width(deepest))


def estimate(scene: Scene, plan: Plan) -> Estimate:
    """Upper estimate: every grain updated at every stage (the window only saves)."""
    scheme = INTEGRATORS[plan.integrator]
    if scheme.family == "dop853":
        steps = plan.t_end * plan.omega_max * DOP853_STEPS_PER_RADIAN
        seconds = steps * scheme.stages * scene.N * NS_PER_DOP853_UPDATE * 1e-9
    else:
        seconds = plan.steps * scheme.stages * width(scene, plan) * NS_PER_GRAIN_UPDATE * 1e-9
    rows = plan.recording.rows if plan.recording is not None else plan.samples + 1
    series = rows * len(plan.record) * 3 * 8
    snapshots = len(plan.snapshot_rows) * scene.N * 2 * 8
    return Estimate(seconds=seconds, bytes=int(series + snapshots + 16 * 8 * scene.N))


def _limit(name: str, default: float) -> float:
    text = os.environ.get(name)
    if text is None:
        return default
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{name} must be a number, got {text!r}") from None
    if not value > 0:
        raise ValueError(f"{name} must be > 0, got {text!r}")
    return value


BYTES_PER_GRAIN = 16 * 8  # the chain's own arrays (state, law, work), before any series


def check_size(scene: Scene) -> None:
    """Refuse a chain whose arrays alone exceed the memory limit, before planning it."""
    max_b = _limit("GRANAUDIT_MAX_BYTES", DEFAULT_BYTES)
    need = scene.N * BYTES_PER_GRAIN
    if need > max_b:
        raise ValueError(f"scene refused: N = {scene.N} grains need {need / 2**30:.3g} GiB for "
                         f"the chain alone, beyond the limit of {max_b / 2**30:.3g} GiB "
                         f"(GRANAUDIT_MAX_BYTES)")


def check(scene: Scene, plan: Plan) -> Estimate:
    """The estimate, or ValueError naming it when it exceeds this machine's limits."""
    est = estimate(scene, plan)
    max_s = _limit("GRANAUDIT_MAX_SECONDS", DEFAULT_SECONDS)
    max_b = _limit("GRANAUDIT_MAX_BYTES", DEFAULT_BYTES)
    if est.seconds > max_s:
        raise ValueError(f"scene refused: estimated {est.seconds:.3g} s ({plan.steps} steps x "
                         f"{scene.N} grains) exceeds the limit of {max_s:g} s "
                         f"(GRANAUDIT_MAX_SECONDS)")
    if est.bytes > max_b:
        raise ValueError(f"scene refused: estimated {est.bytes / 2**30:.3g} GiB of recorded "
                         f"series exceeds the limit of {max_b / 2**30:.3g} GiB "
                         f"(GRANAUDIT_MAX_BYTES)")
    return est
