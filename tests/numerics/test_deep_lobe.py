"""numerics/pulse_lobe.py: N_lead from the deep propagator against the modal solution's
snapshot read by verification/observables.py, and its smooth (deep) path against the exact one."""

import numpy as np
import pytest

import numerics.pulse_lobe as PL
from numerics.linear import LinearChain
from numerics.propagator import Propagator
from numerics.pulse_peaks import leading_peaks
from numerics.scene import Scene
from verification.measure.observables import leading_lobe as td_lobe


@pytest.mark.parametrize("p", [1.5, 2.0])
def test_lobe_equals_the_modal_snapshot(p):
    prop = Propagator.of(p, v_i=1e-3)
    modes = LinearChain.of(Scene(p=p, v_i=1e-3, N=2400))
    for h in (30, 100, 300, 1000):
        pulse = prop.pulse(h)
        lobe = PL.leading_lobe(pulse, leading_peaks(pulse).s_v_max)
        t = prop.front_time(h) + leading_peaks(pulse).s_v_max
        _, v = modes.response(np.arange(1, 2401), [t])
        back, peak, front = td_lobe(v[0])
        assert (lobe.peak, lobe.count) == (peak + 1, front - back + 1)  # equal, grain for grain


@pytest.mark.parametrize("p", [1.25, 2.5, 4.0])
def test_smooth_snapshot_equals_the_exact_one(p, monkeypatch):
    prop = Propagator.of(p)
    for h in (100, 500, 2000):
        pulse = prop.pulse(h)
        s_v = leading_peaks(pulse).s_v_max
        monkeypatch.setattr(PL, "EXACT_BELOW", 10**9)
        exact = PL.leading_lobe(pulse, s_v)
        monkeypatch.setattr(PL, "EXACT_BELOW", 10)
        smooth = PL.leading_lobe(pulse, s_v)
        assert (exact.peak, exact.count) == (smooth.peak, smooth.count)


def test_lobe_grows_as_the_cube_root_at_p1():
    """p = 1: N_lead ~ h^(1/3) exactly as h -> infinity (the Airy front of J_{2n-1})."""
    prop = Propagator.of(1.0)
    counts = []
    for h in (10**9, 10**12):
        pulse = prop.pulse(h)
        counts.append(PL.leading_lobe(pulse, leading_peaks(pulse).s_v_max).count)
    slope = np.log(counts[1] / counts[0]) / np.log(1e3)
    assert abs(slope - 1 / 3) < 2e-4  # rounding to grains: 1/(3 ln 10^3 x 3000) ~ 5e-5
