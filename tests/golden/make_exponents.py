"""Write tests/golden/exponents.json: theory's formulas and measured exponents on a p grid.

    .venv/bin/python tests/golden/make_exponents.py                 # everything
    .venv/bin/python tests/golden/make_exponents.py --part asymptotic [--N 100000]
    .venv/bin/python tests/golden/make_exponents.py --part deep

``fits``: exponents fitted at N = 2000 over the paper's window (verification/runs/sweep.py).
``asymptotic``: exponents as h -> infinity with their errors, from depth studies
(verification/measure/depth.py) at ASYMPTOTIC_P, run in parallel, plus one REDUCED study at a
small N that tests/test_golden.py re-simulates.  ``deep``: the same from the deep propagator to
h = 1e12 in the linear limit (verification/measure/deep.py), plus one REDUCED_DEEP study to
h = 1e5 that the test re-runs.  ``--part`` rewrites only that part of the file.

Regression anchors, not expectations: tests/test_golden.py fails when a formula changes
or a re-simulated exponent leaves the error bar recorded here.
"""

import argparse
import datetime
import json
import pathlib
import sys
import time

from store.atomic_file import write_text
from store.cache import Cache, code_version
from theory.exponents import SETS
from verification.measure.deep import H_MAX
from verification.runs.depth_studies import deep_studies, studies
from verification.runs.sweep import sweep

GRID_P = (1.0, 1.5, 2.0, 3.0, 4.5, 6.0)
V_I, N = 0.1, 2000
KEEP = ("exponent", "stat_err", "sys_err", "theory", "z", "verdict")
ASYMPTOTIC_P = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0)  # the depth issue's p (issue 12)
ASYMPTOTIC_VI = 1e-3  # the depth study's impulse (granaudit depth's default)
REDUCED = {"p": 1.5, "N": 8000}  # a study the golden test can afford (~10 s)
KEEP_ASYMPTOTIC = ("exponent", "stat_err", "sys_err", "err", "method", "w")
REDUCED_DEEP = {"p": 1.5, "h_max": 1e5}  # a deep study the golden test can afford (~2 s)
PATH = pathlib.Path(__file__).with_name("exponents.json")


def fits_part() -> dict:
    results = sweep(GRID_P, (V_I,), N)
    return {"grid": [{"p": r["scene"]["p"], "v_i": V_I, "N": N,
                      "observables": {name: {k: o[k] for k in KEEP}
                                      for name, o in r["observables"].items()}}
                     for r in results]}


def _entry(doc: dict) -> dict:
    """One study as pinned: X_inf with its error, and the running exponent deepest down."""
    s = doc["scene"]
    if "failed" in doc:  # the run failed: pinned with its reason (numerics/trajectory.py)
        return {"p": s["p"], "v_i": s["v_i"], "N": s["N"], "failed": doc["failed"]}
    return {"p": s["p"], "v_i": s["v_i"], "N": s["N"], "wall_s": doc["wall_s"],
            "observables": {name: {k: fit.get(k) for k in KEEP_ASYMPTOTIC}
                            | {"deepest": {k: doc["local"][name][-1][k]
                                           for k in ("h", "exponent", "err")}}
                            for name, fit in doc["asymptotic"].items()}}


def asymptotic_part(n_deep: int, cache: Cache | None) -> dict:
    start = time.perf_counter()
    deep = studies(ASYMPTOTIC_P, ASYMPTOTIC_VI, n_deep, cache=cache).values()
    reduced = studies((REDUCED["p"],), ASYMPTOTIC_VI, REDUCED["N"], cache=cache)[REDUCED["p"]]
    return {"asymptotic": {
        "made_by": f"python tests/golden/make_exponents.py --part asymptotic --N {n_deep}",
        "made_on": datetime.date.today().isoformat(), "code_version": code_version(),
        "wall_s": time.perf_counter() - start,
        "grid": [_entry(d) for d in deep], "reduced": _entry(reduced)}}


def _deep_entry(doc: dict) -> dict:
    """One deep study as pinned: X_inf, its error and fitted w, the deepest running exponent."""
    return {"p": doc["scene"]["p"], "h_max": doc["h_max"], "wall_s": doc["wall_s"],
            "observables": {name: {k: fit.get(k) for k in KEEP_ASYMPTOTIC}
                            | {"deepest": {k: doc["local"][name][-1][k]
                                           for k in ("h", "exponent", "err")}}
                            for name, fit in doc["asymptotic"].items()}}


def deep_part(cache: Cache | None) -> dict:
    start = time.perf_counter()
    grid = deep_studies(ASYMPTOTIC_P, H_MAX, cache=cache).values()
    reduced = deep_studies((REDUCED_DEEP["p"],), REDUCED_DEEP["h_max"], cache=cache)
    return {"deep": {
        "made_by": "python tests/golden/make_exponents.py --part deep",
        "made_on": datetime.date.today().isoformat(), "code_version": code_version(),
        "wall_s": time.perf_counter() - start,
        "grid": [_deep_entry(d) for d in grid],
        "reduced": _deep_entry(reduced[REDUCED_DEEP["p"]])}}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--part", choices=("all", "fits", "asymptotic", "deep"), default="all")
    parser.add_argument("--N", type=int, default=100000, help="depth of the asymptotic studies")
    parser.add_argument("--no-cache", action="store_true")
    args = parser.parse_args(argv)
    doc = json.loads(PATH.read_text()) if args.part != "all" and PATH.exists() else {}
    doc |= {"made_by": "python tests/golden/make_exponents.py",
            "formulas": {which: {k: str(v) for k, v in table().items()}
                         for which, table in SETS.items()}}
    if args.part in ("all", "fits"):
        doc |= fits_part() | {"made_on": datetime.date.today().isoformat(),
                              "code_version": code_version()}
    if args.part in ("all", "asymptotic"):
        doc |= asymptotic_part(args.N, None if args.no_cache else Cache())
    if args.part in ("all", "deep"):
        doc |= deep_part(None if args.no_cache else Cache())
    write_text(PATH, json.dumps(doc, indent=1) + "\n")
    print(f"wrote {PATH}", file=sys.stderr)


if __name__ == "__main__":
    main()
