"""What a run is for: the named purposes the planner understands (numerics/planner.py).

A Scene says what is asked; a purpose says what the run will be used for, and so how the
plan fills in what the scene leaves open (recorded grains, snapshots, the step).  Whatever
the scene gives explicitly wins.  The steps themselves live in the integrator registry
(numerics/integrators.py ``steps``, keyed by the purpose's name).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Run:
    """A plain run: the scene as asked, the integrator's registered step."""

    name: str = "run"


@dataclass(frozen=True)
class DepthFit:
    """Leading-pulse observables against depth, fitted over h in [shallowest_fraction N, N/2].

    Records grains geometrically down to ``deepest`` N (past every fit range, short
    of the wall), takes ``snapshots`` velocity snapshots geometric in time between the front's
    arrival at ``shallowest_fraction`` N (at least grain 2) and at ``deepest`` N, and
    steps at the integrator's "depth fit" step where it has one.
    """

    name: str = "depth fit"
    shallowest_fraction: float = 1 / 200  # of N: the shallowest fit range (measure/exponents)
    deepest: float = 0.8
    snapshots: int = 48
    integrator: str = "pefrl"  # 4th order symplectic, the cheapest at this accuracy here


@dataclass(frozen=True)
class WorkPrecisionPoint:
    """One point of a work-precision study: ``knob`` (dt omega_max, or dop853's rtol) on a
    common grid of ``K`` equal intervals up to the scene's t_end.

    A fixed step is shrunk to the largest one whose sample count is a multiple of K, so
    every run of a study is sampled at the same times as its reference.
    """

    knob: float
    K: int
    name: str = "work-precision point"


@dataclass(frozen=True)
class DepthStudy:
    """Leading-peak observables on a geometric grid of grains, deep into a long chain.

    Records grains ``shallowest_grain`` .. ``deepest`` N, each only while its pulse
    passes (numerics/front_window.py), and ``snapshots`` velocity snapshots of the leading
    part of the chain geometric in time; integrates only the window that follows the front
    at both ends where that is exact to far below the observables' accuracy.
    """

    name: str = "depth study"
    shallowest_grain: int = 10
    deepest: float = 0.5
    snapshots: int = 48
    integrator: str = "pefrl"


RUN = Run()
DEPTH_FIT = DepthFit()
DEPTH_STUDY = DepthStudy()
Purpose = Run | DepthFit | WorkPrecisionPoint | DepthStudy
