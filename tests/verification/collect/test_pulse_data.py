"""verification/collect/pulse_data.py: the collapse curves and the report's pulse document."""

import numpy as np
import pytest

from verification.collect import pulse_data as PD


def test_deep_pulses_collapse_onto_the_closed_form_as_eps_falls():
    doc = PD._collapse(1.5, (1e4, 1e6))
    closed = {k: np.array(doc[f"closed_{k}"]) for k in ("u", "v")}
    worst = [{k: float(np.max(np.abs(np.array(c[k]) - closed[k]))) for k in ("u", "v")}
             for c in doc["depths"]]
    ratio = doc["depths"][0]["epsilon"] / doc["depths"][1]["epsilon"]  # ~4.7
    for k in ("u", "v"):
        assert worst[1][k] < worst[0][k] / (ratio / 2), (k, worst)  # falls about as eps_h
        assert worst[1][k] < 2 * doc["depths"][1]["epsilon"], (k, worst)  # and is O(eps_h)


@pytest.mark.slow
def test_pulse_job_document():
    doc = PD.pulse_job(**PD.QUICK)
    assert set(doc) == {"rows", "target", "depths", "bessel", "collapse", "derivation",
                        "formulas"}
    assert [r["p"] for r in doc["rows"]] == list(PD.QUICK["ps"])
    assert all(0 < b["rel_diff"] < b["epsilon"] for b in doc["bessel"])
    assert doc["derivation"]["steps"] and doc["formulas"]["C"]
