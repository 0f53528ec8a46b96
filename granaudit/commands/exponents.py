"""``granaudit exponents``: fitted depth exponents of one scene against theory."""

from __future__ import annotations

from granaudit.output import emit_json, emit_table
from verification.measure.exponents import INTEGRATOR, depth_scene, measure_exponents


def add_arguments(parser) -> None:
    parser.add_argument("--p", type=float, default=1.5, help="contact exponent (default 1.5)")
    parser.add_argument("--vi", type=float, default=0.1, help="impulse (default 0.1)")
    parser.add_argument("--N", type=int, default=2000, help="grains (default 2000)")
    parser.add_argument("--integrator", default=None,
                        help=f"default {INTEGRATOR}; with --accuracy: the frontier's pick")
    parser.add_argument("--accuracy", type=float, default=None,
                        help="relative trajectory error to meet: the plan picks integrator and "
                             "dt from numerics/frontier.json (default: none, the harness step)")


def _fmt(x: float, digits: int = 4) -> str:
    return "nan" if x != x else f"{x:.{digits}f}"


def exponent_rows(doc: dict):
    for name, o in doc["observables"].items():
        yield [name, _fmt(o["exponent"]), _fmt(o["stat_err"]), _fmt(o["sys_err"]),
               _fmt(o["paper_style_err"]), _fmt(o["theory"]), _fmt(o["z"], 2), o["verdict"]]


def no_signal(doc: dict) -> int:
    """Exit code 1, with each reason on stderr, when a fit found no signal."""
    import sys

    failed = {k: o.get("reason", "no signal") for k, o in doc["observables"].items()
              if o["verdict"] == "no-signal"}
    for name, reason in failed.items():
        print(f"granaudit exponents: failed: {name}: {reason}", file=sys.stderr)
    return 1 if failed else 0


def verdict_style(row) -> str | None:
    from theory.verdict import FIT_STYLES

    return FIT_STYLES.get(row[-1])


def run(args) -> int:
    integrator = args.integrator or ("auto" if args.accuracy is not None else INTEGRATOR)
    doc = measure_exponents(depth_scene(args.p, args.vi, args.N, integrator, args.accuracy))
    if args.json:
        emit_json(doc)
        return no_signal(doc)
    s = doc["scene"]
    emit_table(f"depth exponents, p = {s['p']:g}, v_i = {s['v_i']:g}, N = {s['N']}, "
               f"fit h in [{doc['fit_range'][0]:g}, {doc['fit_range'][1]:g}]",
               ["observable", "exponent", "stat", "sys", "paper-style", "theory", "z",
                "verdict"], exponent_rows(doc), styles=verdict_style)
    return no_signal(doc)
