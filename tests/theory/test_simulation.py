"""Fitted exponents against theory (text after [HJK eq. 19])."""

import sympy as sp

from theory.simulation import fit_request, half_unit, judge_numeric, z_score


def test_z_score_hertz():
    theory, z = z_score("T_max", sp.Rational("0.170"), sp.Rational("0.002"), sp.Rational(3, 2))
    assert theory == sp.Rational(1, 6)
    assert z == (sp.Rational("0.170") - theory) / sp.Rational("0.002")


def test_judge_numeric():
    req = fit_request({"observable": "A_max", "value": sp.Rational("-0.0835"),
                       "err": sp.Rational("0.0003"), "p": sp.Rational(3, 2),
                       "v_i": sp.Rational(1, 10)}, 2000)
    assert judge_numeric(req, {"value": -0.0836, "err": 0.0002})[0]
    assert not judge_numeric(req, {"value": -0.0900, "err": 0.0002})[0]


def test_half_unit():
    assert half_unit("-0.250") == sp.Rational(1, 2000)
