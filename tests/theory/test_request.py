"""Typed requests for the harness (theory/request.py) and how the audit makes them."""

import pytest

from theory.request import KINDS, NumericRequest, PaperFit, Scenes


def test_a_request_round_trips_through_json():
    req = NumericRequest("fit", ("A_max",), Scenes((1.5,), 0.1, 2000),
                         paper_fit=PaperFit(-0.0835, 0.0003, -1 / 12, "displacement"))
    assert NumericRequest.from_json(req.to_json()) == req
    assert hash(req) == hash(NumericRequest.from_json(req.to_json()))  # frozen: a key


@pytest.mark.parametrize("bad", [
    dict(kind="guess"),
    dict(kind="fit"),  # a fit request without the paper's fit
    dict(kind="cause-is-nonlinearity"),  # without the cause
    dict(observables=()),
])
def test_malformed_requests_are_refused(bad):
    args = dict(kind="agreement-up-to", observables=("A_max",),
                scenes=Scenes((1.0, 2.0), 0.1, 2000)) | bad
    with pytest.raises(ValueError):
        NumericRequest(**args)


def test_scenes_are_checked():
    with pytest.raises(ValueError):
        Scenes((), 0.1, 2000)
    with pytest.raises(ValueError):
        Scenes((1.5,), 0.0, 2000)


def test_scene_numbers_come_from_the_transcription():
    """Change the paper's N and v_i in the claims: every request follows."""
    import dataclasses

    from theory.audit import run_audit
    from theory.claims import CLAIMS

    def altered(c):
        if c.id == "text:chain-length":
            return dataclasses.replace(c, asserted={"N": 777})
        if c.id == "text:weak-impulse":
            return dataclasses.replace(c, asserted={"v_i": c.asserted["v_i"] / 2})
        return c

    keep = ("text:chain-length", "text:weak-impulse", "text:units-g", "text:grain",
            "text:elastic-constant", "text:fit-period", "text:fit-displacement",
            "text:fit-grain-velocity", "text:fit-wavelength", "text:fig3-fit",
            "text:fig3-deviation", "text:fig3-cause")
    claims = [altered(c) for c in CLAIMS if c.id in keep]
    requests = run_audit(claims=claims).requests()
    assert set(requests) == set(keep[5:])
    assert {r.scenes.N for r in requests.values()} == {777}
    fig3 = {r.scenes.v_i for cid, r in requests.items() if cid.startswith("text:fig3")}
    assert fig3 == {0.05}
    from theory.request import asymptotic_requests

    deeper = asymptotic_requests(run_audit(claims=claims).verdicts)  # the same impulse, deeper
    assert {deeper[cid].scenes.v_i for cid in deeper if cid.startswith("text:fig3")} == {0.05}
    assert {r.kind for r in requests.values()} == {"fit", "agreement-up-to",
                                                   "deviation-at-large-p",
                                                   "cause-is-nonlinearity"}


def test_every_kind_but_the_symbolic_one_is_asked_by_some_claim():
    from theory.audit import run_audit
    from theory.request import asymptotic_requests

    audit = run_audit()
    asked = {r.kind for r in audit.requests().values()}
    # the asymptotic kind is asked beside the verdict at the paper's depth, of exponent claims
    asked |= {r.kind for r in asymptotic_requests(audit.verdicts).values()}
    assert asked == set(KINDS) - {"exponent-over-p"}
