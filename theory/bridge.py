"""The one bridge from theory's sympy expressions to numbers: sympy.lambdify.

Everything numeric that a formula of theory/ feeds (the exponents, the solitary wave's speed)
goes through ``to_numbers``, so a number compared in a test comes from the same expression the
audit derived.  "math" by default: theory never imports numpy (numerics may pass "numpy").
"""

from __future__ import annotations

import sympy as sp


def to_numbers(expr, args, modules="math"):
    """``callable(*args)`` for ``expr``; a free symbol outside ``args`` is a ValueError."""
    expr = sp.sympify(expr)
    extra = expr.free_symbols - set(args)
    if extra:
        raise ValueError(f"expression depends on more than {[str(a) for a in args]}: "
                         f"{sorted(map(str, extra))}")
    return sp.lambdify(tuple(args), expr, modules=modules)
