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
from verification.exponents import depth_scene, measure_exponents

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
