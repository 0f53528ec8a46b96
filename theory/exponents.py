"""Depth exponents of the signal, as sympy expressions in p taken from the derivation objects.

``paper_exponents()``: as the paper derives them — displacement [HJK eq. 10] and phase velocity
[HJK eq. 11] from the Bessel/Hankel chain, grain velocity and frequency [HJK eq. 15] [HJK eq. 16] by
solving the paper's two relations, period and wavelength [HJK eq. 17] [HJK eq. 18].
``lattice_dispersion_exponents()``: the auditor's alternative (theory/lattice_dispersion.py),
equal to the paper's for 1 <= p < 3 and different for p > 3.

``SETS`` is the one registry of theory sets (TheorySet: key, label, exponents, correction
exponent, and the spellings its key takes in JSON fields); ``numeric`` / ``lambdify_exponent``
turn an exponent into numbers through theory/bridge.py.  theory never imports numpy.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.bridge import to_numbers
from theory.claims import by_id
from theory.grain_velocity import frequency_relation, period_and_wavelength, solve_exponents
from theory.lattice_dispersion import exponents as _lattice
from theory.leading_pulse import correction_exponent as _leading_pulse_correction
from theory.leading_pulse import exponents as _leading_pulse
from theory.mode_chain import mode_chain

NAMES = ("displacement", "grain_velocity", "phase_velocity", "frequency", "period", "wavelength")

# harness observable -> exponent name (verification/ measures these on the simulated chain)
OBSERVABLE_EXPONENTS = {
    "A_max": "displacement",
    "v_max": "grain_velocity",
    "T_max": "period",
    "N_lead": "wavelength",
}


@lru_cache(maxsize=1)
def paper_exponents() -> dict[str, sp.Expr]:
    """The six depth exponents as the paper derives them [HJK eq. 10] [HJK eq. 11] [HJK eq. 15]
    [HJK eq. 16] [HJK eq. 17] [HJK eq. 18]."""
    chain = mode_chain()
    a_psi = chain.mode.amplitude_exponent
    vph = chain.phase.exponent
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
    return _lattice(chain.mode.amplitude_exponent, chain.phase.exponent)


@dataclass(frozen=True)
class TheorySet:
    """One set of depth exponents: its key, its label in prose, its exponents (calling the set
    gives them) and, where derived, the exponent w of its leading correction h^-w."""

    key: str
    label: str
    exponents: Callable[[], dict[str, sp.Expr]]
    correction: Callable[[object], sp.Expr] | None = None

    def __call__(self) -> dict[str, sp.Expr]:
        return self.exponents()

    @property
    def field(self) -> str:
        """The key as a JSON field name: "lattice_dispersion" (the depth study's tables)."""
        return self.key.replace("-", "_")

    @property
    def suffix(self) -> str:
        """The suffix of z and verdict fields in a fit's row: "" for the paper's set."""
        return "" if self.key == "paper" else "_" + self.field


SETS = {s.key: s for s in (
    TheorySet("paper", "paper", paper_exponents),
    TheorySet("lattice-dispersion", "lattice dispersion", lattice_dispersion_exponents),
    TheorySet("leading-pulse", "leading pulse", _leading_pulse,  # theory/leading_pulse.py
              _leading_pulse_correction),
)}
BY_FIELD = {s.field: s for s in SETS.values()}  # a JSON field name back to its set


def at(p: float) -> dict[str, dict[str, float]]:
    """{set key: {observable: exponent}} at one p: the one door from numbers into theory's
    exponents (through ``numeric``)."""
    return {key: {obs: float(numeric(obs, key)(p)) for obs in OBSERVABLE_EXPONENTS}
            for key in SETS}


def correction_at(p: float, key: str = "leading-pulse") -> float:
    """The correction exponent w of set ``key`` at p (0 where the correction is a logarithm)."""
    return float(SETS[key].correction(p))


def exponent(name: str, which: str = "paper") -> sp.Expr:
    """One exponent by name (``NAMES`` or an ``OBSERVABLE_EXPONENTS`` key)."""
    name = OBSERVABLE_EXPONENTS.get(name, name)
    if which not in SETS:
        raise ValueError(f"which must be one of {tuple(SETS)}, got {which!r}")
    table = SETS[which].exponents()
    if name not in table:
        raise ValueError(f"unknown exponent {name!r}; known: {NAMES + tuple(OBSERVABLE_EXPONENTS)}")
    return table[name]


def lambdify_exponent(expr: sp.Expr, modules="math"):
    """``callable(p)`` for a sympy expression in the single symbol p (sympy.lambdify)."""
    return to_numbers(expr, (M.p,), modules=modules)


def numeric(name_or_expr, which: str = "paper", modules="math"):
    """The bridge: an exponent name (or a sympy expression in p) -> ``callable(p)``."""
    expr = exponent(name_or_expr, which) if isinstance(name_or_expr, str) else name_or_expr
    return lambdify_exponent(expr, modules=modules)
