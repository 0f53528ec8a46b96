"""Checks of the Bessel and Hankel chain [HJK eq. 7] [HJK eq. 8] [HJK eq. 9] [HJK eq. 10]
[HJK eq. 11] and the text between them (xi, gamma, theta, nu; the group velocity)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.asymptotics import asymptotic_mode, group_velocity, hankel_rule_error
from theory.bessel import bessel_residual, eq6_coefficients, match_bessel, parse_cylinder
from theory.checks.comparison import agree, argument_dims, dims, fmt, formula, same
from theory.checks.registry import check, verdict
from theory.derivation import Derivation, exponent_of, simplify_positive, vanishes
from theory.exponents import exponent
from theory.lattice_dispersion import MU, K, W, dispersion_relation
from theory.mode_chain import mode_chain
from theory.verdict import decide

h = M.h
# the first correction of DLMF 10.17.5, |4 nu^2 - 1|/(8 z), is at most 2.5e-4 at z = 500
HANKEL_Z, HANKEL_RTOL = 500.0, 1e-3


@lru_cache(maxsize=4)
def _matched(coefficients: tuple) -> Derivation:
    return match_bessel(dict(coefficients))


def bessel_matching(claims) -> Derivation:
    """The matching of [HJK eq. 6] to Bessel's equation: one object for equal coefficients,
    shared by the claims that rest on it (eq. 7, xi, gamma, theta, nu)."""
    return _matched(tuple(eq6_coefficients(claims).items()))


def _value_subs() -> dict:
    v = mode_chain().values
    return {M.xi: v["xi"], M.gamma: v["gamma"], M.theta: v["theta"], M.nu: v["nu"]}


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
    return verdict(c, decide(solves and outgoing, corrected=solves),
                   f"h^xi C_nu(theta h^gamma) in eq. 6, C'' reduced by Bessel's equation "
                   f"(DLMF 10.13): residual {sp.sstr(res)}; H^({kind}) with exp(-i omega t) "
                   f"travels {'down (+h)' if outgoing else 'up'}",
                   None if outgoing or not solves else "H^(1) for the wave travelling to +h",
                   ("match to Bessel's equation", "substitute"),
                   argument_dims(c.asserted["u"].subs(vals)), derivation=bessel_matching(claims))


def _param(c, key, derived):
    ok = same(c.asserted[key], derived)
    return ok, f"{key}: asserted {fmt(c.asserted[key])}, matched {fmt(derived)}"


@check("text:xi")
def _xi(c, claims):
    d = bessel_matching(claims)
    ok, ev = _param(c, "xi", d.values["xi"])
    return verdict(c, decide(ok), ev + " (1 - 2 xi = h * coefficient of u')",
                   rules=("match to Bessel's equation",), derivation=d)


@check("text:gamma")
def _gamma(c, claims):
    d = bessel_matching(claims)
    v = d.values
    ok1 = same(c.asserted["gamma"].subs(M.xi, v["xi"]), v["gamma"])
    ok2 = same(c.asserted["gamma_p"], v["gamma"])
    return verdict(c, decide(ok1 and ok2), f"gamma from 2 gamma - 2 = exponent of the u "
                   f"coefficient: {fmt(v['gamma'])}; 1/2 + xi {agree(ok1)}; (1 + 1/p)/2 "
                   f"{agree(ok2)}",
                   rules=("match to Bessel's equation",), derivation=d)


@check("text:theta")
def _theta(c, claims):
    d = bessel_matching(claims)
    v = d.values
    ok = same(c.asserted["theta"].subs(M.gamma, v["gamma"]), v["theta"])
    return verdict(c, decide(ok), f"(theta gamma)^2 = zeta^2: theta = {fmt(v['theta'])}",
                   rules=("match to Bessel's equation",),
                   dims=dims(M.theta, c.asserted["theta"].subs(M.gamma, v["gamma"])),
                   derivation=d)


@check("text:nu")
def _nu(c, claims):
    d = bessel_matching(claims)
    v = d.values
    ok1 = same(c.asserted["nu"].subs({M.xi: v["xi"], M.gamma: v["gamma"]}), v["nu"])
    ok2 = same(c.asserted["nu_p"], v["nu"])
    return verdict(c, decide(ok1 and ok2), f"no 1/h^2 term: xi^2 = nu^2 gamma^2, nu = "
                   f"{fmt(v['nu'])}; xi/gamma {agree(ok1)}; 1/(1+p) {agree(ok2)}",
                   rules=("match to Bessel's equation",), derivation=d)


@check("eq8")
def _eq8(c, claims):
    mode = mode_chain().mode
    ok, how = vanishes(simplify_positive(c.asserted["u"].subs(_value_subs()) / mode.u) - 1)
    nus = [1 / (1 + q) for q in M.P_SAMPLES[::4]]
    err = hankel_rule_error(nus, HANKEL_Z)
    rule_ok = err < HANKEL_RTOL
    return verdict(c, decide(ok and rule_ok), f"eq. 8 / (h^xi times DLMF 10.17.5) - 1: {how}; "
                   f"rule checked at z = 500 for nu = 1/(1+p), p = 1..10: max rel. error "
                   f"{err:.2e}", rules=("asymptotic expansion",),
                   dims=argument_dims(c.asserted["u"].subs(_value_subs())),
                   derivation=mode.part("hankel", "hankel"))


@check("eq9")
def _eq9(c, claims):
    mode = mode_chain().mode
    ratio = simplify_positive(c.asserted["psi"].subs(_value_subs()) / mode.psi)
    lr = sp.expand_log(sp.log(ratio), force=True)
    const_h = same(sp.diff(lr, h), 0)
    const_t = same(sp.diff(lr, M.t), 0)
    return verdict(c, decide(const_h and const_t), f"eq. 9 / (u of eq. 8 times exp(-i Omega t)) "
                   f"is {'independent' if const_h and const_t else 'not independent'} of h and "
                   f"t (ratio {fmt(ratio)})", rules=("substitute",),
                   dims=argument_dims(c.asserted["psi"].subs(_value_subs())),
                   derivation=mode.part("psi", "psi"))


@check("eq10")
def _eq10(c, claims):
    mode = mode_chain().mode
    sym = asymptotic_mode({"xi": M.xi, "gamma": M.gamma, "theta": M.theta, "nu": M.nu},
                          M.omega).amplitude_exponent
    ok1 = same(c.asserted["exponent_xi_gamma"], sym)
    ok2 = same(c.asserted["exponent"], mode.amplitude_exponent)
    return verdict(c, decide(ok1 and ok2), f"envelope exponent h d log|u|/dh = {fmt(sym)} "
                   f"({agree(ok1)}); with xi, gamma: {fmt(mode.amplitude_exponent)} ({agree(ok2)})",
                   rules=("asymptotic expansion", "power counting"),
                   derivation=mode.part("amplitude"))


@check("eq11")
def _eq11(c, claims):
    phase = mode_chain().phase
    ok, how = vanishes(c.asserted["v_ph"] - phase.v_ph)
    return verdict(c, decide(ok), f"-Phi_t/Phi_h of eq. 9 = {fmt(phase.v_ph)}; minus eq. 11: "
                   f"{how}", rules=("constant phase",), dims=dims(M.v_ph, c.asserted["v_ph"]),
                   derivation=phase)


@check("text:group-velocity")
def _group(c, claims):
    g = group_velocity(mode_chain().mode.phase)
    exact = same(exponent_of(g.result, h) - exponent("phase_velocity"),
                 c.asserted["group_minus_phase_exponent"]) and same(g.curvature, 0)
    omega = sp.sqrt(dispersion_relation().subs(MU, M.m * W**2))
    lattice = simplify_positive(sp.diff(omega, K) / (omega / K))
    lattice_exact = same(lattice, 1)
    return verdict(c, decide(exact, regime=not lattice_exact), f"continuum: v_g/v_ph = "
                   f"{fmt(g.ratio)}, " + formula("d2omega/dk2", sp.Derivative(M.omega, (M.k, 2)))
                   + f" = {fmt(g.curvature)}; discrete chain (eq. 3): "
                   "v_g/v_ph = "
                   f"{fmt(lattice)}",
                   "linear only for wavelengths >> grain spacing; lattice dispersion broadens "
                   "the pulse" if not lattice_exact else None, ("dispersion relation",),
                   derivation=g)
