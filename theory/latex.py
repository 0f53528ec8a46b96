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


def _key(name: str) -> str:
    """A dict key as a label: a symbol name as ``name = ``; a term label ("k/h", "1/h^2",
    "k k") as "term k/h:", so that it never reads as an equation."""
    if name.isidentifier():
        return f"{sp.latex(sp.Symbol(name))} = "
    tex = name.replace("^2", "^{2}").replace(" ", r"\,")
    return rf"\text{{term }}{tex}\!:\ "


def to_latex(expr) -> str:
    """LaTeX of an expression, a {name: expression} dict or a sequence of expressions."""
    if isinstance(expr, dict):
        return r",\quad ".join(f"{_key(str(k))}{to_latex(v)}" for k, v in expr.items())
    if isinstance(expr, (list, tuple, set)):
        return r",\quad ".join(to_latex(v) for v in expr)
    expr = display(sp.sympify(expr))
    return sp.latex(expr, symbol_names=symbol_names(expr))


# transcription keys that are not a symbol's name, as the report labels them (LaTeX)
KEY_LABELS = {
    "d2omega_dk2": r"\partial^{2}\omega/\partial k^{2}", "vph_over_sqrt_mu": r"v_{ph}/\sqrt{\mu}",
    "exponent_xi_gamma": r"\text{exponent }\xi - \gamma/2",
    "d_exponent_dp": r"d(\text{exponent})/dp", "mu_exponent": r"\text{exponent of }\mu",
    "pressure_exponent_in_h": r"\text{exponent of the pressure in }h",
    "group_minus_phase_exponent": r"\text{group minus phase-velocity exponent}",
    "horizontal_g": r"g\ \text{(horizontal chain)}", "length_m": r"\text{length (m)}",
    "mass_kg": r"\text{mass (kg)}", "time_s": r"\text{time (s)}", "err": r"\text{error}",
    "lhs": r"\text{left side}", "rhs": r"\text{right side}",
}
SYMBOL_SUB = 3  # longest subscript a key may have to be typeset as a symbol (v_max, v_ph)


def key_label(key: str) -> str:
    """A transcription key as a LaTeX label: a symbol's name (``c_1``, ``psi_n``, ``v_max``)
    typeset by sympy, any other key in words (``KEY_LABELS``, else its underscores as spaces)."""
    if key in KEY_LABELS:
        return KEY_LABELS[key]
    from sympy.printing.latex import greek_letters_set

    base, _, sub = key.partition("_")
    short = len(base) <= 2 or base in greek_letters_set
    if key.isidentifier() and short and len(sub) <= SYMBOL_SUB and "_" not in sub:
        return sp.latex(sp.Symbol(key))
    return r"\text{" + key.replace("_", " ") + "}"


def transcription(asserted: dict) -> list[dict]:
    """A claim's ``asserted`` as [{"key", "label", "latex"}], its words and flags left out."""
    return [{"key": k, "label": key_label(k), "latex": to_latex(v)} for k, v in asserted.items()
            if not isinstance(v, (str, bool, tuple))]


# Formulas that appear in evidence as text (sympy's str form), with their LaTeX: a check that
# writes a formula into its evidence registers it, and ``markup`` splits evidence into text and
# math parts so that the report typesets every formula from sympy's LaTeX.
_FORMULAS: dict[str, str] = {}
MIN_FORMULA = 3  # shorter str forms (a digit, "p") are left as text: they occur in words


def register(text: str, latex: str) -> str:
    """Remember ``text`` (a formula's str form in evidence) as ``latex``; returns ``text``."""
    if len(text) >= MIN_FORMULA and not text.replace(".", "").lstrip("-").isdigit():
        _FORMULAS[text] = latex
    return text


def markup(text: str | None) -> list[list[str]]:
    """``text`` as [["text", ...], ["math", latex], ...]: registered formulas, longest first."""
    if not text:
        return []
    parts: list[list[str]] = [["text", text]]
    for formula in sorted(_FORMULAS, key=len, reverse=True):
        out = []
        for kind, chunk in parts:
            if kind != "text" or formula not in chunk:
                out.append([kind, chunk])
                continue
            pieces = chunk.split(formula)
            for i, piece in enumerate(pieces):
                if piece:
                    out.append(["text", piece])
                if i < len(pieces) - 1:
                    out.append(["math", _FORMULAS[formula]])
        parts = out
    return parts
