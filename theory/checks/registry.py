"""The registry of checks: claim id -> the function that computes its Verdict."""

from __future__ import annotations

from theory.verdict import Verdict

CHECKS: dict = {}


def check(*claim_ids: str):
    """Register the check of one claim (or of several claims judged alike)."""
    def register(fn):
        for claim_id in claim_ids:
            CHECKS[claim_id] = fn
        return fn
    return register


def verdict(claim, outcome, evidence, correction=None, rules=(), dims="n/a", request=None,
            derivation=None, finding=None) -> Verdict:
    """The Verdict on ``claim`` with its evidence, request, derivation and shared finding."""
    return Verdict(claim.id, outcome, evidence, correction, tuple(rules), dims, request,
                   derivation, finding)
