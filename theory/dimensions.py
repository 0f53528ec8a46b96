"""Dimensional analysis of the paper's relations, on sympy.physics.units' SI dimension system.

sympy's own ``get_dimensional_dependencies`` refuses symbolic exponents such as ``delta^p``;
here a dimension is a dict {base name: exponent} whose exponents may depend on p, the leaves
come from ``dimsys_SI`` and the combination rules (sum: equal; product: add; power: scale;
function: dimensionless argument) are applied recursively.
"""

from __future__ import annotations

import sympy as sp
from sympy.physics.units import acceleration, force, length, mass, time, velocity
from sympy.physics.units.systems.si import dimsys_SI

from theory import model as M

BASES = ("length", "mass", "time")


class DimensionError(ValueError):
    """A sum of unlike dimensions, or a dimensionful exponent or function argument."""


def si(dimension, length_power: sp.Expr = 0) -> dict:
    """The base-dimension exponents of a sympy Dimension (times length^length_power)."""
    deps = dimsys_SI.get_dimensional_dependencies(dimension)
    out = {b: sp.S(0) for b in BASES}
    for key, power in deps.items():
        out[str(key.name)] = sp.sympify(power)
    out["length"] += length_power
    return out


DIMENSIONLESS = si(sp.S(1))
LENGTH = si(length)

# [HJK eq. 1]: eta delta^p is a force, so [eta] = force / length^p.
SYMBOLS = {
    M.m: si(mass), M.g: si(acceleration), M.eta: si(force, -M.p), M.Delta0: LENGTH,
    M.a: LENGTH, M.h: LENGTH, M.t: si(time), M.mu_1: si(force / length),
    M.rho: si(mass / length), M.tau_1: si(force), M.c_1: si(velocity),
    M.z_prev: LENGTH, M.z_n: LENGTH, M.z_next: LENGTH,
    M.psi_prev: LENGTH, M.psi_n: LENGTH, M.psi_next: LENGTH,
    M.psi_ddot: si(acceleration), M.z_ddot: si(acceleration), M.delta_n: LENGTH,
    M.omega: si(1 / time), M.v_ph: si(velocity),
    # [HJK eq. 6]: zeta^2 / h^(1-1/p) has the dimension of 1/h^2
    M.zeta: si(sp.S(1), -(1 + 1 / M.p) / 2),
    M.theta: si(sp.S(1), -(1 + 1 / M.p) / 2),
    M.k: si(1 / length),
}
# mu(n) of [HJK eq. 3] is a force constant; mu(h) of [HJK eq. 5] [HJK eq. 12] is the profile
# h^(1-1/p)
MU_PROFILE = si(sp.S(1), 1 - 1 / M.p)
FUNCTIONS = {"z": LENGTH, "psi": LENGTH, "u": LENGTH, "v": si(velocity),
             "mu": si(force / length)}
PURE = {M.p, M.n, M.l, M.xi, M.gamma, M.nu, M.alpha, M.beta, M.phi}


def _same(d1: dict, d2: dict) -> bool:
    return all(sp.simplify(d1[b] - d2[b]) == 0 for b in BASES)


def _scaled(d: dict, power: sp.Expr) -> dict:
    return {b: d[b] * power for b in BASES}


def dimension_of(expr, symbols: dict | None = None, functions: dict | None = None) -> dict:
    """The dimension of ``expr`` as {base: exponent}; raises DimensionError when inconsistent."""
    symbols = {**SYMBOLS, **(symbols or {})}
    functions = {**FUNCTIONS, **(functions or {})}

    def rec(e):
        if e.is_Number or e in (sp.pi, sp.E, sp.I) or e.is_NumberSymbol:
            return dict(DIMENSIONLESS)
        if isinstance(e, sp.Symbol):
            if e in symbols:
                return symbols[e]
            if e in PURE:
                return dict(DIMENSIONLESS)
            raise DimensionError(f"no dimension declared for symbol {e}")
        if isinstance(e, sp.Add):
            dims = [rec(a) for a in e.args]
            for d in dims[1:]:
                if not _same(d, dims[0]):
                    raise DimensionError(f"sum of unlike dimensions in {e}")
            return dims[0]
        if isinstance(e, sp.Mul):
            out = dict(DIMENSIONLESS)
            for a in e.args:
                d = rec(a)
                out = {b: out[b] + d[b] for b in BASES}
            return out
        if isinstance(e, sp.Pow):
            if not _same(rec(e.exp), DIMENSIONLESS):
                raise DimensionError(f"dimensionful exponent in {e}")
            return _scaled(rec(e.base), e.exp)
        if isinstance(e, sp.Derivative):
            out = rec(e.expr)
            for var, count in e.variable_count:
                d = rec(var)
                out = {b: out[b] - count * d[b] for b in BASES}
            return out
        if isinstance(e, sp.Abs):
            return rec(e.args[0])
        if isinstance(e, sp.Sum):
            return rec(e.function)
        if isinstance(e, sp.core.function.AppliedUndef):
            name = e.func.__name__
            if name not in functions:
                raise DimensionError(f"no dimension declared for function {name}")
            return functions[name]
        if isinstance(e, sp.Function):  # exp, sin, hankel1, ...: dimensionless arguments
            for arg in e.args:
                if not _same(rec(arg), DIMENSIONLESS):
                    raise DimensionError(f"dimensionful argument of {e.func}: {arg}")
            return dict(DIMENSIONLESS)
        raise DimensionError(f"cannot take the dimension of {e!r}")

    return rec(sp.sympify(expr))


def check_relation(lhs, rhs, symbols: dict | None = None,
                   functions: dict | None = None) -> tuple[bool, str]:
    """Dimensional consistency of ``lhs = rhs``: (consistent, evidence) (dimensional analysis)."""
    try:
        d_l = dimension_of(lhs, symbols, functions)
        d_r = dimension_of(rhs, symbols, functions)
    except DimensionError as exc:
        return False, f"inconsistent: {exc}"
    if _same(d_l, d_r):
        return True, f"consistent [{format_dimension(d_l)}]"
    return False, f"inconsistent: [{format_dimension(d_l)}] vs [{format_dimension(d_r)}]"


def format_dimension(d: dict) -> str:
    """``L^a M^b T^c`` with zero powers left out."""
    parts = [f"{b[0].upper()}^({sp.simplify(d[b])})" for b in BASES if sp.simplify(d[b]) != 0]
    return " ".join(parts) or "1"
