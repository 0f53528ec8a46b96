"""Change of variable [HJK eq. 2], linearization [HJK eq. 3] [HJK eq. 4] and the force constants.

All for an interior grain n with the bond above it (contact n-1 in granaudit's indexing) and the
bond below it (contact n); ``convention`` is "free-top" (granaudit, the text after [HJK eq. 1],
[HJK eq. 19]) or "eq3" (the loads implied by [HJK eq. 2] [HJK eq. 3]: bond above grain n
carries n m g).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.derivation import Derivation, simplify_positive, tidy

EPS = sp.Symbol("epsilon", positive=True)  # bookkeeping for the order of small oscillations


def force_constant(load_count: sp.Expr) -> sp.Expr:
    """Force constant ``d(eta delta^p)/d delta`` at rest, load ``load_count m g`` [HJK eq. 3]."""
    d = sp.Symbol("delta", positive=True)
    return simplify_positive(sp.diff(M.contact_force(d), d).subs(d, M.static_overlap(load_count)))


def _sum_increment(expr: sp.Expr) -> sp.Expr:
    """``expr(n) - expr(n-1)`` for an expression with sums ``sum_{l=1}^{U(n)} f(l)``, U' = 1."""
    total = sp.S(0)
    rest = expr
    for s in expr.atoms(sp.Sum):
        (var, lower, upper), = s.limits
        if sp.simplify(upper - upper.subs(M.n, M.n - 1)) != 1:
            raise ValueError(f"sum upper limit must grow by one with n: {s}")
        total += s.function.subs(var, upper)
        rest = rest.subs(s, 0)
    return total + (rest - rest.subs(M.n, M.n - 1))


def change_of_variable(asserted_psi: sp.Expr, convention: str) -> Derivation:
    """Increment ``psi_n - psi_{n-1}`` at rest of the asserted change of variable [HJK eq. 2].

    A change of variable that measures displacements from equilibrium must give zero.
    """
    d = Derivation(f"change of variable, {convention}")
    inc = d.add("substitute", ["eq2"], _sum_increment(asserted_psi))
    inc = d.add("equilibrium", ["eq1", "eq19"],
                inc.subs(M.z(M.n), M.z(M.n - 1) + M.equilibrium_increment(M.n, convention)),
                "z_n - z_{n-1} at rest")
    d.add("compare", ["0"], simplify_positive(inc))
    return d


def exact_bond_force(convention: str, eps: sp.Expr = EPS) -> sp.Expr:
    """Right side of [HJK eq. 1] in displacements from rest; ``eps`` scales the bond strains."""
    above = M.static_overlap(M.bond_above_load(M.n, convention))
    below = M.static_overlap(M.bond_above_load(M.n + 1, convention))
    e_above = eps * (M.psi_n - M.psi_prev)
    e_below = eps * (M.psi_next - M.psi_n)
    return M.eta * ((above - e_above) ** M.p - (below - e_below) ** M.p) + M.m * M.g


@lru_cache(maxsize=4)
def linearized_chain(convention: str) -> Derivation:
    """Expand [HJK eq. 1] to first order in the bond strains: the chain of [HJK eq. 3]."""
    d = Derivation(f"linearized chain, {convention}")
    exact = d.add("substitute", ["eq1", "eq2"], exact_bond_force(convention))
    zeroth = d.add("equilibrium", ["eq19"], tidy(exact.subs(EPS, 0)),
                   "zeroth order vanishes at rest", key="equilibrium")
    first = sp.diff(exact, EPS).subs(EPS, 0)
    first = d.add("expand to first order", ["eq1"], sp.expand(tidy(first)))
    d.zeroth = zeroth
    d.first = first
    return d


def second_to_first_ratio(load_count: sp.Expr) -> sp.Expr:
    """|2nd-order / 1st-order| term of ``eta (delta - e)^p`` per unit strain e: (p-1)/(2 delta)."""
    d = sp.Symbol("delta", positive=True)
    e = sp.Symbol("e", positive=True)
    f = M.contact_force(d - e)
    first = sp.diff(f, e).subs(e, 0)
    second = sp.diff(f, e, 2).subs(e, 0) / 2
    return simplify_positive((second / first).subs(d, M.static_overlap(load_count)))


def nonlinearity_vanishes_for() -> sp.Set:
    """The p for which [HJK eq. 1] is exactly linear in the strains (second derivative zero)."""
    d = sp.Symbol("delta", positive=True)
    second = sp.diff(M.contact_force(d), d, 2)
    coefficient = sp.simplify(second / (M.eta * d ** (M.p - 2)))
    return sp.solveset(coefficient, M.p, sp.Interval.open(0, sp.oo))
