"""``granaudit depth``: running exponents and the exponent as h -> infinity against each theory
set, cached like sweeps.  ``--method deep``: the deep propagator to ``--h-max`` in the linear
limit (verification/measure/deep.py); ``time``: the time-domain chain of ``--N`` grains at
``--vi`` (verification/measure/depth.py); ``auto`` (default): the deep study, validated against
the time-domain study of ``--N`` grains at ``--vi`` on the grains both cover."""

from __future__ import annotations

from granaudit.commands.exponents import _fmt
from granaudit.output import emit_json, emit_table
from granaudit.progress import ProgressBar
from store.cache import Cache


def add_arguments(parser) -> None:
    parser.add_argument("--p", type=float, default=1.5, help="contact exponent (default 1.5)")
    parser.add_argument("--vi", type=float, default=1e-3, help="impulse (default 0.001)")
    parser.add_argument("--N", type=int, default=8000, help="grains (default 8000)")
    parser.add_argument("--method", choices=("auto", "deep", "time"), default="auto",
                        help="deep propagator (linear limit), time-domain chain, or deep "
                             "validated against the time domain (default auto)")
    parser.add_argument("--h-max", type=float, default=None,
                        help="deepest depth of the deep propagator (default 1e12)")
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


def validate(args) -> None:
    """Bad input refused before any work (exit 2)."""
    from numerics.deep_study import check_h_max
    from numerics.propagator import check_input
    from numerics.scene import Scene
    from verification.measure.scaling import check_length

    if args.method != "deep":
        Scene(p=args.p, v_i=args.vi, N=args.N)
        check_length(args.N)
    if args.method == "time":
        if args.h_max is not None:
            raise ValueError("--h-max is the deep propagator's depth; the time domain's is --N")
        return
    check_input(args.p, args.vi)
    check_h_max(args.h_max if args.h_max is not None else 1e12)


def compute(args, cache, bar) -> dict:
    from verification.measure import deep
    from verification.runs.depth_studies import cached_deep, cached_study, cached_validation

    h_max = args.h_max if args.h_max is not None else deep.H_MAX
    if args.method == "time":
        return cached_study(args.p, args.vi, args.N, cache, progress=bar.stage("depth"))
    doc = cached_deep(args.p, h_max, cache, progress=bar.stage("deep"))
    if args.method == "auto":
        check = cached_validation(args.p, args.vi, args.N, cache, bar.stage("time domain"))
        doc = doc | {"validation": check, "cached": doc["cached"] and check.pop("cached")}
    return doc


def run(args) -> int:
    validate(args)
    cache = None if args.no_cache else Cache(args.cache_dir)
    with ProgressBar() as bar:
        doc = compute(args, cache, bar)
    if args.json:
        emit_json(doc)
        return failed(doc)
    s = doc["scene"]
    cost = "cached" if doc["cached"] else f"{doc['wall_s']:.1f} s"
    where = (f"N = {s['N']}, v_i = {s['v_i']:g}" if doc.get("method", "time") == "time" else
             f"deep propagator to h = {doc['h_max']:.3g}, linear limit")
    emit_table(f"depth study, p = {s['p']:g}, {where} ({cost})",
               ["observable", "deepest h", "local", "err", "h->oo", "err",
                *doc["theory"]], _rows(doc))
    if "validation" in doc:
        v = doc["validation"]
        print(f"validated against the time domain (N = {v['N']}, v_i = {v['v_i']:g}, grains "
              f"{v['h_checked'][0]}..{v['h_checked'][1]}): max relative difference "
              + ", ".join(f"{k} {x:.2g}" for k, x in v["max_rel_diff"].items())
              + "; with dt -> 0 " + ", ".join(f"{k} {x:.2g}"
                                               for k, x in v["max_rel_diff_dt0"].items()))
        form = v["mark"]["v_max"]["form"]
        if "w" in form:  # the impulse's mark X(v_i)/(v_i X(0)) - 1, fitted freely
            print(f"the impulse's mark on v_max: {form['C']:.3g} h^-({form['w']:.3f} +- "
                  f"{form['w_err']:.3f}) over h = {form['h_range'][0]:g}..{form['h_range'][1]:g}"
                  f" (w {form['w_halves'][0]:.3f}, {form['w_halves'][1]:.3f} on its halves)")
    return failed(doc)
