"""Checks of the exponent algebra [HJK eq. 12] [HJK eq. 13] [HJK eq. 14] [HJK eq. 15]
[HJK eq. 16] [HJK eq. 17] [HJK eq. 18] and the text between them.

An exponent the paper obtains by its algebra is judged three ways: the algebra itself, the
relation for beta it rests on (is it the dominant balance of eq. 12?), and the auditor's
lattice-dispersion re-derivation (on which p does it agree?).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.checks.comparison import fmt, formula, interval, power, same
from theory.checks.registry import check, verdict
from theory.continuum import continuum_limit
from theory.derivation import Derivation, exponent_of, vanishes
from theory.dimensions import MU_PROFILE, check_relation
from theory.exponents import OBSERVABLE_EXPONENTS, lattice_dispersion_exponents, paper_exponents
from theory.exponents import exponent as _exp
from theory.grain_velocity import (
    PHYSICAL,
    dominant_balance,
    frequency_relation,
    period_and_wavelength,
    power_counting,
    solve_exponents,
)
from theory.lattice_dispersion import agreement_domain, pieces
from theory.linearization import force_constant
from theory.request import NumericRequest
from theory.simulation import EXPONENT_P, scenes
from theory.verdict import decide

p, n, h = M.p, M.n, M.h
SIMULATED = {name: obs for obs, name in OBSERVABLE_EXPONENTS.items()}  # exponent -> observable


def _mu_exponent() -> sp.Expr:
    return exponent_of(force_constant(n), n)


def balance(beta_rel):
    """[HJK eq. 12]'s dominant balance against the relation ``beta_rel`` for beta."""
    return dominant_balance(beta_rel, _exp("displacement"), _mu_exponent(),
                            _exp("phase_velocity"), _exp("frequency"))


def _domain(asserted, name):
    return agreement_domain(lattice_dispersion_exponents()[name], asserted)


def _elsewhere(asserted: sp.Expr, name: str) -> str:
    """The lattice-dispersion exponents on the regions where they differ from ``asserted``."""
    return "; ".join(f"for p in {interval(region)} lattice dispersion gives {power('h', expr)}"
                     for expr, region in pieces(lattice_dispersion_exponents()[name])
                     if not region.is_empty and not same(expr, asserted))


@lru_cache(maxsize=8)
def _solved(beta_rel, alpha_rel) -> Derivation:
    return solve_exponents(beta_rel, alpha_rel)


def solved(claims) -> Derivation:
    """The two relations for alpha and beta solved [HJK eq. 15] [HJK eq. 16]."""
    return _solved(claims["text:beta-relation"].asserted["beta"],
                   claims["text:alpha-relation"].asserted["alpha"])


@lru_cache(maxsize=16)
def _exponent_story(name: str, beta_rel, alpha_rel) -> Derivation:
    words = name.replace("_", " ")
    d = Derivation(f"the {words} exponent", list(_solved(beta_rel, alpha_rel).steps))
    d.add("substitute", ["eq13", "eq14"], paper_exponents()[name],
          f"the {words} exponent as the paper derives it")
    d.add("dispersion relation", ["eq3"], lattice_dispersion_exponents()[name],
          "the same exponent from the lattice dispersion of eq. 3 (the auditor's derivation, "
          "in the section on the leading pulse)")
    return d


def exponent_story(name: str, claims) -> Derivation:
    """The exponent ``name`` by the paper's algebra and by lattice dispersion (one object)."""
    return _exponent_story(name, claims["text:beta-relation"].asserted["beta"],
                           claims["text:alpha-relation"].asserted["alpha"])


def judged(c, claims, asserted, algebra_ok, algebra_note, name, request=None):
    """Verdict for an exponent the paper obtains by its exponent algebra [HJK eq. 15]
    [HJK eq. 16] [HJK eq. 17] [HJK eq. 18]."""
    domain = _domain(asserted, name)
    beta_ok = balance(claims["text:beta-relation"].asserted["beta"]).holds
    if not algebra_ok or domain.is_empty:
        outcome = "fails"
    else:  # right on ``domain``; "invalid-derivation" where the paper's algebra cannot give it
        outcome = decide(True, regime=domain != M.P_DOMAIN, derivation_ok=beta_ok)
    ev = (f"{algebra_note}; the beta relation it rests on "
          f"{'is' if beta_ok else 'is not'} the dominant balance of eq. 12; "
          f"lattice-dispersion re-derivation agrees on p in {interval(domain)}")
    corr = None if domain == M.P_DOMAIN else (
        f"the lattice-dispersion formula equals the paper's for p in {interval(domain)} only "
        f"(whether either holds as h -> oo is the depth study's); {_elsewhere(asserted, name)}")
    return verdict(c, outcome, ev, corr, ("solve a linear system", "power counting"),
                   request=request, derivation=exponent_story(name, claims),
                   finding=None if beta_ok else "exponent-algebra")


@check("eq12")
def _eq12(c, claims):
    cont = continuum_limit()
    mu_h = claims["text:continuum-definitions"].asserted["mu_h"]
    lhs = c.asserted["lhs"].subs(M.v(h, M.t), sp.Derivative(M.psi(h, M.t), M.t)).doit()
    rhs = c.asserted["rhs"].replace(M.mu, sp.Lambda(h, mu_h)).doit()
    const = cont.prefactor
    const_ok = not ({h, M.t} & const.free_symbols)
    ok = const_ok and vanishes(cont.result - const * rhs)[0] and lhs == sp.Derivative(
        M.psi(h, M.t), (M.t, 2))
    consistent, dim_ev = check_relation(c.asserted["lhs"], c.asserted["rhs"],
                                        functions={"mu": MU_PROFILE})
    restored, _ = check_relation(c.asserted["lhs"], const * c.asserted["rhs"],
                                 functions={"mu": MU_PROFILE})
    d = Derivation("eq. 12 from eq. 5")
    d.add("substitute", ["eq12"], lhs, "left side with v = psi_t")
    d.add("substitute", ["eq12", "text:continuum-definitions"], rhs,
          "right side with the profile mu(h) of the text")
    d.add("continuum limit", ["eq3", "eq5"], cont.result, "psi_tt from the continuum limit")
    d.add("compare", ["eq5", "eq12"], const, "the factor between them, set to 1 by the paper")
    # a dropped dimensional factor is a correction, not "holds" beside inconsistent dimensions
    return verdict(c, decide(ok and consistent, corrected=ok and restored),
                   f"eq. 5 with v = psi_t is eq. 12 times {fmt(const)}, "
                   f"{'a constant' if const_ok else 'not constant'} (set to 1 by the paper)",
                   None if consistent or not restored else
                   f"dv/dt = {fmt(const)} d/dh[mu(h) d psi/dh]: the factor carries the "
                   "dimensions (units where it is 1)",
                   rules=("substitute",),
                   dims=f"{dim_ev}; with the dropped factor: "
                        f"{'consistent' if restored else 'inconsistent'}", derivation=d)


@check("eq13")
def _eq13(c, claims):
    asserted, derived = c.asserted["amplitude_exponent"], _exp("displacement")
    ok = same(asserted, derived)
    d = Derivation("amplitude of the ansatz of eq. 13")
    d.add("power counting", ["eq10"], derived, "the envelope exponent of eq. 10")
    d.add("compare", ["eq13", "eq10"], sp.simplify(asserted - derived),
          "the ansatz's amplitude exponent minus eq. 10's")
    return verdict(c, "not-checkable" if ok else "fails", f"ansatz; amplitude exponent "
                   f"{'equals' if ok else 'differs from'} eq. 10", rules=("compare",),
                   derivation=d)


@check("eq14")
def _eq14(c, claims):
    coeff = c.asserted["phase"].coeff(M.phi)
    phase_ok = coeff.is_real is False or coeff == sp.I
    kind = "a phase" if phase_ok else "a real factor, not a phase"
    d = Derivation.single("phase of the ansatz of eq. 14", "compare", ["eq14"],
                          sp.exp(coeff * M.phi), "the factor phi enters by: exp(i phi) for a phase")
    return verdict(c, "not-checkable" if phase_ok else "holds-with-correction",
                   "ansatz; the phase difference phi enters as "
                   + formula(f"exp({sp.sstr(coeff)}*phi)", sp.exp(coeff * M.phi,
                                                                   evaluate=False))
                   + f", {kind}",
                   None if phase_ok else formula(
                       "exp(i k h - i omega t + i phi)",
                       sp.exp(sp.I * (M.k * M.h - M.omega * M.t + M.phi))), ("compare",),
                   derivation=d)


@check("text:wavenumber")
def _wavenumber(c, claims):
    ok, ev = check_relation(c.asserted["k"], M.k)
    inv_ok, _ = check_relation(1 / c.asserted["k"], M.k)
    return verdict(c, decide(ok, corrected=inv_ok), f"k h must be dimensionless: [k] vs [1/L]: "
                   f"{ev}", None if ok else f"k(h) = {fmt(1 / c.asserted['k'])}",
                   ("dimensional analysis",), ev, finding=None if ok else "exponent-algebra")


@check("text:beta-relation")
def _beta(c, claims):
    b = balance(c.asserted["beta"])
    matches = [f"the '{term}' term with {label}{' (dominant)' if top else ' (subdominant)'}"
               for label, term, top in b.matches]
    top, relation = b.dominant[PHYSICAL]
    degenerate = same(sp.solve(sp.Eq(M.alpha, frequency_relation(_exp("displacement"))),
                               M.beta)[0], relation)
    dependent = ", the same relation as omega ~ v/psi: the two equations are dependent"
    ev = (f"asserted relation is {', '.join(matches) or 'no term of eq. 12'}; "
          f"with k = omega/v_ph the dominant '{top}' balance gives beta = {fmt(relation)}"
          f"{dependent if degenerate else ''}")
    d = power_counting(_exp("displacement"), _mu_exponent(), _exp("phase_velocity"),
                       M.omega / M.v_ph)
    return verdict(c, decide(b.holds), ev, None if b.holds else
                   f"dominant balance: beta = {fmt(relation)}; the exponents need a second, "
                   "independent argument (e.g. lattice dispersion)",
                   ("power counting", "dimensional analysis"), derivation=d,
                   finding=None if b.holds else "exponent-algebra")


@check("text:alpha-relation")
def _alpha(c, claims):
    derived = frequency_relation(_exp("displacement"))
    ok = same(c.asserted["alpha"], derived)
    d = Derivation.single("frequency relation", "power counting", ["eq13", "eq14"], derived,
                          "alpha = beta - a")
    return verdict(c, decide(ok), f"v = psi_t ~ omega psi: alpha = beta - a_psi = {fmt(derived)}",
                   rules=("power counting",), derivation=d)


def _over_p(claims, name: str) -> NumericRequest:
    """The simulations that would show the exponent ``name`` across p."""
    return NumericRequest("exponent-over-p", (SIMULATED[name],), scenes(claims, EXPONENT_P),
                          theory="paper", alternative="lattice-dispersion")


@check("eq15")
def _eq15(c, claims):
    sol = solved(claims).solution
    ok = sol is not None and same(sol[M.beta], c.asserted["exponent"])
    return judged(c, claims, c.asserted["exponent"], ok, f"solving the two relations: beta = "
                  f"{fmt(sol[M.beta]) if sol else 'no unique solution'}", "grain_velocity",
                  _over_p(claims, "grain_velocity"))


@check("eq16")
def _eq16(c, claims):
    sol = solved(claims).solution
    ok = sol is not None and same(sol[M.alpha], c.asserted["exponent"])
    return judged(c, claims, c.asserted["exponent"], ok, f"solving the two relations: alpha = "
                  f"{fmt(sol[M.alpha]) if sol else 'no unique solution'}", "frequency",
                  _over_p(claims, "period"))


def _t_lambda(claims):
    sol = solved(claims).solution
    return period_and_wavelength(_exp("displacement"), sol[M.beta], sol[M.alpha],
                                 _exp("phase_velocity"))


@check("eq17")
def _eq17(c, claims):
    d = _t_lambda(claims)
    ok = same(d["T=A/v"], c.asserted["exponent"]) and same(d["T=1/omega"], c.asserted["exponent"])
    return judged(c, claims, c.asserted["exponent"], ok, f"A/v: {fmt(d['T=A/v'])}, 1/omega: "
                  f"{fmt(d['T=1/omega'])}", "period", _over_p(claims, "period"))


@check("eq18")
def _eq18(c, claims):
    d = _t_lambda(claims)
    ok = same(d["lambda"], c.asserted["exponent"])
    return judged(c, claims, c.asserted["exponent"], ok, f"T v_ph: {fmt(d['lambda'])}",
                  "wavelength", _over_p(claims, "wavelength"))


@check("text:wavelength-independent-of-p")
def _lambda_p(c, claims):
    paper = sp.diff(_exp("wavelength"), p)
    ok = same(paper, c.asserted["d_exponent_dp"])
    domain = _domain(_exp("wavelength"), "wavelength")
    regime = domain != M.P_DOMAIN
    d = Derivation.single("p dependence of the wavelength", "differentiate", ["eq18"],
                          sp.diff(lattice_dispersion_exponents()["wavelength"], p),
                          "d/dp of the lattice-dispersion exponent")
    return verdict(c, decide(ok, regime=regime), f"d/dp of the eq. 18 exponent = {paper}; "
                   f"lattice dispersion: independent of p only on {interval(domain)}",
                   f"p-independent for p in {interval(domain)} only; "
                   f"{_elsewhere(_exp('wavelength'), 'wavelength')}"
                   if regime else None, ("differentiate",), derivation=d)
