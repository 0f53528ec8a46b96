"""The deep propagator against the time-domain depth study at every recorded grain (issue 19):
p = 1, 1.25, 1.5, 2, 2.5, 3, 4, 6 at v_i = 1e-3 and 0.1, N = 1e5 by default.

For each scene: the time-domain observables (verification/measure/depth.observe: pefrl, the
plan's step) and the deep propagator's linear peaks times v_i at the same grains
(verification/measure/deep.validation): the largest relative difference of A_max and v_max,
which is the impulse's own mark plus the time domain's step error, the same with the time
domain extrapolated to dt -> 0 (the mark alone), and the mark's form C h^-w fitted freely.
Prints one row per scene and writes the documents as JSON.

    python benchmarks/deep_validation.py [--N 100000] [--p 1,1.5] [--vi 1e-3,0.1] --out FILE
"""

from __future__ import annotations

import argparse
import json
import time

PS = "1,1.25,1.5,2,2.5,3,4,6"
VIS = "1e-3,0.1"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--N", type=int, default=100_000)
    ap.add_argument("--p", default=PS)
    ap.add_argument("--vi", default=VIS)
    ap.add_argument("--out", default=None)
    args = ap.parse_args()

    from store.cache import json_safe
    from verification.measure.deep import validation
    from verification.measure.depth import observe

    docs = []
    for p in (float(x) for x in args.p.split(",")):
        for v_i in (float(x) for x in args.vi.split(",")):
            t0 = time.perf_counter()
            doc = validation(p, v_i, observe(p, v_i, args.N))
            doc |= {"p": p, "wall_s": time.perf_counter() - t0}
            docs.append(json_safe(doc))
            d, f = doc["max_rel_diff"], doc["mark"]["v_max"]["form"]
            form = (f"v mark {f['C']:+.3g} h^-({f['w']:.3f} +- {f['w_err']:.3f}), halves "
                    f"{f['w_halves'][0]:.3f} {f['w_halves'][1]:.3f}" if "w" in f else f["reason"])
            d0 = doc["max_rel_diff_dt0"]
            print(f"p = {p:g}, v_i = {v_i:g}, grains {doc['h_checked']}: max rel diff "
                  f"A {d['A_max']:.2e} v {d['v_max']:.2e}, dt -> 0: A {d0['A_max']:.2e} "
                  f"v {d0['v_max']:.2e}; {form} ({doc['wall_s']:.0f} s)", flush=True)
    if args.out:
        with open(args.out, "w") as fh:
            json.dump({"N": args.N, "scenes": docs}, fh, indent=1)


if __name__ == "__main__":
    main()
