"""The paper's simulation results (text after [HJK eq. 19], Figs. 2-3) against the theory.

The fitted exponents themselves are for the harness (verification/) to reproduce; here they are
compared with the theory's exponents at p = 3/2 with the paper's own error bars, and the
requests for the harness are made from the claims' transcriptions.
"""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.exponents import OBSERVABLE_EXPONENTS, exponent
from theory.request import NumericRequest, PaperFit, Scenes
from theory.verdict import Z_AGREE

R = sp.Rational
# the audit's samples of the p axis of Fig. 3 (1 to 6): quarter steps up to p = 2, where the
# paper sees agreement, then the large p where it sees the deviation
FIG3_P = (1, R(5, 4), R(3, 2), R(7, 4), 2, R(5, 2), 3, 4, 5, 6)
# the audit's impulse scan at p = 3/2 for "a regime of initial impulse" (v_i from 1e-4 to
# 10 program units: from the linear chain to a top contact driven far past its static overlap)
IMPULSE_SCAN = (R(1, 10**4), R(1, 10**3), R(1, 100), R(1, 10), R(3, 10), 1, 3, 10)
# the samples of p for the exponents of [HJK eq. 15] [HJK eq. 16] [HJK eq. 17] [HJK eq. 18]
EXPONENT_P = (R(5, 4), R(3, 2), 2, R(5, 2), 4, 6)


def z_score(observable: str, value: sp.Expr, err: sp.Expr, p_value: sp.Expr,
            which: str = "paper") -> tuple[sp.Expr, sp.Expr]:
    """(theory exponent at p, (value - theory)/err) for one fitted exponent."""
    theory = exponent(OBSERVABLE_EXPONENTS[observable], which).subs(M.p, p_value)
    return theory, (value - theory) / err


def scenes(claims: dict, p_values) -> Scenes:
    """The paper's scenes at ``p_values``: its impulse and chain length as transcribed."""
    return Scenes(tuple(float(q) for q in p_values),
                  float(claims["text:weak-impulse"].asserted["v_i"]),
                  int(claims["text:chain-length"].asserted["N"]))


def fit_request(asserted: dict, N: int) -> NumericRequest:
    """The request for one fitted exponent: simulate its scene, compare with the paper's fit."""
    obs = asserted["observable"]
    theory, _ = z_score(obs, asserted["value"], asserted["err"], asserted["p"])
    fit = PaperFit(float(asserted["value"]), float(asserted["err"]), float(theory),
                   OBSERVABLE_EXPONENTS[obs])
    return NumericRequest("fit", (obs,), Scenes((float(asserted["p"]),),
                                                float(asserted["v_i"]), int(N)),
                          paper_fit=fit)


def half_unit(quoted: str) -> sp.Rational:
    """Half a unit of the last decimal of a number as quoted ("-0.250" -> 0.0005)."""
    decimals = len(quoted.split(".")[1]) if "." in quoted else 0
    return sp.Rational(1, 2) / 10**decimals


def judge_numeric(request: NumericRequest, result: dict) -> tuple[bool, str]:
    """Compare a harness result {"value", "err"} with the paper's fit (2 combined sigma)."""
    paper = request.paper_fit
    value, err = float(result["value"]), float(result.get("err", 0.0))
    sigma = (err**2 + paper.err ** 2) ** 0.5
    z = (value - paper.value) / sigma if sigma > 0 else float("inf")
    return abs(z) <= Z_AGREE, (f"ours {value:.4f}±{err:.4f} vs paper's fit "
                               f"{paper.value}±{paper.err}: z (ours vs paper's fit, combined "
                               f"errors) = {z:+.2f}")
