"""Cost per point against correct digits for the H^(1)_nu / normal-mode evaluators.

Run:  .venv/bin/python benchmarks/hankel_speed.py [--p 1.5] [--points 4000] [--json]

Workload: the normal mode u_zeta(h) = h^xi H^(1)_nu(theta h^gamma) [HJK eq. 7] with zeta = 1
on two depth grids: h = 1..points (the chain's grains) and h log-spaced over 1e-10..1e12.
Each evaluator's digits are the minimum over a checked subset of the grid of the certified
lower bound of numerics/hankel_accuracy.correct_digits against a 45-digit Arb reference;
the Arb grid evaluator also reports the minimum of its own certified (radius) digits.
Timings are wall time on one core (single-threaded Python), best of ``--repeat`` runs.
"""

from __future__ import annotations

import argparse
import json
import math
import time

import mpmath as mp
import numpy as np
import scipy.special as sc

from numerics.hankel import ModeIndices
from numerics.hankel_accuracy import _mpc, correct_digits
from numerics.hankel_arb import LOG2_10, normal_mode_grid


def mode_reference(h: float, p: float):
    """(mid, rad) of u_zeta(h), zeta = 1, certified to 45 digits (Arb, via K)."""
    ball = normal_mode_grid([h], 1.0, p, digits=45)[0].value
    with mp.workdps(60):
        return _mpc(ball), mp.mpf(ball.rad().str(10, radius=False))


def scipy_modes(h: np.ndarray, p: float) -> np.ndarray:
    """Double precision: scipy.special.hankel1 (AMOS) times h^xi."""
    xi, gamma = 1 / (2 * p), (1 + 1 / p) / 2
    return h**xi * sc.hankel1(xi / gamma, h**gamma / gamma)


def mpmath_modes(h: np.ndarray, p: float, dps: int) -> list:
    """Plain mpmath: h^xi hankel1(nu, theta h^gamma) at dps (inputs exact binary floats)."""
    out = []
    with mp.workdps(dps):
        ind = ModeIndices.of(p)
        for hv in h:
            hm = mp.mpf(float(hv))
            out.append(hm**ind.xi * mp.hankel1(ind.nu, hm**ind.gamma / ind.gamma))
    return out


def arb_modes(h: np.ndarray, p: float, digits: int) -> list:
    return normal_mode_grid([float(v) for v in h], 1.0, p, digits=digits)


def timed(fn, repeat: int):
    best, value = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        value = fn()
        best = min(best, time.perf_counter() - t0)
    return best, value


def check(values, h: np.ndarray, p: float, idx, cap: int) -> int:
    worst = cap
    for i in idx:
        mid, rad = mode_reference(float(h[i]), p)
        v = values[i]
        if hasattr(v, "value"):  # an Arb Ball
            with mp.workdps(60):
                v = _mpc(v.value)
        worst = min(worst, correct_digits(v, mid, rad, cap))
    return worst


def by_argument(nu: float, repeat: int) -> list[dict]:
    """Cost (us per call) and certified digits of each registry evaluator, per decade of x.

    The registry's Arb rows include converting the ball's midpoint to an mpmath mpc (~60 us);
    the certified row times the Arb evaluation alone.
    """
    from numerics.hankel_accuracy import evaluators, reference
    from numerics.hankel_arb import hankel1_certified

    regs = dict(evaluators())
    rows = []
    for x in [10.0**k for k in range(-10, 16, 5)]:
        mid, rad = reference(nu, x)
        entries = [(e.name, e.nominal_digits, lambda e=e, x=x: e.value(nu, x))
                   for e in regs.values()]
        entries.append(("arb certified 30 digits (no conversion)", 30,
                        lambda x=x: hankel1_certified(nu, x, 30)))
        for name, cap, fn in entries:
            sec, val = timed(fn, repeat)
            if hasattr(val, "value"):
                val = _mpc60(val.value)
            rows.append({"x": x, "evaluator": name, "us_per_call": 1e6 * sec,
                         "correct_digits": correct_digits(val, mid, rad, cap)})
    return rows


def print_map() -> None:
    """The accuracy map (numerics/hankel_accuracy.py): certified digits per (p, x) decade."""
    from numerics.hankel_accuracy import accuracy_map

    ps = [1.0, 1.0 + 1e-8, 1.5, 3.0, 10.0, 1e3, 1e6, 1e12]
    xs = [10.0**k for k in range(-10, 17)] + [2.5e15]
    m = accuracy_map(ps, xs)
    for name, table in m["digits"].items():
        print(f"\n{name}: certified correct digits; rows p, columns log10 x (last: 2.5e15)")
        print("p \\ x        " + " ".join(f"{math.log10(x):>3.0f}" for x in xs))
        for p, row in zip(ps, table, strict=True):
            print(f"{p:<12.10g} " + " ".join(f"{d:3d}" for d in row))


def _mpc60(z):
    with mp.workdps(60):
        return _mpc(z)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--p", type=float, default=1.5)
    ap.add_argument("--points", type=int, default=4000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--by-x", action="store_true", help="per-call cost and digits per decade")
    ap.add_argument("--map", action="store_true", help="print the accuracy map and exit")
    args = ap.parse_args()
    if args.map:
        print_map()
        return
    if args.by_x:
        nu = 1 / (1 + args.p)
        rows = by_argument(nu, args.repeat)
        if args.json:
            print(json.dumps({"p": args.p, "nu": nu, "rows": rows}, indent=2))
            return
        print(f"nu = 1/(1+p) = {nu:.6g}; us per call (best of {args.repeat}); certified digits")
        for r in rows:
            print(f"x = {r['x']:8.0e}  {r['evaluator']:38s} {r['us_per_call']:10.1f} us "
                  f"{r['correct_digits']:4d}")
        return
    p, n = args.p, args.points
    grids = {"h=1..N": np.arange(1, n + 1, dtype=float),
             "h=logspace(-10,12)": np.logspace(-10, 12, n)}
    rows = []
    for gname, h in grids.items():
        idx = np.unique(np.linspace(0, n - 1, 40).astype(int))
        small = h[: max(1, n // 10)]  # mpmath is slow: time it on a tenth of the grid
        runs = [
            ("scipy.hankel1 (double)", lambda h=h: scipy_modes(h, p), h, 16),
            ("mpmath hankel1 dps=15", lambda s=small: mpmath_modes(s, p, 15), small, 15),
            ("mpmath hankel1 dps=30", lambda s=small: mpmath_modes(s, p, 30), small, 30),
            ("arb normal_mode_grid 15 digits", lambda h=h: arb_modes(h, p, 15), h, 15),
            ("arb normal_mode_grid 30 digits", lambda h=h: arb_modes(h, p, 30), h, 30),
            ("arb normal_mode_grid 50 digits", lambda h=h: arb_modes(h, p, 50), h, 50),
        ]
        for name, fn, hh, cap in runs:
            sec, vals = timed(fn, args.repeat)
            sub = idx[idx < len(hh)]
            digits = check(vals, hh, p, sub, cap)
            row = {"grid": gname, "evaluator": name, "points": len(hh),
                   "points_per_s": len(hh) / sec, "us_per_point": 1e6 * sec / len(hh),
                   "correct_digits_min": digits}
            if hasattr(vals[0], "digits"):
                row["certified_digits_min"] = min(b.digits for b in vals)
                row["max_prec_bits"] = max(b.prec for b in vals)
            rows.append(row)
    if args.json:
        print(json.dumps({"p": p, "zeta": 1.0, "log2_10": LOG2_10, "rows": rows}, indent=2))
        return
    print(f"p = {p}, zeta = 1, {n} points per grid; digits: certified lower bounds")
    head = ("grid", "evaluator", "pts/s", "us/pt", "digits", "cert")
    print(f"{head[0]:20s} {head[1]:34s} {head[2]:>10s} {head[3]:>8s} {head[4]:>6s} {head[5]:>6s}")
    for r in rows:
        cert = f"{r['certified_digits_min']:.1f}" if "certified_digits_min" in r else "-"
        print(f"{r['grid']:20s} {r['evaluator']:34s} {r['points_per_s']:10.0f} "
              f"{r['us_per_point']:8.1f} {r['correct_digits_min']:6d} {cert:>6s}")


if __name__ == "__main__":
    main()
