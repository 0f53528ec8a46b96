"""A pytest helper for users' own suites: pin an exponent formula against the simulated chain.

    from granaudit.testing import assert_exponent

    def test_displacement_law():
        assert_exponent("-(p-1)/(4*p)", "A_max", p=1.5, depth="asymptotic")

The measurement is verification/decide/formula.py's (depth studies or fits, through the same cache
as sweeps: ``$GRANAUDIT_CACHE`` or ``~/.cache/granaudit``), so a suite of such tests is
seconds when warm; the verdict is ``compare``'s (|z| within theory.verdict's Z_BUDGET).
"""

from __future__ import annotations

from store.cache import Cache
from verification.decide.formula import (
    ASYMPTOTIC_VI,
    PAPER_VI,
    compare,
    measured,
    parse_depth,
    parse_formula,
)
from verification.measure.observables import READINGS


def assert_exponent(formula: str, observable: str, p: float, depth="asymptotic",
                    v_i: float | None = None, N: int | None = None, cache=True) -> dict:
    """Raise AssertionError (measured, candidate, error, z) unless ``formula`` agrees with
    ``observable``'s exponent at ``p`` and ``depth`` (asymptotic, paper or an integer N;
    ``N``: the depth studies' length).  ``cache``: True (the default cache), False (none), or
    a Cache.  Returns the comparison (compare's document) when it agrees."""
    if observable not in READINGS:
        raise ValueError(f"observable must be one of {', '.join(READINGS)}, got {observable!r}")
    expr = parse_formula(formula)
    where = parse_depth(depth, N)
    if v_i is None:
        v_i = ASYMPTOTIC_VI if where.mode == "asymptotic" else PAPER_VI
    store = Cache() if cache is True else (cache or None)
    m = measured((float(p),), float(v_i), where, store)
    if m["failed"]:
        raise RuntimeError(f"the run at p = {p:g} failed: {m['failed'][0]['reason']}")
    doc = compare(expr, m["rows"][observable])
    pt = doc["worst"]
    line = (f"{observable} at p = {p:g} ({where.to_dict()['what']}, v_i = {v_i:g}): measured "
            f"{pt['measured']:.5f} +- {pt['err']:.5f}, candidate {doc['formula']} = "
            f"{pt['candidate']:.5f}, z = {pt['z']:.2f} (budget |z| <= {doc['budget_z']:g})")
    if pt.get("deepest"):
        d = pt["deepest"]
        line += f"; running exponent at h = {d['h']:.0f}: {d['exponent']:.5f} +- {d['err']:.5f}"
    if doc["verdict"] != "agrees":
        raise AssertionError(line)
    return doc | {"summary": line}
