"""check-formula's parser: sympy from an AST walk, nothing executed."""

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from verification.decide.formula import P, parse_formula


@pytest.mark.parametrize(("text", "expected"), [
    ("-(1 - 1/p)/4", -(1 - 1 / P) / 4),
    ("-1/4*(1/3 + 1/p)", -sp.Rational(1, 4) * (sp.Rational(1, 3) + 1 / P)),
    ("1/6 - 1/(2*p)", sp.Rational(1, 6) - 1 / (2 * P)),
    ("p^2 + sqrt(p)", P**2 + sp.sqrt(P)),
    ("0.25", sp.Rational(1, 4)),
])
def test_formulas_parse_to_sympy(text, expected):
    assert sp.simplify(parse_formula(text) - expected) == 0


@pytest.mark.parametrize("text", [
    "__import__('os').system('touch pwned')", "p.__class__", "(lambda: 1)()", "[p][0]",
    "open('x')", "eval('1')", "q + 1", "9**9**9", "p if p else 1", "sqrt(x=p)", "", "1 +",
    "().__class__.__bases__[0]",
])
def test_anything_but_a_formula_is_refused(text, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError):
        parse_formula(text)
    assert not (tmp_path / "pwned").exists()


@given(st.text(max_size=60))
def test_arbitrary_text_gives_an_expression_or_a_value_error(text):
    try:
        expr = parse_formula(text)
    except ValueError:
        return
    assert expr.free_symbols <= {P}
