"""``granaudit pulse``: the leading pulse in closed form (theory/pulse_shape.py) beside the deep
propagator at depth --h (verification/measure/pulse.py): exponents, prefactors C_A, C_v, the
shape ratio, relative differences and the derivation's bound on them (exit 1 beyond it)."""

from __future__ import annotations

from granaudit.output import emit_json, emit_table
from granaudit.progress import ProgressBar


def add_arguments(parser) -> None:
    parser.add_argument("--p", type=float, default=1.5, help="contact exponent (>= 1, default 1.5)")
    parser.add_argument("--vi", type=float, default=1.0,
                        help="impulse (> 0, default 1: the linear limit per unit impulse)")
    parser.add_argument("--h", type=float, default=None,
                        help="depth of the comparison (default 1e12)")
    parser.add_argument("--trend", action="store_true",
                        help="also the differences at 1e8, 1e10, 1e12 and kappa = rel/eps_h")


def checked_depth(args) -> float:
    """The comparison's depth, once p, v_i and h are known good (bad input: ValueError)."""
    from numerics.closed_pulse import check_p
    from numerics.propagator import check_input
    from verification.measure import pulse

    h = pulse.H_DEFAULT if args.h is None else args.h
    check_p(args.p)
    check_input(args.p, args.vi)
    pulse.check_depth(h)
    return h


def compute(args, tick=None) -> dict:
    """The document; ``tick(done, total)`` after each of its parts (15-25 s in all)."""
    from theory.pulse_shape import formulas
    from verification.measure import pulse

    h = checked_depth(args)
    total = 2 + (args.p == 1) + bool(args.trend)
    tick = tick or (lambda done, total: None)
    tick(0, total)
    doc = pulse.compare(args.p, h, args.vi)
    tick(1, total)
    doc["formulas"] = formulas()
    tick(2, total)
    doc["units"] = ("program units of the scene (m = g = 1, b = 5657); C_A, C_v per unit "
                    "impulse, A_max and v_max at v_i, linear limit")
    if args.p == 1:  # the check: the Airy limit of the exact Bessel solution
        doc["bessel_check"] = pulse.bessel_check(h)
        tick(3, total)
    if args.trend:
        doc["trend"] = pulse.trend(args.p)
        tick(total, total)
    return doc


def _fmt(x) -> str:
    return "-" if x is None else f"{x:.8g}"


def run(args) -> int:
    checked_depth(args)  # bad input: one line, before the progress bar
    with ProgressBar() as bar:
        doc = compute(args, bar.stage("closed form against the deep propagator"))
    ok = doc["within_bound"] or not doc["applies"]
    if args.json:
        emit_json(doc)
        return 0 if ok else 1
    cf, deep, rel = doc["closed_form"], doc["deep"], doc["rel_diff"]
    print(f"closed form, p = {doc['p']:g}: X_A = {doc['X_A']:.6g}, X_v = {doc['X_v']:.6g}, "
          f"C_A = {_fmt(doc['C_A'])}, C_v = {_fmt(doc['C_v'])}, shape ratio "
          f"{doc['shape_ratio']:.8g}" + ("" if doc["applies"] else
                                         " (p >= 3: D_h does not grow, no prefactor)"))
    cor, rc = doc["corrected"], doc["rel_diff_corrected"]
    rows = [[k, _fmt(cf.get(k, doc["shape_ratio"])), _fmt(deep[k]), f"{rel[k]:+.3e}",
             _fmt(cor[k]), f"{rc[k]:+.3e}"] for k in ("A_max", "v_max", "shape_ratio")]
    emit_table(f"finite-depth closed form against the deep propagator at h = {cf['h']:.3g} "
               f"(v_i = {doc['v_i']:g}, bound eps_h = {doc['bound']:.3g})",
               ["observable", "closed form", "deep", "rel. difference", "corrected",
                "rel. difference"], rows)
    if "bessel_check" in doc:
        b = doc["bessel_check"]
        print(f"p = 1: v_max against the exact Bessel solution at h = {b['h']:.3g}: "
              f"{b['rel_diff']:+.3e} (eps_h {b['epsilon']:.3e})")
    for row in doc.get("trend", {}).get("rows", []):
        print(f"h = {row['h']:.0e}: eps_h {row['epsilon']:.3e}, rel "
              + ", ".join(f"{k} {v:+.3e}" for k, v in row["rel_diff"].items()) + "; corrected "
              + ", ".join(f"{v:+.3e}" for v in row["rel_diff_corrected"].values()))
    return 0 if ok else 1
