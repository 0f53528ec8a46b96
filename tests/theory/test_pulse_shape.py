"""theory/pulse_shape.py: the closed form's derivation, its checks, and its exponents against
theory/leading_pulse.py's."""

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from theory import model as M
from theory import pulse_shape as P
from theory.leading_pulse import exponents as leading_exponents


def test_steps_are_named_and_checked():
    d = P.derivation()
    keys = [s.key for s in d.steps if s.key]
    for key in ("mode", "top", "envelope", "norm", "beta", "C", "flux check", "dispersion",
                "airy series", "u", "v", "A_max", "v_max", "shape ratio", "X_A", "X_v", "C_A",
                "C_v", "correction"):
        assert key in keys
    assert d.flux_agrees and d.fractional


def test_a_wrong_mode_is_caught():
    """The residual check can fail: h^(xi + 1/10) J_{-nu} does not solve the equation."""
    from theory.derivation import vanishes
    from theory.mode_chain import mode_chain

    values = dict(mode_chain().values)
    values["xi"] = values["xi"] + sp.Rational(1, 10)
    assert not vanishes(P.mode_residual(values))[0]


def test_p1_constant_is_the_string_impedance():
    """p = 1: the displacement step of a kicked free end is v_i/c = v_i sqrt(m/K), phase pi/2."""
    d = P.derivation()
    assert sp.simplify(d.C.subs(M.p, 1) - sp.sqrt(M.m / P.K)) == 0
    assert sp.simplify(d.phase.subs(M.p, 1) - sp.pi / 2) == 0
    assert d.beta.subs(M.p, 1) == -1


def test_dispersion_closed_form_is_the_sum():
    exact = P.derivation().D_exact
    sub = {M.m: 1, P.K: 7, M.h: 40}
    for p in (sp.Integer(1), sp.Rational(3, 2), sp.Integer(3), sp.Rational(9, 2)):
        a = 1 - 1 / p
        direct = sum(sp.Float(j, 40) ** (-sp.Rational(3, 2) * a) for j in range(1, 40))
        value = (1 / sp.Float(7, 40)) ** sp.Rational(3, 2) / 24 * direct
        got = sp.N(exact.subs(M.p, p).subs(sub), 30)
        assert abs(got / value - 1) < 1e-25, p  # 40-digit sum against the Hurwitz form


rationals = st.fractions(min_value=1, max_value=6, max_denominator=16)


@given(rationals)
def test_exponents_equal_leading_pulse(q):
    p = sp.Rational(q.numerator, q.denominator)
    d, lp = P.derivation(), leading_exponents()
    assert sp.simplify(d.X_A.subs(M.p, p) - lp["displacement"].subs(M.p, p)) == 0
    assert sp.simplify(d.X_v.subs(M.p, p) - lp["grain_velocity"].subs(M.p, p)) == 0


def test_numeric_forms_have_only_the_bridge_arguments():
    for name, expr in P.numeric_forms().items():
        assert sp.sympify(expr).free_symbols <= set(P.NUMERIC_ARGS), name


def test_formulas_are_latex():
    f = P.formulas()
    assert r"\zeta" in f["D_exact"] and "A" in f["u"]


def test_beyond_p3_eps_has_a_finite_limit():
    """p > 3: eps_h -> (24/zeta(s))^(2/3), which passes 1 near p = 3.28 (mpmath root)."""
    e = P.derivation().epsilon_infinity
    assert float(e.subs(M.p, sp.Rational(3281, 1000))) > 1 > float(e.subs(M.p, sp.Rational(
        3280, 1000)))
    assert float(e.subs(M.p, 6)) == pytest.approx(3.0103, rel=1e-4)  # (24/zeta(5/4))^(2/3)


def test_top_correction_is_zeta_of_a_minus_one():
    """sigma = -(m/K) zeta(a - 1) for p > 1, 0 at p = 1.  Its derivation: the flux constant
    zeta(a-1, 1/2)/(1-a) + c3, c3 = -sum_j [zeta(a, j) + (j - 1/2)^(1-a)/(1-a)]; the partial
    sums to M are -[zeta(a-1) - zeta(a-1, M+1) + M zeta(a, M+1) + (zeta(a-1, 1/2) -
    zeta(a-1, M+1/2))/(1-a)] (checked term by term), whose M-dependent part falls as M^-a."""
    import mpmath as mp

    sig = P.derivation().top_sigma
    assert sig.subs(M.p, 1) == 0
    assert float(sig.subs({M.p: 2, M.m: 1, P.K: 1})) == pytest.approx(
        -float(mp.zeta(-0.5)), rel=1e-15)
    with mp.workdps(30):
        a = mp.mpf(1) / 2  # p = 2

        def rest(n):
            return (-mp.zeta(a - 1, n + 1) + n * mp.zeta(a, n + 1)
                    - mp.zeta(a - 1, n + mp.mpf(1) / 2) / (1 - a))

        def closed(n):
            return -(mp.zeta(a - 1) + mp.zeta(a - 1, mp.mpf(1) / 2) / (1 - a) + rest(n))

        direct = -mp.fsum(mp.zeta(a, j) + (j - mp.mpf(1) / 2) ** (1 - a) / (1 - a)
                          for j in range(1, 201))
        assert abs(direct - closed(200)) < 1e-20
        # falls as M^-a = M^-1/2: 1.3e-3 at 1e3, 4.2e-4 at 1e4 (mpmath's Hurwitz zeta of
        # order -1/2 at 30 digits gets slow for M beyond ~1e5)
        assert abs(rest(10**4)) < 1e-3 and abs(rest(10**4)) < abs(rest(10**3)) / 3
