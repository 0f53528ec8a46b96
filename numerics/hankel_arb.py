"""Rigorous balls for H^(1)_nu and the normal mode [HJK eq. 7] with python-flint (Arb).

Arb returns a midpoint and a radius that provably contains the true value, so the digits
it certifies are correct by construction.  Two independent Arb routes to H^(1)_nu(x), x > 0:

* through K: H^(1)_nu(x) = (2/(pi i)) e^{-i nu pi/2} K_nu(x e^{-i pi/2})  (DLMF 10.27.8);
* through J and Y: H^(1)_nu(x) = J_nu(x) + i Y_nu(x)  (DLMF 10.4.3).

Arb's radius grows where its algorithm cancels (its convergent series at x ~ 10..100 lose
up to ~x/ln10 digits), so ``hankel1_certified`` raises the precision until the relative
radius meets the request.  ``normal_mode_grid`` is the fast evaluator of the depth function
on a grid at a certified number of digits.  Requires python-flint (the ``test`` extra).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import flint
from flint import acb, arb

LOG2_10 = math.log2(10.0)
MAX_PREC = 20000  # bits; beyond this a request is refused rather than looped on


def _arb(value) -> arb:
    """An exact arb from a float or int, or a decimal/mpmath string rounded at current prec."""
    if isinstance(value, arb):
        return value
    if isinstance(value, (int, float)):
        return arb(value)  # binary floats are exact in arb
    return arb(str(value))


def hankel1_via_k(nu, x) -> acb:
    """H^(1)_nu(x) = (2/(pi i)) e^{-i nu pi/2} K_nu(-i x), x > 0 (DLMF 10.27.8), at ctx.prec."""
    nu, x = _arb(nu), _arb(x)
    k = acb(0, -x).bessel_k(acb(nu))
    return 2 / (acb.pi() * acb(0, 1)) * acb.exp_pi_i(-acb(nu) / 2) * k


def hankel1_via_jy(nu, x) -> acb:
    """H^(1)_nu(x) = J_nu(x) + i Y_nu(x), x > 0 (DLMF 10.4.3), at ctx.prec."""
    nu, x = _arb(nu), _arb(x)
    return acb(x.bessel_j(nu), x.bessel_y(nu))


def certified_digits(z: acb) -> float:
    """Significant digits the ball certifies (normwise): -log10 of its relative radius."""
    return z.rel_accuracy_bits() / LOG2_10


@dataclass(frozen=True)
class Ball:
    """A certified value: the Arb ball, the precision it needed, and its certified digits."""

    value: acb
    prec: int
    digits: float


def hankel1_certified(nu, x, digits: float = 30, route=hankel1_via_k) -> Ball:
    """H^(1)_nu(x) with at least ``digits`` certified significant digits (normwise).

    Starts at digits*log2(10) + 20 bits and adds the missing bits (plus 20) until the Arb
    radius is small enough; the flint context precision is restored afterwards.
    """
    want = digits * LOG2_10
    prec = int(want) + 20
    old = flint.ctx.prec
    try:
        while True:
            flint.ctx.prec = prec
            z = route(nu, x)
            got = z.rel_accuracy_bits()
            if got >= want:
                return Ball(z, prec, got / LOG2_10)
            if prec > MAX_PREC:
                raise ValueError(f"H1_{nu}({x}): {digits} digits need more than {MAX_PREC} bits")
            prec += int(want - max(got, 0)) + 20
    finally:
        flint.ctx.prec = old


def _series_loss(x: float) -> int:
    """Bits Arb's convergent series for K_nu(-ix) cancels at x ~ 10..55: ~1.45 x (measured).

    A first guess only (no correctness rests on it): it saves the retry in that range.
    """
    return int(1.5 * x) if 10.0 < x < 60.0 else 0


def _mode_constants(p, zeta, t, c1, a) -> tuple:
    """(xi, gamma, theta, nu as acb, (2/(pi i)) e^{-i nu pi/2} e^{-i omega t}) at ctx.prec."""
    p_ = _arb(p)
    xi = 1 / (2 * p_)
    gamma = arb(1) / 2 + xi
    nu = xi / gamma
    omega = _arb(c1) * _arb(a) ** (xi - arb(1) / 2) * _arb(zeta)
    factor = (2 / (acb.pi() * acb(0, 1)) * acb.exp_pi_i(-acb(nu) / 2)
              * acb(0, -omega * _arb(t)).exp())
    return xi, gamma, _arb(zeta) / gamma, acb(nu), factor


def normal_mode_grid(depths, zeta, p, digits: float = 30, t=0, c1=1, a=1) -> list[Ball]:
    """psi_zeta(h, t) = h^xi H^(1)_nu(theta h^gamma) e^{-i omega t} on a depth grid, certified.

    [HJK eq. 7] and the time factor before [HJK eq. 6], omega = c1 a^(1/(2p)-1/2) zeta;
    H^(1) through K (DLMF 10.27.8).  Inputs are taken exactly (floats are binary-exact in
    Arb); xi, gamma, nu, theta are balls computed from p (text after [HJK eq. 7]).  Each
    point is retried at a higher precision until its relative radius certifies ``digits``
    significant digits.
    """
    want = digits * LOG2_10
    base = int(want) + 20
    old = flint.ctx.prec
    constants = {}
    out = []
    try:
        x_scale = float(zeta) / (0.5 + 0.5 / float(p))
        gamma_f = 0.5 + 0.5 / float(p)
        for h in depths:
            prec = base + _series_loss(x_scale * float(h) ** gamma_f)
            while True:
                flint.ctx.prec = prec
                if prec not in constants:
                    constants[prec] = _mode_constants(p, zeta, t, c1, a)
                xi, gamma, theta, nu, factor = constants[prec]
                h_ = _arb(h)
                z = factor * acb(0, -theta * h_**gamma).bessel_k(nu) * h_**xi
                got = z.rel_accuracy_bits()
                if got >= want:
                    out.append(Ball(z, prec, got / LOG2_10))
                    break
                if prec > MAX_PREC:
                    raise ValueError(f"normal mode at h={h}: {digits} digits need > {MAX_PREC}"
                                     " bits")
                prec += int(want - max(got, 0)) + 20
    finally:
        flint.ctx.prec = old
    return out
