"""Reduction of the normal-mode equation [HJK eq. 6] to Bessel's equation [HJK eq. 7].

Rule (the generalized Bessel equation, DLMF section 10.13 / A&S 9.1.51-53, in other letters):
``w = x^xi C_nu(theta x^gamma)`` solves
``w'' + (1 - 2 xi)/x w' + ((theta gamma x^(gamma-1))^2 + (xi^2 - nu^2 gamma^2)/x^2) w = 0``
for any cylinder function ``C_nu``.  ``match_bessel`` reads xi, gamma, theta, nu off the
coefficients; ``bessel_residual`` substitutes a candidate solution directly, reducing the second
derivative of the cylinder function by Bessel's equation ``C'' = -C'/x - (1 - nu^2/x^2) C``
(DLMF 10.2.1).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.continuum import normal_mode_equation, string_speed
from theory.derivation import Derivation, exponent_of, simplify_positive


@lru_cache(maxsize=4)
def normal_mode(frequency: sp.Expr, c1: sp.Expr) -> Derivation:
    """[HJK eq. 6] from the continuum chain, cached by (frequency, c1)."""
    return normal_mode_equation(frequency, c1)


def match_bessel(coefficients: dict) -> Derivation:
    """Solve for (xi, gamma, theta, nu) from ``u'' + P u' + Q u = 0`` [HJK eq. 6] -> [HJK eq. 7]."""
    d = Derivation("match to Bessel's equation")
    h = M.h
    P, Q = coefficients["u'"], coefficients["u"]
    xi = d.add("match to Bessel's equation", ["eq6"], simplify_positive((1 - h * P) / 2),
               "1 - 2 xi = h P(h)")
    q_exp = exponent_of(Q, h)  # Q = (theta gamma)^2 h^(2 gamma - 2), no 1/h^2 term
    gamma = d.add("match to Bessel's equation", ["eq6"], simplify_positive((q_exp + 2) / 2),
                  "2 gamma - 2 = exponent of Q")
    theta = d.add("match to Bessel's equation", ["eq6"],
                  simplify_positive(sp.sqrt(simplify_positive(Q / h ** q_exp)) / gamma),
                  "(theta gamma)^2 = coefficient of Q")
    nu = d.add("match to Bessel's equation", ["eq6"], simplify_positive(xi / gamma),
               "xi^2 - nu^2 gamma^2 = 0")
    d.values = {"xi": xi, "gamma": gamma, "theta": theta, "nu": nu}
    return d


def bessel_residual(X, NU, TH, G, coefficients: dict) -> sp.Expr:
    """Residual of ``u = h^X C_NU(TH h^G)`` in ``u'' + P u' + Q u``, C'' reduced by Bessel.

    Returned as ``c0 C + c1 C'`` with symbols C, C1; zero iff the candidate solves the ODE.
    """
    h = M.h
    C0, C1, C2 = sp.symbols("C C1 C2")
    x = TH * h**G
    xp = sp.diff(x, h)
    xpp = sp.diff(x, h, 2)
    u0 = h**X * C0
    u1 = X * h ** (X - 1) * C0 + h**X * xp * C1
    u2 = (X * (X - 1) * h ** (X - 2) * C0 + 2 * X * h ** (X - 1) * xp * C1
          + h**X * xpp * C1 + h**X * xp**2 * C2)
    bessel_c2 = -C1 / x - (1 - NU**2 / x**2) * C0
    res = u2 + coefficients["u'"] * u1 + coefficients["u"] * u0
    res = sp.expand(res.subs(C2, bessel_c2) / h**X)
    return sp.Add(*(simplify_positive(res.coeff(c)) * c for c in (C0, C1)))


def parse_cylinder(u: sp.Expr):
    """``(X, kind, NU, TH, G)`` from ``h^X H^(kind)_NU(TH h^G)``."""
    X, NU, TH, G = (sp.Wild(s, exclude=[M.h]) for s in ("X", "NU", "TH", "G"))
    for kind, fn in ((1, sp.hankel1), (2, sp.hankel2), (0, sp.besselj)):
        match = u.match(M.h**X * fn(NU, TH * M.h**G))
        if match:
            return match[X], kind, match[NU], match[TH], match[G]
    raise ValueError(f"not of the form h^xi C_nu(theta h^gamma): {u}")


def eq6_coefficients(claims: dict) -> dict:
    """The coefficients of the derived normal-mode equation, from the asserted definitions."""
    defs = claims["text:continuum-definitions"].asserted
    c1 = string_speed(defs, claims["text:string-speed"].asserted["c_1"])
    freq = claims["text:normal-mode"].asserted["frequency"]
    return normal_mode(freq, c1).coefficients
