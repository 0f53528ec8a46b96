"""verification/measure/solitary_wave.py: the horizontal chain carries a solitary wave of constant
speed, peak and width with V ~ v_m^((p-1)/(p+1)); the vertical chain does not; energy and
momentum balance in both."""

import math

import pytest

from verification.measure import solitary_wave as W


@pytest.fixture(scope="module")
def study():
    return W.solitary_wave_study(p=1.5, v_i=0.1, N=300, v_is=(0.01, 0.1, 1.0))


def test_the_horizontal_pulse_keeps_its_speed_peak_and_width(study):
    h = study["horizontal"]
    for key in ("speed_rel_change", "peak_rel_change", "width_rel_change"):
        fit = h[key]
        # constant to far below CONSTANT_TOL: measured 1e-7 with errors of the same size
        assert abs(fit["value"]) < 1e-4 and fit["err"] < 1e-3, (key, fit)
    assert study["summary"]["horizontal_constant"]
    assert h["speed"]["err"] < 1e-4 * h["speed"]["value"]


def test_the_speed_follows_theorys_exponent(study):
    law = study["speed_amplitude"]
    # the g = 0 chain has no length scale: runs at every v_i are images of one another, so
    # the fit is exact to roundoff of the peak finder (1e-9: its Hermite refinement)
    assert abs(law["q_fit"] - law["q_theory"]) < 1e-9
    assert study["summary"]["speed_law_holds"]
    # the long-wave prefactor is a continuum approximation: within 5% at p = 3/2 (-2.4%)
    assert abs(law["prefactor_rel_diff_continuum"]) < 0.05


def test_the_overlap_has_the_long_wave_width_at_its_foot(study):
    law = study["speed_amplitude"]
    # 1% foot of delta: 4.31 grains against the continuum's 4.33; the half width differs
    # by 13% (1.73 against 1.98): the discrete wave is narrower near its peak
    assert abs(law["overlap_foot_width_grains"] / law["foot_width_continuum"] - 1) < 0.05
    assert law["overlap_width_grains"] < law["width_continuum"]


def test_the_vertical_pulse_decays_and_spreads(study):
    v = study["vertical"]
    assert v["peak_exponent"]["value"] < -10 * v["peak_exponent"]["err"]
    assert v["width_exponent"]["value"] > 10 * v["width_exponent"]["err"]
    assert study["summary"]["vertical_changes"]


def test_the_estimators_see_a_changing_pulse():
    """speed_and_shape on the vertical chain: the same estimator that finds the horizontal
    pulse constant reports the vertical one's change (the check can fail)."""
    upright = W.chain_run(1.5, 0.1, 300, 1.0)
    shape = W.speed_and_shape(upright)
    assert abs(shape["peak_rel_change"]["value"]) > W.CONSTANT_TOL


def test_energy_and_momentum_balance_in_both_chains(study):
    for chain in ("horizontal", "vertical"):
        assert study["energy_drift"][chain] < 1e-4  # pefrl at its registered step
        m = study["momentum"][chain]
        assert m["conserved_residual"] < 1e-8  # P = m v_i until the wall feels the pulse
        assert m["balance_residual"] < 1e-5  # P = m v_i + the wall's excess impulse, after
        assert m["conserved_until"] <= m["pulse_peak_at_wall"]
        assert abs(m["change_after"]) > 0.1  # after the wall momentum is not conserved
    assert study["momentum"]["horizontal"]["gravity_impulse"] == 0.0
    vert = study["momentum"]["vertical"]
    assert math.isclose(vert["gravity_impulse"], -vert["wall_static_impulse"])


def test_the_conclusion_answers_in_the_audits_form(study):
    dispersive, soliton = W.dispersive_answer(study), W.no_soliton_answer(study)
    assert dispersive["holds"] and dispersive["verdict"] == "holds-with-correction"
    assert "wall" in dispersive["correction"] and soliton["holds"]
    broken = dict(study, summary=dict(study["summary"], horizontal_constant=False))
    assert not W.no_soliton_answer(broken)["holds"] and not W.dispersive_answer(broken)["holds"]
