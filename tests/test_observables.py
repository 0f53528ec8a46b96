"""Leading peaks refined between samples (verification/observables.py)."""

import numpy as np
import pytest

from numerics.scene import Scene
from numerics.trajectory import simulate
from verification.observables import first_peak, leading_peaks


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
