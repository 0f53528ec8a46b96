"""The depth study in the report: the running exponents against h (figure and CSV), the
asymptotic exponents against each theory, how the verdicts changed from the paper's depth to
h -> infinity, and the numbers the synthesis states.

Arrangement only: every number comes from ``Bundle.depth`` (verification/collect/bundle.py
``depth_document``) and the audit rows' ``asymptotic`` answers.
"""

from __future__ import annotations

import math
import pathlib

import numpy as np

from report import figures as F
from theory.exponents import SETS

THEORIES = tuple(s.field for s in SETS.values())  # the depth study's table fields
THEORY_STYLE = {"paper": ("k", "-"), "lattice_dispersion": ("#d62728", (0, (2, 2))),
                "leading_pulse": ("#2ca02c", (0, (5, 1, 1, 1)))}
THEORY_LABEL = {s.field: s.label for s in SETS.values()}


def _num(x) -> float:
    return math.nan if x is None else float(x)


def _done(depth: dict) -> dict:
    """The studies that ran (a failed one is named in the text, not drawn)."""
    return {k: d for k, d in depth["studies"].items() if "failed" not in d}


def _limits(doc: dict, name: str) -> tuple[float, float]:
    """A y-range that shows every law at this p and the deeper half of the running exponents
    (the shallow transient would flatten the difference the panel is for)."""
    loc = doc["local"][name]
    deep = [_num(r["exponent"]) for r in loc[len(loc) // 2:]]
    values = [v for v in deep + [doc["theory"][w][name] for w in THEORIES] if math.isfinite(v)]
    lo, hi = min(values), max(values)
    pad = max(0.25 * (hi - lo), 2e-3)
    return lo - pad, hi + pad


def running_exponents(depth: dict, folder: pathlib.Path) -> F.Figure:
    """Small multiples: one row per p, one column per observable; the running exponents
    d ln X / d ln h against h with their errors, and each theory's law at that p as a
    horizontal line (one line style per law, the same in every panel)."""
    plt = F.plt
    done = _done(depth)
    keys = sorted(done, key=float)
    fig, axes = plt.subplots(len(keys), len(F.OBSERVABLES), figsize=(7.0, 0.8 * len(keys) + 0.9),
                             sharex=True, squeeze=False, layout="constrained")
    rows = []
    for doc in done.values():
        for name in F.OBSERVABLES:
            rows += [[doc["scene"]["p"], name, r["h"], r["h_lo"], r["h_hi"], r["exponent"],
                      r["err"]] + [doc["theory"][w][name] for w in THEORIES]
                     for r in doc["local"][name]]
    for i, key in enumerate(keys):
        doc = done[key]
        for j, name in enumerate(F.OBSERVABLES):
            ax, loc = axes[i, j], doc["local"][name]
            h = np.array([_num(r["h"]) for r in loc])
            y = np.array([_num(r["exponent"]) for r in loc])
            e = np.array([_num(r["err"]) for r in loc])
            ax.fill_between(h, y - e, y + e, color="C0", alpha=0.35, lw=0)
            ax.plot(h, y, color="C0", lw=0.9)
            for w in THEORIES:
                ax.axhline(doc["theory"][w][name], color=THEORY_STYLE[w][0],
                           ls=THEORY_STYLE[w][1], lw=0.8)
            ax.set_ylim(*_limits(doc, name))
            ax.set_xscale("log")
            ax.tick_params(labelsize=6)
            if i == 0:
                ax.set_title(F.LABELS[name], fontsize=7)
            if j == 0:
                ax.set_ylabel(f"p = {key}", fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("depth h (grains)", fontsize=7)
    handles = [plt.Line2D([], [], color="C0", lw=0.9)]
    labels = ["running exponent (band: its error)"]
    for w in THEORIES:
        handles.append(plt.Line2D([], [], color=THEORY_STYLE[w][0], ls=THEORY_STYLE[w][1], lw=0.8))
        labels.append(f"{THEORY_LABEL[w]} law")
    fig.legend(handles, labels, loc="outside lower center", ncol=4, fontsize=7)
    header = ["p", "observable", "h", "h_lo", "h_hi", "exponent", "err",
              *(f"theory_{w}" for w in THEORIES)]
    return F._finish(fig, folder, F.STEMS["running_exponents"], header, rows)


def asymptotic_rows(depth: dict) -> list[dict]:
    """One row per (p, observable): X_inf with its error and method, each law, z per law."""
    rows = []
    for doc in _done(depth).values():
        for name in F.OBSERVABLES:
            fit = doc["asymptotic"][name]
            rows.append({"p": doc["scene"]["p"], "observable": name,
                         "exponent": _num(fit["exponent"]), "err": _num(fit["err"]),
                         "method": fit.get("method", ""),
                         "theory": {w: doc["theory"][w][name] for w in THEORIES},
                         "z": {w: _num(doc["verdicts"][name][w]["z"]) for w in THEORIES},
                         "verdict": {w: doc["verdicts"][name][w]["verdict"]
                                     for w in THEORIES}})
    return rows


def validation_rows(depth: dict) -> list[dict]:
    """One row per (p, v_i) of the deep study's check against the time-domain chain: grains
    checked, the largest relative differences of A_max and v_max, and the mark's form."""
    rows = []
    width = {doc["scene"]["p"]: doc["theory"]["leading_pulse"]["T_max"]
             for doc in _done(depth).values()}  # the pulse's width exponent, beside the mark's
    for v in depth.get("validation", []):
        if "failed" in v:
            rows.append({"p": v["p"], "v_i": v["v_i"], "N": v["N"], "failed": v["failed"]})
            continue
        forms = {k: v["mark"][k]["form"] for k in ("A_max", "v_max")}
        rows.append({"p": v["p"], "v_i": v["v_i"], "N": v["N"], "h": v["h_checked"],
                     "A_max": v["max_rel_diff"]["A_max"], "v_max": v["max_rel_diff"]["v_max"],
                     "A_max_dt0": v["max_rel_diff_dt0"]["A_max"],
                     "v_max_dt0": v["max_rel_diff_dt0"]["v_max"], "form": forms,
                     "width": width.get(v["p"], math.nan)})
    return rows


def change_rows(bundle) -> list[dict]:
    """Each exponent claim: its verdict at the paper's depth, as h -> infinity and the final
    one (verification/decide/final.py)."""
    return [{"id": c["id"], "at_depth": c["verdict"], "asymptotic": c["asymptotic"]["verdict"],
             "final": (c.get("final") or {}).get("verdict", c["verdict"]),
             "changed": c["verdict"] != c["asymptotic"]["verdict"],
             "evidence": c["asymptotic"]["evidence"]}
            for c in bundle.audit["claims"] if c.get("asymptotic")]


def synthesis(bundle) -> dict:
    """The numbers the synthesis states: the study's size, the verdicts that changed, the
    claims whose agreement is a coincidence of depth, and per observable at p = 3/2 (where
    studied) X_inf with z against each law."""
    depth = bundle.depth
    changes = change_rows(bundle)
    coincidence = next((f["claims"] for f in bundle.audit.get("findings", [])
                        if f["name"] == "depth-coincidence"), [])
    hertz = [r for r in asymptotic_rows(depth) if abs(r["p"] - 1.5) < 1e-12]
    return {"N": depth["N"], "v_i": depth["v_i"], "h_max": depth.get("h_max"), "p": depth["p"],
            "failed": {k: d["failed"] for k, d in depth["studies"].items() if "failed" in d},
            "changed": [c for c in changes if c["changed"]], "claims": len(changes),
            "coincidence": coincidence, "hertz": hertz,
            "follows": _nearest_counts(asymptotic_rows(depth))}


def _nearest_counts(rows: list[dict]) -> dict:
    """How many (p, observable) points each law is nearest to (smallest |z|); a point counts
    for every law that coincides with the nearest one there (verification/decide/verdicts.py)."""
    from verification.decide.verdicts import nearest_laws

    out = dict.fromkeys(THEORIES, 0)
    for r in rows:
        for w in nearest_laws(r):
            out[SETS[w].field] += 1
    return out | {"points": len(rows)}


def write_tables(bundle, folder: pathlib.Path) -> list[str]:
    """data/depth_asymptotic.csv, data/depth_verdict_changes.csv, data/depth_validation.csv."""
    checks = F.write_csv(folder, "depth_validation",
                         ["p", "v_i", "N", "h_first", "h_last", "max_rel_diff_A_max",
                          "max_rel_diff_v_max", "dt0_A_max", "dt0_v_max", "mark_v_max_C",
                          "mark_v_max_w"],
                         [[r["p"], r["v_i"], r["N"], *r.get("h", ["", ""]), r.get("A_max", ""),
                           r.get("v_max", ""), r.get("A_max_dt0", ""), r.get("v_max_dt0", ""),
                           r.get("form", {}).get("v_max", {}).get("C", ""),
                           r.get("form", {}).get("v_max", {}).get("w", "")]
                          for r in validation_rows(bundle.depth)])
    asym = F.write_csv(folder, "depth_asymptotic",
                       ["p", "observable", "X_inf", "err", "method",
                        *(f"theory_{w}" for w in THEORIES), *(f"z_{w}" for w in THEORIES)],
                       [[r["p"], r["observable"], r["exponent"], r["err"], r["method"],
                         *r["theory"].values(), *r["z"].values()]
                        for r in asymptotic_rows(bundle.depth)])
    changes = F.write_csv(folder, "depth_verdict_changes",
                          ["claim", "verdict_at_paper_depth", "verdict_h_to_infinity",
                           "evidence"],
                          [[c["id"], c["at_depth"], c["asymptotic"], c["evidence"]]
                           for c in change_rows(bundle)])
    return [asym, changes, checks]
