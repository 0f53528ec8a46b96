"""The depth study in the report (report/depth.py): the running-exponent figure with its CSV,
the asymptotic table, the verdict changes and the synthesis numbers, from a synthetic
Bundle.depth (the quick report's full build is tests/report/test_document.py)."""

import csv
from types import SimpleNamespace

import pytest

from report import depth as D

OBS = ("A_max", "v_max", "T_max", "N_lead")
THEORIES = ("paper", "lattice_dispersion", "leading_pulse")


def study(p, shift):
    local = {n: [{"h": h, "h_lo": h / 3, "h_hi": 3 * h, "exponent": -0.1 + shift,
                  "err": 0.01} for h in (30.0, 300.0, 3000.0)] for n in OBS}
    laws = {w: {n: -0.1 for n in OBS} for w in THEORIES}
    return {"scene": {"p": p, "N": 8000}, "local": local, "theory": laws,
            "asymptotic": {n: {"exponent": -0.1 + shift, "err": 0.01, "method": "m"}
                           for n in OBS},
            "verdicts": {n: {w: {"z": shift / 0.01, "verdict": "x"} for w in THEORIES}
                         for n in OBS}}


def check(p, v_i):
    """A validation document (verification/measure/deep.validation's shape)."""
    form = {"C": 0.08, "w": 0.13, "w_err": 0.001, "w_halves": [0.12, 0.14],
            "h_range": [100.0, 4000.0], "points": 20}
    return {"p": p, "v_i": v_i, "N": 4000, "h_checked": [10, 1957],
            "max_rel_diff": {"A_max": 0.03, "v_max": 0.06},
            "max_rel_diff_dt0": {"A_max": 0.031, "v_max": 0.061},
            "mark": {k: {"h": [], "value": [], "form": form} for k in ("A_max", "v_max")}}


@pytest.fixture
def bundle():
    depth = {"N": 8000, "requested_N": 100000, "v_i": 1e-3, "p": [1.5, 2.0, 3.0],
             "studies": {"1.5": study(1.5, 0.0), "2": study(2.0, -0.05),
                         "3": {"failed": "energy drift", "scene": {"p": 3.0, "N": 8000}}},
             "reused": 1, "total": 3, "wall_s": 1.0,
             "validation": [check(1.5, 0.1), {"p": 2.0, "v_i": 0.1, "N": 4000,
                                              "scene": {}, "failed": "energy drift"}]}
    claims = [{"id": "eq10", "verdict": "holds",
               "asymptotic": {"verdict": "regime-limited", "evidence": "ev"}},
              {"id": "eq4", "verdict": "holds"}]
    findings = [{"name": "depth-coincidence", "claims": ["eq10"]}]
    return SimpleNamespace(depth=depth, audit={"claims": claims, "findings": findings})


def test_running_exponent_figure_and_its_csv(tmp_path, bundle):
    fig = D.running_exponents(bundle.depth, tmp_path)
    assert (tmp_path / fig.pdf).stat().st_size > 0 and (tmp_path / fig.png).stat().st_size > 0
    rows = list(csv.DictReader((tmp_path / fig.csv).read_text().splitlines()))
    assert len(rows) == 2 * len(OBS) * 3  # two studies ran, three windows each
    assert {r["p"] for r in rows} == {"1.5", "2.0"}  # the failed study is not drawn
    assert {"theory_paper", "theory_leading_pulse"} <= set(rows[0])


def test_tables_and_synthesis_come_from_the_bundle(tmp_path, bundle):
    rows = D.asymptotic_rows(bundle.depth)
    assert len(rows) == 2 * len(OBS)
    assert rows[-1]["z"]["paper"] == pytest.approx(-5.0)  # (-0.15 + 0.1) / 0.01
    changes = D.change_rows(bundle)
    # a row without a final verdict (a bundle before final.py) shows the paper-depth one
    assert changes == [{"id": "eq10", "at_depth": "holds", "asymptotic": "regime-limited",
                        "final": "holds", "changed": True, "evidence": "ev"}]
    found = D.synthesis(bundle)
    assert found["coincidence"] == ["eq10"] and found["failed"] == {"3": "energy drift"}
    assert [r["observable"] for r in found["hertz"]] == list(OBS)
    # the three laws coincide in this bundle: every point counts for each
    assert found["follows"] == {w: 2 * len(OBS) for w in THEORIES} | {"points": 2 * len(OBS)}
    written = D.write_tables(bundle, tmp_path)
    assert [w.split("/")[-1] for w in written] == ["depth_asymptotic.csv",
                                                   "depth_verdict_changes.csv",
                                                   "depth_validation.csv"]
    assert len((tmp_path / written[0]).read_text().splitlines()) == 1 + 2 * len(OBS)
    checks = list(csv.DictReader((tmp_path / written[2]).read_text().splitlines()))
    assert [r["p"] for r in checks] == ["1.5", "2.0"]  # the failed check has its row
    assert checks[0]["dt0_v_max"] == "0.061" and checks[0]["mark_v_max_w"] == "0.13"
    rows = D.validation_rows(bundle.depth)
    assert rows[1]["failed"] == "energy drift" and rows[0]["form"]["v_max"]["w"] == 0.13
