"""Depth exponents of grain velocity and frequency by power counting: [HJK eq. 12]
[HJK eq. 13] [HJK eq. 14] [HJK eq. 15] [HJK eq. 16] [HJK eq. 17] [HJK eq. 18].

The paper sets ``omega ~ h^alpha``, ``v ~ h^beta``, ``psi ~ h^(a_psi) exp(i k h - i omega t)``
[HJK eq. 13] [HJK eq. 14], balances ``dv/dt = d/dh[mu dpsi/dh]`` [HJK eq. 12] and
``omega ~ v/psi``, and solves the two linear relations for (alpha, beta) [HJK eq. 15]
[HJK eq. 16].  ``balance_terms`` redoes the power counting of [HJK eq. 12] term by term, for
a wavenumber ``k ~ h^s``; ``dominant_balance`` says which term dominates.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.derivation import Derivation, exponent_of, simplify_positive, vanishes

S = sp.Symbol("s", real=True)  # exponent of k(h)


@lru_cache(maxsize=8)
def balance_terms(a_psi: sp.Expr, mu_exp: sp.Expr) -> dict[str, sp.Expr]:
    """Depth exponents of the terms of ``d/dh[h^mu_exp d/dh (h^a_psi e^(i kappa h^(s+1)))]``.

    Each term is written relative to the common phase factor; the names say which factors the
    two h-derivatives produced: "k k" (both on the phase), "k/h" (one on the phase, one on a power
    of h), "1/h^2" (none on the phase).
    """
    kappa = sp.Symbol("kappa", positive=True)
    A, B = sp.symbols("A B", real=True)  # generic exponents, substituted at the end
    h = M.h
    phase = sp.exp(sp.I * kappa * h ** (S + 1))
    psi = h**A * phase
    expr = sp.expand(sp.powsimp(sp.diff(h**B * sp.diff(psi, h), h) / phase, force=True))
    out: dict[str, sp.Expr] = {}
    for term in sp.Add.make_args(expr):
        power_of_kappa = sp.degree(term, kappa)
        name = {2: "k k", 1: "k/h", 0: "1/h^2"}[int(power_of_kappa)]
        exponent = exponent_of(term.subs(kappa, 1), h)
        out[name] = sp.expand(exponent.subs({A: a_psi, B: mu_exp}))
    return out


def relation_from_balance(term_exponent: sp.Expr) -> sp.Expr:
    """``beta`` from ``h^(alpha+beta) ~ h^term`` (LHS: ``dv/dt ~ omega v``; term includes a_psi)."""
    return sp.solve(sp.Eq(M.alpha + M.beta, term_exponent), M.beta)[0]


def wavenumber_exponent(k_def: sp.Expr, vph_exp: sp.Expr) -> sp.Expr:
    """Exponent s of ``k(h)`` from a definition in v_ph and omega (``omega ~ h^alpha``)."""
    hk = k_def.subs({M.v_ph: M.h**vph_exp, M.omega: M.h**M.alpha})
    return simplify_positive(exponent_of(hk, M.h))


@lru_cache(maxsize=8)
def power_counting(a_psi, mu_exp, vph_exp, k_def) -> Derivation:
    """The relations for beta that [HJK eq. 12] gives, one per term of its right side."""
    d = Derivation("power counting of eq. 12")
    s_val = d.add("substitute", ["text:wavenumber", "eq11", "eq16"],
                  wavenumber_exponent(k_def, vph_exp),
                  "the exponent of h in k(h) h, with k(h) as the text defines it")
    terms = balance_terms(a_psi, mu_exp)
    terms = {name: sp.expand(e.subs(S, s_val)) for name, e in terms.items()}
    d.add("power counting", ["eq12", "eq13", "eq14"], terms,
          "each term of eq. 12's right side (named by its factor) against the left side: "
          "the exponent of h its balance leaves")
    d.relations = {name: sp.expand(relation_from_balance(e)) for name, e in terms.items()}
    d.s = s_val
    d.terms = terms
    return d


def frequency_relation(a_psi: sp.Expr) -> sp.Expr:
    """``alpha`` from ``omega ~ v / psi``: alpha = beta - a_psi."""
    return sp.expand(M.beta - a_psi)


def solve_exponents(beta_rel: sp.Expr, alpha_rel: sp.Expr) -> Derivation:
    """Solve ``beta = beta_rel(alpha)``, ``alpha = alpha_rel(beta)`` [HJK eq. 15] [HJK eq. 16]."""
    d = Derivation("exponents of v and omega")
    system = [sp.Eq(M.beta, beta_rel), sp.Eq(M.alpha, alpha_rel)]
    sol = sp.solve(system, [M.alpha, M.beta], dict=True)
    d.add("solve a linear system", ["text:beta-relation", "text:alpha-relation"], sol)
    d.solution = sol[0] if len(sol) == 1 and len(sol[0]) == 2 else None
    matrix, _ = sp.linear_eq_to_matrix([e.lhs - e.rhs for e in system], [M.alpha, M.beta])
    d.rank = matrix.rank()
    return d


def period_and_wavelength(a_psi, beta_val, alpha_val, vph_exp) -> dict[str, sp.Expr]:
    """``T = A/v``, ``1/omega`` and ``lambda = T v_ph`` exponents [HJK eq. 17] [HJK eq. 18]."""
    return {"T=A/v": sp.expand(a_psi - beta_val), "T=1/omega": sp.expand(-alpha_val),
            "lambda": sp.expand(-alpha_val + vph_exp)}


# the two readings of the paper's wavenumber [HJK eq. 14]: as written, and as omega / v_ph
CONVENTIONS = (("k = v_ph/omega", M.v_ph / M.omega), ("k = omega/v_ph", M.omega / M.v_ph))
PHYSICAL = "k = omega/v_ph"


@dataclass(frozen=True)
class Balance:
    """Which terms of [HJK eq. 12] a relation for beta balances, and which term dominates.

    ``matches``: (convention, term, whether that term dominates) for each term whose balance
    gives the relation; ``dominant``: convention -> (dominant term or None, its relation).
    """

    holds: bool
    matches: tuple[tuple[str, str, bool], ...]
    dominant: dict


def _dominant_term(terms: dict, p_samples) -> str | None:
    """The term with the largest depth exponent at every sampled p (None if it changes)."""
    dominant = max(terms, key=lambda name: terms[name].subs(M.p, 2))
    for q in p_samples:
        top = sp.Max(*[terms[x].subs(M.p, q) for x in terms])
        if not vanishes(top - terms[dominant].subs(M.p, q))[0]:
            return None
    return dominant


@lru_cache(maxsize=8)
def dominant_balance(beta_rel, a_psi, mu_exp, vph_exp, alpha_star) -> Balance:
    """Whether ``beta_rel`` is the dominant balance of [HJK eq. 12] with k = omega/v_ph.

    Dominance is judged at the paper's own alpha [HJK eq. 16] (``alpha_star``) on
    ``M.P_SAMPLES[::6]`` (p = 1 to 10).
    """
    matches, dominant = [], {}
    for label, k_def in CONVENTIONS:
        pc = power_counting(a_psi, mu_exp, vph_exp, k_def)
        at = {name: e.subs(M.alpha, alpha_star) for name, e in pc.terms.items()}
        top = _dominant_term(at, M.P_SAMPLES[::6])
        matches += [(label, name, name == top) for name, rel in pc.relations.items()
                    if vanishes(sp.sympify(rel) - sp.sympify(beta_rel))[0]]
        dominant[label] = (top, pc.relations.get(top))
    holds = any(label == PHYSICAL and is_top for label, _, is_top in matches)
    return Balance(holds, tuple(matches), dominant)
