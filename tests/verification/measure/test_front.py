"""The front's speed law (verification/measure/front.py) on a front moving by a known law."""

import numpy as np

from verification.measure.front import front_depths, phase_velocity_from_front

N = 2000


def _snapshots(e: float):
    """A front with c = h^e from the top: h(t) = ((1 - e) t)^(1/(1 - e)); v = 1 behind it."""
    t = np.geomspace(2.0, 0.7 * N ** (1 - e) / (1 - e), 48)
    h = ((1 - e) * t) ** (1 / (1 - e))
    grains = np.arange(1, N + 1)
    v = np.where(grains[None, :] <= h[:, None], 1.0, 0.0)
    v[:, 0] = 1.0  # the top always moves
    return t, v, h


def test_front_depth_is_the_deepest_grain_above_the_fraction():
    t, v, h = _snapshots(1 / 6)
    assert np.array_equal(front_depths(v, 0.01), np.floor(h))


def test_the_speed_law_is_recovered_and_a_wrong_law_is_rejected():
    for e in (1 / 6, 1 / 4):
        t, v, _ = _snapshots(e)
        out = phase_velocity_from_front(t, v, e, N)
        assert abs(out["exponent"] - e) < 0.01  # integer depths: a few 1e-3 of rounding
        assert abs(out["z"]) < 2
        wrong = phase_velocity_from_front(t, v, e + 0.1, N)
        assert abs(wrong["z"]) > 4


def test_too_few_snapshots_fail_in_words():
    t, v, _ = _snapshots(1 / 6)
    assert "failed" in phase_velocity_from_front(t[:3], v[:3], 1 / 6, N)


def test_the_fits_across_p_join_into_one_chi2_and_a_wrong_law_is_seen():
    from verification.measure.front import across_p

    rows = []
    for e in (0.1, 1 / 6, 0.25, 1 / 3):
        t, v, _ = _snapshots(e)
        rows.append({"p": 1 / (1 - 2 * e)} | phase_velocity_from_front(t, v, e, N))
    right = across_p(rows + [{"failed": "too few"}])
    assert right["points"] == 4 and right["failed"] == 1 and right["upper"] > 0.05
    assert len(right["agree"]) == 4 and right["disagree"] == []
    wrong = across_p([{"p": 1 / (1 - 2 * e)} | phase_velocity_from_front(
        *_snapshots(e)[:2], e + 0.05, N) for e in (0.1, 1 / 6, 0.25, 1 / 3)])
    assert wrong["upper"] < 1e-3 and len(wrong["disagree"]) == 4
