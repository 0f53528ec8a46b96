"""``granaudit precision``: speed against error of every numerical method (issue 6)."""

from __future__ import annotations

import json
import math
import pathlib

from granaudit.output import emit_json, emit_table
from granaudit.progress import ProgressBar
from store.cache import json_safe


def add_arguments(parser) -> None:
    parser.add_argument("--quick", action="store_true",
                        help="reduced study (N = 200, short ladders): seconds, for tests")
    parser.add_argument("--repeat", type=int, default=2,
                        help="timings on the paper's scene: best of this many runs (default 2)")
    parser.add_argument("--out", default=None,
                        help="folder for precision.json and the work-precision diagrams")
    parser.add_argument("--write-frontier", action="store_true",
                        help="write numerics/frontier.json, the table the plan's --accuracy uses")
    parser.add_argument("--no-cache", action="store_true", help="recompute, ignore the cache")


def _fmt(x, spec: str = ".2e") -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:{spec}}"


def compute(args) -> dict:
    """The document, from the cache when the code and arguments are unchanged."""
    from store.cache import Cache
    from verification.precision.document import JOB, precision_document

    def study() -> dict:
        with ProgressBar() as bar:
            return json_safe(precision_document(args.quick, args.repeat, bar.note))

    doc, _ = Cache().get_or_compute(JOB, study, refresh=args.no_cache, quick=bool(args.quick),
                                    repeat=int(args.repeat))
    return doc


def write_outputs(doc: dict, folder: str) -> list[str]:
    from report.work_precision import write_work_precision_diagrams
    from store.atomic_file import write_text

    out = pathlib.Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "precision.json", json.dumps(doc, indent=1, allow_nan=False) + "\n")
    return [str(out / "precision.json")] + [str(p) for p in
                                            write_work_precision_diagrams(doc, out)]


def run(args) -> int:
    if args.repeat < 1:
        raise ValueError(f"--repeat must be >= 1, got {args.repeat}")
    if args.out:
        from granaudit.destination import writable_folder

        writable_folder(args.out)
    doc = compute(args)
    if args.write_frontier:
        from verification.precision import frontier

        doc["frontier"]["made_by"] = ("granaudit precision --write-frontier"
                                      + (" --quick" if args.quick else ""))
        doc["frontier_written"] = str(frontier.write(doc["frontier"]))
    if args.out:
        doc["written"] = write_outputs(doc, args.out)
    if args.json:
        emit_json(doc)
        return 0
    emit_table("integrators: error against the reference (err_exp: |exponent error|)",
               ["scene", "method", "order", "observed", "knob", "dt omega", "wall s",
                "force evals", "err_traj", "err_obs", "err_exp"],
               [[r["scene"], r["method"], r["order"], _fmt(r["observed_order"], ".2f"),
                 _fmt(pt["knob"], ".3g"), _fmt(pt.get("dt_omega"), ".3g"),
                 _fmt(pt.get("wall_s"), ".3f"), pt.get("force_evals", "failed"),
                 _fmt(pt.get("err_traj")), _fmt(pt.get("err_obs")), _fmt(pt.get("err_exp"))]
                for r in doc["studies"] for pt in r["points"]])
    sp = doc["speedup_detail"]
    fe = doc["speedup_force_evals"]["ratio"]
    emit_table(f"wall time of gear / best other method at equal exponent error (paper's "
               f"scene); headline {_fmt(sp['ratio'], '.2f')} at gear's registered step "
               f"({_fmt(fe, '.2f')} in force evaluations)",
               ["err_exp", "gear dt omega", "gear s", "best", "best s", "ratio"],
               [[_fmt(lv["err"]), _fmt(lv["gear_dt_omega"], ".3g"),
                 _fmt(lv["gear_wall_s"], ".3f"), lv["best"], _fmt(lv["best_wall_s"], ".3f"),
                 _fmt(lv["ratio"], ".2f")] for lv in sp["levels"]])
    emit_table("defaults from the frontier (accuracy = err_traj)",
               ["accuracy", "method", "knob", "value", "predicted err", "est. wall s"],
               [[acc, c.get("method") or "none", c.get("knob", "-"), _fmt(c.get("value"), ".4g"),
                 _fmt(c.get("predicted_err")), _fmt(c.get("predicted_wall_s"), ".3f")]
                for acc, c in doc["defaults"]["by_accuracy"].items()])
    emit_table("exact-solution evaluators: H^(1)_nu(x), nu = 0.4",
               ["family", "knob", "x", "us/call", "correct digits"],
               [[e["family"], e["knob"], _fmt(e["x"], "g"), _fmt(e["us_per_call"], ".1f"),
                 e["correct_digits"]] for e in doc["evaluators"]])
    emit_table("linear modal solution [HJK eq. 3] against pefrl stepping [HJK eq. 1]",
               ["v_i", "linear s", "linear err", "stepping s", "stepping err"],
               [[_fmt(r["v_i"], "g"), _fmt(r["linear"]["wall_s"], ".3f"),
                 _fmt(r["linear"]["err_traj"]), _fmt(r["nonlinear"]["wall_s"], ".3f"),
                 _fmt(r["nonlinear"]["err_traj"])] for r in doc["linear_vs_nonlinear"]])
    for path in doc.get("written", []) + [doc.get("frontier_written")] * bool(
            doc.get("frontier_written")):
        print(f"wrote {path}")
    return 0
