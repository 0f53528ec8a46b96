"""numerics/fractional_airy.py: A_mu against Airy's function, its derivative and integral."""

import mpmath as mp
import pytest

from numerics.fractional_airy import airy_mu, last_zero

# DLMF Table 9.9.1: a_1, a'_1 (20 digits; made into mpf at 30 digits where used)
A1 = "-2.3381074104597670385"
A1P = "-1.0187929716474710890"


@pytest.mark.parametrize("x", [-7.5, -2.0, 0.0, 0.7, 3.0, 6.0])
def test_orders_zero_one_minus_one(x):
    with mp.workdps(30):
        assert abs(airy_mu(0, x) / mp.airyai(x) - 1) < 1e-20
        assert abs(airy_mu(1, x) / -mp.airyai(x, derivative=1) - 1) < 1e-20
        ref = mp.quad(mp.airyai, [x, x + 5, mp.inf])
        assert abs(airy_mu(-1, x) / ref - 1) < 1e-18  # quad's own accuracy at 30 digits


def test_derivative_lowers_the_order():
    """A_{mu+1} = -A_mu' at a fractional order."""
    with mp.workdps(30):
        mu = mp.mpf(-0.8)  # mu + 1 is then exactly the order of the right-hand side
        # central difference, step 1e-10: truncation ~1e-20, roundoff 1e-40/1e-10
        d = mp.diff(lambda y: airy_mu(mu, y, dps=40), 0.4, h=mp.mpf(10) ** -10)
        assert abs(-d / airy_mu(mu + 1, 0.4) - 1) < 1e-15


def test_two_precisions_agree():
    """Torture: one value at 30 and at 60 digits."""
    lo, hi = airy_mu(-0.9, -2.5, dps=30), airy_mu(-0.9, -2.5, dps=60)
    assert abs(lo / hi - 1) < 1e-25


def test_last_zeros_are_dlmf():
    with mp.workdps(30):
        assert abs(last_zero(0) - mp.mpf(A1)) < 1e-18
        assert abs(last_zero(1) - mp.mpf(A1P)) < 1e-18


@pytest.mark.parametrize("mu, x", [(-1.5, 0.0), (0.0, 40.0), (0.0, float("nan"))])
def test_bad_input(mu, x):
    with pytest.raises(ValueError):
        airy_mu(mu, x)
