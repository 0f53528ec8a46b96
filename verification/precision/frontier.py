"""Defaults from the work-precision frontier: the table numerics/frontier.py reads.

From the integrator studies (verification/precision/integrator_study.py): per integrator and
ladder step, the worst err_traj over the studied scenes and the cost on the paper's scene; then, for
a few accuracies, the cheapest (integrator, step) meeting each, and the accuracy every
registered default step (numerics/integrators.py dt_factor) reaches.
"""

from __future__ import annotations

import datetime
import json
import math
import pathlib

from numerics.frontier import PATH, choose
from numerics.integrators import INTEGRATORS
from numerics.purpose import DEPTH_FIT
from store.atomic_file import write_text

ACCURACIES = (1e-3, 1e-4, 1e-5, 1e-6)  # the defaults reported: loose to tight
COST_SCENE = "paper"


def table(studies: list[dict], command: str) -> dict:
    """{"methods": {name: {"knob", "points": [{knob, err_traj, wall_s, ...}]}}, ...}."""
    methods = {}
    for name in dict.fromkeys(r["method"] for r in studies):
        rows = [r for r in studies if r["method"] == name]
        knobs = sorted({pt["knob"] for r in rows for pt in r["points"]}, reverse=True)
        points = []
        for knob in knobs:
            pts = {r["scene"]: pt for r in rows for pt in r["points"] if pt["knob"] == knob}
            if any("failed" in pt for pt in pts.values()) or len(pts) < len(rows):
                continue  # a step unstable on any studied scene is never offered
            cost = pts.get(COST_SCENE) or next(iter(pts.values()))
            worst = max(pts, key=lambda s: pts[s]["err_traj"])
            if rows[0]["knob"] == "dt_omega":  # the step actually run (commensurate, <= knob)
                knob = max(pt["dt_omega"] for pt in pts.values())
            points.append(dict(knob=knob, err_traj=pts[worst]["err_traj"], worst_scene=worst,
                               dt_omega=cost["dt_omega"], wall_s=cost["wall_s"],
                               force_evals=cost["force_evals"]))
        methods[name] = dict(knob=rows[0]["knob"], points=points)
    return dict(made_by=command, date=datetime.date.today().isoformat(),
                note="worst err_traj over the studied scenes per step; wall time and force "
                     f"evaluations on the {COST_SCENE!r} scene "
                     "(verification/precision/integrator_study.py)",
                scenes=sorted({r["scene"] for r in studies}), methods=methods)


def accuracy_at(points: list[dict], knob: float) -> float:
    """Worst err_traj at ``knob`` by log-log interpolation in the ladder, NaN outside it."""
    pts = sorted((p["knob"], p["err_traj"]) for p in points if p["err_traj"] > 0)
    for (k0, e0), (k1, e1) in zip(pts, pts[1:], strict=False):
        if k0 <= knob <= k1:
            s = math.log(knob / k0) / math.log(k1 / k0)
            return math.exp(math.log(e0) + s * math.log(e1 / e0))
    return next((e for k, e in pts if math.isclose(k, knob)), math.nan)


def defaults(tab: dict) -> dict:
    """The choice per accuracy, and the accuracy each registered default step reaches."""
    picks = {}
    for acc in ACCURACIES:
        try:
            c = choose(acc, table=tab)
            picks[f"{acc:g}"] = dict(method=c.method, knob=c.knob, value=c.value,
                                     predicted_err=c.predicted_err,
                                     predicted_wall_s=c.predicted_wall_s)
        except ValueError as exc:
            picks[f"{acc:g}"] = dict(method=None, reason=str(exc))
    registered = {}
    for name, entry in tab["methods"].items():
        if entry["knob"] == "dt_omega":
            dt_factor = INTEGRATORS[name].dt_factor
            registered[name] = dict(dt_omega=dt_factor,
                                    err_traj=accuracy_at(entry["points"], dt_factor))
    for name, scheme in INTEGRATORS.items():  # the exponent harness's own steps
        if DEPTH_FIT.name in scheme.steps and name in tab["methods"]:
            dt_omega = scheme.steps[DEPTH_FIT.name]
            registered[f"{name} (exponents harness)"] = dict(
                dt_omega=dt_omega, err_traj=accuracy_at(tab["methods"][name]["points"], dt_omega))
    return dict(by_accuracy=picks, registered_steps=registered,
                accuracy_default="none: without --accuracy each integrator runs at its "
                                 "registered step (numerics/integrators.py dt_factor)")


def write(tab: dict, path: pathlib.Path = PATH) -> pathlib.Path:
    write_text(pathlib.Path(path), json.dumps(tab, indent=1, sort_keys=True) + "\n")
    return pathlib.Path(path)
