"""numerics/finite_impulse.py: the nonlinear top's record carried below h0 by the linear
transfer, held against the time-domain chain itself at a deeper grain."""

import numpy as np
import pytest

from numerics.finite_impulse import Ladder, injected_factor, ladder, top_record
from numerics.plan import front_time
from numerics.propagator import Propagator
from numerics.scene import Scene
from numerics.trajectory import simulate

P, VI, H0, DEEP = 1.5, 0.1, 500, 1500


def time_domain(v_i: float, N: int = 3000):
    """u at grain DEEP per unit impulse, from a chain whose echo has not come back."""
    ref = Scene(p=P, N=N)
    t_end = 0.98 * (2 * front_time(ref, N) - front_time(ref, DEEP))
    tr = simulate(Scene(p=P, v_i=v_i, N=N, record=(DEEP,), snapshots=(), integrator="pefrl",
                        t_end=t_end))
    return tr.t, tr.u[:, 0] / v_i


@pytest.fixture(scope="module")
def record():
    return top_record(P, VI, H0)


def test_the_hybrid_carries_the_top_s_mark(record):
    """At v_i = 0.1 the leading pulse at grain 1500 differs from the linear chain's by 1.4%
    (the top's mark); the record at h0 = 500 carried by the linear transfer leaves 0.23%
    (measured; the rest is the nonlinearity between 500 and 1500, which the ladder sizes)."""
    prop = Propagator.of(P, h0=100_000)
    t, u_td = time_domain(VI)
    s = t - prop.front_time(DEEP)
    diffs = {}
    for name, factor in (("linear", None), ("hybrid", injected_factor(record, prop))):
        pulse = prop.group([DEEP], factor=factor).pulse(0)
        near = (s > -4 / pulse.omega_h) & (s < 6 / pulse.omega_h)  # the leading pulse
        u = pulse.series(s[near])
        diffs[name] = abs(u_td[near].max() / u.max() - 1)
    assert diffs["linear"] > 0.01  # the mark is there to be carried
    assert diffs["hybrid"] < 0.25 * diffs["linear"]


def test_the_record_states_its_linearity(record):
    assert 1e-4 < record.nonlinearity < 1e-3  # (p-1)/2 strain/delta0 at grain 500: 4.9e-4
    assert record.tail[1] > 0.9  # the mark fades on grain 500 about as 1/s
    assert record.s[0] < 0 < record.s[-1]  # the record spans the pulse's arrival


def test_ladder_error_is_exact_for_geometric_convergence():
    """mark(h0) = m_inf + c h0^-q: the ladder's error is the true remaining error, its order q;
    a ladder whose shifts grow reports an infinite error, never a number."""
    h0s = (256, 512, 1024)
    m = np.array([[0.01 + 0.004 * (h / 256) ** -0.3] for h in h0s])
    lad = Ladder(1.5, 0.1, (4096,), h0s, (0, 0, 0), {"A_max": m, "v_max": m[::-1]}, 0.0)
    assert abs(lad.error("A_max")[0] - abs(m[-1, 0] - 0.01)) < 1e-15
    assert abs(lad.order("A_max")[0] - 0.3) < 1e-12
    assert np.isinf(lad.error("v_max")[0])


@pytest.mark.parametrize("p, v_i, match", [(0.9, 0.1, "p must be"), (1.5, 0.0, "v_i must"),
                                           (1.5, -0.1, "v_i must")])
def test_bad_input_refused(p, v_i, match):
    with pytest.raises(ValueError, match=match):
        top_record(p, v_i, 64)


def test_ladder_needs_three_steps_above_the_depths():
    with pytest.raises(ValueError, match="three h0"):
        ladder(P, VI, [1000], h0s=(256, 512))
    with pytest.raises(ValueError, match="three h0"):
        ladder(P, VI, [600], h0s=(128, 256, 1024))


def test_the_record_s_tail_hardly_matters(record):
    """The power tail beyond the record, fitted on its last half or its third quarter, moves
    the carried v_max by < 1e-5 of itself even at h = 1e12 (omega_h T_record >> 1 there)."""
    from numerics.pulse_peaks import leading_peaks

    assert abs(record.tail[1] - record.tail_variant[1]) > 1e-3  # two different tails
    prop = Propagator.of(P, h0=None, h_max=1e12)
    v = [leading_peaks(prop.group([10**12], factor=injected_factor(record, prop, t)).pulse(0))
         .v_max for t in (False, True)]
    assert abs(v[1] / v[0] - 1) < 1e-5
