"""Speed of the deep depth study (numerics/deep_study.py, to h = 1e12) against today's
time-domain depth study (verification/depth.study, N = 1e5), side by side in one run (issue 19).

Both at p = 3/2: the deep study in the linear limit (one p, the peaks A_max, v_max, T_max and
N_lead on numerics/deep_study.depth_grid, 10 points per decade, h = 10 .. 1e12; ``--no-lobes``
leaves N_lead out), the time domain at
v_i = 1e-3 (its baseline and dt/2 runs, observables, fits).  The time domain runs first, then
the deep study; the deep study's time is split into its setup (the sympy derivation of
theory/lattice_wkb.py and its Laurent coefficients, numba's first call) and the peaks (per
depth: the ratio recursion to h0 for every frequency node, the Euler-Maclaurin sum below,
the transform and the root finding).

Runs are interleaved (time domain, deep, time domain, ...) and the best of ``--repeats`` of
each is kept: the machine is shared and noisy.

    python benchmarks/deep_speed.py [--N 100000] [--h-max 1e12] [--repeats 3] [--out FILE.json]
"""

from __future__ import annotations

import argparse
import json
import time


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--N", type=int, default=100_000)
    ap.add_argument("--h-max", type=float, default=1e12)
    ap.add_argument("--p", type=float, default=1.5)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--no-lobes", action="store_true", help="leave N_lead out")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()

    from numerics.deep_study import deep_series
    from verification.measure.depth import study

    times, deeps = [], []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        study(args.p, 1e-3, args.N)
        times.append(time.perf_counter() - t0)
        print(f"time domain, N = {args.N}: {times[-1]:.1f} s", flush=True)
        t0 = time.perf_counter()
        deep = deep_series(args.p, args.h_max, lobes=not args.no_lobes)
        deeps.append((time.perf_counter() - t0, deep.wall_s))
        print(f"deep study to {args.h_max:g}: {deeps[-1][0]:.1f} s", flush=True)
    t_time = min(times)
    t_deep, wall = min(deeps, key=lambda x: x[0])
    deep.wall_s.update(wall)
    per = deep.wall_s["peaks"] / len(deep.h)
    print(f"deep study, h = 10 .. {args.h_max:g} ({len(deep.h)} depths): {t_deep:.1f} s "
          f"(setup {deep.wall_s['setup']:.1f} s, peaks {deep.wall_s['peaks']:.1f} s, "
          f"{per:.2f} s per depth)")
    print(f"ratio deep / time domain: {t_deep / t_time:.3f} (the issue's bound: 0.25)")
    if args.out:
        with open(args.out, "w") as f:
            json.dump({"p": args.p, "N": args.N, "h_max": args.h_max, "time_domain_s": t_time,
                       "deep_s": t_deep, "deep_wall": deep.wall_s, "depths": len(deep.h),
                       "lobes": not args.no_lobes,
                       "ratio": t_deep / t_time}, f, indent=1)


if __name__ == "__main__":
    main()
