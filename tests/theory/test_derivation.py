"""Derivation steps and the residual test ``vanishes``."""

import pytest
import sympy as sp

from theory import model as M
from theory.derivation import Derivation, Step, exponent_of, limit_positive, vanishes


def test_step_rejects_unknown_rule():
    with pytest.raises(ValueError):
        Step("guess", ("eq1",), 0)


def test_derivation_records_rules_in_order():
    d = Derivation("x")
    d.add("substitute", ["eq1"], 1)
    d.add("compare", ["eq2"], 2)
    assert d.rules == ["substitute", "compare"] and d.result == 2


def test_vanishes_symbolic_and_nonzero():
    p, n = M.p, M.n
    assert vanishes((n**2) ** (1 / p) - n ** (2 / p))[0]
    ok, how = vanishes(n ** (1 / p) - (n - 1) ** (1 / p))
    assert not ok and "nonzero" in how


def test_vanishes_with_unknown_functions():
    f = M.psi(M.h, M.t)
    assert vanishes(sp.Derivative(M.h * f, M.h) - f - M.h * sp.Derivative(f, M.h))[0]
    assert not vanishes(sp.Derivative(f, M.h) - sp.Derivative(f, (M.h, 2)))[0]


def test_exponent_and_limit():
    p, h, n = M.p, M.h, M.n
    assert sp.simplify(exponent_of(3 * h ** (1 - 1 / p) * h**2, h) - (3 - 1 / p)) == 0
    assert limit_positive((n / (n - 1)) ** (1 / p), n) == 1
