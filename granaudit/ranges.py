"""Command-line value lists shared by the subcommands: 'A:B:K' ranges and 'x,y,z' lists."""

from __future__ import annotations

import math

import numpy as np


def _number(text: str, what: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{what}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise ValueError(f"{what}: {text!r} is not finite")
    return value


def p_range(text: str, what: str = "--p") -> tuple[float, ...]:
    """'A:B:K' -> K values from A to B evenly (K >= 1; K = 1 gives A), or one value 'A'."""
    parts = text.split(":")
    if len(parts) == 1:
        return (_number(parts[0], what),)
    if len(parts) != 3:
        raise ValueError(f"{what} must be A:B:K or one number, got {text!r}")
    a, b = _number(parts[0], what), _number(parts[1], what)
    try:
        k = int(parts[2])
    except ValueError:
        raise ValueError(f"{what}: count {parts[2]!r} is not an integer") from None
    if not 1 <= k <= 1000:
        raise ValueError(f"{what}: count must be in 1..1000, got {k}")
    return tuple(float(x) for x in np.linspace(a, b, k)) if k > 1 else (a,)


def value_list(text: str, what: str) -> tuple[float, ...]:
    """'1e-3,0.1' -> (0.001, 0.1)."""
    values = tuple(_number(x, what) for x in text.split(",") if x.strip())
    if not values:
        raise ValueError(f"{what} must list at least one number")
    return values
