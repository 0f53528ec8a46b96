"""The outgoing wave of the graded lattice [HJK eq. 3] below a matching depth: the log-ratio
L(n) = ln(U_{n+1}/U_n) of theory/lattice_wkb.py, in the frame that moves with the front.

What the propagator sums is the excess over the front's own phase,

    f(n) = L(n) - i omega / c(n) = 2 i (asin x - x) + sum_{j=1..order} n^-j g_j(x, a),

x = omega/(2 c(n)), c(n)^2 = k(n)/m, k(n) = K n^a the contact stiffness of numerics/chain.py
as a smooth function of n (a = 1 - 1/p).  Deep in the chain |x| is 1e-3..1e-6 and both the
dispersion term and the gradient terms are small differences of O(x) quantities, so for
|x| < SERIES_RADIUS they are evaluated from their Laurent series in x: asin by its Taylor
series (DLMF 4.24.1), the g_j by coefficients read off a circle |x| = CIRCLE with the FFT
(Cauchy's formula; the g_j are analytic for 0 < |x| < 1, branch points at x = +-1).

Sums over grains use Euler-Maclaurin with the half-grain shift (DLMF 2.10.1):
sum_{j=a}^{b-1} f(j) = int_{a-1/2}^{b-1/2} f dn - [f'(b-1/2) - f'(a-1/2)]/24 + ...;
the derivative term is below 1e-12 for a >= 1e3 (|f'| <= |x|^3/n + 1/n^2) and is left out.
The integral runs in ln n by Gauss-Legendre per decade (the summand is a sum of powers of n).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

CIRCLE = 0.7  # radius of the Cauchy circle: well inside the branch points x = +-1
CIRCLE_POINTS = 128  # aliasing of the coefficients ~ CIRCLE^128 ~ 1e-20 relative
SERIES_RADIUS = 0.55  # below it the series: terms c_k x^k, |c_k| <= 1 (branch points +-1)
SERIES_TERMS = 62  # Laurent terms of g_j used inside SERIES_RADIUS: 0.55^62 ~ 1e-16
ASIN_TERMS = 40  # |x| < 0.55: the first omitted term of asin(x) - x is < 0.55^83 ~ 3e-22
GL_PER_DECADE = 16  # Gauss-Legendre nodes per decade of n (summand: powers n^e, |e| <= 2)


@lru_cache(maxsize=1)
def _lambdified():
    import sympy as sp

    from theory.lattice_wkb import XS, A, stored_orders

    # the derivation's stored result (theory/lattice_wkb.write_stored); cse: 10x faster
    return tuple(sp.lambdify((XS, A), g, "numpy", cse=True) for g in stored_orders())


@lru_cache(maxsize=1)
def _asin_coefficients() -> np.ndarray:
    """c_k of asin(x) - x = sum_{k>=1} c_k x^(2k+1), c_k = (2k)!/(4^k (k!)^2 (2k+1))."""
    out, c = [], 1.0
    for k in range(1, ASIN_TERMS + 1):
        c *= (2 * k - 1) / (2 * k)
        out.append(c / (2 * k + 1))
    return np.array(out)


def asin_excess(x: np.ndarray) -> np.ndarray:
    """asin(x) - x without cancellation (principal branch: the outgoing wave for Im x > 0)."""
    x = np.asarray(x, dtype=complex)
    small = np.abs(x) < SERIES_RADIUS
    out = np.empty_like(x)
    xs = x[small]
    x2 = xs * xs
    acc = np.zeros_like(xs)
    for c in _asin_coefficients()[::-1]:
        acc = acc * x2 + c
    out[small] = acc * x2 * xs
    out[~small] = np.arcsin(x[~small]) - x[~small]
    return out


@dataclass(frozen=True)
class GradientTerms:
    """g_j(x, a), j = 1..order, of one a: Laurent coefficients for |x| < SERIES_RADIUS."""

    a: float
    order: int
    powers: np.ndarray = field(repr=False)  # exponents of x, -M/2 .. M/2 - 1
    coef: np.ndarray = field(repr=False)  # (order, M)

    @classmethod
    def of(cls, a: float, order: int) -> GradientTerms:
        fns = _lambdified()
        if not 0 <= order <= len(fns):
            raise ValueError(f"order must be 0..{len(fns)} (theory/lattice_wkb.py), got {order}")
        M = CIRCLE_POINTS
        theta = 2 * np.pi * np.arange(M) / M
        x = CIRCLE * np.exp(1j * theta)
        powers = np.fft.fftfreq(M, 1.0 / M).astype(int)
        coef = np.zeros((order, M), dtype=complex)
        for j in range(order):
            samples = np.broadcast_to(fns[j](x, a), x.shape).astype(complex)
            coef[j] = np.fft.fft(samples) / M / CIRCLE ** powers
        return cls(float(a), int(order), powers, coef)

    def horner(self, j: int) -> np.ndarray:
        """The Laurent coefficients of g_j from x^(1-j) upwards, SERIES_TERMS of them."""
        cached = self.__dict__.get("_horner", {})
        if j not in cached:
            pos = {int(pw): i for i, pw in enumerate(self.powers)}
            cached[j] = np.array([self.coef[j - 1][pos[1 - j + i]] for i in range(SERIES_TERMS)])
            object.__setattr__(self, "_horner", cached)
        return cached[j]

    def g(self, j: int, x: np.ndarray) -> np.ndarray:
        """g_j(x) (1-based j), series inside SERIES_RADIUS, the closed form outside."""
        x = np.asarray(x, dtype=complex)
        out = np.empty_like(x)
        small = np.abs(x) < SERIES_RADIUS
        # g_j has a pole of order j - 1 at x = 0 (L_j ~ n^-j q^(1-j)); below, only roundoff.
        # Horner in x from x^(1-j), SERIES_TERMS terms (tests: 1e-14 of the closed form at 0.55)
        lo = 1 - j
        xs = x[small]
        acc = np.zeros_like(xs)
        for c in self.horner(j)[::-1]:
            acc = acc * xs + c
        out[small] = acc * xs**lo
        if np.any(~small):
            out[~small] = _lambdified()[j - 1](x[~small], self.a)
        return out


@dataclass(frozen=True)
class GradedLattice:
    """k(n) = K n^a, m: the linearized chain of [HJK eq. 3] as smooth functions of n."""

    K: float
    a: float
    m: float

    def c(self, n):
        """c(n) = sqrt(k(n)/m), grains per unit time."""
        return np.sqrt(self.K * np.asarray(n, dtype=float) ** self.a / self.m)

    def stiffness(self, n):
        return self.K * np.asarray(n, dtype=float) ** self.a


def excess(lattice: GradedLattice, terms: GradientTerms, n, omega) -> np.ndarray:
    """f(n) = ln R(n) - i omega/c(n) (module doc), broadcast over n and omega."""
    n = np.asarray(n, dtype=float)
    x = np.asarray(omega, dtype=complex) / (2.0 * lattice.c(n))
    shape = np.broadcast(n, x).shape
    n, x = np.broadcast_to(n, shape).ravel(), np.broadcast_to(x, shape).ravel()
    out = 2j * asin_excess(x)
    for j in range(1, terms.order + 1):
        out = out + terms.g(j, x) / n**j
    return out.reshape(shape)


def log_ratio(lattice: GradedLattice, terms: GradientTerms, n, omega) -> np.ndarray:
    """L(n) = ln(U_{n+1}/U_n) of the outgoing wave (the start of the backward recursion)."""
    return excess(lattice, terms, n, omega) + 1j * np.asarray(omega) / lattice.c(n)


@lru_cache(maxsize=4)
def _gauss_legendre(k: int) -> tuple[np.ndarray, np.ndarray]:
    return np.polynomial.legendre.leggauss(k)


def grain_sum(lattice: GradedLattice, terms: GradientTerms, start: float, stop: float,
              omega: np.ndarray) -> np.ndarray:
    """sum_{j=start}^{stop-1} f(j) for each omega, as int_{start-1/2}^{stop-1/2} f dn (module
    doc), by Gauss-Legendre in ln n, GL_PER_DECADE nodes per decade (at least one panel)."""
    omega = np.asarray(omega, dtype=complex)
    lo, hi = math.log(start - 0.5), math.log(stop - 0.5)
    if hi <= lo:
        return np.zeros_like(omega)
    panels = max(1, int(math.ceil((hi - lo) / math.log(10.0))))
    t, w = _gauss_legendre(GL_PER_DECADE)
    edges = np.linspace(lo, hi, panels + 1)
    mid, half = 0.5 * (edges[1:] + edges[:-1]), 0.5 * (edges[1:] - edges[:-1])
    u = (mid[:, None] + half[:, None] * t[None, :]).ravel()  # ln n at the nodes
    wt = (half[:, None] * w[None, :]).ravel()
    n = np.exp(u)
    vals = excess(lattice, terms, n[None, :], omega[:, None])  # (omega, nodes)
    return vals @ (wt * n)
