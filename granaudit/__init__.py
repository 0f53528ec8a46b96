"""granaudit from Python: the functions the command line calls, for a notebook or a script.

    import granaudit as ga
    scene = ga.Scene(p=1.5, v_i=0.1, N=200)       # what is asked
    plan = ga.make_plan(scene)                    # the smallest run that answers it, and why
    traj = ga.simulate(scene)                     # a Trajectory: series, snapshots, energy
    peaks = ga.leading_peaks(traj)                # A_max, v_max and their times per grain
    exps = ga.measure_exponents(ga.depth_scene(1.5, 0.1, N=200))  # fitted depth exponents
    audit = ga.run_audit()                        # every claim's Verdict
    ga.write_report(ga.collect(quick=True), "audit-report")  # (README: From Python)
    ga.plot_pulse(traj)                           # figures for a notebook (examples/)

Each name is the object where it lives (``API`` says where), imported on first use (module
``__getattr__``), so ``import granaudit`` and ``granaudit --help`` load no numpy.  Results
are plain dataclasses, or dicts already, whose ``to_dict()`` is the command line's JSON.
The subcommands are the modules of granaudit.commands (granaudit/cli.py dispatches).
"""

from __future__ import annotations

import importlib
import os

# One BLAS thread per process, unless the user says otherwise: granaudit's matrices are small
# (a pulse's 160 times x 2049 frequency nodes) and its parallelism is across processes (the
# grid runner), so OpenBLAS's own threads only contend: on a loaded 2-core machine a deep
# study at p = 1 took 5.6 s with them and 1.4 s without.  Set before numpy is first loaded.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

API = {  # name -> the module it lives in (verification/collect/bundle.py etc.)
    "Scene": "numerics.scene",
    "Plan": "numerics.plan", "make_plan": "numerics.planner",
    "Trajectory": "numerics.trajectory", "simulate": "numerics.trajectory",
    "NumericalFailure": "numerics.trajectory",
    "Observables": "verification.measure.observables",
    "measure": "verification.measure.observables",
    "leading_peaks": "verification.measure.observables",
    "PowerLawFit": "verification.measure.fits", "fit_power_law": "verification.measure.fits",
    "depth_scene": "verification.measure.exponents",
    "measure_exponents": "verification.measure.exponents",
    "theory_exponents": "verification.measure.exponents",
    "reflection_times": "verification.measure.exponents",
    "sweep": "verification.runs.sweep", "regime_summary": "verification.decide.regimes",
    "failed_points": "verification.runs.sweep",
    "cluster_executor": "verification.runs.cluster",
    "Cache": "store.cache",
    "Claim": "theory.claims", "CLAIMS": "theory.claims",
    "Audit": "theory.audit", "run_audit": "theory.audit", "check_claim": "theory.audit",
    "Verdict": "theory.verdict",
    "numeric_results": "verification.decide.verdicts",
    "Bundle": "verification.collect.bundle", "collect": "verification.collect.bundle",
    "write_report": "report.document",
    "cross_check": "verification.measure.lammps_check",
    "cached_study": "verification.runs.depth_studies", "assert_exponent": "granaudit.testing",
    "plot_pulse": "report.plots", "plot_power_laws": "report.plots",
    "plot_running_exponents": "report.plots",
}
__all__ = sorted(API)


def __getattr__(name: str):
    """The API's names, imported from their home module on first use."""
    if name not in API:
        raise AttributeError(f"module 'granaudit' has no attribute {name!r}")
    value = getattr(importlib.import_module(API[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(API))
