"""A sweep with failed or signal-less grid points: every result kept, the points named,
exit 1 (issue 14, "Clean exits")."""

import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

from numerics.trajectory import NumericalFailure
from store.cache import Cache
from verification.runs import sweep as sweep_module
from verification.runs.sweep import JOB, failed_points, sweep


def test_a_failed_point_keeps_the_others_and_is_not_cached(tmp_path, monkeypatch):
    real = sweep_module.exponents_job

    def job(scene):
        if scene.p == 2.0:
            raise NumericalFailure("energy drift 0.5 beyond the tolerance")
        return real(scene)

    monkeypatch.setattr(sweep_module, "exponents_job", job)
    cache = Cache(tmp_path)
    results = sweep((1.5, 2.0), (0.1,), 300, executor=ThreadPoolExecutor(2), cache=cache)
    assert [r["scene"]["p"] for r in results] == [1.5, 2.0]
    assert results[0]["observables"] and "failed" not in results[0]
    assert results[1]["failed"] == "energy drift 0.5 beyond the tolerance"
    assert failed_points(results) == [{"p": 2.0, "v_i": 0.1,
                                       "reason": "energy drift 0.5 beyond the tolerance"}]
    assert len(list(tmp_path.glob(f"{JOB}-*.json"))) == 1  # only the point that ran


def test_cli_exits_1_naming_the_points_without_signal(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "granaudit", "sweep", "--p", "1.5:2:2", "--vi",
                           "0.1", "--N", "4", "--no-cache", "--json", "--workers", "1"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 1, proc.stderr
    doc = json.loads(proc.stdout)
    assert len(doc["results"]) == 2  # every result still written
    assert [f["p"] for f in doc["failed"]] == [1.5, 2.0]
    lines = proc.stderr.strip().splitlines()
    assert lines[0].startswith("granaudit sweep: failed: p = 1.5, v_i = 0.1: ")
    assert "usable points" in lines[0] and len(lines) == 2
