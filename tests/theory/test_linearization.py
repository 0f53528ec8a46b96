"""Change of variable [HJK eq. 2] and linearization [HJK eq. 3] [HJK eq. 4]."""

import sympy as sp

from theory import model as M
from theory.claims import by_id
from theory.derivation import vanishes
from theory.linearization import (
    change_of_variable,
    force_constant,
    linearized_chain,
    nonlinearity_vanishes_for,
    second_to_first_ratio,
)


def test_mu_1_of_the_paper():
    mu_1 = M.m * M.p * M.g * (M.eta / (M.m * M.g)) ** (1 / M.p)
    assert vanishes(force_constant(1) - mu_1)[0]


def test_zeroth_order_vanishes_in_both_conventions():
    for conv in M.CONVENTIONS:
        assert vanishes(linearized_chain(conv).zeroth)[0]


def test_paper_sum_is_zero_only_with_eq3_loads():
    psi = by_id()["eq2"].asserted["psi_n"]
    assert vanishes(change_of_variable(psi, "eq3").result)[0]
    assert not vanishes(change_of_variable(psi, "free-top").result)[0]


def test_exactly_linear_only_for_p_one():
    assert nonlinearity_vanishes_for() == sp.FiniteSet(1)
    assert sp.simplify(second_to_first_ratio(M.n).subs(M.p, 1)) == 0
