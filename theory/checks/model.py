"""Checks of the model: the equation of motion and its linearization [HJK eq. 1] [HJK eq. 2]
[HJK eq. 3] [HJK eq. 4]."""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.checks.comparison import dims, fmt, formula, same
from theory.checks.registry import check, verdict
from theory.derivation import Derivation, limit_positive, simplify_positive, vanishes
from theory.linearization import (
    change_of_variable,
    force_constant,
    linearized_chain,
    nonlinearity_vanishes_for,
    second_to_first_ratio,
)
from theory.verdict import decide

n = M.n


# symbols the corrections' formulas name (typeset by sympy, theory/checks/comparison.formula)
_DELTA, _Z_N, _Z_REST = sp.symbols("delta z_n z_n^{rest}")
_MU_PREV, _MU_N, _MU_0 = sp.symbols("mu_{n-1} mu_n mu_0")
_BOND = formula("psi_n - psi_(n-1)", M.psi_n - M.psi_prev)  # the overlap change of a bond


@check("eq1")
def _eq1(c, claims):
    ok, how = vanishes(c.asserted["rhs"] - M.equation_of_motion())
    real_at_hertz = sp.im((-1) ** M.HERTZ_P) == 0
    outcome = decide(ok, corrected=ok) if real_at_hertz else ("holds-with-correction" if ok
                                                              else "fails")
    d = Derivation.single("equation of motion", "differentiate", ["V"], M.equation_of_motion(),
                          "m z_n'' = -dV/dz_n")
    return verdict(c, outcome, f"-dV/dz_n of V = sum eta delta^(p+1)/(p+1) - m g z minus eq. 1: "
                   f"{how}; " + formula(f"(-1)^(3/2) = {sp.sstr((-1) ** M.HERTZ_P)}",
                                        sp.Pow(-1, M.HERTZ_P, evaluate=False),
                                        (-1) ** M.HERTZ_P) + ", so the law needs "
                   "delta >= 0",
                   "contact force " + formula("eta*max(delta, 0)^p",
                                              M.eta * sp.Max(_DELTA, 0) ** M.p)
                   + ": no pulling force when grains separate (p = 3/2)"
                   if ok and not real_at_hertz else None,
                   ("differentiate", "compare"), dims(M.m * M.z_ddot, c.asserted["rhs"]),
                   derivation=d)


@check("text:overlap")
def _overlap(c, claims):
    ok = same(c.asserted["delta_n"], M.overlap(M.z_n, M.z_next))
    d = Derivation.single("overlap", "definition", ["eq1"], M.overlap(M.z_n, M.z_next))
    return verdict(c, decide(ok), "second bracket of eq. 1 is the contact between grains n and "
                   "n+1: contact n lies below grain n (granaudit's indexing)", rules=("compare",),
                   dims=dims(c.asserted["delta_n"], M.Delta0), derivation=d)


@check("eq2")
def _eq2(c, claims):
    psi = c.asserted["psi_n"]
    free = change_of_variable(psi, "free-top")
    r_free = free.result
    r_eq3 = change_of_variable(psi, "eq3").result
    fixed = psi.replace(lambda e: isinstance(e, sp.Sum),
                        lambda e: sp.Sum(e.function, (e.limits[0][0], 1, e.limits[0][2] - 1)))
    r_fix = change_of_variable(fixed, "free-top").result
    ok_free, ok_eq3, ok_fix = (vanishes(r)[0] for r in (r_free, r_eq3, r_fix))
    ev = (_BOND + f" at rest, free top, contact n below grain n: {fmt(r_free)}; "
          f"with the loads of eq. 3 (fixed top z_0 = 0 pressing with m g): {fmt(r_eq3)}")
    corr = None if ok_free else ("sum over l = 1..n-1 (overlaps of the contacts above grain n); "
                                 + formula("psi_n = z_n - z_n(rest)", M.psi_n,
                                           _Z_N - _Z_REST))
    return verdict(c, decide(ok_free, corrected=ok_fix), ev, corr, ("equilibrium", "substitute"),
                   dims(M.z(n), psi), derivation=free,
                   finding=None if ok_free else "contact-indexing")


@check("text:change-of-variable")
def _change_exact(c, claims):
    linear_for = nonlinearity_vanishes_for()
    exact = linear_for.intersect(M.P_DOMAIN) == M.P_DOMAIN
    regime = not linear_for.is_empty
    outcome = decide(exact) if exact else ("regime-limited" if regime else "fails")
    return verdict(c, outcome, f"d^2(eta delta^p)/d delta^2 = 0 only for p in {linear_for}; "
                   "otherwise linear only to first order in the strains under eq. 4",
                   "linear after expansion to first order in " + _BOND + " (eq. 4)",
                   ("differentiate", "expand to first order"))


def _mu_subs(expr, claims):
    mu_n = claims["text:mu_n"].asserted["mu_n"]
    mu_1 = claims["text:mu_1"].asserted["mu_1"]
    return expr.replace(M.mu, sp.Lambda(n, mu_n.subs(M.mu_1, mu_1)))


@check("eq3")
def _eq3(c, claims):
    rhs = sp.expand(_mu_subs(c.asserted["rhs"], claims))
    chain = linearized_chain("free-top")
    ok_free, how_free = vanishes(chain.first - rhs)
    ok_eq3, _ = vanishes(linearized_chain("eq3").first - rhs)
    ratio = limit_positive(chain.first.coeff(M.psi_prev) / rhs.coeff(M.psi_prev), n)
    ev = (f"first-order expansion of eq. 1 minus eq. 3, free top: {how_free}; with the loads of "
          f"eq. 3 (bond above grain n carries n m g): {'zero' if ok_eq3 else 'nonzero'}; "
          f"free-top/eq.-3 force constant of the bond above grain n -> {ratio} as n -> oo")
    corr = None if ok_free else ("free top: " + formula(
        "m psi_n'' = -mu_(n-1)(psi_n - psi_(n-1)) + mu_n(psi_(n+1) - psi_n)",
        M.m * M.psi_ddot, -_MU_PREV * (M.psi_n - M.psi_prev)
        + _MU_N * (M.psi_next - M.psi_n)) + ", " + formula("mu_0 = 0", _MU_0, 0))
    return verdict(c, decide(ok_free, corrected=ok_eq3 and ratio == 1), ev, corr,
                   ("substitute", "expand to first order", "limit"),
                   dims(M.m * M.psi_ddot, c.asserted["rhs"]),
                   derivation=chain.part("equilibrium"),
                   finding=None if ok_free else "contact-indexing")


@check("text:mu_n")
def _mu_n(c, claims):
    ratio = simplify_positive(force_constant(n) / force_constant(1))
    ok = same(c.asserted["mu_n"] / M.mu_1, ratio)
    d = Derivation.single("force constant ratio", "expand to first order", ["eq1"],
                          sp.simplify(force_constant(n) / force_constant(1)), "mu_n / mu_1")
    return verdict(c, decide(ok), f"k(n m g)/k(m g) = {fmt(ratio)} for k = d(eta delta^p)/d delta "
                   "at rest (contact n, load n m g)", rules=("expand to first order",),
                   dims=dims(M.mu_1, c.asserted["mu_n"]), derivation=d)


@check("text:mu_1")
def _mu_1(c, claims):
    ok = same(c.asserted["mu_1"], force_constant(1))
    d = Derivation.single("force constant of the top contact", "expand to first order", ["eq1"],
                          force_constant(1))
    return verdict(c, decide(ok), f"p eta delta_1^(p-1) with delta_1 = (m g/eta)^(1/p) = "
                   f"{fmt(force_constant(1))}", rules=("expand to first order",),
                   dims=dims(M.mu_1, c.asserted["mu_1"]), derivation=d)


@check("eq4")
def _eq4(c, claims):
    scale = c.asserted["scale"]
    q_eq3 = simplify_positive(scale / M.static_overlap(n))
    q_free = simplify_positive(scale / M.static_overlap(n - 1))
    same_scale = same(q_eq3, 1)
    # the free-top comparison only matters when the asserted scale is the bond's overlap
    lim = limit_positive(q_free, n) if same_scale else sp.nan
    worst = sp.Max(*[q_free.subs({n: 2, M.p: q}) for q in M.P_SAMPLES]) if same_scale else sp.nan
    ok = same_scale and lim == 1
    ratio = second_to_first_ratio(n)
    d = Derivation.single("order of the expansion", "expand to first order", ["eq1"], ratio,
                          "|2nd / 1st order| per unit strain")
    return verdict(c, decide(ok), f"|2nd/1st order| of eta(delta - e)^p = |{fmt(ratio)}| e; "
                   f"asserted scale / overlap of the bond: {fmt(q_eq3)} (eq. 3 loads), free top "
                   f"-> {lim}, at most {sp.N(worst, 3)} (n = 2, p in [1, 10])",
                   rules=("expand to first order", "limit"),
                   dims=dims(c.asserted["bond"], scale), derivation=d)
