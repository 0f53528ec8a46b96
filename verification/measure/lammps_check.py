"""granaudit against LAMMPS on one scene: the leading velocity peaks of both engines.

The deck (numerics/lammps_deck.py) uses granaudit's own plan: the same dt, steps and
sampling, and velocity Verlet (LAMMPS fix nve) against granaudit's Stormer-Verlet
(drift-kick-drift); both are the second-order Stormer-Verlet family.  Peaks are read from
both series by verification/measure/observables.py's leading_peaks.

Which LAMMPS runs (``engine``): one rank with no executable named runs PyPI's LAMMPS in
this process (verification/measure/lammps_inprocess.py); several ranks, or ``exe``, run an
lmp executable under mpirun: the virtual environment's (beside sys.executable, where
``pip install lammps[mpi]`` puts lmp and MPICH's mpirun) or else the one on PATH
(Debian's lammps, Open MPI).  The result says which it ran: version, build, MPI.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass

import numpy as np

from numerics.lammps_deck import DUMP_FILE, INPUT_FILE, Deck, make_deck, write_deck
from numerics.scene import Scene
from numerics.trajectory import simulate
from verification.measure import lammps_inprocess
from verification.measure.lammps_inprocess import LammpsFailed, LammpsMissing
from verification.measure.observables import leading_peaks

LMP = "lmp"
INSTALL_HINT = ("LAMMPS not found: pip install -e \".[lammps]\" (PyPI's lammps[mpi]: LAMMPS "
                "and MPICH in this environment), or put an lmp executable on PATH "
                "(Debian: apt-get install lammps)")


@dataclass
class LammpsSeries:
    """LAMMPS's recorded grains in granaudit's convention (u, v, a along +depth)."""

    scene: Scene
    grains: np.ndarray
    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray


def beside_python(name: str) -> str | None:
    """``name`` in the directory of sys.executable (a venv's bin/), if it is there: a
    ``.venv/bin/python -m pytest`` run does not put that directory on PATH."""
    path = os.path.join(os.path.dirname(sys.executable), name)
    return path if os.access(path, os.X_OK) else None


def find_lmp(exe: str | None = None) -> str:
    """Path of ``exe``, else of the venv's lmp, else of lmp on PATH; LammpsMissing with how
    to get one otherwise."""
    path = shutil.which(exe) if exe else beside_python(LMP) or shutil.which(LMP)
    if path is None:
        raise LammpsMissing(INSTALL_HINT)
    return path


def lammps_info(exe: str) -> dict:
    """Version line, build and MPI of ``exe`` (from ``lmp -h``)."""
    out = subprocess.run([exe, "-h"], capture_output=True, text=True, timeout=60).stdout
    version = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.+)", out)
    mpi = re.search(r"^MPI v.*$", out, re.MULTILINE)
    build = (re.findall(r"^Git info .+$", out, re.MULTILINE)
             + re.findall(r"^Compiler: (.+)$", out, re.MULTILINE))
    return {"engine": "executable", "path": exe,
            "lammps_version": version.group(1).strip() if version else "unknown",
            "build": "; ".join(b.strip() for b in build) or None,
            "mpi": " ".join(mpi.group(0).split()) if mpi else None,
            "has_mpi": bool(mpi) and "STUBS" not in mpi.group(0),
            "packages": [p for p in ("GRANULAR", "OPENMP") if re.search(rf"\b{p}\b", out)]}


def _open_mpi(mpirun: str) -> bool:
    try:
        out = subprocess.run([mpirun, "--version"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return False
    return "Open MPI" in out.stdout + out.stderr


def find_mpirun(exe: str) -> str | None:
    """The mpirun of ``exe``'s MPI: the one beside it (the venv's MPICH with PyPI's lmp,
    /usr/bin's Open MPI with Debian's), else the one on PATH."""
    beside = os.path.join(os.path.dirname(exe), "mpirun")
    return beside if os.path.dirname(exe) and os.access(beside, os.X_OK) else shutil.which(
        "mpirun")


def mpi_command(ranks: int, exe: str) -> list[str]:
    """The command line for ``ranks`` MPI ranks; Open MPI refuses root without its flag,
    and more ranks than cores without --oversubscribe (MPICH needs neither)."""
    if ranks == 1:
        return [exe]
    mpirun = find_mpirun(exe)
    if mpirun is None:
        raise LammpsMissing(f"{ranks} ranks need mpirun: pip install mpich (PyPI's lmp), "
                            "or openmpi-bin (Debian's)")
    flags = []
    if _open_mpi(mpirun):
        flags += ["--allow-run-as-root"] if os.geteuid() == 0 else []
        flags += ["--oversubscribe"] if ranks > (os.cpu_count() or 1) else []
    return [mpirun, *flags, "-np", str(ranks), exe]


def _read(path: str) -> str:
    with open(path) as fh:
        return fh.read()


def run_lammps(folder: str, exe: str, ranks: int = 1, timeout: float | None = None) -> float:
    """Run the deck in ``folder``; returns lmp's wall time (s); LammpsFailed on error."""
    cmd = [*mpi_command(ranks, exe), "-in", INPUT_FILE, "-log", "log.lammps", "-screen", "none",
           "-nocite"]
    start = time.perf_counter()
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=timeout)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        log = os.path.join(folder, "log.lammps")
        text = _read(log) if os.path.exists(log) else proc.stdout + proc.stderr
        errors = [ln for ln in text.splitlines() if "ERROR" in ln] or text.splitlines()[-1:]
        raise LammpsFailed(f"lmp exited {proc.returncode}: {errors[-1] if errors else '?'}")
    return wall


def loop_time(folder: str) -> float:
    """LAMMPS's own 'Loop time of X' (the time stepping alone) from folder/log.lammps."""
    text = _read(os.path.join(folder, "log.lammps"))
    found = re.findall(r"^Loop time of ([0-9.eE+-]+)", text, re.MULTILINE)
    if not found:
        raise LammpsFailed(f"no 'Loop time' in {folder}/log.lammps: the run did not finish")
    return float(found[-1])


def series(deck: Deck, steps: np.ndarray, zvf: np.ndarray) -> LammpsSeries:
    """LAMMPS's z, vz, fz of the recorded grains (frames, grains, 3) as granaudit's u, v, a:
    displacement from the equilibrium along +depth."""
    grains = np.asarray(deck.plan.record)
    z_eq = deck.z[grains - 1]
    return LammpsSeries(scene=deck.scene, grains=grains, t=steps * deck.plan.dt,
                        u=-(zvf[:, :, 0] - z_eq), v=-zvf[:, :, 1],
                        a=-zvf[:, :, 2] / deck.scene.m)


def read_dump(path: str, deck: Deck) -> LammpsSeries:
    """The dump (id z vz fz per recorded grain, sorted by id) as granaudit's u, v, a."""
    grains = np.asarray(deck.plan.record)
    n = len(grains)
    with open(path) as fh:
        lines = fh.read().splitlines()
    block = 9 + n
    count = len(lines) // block
    steps = np.array([int(lines[b * block + 1]) for b in range(count)])
    rows = [ln for b in range(count) for ln in lines[b * block + 9:(b + 1) * block]]
    data = np.array(" ".join(rows).split(), dtype=float).reshape(count, n, 4)
    if not np.array_equal(data[0, :, 0].astype(int), grains):
        raise LammpsFailed(f"dump {path} does not hold the recorded grains {list(grains)}")
    return series(deck, steps, data[:, :, 1:])


def tolerance(deck: Deck, v_peaks: np.ndarray) -> dict:
    """Relative tolerance on v_max, from the two errors that separate the engines.

    * scheme: kick-drift-kick (LAMMPS) and drift-kick-drift (granaudit) Verlet share one
      leapfrog core; on a mode of frequency omega their conserved modified energies,
      v^2 + omega^2 x^2 (1 - (omega dt)^2/4) and v^2 (1 - (omega dt)^2/4) + omega^2 x^2,
      weigh v against x differently by (omega dt)^2/4: at omega_max that bounds |dv/v|;
    * rounding: LAMMPS holds absolute z ~ N diameter/2, resolved to half an ulp; a
      position error e gives a velocity error ~ omega_max e, relative to the smallest
      peak compared, accumulated as a random walk over the steps.

    And an absolute tolerance on t_v_max, dt/2: the two forms share the leapfrog's phase
    and stagger positions against velocities by half a step.  (v_max alone is blind to
    a uniform stiffness error: the linear chain's velocities only rescale in time; the
    peak times see it, t ~ eta^(-1/(2p)).)
    """
    dt_w = deck.plan.dt * deck.plan.omega_max
    scheme = dt_w**2 / 4.0
    rounding = (deck.plan.omega_max * deck.rounding_floor * math.sqrt(deck.plan.steps)
                / float(np.min(np.abs(v_peaks))))
    return {"v_max_rel": scheme + rounding, "scheme": scheme, "rounding": rounding,
            "t_v_max_abs": 0.5 * deck.plan.dt, "dt_omega_max": dt_w}


def engine(exe: str | None = None, ranks: int = 1):
    """The lammps module for one rank with no ``exe`` named (where it loads), else the
    path of an lmp executable (find_lmp)."""
    module = lammps_inprocess.load() if exe is None and ranks == 1 else None
    return module if module is not None else find_lmp(exe)


def engine_key(exe: str | None = None) -> str:
    """Which LAMMPS engine(exe) would run, named without loading it (a cache key): the
    module's version, an lmp's path, or "" where there is none."""
    version = lammps_inprocess.version_of("lammps")
    if exe is None and version is not None:
        return f"lammps module {version}"
    try:
        return find_lmp(exe)
    except LammpsMissing:
        return ""


def run_deck(deck: Deck, folder: str, exe: str | None = None, ranks: int = 1,
             timeout: float | None = None) -> tuple[LammpsSeries, dict, dict]:
    """Run the deck written in ``folder`` on engine(exe, ranks): the series, which LAMMPS
    ran (lammps_info's fields) and its wall times (all of it, and its time loop)."""
    lmp = engine(exe, ranks)
    if not isinstance(lmp, str):
        frames = lammps_inprocess.run(deck, folder, timeout)
        return (series(deck, frames.steps, frames.zvf), frames.info,
                {"lammps": frames.wall_s, "lammps_loop": frames.loop_s})
    info = lammps_info(lmp)
    if ranks > 1:
        info["mpirun"] = find_mpirun(lmp)
    wall = run_lammps(folder, lmp, ranks, timeout)
    return (read_dump(os.path.join(folder, DUMP_FILE), deck), info,
            {"lammps": wall, "lammps_loop": loop_time(folder)})


def cross_check(scene: Scene, folder: str, exe: str | None = None, ranks: int = 1,
                timeout: float | None = None) -> dict:
    """Write the deck for ``scene`` in ``folder``, run both engines, compare leading v peaks.

    Returns a JSON-ready dict: lammps_version, engine, build, deck, rows, tolerance,
    wall_s, ok.
    """
    deck = make_deck(scene)
    paths = write_deck(deck, folder)
    lam_series, info, wall = run_deck(deck, folder, exe, ranks, timeout)
    lam = leading_peaks(lam_series)
    traj = simulate(scene)
    ours = leading_peaks(traj)
    rows = []
    for g, l in zip(ours, lam, strict=True):
        diff = abs(l["v_max"] - g["v_max"]) / abs(g["v_max"])
        rows.append({"grain": g["grain"], "v_max_granaudit": g["v_max"],
                     "v_max_lammps": l["v_max"], "t_v_max_granaudit": g["t_v_max"],
                     "t_v_max_lammps": l["t_v_max"], "rel_diff": diff,
                     "t_diff": l["t_v_max"] - g["t_v_max"]})
    tol = tolerance(deck, np.array([r["v_max_granaudit"] for r in rows]))
    finite = all(math.isfinite(r["rel_diff"]) and math.isfinite(r["t_diff"]) for r in rows)
    return {
        **info, "ranks": ranks,
        "deck": {"folder": folder, "files": paths, **deck.to_dict()},
        "rows": rows, "tolerance": tol,
        "max_rel_diff": max(r["rel_diff"] for r in rows),
        "max_abs_t_diff": max(abs(r["t_diff"]) for r in rows),
        "ok": finite and all(r["rel_diff"] <= tol["v_max_rel"]
                             and abs(r["t_diff"]) <= tol["t_v_max_abs"] for r in rows),
        "wall_s": {**wall, "granaudit": traj.wall_s},
    }


PROVENANCE_SCENE = Scene(p=1.5, v_i=0.1, N=200, record=(2, 10, 50, 150))  # ~1 s of lmp


def provenance(scene: Scene = PROVENANCE_SCENE, exe: str | None = None) -> dict:
    """The cross-check in a temporary folder, for the report's provenance: the full result
    with ``available: True``, or ``available: False`` and why (LAMMPS absent or failing)."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="granaudit-lammps-") as folder:
        try:
            result = cross_check(scene, folder, exe=exe)
        except (LammpsMissing, LammpsFailed) as exc:
            return {"available": False, "reason": str(exc)}
    result["deck"].pop("files")
    result["deck"].pop("folder")
    return {"available": True, **result}
