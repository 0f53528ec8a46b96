"""Dimensional analysis with symbolic exponents on sympy's SI dimension system."""

import pytest
import sympy as sp

from theory import model as M
from theory.dimensions import DimensionError, check_relation, dimension_of


def test_contact_law_is_a_force():
    ok, ev = check_relation(M.m * M.g, M.eta * M.Delta0**M.p)
    assert ok, ev


def test_wavenumber_v_over_omega_is_a_length():
    assert not check_relation(M.k, M.v_ph / M.omega)[0]
    assert check_relation(M.k, M.omega / M.v_ph)[0]


def test_dimensionful_exponent_and_sum_rejected():
    with pytest.raises(DimensionError):
        dimension_of(sp.exp(M.h))
    with pytest.raises(DimensionError):
        dimension_of(M.h + M.t)


def test_undeclared_symbol_rejected():
    with pytest.raises(DimensionError):
        dimension_of(sp.Symbol("q"))
