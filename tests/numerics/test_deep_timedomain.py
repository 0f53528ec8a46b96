"""The deep propagator against the time-domain chain [HJK eq. 1] (numerics/trajectory.simulate,
pefrl), which stays the reference: v_i -> 0 by extrapolation in v_i, dt -> 0 by Richardson.

The nonlinear chain's leading peaks per unit impulse differ from the linear ones by a term
linear in v_i (measured: relative 0.4 v_i at h = 10 for p = 3/2): 2 X(v) - X(2 v) removes it,
leaving O(v^2) ~ 1e-13.  pefrl is fourth order: X(dt/2) + (X(dt/2) - X(dt))/15.
"""

import dataclasses

import numpy as np
import pytest

from numerics.propagator import Propagator
from numerics.pulse_peaks import leading_peaks
from numerics.scene import Scene
from numerics.trajectory import simulate
from verification.measure.observables import crossing_time, first_peak, grain_series

RECORD = (10, 30, 100, 300, 1000)
V = 1e-7


def time_domain(p: float, v_i: float, dt_factor: float) -> list[dict]:
    """Per recorded grain: A_max, v_max (per unit v_i) and T_max (rise_1pct), in time."""
    scene = Scene(p=p, v_i=v_i, N=2400, integrator="pefrl", record=RECORD)
    from numerics.planner import make_plan

    plan = make_plan(scene)
    traj = simulate(make_plan(dataclasses.replace(scene, dt=plan.dt * dt_factor)))
    rows = []
    for j in range(len(RECORD)):
        t, u, v, a = grain_series(traj, j)
        pu, pv = first_peak(t, u, v), first_peak(t, v, a)
        stop = int(np.searchsorted(t, pu.t))
        rows.append(dict(A=pu.value / v_i, v=pv.value / v_i,
                         T=pu.t - crossing_time(t, u, 0.01 * pu.value, stop),
                         sample=float(t[1] - t[0])))
    return rows


def extrapolated(p: float) -> list[dict]:
    runs = {(v, f): time_domain(p, v, f) for v in (V, 2 * V) for f in (1.0, 0.5)}
    out = []
    for j in range(len(RECORD)):
        row = {}
        for key in ("A", "v"):
            rich = {v: runs[(v, 0.5)][j][key] + (runs[(v, 0.5)][j][key] - runs[(v, 1.0)][j][key])
                    / 15 for v in (V, 2 * V)}
            row[key] = 2 * rich[V] - rich[2 * V]
            row[key + "_dt"] = abs(runs[(V, 0.5)][j][key] - runs[(V, 1.0)][j][key])
        row["T"], row["sample"] = runs[(V, 0.5)][j]["T"], runs[(V, 0.5)][j]["sample"]
        out.append(row)
    return out


@pytest.mark.parametrize("p", [1.5, 4.0])
def test_against_the_time_domain_in_the_linear_limit(p):
    td = extrapolated(p)
    prop = Propagator.of(p, v_i=1.0)
    for h, ref in zip(RECORD, td, strict=True):
        pk = leading_peaks(prop.pulse(h))
        # the time domain's own dt error at this step is ~4e-9 (pefrl, dt and dt/2): after
        # Richardson and the v_i extrapolation the two agree to its roundoff, seen <= 5e-9
        assert abs(pk.A_max / ref["A"] - 1) < 2e-8, (p, h, pk.A_max, ref)
        assert abs(pk.v_max / ref["v"] - 1) < 2e-8, (p, h, pk.v_max, ref)
        # T_max: the time domain reads the 1% crossing linearly between samples
        assert abs(pk.T_max - ref["T"]) < ref["sample"], (p, h, pk.T_max, ref)
