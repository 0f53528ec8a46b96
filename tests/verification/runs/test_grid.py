"""verification/runs/grid.py: the one cached-grid runner of sweeps and depth studies; and
Ctrl-C during a depth grid acting at once (issue 18)."""

import _thread
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor

import pytest

from numerics.trajectory import NumericalFailure
from store.cache import Cache
from verification.measure.scaling import MIN_N
from verification.runs.depth_studies import studies
from verification.runs.grid import POLL_S, Point, run_grid

DEPTH_VI = 1e-3


def square(x: float) -> dict:
    if x < 0:
        raise NumericalFailure("negative   input:\n  refused")
    time.sleep(0.01 * (3 - x))  # the first points finish last
    return {"x": x, "x2": x * x}


def test_results_in_grid_order_cached_failures_not(tmp_path):
    cache = Cache(tmp_path)
    points = [Point({"x": x}, (x,)) for x in (0.0, 1.0, 2.0, -1.0)]
    seen = []
    out = run_grid("square", square, points, ThreadPoolExecutor(4), cache,
                   lambda done, total: seen.append((done, total)))
    assert [o.result.get("x2") for o in out] == [0.0, 1.0, 4.0, None]
    assert out[3].result == {"scene": {"x": -1.0}, "failed": "negative input: refused"}
    assert seen[0] == (0, 4) and seen[-1] == (4, 4) and len(seen) == 5
    assert len(list(tmp_path.glob("square-*.json"))) == 3  # the failure is not cached
    again = run_grid("square", square, points[:3], executor=None, cache=cache)
    assert all(o.cached for o in again) and [o.result for o in again] == [o.result for o in
                                                                             out[:3]]


class NeverDone:
    """An executor whose work never finishes; the first submission arms a Ctrl-C.

    The Ctrl-C is ``_thread.interrupt_main``: the interrupt as the main thread sees a SIGINT
    that landed on another thread (a progress bar's, a cluster client's), which does not wake
    a main thread blocked in ``future.result()``; only a main thread that wakes by itself
    acts on it.
    """

    def __init__(self, after_s: float):
        self.after_s, self.armed_at = after_s, None

    def submit(self, fn, *args):
        if self.armed_at is None:
            self.armed_at = time.perf_counter()
            threading.Timer(self.after_s, _thread.interrupt_main).start()
        return Future()


def test_ctrl_c_during_a_depth_grid_acts_within_a_second(tmp_path):
    executor = NeverDone(after_s=0.2)
    with pytest.raises(KeyboardInterrupt):
        studies([1.5, 2.0], DEPTH_VI, MIN_N * 2, executor=executor, cache=Cache(tmp_path))
    took = time.perf_counter() - executor.armed_at - executor.after_s
    assert took < 1.0, f"Ctrl-C acted {took:.2f} s after the signal (poll every {POLL_S} s)"
