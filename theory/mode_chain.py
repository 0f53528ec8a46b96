"""The Bessel/Hankel stage of the paper, once: eq. 6 matched to Bessel's equation [HJK eq. 7],
its large-h mode [HJK eq. 9] and the phase velocity read from it [HJK eq. 11].

The exponent table (theory/exponents.py), the leading-pulse derivation and the Bessel-section
checks all start from this one chain of derivations.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from theory.asymptotics import asymptotic_mode, phase_velocity
from theory.bessel import eq6_coefficients, match_bessel
from theory.claims import by_id
from theory.derivation import Derivation


@dataclass(frozen=True)
class ModeChain:
    """``values`` (xi, gamma, theta, nu of [HJK eq. 8]), the asymptotic ``mode`` and ``phase``
    derivations."""

    values: dict
    mode: Derivation
    phase: Derivation


@lru_cache(maxsize=1)
def mode_chain() -> ModeChain:
    """The Bessel/Hankel chain from the model: values, asymptotic mode, phase velocity."""
    claims = by_id()
    values = match_bessel(eq6_coefficients(claims)).values
    mode = asymptotic_mode(values, claims["text:normal-mode"].asserted["frequency"])
    return ModeChain(values, mode, phase_velocity(mode.phase))
