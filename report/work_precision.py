"""Work-precision diagrams (DiffEqDevTools style): error on x, wall time on y, log-log,
one line per method, from the ``granaudit precision`` document.  PNG and PDF."""

from __future__ import annotations

import math
import pathlib

from store.atomic_file import write_file

ERRORS = (("err_traj", "trajectory error"), ("err_obs", "leading-peak error"),
          ("err_exp", "exponent error"))


def _finite(x) -> bool:
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x) and x > 0


def _save(fig, folder: pathlib.Path, stem: str) -> list[pathlib.Path]:
    """Each format written atomically (store/atomic_file.py): never half a file."""
    return [write_file(folder / f"{stem}.{ext}",
                       lambda tmp, ext=ext: fig.savefig(tmp, format=ext, dpi=150,
                                                        bbox_inches="tight"))
            for ext in ("png", "pdf")]


def scene_words() -> dict[str, str]:
    """The study scenes of verification/precision/integrator_study.py in its own words (for
    the titles)."""
    from verification.precision.integrator_study import SCENES

    return {s.name: s.why for s in SCENES}


def _integrator_figure(plt, rows: list[dict], scene: str):
    fig, axes = plt.subplots(1, len(ERRORS), figsize=(4.2 * len(ERRORS), 3.8), sharey=True)
    for ax, (key, label) in zip(axes, ERRORS, strict=True):
        for row in rows:
            pts = sorted((pt[key], pt["wall_s"]) for pt in row["points"]
                         if "failed" not in pt and _finite(pt.get(key)))
            if pts:
                ax.loglog(*zip(*pts, strict=True), "o-", label=row["method"], ms=4)
        ax.set_xlabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("wall time [s]")
    axes[0].legend(fontsize=8)
    words = scene_words().get(scene, scene)
    fig.suptitle(f"work-precision: {words} (reference: pefrl, fine step)")
    return fig


def _evaluator_figure(plt, rows: list[dict]):
    xs = sorted({r["x"] for r in rows})
    fig, axes = plt.subplots(1, len(xs), figsize=(4.2 * len(xs), 3.8), sharey=True, squeeze=False)
    for ax, x in zip(axes[0], xs, strict=True):
        for family in dict.fromkeys(r["family"] for r in rows):
            pts = sorted((10.0 ** -r["correct_digits"], r["us_per_call"]) for r in rows
                         if r["x"] == x and r["family"] == family and _finite(r["us_per_call"]))
            if pts:
                ax.loglog(*zip(*pts, strict=True), "o-", label=family, ms=4)
        ax.set_xlabel(f"error $10^{{-d}}$, d certified digits, at x = {x:g}")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("time per call [us]")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(r"exact-solution evaluators of $H^{(1)}_\nu(x)$, $\nu = 1/(1+p)$, $p = 3/2$")
    return fig


def _linear_figure(plt, rows: list[dict]):
    fig, ax = plt.subplots(figsize=(5, 3.8))
    for key, label in (("linear", "linear modal [HJK eq. 3]"),
                       ("nonlinear", "pefrl stepping [HJK eq. 1]")):
        pts = [(r[key]["err_traj"], r[key]["wall_s"], r["v_i"]) for r in rows
               if _finite(r[key]["err_traj"])]
        if pts:
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=label, ms=4)
            for e, w, v in pts:  # inside the axes: offset towards the centre, never clipped
                ax.annotate(f"$v_i$ = {v:g}", (e, w), fontsize=7, xytext=(-4, 4),
                            textcoords="offset points", ha="right", annotation_clip=False)
    ax.margins(x=0.25, y=0.15)  # room for the impulse labels
    ax.set_xlabel("trajectory error against fine stepping")
    ax.set_ylabel("wall time [s]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle("weak impulses: linear modes against nonlinear stepping")
    return fig


def write_work_precision_diagrams(doc: dict, folder) -> list[pathlib.Path]:
    """All diagrams of the precision document into ``folder``; returns the paths written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for scene in dict.fromkeys(r["scene"] for r in doc["studies"]):
        fig = _integrator_figure(plt, [r for r in doc["studies"] if r["scene"] == scene], scene)
        paths += _save(fig, folder, f"work_precision_{scene}")
        plt.close(fig)
    if doc.get("evaluators"):
        fig = _evaluator_figure(plt, doc["evaluators"])
        paths += _save(fig, folder, "work_precision_evaluators")
        plt.close(fig)
    if doc.get("linear_vs_nonlinear"):
        fig = _linear_figure(plt, doc["linear_vs_nonlinear"])
        paths += _save(fig, folder, "work_precision_linear")
        plt.close(fig)
    return paths
