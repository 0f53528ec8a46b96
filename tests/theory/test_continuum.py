"""Continuum limit [HJK eq. 5] and normal-mode equation [HJK eq. 6]."""

import sympy as sp

from theory import model as M
from theory.bessel import eq6_coefficients
from theory.claims import by_id
from theory.continuum import asserted_psi_tt, continuum_limit
from theory.derivation import vanishes


def test_continuum_equals_eq5():
    c = by_id()
    derived = continuum_limit().result
    assert vanishes(asserted_psi_tt(c["eq5"].asserted,
                                    c["text:continuum-definitions"].asserted) - derived)[0]


def test_leading_power_of_a():
    # prefactor mu_1 a^(1/p + 1) / m: the a^1 terms of the difference cancel
    pre = continuum_limit().prefactor
    assert sp.simplify(sp.log(pre / (M.mu_1 / M.m)).expand(force=True)
                       - (1 + 1 / M.p) * sp.log(M.a)) == 0


def test_eq6_coefficients():
    co = eq6_coefficients(by_id())
    assert sp.simplify(co["u'"] - (1 - 1 / M.p) / M.h) == 0
    assert sp.simplify(co["u"] - M.zeta**2 / M.h ** (1 - 1 / M.p)) == 0
