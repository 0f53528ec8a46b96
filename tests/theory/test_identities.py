"""Hypothesis: each identity the audit relies on, confirmed by exact substitution of random
rational p in [1, 10]."""

from __future__ import annotations

import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from theory import model as M
from theory.bessel import bessel_residual, eq6_coefficients, match_bessel
from theory.claims import by_id
from theory.continuum import asserted_psi_tt, continuum_limit
from theory.exponents import lattice_dispersion_exponents, paper_exponents
from theory.grain_velocity import power_counting
from theory.linearization import change_of_variable, force_constant
from theory.mode_chain import mode_chain

P = st.fractions(min_value=1, max_value=10, max_denominator=60).map(
    lambda f: sp.Rational(f.numerator, f.denominator))
CLAIMS = by_id()
VALUES = match_bessel(eq6_coefficients(CLAIMS)).values
E = paper_exponents()


def at(expr, q):
    """Exact value at rational p = q."""
    return sp.simplify(sp.sympify(expr).subs(M.p, q))


@given(P)
def test_bessel_parameters(q):
    xi, gam, nu = (at(VALUES[k], q) for k in ("xi", "gamma", "nu"))
    assert xi == sp.Rational(1, 2) / q
    assert gam == sp.Rational(1, 2) + xi == (1 + 1 / q) / 2
    assert nu == xi / gam == 1 / (1 + q)
    assert xi - gam / 2 == -(1 - 1 / q) / 4  # [HJK eq. 10]


@given(P)
def test_hankel_form_solves_eq6(q):
    co = {k: v.subs(M.p, q) for k, v in eq6_coefficients(CLAIMS).items()}
    args = [VALUES[k].subs(M.p, q) for k in ("xi", "nu", "theta", "gamma")]
    assert sp.simplify(bessel_residual(*args, co)) == 0


@given(P)
def test_exponent_algebra(q):
    alpha, beta = at(E["frequency"], q), at(E["grain_velocity"], q)
    assert beta == sp.Rational(1, 4) - sp.Rational(5, 4) / q - 2 * alpha  # text before eq. 15
    assert alpha == beta + sp.Rational(1, 4) - sp.Rational(1, 4) / q
    assert beta == -(sp.Rational(1, 3) + 1 / q) / 4 and alpha == sp.Rational(1, 6) - 1 / (2 * q)
    assert at(E["period"], q) == -alpha
    assert at(E["wavelength"], q) == sp.Rational(1, 3)
    assert at(E["phase_velocity"], q) == (1 - 1 / q) / 2


@given(P)
def test_lattice_dispersion_matches_paper_below_three(q):
    lat = lattice_dispersion_exponents()
    for name in ("grain_velocity", "frequency", "period", "wavelength"):
        same = at(lat[name], q) == at(E[name], q)
        assert same == (q <= 3), (name, q)  # p = 3: both branches give the same number


RATIO = force_constant(M.n) / force_constant(1)


@given(P, st.integers(min_value=2, max_value=500))
def test_force_constant_power_law(q, j):
    # exact in n at p = q; then at grain j to 30 digits (exact powers of j overflow)
    assert sp.simplify(sp.powsimp(RATIO.subs(M.p, q) / M.n ** (1 - 1 / q), force=True)) == 1
    value = sp.N(RATIO.subs({M.p: q, M.n: j}), 30)
    assert abs(value / sp.N(sp.Integer(j) ** (1 - 1 / q), 30) - 1) < 1e-25  # 30-digit round-off


@given(P, st.integers(min_value=2, max_value=50))
def test_change_of_variable_increment(q, j):
    psi = CLAIMS["eq2"].asserted["psi_n"]
    free = change_of_variable(psi, "free-top").result.subs({M.p: q, M.n: j, M.m: 1, M.g: 1,
                                                           M.eta: 7})
    fixed = change_of_variable(psi, "eq3").result.subs({M.p: q, M.n: j})
    assert fixed == 0
    assert sp.N(free, 30) > 0  # the paper's sum leaves delta_n - delta_(n-1) at rest



@given(P)
def test_normal_mode_coefficients_and_phase_velocity(q):
    co = eq6_coefficients(CLAIMS)
    assert sp.simplify(co["u'"].subs(M.p, q) - (1 - 1 / q) / M.h) == 0
    assert sp.simplify(co["u"].subs(M.p, q) * M.h ** (1 - 1 / q) - M.zeta**2) == 0
    assert at(E["displacement"], q) == -(1 - 1 / q) / 4


TERMS = [power_counting(E["displacement"], 1 - 1 / M.p, E["phase_velocity"], k_def).terms
         for k_def in (M.v_ph / M.omega, M.omega / M.v_ph)]


@given(P)
def test_k_squared_term_dominates_at_the_papers_alpha(q):
    for terms in TERMS:
        at_alpha = {k: at(v.subs(M.alpha, E["frequency"]), q) for k, v in terms.items()}
        assert at_alpha["k k"] > at_alpha["k/h"] > at_alpha["1/h^2"]


PSI_TT_RESIDUAL = (asserted_psi_tt(CLAIMS["eq5"].asserted,
                                   CLAIMS["text:continuum-definitions"].asserted)
                   - continuum_limit().result).doit()
VPH_RESIDUAL = CLAIMS["eq11"].asserted["v_ph"] - mode_chain().phase.v_ph


@given(P)
def test_continuum_limit_and_phase_velocity(q):
    assert sp.simplify(sp.powsimp(PSI_TT_RESIDUAL.subs(M.p, q), force=True)) == 0  # [HJK eq. 5]
    assert sp.simplify(sp.powsimp(VPH_RESIDUAL.subs(M.p, q), force=True)) == 0  # [HJK eq. 11]
