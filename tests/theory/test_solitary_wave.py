"""theory/solitary_wave.py: Nesterenko's wave from the long-wave limit of [HJK eq. 1] at
g = 0, its speed exponent two ways, and its width."""

import sympy as sp

from theory import model as M
from theory import solitary_wave as S
from theory.derivation import vanishes


def test_the_second_difference_to_fourth_order():
    Y = sp.Function("Y")
    expected = sp.diff(Y(S.s), S.s, 2) + S.lattice**2 * sp.diff(Y(S.s), S.s, 4) / 12
    assert sp.simplify(S.second_difference_series() - expected) == 0


def test_the_speed_exponent_from_the_wave_equals_dimensional_analysis():
    """Two independent routes: the travelling-wave solution and the dimensions of eq. 1."""
    q = S.speed_exponent()
    assert vanishes(q - S.dimensional_speed_exponent())[0]
    assert vanishes(q - (M.p - 1) / (M.p + 1))[0]
    assert q.subs(M.p, M.HERTZ_P) == sp.Rational(1, 5)  # Hertz: V ~ v_m^(1/5)


def test_the_shape_solves_the_long_wave_equation_off_the_checked_points():
    wave = S.solitary_wave()
    residual = S._travelling_residual(wave.k, wave.beta, S.delta_m ** M.p,
                                      wave.speed_of_delta)
    assert S._on_arch(residual, sp.Rational(5, 2)) and S._on_arch(residual, 4)
    wrong = S._travelling_residual(wave.k, 1.1 * wave.beta, S.delta_m ** M.p,
                                   wave.speed_of_delta)
    assert not S._on_arch(wrong, sp.Rational(5, 2))  # the check can fail


def test_the_hertz_wave_is_about_five_grains_wide():
    """Nesterenko: the solitary wave spans about five grains at p = 3/2."""
    support = float(S.support_width().subs(M.p, M.HERTZ_P))
    assert 4.5 < support < 6.0
    half = float(S.velocity_width().subs(M.p, M.HERTZ_P))
    assert 0 < half < float(S.velocity_width(sp.Rational(1, 100)).subs(M.p, M.HERTZ_P)) < support


def test_the_numeric_bridge_is_the_symbolic_speed():
    V = S.numeric_speed()(1.5, 2.0, 0.3)
    assert abs(V - float(S.speed(1.5, 2.0, 0.3))) <= 1e-14 * V  # one lambdify, same expression
