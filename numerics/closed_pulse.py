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

    def _terms(self, h: float) -> dict[int, float]:
        """{k: c_k}: the first-order corrections of the spectrum as (-i omega)^k terms, u ~
        A_beta(x) + sum_k c_k A_{beta+k}(x): k = 2 the first grains' (c_2 = sigma (3D)^(-2/3),
        from 1 - sigma omega^2), k = 5 the quintic dispersion's (c_5 = -E (3D)^(-5/3))."""
        f, args = _forms(), self._args(h, self.dispersion(h))
        return {2: float(f["top_size"](*args)), 5: -float(f["quintic_size"](*args))}

    def _shift(self, terms: dict, order: int, x: float) -> tuple[float, float]:
        """(relative change of the peak of A_order at its extremum x, shift of x), first order:
        the value by sum c_k A_{order+k}(x)/A_order(x), the position by the derivative's zero,
        sum c_k A_{order+k+1}(x)/A_{order+2}(x) (A' = -A_{mu+1})."""
        a = self.beta + order
        value = sum(c * float(airy_mu(a + k, x)) for k, c in terms.items()) / float(airy_mu(a, x))
        shift = sum(c * float(airy_mu(a + k + 1, x)) for k, c in terms.items()) / float(
            airy_mu(a + 2, x))
        return value, shift

    def quintic(self, h: float) -> dict:
        """The first-order relative change of A_max and v_max by the quintic dispersion
        (theory's ``quintic correction`` step): the true peaks ~ closed form x (1 + this)."""
        terms = {5: self._terms(h)[5]}
        return {"A_max": self._shift(terms, 0, self.x_u)[0],
                "v_max": self._shift(terms, 1, self.x_v)[0]}

    def corrected(self, h: float, v_i: float = 1.0) -> dict:
        """The finite-depth form with its derived first-order corrections (the first grains'
        sigma omega^2 and the quintic dispersion): peaks, their times and the shape ratio."""
        terms, base = self._terms(h), self.peaks(h, v_i)
        width = (3 * self.dispersion(h)) ** (1 / 3)
        du, xu = self._shift(terms, 0, self.x_u)
        dv, xv = self._shift(terms, 1, self.x_v)
        A, V = base["A_max"] * (1 + du), base["v_max"] * (1 + dv)
        su, sv = base["s_u_max"] - width * xu, base["s_v_max"] - width * xv
        return {"h": h, "A_max": A, "v_max": V, "s_u_max": su, "s_v_max": sv,
                "shape_ratio": A / (V * (su - sv)), "terms": terms}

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
