"""Auditor's lattice-dispersion exponents."""

import sympy as sp

from theory import model as M
from theory.lattice_dispersion import broadening, dispersion_relation


def test_dispersion_relation_of_the_chain():
    k, mu = sp.Symbol("k", positive=True), sp.Symbol("mu", positive=True)
    assert sp.simplify(dispersion_relation() - 4 * mu / M.m * sp.sin(k / 2) ** 2) == 0


def test_uniform_chain_airy_scaling():
    # p = 1: uniform chain, pulse width ~ n^(1/3) (Airy)
    assert broadening().period.subs(M.p, 1) == sp.Rational(1, 3)


def test_broadening_stops_at_p_three():
    assert broadening().growth_domain == sp.Interval.Ropen(1, 3)
    assert broadening().period.subs(M.p, 4) == 0


def test_pieces_and_agreement_domain():
    from theory.lattice_dispersion import agreement_domain, pieces

    expr = sp.Piecewise((1 - 1 / M.p, M.p < 3), (0, True))
    regions = [region for _, region in pieces(expr)]
    assert regions == [sp.Interval.Ropen(1, 3), sp.Interval(3, sp.oo)]
    assert agreement_domain(expr, 1 - 1 / M.p) == sp.Interval.Ropen(1, 3)
    assert agreement_domain(expr, 0) == sp.Interval(3, sp.oo)
    assert agreement_domain(expr, M.p).is_empty
