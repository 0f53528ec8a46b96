"""``granaudit sweep``: exponents over ranges of p and v_i, cached, with a progress bar."""

from __future__ import annotations

from granaudit import executor
from granaudit.exponents import _fmt, verdict_style
from granaudit.output import emit_json, emit_table
from granaudit.ranges import p_range, value_list
from verification.cache import Cache
from verification.sweep import DEFAULT_P, DEFAULT_VI, failed_points, regime_summary, sweep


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


def validated_grid(args) -> tuple[tuple[float, ...], tuple[float, ...]]:
    from numerics.scene import Scene

    ps, vis = p_range(args.p), value_list(args.vi, "--vi")
    for p in ps:
        for v in vis:
            Scene(p=p, v_i=v, N=args.N)
    executor.validate(args)
    return ps, vis


def progress_bar(label: str):
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

    bar = Progress("[progress.description]{task.description}", BarColumn(),
                   MofNCompleteColumn(), TimeElapsedColumn(), console=Console(stderr=True),
                   transient=True)
    task = bar.add_task(label, total=None)
    return bar, lambda done, total: bar.update(task, completed=done, total=total)


def run(args) -> int:
    ps, vis = validated_grid(args)
    cache = None if args.no_cache else Cache(args.cache_dir)
    bar, tick = progress_bar("sweep")
    with executor.grid_executor(args) as pool, bar:
        results = sweep(ps, vis, args.N, executor=pool, cache=cache, progress=tick)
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
