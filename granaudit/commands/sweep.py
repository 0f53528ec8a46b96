"""``granaudit sweep``: exponents over ranges of p and v_i, cached, with a progress bar."""

from __future__ import annotations

from granaudit import executor
from granaudit.commands.exponents import _fmt, verdict_style
from granaudit.output import emit_json, emit_table
from granaudit.progress import ProgressBar
from granaudit.ranges import p_range, value_list
from store.cache import Cache
from verification.decide.regimes import regime_summary
from verification.measure.exponents import depth_scene
from verification.runs.sweep import DEFAULT_P, DEFAULT_VI, failed_points, sweep_scenes


def add_arguments(parser) -> None:
    parser.add_argument("--p", default=f"{DEFAULT_P[0]:g}:{DEFAULT_P[-1]:g}:{len(DEFAULT_P)}",
                        help="A:B:K (default 1:6:21)")
    parser.add_argument("--vi", default=",".join(f"{v:g}" for v in DEFAULT_VI),
                        help="comma list (default 0.001,0.01,0.1,1)")
    parser.add_argument("--N", type=int, default=2000)
    parser.add_argument("--no-cache", action="store_true", help="recompute everything")
    parser.add_argument("--cache-dir", default=None, help="cache folder (default: "
                        "$GRANAUDIT_CACHE or ~/.cache/granaudit)")
    executor.add_arguments(parser)


def validated_grid(args) -> list:
    """The depth-fit scenes of the grid, v_i outer (each Scene validates itself)."""
    ps, vis = p_range(args.p), value_list(args.vi, "--vi")
    scenes = [depth_scene(p, v, args.N) for v in vis for p in ps]
    executor.validate(args)
    return scenes


def run(args) -> int:
    scenes = validated_grid(args)
    cache = None if args.no_cache else Cache(args.cache_dir)
    with executor.grid_executor(args) as pool, ProgressBar() as bar:
        results = sweep_scenes(scenes, executor=pool, cache=cache, progress=bar.stage("sweep"))
    failed = failed_points(results)
    if args.json:
        emit_json({"results": results, "regimes": regime_summary(results), "failed": failed})
        return _report_failed(failed)
    rows = []
    for r in results:
        for name, o in r["observables"].items():
            rows.append([f"{r['scene']['p']:.3g}", f"{r['scene']['v_i']:g}", name,
                         _fmt(o["exponent"]), _fmt(o["stat_err"]), _fmt(o["sys_err"]),
                         _fmt(o["theory"]), _fmt(o["z"], 2), o["verdict"]])
    emit_table("sweep", ["p", "v_i", "observable", "exponent", "stat", "sys", "theory", "z",
                         "verdict"], rows, styles=verdict_style)
    return _report_failed(failed)


def _report_failed(failed: list[dict]) -> int:
    """Exit 1 naming each point that failed or found no signal (every result is shown)."""
    import sys

    for f in failed:
        print(f"granaudit sweep: failed: p = {f['p']:g}, v_i = {f['v_i']:g}: {f['reason']}",
              file=sys.stderr)
    return 1 if failed else 0
