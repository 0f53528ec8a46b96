"""Checks of the continuum limit [HJK eq. 5] [HJK eq. 6] and the text between them."""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.bessel import eq6_coefficients, normal_mode
from theory.checks.comparison import agree, argument_dims, dims, fmt, same
from theory.checks.registry import check, verdict
from theory.continuum import asserted_psi_tt, continuum_limit, string_speed
from theory.derivation import Derivation, vanishes
from theory.dimensions import DIMENSIONLESS, MU_PROFILE, check_relation, dimension_of
from theory.lattice_dispersion import MU, K, dispersion_relation
from theory.linearization import force_constant
from theory.verdict import decide

n, h = M.n, M.h


def string_speed_of(claims) -> sp.Expr:
    """c_1 as the text after [HJK eq. 5] defines it."""
    return string_speed(claims["text:continuum-definitions"].asserted,
                        claims["text:string-speed"].asserted["c_1"])


@check("eq5")
def _eq5(c, claims):
    defs = claims["text:continuum-definitions"].asserted
    limit = continuum_limit()
    ok, how = vanishes(asserted_psi_tt(c.asserted, defs) - limit.result)
    return verdict(c, decide(ok), f"psi_tt of eq. 5 minus Taylor expansion of eq. 3 in a "
                   f"(leading order a^(1+1/p)): {how}", rules=("continuum limit", "substitute"),
                   dims=dims(c.asserted["lhs"], c.asserted["rhs"], {"mu": MU_PROFILE}),
                   derivation=limit)


@check("text:continuum-definitions")
def _continuum_defs(c, claims):
    d = c.asserted
    profile_ok = same(force_constant(n), force_constant(1) * M.a ** (1 / M.p - 1)
                      * d["mu_h"].subs(h, n * M.a))
    rho_dim = check_relation(d["rho"], M.rho)[0]
    tau_dim = check_relation(d["tau_1"], M.tau_1)[0]
    ok = profile_ok and rho_dim and tau_dim
    return verdict(c, decide(ok), f"mu_n = mu_1 a^(1/p-1) mu(n a) {agree(profile_ok)} with "
                   f"the linearized force constant; rho is {'' if rho_dim else 'not '}a "
                   f"mass/length; tau_1 is {'' if tau_dim else 'not '}a force",
                   rules=("substitute", "dimensional analysis"),
                   dims="consistent" if rho_dim and tau_dim else "inconsistent")


@check("text:string-speed")
def _string_speed(c, claims):
    c1 = string_speed(claims["text:continuum-definitions"].asserted, c.asserted["c_1"])
    omega = sp.sqrt(dispersion_relation().subs(MU, M.mu_1))
    long_wave = sp.limit(omega / K, K, 0) * M.a  # grains per time times grain spacing
    ok = same(c1, long_wave)
    d = Derivation.single("string speed", "substitute", ["text:continuum-definitions"], c1)
    return verdict(c, decide(ok), f"c_1 = {fmt(c1)} vs long-wave speed of the chain a lim "
                   f"omega/k = {fmt(long_wave)}", rules=("dispersion relation", "limit"),
                   dims=dims(M.c_1, c1), derivation=d)


@check("text:normal-mode")
def _normal_mode_check(c, claims):
    arg = dimension_of(c.asserted["frequency"] * M.t)
    ok = all(sp.simplify(arg[b] - DIMENSIONLESS[b]) == 0 for b in arg)
    return verdict(c, "not-checkable" if ok else "fails", "an ansatz; its phase Omega t is "
                   f"{'dimensionless' if ok else 'not dimensionless'} with [zeta] from eq. 6",
                   rules=("dimensional analysis",), dims="consistent" if ok else "inconsistent")


@check("eq6")
def _eq6(c, claims):
    co = eq6_coefficients(claims)
    mode = normal_mode(claims["text:normal-mode"].asserted["frequency"], string_speed_of(claims))
    ok, how = vanishes(mode.result - c.asserted["lhs"])
    damping = fmt(co["u'"])
    return verdict(c, decide(ok), f"normal mode in the continuum chain, divided by mu(h), minus "
                   f"eq. 6: {how}; u' coefficient {damping}",
                   rules=("separate variables", "substitute"),
                   dims=argument_dims(c.asserted["lhs"], "all terms of one dimension"),
                   derivation=mode)
