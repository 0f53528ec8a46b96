"""``granaudit check-formula``: a candidate exponent formula in p against simulations."""

from __future__ import annotations

import math

from granaudit.output import emit_json, emit_table
from granaudit.progress import ProgressBar
from theory.verdict import Z_BUDGET
from verification.cache import Cache
from verification.exponents import depth_scene
from verification.formula import parse_formula
from verification.observables import READINGS
from verification.sweep import sweep_scenes


def add_arguments(parser) -> None:
    parser.add_argument("formula", help='exponent in p, e.g. "-(1 - 1/p)/4"')
    parser.add_argument("--observable", required=True, help=f"one of {', '.join(READINGS)}")
    parser.add_argument("--p", default="1:2:5", help="A:B:K (default 1:2:5)")
    parser.add_argument("--vi", type=float, default=0.1)
    parser.add_argument("--N", type=int, default=2000)
    parser.add_argument("--no-cache", action="store_true")
    parser.add_argument("--cache-dir", default=None)


def run(args) -> int:
    from granaudit.ranges import p_range
    from theory.exponents import lambdify_exponent

    if args.observable not in READINGS:
        raise ValueError(f"--observable must be one of {', '.join(READINGS)}, "
                         f"got {args.observable!r}")
    expr = parse_formula(args.formula)
    candidate = lambdify_exponent(expr)
    scenes = [depth_scene(p, args.vi, args.N) for p in p_range(args.p)]
    with ProgressBar() as bar:
        results = sweep_scenes(scenes, cache=None if args.no_cache else Cache(args.cache_dir),
                               progress=bar.stage("simulating"))
    rows = []
    for r in results:
        o, p = r["observables"][args.observable], r["scene"]["p"]
        want = float(candidate(p))
        total = math.hypot(o["stat_err"], o["sys_err"])
        z = (o["exponent"] - want) / total if total > 0 else math.nan
        rows.append(dict(p=p, measured=o["exponent"], total_err=total, candidate=want, z=z))
    worst = max(rows, key=lambda row: abs(row["z"]) if math.isfinite(row["z"]) else math.inf)
    fails = not math.isfinite(worst["z"]) or abs(worst["z"]) > Z_BUDGET
    doc = {"formula": str(expr), "observable": args.observable, "v_i": args.vi,
           "budget_z": Z_BUDGET, "points": rows, "worst": worst,
           "verdict": "disagrees" if fails else "agrees"}
    if args.json:
        emit_json(doc)
    else:
        emit_table(f"{args.observable} exponent vs {expr}", ["p", "measured", "err",
                   "candidate", "z"], [[f"{r['p']:.3g}", f"{r['measured']:.4f}",
                   f"{r['total_err']:.4f}", f"{r['candidate']:.4f}", f"{r['z']:.2f}"]
                   for r in rows])
        print(f"{doc['verdict']}: worst p = {worst['p']:.3g}, z = {worst['z']:.2f} "
              f"(budget |z| <= {Z_BUDGET:g})")
    return 1 if fails else 0
