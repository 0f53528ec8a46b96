"""The leading pulse in closed form (theory/pulse_shape.py, numerics/closed_pulse.py) held
against the deep propagator (numerics/propagator.py) and, at p = 1, against the exact Bessel
solution of the uniform chain (numerics/linear.py's v_n = v_i nu J_nu(tau)/(tau/2), nu =
2h - 1, tau = 2 omega0 t, by DLMF 10.20.4 in numerics/bessel_uniform.py).  The quintic
dispersion's first-order change (theory's ``quintic correction``) is given beside: at p = 1 it
is the whole leading correction.

The closed form compared is its finite-depth form (D_h exact, the first grains' constant
included); the power laws C_A v_i h^X_A, C_v v_i h^X_v are given beside it, and the form with
its derived first-order corrections (``ClosedPulse.corrected``: the first grains' sigma omega^2
and the quintic dispersion), whose remainder falls faster than eps_h.  The derivation
states the form of the leading correction, relative ``kappa eps_h`` with eps_h = (omega_h/c_1)^2
and kappa of order one, not its coefficient: ``trend`` measures kappa and the power q of
|rel| ~ eps^q on several depths and says at which depth kappa eps_h reaches TARGET.  Per unit
impulse, linear limit, program units.
"""

from __future__ import annotations

import math

import mpmath as mp

from numerics.bessel_uniform import besselj_uniform
from numerics.closed_pulse import ClosedPulse, check_p
from numerics.deep_study import decade_pulses
from numerics.propagator import H_MAX, Propagator, check_input
from numerics.pulse_peaks import leading_peaks

H_DEFAULT = 1e12  # the depth
H_MIN = 1e4  # the validated depth: below, eps_h > 0.2 at p = 1.5 (the closed form is h -> oo)
TREND = (1e8, 1e10, 1e12)  # the closing note's depths
TARGET = 1e-3  # the relative agreement
BOUND = 1.0  # |rel| <= BOUND eps_h: "kappa of order one" (measured 0.04..0.12 at p <= 2.5)
KEYS = ("A_max", "v_max", "shape_ratio")


def check_depth(h) -> None:
    """h a finite number in [H_MIN, H_MAX] (one line, exit 2 at the command line)."""
    if not isinstance(h, (int, float)) or isinstance(h, bool) or not math.isfinite(h):
        raise ValueError(f"h must be a finite number, got {h!r}")
    if not H_MIN <= h <= H_MAX:
        raise ValueError(f"h = {h:g} is outside the validated depths [{H_MIN:g}, {H_MAX:.3g}] "
                         "(the closed form is an h -> oo statement; the deep propagator's range)")


def deep_peaks(p: float, depths) -> list[dict]:
    """The deep propagator's leading peaks at ``depths``, one node set per decade of depths
    (numerics/deep_study.decade_pulses, as every depth study reads them)."""
    depths = sorted(int(h) for h in depths)
    prop = Propagator.of(p, v_i=1.0, h0=None, h_max=float(depths[-1]))
    out = []
    for pulse in decade_pulses(prop, depths):
        h, pk = pulse.h, leading_peaks(pulse)
        out.append({"h": float(h), "A_max": pk.A_max, "v_max": pk.v_max,
                    "s_u_max": pk.s_u_max, "s_v_max": pk.s_v_max,
                    "shape_ratio": pk.A_max / (pk.v_max * (pk.s_u_max - pk.s_v_max)),
                    "err_A": pk.err_A, "err_v": pk.err_v})
    return out


def _rel(closed: dict, deep: dict) -> dict:
    return {k: closed[k] / deep[k] - 1.0 for k in KEYS}


def compare(p: float, h: float = H_DEFAULT, v_i: float = 1.0, closed: ClosedPulse | None = None,
            deep: dict | None = None) -> dict:
    """The issue's document: closed form (exponents, prefactors, shape ratio, its finite-depth
    peaks at h) beside the deep propagator at h, relative differences and the stated bound."""
    check_p(p)
    check_input(p, v_i)
    check_depth(h)
    cp = closed or ClosedPulse.of(p)
    at_h = cp.peaks(h, v_i)
    deep = deep or deep_peaks(p, [h])[0]
    deep_scaled = {k: deep[k] * (v_i if k in ("A_max", "v_max") else 1.0) for k in deep}
    rel = _rel(at_h, deep_scaled)
    corrected = cp.corrected(h, v_i)
    bound = BOUND * at_h["epsilon"]
    doc = {"p": p, "v_i": v_i, "X_A": cp.X_A, "X_v": cp.X_v, "C_A": cp.C_A, "C_v": cp.C_v,
           "shape_ratio": cp.shape_ratio, "applies": cp.applies,
           "closed_form": {"h": h, **{k: at_h[k] for k in ("A_max", "v_max", "s_u_max",
                                                         "s_v_max", "epsilon")},
                           "D_h": cp.dispersion(h), "beta": cp.beta, "C": cp.C,
                           "x_u": cp.x_u, "x_v": cp.x_v},
           "deep": {k: deep_scaled[k] for k in ("h", "A_max", "v_max", "shape_ratio",
                                                "s_u_max", "s_v_max")},
           "rel_diff": rel, "bound": bound,
           # with the derived first-order corrections (the first grains' sigma omega^2, the
           # quintic dispersion): what remains falls faster than eps_h
           "corrected": {k: v for k, v in corrected.items() if k != "terms"},
           "rel_diff_corrected": _rel(corrected, deep_scaled),
           # arrival times from the lattice's front, their difference in units of the width
           "arrival_diff": {k: (deep_scaled[k] - at_h[k]) / (3 * cp.dispersion(h)) ** (1 / 3)
                            for k in ("s_u_max", "s_v_max")},
           "within_bound": all(abs(x) <= bound for x in rel.values()),
           "within_target": all(abs(x) <= TARGET for x in rel.values()),
           "within_target_corrected": all(abs(x) <= TARGET for x in
                                          doc_rel_corrected(corrected, deep_scaled))}
    if cp.applies:
        doc["power_law"] = cp.power_law(h, v_i)
    return doc


def doc_rel_corrected(corrected: dict, deep: dict) -> list[float]:
    return list(_rel(corrected, deep).values())


def _power(rows: list[dict], key: str, k: str) -> float | None:
    """q in |rel| ~ eps^q from the two deepest rows (None at a sign change)."""
    a, b = rows[-2], rows[-1]
    if a[key][k] * b[key][k] <= 0:
        return None
    return math.log(abs(b[key][k] / a[key][k])) / math.log(b["epsilon"] / a["epsilon"])


def trend(p: float, depths=TREND) -> dict:
    """rel_diff at several depths, kappa = rel/eps_h, the fitted power q of |rel| ~ eps^q
    (two deepest depths), and the depth where kappa eps_h = TARGET (deepest kappa)."""
    cp = ClosedPulse.of(p)
    rows = []
    for deep in deep_peaks(p, depths):
        at_h = cp.peaks(deep["h"])
        rows.append({"h": deep["h"], "epsilon": at_h["epsilon"], "rel_diff": _rel(at_h, deep),
                     "rel_diff_corrected": _rel(cp.corrected(deep["h"]), deep)})
    out = {"p": p, "rows": rows, "kappa": {}, "q": {}, "h_target": {}, "corrected": {}}
    for k in KEYS:
        out["kappa"][k] = rows[-1]["rel_diff"][k] / rows[-1]["epsilon"]
        out["q"][k] = _power(rows, "rel_diff", k)
        out["h_target"][k] = target_depth(cp, abs(out["kappa"][k]))
        q = _power(rows, "rel_diff_corrected", k)
        kap = rows[-1]["rel_diff_corrected"][k] / rows[-1]["epsilon"] ** q if q else None
        out["corrected"][k] = {"q": q, "kappa": kap,
                               "h_target": target_depth(cp, abs(kap), q) if q else None}
    return out


def target_depth(cp: ClosedPulse, kappa: float, q: float = 1.0) -> float | None:
    """The depth where kappa eps_h^q = TARGET: eps = (c_1^3 D_h)^(-2/3) and 24 c_1^3 D_h =
    h^g/g + zeta(1 - g) (theory's large-h D_h); None where eps does not fall (p >= 3)."""
    if not cp.applies or not q > 0:
        return None
    eps = (TARGET / kappa) ** (1 / q)
    if eps >= 1:
        return H_MIN
    hg = cp.g * (24 * eps ** -1.5 - float(mp.zeta(1 - cp.g)))
    return hg ** (1 / cp.g)


def bessel_check(h: float) -> dict:
    """p = 1: v_max of the exact Bessel solution v = v_i nu J_nu(tau)/(tau/2) at grain h against
    the closed form's (the Airy limit), relative difference and eps_h."""
    cp = ClosedPulse.of(1.0)
    nu = 2 * int(h) - 1
    with mp.workdps(40):
        def v(tau):
            return float(nu * besselj_uniform(nu, tau) / (tau / 2))

        # the peak lies at tau = nu + 0.81 nu^(1/3) (Ai' zero 1.019 / 2^(1/3)): golden section
        # on the values (float: the maximum's value to ~1e-15 once the bracket is ~1e-7 wide)
        lo = mp.mpf(nu) + 0.3 * mp.mpf(nu) ** (mp.mpf(1) / 3)
        hi = mp.mpf(nu) + 1.3 * mp.mpf(nu) ** (mp.mpf(1) / 3)
        ratio = (mp.sqrt(5) - 1) / 2
        while hi - lo > 1e-9 * mp.mpf(nu) ** (mp.mpf(1) / 3):
            a, b = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
            if v(a) > v(b):
                hi = b
            else:
                lo = a
        exact = v((lo + hi) / 2)
    closed = cp.peaks(h)["v_max"]
    with_quintic = closed * (1.0 + cp.quintic(h)["v_max"])
    return {"h": h, "v_max_exact": exact, "v_max_closed": closed,
            "rel_diff": closed / exact - 1.0, "epsilon": cp.epsilon(h),
            "rel_diff_with_quintic": with_quintic / exact - 1.0}
