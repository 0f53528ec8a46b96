"""The moving window against the full chain (verification/measure/window_check.py)."""

import dataclasses

import pytest

from numerics.scene import Scene
from verification.measure import window_check as W
from verification.measure.observables import READINGS

SCENE = Scene(p=1.5, v_i=1e-3, N=3000, integrator="pefrl")


@pytest.fixture(scope="module")
def check():
    return W.window_against_full(3000, SCENE)


def test_the_window_changes_no_observable_and_cuts_the_work(check):
    assert set(check["by_observable"]) == set(READINGS)
    assert check["worst"] < 1e-10  # numerics/front_window.py's bound (issue 12)
    assert check["updates"]["window"] < check["updates"]["full"]


def _changed(monkeypatch, **front):
    real = W.make_plan

    def plan_of(scene, purpose):
        plan = real(scene, purpose)
        f = plan.front
        return dataclasses.replace(plan, front=dataclasses.replace(
            f, **{k: v(f) for k, v in front.items()}))
    monkeypatch.setattr(W, "make_plan", plan_of)
    return W.window_against_full(3000, SCENE)


def test_a_window_that_skips_moving_grains_ahead_is_caught(monkeypatch):
    """Grains ahead taken for at rest below 1e-5 of the impulse's scale (not 1e-30): the
    precursor is cut and the peaks move by ~3e-4 (measured): the check must see it."""
    out = _changed(monkeypatch, tol_u=lambda f: f.tol_u * 1e25, tol_v=lambda f: f.tol_v * 1e25)
    assert out["worst"] > 1e-6


def test_a_window_that_cuts_into_the_pulse_fails_in_words(monkeypatch):
    out = _changed(monkeypatch, w0=lambda f: 0.5, w_min=lambda f: 5.0)
    assert "left the integrated window" in out["failed"] and out["worst"] == float("inf")
