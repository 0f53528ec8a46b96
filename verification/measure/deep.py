"""The depth study of one p from the deep propagator (numerics/propagator.py): the leading
peaks of the linear chain [HJK eq. 3] on a geometric grid h = 10 .. h_max, their running
exponents and X_inf with freely fitted corrections (verification/measure/extrapolation.py),
against every theory set [HJK eq. 10] [HJK eq. 15] [HJK eq. 17] [HJK eq. 18].

The document has the time-domain study's shape (verification/measure/depth.py: scene, local,
asymptotic, theory, verdicts) so every reader of depth studies reads this one too, plus
``method``, ``h_max``, ``peaks`` and the correction exponent fitted beside theory's.  It is the
linear limit v_i -> 0 (peaks per unit impulse): the laws are decided there; what a finite
impulse adds is the time domain's to show.
"""

from __future__ import annotations

import math
import time

import numpy as np

from numerics.deep_study import (
    OBSERVABLES,
    DeepSeries,
    check_h_max,
    decade_pulses,
    deep_series,
)
from numerics.propagator import Propagator, check_input, matching_depth
from numerics.pulse_peaks import leading_peaks
from store.cache import json_safe
from verification.measure.depth import correction_exponent, theory_table, verdicts
from verification.measure.extrapolation import (
    EXPONENT_FLOOR,
    FIT_RANGE,
    correction_fit,
    running_exponents,
)
from verification.measure.fits import FitError, fit_power_law

METHOD = "deep"
H_MAX = 1e12  # the issue's depth: local exponents there to ~1e-5 from a propagator exact to 1e-6
FIT_DECADES = math.log10(FIT_RANGE[1] / FIT_RANGE[0])  # the correction fit's span: six decades
MIN_FIT_START = 100.0  # a shallower study fits from here (past the top's transient)


def fit_range(h_max: float) -> tuple[float, float]:
    """The deepest FIT_DECADES decades below h_max, starting no shallower than MIN_FIT_START."""
    return max(MIN_FIT_START, h_max / 10**FIT_DECADES), h_max


def analyse(series: DeepSeries, h_range=FIT_RANGE) -> dict:
    """{observable: {"local": [{h, exponent, err}], "asymptotic": CorrectionFit dict}}: the
    running exponents and X_inf with a free w (logarithmic variant at p = 3), JSON-able."""
    out = {}
    names = OBSERVABLES + (("N_lead",) if series.N_lead is not None else ())
    for name in names:
        if name == "N_lead":  # an integer count: its rounding is the error, 0.5 grain
            h, k, e = running_exponents(series.lobe_h, series.N_lead, 0.5 / series.N_lead)
        else:
            h, k, e = running_exponents(series.h, getattr(series, name), series.err[name])
        local = [{"h": float(a), "exponent": float(b), "err": float(math.hypot(c, EXPONENT_FLOOR))}
                 for a, b, c in zip(h, k, e, strict=True)]
        try:
            fit = correction_fit(h, k, h_range, logarithmic=series.p == 3.0,
                                 floor=EXPONENT_FLOOR).to_dict()
        except ValueError as exc:  # too few points in the range: its reason, never a number
            fit = {"x_inf": math.nan, "err": math.nan, "reason": str(exc)}
        out[name] = {"local": local, "asymptotic": fit}
    return out


def _local(name: str, rows: list[dict]) -> list[dict]:
    """The running exponents in the time-domain study's form: each centred difference spans
    its two neighbours on the grid (h_lo, h_hi)."""
    out = []
    for i, r in enumerate(rows):
        lo = rows[i - 1]["h"] if i else r["h"]
        hi = rows[i + 1]["h"] if i + 1 < len(rows) else r["h"]
        out.append({"observable": name, "h": r["h"], "h_lo": lo, "h_hi": hi,
                    "exponent": r["exponent"], "stat_err": r["err"], "sys_err": 0.0,
                    "err": r["err"]})
    return out


def _asymptotic(fit: dict, w_theory: float) -> dict:
    """X_inf in the time-domain study's form, with the fitted w beside theory's."""
    if "reason" in fit:
        return {"exponent": math.nan, "err": math.nan, "method": "none",
                "reason": fit["reason"]}
    lo, hi = fit["h_range"]
    method = (f"X_inf + C h^-w over h = {lo:.3g}..{hi:.3g}, w fitted freely: {fit['w']:.3g} "
              f"+- {fit['w_err']:.2g} (theory's leading-pulse w: {w_theory:.3g})")
    if fit.get("two_power"):
        two = fit["two_power"]
        method += (f"; with a second free power over h = {two['h_range'][0]:.3g}..: X_inf "
                   f"{two['x_inf']:.7g}, w = {two['w'][0]:.3g}, {two['w'][1]:.3g}")
    return {"exponent": fit["x_inf"], "err": fit["err"], "stat_err": fit["stat_err"],
            "sys_err": math.sqrt(max(fit["err"] ** 2 - fit["stat_err"] ** 2, 0.0)),
            "method": method, "w": fit["w"], "w_err": fit["w_err"], "w_theory": w_theory,
            "points": fit["points"], "shifts": fit["shifts"],
            "respects_trend": fit["respects_trend"], "log_fit": fit["log_fit"],
            "two_powers": fit["two_power"]}


def plan(p: float, h_max: float) -> dict:
    """What the deep study integrates and why (the time-domain study's ``plan`` field)."""
    h0 = matching_depth(p, h_max)
    return {"method": METHOD, "h_max": h_max, "matching_depth": h0, "reasons": [
        "deep propagator (numerics/propagator.py): the linear lattice of [HJK eq. 3] in the "
        "frequency domain, exact to the matching depth, the outgoing wave below it",
        f"matching depth h0 = {h0}: the pulse's deepest frequency resolves the grading there "
        "to the outgoing wave's accuracy (numerics/propagator.matching_depth)",
        "linear limit v_i -> 0: peaks per unit impulse; the impulse's own mark is the "
        "time domain's (granaudit depth --method time or auto)",
        f"grid h = 10 .. {h_max:.3g}, ten depths per decade; X_inf fitted over h = "
        f"{fit_range(h_max)[0]:.3g} .. {h_max:.3g} with w free"]}


def deep_study(p: float, h_max: float = H_MAX, progress=None) -> dict:
    """The `granaudit depth --method deep` document of one p (see module doc)."""
    check_input(p, 1.0)
    check_h_max(h_max)
    start = time.perf_counter()
    series = deep_series(p, h_max, progress=progress)
    analysed = analyse(series, fit_range(h_max))
    w = correction_exponent(p)
    local = {name: _local(name, a["local"]) for name, a in analysed.items()}
    asym = {name: _asymptotic(a["asymptotic"], w) for name, a in analysed.items()}
    theory = theory_table(p)
    return json_safe({
        "scene": {"p": p, "v_i": 0.0, "impulse": "linear limit v_i -> 0 (per unit impulse)",
                  "h_max": h_max, "N": None},
        "method": METHOD, "h_max": h_max, "plan": plan(p, h_max),
        "correction_exponent": {"w": w, "source": "theory/leading_pulse.py",
                                "fitted": {n: a.get("w") for n, a in asym.items()}},
        "local": local, "asymptotic": asym, "theory": theory,
        "verdicts": verdicts(asym, theory),
        "peaks": {name: [{"h": r["h"], "value": r["value"]} for r in rows]
                  for name, rows in series.to_dict()["peaks"].items()},
        "propagator_s": series.wall_s,
        "N_lead_failed": [{"h": h, "reason": why} for h, why in series.lobe_failed],
        "wall_s": time.perf_counter() - start,
    })


def deep_job(p: float, h_max: float) -> dict:
    """``deep_study`` for a grid runner (a top-level function: any executor can pickle it)."""
    return deep_study(p, h_max)


VALIDATED = ("A_max", "v_max")  # the peaks compared with the time domain, per unit impulse


def linear_peaks(p: float, depths) -> dict:
    """{A_max, v_max: array} of the linear chain per unit impulse at integer ``depths``."""
    depths = np.asarray(depths, dtype=np.int64)
    prop = Propagator.of(p, h0=None, h_max=float(depths.max()))
    peaks = [leading_peaks(pulse) for pulse in decade_pulses(prop, depths)]
    return {name: np.array([getattr(pk, name) for pk in peaks]) for name in VALIDATED}


MARK_FROM = 100.0  # the mark's form is fitted from here down (past the top's transient)


def mark_form(h, mark) -> dict:
    """The impulse's mark X(v_i)/(v_i X(0)) - 1 as C h^-w, w fitted freely over h >= MARK_FROM,
    and over the upper and lower halves of that range (a drifting w: not yet a power)."""
    h, mark = np.asarray(h, dtype=float), np.asarray(mark, dtype=float)
    sel = h >= MARK_FROM
    if not sel.any():
        return {"reason": f"no grain below h = {MARK_FROM:g}"}
    if not (np.all(mark[sel] > 0) or np.all(mark[sel] < 0)):
        return {"reason": "changes sign"}
    hs, ms = h[sel], np.abs(mark[sel])
    mid = math.sqrt(hs[0] * hs[-1])
    try:
        fits = [fit_power_law(hs, ms, lo, hi) for lo, hi in
                ((hs[0], hs[-1]), (hs[0], mid), (mid, hs[-1]))]
    except FitError as exc:
        return {"reason": str(exc)}
    whole = fits[0]
    return {"C": float(np.sign(mark[sel][-1]) * whole.prefactor), "w": -whole.exponent,
            "w_err": whole.stat_err, "w_halves": [-fits[1].exponent, -fits[2].exponent],
            "h_range": [float(hs[0]), float(hs[-1])], "points": whole.points}


MIN_GRAIN = 10  # grains compared from here down (the top's first grains are not a pulse)


def _grains(measured: dict, name: str, run: str = "base") -> tuple[np.ndarray, np.ndarray]:
    """(grains >= MIN_GRAIN, the observable there) of one run of a time-domain study."""
    h, x = measured["obs"][run].series(name, "first")
    h, x = np.asarray(h), np.asarray(x)
    keep = h >= MIN_GRAIN
    return h[keep].astype(np.int64), x[keep]


def _validated_series(measured: dict, order: int) -> dict:
    """{observable: (grains, x at dt, x extrapolated to dt -> 0)} of a time-domain study."""
    series = {}
    for name in VALIDATED:
        h, x = _grains(measured, name)
        h_half, x_half = _grains(measured, name, "dt")
        if list(h) != list(h_half):
            raise ValueError(f"{name}: the dt and dt/2 runs read different grains")
        series[name] = h, x, x_half + (x_half - x) / (2**order - 1)
    return series


def validation_grains(measured: dict) -> np.ndarray:
    """The grains ``validation`` reads the deep propagator at (for ``linear_peaks``)."""
    return np.unique(np.concatenate([_grains(measured, name)[0] for name in VALIDATED]))


def validation(p: float, v_i: float, measured: dict, linear=None) -> dict:
    """The time-domain study's peaks (``measured``: verification/measure/depth.observe) against
    the deep propagator's times v_i at the same grains: ``max_rel_diff`` per observable (the
    time domain's step error and the impulse's own nonlinear mark together) and
    ``max_rel_diff_dt0`` with the time domain extrapolated to dt -> 0 from dt and dt/2
    (Richardson at the integrator's order): what is left there is the impulse's mark, its
    value at each grain and its form (``mark_form``) in ``mark``.  ``linear``: (grains,
    linear_peaks there), computed once for studies that share their grains."""
    from numerics.integrators import INTEGRATORS

    order = INTEGRATORS[measured["plan"].integrator].order
    series = _validated_series(measured, order)
    if linear is None:  # one propagator run for every grain of both series
        grains = validation_grains(measured)
        linear = grains, linear_peaks(p, grains)
    grains, linear = linear
    out = {"v_i": v_i, "N": measured["scene"].N, "order": order, "max_rel_diff": {},
           "max_rel_diff_dt0": {}, "grains": {}, "mark": {}}
    h_all = []
    for name, (h, x, x0) in series.items():
        deep_x = linear[name][np.searchsorted(grains, h)] * v_i
        mark = x0 / deep_x - 1.0
        out["max_rel_diff"][name] = float(np.max(np.abs(x / deep_x - 1.0)))
        out["max_rel_diff_dt0"][name] = float(np.max(np.abs(mark)))
        out["grains"][name] = int(len(h))
        out["mark"][name] = {"h": h.tolist(), "value": mark.tolist(), "form": mark_form(h, mark)}
        h_all += list(h)
    out["h_checked"] = [int(min(h_all)), int(max(h_all))]
    return out

