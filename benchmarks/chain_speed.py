"""Speed of the chain simulator against a tight C velocity-Verlet loop (issue 2).

Both run the paper's scene (N = 2000, v_i = 0.1) with the same dt and number of steps;
the C loop integrates all N grains with absolute overlaps, F = eta delta sqrt(delta) for
p = 3/2 and pow otherwise.  Runs are interleaved and the best of REPEATS is kept, so the
ratio is measured in one run on one (noisy, shared) machine.

    python benchmarks/chain_speed.py [--p 1.5 1.7] [--repeats 5]

With ``--depth N`` it times instead the depth study of issue 12 (p = 3/2, v_i = 1e-3,
numerics/purpose.DEPTH_STUDY): granaudit's whole run (plan, the window that follows the
front, recording, snapshots) against benchmarks/window_reference.c, a tight C PEFRL loop
over the same window with the same dt and steps and no recording, interleaved, best of
``--repeats``:

    python benchmarks/chain_speed.py --depth 1000000 --repeats 1
"""

from __future__ import annotations

import argparse
import dataclasses
import pathlib
import subprocess
import tempfile

from numerics.scene import Scene
from numerics.trajectory import simulate

HERE = pathlib.Path(__file__).resolve().parent


def compile_reference(folder: pathlib.Path, name: str = "verlet_reference") -> pathlib.Path:
    exe = folder / name
    subprocess.run(["cc", "-O3", "-march=native", "-o", str(exe), str(HERE / f"{name}.c"),
                    "-lm"], check=True)
    return exe


def depth_study(exe: pathlib.Path, N: int, repeats: int) -> None:
    """granaudit's depth study against the C loop over the same window, dt and steps."""
    import time

    from numerics.planner import make_plan
    from numerics.purpose import DEPTH_STUDY

    scene = Scene(p=1.5, v_i=1e-3, N=N, integrator="pefrl")
    simulate(make_plan(dataclasses.replace(scene, N=2000), DEPTH_STUDY))  # compile, load
    ours, theirs = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        plan = make_plan(scene, DEPTH_STUDY)
        traj = simulate(plan)
        ours.append(time.perf_counter() - t0)
        f = plan.front
        args = [N, plan.steps, plan.dt, scene.p, scene.v_i, f.t1, f.expo, f.w0, f.w_exp,
                f.w_min, f.tol_u, f.tol_v, plan.law.radius]
        out = subprocess.run([str(exe), *map(repr, args)], check=True, capture_output=True,
                             text=True).stdout.split()
        theirs.append(float(out[0]))
        same = int(out[2]) == traj.grain_updates
    print(f"depth study N = {N}: granaudit {min(ours):.1f} s (plan, run, recording; kernel "
          f"{traj.wall_s:.1f} s), C loop {min(theirs):.1f} s, ratio {min(ours) / min(theirs):.2f}"
          f"; {plan.steps} steps, dt = {plan.dt:.4g}, mean window "
          f"{traj.grain_updates / (plan.steps * 4):.0f} grains, same grain updates: {same}")


def c_ns(exe: pathlib.Path, n: int, steps: int, dt: float, p: float) -> float:
    out = subprocess.run([str(exe), str(n), str(steps), repr(dt), repr(p)], check=True,
                         capture_output=True, text=True).stdout
    return float(out.split()[0])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--p", type=float, nargs="+", default=[1.5, 1.7])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--depth", type=int, default=None, help="time the depth study at N")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        if args.depth:
            depth_study(compile_reference(pathlib.Path(tmp), "window_reference"), args.depth,
                        args.repeats)
            return
        exe = compile_reference(pathlib.Path(tmp))
        for p in args.p:
            scene = Scene(p=p, integrator="verlet")
            simulate(scene)  # load the compiled kernels
            ours, theirs, traj = [], [], None
            for _ in range(args.repeats):
                traj = simulate(scene)
                ours.append(traj.ns_per_contact_step)
                theirs.append(c_ns(exe, scene.N, traj.plan.steps, traj.plan.dt, p))
            active = traj.grain_updates / (traj.plan.steps * scene.N)
            print(f"p = {p}: granaudit {min(ours):.3f} ns/contact/step (whole run, "
                  f"{traj.plan.steps} steps, dt = {traj.plan.dt:.4g}, active window "
                  f"{active:.0%} of N x steps, energy drift {traj.energy_drift_rel:.2e}); "
                  f"C loop {min(theirs):.3f} ns; ratio {min(ours) / min(theirs):.2f}")


if __name__ == "__main__":
    main()
