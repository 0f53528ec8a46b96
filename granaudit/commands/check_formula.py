"""``granaudit check-formula``: a candidate exponent formula in p against simulations, at a
depth: as h -> infinity (default), the paper's N = 2000 fits, or fits at one N; ``--known``
ranks every formula the project knows."""

from __future__ import annotations

import math
import sys

from granaudit.output import emit_json, emit_table
from granaudit.progress import ProgressBar
from store.cache import Cache
from verification.measure.observables import READINGS


def add_arguments(parser) -> None:
    parser.add_argument("formula", nargs="?", help='exponent in p, e.g. "-(1 - 1/p)/4" (a '
                        "leading minus is fine: -(1-1/p)/4)")
    parser.add_argument("--observable", help=f"one of {', '.join(READINGS)}")
    parser.add_argument("--known", action="store_true", help="rank every known formula "
                        "(theory/exponents.py SETS and --formulas) by worst |z|")
    parser.add_argument("--formulas", default=None, help="with --known: a file of lines "
                        "'name observable expr'")
    parser.add_argument("--p", default="1:2:5", help="A:B:K, a list x,y,z or one value "
                        "(default 1:2:5)")
    parser.add_argument("--vi", type=float, default=None, help="impulse (default 0.001 for "
                        "asymptotic, as granaudit depth; 0.1 for fits, as granaudit exponents)")
    parser.add_argument("--depth", default=None, help="asymptotic (default): X_inf from depth "
                        "studies; paper: fits at N = 2000; an integer N: fits at that N "
                        "(--known: a comma list, default asymptotic,paper)")
    parser.add_argument("--N", type=int, default=None, help="grains of the asymptotic depth "
                        "studies (default 32000; deeper: e.g. 100000)")
    parser.add_argument("--no-cache", action="store_true")
    parser.add_argument("--cache-dir", default=None)
    parser.set_defaults(_takes_extra=True)


def _formula_text(args) -> str | None:
    """The positional formula, also when argparse set aside one that starts with '-'
    (an unknown option to it: granaudit/cli.py passes such words on as ``_extra``)."""
    extra = list(getattr(args, "_extra", []))
    options = [e for e in extra if e.startswith("--")]
    if options:
        raise ValueError(f"unrecognized arguments: {' '.join(options)}")
    words = ([args.formula] if args.formula is not None else []) + extra
    if len(words) > 1:
        raise ValueError(f"one formula at a time, got {len(words)}: {' '.join(words)}")
    return words[0] if words else None


def _ps(text: str) -> tuple[float, ...]:
    from granaudit.ranges import p_range, value_list

    return value_list(text, "--p") if "," in text else p_range(text)


def _measure(ps, args, depth, bar) -> dict:
    from verification.decide.formula import ASYMPTOTIC_VI, PAPER_VI, measured

    vi = args.vi if args.vi is not None else (
        ASYMPTOTIC_VI if depth.mode == "asymptotic" else PAPER_VI)
    if depth.mode == "asymptotic" and depth.N is None:
        vi = 0.0  # the deep propagator's linear limit (--vi applies to time-domain depths)
    cache = None if args.no_cache else Cache(args.cache_dir)
    return measured(ps, vi, depth, cache, progress=bar.stage(f"depth {depth.label}")) | {
        "v_i": vi}


def _check(args, text: str) -> int:
    from verification.decide.formula import compare, parse_depth, parse_formula

    if args.observable not in READINGS:
        raise ValueError(f"--observable must be one of {', '.join(READINGS)}, "
                         f"got {args.observable!r}")
    expr = parse_formula(text)
    depth = parse_depth(args.depth or "asymptotic", args.N)
    ps = _ps(args.p)
    with ProgressBar() as bar:
        m = _measure(ps, args, depth, bar)
    rows = m["rows"].get(args.observable, [])
    if not rows:
        raise ValueError(f"no point measured: {m['failed']}")
    doc = compare(expr, rows) | {"observable": args.observable, "v_i": m["v_i"],
                                 "failed": m["failed"], **depth.to_dict()}
    for f in m["failed"]:
        print(f"granaudit check-formula: failed: p = {f['p']:g}: {f['reason']}",
              file=sys.stderr)
    bad = doc["verdict"] == "disagrees" or bool(m["failed"])
    if args.json:
        emit_json(doc)
        return 1 if bad else 0
    _table(doc, depth)
    w = doc["worst"]
    print(f"{doc['verdict']}: worst p = {w['p']:.3g}, z = {w['z']:.2f} "
          f"(budget |z| <= {doc['budget_z']:g}); {doc['what']}")
    return 1 if bad else 0


def _f(x, digits=4) -> str:
    return f"{x:.{digits}f}" if x is not None and math.isfinite(x) else "-"


def _table(doc: dict, depth) -> None:
    asym = depth.mode == "asymptotic"
    cols = ["p", "h->oo" if asym else f"fit N={depth.N}", "err"]
    cols += ["deepest h", "local", "err"] if asym else []
    digits = 6 if asym and depth.N is None else 4  # the deep propagator's exponents: ~1e-6
    rows = []
    for r in doc["points"]:
        row = [f"{r['p']:.3g}", _f(r["measured"], digits), f"{r['err']:.1e}"]
        if asym:
            d = r["deepest"]
            row += [f"{d['h']:.3g}", _f(d["exponent"], digits), f"{d['err']:.1e}"]
        rows.append([*row, _f(r["candidate"], digits), _f(r["z"], 2)])
    emit_table(f"{doc['observable']} exponent vs {doc['formula']} ({doc['depth']}, "
               f"v_i = {doc['v_i']:g})", [*cols, "candidate", "z"], rows)


def _known(args) -> int:
    from verification.decide.formula import known_formulas, parse_depth, rank

    labels = [x.strip() for x in (args.depth or "asymptotic,paper").split(",") if x.strip()]
    depths = [parse_depth(x, args.N if x == "asymptotic" else None) for x in labels]
    formulas = known_formulas(args.formulas)
    if args.observable is not None:
        if args.observable not in READINGS:
            raise ValueError(f"--observable must be one of {', '.join(READINGS)}")
        formulas = [f for f in formulas if f["observable"] == args.observable]
    ps = _ps(args.p)
    with ProgressBar() as bar:
        by_depth = {d.label: _measure(ps, args, d, bar) for d in depths}
    failed = {k: m["failed"] for k, m in by_depth.items() if m["failed"]}
    ranking = rank(formulas, by_depth)
    doc = {"p": list(ps), "depths": [d.to_dict() | {"v_i": by_depth[d.label]["v_i"]}
                                     for d in depths], "ranking": ranking, "failed": failed}
    for label, fails in failed.items():
        for f in fails:
            print(f"granaudit check-formula: failed: {label}, p = {f['p']:g}: {f['reason']}",
                  file=sys.stderr)
    if args.json:
        emit_json(doc)
        return 1 if failed else 0
    rows = [[obs, e["name"],
             *(f"{_f(e['depths'][d.label]['abs_z'], 1)} at p={e['depths'][d.label]['worst_p']:g}"
               f" ({e['depths'][d.label]['verdict']})" for d in depths)]
            for obs, entries in ranking.items() for e in entries]
    emit_table(f"known formulas, worst |z| over p = {', '.join(f'{p:g}' for p in ps)} "
               "(--json: the formulas)",
               ["observable", "formula",
                *(f"{d.label} ({d.where}, v_i {by_depth[d.label]['v_i']:g})" for d in depths)],
               rows)
    return 1 if failed else 0


def run(args) -> int:
    text = _formula_text(args)
    if args.known:
        if text is not None:
            raise ValueError("--known ranks the known formulas; give no formula with it")
        return _known(args)
    if args.formulas is not None:
        raise ValueError("--formulas goes with --known")
    if text is None:
        raise ValueError("a formula is required (or --known)")
    if args.observable is None:
        raise ValueError("--observable is required with a formula")
    return _check(args, text)
