"""The leading positive lobe of a velocity snapshot: the one definition that the time-domain
observables (verification/measure/observables.py) and the deep propagator's N_lead
(numerics/pulse_lobe.py) both read, the paper's "number of particles participating at the
leading part of velocity signal" (text after [HJK eq. 19])."""

from __future__ import annotations

import numpy as np


def lobe_edges(v: np.ndarray, fraction: float) -> tuple[int, int, int]:
    """(back, peak, front) indices of the leading positive lobe of a velocity snapshot v
    (finite, with a positive maximum): the deepest grain above ``fraction`` of the maximum,
    uphill from there to the lobe's peak, then on to its last positive grain; the one
    definition of the lobe."""
    front = int(np.flatnonzero(v > fraction * float(np.max(v)))[-1])
    peak = front
    while peak > 0 and v[peak - 1] >= v[peak]:
        peak -= 1
    back = peak
    while back > 0 and v[back - 1] > 0.0:
        back -= 1
    return back, peak, front
