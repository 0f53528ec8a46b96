"""The harness on one scene: errors, comparison with theory, and the paper's regime."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from theory.verdict import fit_verdict as verdict
from verification.measure.exponents import compare, depth_scene, measure_exponents
from verification.measure.observables import READINGS


@pytest.fixture(scope="module")
def small():
    return measure_exponents(depth_scene(1.5, 0.1, N=400))


def test_document_has_the_contract_fields(small):
    assert set(small) >= {"scene", "fit_range", "observables", "wall_s"}
    assert set(small["observables"]) == set(READINGS)
    for o in small["observables"].values():
        assert {"exponent", "stat_err", "sys_err", "theory", "z", "verdict"} <= set(o)
        assert o["stat_err"] > 0 and o["sys_err"] >= 0
        assert o["sys_err"] >= max(o["sys_breakdown"].values())


def test_z_and_verdict_are_computed_from_the_numbers():
    obs = {"A_max": dict(exponent=-0.095, stat_err=0.003, sys_err=0.004)}
    theory = {"A_max": {"paper": -0.08}}
    row = compare(obs, theory)["A_max"]
    assert math.isclose(row["z"], -0.015 / 0.005) and row["verdict"] == "tension"
    assert verdict(1.99) == "agrees" and verdict(-4.0) == "disagrees"
    assert verdict(math.nan) == "no-signal"


def test_leading_peaks_decay_and_pulse_widens(small):
    o = small["observables"]
    assert o["A_max"]["exponent"] < 0 and o["v_max"]["exponent"] < 0
    assert o["N_lead"]["exponent"] > 0 and o["T_max"]["exponent"] > 0


@settings(max_examples=3, deadline=None)
@given(st.floats(1.0, 1.75))
def test_theory_holds_where_the_harness_finds_it(p):
    """Paper: "a very nice fit ... up to p = 2".  Measured (granaudit sweep, weak impulse):
    all four laws within |z| < 3 for 1 <= p <= 1.75; beyond, A_max and v_max leave."""
    doc = measure_exponents(depth_scene(p, 1e-3, N=2000))
    for name, o in doc["observables"].items():
        assert abs(o["z"]) < 3.0, (p, name, o["exponent"], o["theory"], o["z"])


def test_exponents_are_bit_reproducible():
    a, b = (measure_exponents(depth_scene(2.0, 0.1, N=300)) for _ in range(2))
    for name in READINGS:
        ka, kb = a["observables"][name]["exponent"], b["observables"][name]["exponent"]
        assert np.array_equal(ka, kb)
