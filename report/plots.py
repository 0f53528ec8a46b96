"""Plots for a notebook or a script (examples/audit.ipynb): granaudit's results as matplotlib
figures, shown inline where Jupyter runs them.

Each function draws one result as it is (a Trajectory, Observables with the `granaudit
exponents` document, a `granaudit depth` document) and returns the Figure; nothing is
computed here but the drawing, and nothing is written.  pyplot's backend is left as the
caller has it (report/figures.py, the report's files, selects Agg; this module does not).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from verification.measure.observables import READINGS, leading_peaks

OBSERVABLES = ("A_max", "v_max", "T_max", "N_lead")
LABELS = {"A_max": "A_max (displacement)", "v_max": "v_max (grain velocity)",
          "T_max": "T_max (period)", "N_lead": "N (wavelength)"}
LAWS = {"paper": "--", "lattice_dispersion": ":", "leading_pulse": "-."}


def _nearest(have: np.ndarray, want) -> list[int]:
    """Columns of ``have`` (recorded grains) nearest each grain of ``want``, once each."""
    return sorted({int(np.argmin(np.abs(have - g))) for g in want})


def plot_pulse(traj, grains=(10, 100, 1000)):
    """The leading pulse [HJK eq. 1]: grain velocity v(t) at the recorded grains nearest
    ``grains``, each with its leading peak (v_max at t_v_max) marked."""
    fig, ax = plt.subplots(figsize=(7, 3.2), layout="constrained")
    peaks = leading_peaks(traj)
    for j in _nearest(np.asarray(traj.grains), grains):
        t = traj.t[:, j] if traj.t.ndim == 2 else traj.t
        line, = ax.plot(t, traj.v[:, j], lw=0.9, label=f"grain {traj.grains[j]}")
        ax.plot(peaks[j]["t_v_max"], peaks[j]["v_max"], "o", ms=4, color=line.get_color())
    s = traj.scene
    ax.set(xlabel="time t (program units)", ylabel="grain velocity v",
           title=f"leading pulse, p = {s.p:g}, v_i = {s.v_i:g}, N = {s.N} (dots: v_max)")
    ax.legend(loc="upper right")
    return fig


def plot_power_laws(obs, exps: dict):
    """Each observable against depth h, log-log (the paper's Fig. 2): the baseline reading
    of ``obs`` (Observables of the same scene), the fit of ``exps`` (the `granaudit
    exponents` document) over its range, and the paper's slope through the fit's middle."""
    fig, axes = plt.subplots(2, 2, figsize=(7, 5.4), layout="constrained")
    for ax, name in zip(axes.flat, OBSERVABLES, strict=True):
        h, y = obs.series(name, READINGS[name][0])
        ax.loglog(h, y, "o", ms=3, mfc="none", label=f"simulation ({READINGS[name][0]})")
        o = exps["observables"][name]
        fit = o["fit"]
        hf = np.geomspace(fit["h_min"], fit["h_max"], 20)
        ax.loglog(hf, fit["prefactor"] * hf ** fit["exponent"], "-",
                  label=f"fit {o['exponent']:.4f} +- {math.hypot(o['stat_err'], o['sys_err']):.4f}")
        mid = math.sqrt(fit["h_min"] * fit["h_max"])
        ax.loglog(hf, fit["prefactor"] * mid ** fit["exponent"] * (hf / mid) ** o["theory"],
                  "k--", lw=0.8, label=f"paper {o['theory']:.4f}: {o['verdict']}")
        ax.set(title=LABELS[name], xlabel="depth h (grains)")
        ax.legend(fontsize=7)
    return fig


def plot_running_exponents(study: dict):
    """The depth study (`granaudit depth`): local exponents d ln X / d ln h against h with
    their errors, X_inf with its error at the right, and each theory's law as a line."""
    fig, axes = plt.subplots(2, 2, figsize=(7, 5.4), sharex=True, layout="constrained")
    for ax, name in zip(axes.flat, OBSERVABLES, strict=True):
        loc = study["local"][name]
        h = np.array([r["h"] for r in loc], dtype=float)
        ax.errorbar(h, [r["exponent"] for r in loc], yerr=[r["err"] for r in loc], fmt="o-",
                    ms=3, lw=0.8, capsize=2, label="local exponent")
        a = study["asymptotic"][name]
        if a["exponent"] is not None and math.isfinite(a["exponent"]):
            ax.axhspan(a["exponent"] - a["err"], a["exponent"] + a["err"], color="C1",
                       alpha=0.3, label=f"h -> oo: {a['exponent']:.4f} +- {a['err']:.4f}")
        for law, style in LAWS.items():
            ax.axhline(study["theory"][law][name], color="k", ls=style, lw=0.8,
                       label=law.replace("_", " "))
        ax.set_xscale("log")
        ax.set(title=LABELS[name], xlabel="depth h (grains)")
        ax.legend(fontsize=6)
    s = study["scene"]
    fig.suptitle(f"running exponents, p = {s['p']:g}, v_i = {s['v_i']:g}, N = {s['N']}")
    return fig
