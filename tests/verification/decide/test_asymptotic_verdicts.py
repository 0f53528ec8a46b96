"""Verdicts as h -> infinity: the asymptotic-exponent request (theory/request.py), its answer
from depth studies (verification/decide/verdicts.py), the depth-coincidence finding
(theory/findings.py) and the studies over several p (verification/runs/depth_studies.py)."""

import math
from concurrent.futures import Future

import pytest

from theory.findings import depth_coincidence
from theory.request import (
    DEPTH_N,
    DEPTH_P,
    EXPONENT_CLAIMS,
    NumericRequest,
    Scenes,
    asymptotic_request,
    asymptotic_requests,
    paper_impulse,
)
from verification.decide import verdicts

THEORIES = ("paper", "lattice_dispersion", "leading_pulse")
DEPTH_VI = 1e-3  # a weak impulse for the synthetic documents and the short studies


def depth_doc(p, exponents, err=0.01, N=8000, laws=None):
    """A synthetic depth document: X_inf per observable, its error, each law and z."""
    laws = laws or {w: {name: 0.0 for name in exponents} for w in THEORIES}
    return {"scene": {"p": p, "v_i": DEPTH_VI, "N": N},
            "asymptotic": {n: {"exponent": x, "err": err} for n, x in exponents.items()},
            "theory": laws,
            "verdicts": {n: {w: {"z": (x - laws[w][n]) / err} for w in THEORIES}
                         for n, x in exponents.items()}}


def asym(observables, ps, asserts="law"):
    return NumericRequest("asymptotic-exponent", tuple(observables),
                          Scenes(tuple(ps), DEPTH_VI, DEPTH_N), asserts=asserts)


# --- the request -------------------------------------------------------------------------

def test_an_exponent_claim_asks_for_its_observables_and_p_values():
    at_depth = NumericRequest("agreement-up-to", ("A_max", "v_max"),
                              Scenes((1.0, 1.5, 2.0), 0.1, 2000))
    req = asymptotic_request("text:fig3-fit", at_depth)
    assert req.kind == "asymptotic-exponent" and req.asserts == "law"
    assert req.observables == ("A_max", "v_max") and req.scenes.p_values == (1.0, 1.5, 2.0)
    assert (req.scenes.v_i, req.scenes.N) == (paper_impulse(), DEPTH_N)  # deeper, same v_i
    assert asymptotic_request("text:fig3-fit", at_depth, v_i=1e-3).scenes.v_i == 1e-3
    assert NumericRequest.from_json(req.to_json()) == req


def test_a_deviation_claim_asserts_the_deviation():
    at_depth = NumericRequest("deviation-at-large-p", ("A_max", "v_max"),
                              Scenes((3.0, 6.0), 0.1, 2000))
    assert asymptotic_request("text:fig3-deviation", at_depth).asserts == "deviation"


def test_non_exponent_claims_ask_nothing():
    other = NumericRequest("integrator-error", ("v_max",), Scenes((1.5,), 0.1, 2000))
    assert asymptotic_request("text:gear", other) is None
    assert asymptotic_request("eq4", None) is None
    with pytest.raises(ValueError):
        asym(("A_max",), (1.5,), asserts="guess")


def test_every_exponent_claim_of_the_audit_gets_an_asymptotic_request():
    from theory.audit import run_audit

    audit = run_audit()
    reqs = asymptotic_requests(audit.verdicts)
    ids = {v.claim_id for v in audit.verdicts}
    for cid in ("eq10", "eq15", "eq16", "eq17", "eq18", "text:fig3-fit", "text:fig3-deviation",
                "text:fit-displacement", "text:fit-grain-velocity", "text:fit-period",
                "text:fit-wavelength", "abstract:displacement", "abstract:grain-velocity"):
        assert cid in reqs, cid
    assert set(EXPONENT_CLAIMS) <= ids  # the table names claims that exist
    assert reqs["eq10"].scenes.p_values == DEPTH_P
    assert "text:gear" not in reqs and "conclusion:no-soliton" not in reqs


# --- the answer --------------------------------------------------------------------------

def test_the_law_holds_where_every_point_agrees():
    studies = {1.5: depth_doc(1.5, {"A_max": 0.01}), 2.0: depth_doc(2.0, {"A_max": -0.02})}
    out = verdicts.asymptotic_answer(asym(("A_max",), (1.5, 2.0)), studies)
    assert out["verdict"] == "holds" and len(out["points"]) == 2
    assert "2/2" in out["evidence"]


def test_the_law_is_regime_limited_where_some_points_disagree_and_fails_where_all_do():
    studies = {1.5: depth_doc(1.5, {"A_max": 0.01}), 6.0: depth_doc(6.0, {"A_max": 0.2})}
    out = verdicts.asymptotic_answer(asym(("A_max",), (1.5, 6.0)), studies)
    assert out["verdict"] == "regime-limited" and "1/2" in out["evidence"]
    assert "farthest A_max at p = 6: X_inf = +0.2000" in out["summary"]
    studies[1.5] = depth_doc(1.5, {"A_max": -0.05})
    assert verdicts.asymptotic_answer(asym(("A_max",), (1.5, 6.0)), studies)["verdict"] == "fails"


def test_the_evidence_names_the_nearest_law():
    laws = {"paper": {"v_max": -0.25}, "lattice_dispersion": {"v_max": -0.25},
            "leading_pulse": {"v_max": -0.2667}}
    studies = {1.5: depth_doc(1.5, {"v_max": -0.266}, err=0.001, laws=laws)}
    out = verdicts.asymptotic_answer(asym(("v_max",), (1.5,)), studies)
    assert out["verdict"] == "fails" and "nearest leading-pulse" in out["evidence"]
    assert out["points"][0]["z"]["paper"] == pytest.approx(-16.0)  # (-0.266 + 0.25)/0.001


def test_coinciding_laws_are_named_together_as_nearest():
    pt = {"z": {"paper": 0.5, "lattice_dispersion": 0.5, "leading_pulse": -0.4},
          "theory": {"paper": -0.25, "lattice_dispersion": -0.25, "leading_pulse": -0.2667}}
    assert verdicts.nearest_laws(pt) == ["leading-pulse"]
    pt["z"]["leading_pulse"] = 3.0
    assert verdicts.nearest_laws(pt) == ["paper", "lattice-dispersion"]
    assert verdicts.nearest_laws({"z": {"paper": math.nan}, "theory": {"paper": 0.0}}) == []


def test_no_signal_and_failed_studies_are_undecided_not_disagreeing():
    nan = {1.5: depth_doc(1.5, {"A_max": 0.0}, err=math.nan)}
    assert verdicts.asymptotic_answer(asym(("A_max",), (1.5,)), nan)["verdict"] == \
        "needs-numerics"
    studies = {1.5: depth_doc(1.5, {"A_max": 0.01}),
               1.0: {"failed": "energy drift", "scene": {"p": 1.0, "N": 8000}}}
    out = verdicts.asymptotic_answer(asym(("A_max",), (1.0, 1.5)), studies)
    assert out["verdict"] == "holds" and "p = 1 failed: energy drift" in out["evidence"]
    assert "1/2" in out["evidence"]  # the failed point is counted, as undecided


def test_a_deviation_holds_when_the_velocity_deviates_more_and_at_the_largest_p():
    studies = {3.0: depth_doc(3.0, {"A_max": 0.01, "v_max": 0.02}),
               6.0: depth_doc(6.0, {"A_max": 0.01, "v_max": 0.09})}
    req = asym(("A_max", "v_max"), (3.0, 6.0), asserts="deviation")
    assert verdicts.asymptotic_answer(req, studies)["verdict"] == "holds"
    studies[3.0] = depth_doc(3.0, {"A_max": 0.02, "v_max": 0.01})  # not at p = 3
    out = verdicts.asymptotic_answer(req, studies)
    assert out["verdict"] == "regime-limited" and "deviates" in out["summary"]
    assert out["summary"].endswith("at p = 6")
    studies[6.0] = depth_doc(6.0, {"A_max": 0.01, "v_max": 0.02})  # |z_v| = 2 < budget
    assert verdicts.asymptotic_answer(req, studies)["verdict"] == "fails"


def test_asymptotic_results_runs_each_p_once(monkeypatch):
    calls = []

    def fake_studies(ps, v_i, N, executor, cache, progress):
        calls.append((tuple(ps), v_i, N))
        return {p: depth_doc(p, {"A_max": 0.0, "v_max": 0.0}, N=N) for p in ps}

    import verification.runs.depth_studies

    monkeypatch.setattr(verification.runs.depth_studies, "studies", fake_studies)
    reqs = {"a": asym(("A_max",), (1.5, 2.0)), "b": asym(("v_max",), (2.0, 3.0))}
    answers, docs = verdicts.asymptotic_results(reqs, N=4000, method="time")
    assert calls == [((1.5, 2.0, 3.0), DEPTH_VI, 4000)] and set(answers) == {"a", "b"}
    with pytest.raises(ValueError):  # another kind is not this function's to answer
        verdicts.asymptotic_results({"x": NumericRequest(
            "agreement-up-to", ("A_max",), Scenes((1.5,), 0.1, 2000))})


def test_asymptotic_results_run_each_p_once_in_the_deep_propagator(monkeypatch):
    calls = []

    def fake_deep(ps, h_max, executor, cache, progress):
        calls.append((tuple(ps), h_max))
        return {p: depth_doc(p, {"A_max": 0.0, "v_max": 0.0}) | {"method": "deep", "h_max": h_max}
                for p in ps}

    import verification.runs.depth_studies

    monkeypatch.setattr(verification.runs.depth_studies, "deep_studies", fake_deep)
    reqs = {"a": asym(("A_max",), (1.5, 2.0)), "b": asym(("v_max",), (2.0, 3.0))}
    answers, _ = verdicts.asymptotic_results(reqs, h_max=1e9)
    assert calls == [((1.5, 2.0, 3.0), 1e9)] and set(answers) == {"a", "b"}
    with pytest.raises(ValueError, match="method"):
        verdicts.asymptotic_results(reqs, method="fast")


# --- the finding, from both verdicts --------------------------------------------------------

def row(cid, verdict, asymptotic, kind="fit"):
    return {"id": cid, "verdict": verdict, "request": {"kind": kind},
            "asymptotic": {"verdict": asymptotic} if asymptotic else None}


def test_depth_coincidence_is_computed_from_both_verdicts():
    rows = [row("a", "holds", "fails"), row("b", "holds", "holds"),
            row("c", "holds-with-tension", "regime-limited", "agreement-up-to"),
            row("d", "fails", "fails"), row("e", "holds", None),
            row("f", "invalid-derivation", "fails", "exponent-over-p")]
    found = depth_coincidence(rows)
    assert found["name"] == "depth-coincidence" and found["claims"] == ["a", "c"]
    assert depth_coincidence([row("b", "holds", "holds")]) is None


def test_with_asymptotic_puts_the_answer_beside_the_verdict_and_adds_the_finding():
    audit = {"claims": [row("a", "holds", None), row("b", "fails", None)],
             "findings": [{"name": "contact-indexing", "claims": ["x"]}]}
    answers = {"a": {"verdict": "fails", "evidence": "e", "points": []}}
    out = verdicts.with_asymptotic(audit, answers)
    assert out["claims"][0]["verdict"] == "holds"  # the paper's-depth verdict is kept
    assert out["claims"][0]["asymptotic"]["verdict"] == "fails"
    assert [f["name"] for f in out["findings"]] == ["contact-indexing", "depth-coincidence"]
    again = verdicts.with_asymptotic(out, answers)  # applying twice adds it once
    assert [f["name"] for f in again["findings"]] == ["contact-indexing", "depth-coincidence"]


# --- studies over several p, through an executor, cached -------------------------------------

class FailingExecutor:
    """Every submitted study fails as a blown-up run does."""

    def submit(self, fn, *args):
        from numerics.trajectory import NumericalFailure

        future = Future()
        future.set_exception(NumericalFailure("energy drift beyond the tolerance"))
        return future


def test_studies_reuse_the_cache_and_record_failures(tmp_path):
    from store.cache import Cache
    from verification.measure.scaling import MIN_N
    from verification.runs.depth_studies import studies

    cache = Cache(tmp_path)
    first = studies([1.5], DEPTH_VI, MIN_N * 2, cache=cache)
    assert not first[1.5]["cached"] and "asymptotic" in first[1.5]
    again = studies([1.5], DEPTH_VI, MIN_N * 2, executor=FailingExecutor(), cache=cache)
    assert again[1.5]["cached"]  # read here, never submitted
    failed = studies([2.0], DEPTH_VI, MIN_N * 2, executor=FailingExecutor(), cache=cache)
    assert "energy drift" in failed[2.0]["failed"]
    assert cache.get("depth", p=2.0, v_i=DEPTH_VI, N=MIN_N * 2) is None  # not cached
