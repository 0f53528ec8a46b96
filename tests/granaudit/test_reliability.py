"""Reliability (issue 8): bad input, numerical failure, interruption, concurrency,
reproducibility.  Every command keeps the contract: exit 0, 1 (a check failed, said so)
or 2 (bad input, one line), never a traceback, never a half-written file."""

import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from granaudit.cli import main
from store.cache import Cache
from verification.runs.sweep import JOB

NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-10**30, 10**30).map(str),
    st.sampled_from(["nan", "-inf", "inf", "0", "-0", "1e308", "1e-320", "", " ", "1,2",
                     "0x10", "1_000", "one", "--", "2:1:0", "1:2:3", "1e999"]),
    st.text(max_size=8),
)
FLAGS = {
    "simulate": ["--p", "--vi", "--N", "--dt", "--t-end", "--record", "--integrator"],
    "exponents": ["--p", "--vi", "--N"],
    "sweep": ["--p", "--vi", "--N", "--workers"],
    "check-formula": ["--p", "--vi", "--N"],
    "spectrum": ["--p", "--N", "--modes"],
}


def calls():
    @st.composite
    def build(draw):
        command = draw(st.sampled_from(sorted(FLAGS)))
        flags = draw(st.lists(st.sampled_from(FLAGS[command]), max_size=3, unique=True))
        argv = [command]
        if command == "check-formula":
            argv += [draw(st.sampled_from(["-(1-1/p)/4", "__import__('os')", "p**", "1/p"])),
                     "--observable", draw(st.sampled_from(["A_max", "v_max", "X"]))]
        for flag in flags:
            argv += [flag, draw(NUMBERS)]
        return argv
    return build()


@settings(max_examples=80, deadline=None, suppress_health_check=list(HealthCheck))
@given(argv=calls())
def test_generated_command_lines_keep_the_contract(argv, tmp_path_factory, monkeypatch, capsys):
    """In-process, so any exception escaping main fails the test with its traceback."""
    out = tmp_path_factory.mktemp("out")
    monkeypatch.setenv("GRANAUDIT_MAX_SECONDS", "0.5")  # anything bigger is refused (exit 2)
    monkeypatch.setenv("GRANAUDIT_CACHE", str(out / "cache"))
    if argv[0] == "simulate":
        argv = [*argv, "--out", str(out / "run.npz")]
    if argv[0] in ("sweep", "check-formula"):
        argv = [*argv, "--no-cache"]
    capsys.readouterr()
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own exits (usage errors, --help)
        code = exc.code
    stdout, stderr = capsys.readouterr()
    assert code in (0, 1, 2), (argv, code, stderr[-2000:])
    if code == 2:
        assert len(stderr.strip().splitlines()) == 1, (argv, stderr)
    if code == 1:
        assert "failed" in stderr or "disagrees" in stdout, (argv, stderr)
    leftovers = [p.name for p in out.rglob("*") if ".tmp" in p.name]
    assert not leftovers, leftovers
    if (out / "run.npz").exists():
        assert code == 0 and "u" in np.load(out / "run.npz")


def test_unstable_time_step_is_a_failed_check_not_a_number(capsys):
    assert main(["simulate", "--N", "100", "--dt", "0.05", "--json"]) == 1
    captured = capsys.readouterr()
    assert captured.out == "" and "energy drift" in captured.err


def test_a_fit_without_signal_is_a_failed_check_with_its_reason(capsys):
    assert main(["exponents", "--N", "4", "--json"]) == 1  # 2 grains in the fit range
    captured = capsys.readouterr()
    doc = json.loads(captured.out)
    assert doc["observables"]["A_max"]["exponent"] is None  # never a number
    assert "usable points" in captured.err


def test_too_big_a_scene_is_refused_with_its_estimate(capsys):
    assert main(["simulate", "--N", "1000000000"]) == 2
    assert "GiB" in capsys.readouterr().err
    assert main(["simulate", "--N", "50000000"]) == 2
    assert "estimated" in capsys.readouterr().err


def sweep_cmd(cache, *extra, grid="1:2:6", N=600):
    return [sys.executable, "-m", "granaudit", "sweep", "--p", grid, "--vi", "0.1",
            "--N", str(N), "--cache-dir", str(cache), "--json", *extra]


def entries(cache):
    return sorted(cache.glob(f"{JOB}-*.json"))


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_interrupted_sweep_leaves_a_consistent_cache_and_a_rerun_reuses_it(tmp_path, sig):
    # long enough that the signal lands mid-sweep (16 points at N = 3000: ~8 s)
    count, N = 16, 3000
    grid = f"1:3:{count}"
    # SIGINT as a terminal gives it: a shell that starts the tests in the background hands
    # them SIGINT ignored, which the sweep would inherit and finish through (the test skipped)
    proc = subprocess.Popen(sweep_cmd(tmp_path, "--workers", "2", grid=grid, N=N),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    while not entries(tmp_path) and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.2)
    assert entries(tmp_path), "no grid point finished in time"
    if sig == signal.SIGINT:  # Ctrl-C reaches the whole foreground process group
        os.killpg(proc.pid, sig)
    else:
        proc.send_signal(sig)
    out, err = proc.communicate(timeout=120)
    if out:
        pytest.skip("the sweep finished before the signal arrived")
    assert proc.returncode == 130 and b"Traceback" not in err, err.decode()[-2000:]
    done = entries(tmp_path)
    assert not [p for p in tmp_path.iterdir() if p.suffix == ".tmp"]
    assert all(Cache.intact(path) for path in done)  # every entry left is whole
    stamps = {p: p.stat().st_mtime_ns for p in done}
    rerun = subprocess.run(sweep_cmd(tmp_path, grid=grid, N=N), capture_output=True,
                           timeout=300)
    assert rerun.returncode == 0
    assert all(p.stat().st_mtime_ns == t for p, t in stamps.items())  # reused, not redone
    assert len(entries(tmp_path)) == count


def strip_timings(doc):
    if isinstance(doc, dict):
        return {k: strip_timings(v) for k, v in doc.items()
                if k not in ("wall_s", "ns_per_contact_step", "seconds")}
    if isinstance(doc, list):
        return [strip_timings(v) for v in doc]
    return doc


@pytest.mark.slow
def test_two_sweeps_sharing_one_cache_corrupt_nothing(tmp_path):
    procs = [subprocess.Popen(sweep_cmd(tmp_path, "--workers", "1"), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE) for _ in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], [o[1].decode()[-800:] for o in outs]
    docs = [strip_timings(json.loads(o[0])) for o in outs]
    assert docs[0] == docs[1]
    assert entries(tmp_path) and all(Cache.intact(path) for path in entries(tmp_path))


@pytest.mark.slow
def test_sweep_json_is_bit_identical_for_one_and_two_workers(tmp_path):
    one = subprocess.run(sweep_cmd(tmp_path / "a", "--workers", "1", "--no-cache"),
                         capture_output=True, timeout=300)
    two = subprocess.run(sweep_cmd(tmp_path / "b", "--workers", "2", "--no-cache"),
                         capture_output=True, timeout=300)
    assert one.returncode == two.returncode == 0
    a, b = json.loads(one.stdout), json.loads(two.stdout)
    assert strip_timings(a) == strip_timings(b)
    assert any(math.isfinite(r["observables"]["A_max"]["exponent"]) for r in a["results"])
