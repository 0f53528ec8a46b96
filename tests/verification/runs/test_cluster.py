"""A sweep on a dask.distributed cluster (verification/runs/cluster.py, ``--scheduler``): the same
JSON as the process pool's, timings aside; refusals are one line and exit 2."""

import importlib
import json
import os
import sys
from concurrent.futures import BrokenExecutor
from concurrent.futures.process import BrokenProcessPool
from types import SimpleNamespace

import dask
import distributed  # the cluster extra is in the test extra: CI has it
import pytest

from granaudit.cli import main
from verification.runs import cluster
from verification.runs.cluster import check_workers, cluster_executor

GRID = ["--p", "1.5:2:2", "--vi", "0.1", "--N", "300", "--no-cache", "--json"]


@pytest.fixture(scope="module")
def address():
    """A one-worker cluster in this process, reached over tcp like a remote one."""
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  protocol="tcp", dashboard_address=":0") as local:
        yield local.scheduler_address


def without_timings(doc):
    if isinstance(doc, dict):
        return {k: without_timings(v) for k, v in doc.items() if k != "wall_s"}
    if isinstance(doc, list):
        return [without_timings(v) for v in doc]
    return doc


def sweep_json(capsys, *extra) -> dict:
    assert main(["sweep", *GRID, *extra]) == 0
    return json.loads(capsys.readouterr().out)


def test_cluster_sweep_json_is_the_process_pools(address, capsys):
    on_cluster = sweep_json(capsys, "--scheduler", address)
    local = sweep_json(capsys, "--workers", "1")
    assert [r["scene"]["p"] for r in on_cluster["results"]] == [1.5, 2.0]
    assert without_timings(on_cluster) == without_timings(local)


def test_workers_on_other_code_are_refused(address, monkeypatch):
    monkeypatch.setattr(cluster, "code_version", lambda: "not-this-code")
    with pytest.raises(ValueError, match="other granaudit code"), cluster_executor(address):
        pass


def test_a_cluster_without_workers_is_refused():
    with pytest.raises(ValueError, match="has no workers: start one with `dask worker"):
        check_workers({}, "tcp://host:8786")


def one_line_exit_2(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    return err


def test_without_dask_the_option_says_how_to_get_it(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed fails
    for command in ("sweep", "report"):
        extra = ["--out", "unused"] if command == "report" else GRID
        err = one_line_exit_2(capsys, [command, *extra, "--scheduler", "tcp://host:8786"])
        assert "pip install -e '.[cluster]'" in err


def test_no_scheduler_at_the_address(monkeypatch, capsys):
    monkeypatch.setattr(cluster, "CONNECT_TIMEOUT_S", 1)  # nothing listens on port 1: no wait
    err = one_line_exit_2(capsys, ["sweep", *GRID, "--scheduler", "tcp://127.0.0.1:1"])
    assert "no dask scheduler answers at tcp://127.0.0.1:1" in err


def test_a_malformed_address_is_named(capsys):
    err = one_line_exit_2(capsys, ["sweep", *GRID, "--scheduler", "garbage"])
    assert "--scheduler 'garbage'" in err and "port" in err


def test_workers_and_scheduler_exclude_each_other(capsys):
    err = one_line_exit_2(capsys, ["sweep", *GRID, "--workers", "2", "--scheduler", "x:1"])
    assert "exclude each other" in err


def test_audit_takes_a_scheduler_only_for_its_numerics(capsys):
    err = one_line_exit_2(capsys, ["audit", "--scheduler", "tcp://host:8786"])
    assert "say where --numerics simulates" in err


@pytest.mark.slow
def test_report_on_a_cluster_of_processes_writes_the_same_data(tmp_path, capsys):
    """The report's sweep and jobs on worker processes: every data table as the local pool's
    (stage_times.csv aside: timings)."""
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as local:
        where = {"cluster": ["--scheduler", local.scheduler_address], "pool": ["--workers", "2"]}
        for name, extra in where.items():
            argv = ["report", "--quick", "--no-pdf", "--no-cache", "--json",
                    "--out", str(tmp_path / name), *extra]
            assert main(argv) == 0
            capsys.readouterr()
    tables = sorted(p.name for p in (tmp_path / "pool" / "data").glob("*.csv"))
    assert "regime_map.csv" in tables and "exponent_table.csv" in tables
    for table in set(tables) - {"stage_times.csv"}:
        pair = [(tmp_path / name / "data" / table).read_text() for name in where]
        assert pair[0] == pair[1], table


def lose_the_worker():
    """What dask raises once a task's workers have died ``allowed-failures`` times."""
    raise distributed.KilledWorker("exponents_job-0", SimpleNamespace(address="tcp://gone:1"), 3)


def die():
    os._exit(1)  # the worker process dies under its task, as when it runs out of memory


def test_a_lost_worker_breaks_the_executor_as_a_process_pool_would(address):
    with pytest.raises(BrokenExecutor, match="lost the run: KilledWorker"), \
            cluster_executor(address) as executor:
        executor.submit(lose_the_worker).result()


@pytest.mark.slow
def test_a_worker_process_that_dies_ends_the_run_as_broken():
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), \
            distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                     dashboard_address=":0") as local, \
            pytest.raises(BrokenExecutor, match="KilledWorker"), \
            cluster_executor(local.scheduler_address) as executor:
        executor.submit(die).result()


def test_a_broken_executor_is_one_line_and_exit_1(monkeypatch, capsys):
    def broken(*args, **kwargs):
        raise BrokenProcessPool("a worker process died")

    monkeypatch.setattr(importlib.import_module("granaudit.commands.sweep"), "sweep_scenes",
                        broken)
    assert main(["sweep", *GRID]) == 1
    err = capsys.readouterr().err  # after the progress bar's (transient) blank line
    assert err.strip().splitlines() == ["granaudit sweep: failed: a worker process died"]
