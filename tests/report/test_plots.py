"""report/plots.py: the notebook's figures draw what the results hold (and only that)."""

import matplotlib
import numpy as np
import pytest

import granaudit as ga


@pytest.fixture(scope="module")
def traj():
    return ga.simulate(ga.Scene(p=1.5, v_i=0.1, N=200))


def test_pulse_draws_each_nearest_grain_with_its_leading_peak(traj):
    fig = ga.plot_pulse(traj, grains=(10, 100, 100, 150))
    ax = fig.axes[0]
    labels = [ln.get_label() for ln in ax.get_lines() if not ln.get_label().startswith("_")]
    nearest = sorted({int(traj.grains[np.argmin(np.abs(traj.grains - g))]) for g in (10, 100,
                                                                                       150)})
    assert labels == [f"grain {g}" for g in nearest]  # one line per grain, repeats merged
    dots = [ln for ln in ax.get_lines() if ln.get_marker() == "o"]
    peaks = {r["grain"]: r for r in ga.leading_peaks(traj)}
    for g, dot in zip(nearest, dots, strict=True):
        assert dot.get_xdata()[0] == peaks[g]["t_v_max"]
        assert dot.get_ydata()[0] == peaks[g]["v_max"]
    matplotlib.pyplot.close(fig)


def test_power_laws_and_running_exponents_draw_the_documents(traj):
    exps = ga.measure_exponents(ga.depth_scene(1.5, 0.1, N=200))
    fig = ga.plot_power_laws(ga.measure(traj, ga.reflection_times(traj)), exps)
    assert [ax.get_title() for ax in fig.axes][:2] == ["A_max (displacement)",
                                                       "v_max (grain velocity)"]
    for ax, (name, o) in zip(fig.axes, exps["observables"].items(), strict=True):
        fit = ax.get_lines()[1]  # after the simulation's points
        h, y = fit.get_xdata(), fit.get_ydata()
        slope = np.log(y[-1] / y[0]) / np.log(h[-1] / h[0])
        assert slope == pytest.approx(o["exponent"], rel=1e-9), name  # 1e-9: log roundoff
    matplotlib.pyplot.close(fig)
    study = ga.cached_study(1.5, 0.001, 400)
    fig = ga.plot_running_exponents(study)
    for ax, name in zip(fig.axes, ("A_max", "v_max", "T_max", "N_lead"), strict=True):
        laws = [ln for ln in ax.get_lines() if list(ln.get_xdata()) == [0, 1]]  # axhline's
        drawn = sorted(ln.get_ydata()[0] for ln in laws)
        assert drawn == sorted(study["theory"][law][name] for law in study["theory"])
    matplotlib.pyplot.close(fig)
