"""Regression anchors in tests/golden/exponents.json (made by tests/golden/make_exponents.py).

A formula that changes, or a re-simulated exponent that leaves its recorded error bar,
fails here; regenerate the file only with a reason in the commit message.
"""

import json
import math
import pathlib

import pytest
import sympy as sp

from theory.exponents import SETS
from verification.measure.exponents import depth_scene, measure_exponents

GOLDEN = json.loads((pathlib.Path(__file__).parent / "golden" / "exponents.json").read_text())


@pytest.mark.parametrize("which", list(SETS))
def test_theory_formulas_are_unchanged(which):
    table = SETS[which]()
    assert set(table) == set(GOLDEN["formulas"][which])
    p = sp.Symbol("p", positive=True)
    for name, text in GOLDEN["formulas"][which].items():
        ours = table[name]
        pinned = sp.sympify(text, locals={"p": next(iter(ours.free_symbols), p)})
        for value in (1, sp.Rational(3, 2), 2, sp.Rational(7, 2), 6, 10):  # both Piecewise arms
            sym = next(iter(ours.free_symbols), p)
            assert sp.simplify(ours.subs(sym, value) - pinned.subs(sym, value)) == 0, name


@pytest.mark.parametrize("row", [r for r in GOLDEN["grid"] if r["p"] in (1.5, 4.5)],
                         ids=lambda r: f"p={r['p']}")
def test_resimulated_exponents_stay_inside_their_error_bars(row):
    doc = measure_exponents(depth_scene(row["p"], row["v_i"], row["N"]))
    for name, pinned in row["observables"].items():
        now = doc["observables"][name]["exponent"]
        bar = math.hypot(pinned["stat_err"], pinned["sys_err"])
        assert abs(now - pinned["exponent"]) <= bar, (name, now, pinned["exponent"], bar)


ASYMPTOTIC = GOLDEN["asymptotic"]


def assert_rerun_within_pinned(doc: dict, pinned: dict, deep: dict) -> None:
    """The re-run's X_inf within the pinned error, and the pinned reduced X_inf consistent with
    the pinned deeper one within the project's z budget (two depths of one extrapolation)."""
    from theory.verdict import Z_BUDGET

    for name, o in pinned["observables"].items():
        now = doc["asymptotic"][name]["exponent"]
        assert abs(now - o["exponent"]) <= o["err"], (name, now, o["exponent"], o["err"])
        d = deep["observables"][name]
        gap = abs(o["exponent"] - d["exponent"]) / math.hypot(o["err"], d["err"])
        assert gap <= Z_BUDGET, (name, o["exponent"], d["exponent"], gap)


def test_asymptotic_anchors_say_how_they_were_made():
    assert ASYMPTOTIC["made_by"].startswith("python tests/golden/make_exponents.py")
    assert [r["p"] for r in ASYMPTOTIC["grid"]] == [1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0]
    for row in ASYMPTOTIC["grid"]:
        assert "failed" in row or all(o["err"] > 0 for o in row["observables"].values())


def test_resimulated_extrapolation_stays_inside_its_error_bar():
    """The reduced study (p = 3/2, N = 8000, seconds) re-simulated: X_inf within the pinned
    error; and the pinned reduced X_inf agrees with the deep one (N = 1e5) within the budget."""
    from verification.measure.depth import study

    pinned = ASYMPTOTIC["reduced"]
    doc = study(pinned["p"], pinned["v_i"], pinned["N"])
    deep = next(r for r in ASYMPTOTIC["grid"] if r["p"] == pinned["p"])
    assert_rerun_within_pinned(doc, pinned, deep)


DEEP = GOLDEN.get("deep")


def test_deep_anchors_say_how_they_were_made():
    assert DEEP is not None, "tests/golden/make_exponents.py --part deep has not been run"
    assert DEEP["made_by"] == "python tests/golden/make_exponents.py --part deep"
    assert [r["p"] for r in DEEP["grid"]] == [1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0]
    for row in DEEP["grid"]:
        assert all(o["err"] > 0 for o in row["observables"].values()), row["p"]


def test_rerun_deep_extrapolation_stays_inside_its_error_bar():
    """The reduced deep study (p = 3/2 to h = 1e5, seconds) re-run: X_inf within the pinned
    error; and the pinned reduced X_inf agrees with the pinned one to h = 1e12 within the
    budget (two depths of one extrapolation)."""
    from verification.measure.deep import deep_study

    pinned = DEEP["reduced"]
    doc = deep_study(pinned["p"], pinned["h_max"])
    deep = next(r for r in DEEP["grid"] if r["p"] == pinned["p"])
    assert_rerun_within_pinned(doc, pinned, deep)
