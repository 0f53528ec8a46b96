"""``granaudit lammps``: the scene as a LAMMPS deck, and with --run a cross-check of the
leading velocity peaks against LAMMPS [HJK eq. 1]."""

from __future__ import annotations

import sys

from granaudit.commands.simulate import grain_list
from granaudit.destination import writable_folder
from granaudit.output import emit_json, emit_table
from numerics.lammps_deck import make_deck, write_deck
from numerics.scene import Scene


def add_arguments(parser) -> None:
    d = Scene()
    parser.add_argument("--p", type=float, default=d.p, help="contact exponent (default 1.5)")
    parser.add_argument("--vi", type=float, default=d.v_i, help="impulse of the top grain")
    parser.add_argument("--N", type=int, default=d.N, help="number of grains")
    parser.add_argument("--record", type=str, default=None, help="grains to record, 1-based")
    parser.add_argument("--out", required=True, help="folder for the deck (created)")
    parser.add_argument("--run", action="store_true",
                        help="run lmp and compare its leading velocity peaks with granaudit's")
    parser.add_argument("--ranks", type=int, default=1, help="MPI ranks for --run (mpirun)")
    parser.add_argument("--lmp", default=None,
                        help="an lmp executable to run (default: PyPI's lammps in this process "
                             "for 1 rank; for more, the venv's lmp, else lmp on PATH)")


def run(args) -> int:
    scene = Scene(p=args.p, v_i=args.vi, N=args.N,
                  record=grain_list(args.record) if args.record else None)
    if args.ranks < 1:
        raise ValueError(f"--ranks must be >= 1, got {args.ranks}")
    folder = str(writable_folder(args.out))
    if not args.run:
        deck = make_deck(scene)
        doc = {"deck": {"folder": folder, "files": write_deck(deck, folder), **deck.to_dict()}}
        if args.json:
            emit_json(doc)
        else:
            print("\n".join(doc["deck"]["files"]))
            print(f"run it: cd {folder} && lmp -in in.chain   (or mpirun -np K lmp -in in.chain)")
        return 0
    from verification.measure.lammps_check import LammpsFailed, LammpsMissing, cross_check

    try:
        doc = cross_check(scene, folder, exe=args.lmp, ranks=args.ranks)
    except LammpsMissing as exc:
        print(f"granaudit lammps: {exc}", file=sys.stderr)
        return 2
    except LammpsFailed as exc:
        print(f"granaudit lammps: failed: {' '.join(str(exc).split())}", file=sys.stderr)
        return 1
    if args.json:
        emit_json(doc)
    else:
        _print(doc)
    return 0 if doc["ok"] else 1


def _print(doc: dict) -> None:
    tol = doc["tolerance"]
    where = "in this process" if doc["engine"] == "python-module" else doc["path"]
    emit_table(f"granaudit vs LAMMPS {doc['lammps_version']} ({doc['deck']['pair_style']}, "
               f"{doc['ranks']} rank(s), {where})",
               ["grain", "v_max granaudit", "v_max LAMMPS", "t granaudit", "t LAMMPS", "rel diff"],
               [[r["grain"], f"{r['v_max_granaudit']:.10g}", f"{r['v_max_lammps']:.10g}",
                 f"{r['t_v_max_granaudit']:.8g}", f"{r['t_v_max_lammps']:.8g}",
                 f"{r['rel_diff']:.2e}"] for r in doc["rows"]])
    print(f"tolerance on v_max: {tol['v_max_rel']:.2e} = scheme (dt omega_max)^2/4 = "
          f"{tol['scheme']:.2e} + position rounding {tol['rounding']:.2e}; on t_v_max: "
          f"dt/2 = {tol['t_v_max_abs']:.2e}; largest differences {doc['max_rel_diff']:.2e} "
          f"and {doc['max_abs_t_diff']:.2e}: {'ok' if doc['ok'] else 'FAILED'}")
    print(f"LAMMPS build: {doc['build']}; MPI: {doc['mpi'] or 'none'}")
    wall = doc["wall_s"]
    print(f"wall s: LAMMPS {wall['lammps']:.3f} (its time loop {wall['lammps_loop']:.3f}), "
          f"granaudit {wall['granaudit']:.3f} (its integration)")
