"""``granaudit simulate``: one scene of the chain [HJK eq. 1], its plan, cost and peaks."""

from __future__ import annotations

import dataclasses
import json

import numpy as np

from granaudit.output import emit_json, emit_table
from granaudit.progress import ProgressBar
from numerics.integrators import INTEGRATORS
from numerics.scene import Scene
from numerics.trajectory import Trajectory, simulate
from store.atomic_file import write_file
from verification.measure.observables import leading_peaks


def grain_list(text: str) -> tuple[int, ...]:
    """'10,100,1000' -> (10, 100, 1000)."""
    try:
        return tuple(int(x) for x in text.split(","))
    except ValueError:
        raise ValueError(f"--record must be comma-separated grain numbers, got {text!r}") from None


def add_arguments(parser) -> None:
    d = Scene()
    parser.add_argument("--p", type=float, default=d.p, help="contact exponent (default 1.5)")
    parser.add_argument("--vi", type=float, default=d.v_i, help="impulse of the top grain")
    parser.add_argument("--N", type=int, default=d.N, help="number of grains")
    parser.add_argument("--g", type=float, default=d.g,
                        help="gravity (default 1, the vertical chain; 0: the horizontal chain, "
                             "no precompression, absolute overlaps)")
    parser.add_argument("--integrator", default=None,
                        help=f"one of {', '.join(INTEGRATORS)} (default {d.integrator}; with "
                             "--accuracy: the frontier's pick)")
    parser.add_argument("--accuracy", type=float, default=None,
                        help="relative trajectory error to meet: the plan picks the cheapest "
                             "integrator and dt from numerics/frontier.json (default: none, "
                             "the integrator's registered step)")
    parser.add_argument("--dt", type=float, default=None, help="time step (default: planned)")
    parser.add_argument("--t-end", type=float, default=None, help="end time (default: planned)")
    parser.add_argument("--record", type=str, default=None, help="grains to record, 1-based")
    parser.add_argument("--no-window", action="store_true",
                        help="integrate all grains at every step (the window is exact)")
    parser.add_argument("--out", default=None, help="write the recorded series to FILE.npz")


def scene_of(args) -> Scene:
    integrator = args.integrator or ("auto" if args.accuracy is not None else Scene.integrator)
    return Scene(p=args.p, v_i=args.vi, N=args.N, g=args.g, integrator=integrator, dt=args.dt,
                 accuracy=args.accuracy,
                 t_end=args.t_end, record=grain_list(args.record) if args.record else None,
                 window=not args.no_window)


def save_npz(path: str, traj: Trajectory) -> None:
    """Write the series atomically (store/atomic_file.py)."""
    write_file(path, lambda tmp: np.savez(
        tmp, t=traj.t, grains=traj.grains, u=traj.u, v=traj.v, a=traj.a, energy=traj.energy,
        energy_t=traj.energy_t, snapshot_t=traj.snapshot_t, snapshot_u=traj.snapshot_u,
        snapshot_v=traj.snapshot_v, scene=json.dumps(dataclasses.asdict(traj.scene))))


def summary(traj: Trajectory) -> dict:
    """The ``--json`` document: the Trajectory's own and its leading peaks."""
    return traj.to_dict() | {"peaks": leading_peaks(traj)}


def run(args) -> int:
    scene = scene_of(args)
    if args.out and not args.out.endswith(".npz"):
        raise ValueError(f"--out must name a .npz file, got {args.out!r}")
    if args.out:
        from granaudit.destination import writable_file

        writable_file(args.out)
    with ProgressBar() as bar:
        traj = simulate(scene, progress=bar.stage("integrating"))
    if args.out:
        save_npz(args.out, traj)
    doc = summary(traj)
    if args.json:
        emit_json(doc)
        return 0
    emit_table("plan", ["choice"], [[r] for r in traj.plan.reasons])
    emit_table("run", ["integrator", "dt", "steps", "wall s", "ns/contact/step", "energy drift"],
               [[doc["integrator"], f"{doc['dt']:.4g}", doc["steps"], f"{doc['wall_s']:.3f}",
                 f"{doc['ns_per_contact_step']:.3g}", f"{doc['energy_drift_rel']:.2e}"]])
    emit_table("leading peaks", ["grain", "u_max", "t_u_max", "v_max", "t_v_max"],
               [[r["grain"], f"{r['u_max']:.6g}", f"{r['t_u_max']:.5g}", f"{r['v_max']:.6g}",
                 f"{r['t_v_max']:.5g}"] for r in doc["peaks"]])
    return 0
