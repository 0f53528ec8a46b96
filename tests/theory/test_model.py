"""The model [HJK eq. 1], its indexing and equilibrium [HJK eq. 19]."""

import pytest
import sympy as sp

from theory import model as M


def test_equation_of_motion_from_potential_is_eq1():
    rhs = M.eta * ((M.Delta0 - (M.z_n - M.z_prev)) ** M.p
                   - (M.Delta0 - (M.z_next - M.z_n)) ** M.p) + M.m * M.g
    assert sp.simplify(M.equation_of_motion() - rhs) == 0


def test_equilibrium_increment_uses_bond_above():
    # free top: the bond above grain 1 carries nothing, the one above grain 2 carries m g
    assert M.equilibrium_increment(1) == M.Delta0
    assert M.equilibrium_increment(2) == M.Delta0 - (M.m * M.g / M.eta) ** (1 / M.p)
    assert M.bond_above_load(M.n, "eq3") - M.bond_above_load(M.n, "free-top") == 1


def test_unknown_convention_rejected():
    with pytest.raises(ValueError):
        M.bond_above_load(M.n, "fixed")


def test_static_overlap_balances_load():
    assert sp.simplify(M.contact_force(M.static_overlap(M.n)) - M.n * M.m * M.g) == 0
