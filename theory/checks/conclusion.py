"""Checks of the conclusion: dispersion although energy and momentum are conserved, and the
horizontal chain's soliton that the vertical chain no longer carries."""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.checks.registry import check, verdict
from theory.derivation import Derivation
from theory.request import NumericRequest
from theory.simulation import scenes


def _momentum() -> Derivation:
    """d/dt of the chain's momentum from [HJK eq. 1] with a free top and grain N on a wall."""
    N, F_w = sp.symbols("N F_w", positive=True)
    d = Derivation("momentum of the chain")
    # the sum of eq. 1 over n: the contact forces cancel in pairs, gravity and the wall remain
    d.add("integrate", ["eq1"], sp.Eq(sp.Symbol("dP/dt"), N * M.m * M.g - F_w),
          "the sum of eq. 1 over n = 1..N: internal contact forces cancel, gravity N m g and "
          "the wall's force F_w remain")
    d.add("equilibrium", ["eq19"], sp.Eq(F_w, N * M.m * M.g),
          "at rest the wall carries the whole column; the pulse's momentum stays constant "
          "only until the front reaches the wall")
    return d


def _horizontal(c, claims, kind: str, what: str):
    req = NumericRequest(kind, ("v_max",), scenes(claims, (M.HERTZ_P,)))
    return verdict(c, "needs-numerics", what, rules=("compare",), request=req,
                   derivation=_momentum())


@check("conclusion:dispersive")
def _dispersive(c, claims):
    return _horizontal(c, claims, "dispersive-conserving",
                       "energy is conserved by eq. 1; the momentum of the chain "
                       "changes by N m g - F_w (gravity and the wall): the momentum of the pulse "
                       "is conserved only until it reaches the wall; that the dispersion comes "
                       "from gravity needs the chain without it (g = 0) beside the vertical one")


@check("conclusion:no-soliton")
def _no_soliton(c, claims):
    return _horizontal(c, claims, "horizontal-soliton",
                       "a horizontal chain (g = 0, no precompression) must carry a "
                       "solitary wave of constant speed and shape, its speed growing with its "
                       "amplitude as in Nesterenko's theory, while the vertical chain's pulse "
                       "spreads; decided by simulating both")
