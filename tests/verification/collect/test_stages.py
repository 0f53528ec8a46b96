"""The report's stage runner (verification/collect/stages.py) and provenance (provenance.py)."""

import pytest

from store.cache import Cache
from verification.collect.provenance import PACKAGES, provenance
from verification.collect.stages import Stages, background


def test_a_stage_runs_once_then_reads_the_cache(tmp_path):
    calls, ticks = [], []
    stages = Stages(Cache(tmp_path), lambda *a: ticks.append(a), Cache(tmp_path))
    fn = lambda: calls.append(1) or {"x": 1.5}  # noqa: E731
    assert stages.run("demo", fn, n=3) == {"x": 1.5}
    assert stages.timings["demo"][1] is False
    assert stages.run("demo", fn, n=3) == {"x": 1.5}
    assert stages.timings["demo"][1] is True and len(calls) == 1
    stages.run("demo", fn, n=4)  # another key computes again
    assert len(calls) == 2
    assert ticks[:2] == [("demo", 0, 1), ("demo", 1, 1)]


def test_without_a_cache_every_run_computes(tmp_path):
    calls = []
    stages = Stages(None, None, Cache(tmp_path))
    for _ in range(2):
        stages.run("demo", lambda: calls.append(1) or 1)
    assert len(calls) == 2


def test_background_returns_or_reraises_in_the_caller():
    assert background(lambda a, b: a + b, 2, 3)() == 5

    def boom():
        raise KeyError("inside")

    with pytest.raises(KeyError, match="inside"):
        background(boom)()


def test_provenance_names_versions_and_settings():
    doc = provenance({"quick": True})
    assert set(doc["packages"]) == set(PACKAGES) and doc["settings"] == {"quick": True}
    assert doc["code_version"] and doc["machine"]["hostname_hidden"]
