"""The report's figures from a Bundle's data: vector PDF, PNG and the CSV behind each.

Fig. 1-3 reproduce the paper's figures (snapshots at p = 3/2, log-log leading peaks with
fits, exponents against p with theory curves); then the regime map, the continuum-limit
convergence and the Hankel accuracy map.  Nothing is computed here but the drawing.
"""

from __future__ import annotations

import csv
import hashlib
import inspect
import io
import json
import pathlib
import textwrap
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from store.atomic_file import copy_file, write_file, write_text  # noqa: E402
from theory.exponents import SETS  # noqa: E402
from theory.verdict import FIT_HEX  # noqa: E402

OBSERVABLES = ("A_max", "v_max", "T_max", "N_lead")
LABELS = {"A_max": "A_max (displacement)", "v_max": "v_max (grain velocity)",
          "T_max": "T_max (period)", "N_lead": "N (wavelength)"}  # plain text: no mathtext
VERDICT_COLORS = FIT_HEX
DPI = 150
STEMS = {"snapshots": "fig1_snapshots", "leading_peaks": "fig2_leading_peaks",
         "exponents_vs_p": "fig3_exponents", "regime_map": "regime_map",
         "spectrum_convergence": "spectrum_convergence", "hankel_accuracy": "hankel_accuracy",
         "running_exponents": "depth_running_exponents",  # report/depth.py
         "collapse": "depth_pulse_collapse"}  # report/pulse.py
plt.rcParams.update({"font.size": 9, "axes.titlesize": 9, "legend.fontsize": 7,
                     "figure.dpi": DPI,
                     "axes.formatter.use_mathtext": False, "savefig.bbox": None})


def _plain_log(ax, which: str = "xy", fmt: str = "g") -> None:
    """Log axes labelled 10, 100, 0.001 ... in plain text (mathtext costs seconds)."""
    plain = matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:{fmt}}")
    for name in which:
        axis = ax.xaxis if name == "x" else ax.yaxis
        axis.set_major_formatter(plain)
        axis.set_minor_formatter(matplotlib.ticker.NullFormatter())


@dataclass(frozen=True)
class Figure:
    """A written figure: its stem under figures/ (``.pdf``, ``.png``) and data/ (``.csv``)."""

    name: str
    pdf: str
    png: str
    csv: str


def _save(fig, folder: pathlib.Path, name: str) -> tuple[str, str]:
    (folder / "figures").mkdir(parents=True, exist_ok=True)
    if fig.get_layout_engine() is not None:  # lay out once, not once per format
        fig.draw_without_rendering()
        fig.set_layout_engine("none")
    out = []
    for ext in ("pdf", "png"):
        meta = {"CreationDate": None} if ext == "pdf" else None
        write_file(folder / "figures" / f"{name}.{ext}",
                   lambda tmp, ext=ext, meta=meta: fig.savefig(tmp, format=ext, metadata=meta))
        out.append(f"figures/{name}.{ext}")
    plt.close(fig)
    return out[0], out[1]


def write_csv(folder: pathlib.Path, name: str, header, rows) -> str:
    """data/<name>.csv, written atomically; returns its path relative to ``folder``."""
    (folder / "data").mkdir(parents=True, exist_ok=True)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    write_text(folder / "data" / f"{name}.csv", buf.getvalue())
    return f"data/{name}.csv"


def _finish(fig, folder, name, header, rows) -> Figure:
    pdf, png = _save(fig, folder, name)
    return Figure(name, pdf, png, write_csv(folder, name, header, rows))


# --- Fig. 1 and 2 ------------------------------------------------------------------------

def snapshots(data: dict, folder: pathlib.Path) -> Figure:
    """Fig. 1: (a) displacement and (b) grain velocity along the chain at a few times."""
    n = np.asarray(data["grain"])
    fig, axes = plt.subplots(2, 1, figsize=(6.2, 4.6), sharex=True, layout="constrained")
    for t, u, v in zip(data["snapshot_t"], data["snapshot_u"], data["snapshot_v"], strict=True):
        axes[0].plot(n, u, lw=0.8, label=f"{t:.0f}")
        axes[1].plot(n, v, lw=0.8)
    axes[0].set_ylabel("displacement")
    axes[1].set_ylabel("grain velocity")
    axes[1].set_xlabel("grain n (depth h, in grains)")
    axes[0].set_title(f"(a) p = {data['p']:g}, v_i = {data['v_i']:g}, N = {data['N']}")
    axes[1].set_title("(b)")
    axes[0].legend(loc="upper right", ncol=2, title="time t (program units)")
    header = ["grain"] + [f"{q}_t={t:.6g}" for q in ("u", "v") for t in data["snapshot_t"]]
    cols = [n] + list(data["snapshot_u"]) + list(data["snapshot_v"])
    return _finish(fig, folder, STEMS["snapshots"], header, zip(*cols, strict=True))


def leading_peaks(data: dict, fits: dict, paper: dict, folder: pathlib.Path) -> Figure:
    """Fig. 2: log-log leading peaks of displacement and velocity, with our fit lines."""
    fig, axes = plt.subplots(1, 2, figsize=(6.6, 2.9), layout="constrained")
    rows = []
    for ax, name in zip(axes, ("A_max", "v_max"), strict=True):
        h, y = np.asarray(data["peaks"][name]["h"]), np.asarray(data["peaks"][name]["value"])
        ax.loglog(h, y, "o", ms=3, mfc="none", label="simulation")
        fit = fits[name]["fit"]
        hf = np.geomspace(fit["h_min"], fit["h_max"], 20)
        ax.loglog(hf, fit["prefactor"] * hf ** fit["exponent"], "-", lw=1.2,
                  label=f"fit: slope {fit['exponent']:.4f}")
        if name in paper:
            mid = np.sqrt(fit["h_min"] * fit["h_max"])
            y0 = fit["prefactor"] * mid ** fit["exponent"]
            ax.loglog(hf, y0 * (hf / mid) ** paper[name], "--", lw=1,
                      label=f"paper's slope {paper[name]:g}")
        ax.set_xlabel("depth h (grain)")
        ax.yaxis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        _plain_log(ax)
        ax.set_title(LABELS[name])
        ax.legend(loc="upper right" if name == "A_max" else "lower left")
        rows += [[name, a, b, fit["prefactor"] * a ** fit["exponent"]
                  if fit["h_min"] <= a <= fit["h_max"] else ""] for a, b in zip(h, y, strict=True)]
    axes[0].set_ylabel("leading peak")
    return _finish(fig, folder, STEMS["leading_peaks"], ["observable", "h", "value", "fit"], rows)


# --- Fig. 3 and the regime map --------------------------------------------------------------

def _by_vi(sweep: list) -> dict:
    """The sweep by impulse, only impulses swept over p (the impulse scan's single-p
    points are the impulse-regime claim's, not Fig. 3's)."""
    out: dict = {}
    for r in sweep:
        out.setdefault(r["scene"]["v_i"], []).append(r)
    return {v: rs for v, rs in out.items() if len(rs) > 1}


def exponents_vs_p(sweep: list, theory: dict, paper_fits: dict, folder: pathlib.Path) -> Figure:
    """Fig. 3: fitted exponents against p, total error bars, theory curves (paper, lattice)."""
    fig, axes = plt.subplots(2, 2, figsize=(6.6, 5.4), sharex=True, layout="constrained")
    rows = []
    groups = _by_vi(sweep)
    for ax, name in zip(axes.flat, OBSERVABLES, strict=True):
        cp = theory["curve_p"]
        ax.plot(cp, theory["curves"][name]["paper"], "k-", lw=1, label="paper's formula",
                zorder=2)
        # dashed and coloured on top: visible where it coincides with the paper's formula
        ax.plot(cp, theory["curves"][name]["lattice-dispersion"], color="#d62728",
                ls=(0, (2, 2)), lw=1.6, label="lattice dispersion", zorder=3)
        for k, (v_i, results) in enumerate(sorted(groups.items())):
            ps = [r["scene"]["p"] for r in results]
            o = [r["observables"][name] for r in results]
            y = [_num(x["exponent"]) for x in o]
            err = [np.hypot(_num(x["stat_err"]), _num(x["sys_err"])) for x in o]
            ax.errorbar(np.asarray(ps) + 0.02 * (k - 0.5), y, yerr=err, fmt="os"[k % 2], ms=3,
                        capsize=1.5, lw=0.8, label=f"simulation, v_i = {v_i:g}")
            rows += [[p, v_i, name, x["exponent"], x["stat_err"], x["sys_err"], x.get("theory"),
                      x.get("theory_lattice_dispersion"), x.get("z"), x.get("verdict")]
                     for p, x in zip(ps, o, strict=True)]
        if name in paper_fits:
            f = paper_fits[name]
            ax.errorbar([f["p"]], [f["paper_value"]], yerr=[f["paper_err"]], fmt="*", ms=8,
                        color="#9467bd", label="paper's fit (p = 3/2)")
        ax.set_title(LABELS[name])
    for ax in axes[:, 0]:
        ax.set_ylabel("exponent")
    for ax in axes[1]:
        ax.set_xlabel("contact exponent p")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=3)
    header = ["p", "v_i", "observable", "exponent", "stat_err", "sys_err", "theory_paper",
              "theory_lattice_dispersion", "z", "verdict"]
    return _finish(fig, folder, STEMS["exponents_vs_p"], header, rows)


def _num(x) -> float:
    return float("nan") if x is None else float(x)


REGIME_ROWS = (("paper", SETS["paper"].suffix, "^", 0.18),
               ("lattice dispersion", SETS["lattice-dispersion"].suffix, "v", -0.18))
# theory, z suffix, marker, row offset


def regime_map(sweep: list, folder: pathlib.Path) -> Figure:
    """Where each law holds: the fit verdict of each measured exponent against the paper's
    formula (upper marker) and the lattice-dispersion exponent (lower) per (p, v_i)."""
    fig, axes = plt.subplots(2, 2, figsize=(6.6, 4.4), sharex=True, sharey=True,
                             layout="constrained")
    swept = [r for rs in _by_vi(sweep).values() for r in rs]
    vis = sorted({r["scene"]["v_i"] for r in swept})
    rows = []
    for ax, name in zip(axes.flat, OBSERVABLES, strict=True):
        ps = [r["scene"]["p"] for r in swept]
        ys = [vis.index(r["scene"]["v_i"]) for r in swept]
        for _, suffix, marker, dy in REGIME_ROWS:
            verdicts = [r["observables"][name].get(f"verdict{suffix}") for r in swept]
            ax.scatter(ps, [y + dy for y in ys], marker=marker, s=30,
                       c=[VERDICT_COLORS.get(v, "#000000") for v in verdicts])
        rows += [[r["scene"]["p"], r["scene"]["v_i"], name, o.get("z"), o.get("verdict"),
                  o.get("z_lattice_dispersion"), o.get("verdict_lattice_dispersion")]
                 for r in swept for o in (r["observables"][name],)]
        ax.set_yticks(range(len(vis)), [f"{v:g}" for v in vis])
        ax.set_ylim(-0.7, len(vis) - 0.3)
        ax.set_title(LABELS[name])
    for ax in axes[:, 0]:
        ax.set_ylabel("impulse v_i (program units)")
    for ax in axes[1]:
        ax.set_xlabel("contact exponent p")
    handles = [plt.Line2D([], [], marker="s", ls="", color=c, label=k)
               for k, c in VERDICT_COLORS.items()]
    handles += [plt.Line2D([], [], marker=m, ls="", color="k", label=f"vs {t}")
                for t, _, m, _ in REGIME_ROWS]
    fig.legend(handles=handles, loc="outside upper center", ncol=3)
    header = ["p", "v_i", "observable", "z_paper", "verdict_paper", "z_lattice_dispersion",
              "verdict_lattice_dispersion"]
    return _finish(fig, folder, STEMS["regime_map"], header, rows)


# --- numerics -------------------------------------------------------------------------------

def spectrum_convergence(spectrum: dict, folder: pathlib.Path) -> Figure:
    """Continuum limit [HJK eq. 5] against the chain [HJK eq. 3]: lowest mode's error vs N."""
    fig, axes = plt.subplots(1, 2, figsize=(6.6, 2.8), sharex=True, layout="constrained")
    rows = []
    for entry in spectrum.values():
        for ax, q in zip(axes, ("omega", "shape"), strict=True):
            errs = entry[q]["errors"]
            ax.loglog(entry["ladder"], errs, "o-", ms=3, lw=0.8,
                      label=f"p = {entry['p']:g}: order {entry[q]['order']:.2f}")
            rows += [[entry["p"], q, n, e] for n, e in zip(entry["ladder"], errs, strict=True)]
    axes[0].set_title("lowest frequency: relative error")
    axes[1].set_title("lowest mode shape: max error")
    for ax in axes:
        ax.set_xlabel("chain length N")
        ax.legend(loc="best")
        _plain_log(ax, "x")
        _plain_log(ax, "y", ".0e")
    header = ["p", "quantity", "N", "error"]
    return _finish(fig, folder, STEMS["spectrum_convergence"], header, rows)


def hankel_accuracy(hankel: dict, folder: pathlib.Path) -> Figure:
    """Certified correct digits of each H^(1)_nu evaluator over (p, log10 x)."""
    names = list(hankel["digits"])
    cols = 4
    rows_n = -(-len(names) // cols)
    fig, axes = plt.subplots(rows_n, cols, figsize=(6.8, 2.3 * rows_n + 0.6), squeeze=False,
                             sharex=True, sharey=True, layout="constrained")
    lx = np.log10(hankel["x"])
    ps = hankel["p"]
    vmax = max(max(hankel["nominal"].values()), 16)
    rows = []
    image = None
    for ax, name in zip(axes.flat, names, strict=False):
        d = np.asarray(hankel["digits"][name], dtype=float)
        image = ax.imshow(d, aspect="auto", origin="lower", cmap="viridis", vmin=0, vmax=vmax)
        ticks = [j for j, v in enumerate(lx) if abs(v - round(v)) < 1e-9 and round(v) % 5 == 0]
        ax.set_xticks(ticks, [f"{lx[j]:.0f}" for j in ticks])
        ax.set_title(textwrap.fill(name, 22), fontsize=6.5)
        ax.set_yticks(range(len(ps)), [f"{p:.10g}" for p in ps], fontsize=6)
        ax.tick_params(axis="x", labelsize=6)
        rows += [[name, p, nu, x, int(v)] for p, nu, r in zip(ps, hankel["nu"], d, strict=True)
                 for x, v in zip(hankel["x"], r, strict=True)]
    for ax in axes.flat[len(names):]:
        ax.axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("log10 x", fontsize=7)
    for ax in axes[:, 0]:
        ax.set_ylabel("p", fontsize=7)
    if image is not None:
        fig.colorbar(image, ax=axes, shrink=0.8, label="certified correct digits")
    header = ["evaluator", "p", "nu", "x", "digits"]
    return _finish(fig, folder, STEMS["hankel_accuracy"], header, rows)


# --- reuse of drawn figures ------------------------------------------------------------------

def _key(name: str, args, fn=None) -> str:
    """The figure's data and the code that draws it (this module and ``fn``'s)."""
    source = pathlib.Path(__file__).read_bytes()
    if fn is not None:
        source += pathlib.Path(inspect.getfile(fn)).read_bytes()
    payload = json.dumps([name, args, matplotlib.__version__], sort_keys=True, default=str)
    return hashlib.sha256(source + payload.encode()).hexdigest()[:24]


def draw(name: str, fn, args: tuple, folder: pathlib.Path,
         cache: pathlib.Path | None = None) -> Figure:
    """``fn(*args, folder)``, or its PDF, PNG and CSV copied from ``cache`` when the same
    data were drawn by the same code before (drawing costs seconds, copying nothing)."""
    if cache is None:
        return fn(*args, folder)
    key = _key(name, args, fn)
    stored = {ext: cache / f"{name}-{key}.{ext}" for ext in ("pdf", "png", "csv")}
    fig = Figure(name, f"figures/{name}.pdf", f"figures/{name}.png", f"data/{name}.csv")
    if all(p.exists() for p in stored.values()):
        for ext, src in stored.items():
            copy_file(src, folder / getattr(fig, ext))
        return fig
    fig = fn(*args, folder)
    if fig.name != name:
        raise ValueError(f"{fn.__name__} wrote {fig.name}, expected {name}")
    cache.mkdir(parents=True, exist_ok=True)
    for ext, dst in stored.items():
        copy_file(folder / getattr(fig, ext), dst)
    return fig


def draw_many(name: str, fn, args: tuple, folder: pathlib.Path,
              cache: pathlib.Path | None = None) -> list[str]:
    """Like ``draw`` for a function that writes several files and returns their paths
    (relative to ``folder``); the set is kept in ``cache`` under one key."""
    if cache is None:
        return fn(*args, folder)
    store = cache / f"{name}-{_key(name, args)}"
    manifest = store / "files.json"
    if manifest.exists():
        files = json.loads(manifest.read_text())
        if all((store / f).exists() for f in files):
            for f in files:
                copy_file(store / f, folder / f)
            return files
    files = fn(*args, folder)
    for f in files:
        copy_file(folder / f, store / f)
    write_text(manifest, json.dumps(files))
    return files
