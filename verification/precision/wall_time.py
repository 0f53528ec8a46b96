"""Wall time of a computation for the work-precision studies: the best of a few runs."""

from __future__ import annotations

import math
import time
from collections.abc import Callable

REPEAT_BELOW = 2.0  # s: shorter runs are timed best-of-repeat, longer ones once


def best_of(fn: Callable, repeat: int, below: float = math.inf):
    """(best wall time, last value) over ``repeat`` calls: timing noise only adds.  A call
    longer than ``below`` seconds is not repeated."""
    best, value = math.inf, None
    for _ in range(max(1, repeat)):
        t0 = time.perf_counter()
        value = fn()
        best = min(best, time.perf_counter() - t0)
        if best > below:
            break
    return best, value
