"""The horizontal chain (g = 0): Nesterenko's solitary wave from the long-wave limit of
[HJK eq. 1], its speed against its amplitude, and its width.

At g = 0 there is no precompression: with delta_n the overlap of contact n (grain n against
grain n+1, lattice constant 1, so positions and speeds are counted in grains),
``m d^2 delta_n/dt^2 = eta (delta_{n-1}^p - 2 delta_n^p + delta_{n+1}^p)`` exactly.  Expanded
to fourth order in the lattice constant, a wave travelling at V (grains per time),
delta(s = n - V t), obeys ``V^2 delta = c (Y + Y''/12)``, ``Y = delta^p``, ``c = eta/m``;
``Y = B cos(beta s)^k`` solves it [Nesterenko, J. Appl. Mech. Tech. Phys. 24, 733 (1983)]
on one arch ``|beta s| < pi/2``.  The grain velocity of the wave is ``v = V delta`` to the
same order, so ``V ~ v_m^q`` with ``q = (p - 1)/(p + 1)``; dimensional analysis of
[HJK eq. 1] at g = 0 (no length but the amplitude) gives the same q independently.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.bridge import to_numbers
from theory.derivation import Derivation, simplify_positive, vanishes

s, V, B, beta, k, c = sp.symbols("s V B beta k c", positive=True)
v_m, delta_m = sp.symbols("v_m delta_m", positive=True)
lattice = sp.Symbol("a", positive=True)
LONG_WAVE_ORDER = 4  # the second difference kept to a^4: Y'' + a^2 Y''''/12


def second_difference_series() -> sp.Expr:
    """Y(s + a) - 2 Y(s) + Y(s - a) to a^4 over a^2: Y'' + a^2 Y''''/12 [HJK eq. 1]."""
    Y = sp.Function("Y")
    expr = Y(s + lattice) - 2 * Y(s) + Y(s - lattice)
    series = sp.series(expr, lattice, 0, LONG_WAVE_ORDER + 1).removeO().doit()
    return sp.expand(series / lattice**2)


def _travelling_residual(kk, bb, BB, VV) -> sp.Expr:
    """V^2 delta - c (Y + Y''/12) for Y = B cos(beta s)^k, delta = Y^(1/p)."""
    Y = BB * sp.cos(bb * s) ** kk
    return VV**2 * Y ** (1 / M.p) - c * (Y + sp.diff(Y, s, 2) / 12)


def _on_arch(residual: sp.Expr, p_value) -> bool:
    """|residual| below 1e-25 of V^2 delta at points inside the arch |beta s| < pi/2 (30
    digits: roundoff of a handful of operations)."""
    b = sp.sqrt(3) * (p_value - 1) / p_value
    point = {M.p: p_value, c: sp.Rational(7, 3), delta_m: sp.Rational(3, 5)}
    for x in (sp.Rational(1, 10), sp.Rational(7, 10), sp.Rational(13, 10)):
        value = residual.subs(point).subs(s, x / b).evalf(30)
        if not abs(value) < 1e-25:
            return False
    return True


@dataclass(frozen=True)
class SolitaryWave:
    """delta = delta_m cos(beta s)^(k-2) on |beta s| < pi/2, its speed, and how it was found."""

    derivation: Derivation
    k: sp.Expr  # Y = delta^p ~ cos^k
    beta: sp.Expr
    speed_of_delta: sp.Expr  # V(delta_m)
    speed_of_velocity: sp.Expr  # V(v_m)


@lru_cache(maxsize=1)
def solitary_wave() -> SolitaryWave:
    """Shape, speed and amplitude of the long-wave solitary wave at g = 0 [HJK eq. 1]."""
    d = Derivation("solitary wave of the horizontal chain")
    d.add("continuum limit", ["eq1"], second_difference_series(),
          "the second difference of Y = delta^p to fourth order in the lattice constant")
    Y = B * sp.cos(beta * s) ** k
    ypp = sp.expand(sp.simplify(sp.diff(Y, s, 2) / (B * beta**2 * sp.cos(beta * s) ** (k - 2))))
    # Y''/(B beta^2 cos^(k-2)) = k(k-1) - k^2 cos^2: the cos^k terms must cancel Y itself
    cos2 = sp.Symbol("C", positive=True)
    poly = sp.expand(ypp.subs(sp.sin(beta * s) ** 2, 1 - cos2).subs(sp.cos(beta * s) ** 2, cos2))
    k_sol = sp.solve(sp.Eq(k / M.p, k - 2), k)[0]  # delta = Y^(1/p) ~ cos^(k-2)
    beta_k = sp.solve(sp.Eq(1 + beta**2 * poly.coeff(cos2, 1) / 12, 0), beta)[0]
    beta_sol = simplify_positive(beta_k.subs(k, k_sol))
    const = simplify_positive((beta**2 * poly.coeff(cos2, 0) / 12).subs(
        {beta: beta_k}).subs(k, k_sol))
    d.add("separate variables", ["eq1"], sp.Eq(k, k_sol), "delta = Y^(1/p) ~ cos^(k-2)")
    d.add("solve a linear system", ["eq1"], sp.Eq(beta, beta_sol), "the cos^k terms cancel")
    # V^2 B^(1/p) = c B const, delta_m = B^(1/p)
    speed2 = simplify_positive(c * const * delta_m ** (M.p - 1))
    d.add("solve a linear system", ["eq1"], sp.Eq(V**2, speed2), "V^2 against delta_m")
    residual = _travelling_residual(k_sol, beta_sol, delta_m**M.p, sp.sqrt(speed2))
    # symbolically where k is even (p = j/(j-1)); on the arch at p = 3, 6 (odd k: cos > 0)
    ok = all(vanishes(residual.subs(M.p, pv))[0] for pv in (sp.Rational(3, 2), 2, 4 / sp.S(3)))
    ok = ok and all(_on_arch(residual, pv) for pv in (3, 6))
    if not ok:
        raise ArithmeticError("the cos^k ansatz does not solve the long-wave equation")
    v_speed = simplify_positive(sp.solve(sp.Eq(V**2, speed2.subs(delta_m, v_m / V)), V)[0])
    d.add("substitute", ["eq1"], sp.Eq(V, v_speed), "v = V delta to this order")
    return SolitaryWave(d, k_sol, beta_sol, sp.sqrt(speed2), v_speed)


def speed_exponent() -> sp.Expr:
    """q in V ~ v_m^q from the solitary wave: (p - 1)/(p + 1) [HJK eq. 1]."""
    expr = solitary_wave().speed_of_velocity
    return simplify_positive(sp.expand_log(sp.log(expr), force=True).coeff(sp.log(v_m)))


def dimensional_speed_exponent() -> sp.Expr:
    """q from dimensions alone: V [1/time] = (eta/m)^x v_m^y, eta/m in length^(1-p)/time^2
    [HJK eq. 1], v_m in length/time; no other length at g = 0."""
    x, y = sp.symbols("x y")
    sol = sp.solve([sp.Eq(-2 * x - y, -1), sp.Eq((1 - M.p) * x + y, 0)], [x, y])
    return simplify_positive(sol[y])


def speed(p_value, eta_over_m, v_peak) -> sp.Expr:
    """V in grains per time for grain-velocity amplitude v_peak [HJK eq. 1]."""
    expr = solitary_wave().speed_of_velocity
    return expr.subs({M.p: p_value, c: eta_over_m, v_m: v_peak})


def support_width() -> sp.Expr:
    """Grains of the arch |beta s| < pi/2: pi/beta (pi p/(sqrt 3 (p - 1)); 5.44 at p = 3/2)."""
    return simplify_positive(sp.pi / solitary_wave().beta)


HALF = sp.Rational(1, 2)


def velocity_width(fraction=HALF) -> sp.Expr:
    """Grains where v ~ delta ~ cos(beta s)^(2/(p-1)) exceeds ``fraction`` of its peak
    (1/2: the full width at half maximum)."""
    wave = solitary_wave()
    power = simplify_positive(wave.k / M.p)
    return 2 * sp.acos(sp.sympify(fraction) ** (1 / power)) / wave.beta


def numeric_speed():
    """The bridge to numbers: ``callable(p, eta/m, v_m)`` -> V in grains per time
    (theory/bridge.py)."""
    return to_numbers(solitary_wave().speed_of_velocity, (M.p, c, v_m))
