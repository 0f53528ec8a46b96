"""granaudit/testing.py: assert_exponent passes on the measured exponent, fails with the
numbers on a wrong formula, and reads the cache when warm (no simulation)."""

import pytest

import verification.runs.depth_studies as depth_module
from granaudit.testing import assert_exponent
from store.cache import Cache
from verification.decide.formula import ASYMPTOTIC_VI

N = 400  # the smallest chain with eight one-decade windows (seconds)


def test_wrong_formula_raises_with_measured_candidate_error_and_z(tmp_path):
    with pytest.raises(AssertionError) as info:
        assert_exponent("5", "A_max", p=1.5, N=N, cache=Cache(tmp_path))
    text = str(info.value)
    for word in ("measured", "candidate", "+-", "z =", "running exponent at h"):
        assert word in text, text


def test_measured_exponent_passes_and_warm_runs_no_simulation(tmp_path, monkeypatch):
    cache = Cache(tmp_path)
    doc = depth_module.cached_study(1.5, ASYMPTOTIC_VI, N, cache)
    x = doc["asymptotic"]["v_max"]["exponent"]

    def no_simulation(*args, **kwargs):
        raise AssertionError("a warm assert_exponent must not simulate")

    monkeypatch.setattr(depth_module, "study", no_simulation)
    out = assert_exponent(repr(x), "v_max", p=1.5, N=N, cache=cache)
    # the parser turns the decimal into a rational (sympy.nsimplify): z is roundoff only
    assert out["verdict"] == "agrees" and abs(out["worst"]["z"]) < 1e-9


def test_fits_at_a_chain_length(tmp_path):
    with pytest.raises(AssertionError, match="fit over h in"):
        assert_exponent("5", "T_max", p=1.5, depth=300, cache=Cache(tmp_path))


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"observable": "B_max"}, "observable must be one of"),
    ({"depth": "deep"}, "--depth must be asymptotic, paper or an integer"),
    ({"depth": "paper", "N": 8000}, "--N sets the depth studies' length"),
    ({"formula": "q", "N": N}, "found name 'q'"),
])
def test_bad_input_is_a_value_error(kwargs, match, tmp_path):
    args = {"formula": "1/p", "observable": "A_max", "p": 1.5} | kwargs
    with pytest.raises(ValueError, match=match):
        assert_exponent(**args, cache=Cache(tmp_path))
