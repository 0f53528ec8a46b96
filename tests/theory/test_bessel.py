"""Bessel reduction [HJK eq. 7]: symbolic match, and an independent numeric residual."""

import sympy as sp

from theory import model as M
from theory.bessel import bessel_residual, eq6_coefficients, match_bessel, parse_cylinder
from theory.claims import by_id


def test_match_values():
    v = match_bessel(eq6_coefficients(by_id())).values
    assert sp.simplify(v["nu"] - 1 / (1 + M.p)) == 0
    assert sp.simplify(v["theta"] - M.zeta / v["gamma"]) == 0


def test_wrong_exponent_leaves_residual():
    co = eq6_coefficients(by_id())
    v = match_bessel(co).values
    assert bessel_residual(-v["xi"], v["nu"], v["theta"], v["gamma"], co) != 0


def test_hankel_solves_eq6_numerically():
    # independent of the reduction: differentiate H^(1) with sympy's own rules, evaluate
    q, zeta = sp.Rational(3, 2), sp.Rational(7, 10)
    v = {k: e.subs({M.p: q, M.zeta: zeta}) for k, e in
         match_bessel(eq6_coefficients(by_id())).values.items()}
    u = M.h ** v["xi"] * sp.hankel1(v["nu"], v["theta"] * M.h ** v["gamma"])
    ode = (sp.diff(u, M.h, 2) + (1 - 1 / q) / M.h * sp.diff(u, M.h)
           + zeta**2 / M.h ** (1 - 1 / q) * u)
    for hv in (sp.Rational(3, 2), 7, 40):
        rel = abs(complex(ode.subs(M.h, hv).evalf(25))) / abs(complex(u.subs(M.h, hv).evalf(25)))
        assert rel < 1e-15  # 25-digit evaluation; a wrong solution leaves O(1)


def test_parse_cylinder():
    assert parse_cylinder(by_id()["eq7"].asserted["u"])[1] == 1
