"""The audit report: a Bundle (verification/collect/bundle.py) -> DIR/audit.tex, figures, data, PDF.

``write_report(bundle, out, title)`` draws the figures, writes the CSV behind every figure
and table, renders templates/audit.tex.j2 and, where TeX exists, builds audit.pdf
(report/build.py).  Every number comes from the bundle; this module only arranges them.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import pathlib
import re
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field

from report import depth as D
from report import figures as F
from report import pulse as P
from report import synthesis as S
from report.build import BuildResult, build_pdf, how_to_build, tex_available
from report.claims import QUIET, VERDICT_COLORS, claim_rows, finding_groups, holding_derivations
from report.claims import verdict_table as _verdict_table
from report.latex import Tex, escape, parts_tex, prose, render
from store.atomic_file import write_text
from theory.verdict import LATEX_COLOURS, Z_AGREE, Z_BUDGET, Z_TENSION

TEMPLATE = "audit.tex.j2"
DEFAULT_TITLE = "An audit of Hong, Ji and Kim, Phys. Rev. Lett. 82, 3058 (1999)"
FIT_CLAIMS = ("text:fit-displacement", "text:fit-grain-velocity", "text:fit-period",
              "text:fit-wavelength")


@dataclass
class Report:
    """What was written: paths relative to ``folder``, the build and the wall times."""

    folder: pathlib.Path
    tex: str
    figures: list
    tables: list
    build: BuildResult | None
    timings: dict = field(default_factory=dict)
    work_precision: list = field(default_factory=list)  # its diagrams, PDF and PNG

    def to_dict(self) -> dict:
        """What ``granaudit report --json`` prints of the written report: absolute paths,
        the build's outcome (or how to build it by hand) and the wall times of writing."""
        b = self.build
        note = (b.error if b and b.error else "" if b else
                "not built: no TeX found; build it with: " + how_to_build(self.folder))
        return {"out": str(self.folder), "tex": str(self.folder / self.tex),
                "pdf": str(b.pdf) if b and b.pdf else None, "pdf_note": note,
                "pages": b.pages if b else 0, "undefined_references": b.undefined if b else [],
                "tex_inputs": b.inputs if b else [],
                "figures": ([f.pdf for f in self.figures] + [f.png for f in self.figures]
                            + self.work_precision),
                "data": [f.csv for f in self.figures] + self.tables,
                "timings": dict(self.timings)}


def _sweep_doc(bundle, p: float, v_i: float) -> dict | None:
    for r in bundle.sweep:
        if abs(r["scene"]["p"] - p) < 1e-12 and abs(r["scene"]["v_i"] - v_i) < 1e-15:
            return r
    return None


def paper_fits(bundle) -> dict:
    """Observable -> the paper's fitted exponent (the fit claims' requests)."""
    out = {}
    for c in bundle.audit["claims"]:
        req = c.get("request") or {}
        fit = req.get("paper_fit")
        if c["id"] in FIT_CLAIMS and req.get("kind") == "fit" and fit:
            out[req["observables"][0]] = {
                "observable": req["observables"][0], "p": req["scenes"]["p_values"][0],
                "v_i": req["scenes"]["v_i"], "N": req["scenes"]["N"],
                "paper_value": fit["value"], "paper_err": fit["err"], "theory": fit["theory"],
                "exponent": fit["exponent"], "claim": c["id"], "verdict": c["verdict"]}
    return out


def exponent_rows(bundle) -> list[dict]:
    """The exponent table: paper's formula and fit, ours with both errors, z."""
    fits = paper_fits(bundle)
    doc = _sweep_doc(bundle, bundle.settings["figure_p"], bundle.settings["figure_v_i"])
    latex = bundle.exponents["latex"]
    rows = []
    for obs, f in fits.items():
        ours = (doc or {}).get("observables", {}).get(obs, {})
        name = bundle.exponents["observable_exponents"][obs]
        rows.append({"observable": obs, "name": name.replace("_", " "),
                     "formula": Tex(latex["paper"][name]),
                     "lattice": Tex(latex["lattice-dispersion"][name]),
                     "theory": f["theory"], "paper_value": f["paper_value"],
                     "paper_err": f["paper_err"], "ours": ours.get("exponent"),
                     "stat": ours.get("stat_err"), "sys": ours.get("sys_err"),
                     "total": (math.hypot(ours["stat_err"], ours["sys_err"])
                               if ours.get("stat_err") is not None
                               and ours.get("sys_err") is not None else None),
                     "z": ours.get("z"), "verdict": ours.get("verdict", "n/a"),
                     "claim_verdict": f["verdict"],
                     "numeric": bundle.numeric_results.get(f["claim"]),
                     "paper_style": ours.get("paper_style_err"),
                     "breakdown": ours.get("sys_breakdown") or {}})
    return rows


def _csv_tables(bundle, folder: pathlib.Path, exps) -> list[str]:
    """The CSV behind every table of the report, under data/."""
    verdicts = F.write_csv(folder, "verdicts", *_verdict_table(bundle.audit["claims"]))
    exponents = F.write_csv(folder, "exponent_table",
                            ["observable", "exponent", "theory_p1.5", "paper_value", "paper_err",
                             "ours", "stat_err", "sys_err", "z", "verdict"],
                            [[r["observable"], r["name"], r["theory"], r["paper_value"],
                              r["paper_err"], r["ours"], r["stat"], r["sys"], r["z"],
                              r["verdict"]] for r in exps])
    parts = ("fit_range", "reading", "dt", "N", "resolution")
    systematic = F.write_csv(folder, "systematic_errors",
                             ["observable", "regression_err", "stat_err", *parts, "sys_err"],
                             [[r["observable"], r["paper_style"], r["stat"],
                               *(r["breakdown"].get(k) for k in parts), r["sys"]]
                              for r in exps])
    counts = F.write_csv(folder, "verdict_counts", ["verdict", "claims", "derivation_invalid"],
                         [[r["verdict"], r["final"], r["derivation_invalid"]]
                          for r in S.counts(bundle)])
    front = F.write_csv(folder, "front_speed", ["p", *FRONT_FIELDS],
                        [[r["p"], *(r.get(k) for k in FRONT_FIELDS)]
                         for r in (getattr(bundle, "front", None) or {}).get("rows", [])])
    window = F.write_csv(folder, "window_check", ["observable_reading", "largest_rel_diff"],
                         list(((getattr(bundle, "window", None) or {}).get("rel") or {}).items()))
    orders = F.write_csv(folder, "spectrum_orders",
                         ["p", "order_omega", "max_err_omega", "order_shape", "max_err_shape"],
                         [[s["p"], s["omega"]["order"], max(s["omega"]["errors"]),
                           s["shape"]["order"], max(s["shape"]["errors"])]
                          for s in bundle.spectrum.values()])
    digits = F.write_csv(folder, "hankel_min_digits", ["evaluator", "min_digits", "nominal"],
                         _min_digits(bundle.hankel))
    times = F.write_csv(folder, "stage_times", ["stage", "seconds", "cached"],
                        [[k, v[0], v[1]] for k, v in bundle.timings.items()])
    depth = D.write_tables(bundle, folder) if getattr(bundle, "depth", None) else []
    return [verdicts, exponents, systematic, counts, front, window, orders, digits, times,
            *depth, *P.write_tables(bundle, folder)]


def _work_precision_parts(doc: dict) -> list[dict]:
    """The precision document cut into one document per diagram (drawn in parallel)."""
    scenes = dict.fromkeys(r["scene"] for r in doc.get("studies", []))
    parts = [{"studies": [r for r in doc["studies"] if r["scene"] == s]} for s in scenes]
    parts += [{"studies": [], key: doc[key]} for key in ("evaluators", "linear_vs_nonlinear")
              if doc.get(key)]
    return parts


def _work_precision_diagrams(doc: dict, folder: pathlib.Path) -> list[str]:
    """report/work_precision.py's diagrams (PDF and PNG) under figures/."""
    from report.work_precision import write_work_precision_diagrams

    written = write_work_precision_diagrams(doc, folder / "figures")
    return [pathlib.Path(p).resolve().relative_to(folder.resolve()).as_posix() for p in written]


def _work_precision(bundle, folder: pathlib.Path, written: list | None) -> tuple[list, str]:
    """(figures, note): the work-precision diagrams where both pieces exist."""
    if bundle.precision is None:
        return [], "This bundle holds no work-precision study."
    if "skipped" in bundle.precision:
        return [], bundle.precision["skipped"] + "."
    data = _work_precision_csv(bundle.precision, folder)
    figs = [{"pdf": f"figures/{p.name}", "name": p.stem.removeprefix("work_precision_"),
             "title": _study_title(p.stem.removeprefix("work_precision_")),
             "csv": data.get(p.stem, ""),
             "best": _best_per_method(bundle.precision, p.stem.removeprefix("work_precision_"))}
            for p in map(pathlib.Path, written) if p.suffix == ".pdf"]
    note = ("" if not bundle.precision.get("quick") else
            "the quick study (granaudit precision --quick); after granaudit precision the "
            "report shows the full study")
    return figs, note


def _study_title(name: str) -> str:
    """A study scene's name in words (verification/precision/integrator_study.py SCENES)."""
    from verification.precision.integrator_study import SCENES

    words = {s.name: s.why for s in SCENES} | {
        "evaluators": "the Hankel evaluators", "linear": "linear against nonlinear model"}
    return words.get(name, name.replace("_", " "))


def _best_per_method(doc: dict, scene: str) -> list[tuple[str, float, float]]:
    """(method, smallest exponent error, its wall time) per method of one study scene."""
    out = []
    for r in doc.get("studies", []):
        pts = [pt for pt in r["points"] if r["scene"] == scene and not pt.get("failed")
               and pt.get("err_exp") is not None]
        if pts:
            best = min(pts, key=lambda pt: pt["err_exp"])
            out.append((r["method"], best["err_exp"], best["wall_s"]))
    return out


FRONT_FIELDS = ("exponent", "stat_err", "sys_err", "err", "theory", "z", "points", "h_min")
POINT_FIELDS = ("knob", "dt", "dt_omega", "rtol", "wall_s", "force_evals", "err_traj",
                "err_obs", "err_exp", "err_exp_n_lead", "failed")


def _work_precision_csv(doc: dict, folder: pathlib.Path) -> dict[str, str]:
    """data/work_precision_<scene>.csv (one row per run), ..._evaluators, ..._linear."""
    out = {}
    for scene in dict.fromkeys(r["scene"] for r in doc.get("studies", [])):
        rows = [[r["method"], *(pt.get(k, "") for k in POINT_FIELDS)]
                for r in doc["studies"] if r["scene"] == scene for pt in r["points"]]
        name = f"work_precision_{scene}"
        out[name] = F.write_csv(folder, name, ["method", *POINT_FIELDS], rows)
    if doc.get("evaluators"):
        keys = list(doc["evaluators"][0])
        out["work_precision_evaluators"] = F.write_csv(
            folder, "work_precision_evaluators", keys,
            [[e.get(k, "") for k in keys] for e in doc["evaluators"]])
    if doc.get("linear_vs_nonlinear"):
        rows = [[r["v_i"], r["N"], which, r[which].get("wall_s"), r[which].get("err_traj")]
                for r in doc["linear_vs_nonlinear"] for which in ("linear", "nonlinear")]
        out["work_precision_linear"] = F.write_csv(
            folder, "work_precision_linear", ["v_i", "N", "model", "wall_s", "err_traj"], rows)
    return out


def limitations(bundle, wp_note: str, tex: bool) -> list[str]:
    """What this report cannot show, from what is missing in the bundle."""
    out = []
    if bundle.settings["quick"]:
        out.append(f"Quick mode: the sweep covers only p = "
                   f"{', '.join(f'{p:g}' for p in bundle.settings['p'])} at N = "
                   f"{bundle.settings['N']}; the needs-numerics claims stay undecided.")
    undecided = [c["id"] for c in bundle.audit["claims"] if c["verdict"] == "needs-numerics"]
    if undecided and not bundle.settings["quick"]:
        out.append(f"Claims left undecided: {', '.join(undecided)}.")
    if wp_note:
        out.append("The work-precision diagrams come from a quick study (Appendix B).")
    out.append(_impulse_range(bundle))
    out.append("The paper's own data are not available: its figures are compared through the "
               "numbers quoted in its text, not point by point.")
    return out


def _impulse_range(bundle) -> str:
    """Which impulses the regime map shows (those swept over p) and which only the scan at
    one p reaches."""
    ps: dict[float, set] = {}
    for r in bundle.sweep:
        ps.setdefault(r["scene"]["v_i"], set()).add(r["scene"]["p"])
    mapped = sorted(v for v, p in ps.items() if len(p) > 1)
    scan = sorted(v for v, p in ps.items() if len(p) == 1)
    text = (f"The regime map covers v_i = {', '.join(f'{v:g}' for v in mapped)}, the impulses "
            "swept over p")
    if scan:
        text += (f"; v_i = {', '.join(f'{v:g}' for v in scan)} enter only the impulse scan at "
                 f"p = {', '.join(f'{p:g}' for p in sorted(set().union(*(ps[v] for v in scan))))}")
    return text + "."


def _verdict_counts(bundle) -> list[tuple[str, int, str]]:
    return [(k, n, VERDICT_COLORS[k]) for k, n in bundle.audit["summary"].items()]


def _timing_rows(bundle, extra: dict) -> list[tuple[str, str, str]]:
    rows = [(k, f"{v[0]:.1f}", "cached" if v[1] else "computed")
            for k, v in bundle.timings.items()]
    return rows + [(k, f"{v:.1f}", "this run") for k, v in extra.items()]


def _figures(bundle, folder: pathlib.Path, cache: pathlib.Path | None, tick) -> dict:
    doc = _sweep_doc(bundle, bundle.settings["figure_p"], bundle.settings["figure_v_i"])
    slopes = {o: f["paper_value"] for o, f in paper_fits(bundle).items()}
    jobs = {
        "fig1": (F.snapshots, (bundle.figure12,)),
        "fig2": (F.leading_peaks, (bundle.figure12, doc["observables"], slopes)),
        "fig3": (F.exponents_vs_p, (bundle.sweep, bundle.exponents, paper_fits(bundle))),
        "regime": (F.regime_map, (bundle.sweep,)),
        "spectrum": (F.spectrum_convergence, (bundle.spectrum,)),
        "hankel": (F.hankel_accuracy, (bundle.hankel,)),
    }  # each function writes figures/<F.STEMS[fn]>.pdf
    if getattr(bundle, "depth", None):
        jobs["depth"] = (D.running_exponents, (bundle.depth,))
    if getattr(bundle, "pulse", None):
        jobs["pulse"] = (P.collapse, (bundle.pulse,))
    out, parts = {}, []
    # drawing costs seconds per figure: one process per core, the work-precision diagrams
    # (several seconds each) first and one per job
    context = multiprocessing.get_context("forkserver")  # no fork beside live threads
    with ProcessPoolExecutor(max_workers=min(len(jobs), os.cpu_count() or 1),
                             mp_context=context) as pool:
        if bundle.precision is not None and "skipped" not in bundle.precision:
            parts = [pool.submit(F.draw_many, f"work_precision_{i}", _work_precision_diagrams,
                                 (part,), folder, cache)
                     for i, part in enumerate(_work_precision_parts(bundle.precision))]
        futures = {pool.submit(F.draw, F.STEMS[fn.__name__], fn, args, folder, cache): name
                   for name, (fn, args) in jobs.items()}
        for i, future in enumerate(as_completed(futures)):
            out[futures[future]] = future.result()
            tick("figures", i + 1, len(jobs))
        written = [f for part in parts for f in part.result()] if parts else None
    return out, written


def _min_digits(hankel: dict) -> list[tuple[str, int, int]]:
    return [(name, min(min(r) for r in d), hankel["nominal"][name])
            for name, d in hankel["digits"].items()]


def _steps(derivation: dict | None) -> list[dict]:
    """A Derivation's JSON steps with their LaTeX marked as such."""
    return [dict(s, latex=Tex(s["latex"]), inputs=", ".join(s["inputs"]),
                 note=parts_tex(s["note_parts"]) if s.get("note_parts")
                 else prose(s.get("note") or ""))
            for s in (derivation or {}).get("steps", [])]


def context(bundle, title: str, figs: dict, wp: list, wp_note: str, extra_times: dict) -> dict:
    claims = claim_rows(bundle)
    depth_rows = D.asymptotic_rows(bundle.depth) if getattr(bundle, "depth", None) else []
    return {
        "headline": S.headline(bundle), "worth": S.worth(depth_rows),
        "combined": S.combined_test(depth_rows) if depth_rows else None,
        "final_counts": S.counts(bundle), "final_rule": bundle.audit.get("final_rule"),
        "lp_steps": _steps(bundle.exponents.get("leading_pulse_derivation")),
        "z_budget": Z_BUDGET, "z_agree": Z_AGREE, "z_tension": Z_TENSION,
        "obs_tex": {"A_max": Tex("$A_{max}$"), "v_max": Tex("$v_{max}$"),
                    "T_max": Tex("$T_{max}$"), "N_lead": Tex("$N$")},
        "title": title, "subtitle": "" if title == DEFAULT_TITLE else DEFAULT_TITLE,
        "bundle": bundle, "claims": claims,
        "findings": [c for c in claims if c["verdict"] not in QUIET and not c["finding"]],
        "open": [c for c in claims if c["verdict"] in QUIET[1:]],
        "groups": finding_groups(bundle, claims),
        "v": {c["id"]: c for c in claims}, "defs": bundle.definitions,
        "fits_hold": all(c["verdict"] == "holds" for c in claims if c["id"] in FIT_CLAIMS),
        "regime_claims": bundle.regime_claims, "beyond": bundle.regime_beyond,
        "colour_of": VERDICT_COLORS,
        "derivations": holding_derivations(claims),
        "holding": [c for c in claims if not c["detailed"]],
        "depth": getattr(bundle, "depth", None),
        "pulse": getattr(bundle, "pulse", None),
        "pulse_rows": P.table_rows(bundle.pulse) if getattr(bundle, "pulse", None) else [],
        "pulse_steps": _steps((getattr(bundle, "pulse", None) or {}).get("derivation")),
        "depth_rows": depth_rows,
        "depth_changes": D.change_rows(bundle) if getattr(bundle, "depth", None) else [],
        "depth_checks": D.validation_rows(bundle.depth) if getattr(bundle, "depth", None) else [],
        "depth_found": D.synthesis(bundle) if getattr(bundle, "depth", None) else None,
        "counts": _verdict_counts(bundle), "total": len(claims),
        "figs": figs, "exponent_rows": exponent_rows(bundle), "wp": wp, "wp_note": wp_note,
        "prov": bundle.provenance, "timings": _timing_rows(bundle, extra_times),
        "regimes": bundle.regimes, "spectrum": list(bundle.spectrum.values()),
        "hankel_rows": _min_digits(bundle.hankel),
        "fig_doc": _sweep_doc(bundle, bundle.settings["figure_p"],
                              bundle.settings["figure_v_i"]),
        "limits": limitations(bundle, wp_note, tex_available()),
        "colours": list(LATEX_COLOURS.values()), "Tex": Tex, "escape": escape,
    }


def write_report(bundle, out: pathlib.Path, title: str | None = None, build: bool = True,
                 progress: Callable[[str, int, int], None] | None = None,
                 figure_cache: pathlib.Path | None = None) -> Report:
    """Write DIR/audit.tex with its figures and data; build audit.pdf where TeX exists.

    ``figure_cache``: a folder of figures drawn before, reused when their data are the same.
    Figures are drawn in worker processes started by a forkserver: a script that calls this
    needs the usual ``if __name__ == "__main__":`` guard.
    """
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    tick = progress or (lambda *a: None)
    times: dict[str, float] = {}
    start = time.perf_counter()
    tick("figures", 0, 6)
    figs, written = _figures(bundle, out, figure_cache, tick)
    wp, wp_note = _work_precision(bundle, out, written)
    times["figures"] = time.perf_counter() - start
    tables = _csv_tables(bundle, out, exponent_rows(bundle))
    tex = render(TEMPLATE, **context(bundle, title or DEFAULT_TITLE, figs, wp, wp_note, times))
    write_text(out / "audit.tex", _tidy(tex))
    result = None
    if build and tex_available():
        tick("pdf", 0, 1)
        t0 = time.perf_counter()
        deps = [f.pdf for f in figs.values()] + [w["pdf"] for w in wp]
        result = build_pdf(out, "audit.tex", deps)
        times["pdf"] = time.perf_counter() - t0
        tick("pdf", 1, 1)
    return Report(out, "audit.tex", list(figs.values()), tables, result, times,
                  list(written or []))


def _tidy(tex: str) -> str:
    return re.sub(r"\n{3,}", "\n\n", tex)
