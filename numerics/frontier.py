"""The work-precision frontier as data: the cheapest (integrator, step) for an accuracy.

``frontier.json`` beside this file is written by ``granaudit precision --write-frontier``
(verification/precision/frontier.py) from the integrator studies of
verification/precision/integrator_study.py; it records the command and the date.  Per
integrator it holds the ladder of steps
(dt omega_max; rtol for dop853) with the worst err_traj over the studied scenes (the
paper's, p = 4 at v_i = 1e-3, p = 3/2 at v_i = 1 where contacts open) and the wall time
on the paper's scene.

Accuracy means err_traj: max |u - u_ref| over the recorded grains and times and the
snapshots, divided by max |u_ref|.  A step is chosen where the log-log interpolation of
the worst error meets accuracy/SAFETY, never outside the measured ladder.
"""

from __future__ import annotations

import json
import math
import pathlib
from dataclasses import dataclass
from functools import lru_cache

PATH = pathlib.Path(__file__).with_name("frontier.json")
SAFETY = 2.0  # aim at half the asked error: scenes not studied may sit a little worse


@dataclass(frozen=True)
class Choice:
    """A method and its knob (dt omega_max, or rtol for dop853), with what it should give."""

    method: str
    knob: str  # "dt_omega" or "rtol"
    value: float
    predicted_err: float
    predicted_wall_s: float  # on the paper's scene, this machine at the study's date
    reason: str


@lru_cache(maxsize=4)
def load(path: str = str(PATH)) -> dict:
    """The frontier table; ValueError when it is missing or unreadable."""
    try:
        return json.loads(pathlib.Path(path).read_text())
    except (OSError, ValueError) as exc:
        raise ValueError(f"no frontier table at {path} ({exc}); run "
                         "`granaudit precision --write-frontier`") from None


def _loglog(x: float, x0: float, x1: float, y0: float, y1: float) -> float:
    s = (math.log(x) - math.log(x0)) / (math.log(x1) - math.log(x0))
    return math.exp(math.log(y0) + s * (math.log(y1) - math.log(y0)))


def step_for(points: list[dict], target: float) -> tuple[float, float, float] | None:
    """(knob, err, wall) of the coarsest step whose interpolated error meets ``target``.

    ``points`` are sorted coarse to fine (descending knob); None if even the finest fails.
    """
    pts = [p for p in points if p.get("err_traj") is not None and p["err_traj"] > 0]
    pts.sort(key=lambda p: -p["knob"])
    for i, p in enumerate(pts):
        if p["err_traj"] <= target:
            if i == 0:
                return p["knob"], p["err_traj"], p["wall_s"]
            c = pts[i - 1]  # the coarser step fails: meet the target in between
            s = math.log(target / p["err_traj"]) / math.log(c["err_traj"] / p["err_traj"])
            knob = math.exp(math.log(p["knob"]) + s * math.log(c["knob"] / p["knob"]))
            return knob, target, _loglog(knob, p["knob"], c["knob"], p["wall_s"], c["wall_s"])
    return None


def choose(accuracy: float, method: str | None = None, table: dict | None = None) -> Choice:
    """The cheapest measured (method, knob) whose worst error meets accuracy/SAFETY.

    ``method`` restricts the choice to one integrator (an explicitly named one wins).
    """
    table = table or load()
    target = accuracy / SAFETY
    names = [method] if method else list(table["methods"])
    options = {}
    for name in names:
        entry = table["methods"].get(name)
        if entry is None:
            raise ValueError(f"the frontier table has no integrator {name!r}")
        hit = step_for(entry["points"], target)
        if hit is not None:
            options[name] = (entry["knob"], *hit)
    if not options:
        raise ValueError(f"accuracy {accuracy:g} is beyond the measured frontier of "
                         f"{', '.join(names)} (numerics/frontier.json)")
    best = min(options, key=lambda n: options[n][3])
    knob, value, err, wall = options[best]
    others = ", ".join(f"{n} {o[3]:.2g} s" for n, o in sorted(options.items()) if n != best)
    reason = (f"accuracy {accuracy:g} asked: {best} at {knob} = {value:.4g}, worst err_traj "
              f"{err:.2g} <= accuracy/{SAFETY:g} over the studied scenes, est. {wall:.2g} s on "
              f"the paper's scene (frontier {table.get('date', '?')}"
              + (f"; others: {others})" if others else ")"))
    return Choice(best, knob, value, err, wall, reason)
