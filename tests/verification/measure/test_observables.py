"""Leading peaks refined between samples (verification/measure/observables.py)."""

import numpy as np
import pytest

from numerics.scene import Scene
from numerics.trajectory import simulate
from verification.measure.observables import first_peak, leading_peaks


@pytest.mark.parametrize("h", [0.2, 0.1, 0.05])
def test_hermite_refinement_is_fourth_order(h):
    t = np.arange(0, 3, h)
    x, dx = np.sin(t + 0.3), np.cos(t + 0.3)
    peak = first_peak(t, x, dx)
    # exact maximum 1 at t = pi/2 - 0.3; cubic Hermite error ~ h^4/384 in value
    assert abs(peak.value - 1.0) < h**4 / 100
    assert abs(peak.t - (np.pi / 2 - 0.3)) < h**3


def test_no_signal_gives_nan_not_a_number():
    t = np.linspace(0, 1, 11)
    assert np.isnan(first_peak(t, np.zeros(11), np.zeros(11)).value)


def test_deepest_recorded_peak_lies_inside_the_planned_run():
    traj = simulate(Scene(N=500, v_i=0.1))
    peaks = leading_peaks(traj)
    deepest = peaks[-2]  # the last grain sits on the wall; its neighbour is the deepest free
    assert np.isfinite(deepest["t_u_max"]) and deepest["t_u_max"] < traj.t[-1] * 0.95
    assert all(np.isfinite(p["u_max"]) and p["u_max"] > 0 for p in peaks)


def test_a_depth_study_grain_is_read_on_its_own_times_up_to_its_last_sample():
    """Per-grain times (a column each) and NaN after the last recorded sample."""
    from types import SimpleNamespace

    from verification.measure.observables import grain_series, leading_lobe

    t = np.stack([np.arange(6) * 0.1, 5.0 + np.arange(6) * 0.2], axis=1)
    u = np.array([[0, 1], [1, 2], [2, 3], [1, 4], [np.nan, np.nan], [np.nan, np.nan]], float)
    traj = SimpleNamespace(t=t, u=u, v=u, a=u)
    tt, uu, _, _ = grain_series(traj, 1, -1.0)
    assert np.array_equal(tt, [5.0, 5.2, 5.4, 5.6]) and np.array_equal(uu, [-1, -2, -3, -4])
    v = np.array([np.nan, np.nan, 0.0, 0.5, 1.0, 0.4, 0.0, np.nan])  # snapshot: window only
    assert leading_lobe(v) == (3, 4, 5) and leading_lobe(np.full(4, np.nan)) == (-1, -1, -1)
