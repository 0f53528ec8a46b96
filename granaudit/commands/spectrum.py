"""``granaudit spectrum``: discrete normal modes [HJK eq. 3] against the continuum [HJK eq. 5]."""

from __future__ import annotations

import argparse

from granaudit.output import emit_json, emit_table
from numerics.scene import Scene
from numerics.spectrum import LADDER, WALL_OFFSET, compare, convergence


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--p", type=float, default=1.5, help="contact-force exponent (> 0)")
    parser.add_argument("--N", type=int, default=2000, help="number of grains (>= 2)")
    parser.add_argument("--modes", type=int, default=5, help="lowest modes to list (1..N)")


def scene_of(args) -> Scene:
    """The chain asked for (the Scene validates p and N), with --modes checked against N."""
    scene = Scene(p=args.p, N=args.N)
    if not 1 <= args.modes <= args.N:
        raise ValueError(f"--modes must be in 1..N={args.N}, got {args.modes}")
    return scene


def run(args) -> int:
    scene = scene_of(args)
    cmp = compare(scene, args.modes)
    fit = convergence(scene, LADDER)
    modes = [{"k": k + 1, "omega_discrete": float(cmp.discrete.omega[k]),
              "omega_continuum": float(cmp.continuum.omega[k]),
              "rel_err": float(cmp.rel_err[k]), "shape_err": float(cmp.shape_err[k]),
              "omega_discrete_rel_accuracy": float(cmp.discrete.rel_accuracy[k])}
             for k in range(args.modes)]
    doc = {"p": args.p, "N": args.N, "modes": modes, "order": fit.order,
           "ladder": list(fit.ladder), "ladder_rel_err": list(fit.errors),
           "map": f"grain n at depth h = n - 1/2, contact n at h = n, free top at h = 0, "
                  f"wall at H = N + {WALL_OFFSET}",
           "continuum": "omega_k = sqrt(mu_1/m) gamma j_{-nu,k} H^-gamma, zeros of J_{-nu}"}
    if args.json:
        emit_json(doc)
        return 0
    emit_table(f"Normal modes, p = {args.p}, N = {args.N} (discrete [HJK eq. 3] vs continuum "
               f"[HJK eq. 5])", ["k", "omega discrete", "omega continuum", "rel err",
                                  "shape err"],
               [(m["k"], f"{m['omega_discrete']:.12g}", f"{m['omega_continuum']:.12g}",
                 f"{m['rel_err']:.3e}", f"{m['shape_err']:.3e}") for m in modes])
    print(f"lowest mode: rel err ~ N^-{fit.order:.3f} over N = {', '.join(map(str, fit.ladder))}")
    return 0
