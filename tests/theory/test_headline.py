"""The headline (theory/headline.py): the leading-pulse laws against the paper's, delta(p)."""

import sympy as sp

from theory import model as M
from theory.headline import OBSERVABLES, headline, same_delta_below_3, to_json
from theory.verdict import Z_AGREE, Z_TENSION

p = M.p
# the difference as the issue states it, derived by hand: an anchor independent of the code
ISSUE_DELTA = (p - 1) * (p - 3) / (12 * p * (p + 1))


def test_delta_below_3_is_the_issues_formula_for_both_observables():
    for name in OBSERVABLES:
        below = headline()[name]["arms"][0]
        assert (below["lo"], below["hi"]) == (1, 3)
        assert sp.simplify(below["delta"] - ISSUE_DELTA) == 0
    assert same_delta_below_3()


def test_delta_vanishes_at_1_and_3_and_peaks_near_hertz():
    below = headline()["displacement"]["arms"][0]
    assert below["zeros"] == [1, 3]
    assert sp.simplify(below["at"] - (3 + 2 * sp.sqrt(6)) / 5) == 0
    assert abs(float(below["max"]) - 0.016837) < 1e-6  # (p-1)(p-3)/(12p(p+1)) at its minimum
    assert abs(float(below["precision"]) - float(below["max"]) / (Z_AGREE + Z_TENSION)) < 1e-15


def test_above_3_the_displacement_laws_coincide_and_the_velocity_laws_do_not():
    h = headline()
    assert h["displacement"]["arms"][1]["delta"] == 0
    above = h["grain_velocity"]["arms"][1]
    assert sp.simplify(above["delta"] + (p - 3) / (6 * p)) == 0
    assert float(above["max"]) == 1 / 12 and float(above["at"]) == 6


def test_json_carries_latex_and_numbers():
    doc = to_json()
    arm = doc["observables"]["grain_velocity"]["arms"][0]
    assert r"\frac" in arm["law"] and isinstance(arm["max"], float)
    assert doc["same_delta"] is True
