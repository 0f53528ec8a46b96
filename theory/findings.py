"""Findings: one defect of the paper that several claims show, named once.

A check that finds a defect another claim shares names it (``Verdict.finding``); the report
states each finding once, with the claims that show it and their computed evidence, instead of
one finding per claim.  The words here say what the finding is about; whether a claim shows it
is decided by its check, never here.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Finding:
    """A defect shared by several claims: a title and what the claims have in common."""

    title: str
    about: str


FINDINGS = {
    "contact-indexing": Finding(
        "One index shift in the contacts",
        "Eqs. 2 and 3 give the contact above grain n the load n m g (as if a wall pressed on "
        "grain 1 with m g), while the overlap after eq. 1 and eq. 19 number contact n below "
        "grain n of a chain with a free top, where it carries n m g; one shift of the contact "
        "index, whose effect on the force constants vanishes relative to n deep in the chain"),
    "exponent-algebra": Finding(
        "The exponent algebra after eq. 12",
        "The wavenumber k = v_ph/omega has the wrong dimension; with k = omega/v_ph the "
        "dominant balance of eq. 12 gives the same relation as omega ~ v/psi, so the two "
        "exponent equations are dependent and fix no exponent; the paper's exponents follow "
        "from its subdominant term; where they are right, the lattice-dispersion "
        "re-derivation, not the paper's algebra, is what gives them"),
    "depth-coincidence": Finding(
        "Agreement at the paper's depth that does not survive h -> infinity",
        "At the paper's depth (its chain length, fits over h up to half of it) the simulations "
        "confirm these "
        "exponent claims, but "
        "the depth study's exponents as h -> infinity (running exponents extrapolated with a "
        "correction-to-scaling fit) do not bear them out at some or all of their p: the "
        "agreement is a coincidence of depth, the running exponents still moving at h ~ 1000"),
}
# a coincidence of depth: a claim decided by the simulations at the paper's depth (its request
# one of these kinds) that holds there, while its asymptotic verdict says it does not hold
DECIDED_AT_DEPTH = ("fit", "agreement-up-to", "deviation-at-large-p")
RIGHT_AT_DEPTH = ("holds", "holds-with-tension")
WRONG_AS_H_INF = ("fails", "regime-limited")


def findings_json(verdicts) -> list[dict]:
    """Each finding that some verdict shows: its name, words, and the claims that show it."""
    out = []
    for name, f in FINDINGS.items():
        ids = [v.claim_id for v in verdicts if v.finding == name]
        if ids:
            out.append({"name": name, "title": f.title, "about": f.about, "claims": ids})
    return out


def depth_coincidence(rows: list[dict]) -> dict | None:
    """The depth-coincidence finding, computed from the two verdicts of each claim row of the
    audit JSON (``verdict``: at the paper's depth; ``asymptotic["verdict"]``: as h -> oo);
    None where no claim shows it."""
    ids = [r["id"] for r in rows if r["verdict"] in RIGHT_AT_DEPTH
           and (r.get("request") or {}).get("kind") in DECIDED_AT_DEPTH
           and (r.get("asymptotic") or {}).get("verdict") in WRONG_AS_H_INF]
    if not ids:
        return None
    f = FINDINGS["depth-coincidence"]
    return {"name": "depth-coincidence", "title": f.title, "about": f.about, "claims": ids}
