"""The harness's decisions on the audit's needs-numerics claims."""

import math

import pytest

from theory.request import NumericRequest, Scenes
from verification.decide import verdicts


def request(kind, p_values, observables, v_i=0.1, cause=None):
    return NumericRequest(kind, tuple(observables), Scenes(tuple(p_values), v_i, 2000),
                          cause=cause)


def fake(z_a, z_v):
    return {"observables": {"A_max": {"z": z_a}, "v_max": {"z": z_v}}}


def test_fig3_fit_holds_only_when_every_point_agrees():
    req = request("agreement-up-to", [1.0, 2.0], ["A_max", "v_max"])
    good = {(1.0, 0.1): fake(0.5, -1.0), (2.0, 0.1): fake(1.0, 2.9)}
    assert verdicts._fig3_fit(req, good)["holds"]
    bad = dict(good) | {(2.0, 0.1): fake(1.0, -3.5)}
    out = verdicts._fig3_fit(req, bad)
    assert not out["holds"] and "p = 2" in out["evidence"]
    nan = dict(good) | {(1.0, 0.1): fake(math.nan, 0.0)}
    assert not verdicts._fig3_fit(req, nan)["holds"]  # no signal is no agreement


def test_fig3_deviation_needs_velocity_to_deviate_more():
    req = request("deviation-at-large-p", [3.0, 6.0], ["A_max", "v_max"])
    res = {(3.0, 0.1): fake(1, 4), (6.0, 0.1): fake(2, 9)}
    assert verdicts._fig3_deviation(req, res)["holds"]
    res[(6.0, 0.1)] = fake(9, 4)
    assert not verdicts._fig3_deviation(req, res)["holds"]


def test_nonlinearity_as_the_cause_needs_the_deviation_to_vanish_when_linear():
    req = request("cause-is-nonlinearity", [3.0, 6.0], ["v_max"], cause="x")
    lin = verdicts.LINEAR_VI
    res = {(3.0, 0.1): fake(1, 4), (6.0, 0.1): fake(2, 9), (3.0, lin): fake(0, 0.5),
           (6.0, lin): fake(0, 1.0)}
    out = verdicts._fig3_cause(req, res)
    assert out["holds"] and "vanishes" in out["evidence"]
    res[(6.0, lin)] = fake(0, 8.0)
    out = verdicts._fig3_cause(req, res)
    assert not out["holds"] and "persists" in out["evidence"]


@pytest.mark.slow
def test_every_needs_numerics_claim_gets_a_computed_verdict(tmp_path):
    from store.cache import Cache
    from theory.audit import run_audit

    audit = run_audit()
    claims = audit.to_json(latex=False)["claims"]
    results = verdicts.numeric_results(audit.requests(), cache=Cache(tmp_path))
    audited = audit.with_numerics(results).to_json(latex=False)
    undecided = {cid for cid, r in results.items() if "undecided" in r}
    assert audited["summary"]["needs-numerics"] == len(undecided)
    assert {c["id"] for c in claims if c["verdict"] == "needs-numerics"} == set(results)
    # only the integrator's error may stay open (no work-precision document here), saying why
    kinds = {audit.requests()[cid].kind for cid in undecided}
    assert kinds <= {"integrator-error"}


def test_requests_are_answered_by_kind_not_by_their_numbers():
    """An agreement request at large p is still judged as agreement (no p threshold)."""
    res = {(3.0, 0.1): fake(0.5, 1.0), (6.0, 0.1): fake(1.0, 2.0)}
    out = verdicts.ANSWERS["agreement-up-to"](request("agreement-up-to", [3.0, 6.0],
                                                      ["A_max", "v_max"]), res)
    assert out["holds"] and "4/4" in out["evidence"]
    out = verdicts.ANSWERS["deviation-at-large-p"](request("deviation-at-large-p", [3.0, 6.0],
                                                           ["A_max", "v_max"]), res)
    assert not out["holds"]


def test_cause_and_agreement_requests_ask_for_linear_twins():
    fig = request("agreement-up-to", [1.0, 2.0], ["A_max"])
    cause = request("cause-is-nonlinearity", [3.0], ["v_max"], cause="x")
    deviation = request("deviation-at-large-p", [3.0], ["v_max"])
    lin = verdicts.LINEAR_VI
    assert verdicts._grid({"a": fig}) == {(1.0, 0.1, 2000), (2.0, 0.1, 2000), (1.0, lin, 2000),
                                          (2.0, lin, 2000)}
    assert verdicts._grid({"b": cause}) == {(3.0, 0.1, 2000), (3.0, lin, 2000)}
    assert verdicts._grid({"c": deviation}) == {(3.0, 0.1, 2000)}


def obs(z, exponent=0.0, theory=0.0, err=0.01):
    return {"z": z, "exponent": exponent, "theory": theory, "stat_err": err, "sys_err": 0.0}


def test_fig3_fit_is_graded_by_the_linear_impulse():
    req = request("agreement-up-to", [1.0, 2.0], ["v_max"])
    lin = verdicts.LINEAR_VI
    res = {(1.0, 0.1): {"observables": {"v_max": obs(0.5)}},
           (2.0, 0.1): {"observables": {"v_max": obs(-6.6, -0.2134, -0.2083)}},
           (1.0, lin): {"observables": {"v_max": obs(0.1)}},
           (2.0, lin): {"observables": {"v_max": obs(-0.9)}}}
    out = verdicts._fig3_fit(req, res)
    assert out["verdict"] == "holds-with-tension" and "-0.0051" in out["evidence"]
    res[(2.0, lin)] = {"observables": {"v_max": obs(-5.0)}}
    assert verdicts._fig3_fit(req, res)["verdict"] == "fails"


def test_impulse_regime_finds_the_run_of_agreeing_impulses():
    req = NumericRequest("impulse-regime", ("A_max", "v_max"), Scenes((1.5,), 0.1, 2000),
                         impulses=(1e-4, 1e-2, 1.0, 10.0))
    z = {1e-4: (0.2, 1.0), 1e-2: (1.0, -1.5), 1.0: (7.0, 2.0), 10.0: (12.0, 3.2)}
    res = {(1.5, v): {"observables": {"A_max": obs(za, -0.08 + za / 100),
                                      "v_max": obs(zv, -0.25)}} for v, (za, zv) in z.items()}
    out = verdicts._impulse_regime(req, res)
    assert out["holds"] and "[0.0001, 0.01]" in out["evidence"]
    assert "A_max leaves first" in out["evidence"]
    assert "A_max -0.070 -> +0.040" in out["evidence"]  # what takes over, computed
    res[(1.5, 1e-2)] = fake(4.0, 0.0)  # no two consecutive impulses agree
    assert not verdicts._impulse_regime(req, res)["holds"]


def test_leading_signal_needs_the_pulse_area_relation():
    req = request("leading-signal", [1.5], ["A_max", "v_max", "T_max"])
    res = {(1.5, 0.1): {"observables": {"A_max": obs(0, -0.074), "v_max": obs(0, -0.245),
                                        "T_max": obs(0, 0.17)}}}
    assert verdicts._leading_signal(req, res)["holds"]
    res[(1.5, 0.1)]["observables"]["T_max"] = obs(0, 0.5)
    assert not verdicts._leading_signal(req, res)["holds"]


def test_integrator_error_is_read_from_the_work_precision_study():
    from theory.request import PaperFit

    req = NumericRequest("integrator-error", ("v_max",), Scenes((1.5,), 0.1, 2000),
                         paper_fit=PaperFit(-0.25, 1e-4, -0.25, "grain_velocity"))
    doc = {"studies": [{"method": "gear", "scene": "paper", "points": [
        {"dt_omega": 0.25, "err_exp": 2e-6}, {"dt_omega": 0.0625, "err_exp": 1e-8}]}]}
    assert verdicts._integrator_error(req, doc)["holds"]
    doc["studies"][0]["points"][0]["err_exp"] = 3e-4
    assert not verdicts._integrator_error(req, doc)["holds"]
    assert "undecided" in verdicts._integrator_error(req, None)


def test_the_conclusion_claims_are_decided_by_one_g0_study():
    """Both conclusion kinds read the same g = 0 beside g = 1 study (run once), and decide."""
    verdicts._solitary_wave_study.cache_clear()
    dispersive = verdicts._dispersive_conserving(request("dispersive-conserving", [1.5],
                                                         ["v_max"]), {})
    soliton = verdicts._horizontal_soliton(request("horizontal-soliton", [1.5], ["v_max"]), {})
    assert verdicts._solitary_wave_study.cache_info().misses == 1
    assert dispersive["holds"] and dispersive["verdict"] == "holds-with-correction"
    assert "wall" in dispersive["correction"]
    assert soliton["holds"] and "q = 0.2" in soliton["evidence"]


def test_a_request_without_an_answer_is_refused():
    over = request("exponent-over-p", [1.5], ["v_max"])
    with pytest.raises(ValueError, match="exponent-over-p"):
        verdicts.numeric_results({"eq15": over})


def test_an_error_is_printed_to_its_own_digits():
    from verification.decide.verdicts import plus_minus

    assert plus_minus(-0.099999, 3e-6) == "-0.0999990 +- 3e-06"  # not -0.1000 +- 0.0000
    assert plus_minus(-0.0740, 0.0062) == "-0.0740 +- 0.0062"
