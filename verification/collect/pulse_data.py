"""The report's leading-pulse data (issue 20): the closed form (theory/pulse_shape.py) against the
deep propagator at each p and depth (verification/measure/pulse.py), the deep pulse shapes at a
few depths scaled by the closed form's width and heights (the collapse figure), and the closed
form's Derivation as LaTeX.  A top-level job a worker process can run; report/pulse.py only
arranges what it returns."""

from __future__ import annotations

import numpy as np

PS = (1.0, 1.25, 1.5, 2.0, 2.5)  # the p
DEPTHS = (1e8, 1e10, 1e12)  # the closing note's depths
COLLAPSE_P = (1.5, 2.5)  # fast and slow convergence (eps_h at 1e12: 5e-4 and 0.3)
COLLAPSE_DEPTHS = (1e4, 1e6, 1e8, 1e12)
QUICK = dict(ps=(1.5,), depths=(1e6, 1e8), collapse_p=(1.5,), collapse_depths=(1e4, 1e6))
FULL = dict(ps=PS, depths=DEPTHS, collapse_p=COLLAPSE_P, collapse_depths=COLLAPSE_DEPTHS)
X_GRID = np.linspace(-7.0, 3.0, 101)  # x = -(s - offset)/(3 D_h)^(1/3): the front at x ~ 0


def _collapse(p: float, depths) -> dict:
    """u/U_h and v/V_h against x at each depth (U_h, V_h: the closed form's heights; x by its
    width from its front, the lattice's front plus the first grains' delay), beside A_beta(x)
    and A_{beta+1}(x)."""
    from numerics.closed_pulse import ClosedPulse
    from numerics.propagator import Propagator
    from numerics.pulse_peaks import leading_peaks

    cp = ClosedPulse.of(p)
    prop = Propagator.of(p, v_i=1.0, h0=None, h_max=max(depths))
    curves = []
    for h in depths:
        pulse = prop.pulse(int(h))
        leading_peaks(pulse)  # refines the nodes until the peaks are within their budget
        sc = cp.scales(float(h))
        s = sc["offset"] - X_GRID * sc["width"]
        curves.append({"h": float(h), "u": (pulse.series(s, 0) / sc["u"]).tolist(),
                       "v": (pulse.series(s, 1) / sc["v"]).tolist(),
                       "epsilon": cp.epsilon(float(h))})
    return {"p": p, "x": X_GRID.tolist(), "closed_u": cp.shape(X_GRID, 0),
            "closed_v": cp.shape(X_GRID, 1), "depths": curves}


def pulse_job(ps, depths, collapse_p, collapse_depths) -> dict:
    """The table (closed form's numbers, differences at each depth, kappa, the 1e-3 depth),
    the p = 1 Bessel check, the collapse curves and the Derivation."""
    from numerics.closed_pulse import ClosedPulse
    from theory.pulse_shape import derivation, formulas
    from verification.measure.pulse import TARGET, bessel_check, trend

    rows = []
    for p in ps:
        cp = ClosedPulse.of(p)
        rows.append({"p": p, "C_A": cp.C_A, "C_v": cp.C_v, "X_A": cp.X_A, "X_v": cp.X_v,
                     "shape_ratio": cp.shape_ratio, "trend": trend(p, depths)})
    return {"rows": rows, "target": TARGET, "depths": list(depths),
            "bessel": [bessel_check(h) for h in depths],
            "collapse": [_collapse(p, collapse_depths) for p in collapse_p],
            "derivation": derivation().to_json(), "formulas": formulas()}
