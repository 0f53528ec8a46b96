"""The leading pulse in closed form in the report (issue 20): the collapse figure of the deep
pulse shapes onto the closed form, the table of C_A, C_v and the shape ratio against the deep
propagator, and the Derivation's steps.

Arrangement only: every number comes from ``Bundle.pulse`` (verification/collect/pulse_data.py).
"""

from __future__ import annotations

import pathlib

import numpy as np

from report import figures as F


def collapse(pulse: dict, folder: pathlib.Path) -> F.Figure:
    """One row per p, u and v side by side: the deep pulse at each depth scaled by the closed
    form's width and heights, against the Airy variable, over the closed form itself."""
    plt = F.plt
    panels = pulse["collapse"]
    fig, axes = plt.subplots(len(panels), 2, figsize=(6.6, 2.1 * len(panels) + 0.5),
                             squeeze=False, layout="constrained")
    rows = []
    for i, panel in enumerate(panels):
        x = np.asarray(panel["x"])
        for j, (key, label) in enumerate((("u", "u / U_h"), ("v", "v / V_h"))):
            ax = axes[i, j]
            shades = max(len(panel["depths"]), 2)
            for k, cur in enumerate(panel["depths"]):
                ax.plot(-x, cur[key], lw=0.9, color=plt.cm.viridis(k / shades),
                        label=f"h = {cur['h']:.0e} (eps {cur['epsilon']:.1g})")
                rows += [[panel["p"], cur["h"], key, xi, yi] for xi, yi in zip(x, cur[key],
                                                                             strict=True)]
            closed = panel[f"closed_{key}"]
            ax.plot(-x, closed, "k--", lw=1.1, label="closed form")
            rows += [[panel["p"], "closed", key, xi, yi] for xi, yi in zip(x, closed, strict=True)]
            ax.set_title(f"p = {panel['p']:g}: {label}", fontsize=8)
            ax.tick_params(labelsize=7)
            if i == len(panels) - 1:
                ax.set_xlabel("(s - offset) / (3 D_h)^(1/3)", fontsize=7)
        axes[i, 0].legend(fontsize=6, loc="lower right")
    return F._finish(fig, folder, F.STEMS["collapse"], ["p", "h", "signal", "x", "scaled"], rows)


def table_rows(pulse: dict) -> list[dict]:
    """One row per p: C_A, C_v, the shape ratio, and the relative differences to the deep
    propagator at each depth, kappa at the deepest and the depth where kappa eps_h = 1e-3."""
    out = []
    for r in pulse["rows"]:
        tr = r["trend"]
        out.append({"p": r["p"], "C_A": r["C_A"], "C_v": r["C_v"], "X_A": r["X_A"],
                    "X_v": r["X_v"], "shape_ratio": r["shape_ratio"],
                    "rel": [{"h": row["h"], "epsilon": row["epsilon"], **row["rel_diff"],
                             "corrected": row.get("rel_diff_corrected")}
                            for row in tr["rows"]],
                    "kappa": tr["kappa"], "q": tr["q"], "h_target": tr["h_target"]})
    return out


def write_tables(bundle, folder: pathlib.Path) -> list[str]:
    """data/pulse_prefactors.csv: p, the closed form's numbers, and per depth its differences."""
    pulse = getattr(bundle, "pulse", None)
    if not pulse:
        return []
    keys = ("A_max", "v_max", "shape_ratio")
    rows = [[r["p"], r["C_A"], r["C_v"], r["X_A"], r["X_v"], r["shape_ratio"], d["h"],
             d["epsilon"], *(d[k] for k in keys),
             *((d["corrected"] or {}).get(k) for k in keys)]
            for r in table_rows(pulse) for d in r["rel"]]
    return [F.write_csv(folder, "pulse_prefactors",
                        ["p", "C_A", "C_v", "X_A", "X_v", "shape_ratio", "h", "eps_h",
                         "rel_A_max", "rel_v_max", "rel_shape_ratio", "rel_corrected_A_max",
                         "rel_corrected_v_max", "rel_corrected_shape_ratio"], rows)]
