"""`granaudit precision`: the quick study runs, its JSON contract, the diagrams, the
observed orders on the weak-impulse scene, and the common-grid machinery.  No timings are
asserted (design.md: timings live in benchmarks and reports, never in tests)."""

import dataclasses
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from granaudit.cli import main
from numerics.plan import commensurate_step
from numerics.planner import make_plan
from verification.precision.common_grid import common_grid, run_point
from verification.precision.integrator_study import SCENES
from verification.precision.speedup import wall_at
from verification.precision.trajectory_error import Reference, errors


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    """The --quick document and its output folder, computed once (~10 s), own cache."""
    folder = tmp_path_factory.mktemp("precision")
    proc = subprocess.run([sys.executable, "-m", "granaudit", "precision", "--quick",
                           "--repeat", "1", "--json", "--out", str(folder / "out")],
                          capture_output=True, text=True, timeout=300,
                          env={**os.environ, "GRANAUDIT_CACHE": str(folder / "cache")})
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout), folder / "out"


def test_json_contract(quick):
    doc, _ = quick
    assert {"studies", "speedup_vs_gear", "defaults"} <= set(doc)
    assert {r["scene"] for r in doc["studies"]} == {s.name for s in SCENES}
    for row in doc["studies"]:
        assert {"scene", "method", "order", "points", "observed_order", "reference"} <= set(row)
        for pt in row["points"]:
            if "failed" not in pt:
                assert {"dt", "wall_s", "force_evals", "err_traj", "err_obs", "err_exp"} <= set(pt)
    assert {r["method"] for r in doc["studies"]} == {"verlet", "forest_ruth", "pefrl", "gear",
                                                     "dop853"}
    assert doc["speedup_vs_gear"] is None or doc["speedup_vs_gear"] > 0
    assert doc["evaluators"] and doc["linear_vs_nonlinear"]


def test_diagrams_and_json_are_written(quick):
    _, out = quick
    for scene in [s.name for s in SCENES] + ["evaluators", "linear"]:
        for ext in ("png", "pdf"):
            assert (out / f"work_precision_{scene}.{ext}").stat().st_size > 1000
    assert json.loads((out / "precision.json").read_text())["studies"]
    assert not list(out.glob(".*"))  # no temporary file left behind


@pytest.mark.parametrize("method, tol", [
    ("verlet", 0.1),  # 3 points, error ~ dt^2 to within 1% (Verlet's expansion is even)
    ("pefrl", 0.3),  # coarsest step 0.5 is mildly pre-asymptotic: slope 4.02 measured
])
def test_observed_order_on_the_weak_impulse_scene(quick, method, tol):
    doc, _ = quick
    row = next(r for r in doc["studies"] if r["scene"] == "p4_weak" and r["method"] == method)
    assert abs(row["observed_order"] - row["order"]) < tol, row


def test_reference_is_converged_below_every_measured_error(quick):
    doc, _ = quick
    for row in doc["studies"]:
        ref = row["reference"]["err_traj_estimate"]
        finite = [pt["err_traj"] for pt in row["points"] if "failed" not in pt]
        assert ref < min(finite), row  # else the study would measure the reference


def test_bad_input_exits_2(tmp_path):
    assert main(["precision", "--repeat", "0"]) == 2
    afile = tmp_path / "f"
    afile.write_text("x")
    assert main(["precision", "--out", str(afile)]) == 2


def test_commensurate_steps_put_every_run_on_the_common_grid():
    grid = common_grid(SCENES[1], N=50)
    for knob in (1.3, 0.6, 0.11, 0.021):
        dt = commensurate_step(knob / grid.omega_max, grid.omega_max, grid.scene.t_end,
                               grid.K)
        plan = make_plan(dataclasses.replace(grid.scene, dt=dt))
        assert plan.samples % grid.K == 0 and dt <= knob / grid.omega_max * (1 + 1e-12)


def test_a_run_has_no_error_against_itself():
    grid = common_grid(SCENES[0], N=50)
    traj = run_point(grid, "verlet", 0.25)
    err = errors(traj, Reference.of(traj, grid.K), grid.K)
    assert all(v == 0.0 for v in err.values()), err


def test_wall_at_interpolates_inside_and_refuses_outside():
    row = dict(points=[dict(err_exp=1e-4, wall_s=1.0), dict(err_exp=1e-8, wall_s=10.0)])
    # log-log straight line between the two points: 1e-6 is half way in log, sqrt(10) s
    assert np.isclose(wall_at(row, 1e-6), math.sqrt(10.0), rtol=1e-12)
    assert math.isnan(wall_at(row, 1e-9))
    assert wall_at(row, 1e-2) == 1.0
