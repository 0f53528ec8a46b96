"""A combined test across p of the laws as h -> infinity, where single points do not decide.

The points that separate two laws are the (p, observable) points of the depth study where the
laws differ by more than ``SEPARATE`` (A_max and v_max for p != 1, 3; v_max for p > 3).  For
each law, chi^2 = sum z^2 over those points, with its two tails: the upper tail rejects the
law, the lower tail says the errors are too large (a chi^2 far below its dof is "too good").

Correlation: each p is its own simulation, so points at different p are independent; A_max and
v_max at one p come from the same run and may be correlated.  ``independent`` therefore also
gives the conservative form: one point per p (the one where the two laws are farthest apart in
units of its error), which needs no assumption about that correlation.
"""

from __future__ import annotations

import math

from scipy.stats import chi2

SEPARATE = 1e-3  # laws closer than this at a point do not separate there (errors are >~ 1e-3)


def separating(rows: list[dict], a: str, b: str) -> list[dict]:
    """The points where laws ``a`` and ``b`` (fields of ``rows[i]["theory"]``) differ, with
    finite z against both."""
    return [r for r in rows if abs(r["theory"][a] - r["theory"][b]) > SEPARATE
            and all(math.isfinite(r["z"][w]) for w in (a, b))]


def one_per_p(points: list[dict], a: str, b: str) -> list[dict]:
    """Per p, the point where the laws are farthest apart in units of its error."""
    best: dict[float, dict] = {}
    for r in points:
        gap = abs(r["theory"][a] - r["theory"][b]) / r["err"]
        if r["p"] not in best or gap > best[r["p"]]["_gap"]:
            best[r["p"]] = r | {"_gap": gap}
    return list(best.values())


def chi_square(points: list[dict], law: str) -> dict:
    """sum z^2 against ``law`` over ``points``: dof, chi^2, its spread sqrt(2 dof) under the
    law, its upper and lower tails."""
    n = len(points)
    x = sum(r["z"][law] ** 2 for r in points)
    return {"points": n, "chi2": x, "spread": math.sqrt(2 * n),
            "upper": float(chi2.sf(x, n)) if n else math.nan,
            "lower": float(chi2.cdf(x, n)) if n else math.nan}


def combined(rows: list[dict], a: str = "paper", b: str = "leading_pulse") -> dict:
    """Both laws against the separating points, all of them and one per p."""
    pts = separating(rows, a, b)
    per_p = one_per_p(pts, a, b)
    return {"laws": (a, b), "points": [(r["p"], r["observable"]) for r in pts],
            "all": {w: chi_square(pts, w) for w in (a, b)},
            "independent": {w: chi_square(per_p, w) for w in (a, b)}}
