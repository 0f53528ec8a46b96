"""The paper's simulation results (text after [HJK eq. 19], Figs. 2-3) against the theory.

The fitted exponents themselves are for the harness (verification/) to reproduce; here they are
compared with the theory's exponents at p = 3/2 with the paper's own error bars.
"""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.exponents import OBSERVABLE_EXPONENTS, exponent
from theory.verdict import Z_AGREE


def z_score(observable: str, value: sp.Expr, err: sp.Expr, p_value: sp.Expr,
            which: str = "paper") -> tuple[sp.Expr, sp.Expr]:
    """(theory exponent at p, (value - theory)/err) for one fitted exponent."""
    theory = exponent(OBSERVABLE_EXPONENTS[observable], which).subs(M.p, p_value)
    return theory, (value - theory) / err


def numeric_check(asserted: dict) -> dict:
    """The machine-readable request for the harness: what to simulate and what to compare."""
    obs = asserted["observable"]
    theory, _ = z_score(obs, asserted["value"], asserted["err"], asserted["p"])
    return {"observable": obs, "p": float(asserted["p"]), "v_i": float(asserted["v_i"]),
            "N": 2000, "paper_value": float(asserted["value"]),
            "paper_err": float(asserted["err"]), "theory": float(theory),
            "exponent": OBSERVABLE_EXPONENTS[obs]}


def half_unit(quoted: str) -> sp.Rational:
    """Half a unit of the last decimal of a number as quoted ("-0.250" -> 0.0005)."""
    decimals = len(quoted.split(".")[1]) if "." in quoted else 0
    return sp.Rational(1, 2) / 10**decimals


def judge_numeric(request: dict, result: dict) -> tuple[bool, str]:
    """Compare a harness result {"value", "err"} with the paper's fit (2 combined sigma)."""
    value, err = float(result["value"]), float(result.get("err", 0.0))
    sigma = (err**2 + request["paper_err"] ** 2) ** 0.5
    z = (value - request["paper_value"]) / sigma if sigma > 0 else float("inf")
    return abs(z) <= Z_AGREE, (f"harness {value:.4f}±{err:.4f} vs paper "
                                    f"{request['paper_value']}±{request['paper_err']}: z={z:+.2f}")
