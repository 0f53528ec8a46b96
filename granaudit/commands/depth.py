"""``granaudit depth``: running exponents in one-decade windows and the exponent as
h -> infinity (verification/measure/depth.py), against each theory set, cached like sweeps."""

from __future__ import annotations

from granaudit.commands.exponents import _fmt
from granaudit.output import emit_json, emit_table
from granaudit.progress import ProgressBar
from store.cache import Cache


def add_arguments(parser) -> None:
    parser.add_argument("--p", type=float, default=1.5, help="contact exponent (default 1.5)")
    parser.add_argument("--vi", type=float, default=1e-3, help="impulse (default 0.001)")
    parser.add_argument("--N", type=int, default=8000, help="grains (default 8000)")
    parser.add_argument("--no-cache", action="store_true", help="recompute")
    parser.add_argument("--cache-dir", default=None, help="cache folder (default: "
                        "$GRANAUDIT_CACHE or ~/.cache/granaudit)")


def failed(doc: dict) -> int:
    """Exit code 1, each reason on stderr, when an asymptotic fit found no signal."""
    import sys

    bad = {k: a.get("reason", "no signal") for k, a in doc["asymptotic"].items()
           if a.get("exponent") is None or a["exponent"] != a["exponent"]}
    for name, reason in bad.items():
        print(f"granaudit depth: failed: {name}: {reason}", file=sys.stderr)
    return 1 if bad else 0


def _rows(doc: dict):
    for name, fit in doc["asymptotic"].items():
        deepest = doc["local"][name][-1]
        row = [name, f"{deepest['h']:.0f}", _fmt(deepest["exponent"]), _fmt(deepest["err"]),
               _fmt(fit["exponent"]), _fmt(fit["err"])]
        for which, table in doc["theory"].items():
            v = doc["verdicts"][name][which]
            row.append(f"{table[name]:.4f} {v['verdict']} (z {_fmt(v['z'], 1)})")
        yield row


def run(args) -> int:
    from numerics.scene import Scene
    from verification.measure.scaling import check_length
    from verification.runs.depth_studies import cached_study

    Scene(p=args.p, v_i=args.vi, N=args.N)  # validates
    check_length(args.N)
    cache = None if args.no_cache else Cache(args.cache_dir)
    with ProgressBar() as bar:
        doc = cached_study(args.p, args.vi, args.N, cache, progress=bar.stage("depth"))
    if args.json:
        emit_json(doc)
        return failed(doc)
    s = doc["scene"]
    cost = "cached" if doc["cached"] else f"{doc['wall_s']:.1f} s"
    emit_table(f"depth study, p = {s['p']:g}, v_i = {s['v_i']:g}, N = {s['N']} ({cost})",
               ["observable", "deepest h", "local", "err", "h->oo", "err",
                *doc["theory"]], _rows(doc))
    return failed(doc)
