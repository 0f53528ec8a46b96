"""Depth exponents of the signal, as sympy expressions in p taken from the derivation objects.

``paper_exponents()``: as the paper derives them — displacement [HJK eq. 10] and phase velocity
[HJK eq. 11] from the Bessel/Hankel chain, grain velocity and frequency [HJK eq. 15] [HJK eq. 16] by
solving the paper's two relations, period and wavelength [HJK eq. 17] [HJK eq. 18].
``lattice_dispersion_exponents()``: the auditor's alternative (theory/lattice_dispersion.py),
equal to the paper's for 1 <= p < 3 and different for p > 3.

``numeric`` / ``lambdify_exponent`` are the one bridge to numbers (sympy.lambdify; "math" by
default, numerics may pass ``modules="numpy"``).  theory never imports numpy.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.asymptotics import asymptotic_mode, phase_velocity
from theory.bessel import eq6_coefficients, match_bessel
from theory.claims import by_id
from theory.grain_velocity import frequency_relation, period_and_wavelength, solve_exponents
from theory.lattice_dispersion import exponents as _lattice
from theory.leading_pulse import exponents as _leading_pulse

NAMES = ("displacement", "grain_velocity", "phase_velocity", "frequency", "period", "wavelength")

# harness observable -> exponent name (verification/ measures these on the simulated chain)
OBSERVABLE_EXPONENTS = {
    "A_max": "displacement",
    "v_max": "grain_velocity",
    "T_max": "period",
    "N_lead": "wavelength",
}


@lru_cache(maxsize=1)
def mode_chain() -> dict:
    """The Bessel/Hankel chain from the model: values, asymptotic mode, phase velocity."""
    claims = by_id()
    values = match_bessel(eq6_coefficients(claims)).values
    mode = asymptotic_mode(values, claims["text:normal-mode"].asserted["frequency"])
    return {"values": values, "mode": mode, "phase": phase_velocity(mode.phase)}


@lru_cache(maxsize=1)
def paper_exponents() -> dict[str, sp.Expr]:
    """The six depth exponents as the paper derives them [HJK eq. 10] [HJK eq. 11] [HJK eq. 15]
    [HJK eq. 16] [HJK eq. 17] [HJK eq. 18]."""
    chain = mode_chain()
    a_psi = chain["mode"].amplitude_exponent
    vph = chain["phase"].exponent
    beta_rel = by_id()["text:beta-relation"].asserted["beta"]
    sol = solve_exponents(beta_rel, frequency_relation(a_psi)).solution
    derived = period_and_wavelength(a_psi, sol[M.beta], sol[M.alpha], vph)
    return {"displacement": a_psi, "grain_velocity": sol[M.beta], "phase_velocity": vph,
            "frequency": sol[M.alpha], "period": derived["T=1/omega"],
            "wavelength": derived["lambda"]}


@lru_cache(maxsize=1)
def lattice_dispersion_exponents() -> dict[str, sp.Expr]:
    """The auditor's exponents from lattice dispersion (Piecewise in p; see lattice_dispersion)."""
    chain = mode_chain()
    return _lattice(chain["mode"].amplitude_exponent, chain["phase"].exponent)


SETS = {"paper": paper_exponents, "lattice-dispersion": lattice_dispersion_exponents,
        "leading-pulse": _leading_pulse}  # theory/leading_pulse.py: the excited spectrum


def exponent(name: str, which: str = "paper") -> sp.Expr:
    """One exponent by name (``NAMES`` or an ``OBSERVABLE_EXPONENTS`` key)."""
    name = OBSERVABLE_EXPONENTS.get(name, name)
    if which not in SETS:
        raise ValueError(f"which must be one of {tuple(SETS)}, got {which!r}")
    table = SETS[which]()
    if name not in table:
        raise ValueError(f"unknown exponent {name!r}; known: {NAMES + tuple(OBSERVABLE_EXPONENTS)}")
    return table[name]


def lambdify_exponent(expr: sp.Expr, modules="math"):
    """``callable(p)`` for a sympy expression in the single symbol p (sympy.lambdify)."""
    expr = sp.sympify(expr)
    extra = expr.free_symbols - {M.p}
    if extra:
        raise ValueError(f"exponent depends on more than p: {sorted(map(str, extra))}")
    return sp.lambdify(M.p, expr, modules=modules)


def numeric(name_or_expr, which: str = "paper", modules="math"):
    """The bridge: an exponent name (or a sympy expression in p) -> ``callable(p)``."""
    expr = exponent(name_or_expr, which) if isinstance(name_or_expr, str) else name_or_expr
    return lambdify_exponent(expr, modules=modules)
