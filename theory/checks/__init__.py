"""The comparisons of the audit: one check per claim, each returning a computed Verdict that
carries its Derivation and, where numbers must decide, its typed request.

A check re-derives the claim from the model (or from earlier claims) with the derivation
modules, compares the result with ``claim.asserted`` and maps the comparison to a verdict with
``theory.verdict.decide``.  Nothing here states a verdict without computing it.  One module per
section of the paper; ``CHECKS`` (claim id -> check) is the single entry point.
"""

from theory.checks import (  # noqa: F401  (each module registers its checks)
    bessel,
    conclusion,
    continuum,
    exponent_algebra,
    introduction,
    model,
    simulation,
)
from theory.checks.registry import CHECKS

__all__ = ["CHECKS"]
