"""The claims as the report shows them: quotes as LaTeX, evidence with its formulas typeset,
one-sentence findings, derivations shown once (a shared one referenced), findings grouped.

Selection and layout only: every verdict, evidence and derivation comes from the Audit's JSON.
"""

from __future__ import annotations

import re

from report.latex import (
    Tex,
    escape,
    first_clauses,
    is_math,
    paper_math,
    paper_text,
    parts_tex,
    prose,
)
from theory.verdict import LATEX_COLOURS

EVIDENCE_SENTENCE = 120  # characters of evidence in a summary sentence (cut at a clause)
LINE_LATEX = 140  # characters of LaTeX source per displayed line of transcriptions
QUIET = ("holds", "not-checkable", "needs-numerics")  # no finding: holds, or nothing to judge
FINAL_FIELDS = ("at_depth", "asymptotic", "rests_on", "derivation_invalid")  # data/verdicts.csv
VERDICT_COLORS = {verdict: name for verdict, (name, _) in LATEX_COLOURS.items()}


def _where(ref: str) -> str:
    kind, _, rest = ref.partition(":")
    return f"eq. ({rest})" if kind == "eq" else rest.replace("-", " ")


def _cite(ref: str) -> str:
    """Where a claim is in the paper as the text cites it: [HJK eq. N], or its text there."""
    kind, _, rest = ref.partition(":")
    if kind == "eq":
        return f"[HJK eq. {rest}]"
    where = re.sub(r"eq(\d+)", r"eq. \1", rest.replace("-", " "))
    return f"the paper's {where}" if where in ("abstract", "introduction", "conclusion") else (
        f"the paper's text, {where}")


def _sentence(c: dict) -> str:
    """One sentence for a finding: the correction if there is one, else the evidence's start."""
    text = c["correction"] or c["evidence"]
    if len(text) > EVIDENCE_SENTENCE:
        cut = text[:EVIDENCE_SENTENCE]
        ends = [i for i in range(len(cut)) if cut.startswith("; ", i)
                and cut[:i].count("(") == cut[:i].count(")")]  # never inside parentheses
        text = cut[: ends[-1]] if ends else cut.rsplit(" ", 1)[0] + " ..."
    return text


def _lines(items: list, width: int = LINE_LATEX) -> list[list]:
    """Short transcriptions side by side on one displayed line, long ones alone."""
    lines, line, used = [], [], 0
    for key, tex in items:
        size = len(tex) + len(key)
        if line and used + size > width:
            lines.append(line)
            line, used = [], 0
        line.append((key, tex))
        used += size
    return lines + ([line] if line else [])


def _label(a: dict) -> Tex:
    """A transcription's key as theory/latex.key_label typeset it (math), else in words."""
    return Tex(a.get("label") or r"\text{" + escape(a["key"].replace("_", " ")) + "}")


def _tex_or_text(c: dict, key: str) -> Tex:
    """Evidence or correction with its formulas typeset (theory/latex.markup's parts)."""
    parts = c.get(f"{key}_parts")
    return parts_tex(parts) if parts else prose(c.get(key) or "")


def _asymptotic(answer: dict | None) -> dict | None:
    """The verdict as h -> infinity (verification/decide/verdicts.py), with its colour."""
    if not answer:
        return None
    return {"verdict": answer["verdict"], "color": VERDICT_COLORS[answer["verdict"]],
            "evidence": prose(answer["evidence"]), "summary": prose(answer.get("summary", ""))}


def final_of(c: dict) -> dict:
    """The claim's final verdict (verification/decide/final.py); a bundle collected before
    the final verdicts existed: the verdict at the paper's depth."""
    return c.get("final") or {"verdict": c["verdict"], "rests_on": "the paper's depth",
                              "regime": c.get("correction") if c["verdict"] == "regime-limited"
                              else None}


def verdict_table(claims: list[dict]) -> tuple[list[str], list[list]]:
    """data/verdicts.csv: each claim's final verdict, the verdicts it rests on and the flag."""
    head = ["claim", "paper_ref", "verdict", *FINAL_FIELDS, "correction", "evidence"]
    return head, [[c["id"], c["paper_ref"], final_of(c)["verdict"],
                   *(final_of(c).get(k) for k in FINAL_FIELDS), c["correction"] or "",
                   c["evidence"]] for c in claims]


def claim_rows(bundle) -> list[dict]:
    """The claims with their quotes as LaTeX and their derivations, in the paper's order; a
    derivation several claims share is shown with the first and referenced by the others."""
    rows, shown = [], {}
    for i, c in enumerate(bundle.audit["claims"], start=1):
        derivation = c["derivation"] or {}
        steps = derivation.get("steps", [])
        name = derivation.get("name")
        final = final_of(c)
        detailed = final["verdict"] != "holds"
        shared = shown.get(name) if name and detailed else None
        if name and detailed and shared is None:
            shown[name] = i
        steps = [] if shared else steps
        math = c["paper_ref"].startswith("eq:") or is_math(c["quote"])
        rows.append({
            "n": i, "id": c["id"], "where": _where(c["paper_ref"]), "cite": _cite(c["paper_ref"]),
            "verdict": final["verdict"], "color": VERDICT_COLORS[final["verdict"]],
            "at_depth": c["verdict"], "at_depth_color": VERDICT_COLORS[c["verdict"]],
            "rests_on": final["rests_on"], "math": math,
            "derivation_invalid": bool(final.get("derivation_invalid")),
            "regime": (_tex_or_text(c, "correction") if final["regime"] and
                       final["regime"] == c["correction"] else prose(final["regime"] or "")),
            "quote": paper_math(c["quote"]) if math else paper_text(c["quote"]),
            "asserted": _lines([(_label(a), Tex(a["latex"])) for a in c["asserted"]]),
            "steps": [dict(s, latex=Tex(s["latex"]), inputs=", ".join(s["inputs"]),
                           note=parts_tex(s["note_parts"]) if s.get("note_parts")
                           else prose(s.get("note") or ""))
                      for s in steps],
            "evidence": c["evidence"], "correction": c["correction"],
            "rules": ", ".join(dict.fromkeys(c["rules"])), "dimensions": c["dimensions"],
            "sentence": _sentence(c), "detailed": detailed,
            "evidence_tex": _tex_or_text(c, "evidence"),
            "correction_tex": _tex_or_text(c, "correction"),
            "sentence_tex": first_clauses(c.get("correction_parts") or c.get("evidence_parts")
                                          or [["text", _sentence(c)]], EVIDENCE_SENTENCE),
            "derivation_name": name,
            "shared_with": shared, "finding": c.get("finding"), "derivation_ref": None,
            "asymptotic": _asymptotic(c.get("asymptotic")),
        })
    return rows


def holding_derivations(claims: list[dict]) -> list[dict]:
    """The derivations the holding claims rest on, each once, with the claims that use it;
    one a detailed claim already shows is referenced there instead."""
    shown = {c["derivation_name"]: c["n"] for c in claims if c["detailed"] and c["steps"]}
    out: dict = {}
    for c in claims:
        name = c["derivation_name"]
        if c["detailed"] or not name or not c["steps"]:
            continue
        if name in shown:
            c["derivation_ref"] = ("claim", shown[name])
            continue
        entry = out.setdefault(name, {"name": name, "steps": c["steps"], "claims": [],
                                      "k": len(out) + 1})
        entry["claims"].append(c)
        c["derivation_ref"] = ("derivation", entry["k"])
    return list(out.values())


def finding_groups(bundle, claims: list[dict]) -> list[dict]:
    """Each shared finding once, with the claims that show it (theory/findings.py)."""
    by_id = {c["id"]: c for c in claims}
    return [dict(f, rows=[by_id[cid] for cid in f["claims"]])
            for f in bundle.audit.get("findings", [])]
