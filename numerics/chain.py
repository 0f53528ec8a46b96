"""The discrete chain of [HJK eq. 1] in coordinates relative to its static equilibrium.

State: ``u_n = z_n - z_n^eq`` and ``v_n = du_n/dt`` for grains n = 1..N (indexing in
numerics/scene.py).  Contact n (below grain n) has overlap
``delta_n = delta0_n + e_n`` with ``e_n = u_n - u_{n+1}`` (``u_{N+1} = 0``, the wall), and
pushes, never pulls: ``F_n = eta max(delta_n, 0)^p`` [HJK eq. 1].  Gravity cancels
exactly against the static loads ``F0_n = n m g`` [HJK eq. 19], so with

    q_n = (F_n - F0_n)/m = n g f(e_n / delta0_n),    f(r) = max(1 + r, 0)^p - 1,

the equation of motion is ``du_n/dt^2 = q_{n-1} - q_n`` (``q_0 = 0``, free top).  f is
evaluated without cancellation (series for small r), so a 1e-9 impulse is as accurate
as a 1e-1 one.  This module is the plain-numpy reference; numerics/kernels.py is the
compiled twin that the tests hold to it.

At g = 0 (no precompression, the horizontal chain) delta0_n = 0 and the relative strain
degenerates; the absolute-overlap model takes over: u_n is the displacement from the
touching position, every contact starts at delta_n = 0, and ``q_n = (eta/m) max(e_n, 0)^p``
[HJK eq. 1] (ContactLaw kind ABSOLUTE: load = eta/m, delta0 = 1, the series unused).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from numerics.scene import Scene

SERIES_TERMS = 9  # Taylor terms of f(r), unrolled in numerics/kernels.series
SERIES_TAIL = 1e-17  # first omitted term / leading term inside the radius: below roundoff
SERIES_RADIUS_MAX = 1.0 / 16  # beyond this the closed form is cheap enough and exact
GENERAL, HERTZ, ABSOLUTE = 0, 1, 2  # ContactLaw.kind


def static_overlap(scene: Scene) -> np.ndarray:
    """delta0_n = (n m g / eta)^(1/p), n = 1..N: the equilibrium [HJK eq. 19]."""
    n = np.arange(1, scene.N + 1, dtype=float)
    return (n * scene.m * scene.g / scene.eta) ** (1.0 / scene.p)


def contact_stiffness(scene: Scene) -> np.ndarray:
    """mu_n = dF/ddelta at delta0_n = p eta delta0_n^(p-1) = p n m g / delta0_n, n = 1..N.

    The linearized force constants of [HJK eq. 3], here attached to contact n below
    grain n (the paper attaches mu_n to the bond above grain n).
    """
    if scene.g == 0:
        raise ValueError("g = 0 has no static stiffness: every contact starts just touching")
    n = np.arange(1, scene.N + 1, dtype=float)
    return scene.p * n * scene.m * scene.g / static_overlap(scene)


@dataclass(frozen=True)
class ContactLaw:
    """Everything the force loop needs, as arrays (shared by numpy and numba code)."""

    p: float
    # GENERAL: general p (series + expm1/log1p), HERTZ: p = 3/2 (one sqrt, exact),
    # ABSOLUTE: g = 0, r is the absolute overlap and f(r) = max(r, 0)^p
    kind: int
    load: np.ndarray  # n g, n = 1..N (static load per unit mass); ABSOLUTE: eta/m
    inv_delta0: np.ndarray  # 1 / delta0_n (ABSOLUTE: 1)
    delta0: np.ndarray
    coef: np.ndarray  # binomial(p, j), j = 1..SERIES_TERMS
    pcoef: np.ndarray  # binomial(p, j)/(j + 1): the series of the contact potential
    radius: float  # series used for |r| < radius
    m: float

    @classmethod
    def of(cls, scene: Scene) -> ContactLaw:
        p = float(scene.p)
        coef = binomials(p, SERIES_TERMS + 1)
        if scene.g == 0:
            return cls.absolute(scene, coef)
        delta0 = static_overlap(scene)
        return cls(
            p=p,
            kind=1 if p == 1.5 else 0,
            load=np.arange(1, scene.N + 1, dtype=float) * scene.g,
            inv_delta0=1.0 / delta0,
            delta0=delta0,
            coef=coef[:-1],
            pcoef=coef[:-1] / np.arange(2, SERIES_TERMS + 2),
            radius=series_radius(p, coef[-1]),
            m=float(scene.m),
        )

    @classmethod
    def absolute(cls, scene: Scene, coef: np.ndarray) -> ContactLaw:
        """g = 0: q_n = (eta/m) max(e_n, 0)^p on the absolute overlap e_n [HJK eq. 1];
        radius 0 sends every contact to the closed form (the series is never used)."""
        ones = np.ones(scene.N)
        return cls(p=float(scene.p), kind=ABSOLUTE, load=ones * (scene.eta / scene.m),
                   inv_delta0=ones, delta0=ones, coef=coef[:-1],
                   pcoef=coef[:-1] / np.arange(2, SERIES_TERMS + 2), radius=0.0,
                   m=float(scene.m))

    def linearized(self) -> ContactLaw:
        """The linearized force of [HJK eq. 3], f(r) = p r: the series cut after its first
        term and used at every strain (contacts never open in this model)."""
        coef = np.zeros_like(self.coef)
        coef[0] = self.coef[0]
        pcoef = np.zeros_like(self.pcoef)
        pcoef[0] = self.pcoef[0]
        return dataclasses.replace(self, coef=coef, pcoef=pcoef, radius=math.inf)


def binomials(p: float, count: int) -> np.ndarray:
    """binomial(p, j) for j = 1..count: the Taylor coefficients of (1 + r)^p - 1."""
    out = np.empty(count)
    c = 1.0
    for j in range(1, count + 1):
        c *= (p - (j - 1)) / j
        out[j - 1] = c
    return out


def series_radius(p: float, first_omitted: float) -> float:
    """Largest |r| at which the first omitted term is SERIES_TAIL of the leading one.

    For integer p <= SERIES_TERMS the series is the exact polynomial: radius 1, the
    contact-opening point r = -1 (the closed form handles |r| >= 1).
    """
    if first_omitted == 0.0:
        return 1.0
    radius = (SERIES_TAIL * abs(p) / abs(first_omitted)) ** (1.0 / SERIES_TERMS)
    return min(radius, SERIES_RADIUS_MAX)


def _horner(r: np.ndarray, coef: np.ndarray) -> np.ndarray:
    """sum_j coef[j-1] r^j, in the operation order of numerics/kernels.series."""
    acc = np.zeros_like(r)
    for c in coef[::-1]:
        acc = (acc + c) * r
    return acc


def relative_force(r: np.ndarray, law: ContactLaw) -> np.ndarray:
    """f(r) = max(1 + r, 0)^p - 1 without cancellation (the force law of [HJK eq. 1])."""
    r = np.asarray(r, dtype=float)
    if law.kind == ABSOLUTE:  # g = 0: the absolute overlap pushes, never pulls
        return np.maximum(r, 0.0) ** law.p
    x = np.maximum(r, -1.0)
    # overflow gives inf, the true value beyond double range: the plan reads it as "beyond
    # any bound", a run as a failure (numerics/trajectory.py's health check)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        if law.kind == HERTZ:  # p = 3/2: (1+r)^(3/2) - 1 = r (2 + r + s)/(1 + s), s = sqrt(1+r)
            s = np.sqrt(1.0 + x)
            closed = x * (2.0 + x + s) / (1.0 + s)
        else:
            closed = np.expm1(law.p * np.log1p(x))
    out = np.where(np.abs(r) < law.radius, _horner(r, law.coef), closed)
    return np.where(r > -1.0, out, -1.0)


def relative_potential(r: np.ndarray, law: ContactLaw) -> np.ndarray:
    """g(r) = integral_0^r f: the contact energy above its tangent, per n m g delta0_n
    (ABSOLUTE: max(r, 0)^(p+1)/(p+1), the energy eta delta^(p+1)/(p+1) per eta)."""
    r = np.asarray(r, dtype=float)
    p = law.p
    if law.kind == ABSOLUTE:
        return np.maximum(r, 0.0) ** (p + 1) / (p + 1)
    series = r * _horner(r, law.pcoef)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):  # inf: as above
        closed = np.expm1((p + 1) * np.log1p(np.maximum(r, -1.0))) / (p + 1) - r
    out = np.where(np.abs(r) < law.radius, series, closed)
    return np.where(r > -1.0, out, -1.0 / (p + 1) - r)


def strains(u: np.ndarray) -> np.ndarray:
    """e_n = u_n - u_{n+1}, n = 1..N, with the wall u_{N+1} = 0."""
    return u - np.append(u[1:], 0.0)


def accelerations(u: np.ndarray, law: ContactLaw) -> np.ndarray:
    """d^2 u_n/dt^2 = q_{n-1} - q_n, q_n = n g f(e_n/delta0_n), q_0 = 0 [HJK eq. 1]."""
    q = law.load * relative_force(strains(u) * law.inv_delta0, law)
    return np.concatenate(([0.0], q[:-1])) - q


def energy(u: np.ndarray, v: np.ndarray, law: ContactLaw) -> float:
    """Total energy above the static equilibrium: kinetic + contact + gravity [HJK eq. 1].

    Gravity's linear term cancels the contacts' tangent term exactly, leaving
    sum m v^2/2 + sum n m g delta0_n g(e_n/delta0_n); at g = 0 (ABSOLUTE)
    sum m v^2/2 + sum eta max(e_n, 0)^(p+1)/(p+1).
    """
    r = strains(u) * law.inv_delta0
    kinetic = 0.5 * law.m * float(np.dot(v, v))
    contact = law.m * float(np.dot(law.load * law.delta0, relative_potential(r, law)))
    return kinetic + contact
