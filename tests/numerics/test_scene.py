"""Scene: the paper's defaults and one clear error for every bad field."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from numerics.scene import P_RANGE, Scene


def test_defaults_are_the_papers_program_units():
    s = Scene()
    # text before [HJK eq. 19]: g = 1, m = 1, diameter 100, b = 5657, N = 2000, v_i = 0.1
    assert (s.g, s.m, s.diameter, s.b, s.N, s.v_i, s.p) == (1.0, 1.0, 100.0, 5657.0, 2000, 0.1, 1.5)
    assert s.eta == (1 + 1.5) * 5657.0


BAD = [
    ("p", 0.0), ("p", -1.0), ("p", math.nan), ("p", math.inf), ("p", 0.01), ("p", 1e152),
    ("v_i", 1e300), ("b", 0.0), ("m", -1.0),
    ("g", math.nan), ("diameter", 0.0), ("N", 1), ("N", 2.5), ("N", True), ("v_i", math.nan),
    ("v_i", math.inf), ("dt", -1e-3), ("dt", 0.0), ("dt", math.nan), ("t_end", -1.0),
    ("integrator", "rk4-nope"), ("record", (0,)), ("record", (5, 3)), ("record", (3, 3)),
    ("record", (2001,)), ("record", ()), ("snapshots", (-1.0,)), ("snapshots", (math.nan,)),
    ("bottom", "free"), ("p", "1.5"),
]


@pytest.mark.parametrize(("field", "value"), BAD)
def test_bad_field_is_one_clear_value_error(field, value):
    with pytest.raises(ValueError) as info:
        Scene(**{field: value})
    message = str(info.value)
    assert "\n" not in message and field.split("_")[0] in message


@given(st.floats(allow_nan=True, allow_infinity=True))
def test_p_is_accepted_exactly_inside_the_supported_range(p):
    """p <= 0 is meaningless; p = 0.0078 or 1e152 overflowed eta^(1/p) (found by
    tests/granaudit/test_reliability.py), so the range is bounded: P_RANGE."""
    if P_RANGE[0] <= p <= P_RANGE[1]:
        assert Scene(p=p, N=2).p == p
    else:
        with pytest.raises(ValueError):
            Scene(p=p, N=2)


@pytest.mark.parametrize(("changes", "word"), [
    ({"g": -1.0}, "g must be"), ({"g": -1e-300}, "g must be"), ({"g": math.inf}, "g must be"),
    ({"g": "0"}, "g must be"), ({"g": 0.0, "p": 0.7}, "p >= 1"),
    ({"g": 0.0, "v_i": -0.1}, "v_i > 0"), ({"g": 0.0, "v_i": 0.0}, "v_i > 0"),
])
def test_gravity_is_refused_below_zero_and_g_zero_needs_a_push(changes, word):
    """g = 0 (the horizontal chain) is a scene; g < 0, or g = 0 without a wave to launch
    (a pull, no push) or with an infinitely stiff touching contact (p < 1), is not."""
    with pytest.raises(ValueError, match=word) as info:
        Scene(N=10, **changes)
    assert "\n" not in str(info.value)


def test_the_horizontal_chain_is_a_scene():
    assert Scene(g=0.0, N=10).g == 0.0 and Scene(g=0, p=1.0, N=10).p == 1.0
