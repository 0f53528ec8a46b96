"""How a check compares and words what it found: identity of expressions, short forms,
intervals of p, dimensional checks."""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.derivation import vanishes
from theory.dimensions import DimensionError, check_relation, dimension_of, format_dimension
from theory.latex import register, symbol_names, to_latex

SHORT_OPS = 30  # factor a rational function of p for the evidence only when it is this small


def same(a, b) -> bool:
    """Whether ``a`` and ``b`` are identical (theory.derivation.vanishes on the difference)."""
    return vanishes(sp.sympify(a) - sp.sympify(b))[0]


def agree(ok: bool) -> str:
    """A comparison's outcome in words (never Python's True/False in evidence)."""
    return "agrees" if ok else "differs"


def fmt(e) -> str:
    """A short text form: a small rational function of p factored."""
    e = sp.powsimp(sp.sympify(e), force=True)
    only_p = e.free_symbols <= {M.p}
    e = sp.factor(e) if only_p and e.is_rational_function() and sp.count_ops(e) < SHORT_OPS else e
    return register(sp.sstr(e), to_latex(e))


def formula(text: str, *sides) -> str:
    """``text`` in evidence typeset as sympy's LaTeX of ``sides`` joined by "=" (an equation
    written in words in the evidence, its formula rendered by sympy)."""
    return register(text, " = ".join(sp.latex(e, symbol_names=symbol_names(e)) for e in sides))


def power(base: str, e) -> str:
    """``base^(e)`` in evidence, typeset as a power (theory.latex.register)."""
    return register(f"{base}^({fmt(e)})", f"{base}^{{{to_latex(e)}}}")


def dims(lhs, rhs, functions=None) -> str:
    """The dimensional check of ``lhs = rhs`` in words."""
    return check_relation(lhs, rhs, functions=functions)[1]


def argument_dims(expr, what: str = "arguments of exp and H dimensionless") -> str:
    """Dimensional check of an expression (sums of like terms, pure-number arguments)."""
    try:
        d = dimension_of(expr)
    except DimensionError as exc:
        return f"inconsistent: {exc}"
    return f"consistent ({what}) [{format_dimension(d)}]"


def interval(s: sp.Set) -> str:
    """An interval as [a, b) etc."""
    if isinstance(s, sp.Interval):
        text = (f"{'(' if s.left_open else '['}{s.start}, {s.end}"
                f"{')' if s.right_open else ']'}")
        return register(text, sp.latex(s))
    return register(sp.sstr(s), sp.latex(s))
