"""Auditor's re-derivation (not in the paper): pulse broadening by the lattice dispersion of the
discrete chain [HJK eq. 3], which the continuum limit [HJK eq. 5] drops.

Steps: the plane wave of [HJK eq. 3] with a locally uniform force constant mu gives
``omega = 2 sqrt(mu/m) sin(k/2)`` (k per grain); to third order ``k = omega/c + omega^3/(24 c^3)``
with ``c = sqrt(mu/m)`` grains per time; the group delay accumulated over n grains spreads
frequency omega by ``omega^2/8 int_1^n c^-3 dn``; a pulse of period T is broadened to the period
itself when ``T^3 ~ int_1^n c(n)^-3 dn`` (Airy scaling; for p = 1 the classical n^(1/3)).
The displacement step keeps the WKB amplitude [HJK eq. 10]; ``v ~ A/T``, ``omega ~ 1/T``,
``lambda ~ v_ph T``.  The integral grows only for p < 3; for p > 3 it converges, T tends to a
constant fixed by the top of the chain (p = 3: logarithm).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.derivation import Derivation, vanishes

K = sp.Symbol("k", positive=True)
W = sp.Symbol("omega", positive=True)
C = sp.Symbol("c", positive=True)
MU = sp.Symbol("mu", positive=True)


@lru_cache(maxsize=1)
def dispersion_relation() -> sp.Expr:
    """``omega^2`` of the plane wave ``psi_j = exp(i(k j - omega t))`` in a uniform chain."""
    j = sp.Symbol("j", integer=True)
    wave = sp.exp(sp.I * (K * j - W * M.t))
    lhs = M.m * sp.diff(wave, M.t, 2)
    rhs = MU * (wave.subs(j, j + 1) - 2 * wave + wave.subs(j, j - 1))
    omega2 = sp.solve(sp.Eq(sp.simplify(lhs / wave), sp.simplify(rhs / wave)), W**2)
    if not omega2:
        omega2 = [sp.simplify(-rhs / wave * 1 / M.m)]
    return sp.simplify(sp.expand_complex(omega2[0]).rewrite(sp.sin))


@lru_cache(maxsize=1)
def broadening() -> Derivation:
    """Exponents of T, omega, v, lambda from lattice dispersion, as Piecewise in p."""
    d = Derivation("lattice dispersion")
    omega2 = d.add("dispersion relation", ["eq3"], dispersion_relation())
    k_of_w = 2 * sp.asin(W / (2 * C))
    check = sp.simplify(sp.expand_trig(omega2.subs({MU: M.m * C**2, K: k_of_w})) - W**2)
    if check != 0:
        raise ArithmeticError(f"k(omega) does not invert the dispersion relation {omega2}")
    k_series = d.add("asymptotic expansion", ["eq3"], sp.series(k_of_w, W, 0, 4).removeO())
    delay = d.add("differentiate", ["eq3"], sp.diff(k_series, W))
    spread = sp.expand(delay - delay.subs(W, 0))  # omega^2 / (8 c^3)
    c_exp = (1 - 1 / M.p) / 2  # c ~ sqrt(mu_n) ~ n^((1-1/p)/2) [HJK eq. 3, text after]
    x = sp.Symbol("x", positive=True)
    integrand = spread.subs(C, x**c_exp) / W**2
    growth = sp.expand(1 - 3 * c_exp)  # exponent of int_1^n x^(-3 c_exp) dx when it grows
    d.add("integrate", ["eq3"], sp.integrate(integrand, (x, 1, M.n), conds="piecewise"))
    d.growth_exponent = growth
    grows = sp.solve_univariate_inequality(growth > 0, M.p, relational=False)
    d.growth_domain = grows.intersect(M.P_DOMAIN)
    grows_if = sp.solve_univariate_inequality(growth > 0, M.p).subs(0 < M.p, True)
    d.condition = grows_if
    t_exp = sp.Piecewise((growth / 3, grows_if), (0, True))
    d.period = d.add("power counting", ["eq10"], t_exp, "T^3 ~ int c^-3 dn")
    d.c_exponent = c_exp
    return d


def exponents(displacement: sp.Expr, phase_velocity: sp.Expr) -> dict[str, sp.Expr]:
    """Depth exponents from lattice dispersion with the WKB displacement amplitude."""
    T = broadening().period
    return {
        "displacement": displacement,
        "grain_velocity": sp.piecewise_fold(displacement - T),
        "phase_velocity": phase_velocity,
        "frequency": sp.piecewise_fold(-T),
        "period": T,
        "wavelength": sp.piecewise_fold(phase_velocity + T),
    }


@lru_cache(maxsize=8)
def pieces(exponent: sp.Expr) -> tuple[tuple[sp.Expr, sp.Set], ...]:
    """(branch, region of P_DOMAIN) for each branch of a Piecewise exponent in p."""
    branches = exponent.args if isinstance(exponent, sp.Piecewise) else ((exponent, True),)
    out, covered = [], sp.S.EmptySet
    for expr, cond in branches:
        region = (M.P_DOMAIN if cond is sp.true else
                  sp.solveset(cond, M.p, sp.Interval.open(0, sp.oo)).intersect(M.P_DOMAIN))
        region = region - covered
        covered = covered | region
        out.append((expr, region))
    return tuple(out)


def agreement_domain(exponent: sp.Expr, asserted: sp.Expr) -> sp.Set:
    """The part of P_DOMAIN where the Piecewise ``exponent`` equals ``asserted``."""
    domain = sp.S.EmptySet
    for expr, region in pieces(exponent):
        if vanishes(sp.sympify(expr) - sp.sympify(asserted))[0]:
            domain = domain | region
    return domain
