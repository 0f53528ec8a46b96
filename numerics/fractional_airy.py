"""A_mu(x) = (1/pi) Re int_0^oo (-i k)^mu e^(i(k^3/3 + k x)) dk, the Weyl fractional derivative
of Airy's function that the leading pulse is made of (theory/pulse_shape.py), and its last zero.

Summed from theory's Maclaurin term (through theory/bridge.py, in mpmath): A_0 = Ai (DLMF
9.5.1), A_-1 = int_x^oo Ai, A_{mu+1} = -A_mu'.  The terms grow to about e^((2/3)|x|^(3/2))
before they fall, so the sum runs at WORK_DPS + that many digits (|x| <= X_MAX): the value is
good to about 1e-25 relative where it is not near a zero (tests: two precisions, DLMF values).
"""

from __future__ import annotations

import math
from functools import lru_cache

import mpmath as mp

from theory.bridge import to_numbers

WORK_DPS = 30
X_MAX = 12.0  # |x| the leading pulse needs (its first maxima lie at x > -3); far beyond: slow
SCAN_START, SCAN_STEP = 4.0, 0.05  # the last zero is searched downwards from x = 4
MAX_TERMS = 2000


@lru_cache(maxsize=1)
def _terms():
    from theory.pulse_shape import MU, J, X, derivation

    d = derivation()
    return (to_numbers(d.term, (MU, J, X), modules="mpmath"),
            to_numbers(d.pole_term, (), modules="mpmath"))


def _check(mu, x) -> None:
    if not -1 <= mu <= 7:
        raise ValueError(f"mu must be in [-1, 7] (the pulse and its quintic correction), "
                         f"got {mu!r}")
    if not abs(x) <= X_MAX:
        raise ValueError(f"|x| must be <= {X_MAX:g}, got {x!r}")


def airy_mu(mu: float, x: float, dps: int = WORK_DPS) -> mp.mpf:
    """A_mu(x) by its Maclaurin series (module doc), at ``dps`` digits beyond the terms' growth."""
    _check(mu, x)
    term, pole = _terms()
    extra = int((2 / 3) * abs(x) ** 1.5 / math.log(10)) + 5
    with mp.workdps(dps + extra):
        mu, x = mp.mpf(mu), mp.mpf(x)
        total, small = mp.mpf(0), 0
        for j in range(MAX_TERMS):
            if j == 0 and abs(mu + 1) < mp.mpf(10) ** (-dps):
                t = pole()  # Gamma's pole at mu = -1 (theory: the limit, 1/3)
            else:
                t = term(mu, j, x)
            total += t
            small = small + 1 if abs(t) <= mp.mpf(10) ** (-dps - 3) * max(abs(total), 1) else 0
            if small >= 3 and j > 3 * abs(x):  # three terms in a row below the target
                return +total
        raise ArithmeticError(f"A_{mu}({x}) did not converge in {MAX_TERMS} terms")


def last_zero(mu: float, dps: int = WORK_DPS) -> mp.mpf:
    """The largest zero of A_mu (A_mu > 0 beyond it, as Ai): the front's first extremum of the
    order below.  Bracketed on a downward grid from SCAN_START, then refined (Illinois)."""
    x, f0 = SCAN_START, airy_mu(mu, SCAN_START, dps)
    if not f0 > 0:
        raise ArithmeticError(f"A_{mu}({SCAN_START}) = {f0} is not positive")
    while x > -X_MAX + SCAN_STEP:
        x2 = x - SCAN_STEP
        f1 = airy_mu(mu, x2, dps)
        if f1 <= 0:
            with mp.workdps(dps):
                return mp.findroot(lambda y: airy_mu(mu, y, dps), (x2, x), solver="illinois",
                                   tol=mp.mpf(10) ** (-dps + 2))
        x, f0 = x2, f1
    raise ArithmeticError(f"A_{mu} has no zero above {-X_MAX:g}")
