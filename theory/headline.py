"""The audit's headline: the leading-pulse laws (theory/leading_pulse.py) beside the paper's
[HJK eq. 10] [HJK eq. 15], their difference delta(p), where it vanishes and how large it gets.

Everything here is computed from the two theory sets (theory/exponents.SETS): the arms of the
leading-pulse Piecewise (p < 3 and p >= 3), the difference per arm, its zeros in the studied
range, and its largest size on each arm with the point where it is reached (stationary points
and ends of the arm).  ``precision`` is the error a measured exponent needs for the law it sits
on to agree (|z| < Z_AGREE) while the other is rejected (|z| >= Z_TENSION): |delta| over
(Z_AGREE + Z_TENSION), the z of the two laws adding up to |delta|/error.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.latex import to_latex
from theory.verdict import Z_AGREE, Z_TENSION

P_RANGE = (1, 6)  # the range of p the paper's Fig. 3 and the depth study cover
OBSERVABLES = ("displacement", "grain_velocity")  # A_max and v_max: where the laws differ


def arms(expr: sp.Expr) -> list[tuple[sp.Expr, tuple]]:
    """[(arm, (lo, hi))] of a Piecewise in p over P_RANGE, split where its condition changes;
    an expression that is not a Piecewise is one arm over the whole range."""
    expr = sp.piecewise_fold(expr)
    if not isinstance(expr, sp.Piecewise):
        return [(expr, P_RANGE)]
    out, lo = [], sp.Integer(P_RANGE[0])
    for arm, cond in expr.args:
        if cond is sp.true:
            out.append((arm, (lo, sp.Integer(P_RANGE[1]))))
            break
        hi = sp.solve_univariate_inequality(cond, M.p, relational=False).sup
        out.append((arm, (lo, hi)))
        lo = hi
    return out


def largest(expr: sp.Expr, lo, hi) -> tuple[sp.Expr, sp.Expr]:
    """(max |expr|, where) on [lo, hi]: at a stationary point or an end."""
    points = [lo, hi] + [c for c in sp.solve(sp.diff(expr, M.p), M.p)
                         if c.is_real and lo <= c <= hi]
    best = max(points, key=lambda c: abs(float(expr.subs(M.p, c))))
    return sp.nsimplify(sp.Abs(sp.simplify(expr.subs(M.p, best)))), sp.simplify(best)


def _arm_entry(law: sp.Expr, paper: sp.Expr, span: tuple) -> dict:
    delta = sp.factor(sp.simplify(law - paper))
    size, where = largest(delta, *span) if delta != 0 else (sp.Integer(0), span[0])
    zeros = sorted({z for z in sp.solve(delta, M.p) if z.is_real
                    and span[0] <= z <= span[1]}) if delta != 0 else []
    return {"lo": span[0], "hi": span[1], "law": sp.factor(law), "delta": delta,
            "at_lo": sp.simplify(law.subs(M.p, span[0])),
            "max": size, "at": where, "zeros": zeros,
            "precision": size / (Z_AGREE + Z_TENSION)}


@lru_cache(maxsize=1)
def headline() -> dict:
    """{observable: [arm entries]}: per arm of the leading-pulse law its formula, the paper's
    formula, delta = law - paper, its zeros, its largest size (and where) and the precision a
    decision between the two needs."""
    from theory.exponents import SETS

    lp, paper = SETS["leading-pulse"](), SETS["paper"]()
    return {name: {"paper": sp.factor(paper[name]),
                   "arms": [_arm_entry(law, paper[name], span) for law, span in
                            arms(lp[name])]}
            for name in OBSERVABLES}


def same_delta_below_3() -> bool:
    """Whether delta(p) is one expression for both observables on the arm p < 3 (it is)."""
    h = headline()
    first = [h[name]["arms"][0]["delta"] for name in OBSERVABLES]
    return all(sp.simplify(d - first[0]) == 0 for d in first)


def to_json() -> dict:
    """The headline as LaTeX and numbers, for the report (verification/collect)."""
    out = {}
    for name, entry in headline().items():
        out[name] = {"paper": to_latex(entry["paper"]), "arms": [
            {"lo": float(a["lo"]), "hi": float(a["hi"]), "law": sp.latex(a["law"]),
             "delta": sp.latex(a["delta"]), "at_lo": sp.latex(a["at_lo"]),
             "max": float(a["max"]), "at": float(a["at"]),
             "at_latex": sp.latex(a["at"]), "zeros": [float(z) for z in a["zeros"]],
             "precision": float(a["precision"])} for a in entry["arms"]]}
    return {"observables": out, "same_delta": same_delta_below_3(),
            "z_agree": Z_AGREE, "z_tension": Z_TENSION}
