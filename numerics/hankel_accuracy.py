"""Accuracy map of the H^(1)_nu evaluators against a certified Arb reference.

Each evaluator gets the same binary inputs (nu, x as doubles, nu = fl(1/(1+p))) so the map
measures the evaluator, not the rounding of its inputs.  The reference is an Arb ball with
>= ``REFERENCE_DIGITS`` certified digits (numerics/hankel_arb.py, via K, DLMF 10.27.8), and
the Arb J+iY route (DLMF 10.4.3) must overlap it.  An evaluator's digits at a point are

    floor(-log10((|f - ref_mid| + rad) / (|ref_mid| - rad))),

a lower bound on its correct significant digits (normwise), capped at its nominal precision;
NaN, inf or an exception count as 0 digits.  So no digit in the map is claimed without proof.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import mpmath as mp
import numpy as np
import scipy.special as sc

from numerics.hankel import hankel1_asymptotic
from numerics.hankel_arb import hankel1_certified, hankel1_via_jy

REFERENCE_DIGITS = 45


def _mpc(z) -> mp.mpc:
    """An acb midpoint as an mpc at the current mpmath precision."""
    return mp.mpc(z.real.mid().str(60, radius=False), z.imag.mid().str(60, radius=False))


@dataclass(frozen=True)
class Evaluator:
    """An H^(1)_nu(x) evaluator: a name, its nominal digits, and value(nu, x) -> complex."""

    name: str
    nominal_digits: int
    value: Callable


def _scipy(nu: float, x: float):
    return complex(sc.hankel1(nu, x))


def _mpmath(dps: int):
    def value(nu: float, x: float):
        with mp.workdps(dps):
            return mp.hankel1(mp.mpf(nu), mp.mpf(x))
    return value


def _arb_fixed(prec: int, route):
    """The midpoint of an Arb ball at a fixed precision, its radius ignored (a plain evaluator)."""
    import flint

    def value(nu: float, x: float):
        old = flint.ctx.prec
        try:
            flint.ctx.prec = prec
            z = route(nu, x)
            with mp.workdps(60):
                return _mpc(z)
        finally:
            flint.ctx.prec = old
    return value


def _asymptotic(terms: int):
    def value(nu: float, x: float):
        return hankel1_asymptotic(nu, x, terms, dps=40)
    return value


def evaluators() -> dict[str, Evaluator]:
    """The registry: scipy (AMOS, double), mpmath hankel1, Arb midpoints, [HJK eq. 8]."""
    from numerics.hankel_arb import hankel1_via_k

    regs = [
        Evaluator("scipy.hankel1", 16, _scipy),
        Evaluator("mpmath dps=15", 15, _mpmath(15)),
        Evaluator("mpmath dps=30", 30, _mpmath(30)),
        Evaluator("arb K 53-bit mid", 16, _arb_fixed(53, hankel1_via_k)),
        Evaluator("arb J+iY 53-bit mid", 16, _arb_fixed(53, hankel1_via_jy)),
        Evaluator("arb K 110-bit mid", 33, _arb_fixed(110, hankel1_via_k)),
        Evaluator("eq.8 leading (DLMF 10.17.5, 1 term)", 40, _asymptotic(1)),
        Evaluator("eq.8 + next term (2 terms)", 40, _asymptotic(2)),
    ]
    return {e.name: e for e in regs}


def reference(nu: float, x: float):
    """(mid as mpc, radius as mpf) of H^(1)_nu(x) certified to REFERENCE_DIGITS (two routes)."""
    ball = hankel1_certified(nu, x, REFERENCE_DIGITS)
    other = hankel1_certified(nu, x, REFERENCE_DIGITS, route=hankel1_via_jy)
    if not ball.value.overlaps(other.value):
        raise ArithmeticError(f"Arb K and J+iY routes disagree at nu={nu}, x={x}")
    with mp.workdps(60):
        rad = mp.mpf(ball.value.rad().str(10, radius=False))
        return _mpc(ball.value), rad


def correct_digits(approx, ref_mid, ref_rad, cap: int) -> int:
    """Certified lower bound on the correct significant digits of ``approx`` (module doc)."""
    with mp.workdps(60):
        try:
            a = mp.mpc(approx)
        except (TypeError, ValueError):
            return 0
        if not (mp.isfinite(a.real) and mp.isfinite(a.imag)):
            return 0
        err = abs(a - ref_mid) + ref_rad
        den = abs(ref_mid) - ref_rad
        if err == 0:
            return cap
        return int(max(0, min(cap, mp.floor(-mp.log10(err / den)))))


def accuracy_map(ps, xs, names=None) -> dict:
    """Correct digits of each evaluator on the grid nu = 1/(1+p) for p in ps, x in xs.

    Returns {"p": [...], "nu": [...], "x": [...], "digits": {name: int array (len(ps), len(xs))}}.
    """
    regs = evaluators()
    names = list(regs) if names is None else list(names)
    nus = [1.0 / (1.0 + float(p)) for p in ps]
    digits = {n: np.zeros((len(nus), len(xs)), dtype=int) for n in names}
    for i, nu in enumerate(nus):
        for j, x in enumerate(xs):
            mid, rad = reference(nu, float(x))
            for n in names:
                e = regs[n]
                try:
                    val = e.value(nu, float(x))
                except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError):
                    val = math.nan
                digits[n][i, j] = correct_digits(val, mid, rad, e.nominal_digits)
    return {"p": [float(p) for p in ps], "nu": nus, "x": [float(x) for x in xs],
            "digits": digits}
