"""The report's stage runner: named stages through the cache, timed, with progress; and a
background thread that can be joined with Ctrl-C still reaching the caller."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from store.cache import Cache, json_safe

Progress = Callable[[str, int, int], None]


class Stages:
    """Runs named stages through the cache, recording wall time and whether it was cached."""

    def __init__(self, cache: Cache | None, progress: Progress | None, point_cache: Cache):
        self.cache, self.progress, self.timings = cache, progress, {}
        self.point_cache = point_cache  # the sweep's per-scene cache (temporary without cache)
        self.lock = threading.Lock()

    def tick(self, stage: str, done: int, total: int) -> None:
        if self.progress:
            with self.lock:
                self.progress(stage, done, total)

    def run(self, stage: str, fn: Callable[[], object], **key):
        start = time.perf_counter()
        self.tick(stage, 0, 1)
        def compute():
            return json_safe(fn())

        value, cached = (self.cache.get_or_compute(f"report-{stage}", compute, **key)
                         if self.cache else (compute(), False))
        self.timings[stage] = [time.perf_counter() - start, cached]
        self.tick(stage, 1, 1)
        return value


def background(fn, *args):
    """Run ``fn(*args)`` in a thread; returns a callable that joins and returns (or raises)."""
    outcome: dict = {}

    def target():
        try:
            outcome["value"] = fn(*args)
        except BaseException as exc:  # re-raised in the caller's thread
            outcome["error"] = exc

    thread = threading.Thread(target=target, daemon=True)
    thread.start()

    def join():
        while thread.is_alive():  # in steps, so that Ctrl-C reaches this thread
            thread.join(0.2)
        if "error" in outcome:
            raise outcome["error"]
        return outcome["value"]
    return join
