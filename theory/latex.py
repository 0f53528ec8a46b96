"""sympy objects as LaTeX, for a derivation's steps and a claim's transcription.

The rendering belongs to the symbolic side: a claim's Derivation is rendered where it is made
(theory/derivation.py), and the report (report/) only places the strings.
"""

from __future__ import annotations

import sympy as sp

MAX_OPS_TO_TIDY = 300  # beyond this many operations the presentation form costs seconds


def symbol_names(expr) -> dict:
    """LaTeX for symbols named like ``psi_{n+1}``, which sympy prints without the backslash."""
    out = {}
    for s in getattr(expr, "free_symbols", ()):
        if isinstance(s, sp.Symbol) and "{" in s.name and "_" in s.name:
            base, sub = s.name.split("_", 1)
            out[s] = f"{sp.latex(sp.Symbol(base))}_{sub}"
    return out


def display(expr):
    """A cheap presentation form: powers merged, common factors pulled out."""
    if not isinstance(expr, sp.Expr) or sp.count_ops(expr) > MAX_OPS_TO_TIDY:
        return expr
    return sp.factor_terms(sp.powsimp(sp.powdenest(expr, force=True), force=True))


def to_latex(expr) -> str:
    """LaTeX of an expression, a {name: expression} dict or a sequence of expressions."""
    if isinstance(expr, dict):
        return r",\quad ".join(f"{sp.latex(sp.Symbol(str(k)))} = {to_latex(v)}"
                               for k, v in expr.items())
    if isinstance(expr, (list, tuple, set)):
        return r",\quad ".join(to_latex(v) for v in expr)
    expr = display(sp.sympify(expr))
    return sp.latex(expr, symbol_names=symbol_names(expr))


def transcription(asserted: dict) -> list[dict]:
    """A claim's ``asserted`` as [{"key", "latex"}], its words and flags left out."""
    return [{"key": k, "latex": to_latex(v)} for k, v in asserted.items()
            if not isinstance(v, (str, bool, tuple))]
