"""Plain-numpy twins of the compiled steppers in numerics/kernels.py (for the tests).

Same operations in the same order on the whole chain, no window: the compiled loops
must agree with these to roundoff.
"""

from __future__ import annotations

from numerics.chain import ContactLaw, accelerations
from numerics.integrators import Integrator


def splitting_steps(u, v, dt: float, steps: int, scheme: Integrator, law: ContactLaw):
    """Drift-kick composition [numerics/kernels.advance_splitting] on all grains."""
    u, v = u.copy(), v.copy()
    for _ in range(steps):
        for c, d in zip(scheme.drift, scheme.kick, strict=False):
            u = u + (c * dt) * v
            v = v + (d * dt) * accelerations(u, law)
        u = u + (scheme.drift[-1] * dt) * v
    return u, v


def gear_steps(u, r1, r2, r3, dt: float, steps: int, scheme: Integrator, law: ContactLaw):
    """4-value Gear predictor-corrector [numerics/kernels.advance_gear] on all grains."""
    c = scheme.corrector
    for _ in range(steps):
        u = u + r1 + r2 + r3
        r1 = r1 + 2.0 * r2 + 3.0 * r3
        r2 = r2 + 3.0 * r3
        d = 0.5 * dt * dt * accelerations(u, law) - r2
        u, r1, r2, r3 = u + c[0] * d, r1 + c[1] * d, r2 + c[2] * d, r3 + c[3] * d
    return u, r1 / dt
