"""LAMMPS in this process, through its Python module (PyPI's ``lammps[mpi]``).

The deck's own commands (numerics/lammps_deck.setup_lines, the files read from the deck's
folder) run in chunks of the sampling interval; between chunks the recorded grains' z, vz
and fz are read as numpy arrays (atoms found by id: LAMMPS re-sorts them in memory), at
the steps the deck's dump writes: the dump's frames to the last bit, with no file to parse.

PyPI's liblammps.so needs MPICH's libmpi.so.12, which the mpich wheel puts in the virtual
environment's lib/, off the loader's path.  The wheel's ``lmp`` entry point sets
LD_LIBRARY_PATH for its child, which a running process cannot do for itself: loading
libmpi.so.12 by its path first (RTLD_GLOBAL) meets liblammps.so's dependency.
"""

from __future__ import annotations

import ctypes
import os
import re
import time
from dataclasses import dataclass
from importlib import metadata

import numpy as np

from numerics.lammps_deck import Deck, setup_lines

LOG_FILE = "log.lammps"  # the setup's log (version, warnings); the chunks are not logged


class LammpsMissing(RuntimeError):
    """No usable LAMMPS: neither its Python module nor an lmp executable."""


class LammpsFailed(RuntimeError):
    """LAMMPS ran and failed; the message carries its last error line."""


@dataclass
class Frames:
    """The recorded grains as the dump holds them: z, vz, fz (LAMMPS's axes) per step."""

    steps: np.ndarray  # (frames,)
    zvf: np.ndarray  # (frames, grains, 3)
    wall_s: float  # instance, setup and run
    loop_s: float  # the time stepping alone (LAMMPS's "Loop time", summed over chunks)
    info: dict


def version_of(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def _preload_mpi() -> None:
    """Load the mpich wheel's libmpi.so.12 (if any) so that liblammps.so finds it."""
    if version_of("mpich") is None:
        return
    for f in metadata.files("mpich") or ():
        if str(f).endswith("libmpi.so.12"):
            ctypes.CDLL(str(f.locate()), mode=ctypes.RTLD_GLOBAL)
            return


def load():
    """The ``lammps`` module, ready to use; None where it is not installed or its library
    cannot load (lammps without its mpi extra: no libmpi.so.12)."""
    if version_of("lammps") is None:
        return None
    try:
        _preload_mpi()
        import lammps

        library = os.path.join(os.path.dirname(lammps.__file__), "liblammps.so")
        if os.path.exists(library):  # what lammps.lammps() loads, and its dependencies
            ctypes.CDLL(library, mode=ctypes.RTLD_GLOBAL)
    except (ImportError, OSError):
        return None
    return lammps


def info(lammps, lmp, log: str) -> dict:
    """Which LAMMPS this is: version (its log's first line), build, MPI, packages."""
    with open(log) as fh:
        version = re.match(r"LAMMPS \((.+)\)", fh.readline())
    compiler = lmp.get_os_info().strip().splitlines()[1:]
    mpich = version_of("mpich")
    mpi = f"MPICH {mpich} (PyPI mpich)" if mpich and lmp.has_mpi_support else None
    return {"engine": "python-module", "path": os.path.dirname(lammps.__file__),
            "lammps_version": version.group(1) if version else str(lmp.version()),
            "build": "; ".join([f"PyPI lammps {version_of('lammps')}", *compiler]),
            "mpi": mpi, "has_mpi": mpi is not None,
            "packages": [p for p in ("GRANULAR", "OPENMP") if lmp.has_package(p)]}


def _frame(lmp, grains: np.ndarray, n_atoms: int) -> np.ndarray:
    """z, vz, fz of ``grains`` (ids) now: rows of the per-atom arrays found through ids."""
    where = np.empty(n_atoms + 1, dtype=np.int64)
    where[lmp.numpy.extract_atom("id")] = np.arange(lmp.extract_setting("nlocal"))
    k = where[grains]
    return np.stack([lmp.numpy.extract_atom(name)[k, 2] for name in ("x", "v", "f")], axis=1)


def run(deck: Deck, folder: str, timeout: float | None = None) -> Frames:
    """Run the deck written in ``folder`` in this process, one rank; LammpsFailed on error."""
    lammps = load()
    if lammps is None:
        raise LammpsMissing("the lammps Python module is not installed: pip install lammps[mpi]")
    start = time.perf_counter()
    log = os.path.join(os.path.abspath(folder), LOG_FILE)
    lmp = lammps.lammps(cmdargs=["-log", log, "-screen", "none", "-nocite"])
    grains, every = np.asarray(deck.plan.record), deck.plan.sample_every
    frames, loop = [], 0.0
    try:
        lmp.commands_list(setup_lines(deck, folder))
        lmp.commands_list(["run 0", "log none"])  # setup: step 0's forces, the dump's first frame
        about = info(lammps, lmp, log)
        frames.append(_frame(lmp, grains, deck.scene.N + 1))
        for _ in range(deck.plan.steps // every):
            if timeout is not None and time.perf_counter() - start > timeout:
                raise TimeoutError(f"LAMMPS ran past its {timeout} s")
            tick = time.perf_counter()
            lmp.command(f"run {every} pre no post no")  # nothing changed: no new setup
            loop += time.perf_counter() - tick
            frames.append(_frame(lmp, grains, deck.scene.N + 1))
    except TimeoutError as exc:
        raise LammpsFailed(str(exc)) from None
    except Exception as exc:  # the module raises a bare Exception carrying LAMMPS's ERROR line
        lines = [ln for ln in str(exc).splitlines() if "ERROR" in ln] or str(exc).splitlines()
        raise LammpsFailed(f"LAMMPS (in-process): {lines[0] if lines else exc}") from None
    finally:
        lmp.close()
    steps = every * np.arange(len(frames))
    return Frames(steps, np.array(frames), time.perf_counter() - start, loop, about)
