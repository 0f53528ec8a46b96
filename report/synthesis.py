"""The synthesis's numbers, arranged: the headline laws (theory/headline.py via the bundle),
what each of the paper's laws is worth per p as h -> infinity (the depth study's rows), the
combined test across p (verification/decide/combined.py) and the final verdict counts.

Arrangement only: every number comes from the bundle; the asymptotic rows are read from
whatever depth study the bundle carries, so the words follow the data.
"""

from __future__ import annotations

import math

from report.latex import Tex
from theory.verdict import VERDICTS, Z_BUDGET
from verification.decide.combined import combined

LAW_NAMES = {"paper": "the paper's law", "leading_pulse": "the leading-pulse law",
             "lattice_dispersion": "the lattice-dispersion law"}


def headline(bundle) -> dict | None:
    """The headline as the template prints it (LaTeX marked as such)."""
    h = bundle.exponents.get("headline")
    if not h:
        return None
    obs = {}
    for name, e in h["observables"].items():
        arms = [dict(a, law=Tex(a["law"]), delta=Tex(a["delta"]), at_latex=Tex(a["at_latex"]),
                     at_lo=Tex(a.get("at_lo", "")))
                for a in e["arms"]]
        obs[name] = {"paper": Tex(e["paper"]), "arms": arms}
    below = obs["displacement"]["arms"][0]
    return {"obs": obs, "same_delta": h["same_delta"], "below": below,
            "z_agree": h["z_agree"], "z_tension": h["z_tension"]}


def worth(rows: list[dict]) -> list[dict]:
    """Per observable: the p where the paper's law agrees as h -> oo (|z| < Z_BUDGET) and
    where it does not, each with the law nearest there."""
    from verification.decide.verdicts import nearest_laws

    out: dict[str, dict] = {}
    for r in rows:
        z = r["z"]["paper"]
        entry = out.setdefault(r["observable"], {"observable": r["observable"], "agree": [],
                                                 "reject": [], "undecided": []})
        if not math.isfinite(z):
            entry["undecided"].append(r["p"])
        elif abs(z) < Z_BUDGET:
            entry["agree"].append(r["p"])
        else:
            entry["reject"].append((r["p"], z, " = ".join(nearest_laws(r))))
    return list(out.values())


def combined_test(rows: list[dict]) -> dict | None:
    """The combined chi^2 of the paper's and the leading-pulse law (None: no separating point)."""
    out = combined(rows)
    return out if out["points"] else None


def counts(bundle) -> list[dict]:
    """Per verdict: the final count, the count at the paper's depth (same when absent) and how
    many of the final ones carry the flag that the paper's derivation is invalid."""
    final = bundle.audit["summary"]
    at_depth = bundle.audit.get("summary_at_depth", final)
    flagged = bundle.audit.get("summary_derivation_invalid", {})
    return [{"verdict": v, "final": final.get(v, 0), "at_depth": at_depth.get(v, 0),
             "derivation_invalid": flagged.get(v, 0)} for v in VERDICTS]
