"""The leading pulse in closed form (theory/pulse_shape.py) as numbers, in the scene's program
units (numerics/scene.py), per unit impulse in the linear limit.

Every number comes from theory's expressions through theory/bridge.py; what is numerical here
is A_mu and its last zeros (numerics/fractional_airy.py) and the Hurwitz zeta of D_h (mpmath).
Two forms: the power laws ``A_max ~ C_A v_i h^X_A``, ``v_max ~ C_v v_i h^X_v`` (p < 3, D_h by
its growing part), and the finite-depth form with D_h exact (its constant zeta(s) included),
which is what the deep propagator is compared with; both have the same shape ratio.  For
p >= 3 D_h does not grow and the closed form has no prefactor (``applies`` is False).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from functools import lru_cache

import mpmath as mp

from numerics.fractional_airy import airy_mu, last_zero
from numerics.scene import Scene
from theory.bridge import to_numbers

P_MIN = 1.0


@lru_cache(maxsize=1)
def _forms() -> dict:
    from theory.pulse_shape import NUMERIC_ARGS, numeric_forms

    return {k: to_numbers(e, NUMERIC_ARGS, modules="mpmath") for k, e in numeric_forms().items()}


@dataclass(frozen=True)
class ClosedPulse:
    """The closed form at one p; ``x_u``, ``x_v`` are the Airy-variable positions of the first
    maxima of u and v, ``A_u`` = A_beta(x_u), ``A_v`` = A_{beta+1}(x_v)."""

    p: float
    beta: float
    C: float
    X_A: float
    X_v: float
    g: float
    x_u: float
    x_v: float
    A_u: float
    A_v: float
    shape_ratio: float
    C_A: float | None
    C_v: float | None
    c_1: float
    applies: bool
    eta: float
    m: float
    grav: float

    @classmethod
    def of(cls, p: float) -> ClosedPulse:
        check_p(p)
        scene = Scene(p=p)
        base = (p, scene.eta, scene.m, scene.g)
        f = _forms()
        beta = float(f["beta"](*base, 0, 0, 0, 0, 0, 0))
        xu, xv = last_zero(beta + 1), last_zero(beta + 2)
        au, av = airy_mu(beta, xu), airy_mu(beta + 1, xv)
        args = (*base, 0, 0, xu, xv, au, av)
        applies = float(f["g"](*args)) > 0
        pref = {k: float(f[k](*args)) if applies else None for k in ("C_A", "C_v")}
        return cls(p=p, beta=beta, C=float(f["C"](*args)), X_A=float(f["X_A"](*args)),
                   X_v=float(f["X_v"](*args)), g=float(f["g"](*args)), x_u=float(xu),
                   x_v=float(xv), A_u=float(au), A_v=float(av),
                   shape_ratio=float(f["shape_ratio"](*args)), c_1=float(f["c_1"](*args)),
                   applies=applies, eta=scene.eta, m=scene.m, grav=scene.g, **pref)

    def _args(self, h: float, D: float) -> tuple:
        return (self.p, self.eta, self.m, self.grav, h, D, self.x_u, self.x_v, self.A_u, self.A_v)

    def dispersion(self, h: float) -> float:
        """D_h = sum_{j<h} 1/(24 c_j^3) exactly (Hurwitz zeta, theory's closed form)."""
        return float(_forms()["D_exact"](*self._args(h, 0)))

    def epsilon(self, h: float) -> float:
        """(omega_h / c_1)^2, omega_h = D_h^(-1/3): the size of the leading correction."""
        return float(_forms()["epsilon"](*self._args(h, self.dispersion(h))))

    def peaks(self, h: float, v_i: float = 1.0) -> dict:
        """The finite-depth form at depth h: A_max, v_max, their times from the front and the
        shape ratio, D_h exact."""
        f, args = _forms(), self._args(h, self.dispersion(h))
        return {"h": h, "A_max": v_i * float(f["A_max"](*args)),
                "v_max": v_i * float(f["v_max"](*args)),
                "s_u_max": float(f["s_u"](*args)), "s_v_max": float(f["s_v"](*args)),
                "shape_ratio": self.shape_ratio, "epsilon": self.epsilon(h)}

    def quintic(self, h: float) -> dict:
        """The first-order relative change of A_max and v_max by the quintic dispersion
        (theory's ``quintic correction`` step): the true peaks ~ closed form x (1 + this)."""
        size = float(_forms()["quintic_size"](*self._args(h, self.dispersion(h))))
        b = self.beta
        return {"A_max": -size * float(airy_mu(b + 5, self.x_u)) / self.A_u,
                "v_max": -size * float(airy_mu(b + 6, self.x_v)) / self.A_v}

    def power_law(self, h: float, v_i: float = 1.0) -> dict:
        """``C_A v_i h^X_A`` and ``C_v v_i h^X_v`` (p < 3)."""
        if not self.applies:
            raise ValueError(f"p = {self.p:g} >= 3: D_h does not grow, no power-law prefactor")
        return {"A_max": v_i * self.C_A * h**self.X_A, "v_max": v_i * self.C_v * h**self.X_v}

    def shape(self, x, k: int = 0) -> list[float]:
        """A_{beta+k}(x) at the Airy variable x = -(s - offset)/(3 D_h)^(1/3), s from the
        lattice's front (``scales``): u (k = 0) and v (k = 1) in
        units of their closed-form scales (figure: the collapse of the deep pulses)."""
        return [float(airy_mu(self.beta + k, float(xi))) for xi in x]

    def scales(self, h: float) -> dict:
        """The width (3 D_h)^(1/3), the front offset and the heights that make u, v into
        A_beta, A_{beta+1}."""
        D = self.dispersion(h)
        f, args = _forms(), self._args(h, D)
        return {"width": (3 * D) ** (1 / 3), "offset": float(f["front_offset"](*args)),
                "u": float(f["A_max"](*args)) / self.A_u, "v": float(f["v_max"](*args)) / self.A_v}

    def to_dict(self) -> dict:
        return asdict(self)


def check_p(p) -> None:
    """p a finite number >= 1 (the linearized chain's stiffness grows with depth)."""
    if not isinstance(p, (int, float)) or isinstance(p, bool) or not math.isfinite(p):
        raise ValueError(f"p must be a finite number, got {p!r}")
    if p < P_MIN:
        raise ValueError(f"p must be >= {P_MIN:g} for the closed form, got p = {p:g}")


def mp_digits() -> int:
    """The working digits of mpmath outside the sums (informational)."""
    return mp.mp.dps
