"""Speed of the chain simulator against a tight C velocity-Verlet loop (issue 2).

Both run the paper's scene (N = 2000, v_i = 0.1) with the same dt and number of steps;
the C loop integrates all N grains with absolute overlaps, F = eta delta sqrt(delta) for
p = 3/2 and pow otherwise.  Runs are interleaved and the best of REPEATS is kept, so the
ratio is measured in one run on one (noisy, shared) machine.

    python benchmarks/chain_speed.py [--p 1.5 1.7] [--repeats 5]
"""

from __future__ import annotations

import argparse
import pathlib
import subprocess
import tempfile

from numerics.scene import Scene
from numerics.trajectory import simulate

HERE = pathlib.Path(__file__).resolve().parent


def compile_reference(folder: pathlib.Path) -> pathlib.Path:
    exe = folder / "verlet_reference"
    subprocess.run(["cc", "-O3", "-march=native", "-o", str(exe),
                    str(HERE / "verlet_reference.c"), "-lm"], check=True)
    return exe


def c_ns(exe: pathlib.Path, n: int, steps: int, dt: float, p: float) -> float:
    out = subprocess.run([str(exe), str(n), str(steps), repr(dt), repr(p)], check=True,
                         capture_output=True, text=True).stdout
    return float(out.split()[0])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--p", type=float, nargs="+", default=[1.5, 1.7])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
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
