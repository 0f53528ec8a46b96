"""The combined test across p (verification/decide/combined.py)."""

import math

from verification.decide.combined import combined, one_per_p, separating


def _row(p, obs, x, err, paper, lp):
    return {"p": p, "observable": obs, "exponent": x, "err": err,
            "theory": {"paper": paper, "leading_pulse": lp},
            "z": {"paper": (x - paper) / err, "leading_pulse": (x - lp) / err}}


ROWS = [_row(1.0, "A_max", 0.0, 0.01, 0.0, 0.0),  # the laws coincide: not separating
        _row(2.0, "A_max", -0.10, 0.005, -0.125, -0.1),
        _row(2.0, "v_max", -0.21, 0.01, -0.208, -0.222),
        _row(4.0, "v_max", -0.19, 0.01, -0.146, -0.1875)]


def test_only_separating_points_count():
    assert [(r["p"], r["observable"]) for r in separating(ROWS, "paper", "leading_pulse")] == [
        (2.0, "A_max"), (2.0, "v_max"), (4.0, "v_max")]


def test_one_point_per_p_the_most_separating():
    per_p = one_per_p(separating(ROWS, "paper", "leading_pulse"), "paper", "leading_pulse")
    assert sorted((r["p"], r["observable"]) for r in per_p) == [(2.0, "A_max"), (4.0, "v_max")]


def test_chi_square_rejects_the_wrong_law_and_keeps_the_right_one():
    out = combined(ROWS)
    assert out["all"]["paper"]["upper"] < 1e-6  # z = 5, -0.2, -4.4
    assert out["all"]["leading_pulse"]["upper"] > 0.05
    assert out["independent"]["paper"]["points"] == 2
    tails = out["all"]["leading_pulse"]
    assert math.isclose(tails["upper"] + tails["lower"], 1.0)
    assert math.isclose(tails["spread"], math.sqrt(2 * tails["points"]))  # chi^2's sd, dof n
