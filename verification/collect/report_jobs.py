"""The numerical jobs of the report, each a top-level function a worker process can run: the
Fig. 1/2 run at the Hertzian p = 3/2, the continuum-limit convergence (numerics/spectrum.py),
the Hankel accuracy map (numerics/hankel_accuracy.py), the exponent formulas for Fig. 3, and
the work-precision studies (verification/precision/document.py)."""

from __future__ import annotations

import numpy as np

from store.cache import Cache, json_safe

FIG1_DEPTHS = (0.1, 0.25, 0.4, 0.55, 0.7)  # of N: where the front is in each Fig. 1 snapshot
THEORY_CURVE_POINTS = 101


def definitions() -> dict:
    """The numbers that define the observables, their readings and the systematic error, as
    verification/measure/observables.py and verification/measure/exponents.py use them (for
    the report's text)."""
    from numerics.integrators import INTEGRATORS
    from numerics.purpose import DEPTH_FIT
    from verification.measure import exponents as E
    from verification.measure import observables as O

    return {"arrival_fraction": O.ARRIVAL_FRACTION,
            "readings": {k: list(v) for k, v in O.READINGS.items()},
            "fit_range": list(E.FIT_RANGE), "range_variants": [list(r) for r in E.RANGE_VARIANTS],
            "dt_factor": E.DT_FACTOR, "n_factor": E.N_FACTOR, "snapshots": DEPTH_FIT.snapshots,
            "deepest": DEPTH_FIT.deepest, "integrator": DEPTH_FIT.integrator,
            "dt_omega": {DEPTH_FIT.integrator:
                         INTEGRATORS[DEPTH_FIT.integrator].steps[DEPTH_FIT.name]}}


def exponent_formulas() -> dict:
    """The six exponents of each theory set as LaTeX, curves over p for Fig. 3, the headline
    (theory/headline.py) and the leading-pulse Derivation's steps as LaTeX."""
    import sympy as sp

    from theory.exponents import OBSERVABLE_EXPONENTS, SETS, numeric
    from theory.headline import to_json as headline_json
    from theory.leading_pulse import derivation as leading_pulse_derivation

    latex = {which: {k: sp.latex(v) for k, v in fn().items()} for which, fn in SETS.items()}
    ps = np.linspace(1.0, 6.0, THEORY_CURVE_POINTS)
    curves = {obs: {which: [float(numeric(obs, which)(float(q))) for q in ps] for which in SETS}
              for obs in OBSERVABLE_EXPONENTS}
    return {"latex": latex, "observable_exponents": dict(OBSERVABLE_EXPONENTS),
            "curve_p": ps.tolist(), "curves": curves, "headline": headline_json(),
            "leading_pulse_derivation": leading_pulse_derivation().to_json()}


def figure12_job(p: float, v_i: float, N: int) -> dict:
    """The Fig. 1 snapshots and Fig. 2 leading peaks of the harness's baseline run."""
    from numerics.plan import front_time
    from numerics.planner import make_plan
    from numerics.purpose import DEPTH_FIT
    from numerics.trajectory import simulate
    from verification.measure.exponents import depth_scene, reflection_times
    from verification.measure.observables import measure

    traj = simulate(make_plan(depth_scene(p, v_i, N), DEPTH_FIT))
    obs = measure(traj, reflection_times(traj))
    want = [front_time(traj.scene, f * N) for f in FIG1_DEPTHS]
    rows = sorted({int(np.argmin(np.abs(traj.snapshot_t - t))) for t in want})
    peaks = {name: dict(zip(("h", "value"), obs.series(name, "first"), strict=True))
             for name in ("A_max", "v_max")}
    from theory.exponents import numeric
    from verification.measure.front import phase_velocity_from_front

    front = phase_velocity_from_front(traj.snapshot_t, traj.snapshot_v,
                                      float(numeric("phase_velocity")(p)), N)
    return {"p": p, "v_i": v_i, "N": N, "grain": list(range(1, N + 1)), "front": front,
            "snapshot_t": traj.snapshot_t[rows], "snapshot_u": traj.snapshot_u[rows],
            "snapshot_v": traj.snapshot_v[rows], "peaks": peaks,
            "energy_drift_rel": traj.energy_drift_rel}


def front_job(ps, v_i: float, N: int) -> dict:
    """The phase-velocity law [HJK eq. 11] from the front's speed at each p of ``ps`` (one run
    of the paper's chain each, snapshots of the whole chain; verification/measure/front.py)."""
    from numerics.planner import make_plan
    from numerics.purpose import DEPTH_FIT
    from numerics.trajectory import simulate
    from theory.exponents import numeric
    from verification.measure.exponents import depth_scene
    from verification.measure.front import across_p, phase_velocity_from_front

    rows = []
    for p in ps:
        traj = simulate(make_plan(depth_scene(p, v_i, N), DEPTH_FIT))
        law = float(numeric("phase_velocity")(p))
        rows.append({"p": p, **phase_velocity_from_front(traj.snapshot_t, traj.snapshot_v,
                                                         law, N)} | {"theory": law})
    return {"v_i": v_i, "N": N, "rows": rows, "combined": across_p(rows)}


def window_job(N: int) -> dict:
    """The depth study's moving window against the full chain at N
    (verification/measure/window_check.py)."""
    from verification.measure.window_check import window_against_full

    return window_against_full(N)


def spectrum_job(ps, ladder) -> dict:
    """Continuum-limit error of the lowest mode against N (frequency and shape)."""
    from numerics.scene import Scene
    from numerics.spectrum import convergence

    out = {}
    for p in ps:
        fits = {q: convergence(Scene(p=p), ladder, quantity=q) for q in ("omega", "shape")}
        out[f"{p:g}"] = {"p": p, "ladder": list(ladder),
                         **{q: {"errors": list(f.errors), "order": f.order,
                                "constant": f.constant} for q, f in fits.items()}}
    return out


def hankel_job(ps, xs) -> dict:
    """Certified correct digits of every H^(1)_nu evaluator on the (p, x) grid."""
    from numerics.hankel_accuracy import accuracy_map, evaluators

    m = accuracy_map(ps, xs)
    m["nominal"] = {name: e.nominal_digits for name, e in evaluators().items()}
    return m


def precision_studies(cache: Cache, quick: bool) -> dict | None:
    """The work-precision document of verification/precision/document.py.

    The full study is used when ``granaudit precision`` has cached it; otherwise the quick
    study is run (after the sweep: its wall times need a quiet machine) and cached under the
    same key as ``granaudit precision --quick``.  A quick report runs none.
    """
    from verification.precision import document as precision

    hit = precision.cached_document(cache, quick_only=quick, repeat=precision.REPEAT)
    if hit is not None:
        return hit
    if quick:  # the tests' report: seconds, so only a study computed before
        return {"skipped": "quick report: the work-precision study is not run (none cached)"}
    doc, _ = cache.get_or_compute(
        precision.JOB, lambda: json_safe(precision.precision_document(True, precision.REPEAT)),
        refresh=True, quick=True, repeat=precision.REPEAT)  # cached_document found none
    return doc


def lammps_job() -> dict:
    """The LAMMPS cross-check of a small Hertzian chain (verification/measure/lammps_check.py), for
    the provenance: its largest differences and tolerances, or why it could not run."""
    from verification.measure.lammps_check import PROVENANCE_SCENE, provenance

    doc = provenance()
    doc["scene"] = {"p": PROVENANCE_SCENE.p, "v_i": PROVENANCE_SCENE.v_i, "N": PROVENANCE_SCENE.N}
    return doc
