"""The comparisons of the audit: one check per claim, each returning a computed Verdict.

A check re-derives the claim from the model (or from earlier claims) with the derivation
modules, compares the result with ``claim.asserted`` and maps the comparison to a verdict with
``theory.verdict.decide``.  Nothing here states a verdict without computing it.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.asymptotics import asymptotic_mode, group_velocity, hankel_rule_error
from theory.bessel import (
    bessel_residual,
    eq6_coefficients,
    match_bessel,
    normal_mode,
    parse_cylinder,
)
from theory.continuum import asserted_psi_tt, continuum_limit, string_speed
from theory.derivation import exponent_of, limit_positive, simplify_positive, vanishes
from theory.dimensions import (
    DIMENSIONLESS,
    MU_PROFILE,
    DimensionError,
    check_relation,
    dimension_of,
    format_dimension,
)
from theory.exponents import lattice_dispersion_exponents, mode_chain, paper_exponents
from theory.grain_velocity import (
    frequency_relation,
    period_and_wavelength,
    power_counting,
    solve_exponents,
)
from theory.lattice_dispersion import MU, K, W, broadening, dispersion_relation
from theory.linearization import (
    change_of_variable,
    force_constant,
    linearized_chain,
    nonlinearity_vanishes_for,
    second_to_first_ratio,
)
from theory.simulation import half_unit, numeric_check, z_score
from theory.units import grain_density, gravity, implied_modulus, impulse_strength
from theory.verdict import Z_AGREE, Verdict, decide

p, n, h = M.p, M.n, M.h
P_SAMPLES = [sp.Rational(k, 4) for k in range(4, 41)]  # p = 1, 5/4, ..., 10
# "<<" of [HJK eq. 4] read as: strain at most a tenth of the static overlap
WEAK_RATIO = sp.Rational(1, 10)
CHECKS: dict = {}


def check(claim_id: str):
    """Register the check of one claim."""
    def register(fn):
        CHECKS[claim_id] = fn
        return fn
    return register


def _v(claim, verdict, evidence, correction=None, rules=(), dims="n/a", numeric=None):
    return Verdict(claim.id, verdict, evidence, correction, tuple(rules), dims, numeric)


def _same(a, b) -> bool:
    return vanishes(sp.sympify(a) - sp.sympify(b))[0]


def _fmt(e) -> str:
    e = sp.powsimp(sp.sympify(e), force=True)
    only_p = e.free_symbols <= {p}
    return sp.sstr(sp.factor(e) if only_p and e.is_rational_function() and sp.count_ops(e) < 30
                   else e)


def _dims(lhs, rhs, functions=None) -> str:
    return check_relation(lhs, rhs, functions=functions)[1]


@lru_cache(maxsize=1)
def _chain():
    return mode_chain()


def _values() -> dict:
    return _chain()["values"]


def _value_subs() -> dict:
    v = _values()
    return {M.xi: v["xi"], M.gamma: v["gamma"], M.theta: v["theta"], M.nu: v["nu"]}


def _exp(name: str) -> sp.Expr:
    return paper_exponents()[name]


@lru_cache(maxsize=8)
def _lattice_pieces(name: str) -> tuple[tuple[sp.Expr, sp.Set], ...]:
    """(exponent, region of P_DOMAIN) for each branch of the lattice-dispersion exponent."""
    lat = lattice_dispersion_exponents()[name]
    pieces = lat.args if isinstance(lat, sp.Piecewise) else ((lat, True),)
    out, covered = [], sp.S.EmptySet
    for expr, cond in pieces:
        region = (M.P_DOMAIN if cond is sp.true else
                  sp.solveset(cond, p, sp.Interval.open(0, sp.oo)).intersect(M.P_DOMAIN))
        region = region - covered
        covered = covered | region
        out.append((expr, region))
    return tuple(out)


def _agreement_domain(asserted: sp.Expr, name: str):
    """The part of P_DOMAIN where the lattice-dispersion exponent equals ``asserted``."""
    domain = sp.S.EmptySet
    for expr, region in _lattice_pieces(name):
        if _same(expr, asserted):
            domain = domain | region
    return domain


def _set(s: sp.Set) -> str:
    """An interval as [a, b) etc."""
    if isinstance(s, sp.Interval):
        return (f"{'(' if s.left_open else '['}{s.start}, {s.end}"
                f"{')' if s.right_open else ']'}")
    return sp.sstr(s)


def _elsewhere(asserted: sp.Expr, name: str) -> str:
    """The lattice-dispersion exponents on the regions where they differ from ``asserted``."""
    return "; ".join(f"p in {_set(region)}: h^({_fmt(expr)})"
                     for expr, region in _lattice_pieces(name)
                     if not region.is_empty and not _same(expr, asserted))


def _physics(claim, claims, asserted, algebra_ok, algebra_note, name, numeric=None):
    """Verdict for an exponent the paper obtains by its exponent algebra [HJK eqs. 15-18]."""
    domain = _agreement_domain(asserted, name)
    beta_ok = _beta_relation_is_dominant(claims["text:beta-relation"].asserted["beta"])[0]
    if not algebra_ok or domain.is_empty:
        verdict = "fails"
    elif domain == M.P_DOMAIN:  # right everywhere: as derived, or after a corrected derivation
        verdict = decide(beta_ok, corrected=True)
    else:
        verdict = decide(True, regime=True)
    ev = (f"{algebra_note}; the beta relation it rests on "
          f"{'is' if beta_ok else 'is not'} the dominant balance of eq. 12; "
          f"lattice-dispersion re-derivation agrees on p in {_set(domain)}")
    corr = None if domain == M.P_DOMAIN else (
        f"re-derived (lattice dispersion) for p in {_set(domain)} only; "
        f"{_elsewhere(asserted, name)}")
    return _v(claim, verdict, ev, corr, ("solve a linear system", "power counting"),
              numeric=numeric)


# --- abstract and introduction -------------------------------------------------------------

@check("abstract:displacement")
def _abstract_displacement(c, claims):
    ok = _same(c.asserted["exponent"], _exp("displacement"))
    return _v(c, decide(ok), f"asserted {_fmt(c.asserted['exponent'])} vs envelope of eq. 9 "
              f"{_fmt(_exp('displacement'))}", rules=("asymptotic expansion",))


@check("abstract:grain-velocity")
def _abstract_velocity(c, claims):
    a = c.asserted["exponent"]
    ok = _same(a, _exp("grain_velocity"))
    note = f"asserted {_fmt(a)} vs eq. 15 algebra {_fmt(_exp('grain_velocity'))}"
    return _physics(c, claims, a, ok, note, "grain_velocity")


@check("abstract:phase-velocity")
def _abstract_phase(c, claims):
    ok = _same(c.asserted["exponent"], _exp("phase_velocity"))
    return _v(c, decide(ok), f"asserted {_fmt(c.asserted['exponent'])} vs constant phase of "
              f"eq. 9: {_fmt(_exp('phase_velocity'))}", rules=("constant phase",))


@check("abstract:combinations")
def _abstract_combinations(c, claims):
    sub = {sp.Symbol("e_v"): _exp("grain_velocity"), sp.Symbol("e_A"): _exp("displacement"),
           sp.Symbol("e_ph"): _exp("phase_velocity")}
    bad = [k for k in ("frequency", "period", "wavelength")
           if not _same(c.asserted[k].subs(sub), _exp(k))]
    return _v(c, decide(not bad), "omega = v/A, T = A/v, lambda = T v_ph reproduce eqs. 16-18"
              if not bad else f"combination does not give {bad}", rules=("substitute",))


@check("intro:goddard")
def _goddard(c, claims):
    e = _exp("phase_velocity").subs(p, c.asserted["p"])
    load = exponent_of(n * M.m * M.g, n)  # static load of contact n is n m g [HJK eq. 19]
    ok = _same(e, c.asserted["exponent"]) and _same(load, c.asserted["pressure_exponent_in_h"])
    return _v(c, decide(ok), f"eq. 11 exponent at p=3/2 is {e}; static load ~ n^{load}, so "
              f"P ~ h and v ~ P^{e}", rules=("substitute", "power counting"))


@check("intro:sinkovits-sen")
def _sinkovits(c, claims):
    ok = _same(c.asserted["exponent"], _exp("phase_velocity"))
    return _v(c, decide(ok), f"asserted {_fmt(c.asserted['exponent'])} vs eq. 11 "
              f"{_fmt(_exp('phase_velocity'))}", rules=("constant phase",))


@check("intro:elastic-constant")
def _intro_mu(c, claims):
    derived = exponent_of(force_constant(n), n)  # mu_n ~ n^(1-1/p) by linearization
    half_ok = _same(derived / 2, _exp("phase_velocity"))
    exact = _same(c.asserted["mu_exponent"], derived)
    verdict = decide(exact and half_ok, corrected=half_ok)
    return _v(c, verdict, f"linearized force constant ~ h^({_fmt(derived)}), asserted "
              f"h^({_fmt(c.asserted['mu_exponent'])}); sqrt(mu) ~ h^({_fmt(derived / 2)}) = v_ph",
              None if exact else f"mu ~ h^({_fmt(derived)})",
              ("expand to first order", "power counting"))


# --- model ---------------------------------------------------------------------------------

@check("eq1")
def _eq1(c, claims):
    ok, how = vanishes(c.asserted["rhs"] - M.equation_of_motion())
    real_at_hertz = sp.im((-1) ** M.HERTZ_P) == 0
    verdict = decide(ok, corrected=ok) if real_at_hertz else ("holds-with-correction" if ok
                                                              else "fails")
    return _v(c, verdict, f"-dV/dz_n of V = sum eta delta^(p+1)/(p+1) - m g z minus eq. 1: {how}; "
              f"(-1)^(3/2) = {sp.sstr((-1) ** M.HERTZ_P)}, so the law needs delta >= 0",
              "contact force eta*max(delta, 0)^p: no tension when grains separate (p = 3/2)"
              if ok and not real_at_hertz else None,
              ("differentiate", "compare"), _dims(M.m * M.z_ddot, c.asserted["rhs"]))


@check("text:overlap")
def _overlap(c, claims):
    ok = _same(c.asserted["delta_n"], M.overlap(M.z_n, M.z_next))
    return _v(c, decide(ok), "second bracket of eq. 1 is the contact between grains n and n+1: "
              "contact n lies below grain n (granaudit's indexing)", rules=("compare",),
              dims=_dims(c.asserted["delta_n"], M.Delta0))


@check("eq2")
def _eq2(c, claims):
    psi = c.asserted["psi_n"]
    r_free = change_of_variable(psi, "free-top").result
    r_eq3 = change_of_variable(psi, "eq3").result
    fixed = psi.replace(lambda e: isinstance(e, sp.Sum),
                        lambda e: sp.Sum(e.function, (e.limits[0][0], 1, e.limits[0][2] - 1)))
    r_fix = change_of_variable(fixed, "free-top").result
    ok_free, ok_eq3, ok_fix = (vanishes(r)[0] for r in (r_free, r_eq3, r_fix))
    verdict = decide(ok_free, corrected=ok_fix)
    ev = (f"psi_n - psi_(n-1) at rest, free top, contact n below grain n: {_fmt(r_free)}; "
          f"with the loads of eq. 3 (fixed top z_0 = 0 pressing with m g): {_fmt(r_eq3)}")
    corr = None if ok_free else ("sum over l = 1..n-1 (overlaps of the contacts above grain n); "
                                 "psi_n = z_n - z_n(rest)")
    rhs = psi
    return _v(c, verdict, ev, corr, ("equilibrium", "substitute"),
              _dims(M.z(n), rhs))


@check("text:change-of-variable")
def _change_exact(c, claims):
    linear_for = nonlinearity_vanishes_for()
    exact = linear_for.intersect(M.P_DOMAIN) == M.P_DOMAIN
    regime = not linear_for.is_empty
    verdict = decide(exact) if exact else ("regime-limited" if regime else "fails")
    return _v(c, verdict, f"d^2(eta delta^p)/d delta^2 = 0 only for p in {linear_for}; "
              "otherwise linear only to first order in the strains under eq. 4",
              "linear after expansion to first order in psi_n - psi_(n-1) (eq. 4)",
              ("differentiate", "expand to first order"))


def _mu_subs(expr, claims):
    mu_n = claims["text:mu_n"].asserted["mu_n"]
    mu_1 = claims["text:mu_1"].asserted["mu_1"]
    return expr.replace(M.mu, sp.Lambda(n, mu_n.subs(M.mu_1, mu_1)))


@check("eq3")
def _eq3(c, claims):
    rhs = sp.expand(_mu_subs(c.asserted["rhs"], claims))
    r_free = linearized_chain("free-top").first - rhs
    r_eq3 = linearized_chain("eq3").first - rhs
    ok_free, how_free = vanishes(r_free)
    ok_eq3, _ = vanishes(r_eq3)
    coeff_free = linearized_chain("free-top").first.coeff(M.psi_prev)
    ratio = limit_positive(coeff_free / rhs.coeff(M.psi_prev), n)
    corrected = ok_eq3 and ratio == 1
    verdict = decide(ok_free, corrected=corrected)
    ev = (f"first-order expansion of eq. 1 minus eq. 3, free top: {how_free}; with the loads of "
          f"eq. 3 (bond above grain n carries n m g): {'zero' if ok_eq3 else 'nonzero'}; "
          f"free-top/eq.-3 force constant of the bond above grain n -> {ratio} as n -> oo")
    corr = None if ok_free else ("free top: m psi_n'' = -mu_(n-1)(psi_n - psi_(n-1)) + "
                                 "mu_n(psi_(n+1) - psi_n), mu_0 = 0")
    return _v(c, verdict, ev, corr, ("substitute", "expand to first order", "limit"),
              _dims(M.m * M.psi_ddot, c.asserted["rhs"]))


@check("text:mu_n")
def _mu_n(c, claims):
    ratio = simplify_positive(force_constant(n) / force_constant(1))
    ok = _same(c.asserted["mu_n"] / M.mu_1, ratio)
    return _v(c, decide(ok), f"k(n m g)/k(m g) = {_fmt(ratio)} for k = d(eta delta^p)/d delta at "
              "rest (contact n, load n m g)", rules=("expand to first order",),
              dims=_dims(M.mu_1, c.asserted["mu_n"]))


@check("text:mu_1")
def _mu_1(c, claims):
    ok = _same(c.asserted["mu_1"], force_constant(1))
    return _v(c, decide(ok), f"p eta delta_1^(p-1) with delta_1 = (m g/eta)^(1/p) = "
              f"{_fmt(force_constant(1))}", rules=("expand to first order",),
              dims=_dims(M.mu_1, c.asserted["mu_1"]))


@check("eq4")
def _eq4(c, claims):
    scale = c.asserted["scale"]
    q_eq3 = simplify_positive(scale / M.static_overlap(n))
    q_free = simplify_positive(scale / M.static_overlap(n - 1))
    same_scale = _same(q_eq3, 1)
    # the free-top comparison only matters when the asserted scale is the bond's overlap
    lim = limit_positive(q_free, n) if same_scale else sp.nan
    worst = sp.Max(*[q_free.subs({n: 2, p: q}) for q in P_SAMPLES]) if same_scale else sp.nan
    ok = same_scale and lim == 1
    ratio = second_to_first_ratio(n)
    return _v(c, decide(ok), f"|2nd/1st order| of eta(delta - e)^p = |{_fmt(ratio)}| e; asserted "
              f"scale / overlap of the bond: {_fmt(q_eq3)} (eq. 3 loads), free top -> {lim}, "
              f"at most {sp.N(worst, 3)} (n = 2, p in [1, 10])",
              rules=("expand to first order", "limit"),
              dims=_dims(c.asserted["bond"], scale))


# --- continuum -----------------------------------------------------------------------------

@check("eq5")
def _eq5(c, claims):
    defs = claims["text:continuum-definitions"].asserted
    ok, how = vanishes(asserted_psi_tt(c.asserted, defs) - continuum_limit().result)
    return _v(c, decide(ok), f"psi_tt of eq. 5 minus Taylor expansion of eq. 3 in a "
              f"(leading order a^(1+1/p)): {how}", rules=("continuum limit", "substitute"),
              dims=_dims(c.asserted["lhs"], c.asserted["rhs"], {"mu": MU_PROFILE}))


@check("text:continuum-definitions")
def _continuum_defs(c, claims):
    d = c.asserted
    profile_ok = _same(force_constant(n), force_constant(1) * M.a ** (1 / p - 1)
                       * d["mu_h"].subs(h, n * M.a))
    rho_dim = check_relation(d["rho"], M.rho)[0]
    tau_dim = check_relation(d["tau_1"], M.tau_1)[0]
    ok = profile_ok and rho_dim and tau_dim
    return _v(c, decide(ok), f"mu_n = mu_1 a^(1/p-1) mu(n a): {profile_ok}; rho is mass/length: "
              f"{rho_dim}; tau_1 is a force: {tau_dim}",
              rules=("substitute", "dimensional analysis"),
              dims="consistent" if rho_dim and tau_dim else "inconsistent")


@check("text:string-speed")
def _string_speed(c, claims):
    c1 = string_speed(claims["text:continuum-definitions"].asserted, c.asserted["c_1"])
    omega = sp.sqrt(dispersion_relation().subs(MU, M.mu_1))
    long_wave = sp.limit(omega / K, K, 0) * M.a  # grains per time times grain spacing
    ok = _same(c1, long_wave)
    return _v(c, decide(ok), f"c_1 = {_fmt(c1)} vs long-wave speed of the chain a lim omega/k = "
              f"{_fmt(long_wave)}", rules=("dispersion relation", "limit"),
              dims=_dims(M.c_1, c1))


@check("text:normal-mode")
def _normal_mode_check(c, claims):
    arg = dimension_of(c.asserted["frequency"] * M.t)
    ok = all(sp.simplify(arg[b] - DIMENSIONLESS[b]) == 0 for b in arg)
    return _v(c, "not-checkable" if ok else "fails", "an ansatz; its phase Omega t is "
              f"{'dimensionless' if ok else 'not dimensionless'} with [zeta] from eq. 6",
              rules=("dimensional analysis",), dims="consistent" if ok else "inconsistent")


@check("eq6")
def _eq6(c, claims):
    co = eq6_coefficients(claims)
    defs = claims["text:continuum-definitions"].asserted
    c1 = string_speed(defs, claims["text:string-speed"].asserted["c_1"])
    derived = normal_mode(claims["text:normal-mode"].asserted["frequency"], c1).result
    ok, how = vanishes(derived - c.asserted["lhs"])
    damping = _fmt(co["u'"])
    return _v(c, decide(ok), f"normal mode in the continuum chain, divided by mu(h), minus eq. 6: "
              f"{how}; u' coefficient {damping}",
              rules=("separate variables", "substitute"),
              dims=_argument_dims(c.asserted["lhs"], "all terms of one dimension"))


# --- Bessel and Hankel ---------------------------------------------------------------------

def _text_values(claims) -> dict:
    xi = claims["text:xi"].asserted["xi"]
    gam = claims["text:gamma"].asserted["gamma"].subs(M.xi, xi)
    theta = claims["text:theta"].asserted["theta"].subs(M.gamma, gam)
    nu = claims["text:nu"].asserted["nu"].subs({M.xi: xi, M.gamma: gam})
    return {M.xi: xi, M.gamma: gam, M.theta: theta, M.nu: nu}


@check("eq7")
def _eq7(c, claims):
    X, kind, NU, TH, G = parse_cylinder(c.asserted["u"])
    vals = _text_values(claims)
    res = bessel_residual(*(sp.sympify(e).subs(vals) for e in (X, NU, TH, G)),
                          eq6_coefficients(claims))
    solves = res == 0 or vanishes(res)[0]
    outgoing = kind == 1
    verdict = decide(solves and outgoing, corrected=solves)
    dims = _argument_dims(c.asserted["u"].subs(vals))
    return _v(c, verdict, f"h^xi C_nu(theta h^gamma) in eq. 6, C'' reduced by Bessel's equation "
              f"(DLMF 10.13): residual {sp.sstr(res)}; H^({kind}) with exp(-i omega t) travels "
              f"{'down (+h)' if outgoing else 'up'}",
              None if outgoing or not solves else "H^(1) for the wave travelling to +h",
              ("match to Bessel's equation", "substitute"), dims)


def _argument_dims(expr, what: str = "arguments of exp and H dimensionless") -> str:
    """Dimensional check of an expression (sums of like terms, pure-number arguments)."""
    try:
        d = dimension_of(expr)
    except DimensionError as exc:
        return f"inconsistent: {exc}"
    return f"consistent ({what}) [{format_dimension(d)}]"


def _param(c, key, derived):
    ok = _same(c.asserted[key], derived)
    return ok, f"{key}: asserted {_fmt(c.asserted[key])}, matched {_fmt(derived)}"


@check("text:xi")
def _xi(c, claims):
    ok, ev = _param(c, "xi", match_bessel(eq6_coefficients(claims)).values["xi"])
    return _v(c, decide(ok), ev + " (1 - 2 xi = h * coefficient of u')",
              rules=("match to Bessel's equation",))


@check("text:gamma")
def _gamma(c, claims):
    v = match_bessel(eq6_coefficients(claims)).values
    ok1 = _same(c.asserted["gamma"].subs(M.xi, v["xi"]), v["gamma"])
    ok2 = _same(c.asserted["gamma_p"], v["gamma"])
    return _v(c, decide(ok1 and ok2), f"gamma from 2 gamma - 2 = exponent of the u coefficient: "
              f"{_fmt(v['gamma'])}; 1/2 + xi: {ok1}; (1 + 1/p)/2: {ok2}",
              rules=("match to Bessel's equation",))


@check("text:theta")
def _theta(c, claims):
    v = match_bessel(eq6_coefficients(claims)).values
    ok = _same(c.asserted["theta"].subs(M.gamma, v["gamma"]), v["theta"])
    return _v(c, decide(ok), f"(theta gamma)^2 = zeta^2: theta = {_fmt(v['theta'])}",
              rules=("match to Bessel's equation",),
              dims=_dims(M.theta, c.asserted["theta"].subs(M.gamma, v["gamma"])))


@check("text:nu")
def _nu(c, claims):
    v = match_bessel(eq6_coefficients(claims)).values
    ok1 = _same(c.asserted["nu"].subs({M.xi: v["xi"], M.gamma: v["gamma"]}), v["nu"])
    ok2 = _same(c.asserted["nu_p"], v["nu"])
    return _v(c, decide(ok1 and ok2), f"no 1/h^2 term: xi^2 = nu^2 gamma^2, nu = {_fmt(v['nu'])}; "
              f"xi/gamma: {ok1}; 1/(1+p): {ok2}", rules=("match to Bessel's equation",))


@check("eq8")
def _eq8(c, claims):
    sub = _value_subs()
    derived = _chain()["mode"].u
    ok, how = vanishes(simplify_positive(c.asserted["u"].subs(sub) / derived) - 1)
    nus = [1 / (1 + q) for q in P_SAMPLES[::4]]
    err = hankel_rule_error(nus, 500.0)
    rule_ok = err < 1e-3  # first correction |4 nu^2 - 1|/(8 z) <= 2.5e-4 at z = 500
    return _v(c, decide(ok and rule_ok), f"eq. 8 / (h^xi times DLMF 10.17.5) - 1: {how}; rule "
              f"checked at z = 500 for nu = 1/(1+p), p = 1..10: max rel. error {err:.2e}",
              rules=("asymptotic expansion",), dims=_argument_dims(c.asserted["u"].subs(sub)))


@check("eq9")
def _eq9(c, claims):
    sub = _value_subs()
    ratio = simplify_positive(c.asserted["psi"].subs(sub) / _chain()["mode"].psi)
    lr = sp.expand_log(sp.log(ratio), force=True)
    const_h = _same(sp.diff(lr, h), 0)
    const_t = _same(sp.diff(lr, M.t), 0)
    return _v(c, decide(const_h and const_t), f"eq. 9 / (u of eq. 8 times exp(-i Omega t)) is "
              f"{'independent' if const_h and const_t else 'not independent'} of h and t "
              f"(ratio {_fmt(ratio)})", rules=("substitute",),
              dims=_argument_dims(c.asserted["psi"].subs(sub)))


@check("eq10")
def _eq10(c, claims):
    sym = asymptotic_mode({"xi": M.xi, "gamma": M.gamma, "theta": M.theta, "nu": M.nu},
                          M.omega).amplitude_exponent
    ok1 = _same(c.asserted["exponent_xi_gamma"], sym)
    ok2 = _same(c.asserted["exponent"], _chain()["mode"].amplitude_exponent)
    return _v(c, decide(ok1 and ok2), f"envelope exponent h d log|u|/dh = {_fmt(sym)} "
              f"({ok1}); with xi, gamma: {_fmt(_chain()['mode'].amplitude_exponent)} ({ok2})",
              rules=("asymptotic expansion", "power counting"))


@check("eq11")
def _eq11(c, claims):
    derived = _chain()["phase"].v_ph
    ok, how = vanishes(c.asserted["v_ph"] - derived)
    return _v(c, decide(ok), f"-Phi_t/Phi_h of eq. 9 = {_fmt(derived)}; minus eq. 11: {how}",
              rules=("constant phase",), dims=_dims(M.v_ph, c.asserted["v_ph"]))


@check("text:group-velocity")
def _group(c, claims):
    g = group_velocity(_chain()["mode"].phase)
    exact = _same(exponent_of(g.result, h) - _exp("phase_velocity"),
                  c.asserted["group_minus_phase_exponent"]) and _same(g.curvature, 0)
    lattice = simplify_positive(sp.diff(sp.sqrt(dispersion_relation().subs(MU, M.m * W**2)), K)
                                / (sp.sqrt(dispersion_relation().subs(MU, M.m * W**2)) / K))
    lattice_exact = _same(lattice, 1)
    return _v(c, decide(exact, regime=not lattice_exact), f"continuum: v_g/v_ph = {g.ratio}, "
              f"d2omega/dk2 = {g.curvature}; discrete chain (eq. 3): v_g/v_ph = {_fmt(lattice)}",
              "linear only for wavelengths >> grain spacing; lattice dispersion broadens the pulse"
              if not lattice_exact else None, ("dispersion relation",))


# --- grain velocity and exponent algebra ---------------------------------------------------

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
    return _v(c, decide(ok), f"eq. 5 with v = psi_t is eq. 12 times {_fmt(const)}, "
              f"{'a constant' if const_ok else 'not constant'} (set to 1 by the paper)",
              rules=("substitute",),
              dims=f"{dim_ev}; with the dropped factor: "
                   f"{'consistent' if restored else 'inconsistent'}")


@check("eq13")
def _eq13(c, claims):
    ok = _same(c.asserted["amplitude_exponent"], _exp("displacement"))
    return _v(c, "not-checkable" if ok else "fails", f"ansatz; amplitude exponent "
              f"{'equals' if ok else 'differs from'} eq. 10", rules=("compare",))


@check("eq14")
def _eq14(c, claims):
    coeff = c.asserted["phase"].coeff(M.phi)
    phase_ok = coeff.is_real is False or coeff == sp.I
    kind = "a phase" if phase_ok else "a real factor, not a phase"
    return _v(c, "not-checkable", "ansatz; the phase difference phi enters as "
              f"exp({sp.sstr(coeff)}*phi), {kind}",
              None if phase_ok else "exp(i k h - i omega t + i phi)", ("compare",))


@check("text:wavenumber")
def _wavenumber(c, claims):
    ok, ev = check_relation(c.asserted["k"], M.k)
    inv_ok, _ = check_relation(1 / c.asserted["k"], M.k)
    return _v(c, decide(ok, corrected=inv_ok), f"k h must be dimensionless: [k] vs [1/L]: {ev}",
              None if ok else f"k(h) = {sp.sstr(1 / c.asserted['k'])}", ("dimensional analysis",),
              ev)


@lru_cache(maxsize=4)
def _power_counting(k_def):
    return power_counting(_exp("displacement"), exponent_of(force_constant(n), n),
                          _exp("phase_velocity"), k_def)


@lru_cache(maxsize=8)
def _beta_relation_is_dominant(beta_rel):
    """(``beta_rel`` is the dominant balance of eq. 12 with k = omega/v_ph, the matches found).

    Dominance is judged at the paper's own alpha [HJK eq. 16] for p in [1, 10].
    """
    alpha_star = _exp("frequency")
    found = []
    conventions = (("k = v_ph/omega", M.v_ph / M.omega), ("k = omega/v_ph", M.omega / M.v_ph))
    for label, k_def in conventions:
        pc = _power_counting(k_def)
        at = {name: e.subs(M.alpha, alpha_star) for name, e in pc.terms.items()}
        dominant = max(at, key=lambda name: at[name].subs(p, 2))
        if not all(_same(sp.Max(*[at[x].subs(p, q) for x in at]), at[dominant].subs(p, q))
                   for q in P_SAMPLES[::6]):
            dominant = None
        for name, rel in pc.relations.items():
            if _same(rel, beta_rel):
                found.append((label, name, name == dominant))
        found.append((label, "dominant", dominant, pc.relations.get(dominant)))
    ok = any(len(f) == 3 and f[0] == "k = omega/v_ph" and f[2] for f in found)
    return ok, found


@check("text:beta-relation")
def _beta(c, claims):
    ok, found = _beta_relation_is_dominant(c.asserted["beta"])
    matches = [f"the '{f[1]}' term with {f[0]}{' (dominant)' if f[2] else ' (subdominant)'}"
               for f in found if len(f) == 3]
    dom = [f for f in found if len(f) == 4 and f[0] == "k = omega/v_ph"][0]
    degenerate = _same(sp.solve(sp.Eq(M.alpha, frequency_relation(_exp("displacement"))),
                                M.beta)[0], dom[3])
    same = ", the same relation as omega ~ v/psi: the two equations are dependent"
    ev = (f"asserted relation is {', '.join(matches) or 'no term of eq. 12'}; "
          f"with k = omega/v_ph the dominant '{dom[2]}' balance gives beta = {_fmt(dom[3])}"
          f"{same if degenerate else ''}")
    return _v(c, decide(ok), ev, None if ok else f"dominant balance: beta = {_fmt(dom[3])}; "
              "the exponents need a second, independent argument (e.g. lattice dispersion)",
              ("power counting", "dimensional analysis"))


@check("text:alpha-relation")
def _alpha(c, claims):
    derived = frequency_relation(_exp("displacement"))
    ok = _same(c.asserted["alpha"], derived)
    return _v(c, decide(ok), f"v = psi_t ~ omega psi: alpha = beta - a_psi = {_fmt(derived)}",
              rules=("power counting",))


def _solved(claims):
    sol = solve_exponents(claims["text:beta-relation"].asserted["beta"],
                          claims["text:alpha-relation"].asserted["alpha"])
    return sol


def _sweep(observable, p_values):
    return {"observable": observable, "p_values": [float(q) for q in p_values], "v_i": 0.1,
            "N": 2000, "theory": "paper", "alternative": "lattice-dispersion"}


@check("eq15")
def _eq15(c, claims):
    sol = _solved(claims).solution
    ok = sol is not None and _same(sol[M.beta], c.asserted["exponent"])
    return _physics(c, claims, c.asserted["exponent"], ok, f"solving the two relations: beta = "
                    f"{_fmt(sol[M.beta]) if sol else 'no unique solution'}", "grain_velocity",
                    _sweep("v_max", [1.25, 1.5, 2, 2.5, 4, 6]))


@check("eq16")
def _eq16(c, claims):
    sol = _solved(claims).solution
    ok = sol is not None and _same(sol[M.alpha], c.asserted["exponent"])
    return _physics(c, claims, c.asserted["exponent"], ok, f"solving the two relations: alpha = "
                    f"{_fmt(sol[M.alpha]) if sol else 'no unique solution'}", "frequency",
                    _sweep("T_max", [1.25, 1.5, 2, 2.5, 4, 6]))


def _t_lambda(claims):
    sol = _solved(claims).solution
    return period_and_wavelength(_exp("displacement"), sol[M.beta], sol[M.alpha],
                                 _exp("phase_velocity"))


@check("eq17")
def _eq17(c, claims):
    d = _t_lambda(claims)
    ok = _same(d["T=A/v"], c.asserted["exponent"]) and _same(d["T=1/omega"], c.asserted["exponent"])
    return _physics(c, claims, c.asserted["exponent"], ok, f"A/v: {_fmt(d['T=A/v'])}, 1/omega: "
                    f"{_fmt(d['T=1/omega'])}", "period", _sweep("T_max", [1.25, 1.5, 2, 2.5, 4, 6]))


@check("eq18")
def _eq18(c, claims):
    d = _t_lambda(claims)
    ok = _same(d["lambda"], c.asserted["exponent"])
    return _physics(c, claims, c.asserted["exponent"], ok, f"T v_ph: {_fmt(d['lambda'])}",
                    "wavelength", _sweep("N_lead", [1.25, 1.5, 2, 2.5, 4, 6]))


@check("text:wavelength-independent-of-p")
def _lambda_p(c, claims):
    paper = sp.diff(_exp("wavelength"), p)
    ok = _same(paper, c.asserted["d_exponent_dp"])
    domain = _agreement_domain(_exp("wavelength"), "wavelength")
    regime = domain != M.P_DOMAIN
    return _v(c, decide(ok, regime=regime), f"d/dp of the eq. 18 exponent = {paper}; lattice "
              f"dispersion: independent of p only on {_set(domain)}",
              f"p-independent for p in {_set(domain)} only; "
              f"{_elsewhere(_exp('wavelength'), 'wavelength')}"
              if regime else None, ("differentiate",))


# --- simulation ----------------------------------------------------------------------------

@check("text:chain-length")
def _chain_length(c, claims):
    units = claims["text:units-g"].asserted
    grain = claims["text:grain"].asserted
    dens = grain_density(units, grain)
    eta_val = claims["text:elastic-constant"].asserted["eta"].subs(p, M.HERTZ_P)
    N = c.asserted["N"]
    d_N = sp.N((N / eta_val) ** (1 / M.HERTZ_P), 4)  # m = g = 1 in program units
    # long-wave speed a sqrt(mu_N/m) at the bottom (text after [HJK eq. 5]), m = g = 1
    mu_N = force_constant(N).subs({M.p: M.HERTZ_P, M.m: 1, M.g: 1, M.eta: eta_val})
    speed = sp.N(grain["diameter"] * sp.sqrt(mu_N) * units["length_m"] / units["time_s"], 3)
    size_mm = sp.N(dens["diameter_m"] * 1000, 3)
    d_um = sp.N(d_N * units["length_m"] * 1e6, 3)
    strain = sp.N(d_N / grain["diameter"], 3)
    return _v(c, "not-checkable", f"a parameter: {N} grains of {size_mm} mm "
              f"= {sp.N(N * dens['diameter_m'], 3)} m; bottom overlap (p=3/2) {d_N} program units "
              f"= {d_um} um, strain {strain}; sound speed there {speed} m/s",
              rules=("unit conversion",))


@check("text:units-g")
def _units_g(c, claims):
    gr = gravity(c.asserted)
    dev = abs(gr["g_program"] - c.asserted["g"])
    exact = dev <= gr["relative_rounding"]
    lo, hi = gr["normal_g_range"]
    plausible = lo <= gr["g_implied_SI"] <= hi
    return _v(c, decide(exact, corrected=plausible), f"9.80665 m/s^2 in these units is "
              f"{sp.N(gr['g_program'], 6)} (|g-1| = {sp.N(dev, 2)} vs rounding "
              f"{sp.N(gr['relative_rounding'], 2)}); g = 1 exactly for "
              f"{sp.N(gr['g_implied_SI'], 6)} m/s^2, the normal gravity at latitude "
              f"{gr['latitude_deg']} deg (GRS80; Seoul "
              f"37.57 N: {gr['normal_g_seoul']})",
              None if exact else f"g = 1 holds for local g = {sp.N(gr['g_implied_SI'], 5)} m/s^2; "
              f"with standard gravity g = {sp.N(gr['g_program'], 5)}", ("unit conversion",))


@check("text:grain")
def _grain(c, claims):
    dens = grain_density(claims["text:units-g"].asserted, c.asserted)
    ok = dens["density_if_diameter"] <= dens["densest_solid"]
    radius_ok = dens["density_if_radius"] <= dens["densest_solid"]
    return _v(c, decide(ok, corrected=radius_ok), f"a 1 mm sphere of 2.36e-5 kg has density "
              f"{dens['density_if_diameter']} kg/m^3 (densest solid, osmium: "
              f"{dens['densest_solid']}); with 100 as the radius "
              f"{dens['density_if_radius']} kg/m^3",
              None if ok else "physical only if 100 is the radius (2 mm grains); the diameter "
              "does not enter eq. 1 (Delta_0 cancels in the overlaps)", ("unit conversion",))


@check("text:elastic-constant")
def _elastic(c, claims):
    mod = implied_modulus(claims["text:units-g"].asserted, claims["text:grain"].asserted,
                          c.asserted["eta"])
    ok = _same(c.asserted["eta"].subs(p, M.HERTZ_P), sp.Rational(5, 2) * c.asserted["b"])
    return _v(c, "not-checkable" if ok else "fails", f"a parameter; at p=3/2 eta = "
              f"{mod['eta_SI']} N/m^1.5, i.e. E/(1-nu^2) = {mod['E_plane_if_diameter']} Pa for "
              f"d = 1 mm ({mod['E_plane_if_radius']} Pa if R = 1 mm; Johnson eq. 4.22); steel "
              f"{mod['typical']['steel']}, glass {mod['typical']['glass']} Pa: a soft material",
              rules=("unit conversion",))


@check("eq19")
def _eq19(c, claims):
    F = sp.Function("F")
    j = sp.Symbol("j", integer=True, nonnegative=True)
    # rest of grain j in eq. 1: F(j) - F(j-1) = m g (F: force eta delta^p of contact j), free top
    load = sp.rsolve(F(j) - F(j - 1) - M.m * M.g, F(j), {F(0): 0}).subs(j, n)
    ok = _same(c.asserted["lhs"], load) and _same(c.asserted["rhs"],
                                                   M.contact_force(M.delta_n))
    grain_ok = _same(c.asserted["contact_above_grain"] - 1, n)
    return _v(c, decide(ok and grain_ok), f"eq. 1 at rest with a free top: eta delta_n^p = "
              f"{load} for contact n (below grain n, above grain {n + 1})",
              rules=("equilibrium", "solve a linear system"),
              dims=_dims(c.asserted["lhs"], c.asserted["rhs"]))


@check("text:weak-impulse")
def _weak(c, claims):
    eta_val = claims["text:elastic-constant"].asserted["eta"]
    beta = _exp("grain_velocity").subs(p, M.HERTZ_P)
    imp = impulse_strength(c.asserted["v_i"], eta_val, beta, WEAK_RATIO)
    weak = imp["ratio_top"] <= WEAK_RATIO
    decays = imp["decay_exponent"] < 0
    units = claims["text:units-g"].asserted
    v_si = sp.N(c.asserted["v_i"] * units["length_m"] / units["time_s"], 3)
    verdict = decide(weak) if weak else ("regime-limited" if decays else "fails")
    return _v(c, verdict, f"strain/overlap v/sqrt(p n g delta_n) at the top contact (p=3/2): "
              f"{imp['ratio_top']} {'<=' if weak else '>'} {WEAK_RATIO}; it falls as "
              f"n^({imp['decay_exponent']}) below {WEAK_RATIO} for n > "
              f"{imp['depth_below_threshold']}; v_i = {v_si} m/s",
              None if weak else "eq. 4 holds only deeper than grain ~"
              f"{sp.ceiling(imp['depth_below_threshold'])}; the top of the chain is "
              "strongly nonlinear",
              ("unit conversion", "power counting"))


def _fit(c, claims):
    a = c.asserted
    theory, z = z_score(a["observable"], a["value"], a["err"], a["p"])
    req = numeric_check(a)
    digits = int(-sp.floor(sp.log(a["err"], 10)))  # as quoted: the error's last decimal
    return _v(c, "needs-numerics", f"theory at p=3/2: {sp.sstr(theory)} = {sp.N(theory, 4)}, "
              f"paper's fit {float(a['value']):.{digits}f}±{float(a['err']):.{digits}f}: "
              f"z = {sp.N(z, 3)}; the harness must reproduce the fit", rules=("statistics",),
              numeric=req)


for _cid in ("text:fit-displacement", "text:fit-grain-velocity", "text:fit-period",
             "text:fit-wavelength"):
    CHECKS[_cid] = _fit


@check("text:fit-agreement")
def _agreement(c, claims):
    zs = {}
    for cid in ("text:fit-displacement", "text:fit-grain-velocity", "text:fit-period",
                "text:fit-wavelength"):
        a = claims[cid].asserted
        zs[a["observable"]] = z_score(a["observable"], a["value"], a["err"], c.asserted["p"])[1]
    worst = max(abs(z) for z in zs.values())
    ok = worst <= Z_AGREE
    chi2 = sum(z**2 for z in zs.values())
    return _v(c, decide(ok), "z = (fit - theory)/err: " + ", ".join(
        f"{k} {sp.N(z, 3)}" for k, z in zs.items()) + f"; chi^2 = {sp.N(chi2, 3)} for 4; "
        f"|z| <= {Z_AGREE}", rules=("statistics",))


@check("text:fig2-caption")
def _fig2(c, claims):
    text = {claims[cid].asserted["observable"]: claims[cid].asserted["value"]
            for cid in ("text:fit-displacement", "text:fit-grain-velocity")}
    tol = {"A_max": half_unit("-0.0835"), "v_max": half_unit("-0.250")}
    ok = all(abs(c.asserted[k] - text[k]) <= tol[k] for k in tol)
    return _v(c, decide(ok), "caption slopes vs the fitted exponents of the text, to the "
              "caption's rounding", rules=("compare",))


def _fig3(c, claims, p_values):
    lat = lattice_dispersion_exponents()
    pap = paper_exponents()
    diffs = {float(q): {o: float(lat[o].subs(p, q) - pap[o].subs(p, q))
                        for o in ("displacement", "grain_velocity")} for q in p_values}
    req = {"observables": list(c.asserted["observables"]), "p_values": [float(q) for q in p_values],
           "v_i": 0.1, "N": 2000, "theory": "paper", "alternative": "lattice-dispersion"}
    differ = sorted({name for q in p_values for name in _names_differ(q)})
    return _v(c, "needs-numerics", "lattice dispersion differs from the paper in "
              f"{differ or 'none'} at these p; lattice-dispersion minus paper grain-velocity "
              "exponent: "
              + ", ".join(f"p={q:g}: {d['grain_velocity']:+.3f}" for q, d in diffs.items())
              + "; displacement: " + ", ".join(f"{d['displacement']:+.3f}" for d in diffs.values())
              + "; decided by simulated sweeps over p (harness)",
              rules=("compare",), numeric=req)


def _names_differ(q) -> list[str]:
    """Exponents where the lattice-dispersion set differs from the paper's at p = q."""
    lat, pap = lattice_dispersion_exponents(), paper_exponents()
    return [k for k in pap if lat[k].subs(p, q) - pap[k].subs(p, q) != 0]


@check("text:fig3-fit")
def _fig3_fit(c, claims):
    return _fig3(c, claims, [1, sp.Rational(5, 4), sp.Rational(3, 2), sp.Rational(7, 4), 2])


@check("text:fig3-deviation")
def _fig3_dev(c, claims):
    return _fig3(c, claims, [sp.Rational(5, 2), 3, 4, 5, 6])


@check("text:fig3-cause")
def _fig3_cause(c, claims):
    """Nonlinearity as the cause: only a run at an impulse weak enough to be linear can tell."""
    ps = [sp.Rational(5, 2), 3, 4, 5, 6]
    req = {"observables": list(c.asserted["observables"]), "p_values": [float(q) for q in ps],
           "v_i": 0.1, "N": 2000, "cause": c.asserted["cause"], "theory": "paper"}
    return _v(c, "needs-numerics", "a deviation caused by nonlinearity must vanish as v_i -> 0, "
              "where eq. 1 is linear to first order; decided by simulating the same p at a "
              "weak impulse (harness)", rules=("compare",), numeric=req)


def lattice_summary() -> str:
    """One line on the auditor's alternative derivation."""
    b = broadening()
    return f"T^3 ~ int c^-3 dn grows as n^({b.growth_exponent}) for p in {b.growth_domain}"
