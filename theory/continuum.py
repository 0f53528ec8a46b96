"""Continuum limit of the linearized chain [HJK eq. 5] and its normal modes [HJK eq. 6].

The lattice constant is ``a``, the depth ``h = n a``; the discrete difference of [HJK eq. 3] is
Taylor-expanded in ``a`` with a generic force-constant profile, then ``mu(h) = h^(1-1/p)``.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.derivation import Derivation, simplify_positive, tidy, vanishes
from theory.linearization import force_constant, linearized_chain

PSI = M.psi(M.h, M.t)
PSI_TT = sp.Derivative(PSI, (M.t, 2))
MU_PROFILE = M.h ** (1 - 1 / M.p)


@lru_cache(maxsize=2)
def continuum_limit(order: int = 3) -> Derivation:
    """``m psi_tt = mu_1 a^(1/p+1) d/dh[h^(1-1/p) d psi/dh] + O(a^(1/p+2))`` from [HJK eq. 3]."""
    d = Derivation("continuum limit")
    chain = linearized_chain("eq3")
    rhs = d.add("substitute", ["eq3"], chain.first)
    k_above, k_below = rhs.coeff(M.psi_prev), rhs.coeff(M.psi_next)
    # the force constants of [HJK eq. 3] are K(n) and K(n+1) with K(j) = mu_1 j^(1-1/p)
    K = force_constant(M.n)
    ok = vanishes(k_above - K)[0] and vanishes(k_below - K.subs(M.n, M.n + 1))[0]
    if not ok:
        raise ArithmeticError("linearized chain is not of the form of [HJK eq. 3]")
    Mf = sp.Function("M")
    h, a = M.h, M.a
    bracket = (Mf(h + a) * (M.psi(h + a, M.t) - PSI) - Mf(h) * (PSI - M.psi(h - a, M.t)))
    series = sp.series(bracket, a, 0, order).removeO().doit()
    leading = sp.expand(series).coeff(a, 2)
    d.add("continuum limit", ["eq3"], leading, "a^1 cancels; leading order a^2 (M psi_h)_h")
    check = simplify_positive(leading - sp.diff(Mf(h) * sp.diff(PSI, h), h))
    if check != 0:
        raise ArithmeticError(f"continuum limit is not a divergence form: {check}")
    # K(h/a) = mu_1 a^(1/p-1) h^(1-1/p): mu_1 for the contact with load m g
    pre = M.mu_1 * a ** (1 / M.p - 1) * a**2 / M.m
    psi_tt = pre * sp.diff(MU_PROFILE * sp.diff(PSI, h), h)
    d.add("substitute", ["text:mu_n"], psi_tt, "psi_tt of the continuum chain")
    d.prefactor = pre
    return d


def asserted_psi_tt(eq5: dict, definitions: dict) -> sp.Expr:
    """``psi_tt`` solved from the asserted [HJK eq. 5] with the definitions after it."""
    eq = sp.Eq(eq5["lhs"], eq5["rhs"])
    sol = sp.solve(eq, PSI_TT)
    if len(sol) != 1:
        raise ValueError("eq. 5 does not determine psi_tt")
    mu_h = definitions["mu_h"]
    out = sol[0].subs({M.rho: definitions["rho"], M.tau_1: definitions["tau_1"]})
    return out.replace(M.mu, sp.Lambda(M.h, mu_h)).doit()


def normal_mode_equation(frequency: sp.Expr, c1: sp.Expr) -> Derivation:
    """Put ``psi = u(h) exp(-i Omega t)`` into the continuum chain: the ODE for u [HJK eq. 6].

    ``frequency`` is Omega as asserted before [HJK eq. 6]; ``c1`` the string speed (in mu_1, m, a).
    The equation is divided by ``mu(h)`` to put u'' with unit coefficient, as in [HJK eq. 6].
    """
    d = Derivation("normal mode")
    cont = continuum_limit()
    U = M.u(M.h)
    mode = U * sp.exp(-sp.I * frequency * M.t)
    d.add("separate variables", ["text:normal-mode"], mode)
    time_factor = sp.exp(-sp.I * frequency * M.t)
    lhs = sp.cancel(sp.diff(time_factor, M.t, 2) / time_factor) * U  # psi_tt / time factor
    rhs = cont.prefactor * sp.diff(MU_PROFILE * sp.diff(U, M.h), M.h)
    ode = sp.expand((rhs - lhs).subs(M.c_1, c1) / (cont.prefactor * MU_PROFILE))
    ode = d.add("substitute", ["eq5", "text:string-speed"], sp.expand(tidy(ode)))
    d.coefficients = {
        "u''": simplify_positive(ode.coeff(sp.Derivative(U, (M.h, 2)))),
        "u'": simplify_positive(ode.coeff(sp.Derivative(U, M.h))),
        "u": simplify_positive(ode.subs({sp.Derivative(U, (M.h, 2)): 0,
                                         sp.Derivative(U, M.h): 0}).coeff(U)),
    }
    return d


def string_speed(definitions: dict, c1_def: sp.Expr) -> sp.Expr:
    """``c_1 = sqrt(tau_1 / rho)`` with the asserted rho and tau_1 (text after [HJK eq. 5])."""
    return tidy(c1_def.subs({M.rho: definitions["rho"], M.tau_1: definitions["tau_1"]}))
