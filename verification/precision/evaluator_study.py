"""Exact-solution evaluators: cost per call against certified correct digits of
H^(1)_nu(x) [HJK eq. 7] (numerics/hankel_accuracy.py: its reference and digit bound)."""

from __future__ import annotations

import math
from collections.abc import Callable

from verification.precision.wall_time import best_of

EVALUATOR_P = 1.5  # nu = 1/(1+p) = 0.4, the paper's Hertz chain
EVALUATOR_X = (1.0, 30.0, 1e4)  # small, cancelling (Arb's series), and asymptotic arguments
MPMATH_DPS = (10, 15, 30, 50)
ARB_BITS = (53, 110, 220)
ASYMPTOTIC_TERMS = (1, 2, 4, 8)


def evaluator_families() -> dict[str, list[tuple[float, int, Callable]]]:
    """{family: [(knob, nominal digits, value(nu, x))]}: the registry's evaluator builders
    (numerics/hankel_accuracy.py) over their precision knobs."""
    from numerics import hankel_accuracy as ha
    from numerics.hankel_arb import hankel1_via_k

    return {
        "mpmath": [(d, d, ha._mpmath(d)) for d in MPMATH_DPS],
        "arb K midpoint": [(b, int(b * math.log10(2)), ha._arb_fixed(b, hankel1_via_k))
                           for b in ARB_BITS],
        "scipy": [(53, 16, ha._scipy)],
        "asymptotic [HJK eq. 8]": [(t, 40, ha._asymptotic(t)) for t in ASYMPTOTIC_TERMS],
    }


def evaluator_study(xs=EVALUATOR_X, repeat: int = 3) -> list[dict]:
    """Microseconds per call (best of ``repeat``) and certified digits, per family and x."""
    from numerics.hankel_accuracy import correct_digits, reference

    nu = 1.0 / (1.0 + EVALUATOR_P)
    rows = []
    for x in xs:
        mid, rad = reference(nu, float(x))
        for family, members in evaluator_families().items():
            for knob, cap, fn in members:
                try:
                    sec, val = best_of(lambda fn=fn, x=x: fn(nu, float(x)), repeat)
                except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError):
                    sec, val = math.nan, math.nan
                rows.append(dict(family=family, knob=knob, x=float(x), nu=nu,
                                 us_per_call=1e6 * sec,
                                 correct_digits=correct_digits(val, mid, rad, cap)))
    return rows
