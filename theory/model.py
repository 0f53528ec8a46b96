"""The model of [HJK eq. 1]: symbols, physical dimensions, contact law, equilibrium.

Indexing convention (the same as numerics/scene.py; used everywhere in granaudit):

* grains ``n = 1 .. N`` counted from the top; grain 1 is the *free* top grain that receives
  the impulse, grain N rests on a fixed wall;
* contact ``n`` lies *below* grain n (between grains n and n+1; contact N is grain N against
  the wall).  It carries the weight of grains 1..n: static load ``n m g`` and static overlap
  ``delta_n = (n m g / eta)^(1/p)`` [HJK eq. 19];
* the bond *above* grain n is therefore contact n-1, with load ``(n-1) m g`` (none for n = 1).

Mapping of the paper's indices onto it:

* text after [HJK eq. 1], "delta_n = Delta_0 - (z_{n+1} - z_n)", and [HJK eq. 19]: identical;
* [HJK eq. 2] (sum of overlaps up to grain n, ``z_0 = psi_0 = 0``) and [HJK eq. 3] (mu_n on
  ``psi_n - psi_{n-1}``, the bond above grain n, with load ``n m g``): the paper's contact n is
  *our contact n-1 shifted by one load*, i.e. the chain of eq. 3 is the one with a fixed top
  ``z_0 = 0`` pressing on grain 1 with ``m g``.  theory/linearization.py computes the effect.

Assumptions: ``p > 0`` on the symbol; the paper's exponents are asserted for ``p >= 1``
(``P_DOMAIN``).  All other parameters are positive.
"""

from __future__ import annotations

import sympy as sp

# The exponent of the contact force F = eta delta^p [HJK eq. 1]; p >= 1 where the paper uses it.
p = sp.Symbol("p", positive=True)
P_DOMAIN = sp.Interval(1, sp.oo)
P_SAMPLES = [sp.Rational(k, 4) for k in range(4, 41)]  # p = 1, 5/4, ..., 10: checks' grid
HERTZ_P = sp.Rational(3, 2)

m, g, eta, Delta0 = sp.symbols("m g eta Delta0", positive=True)
a, h, t = sp.symbols("a h t", positive=True)
zeta = sp.Symbol("zeta", positive=True)
mu_1 = sp.Symbol("mu_1", positive=True)
rho, tau_1, c_1 = sp.symbols("rho tau_1 c_1", positive=True)
xi, gamma, theta, nu = sp.symbols("xi gamma theta nu", positive=True)
alpha, beta = sp.symbols("alpha beta", real=True)
phi = sp.Symbol("phi", real=True)
omega, v_ph, k = sp.symbols("omega v_ph k", positive=True)

n = sp.Symbol("n", integer=True, positive=True)
l = sp.Symbol("l", integer=True, positive=True)  # noqa: E741  (the paper's summation index)

# positions z_{n-1}, z_n, z_{n+1} and displacements psi_{n-1}, psi_n, psi_{n+1} of one grain
z_prev, z_n, z_next = sp.symbols("z_{n-1} z_n z_{n+1}", real=True)
psi_prev, psi_n, psi_next = sp.symbols("psi_{n-1} psi_n psi_{n+1}", real=True)
psi_ddot = sp.Symbol("psiddot_n", real=True)  # d^2 psi_n / dt^2
z_ddot = sp.Symbol("zddot_n", real=True)  # d^2 z_n / dt^2
delta_n = sp.Symbol("delta_n", positive=True)  # overlap of contact n

z = sp.Function("z")
psi = sp.Function("psi")
u = sp.Function("u")
v = sp.Function("v")
mu = sp.Function("mu")

CONVENTIONS = ("free-top", "eq3")


def contact_force(overlap: sp.Expr) -> sp.Expr:
    """Contact law ``F = eta delta^p`` of [HJK eq. 1] (compressive overlap delta > 0)."""
    return eta * overlap**p


def static_overlap(load_count: sp.Expr) -> sp.Expr:
    """Overlap of a contact carrying ``load_count m g``: ``(load m g / eta)^(1/p)`` [HJK eq. 19]."""
    return (load_count * m * g / eta) ** (1 / p)


def bond_above_load(grain: sp.Expr, convention: str = "free-top") -> sp.Expr:
    """Weights carried by the bond above ``grain``: n-1 (free top) or n ([HJK eq. 3])."""
    if convention == "free-top":
        return grain - 1
    if convention == "eq3":
        return grain
    raise ValueError(f"convention must be one of {CONVENTIONS}, got {convention!r}")


def overlap(upper: sp.Expr, lower: sp.Expr) -> sp.Expr:
    """Overlap of the contact between a grain at ``upper`` and the next at ``lower`` [HJK eq. 1]."""
    return Delta0 - (lower - upper)


def equation_of_motion(zm=z_prev, zn=z_n, zp=z_next) -> sp.Expr:
    """Force on grain n from the potential energy, ``-dV/dz_n`` [HJK eq. 1], for an interior grain.

    ``V = sum_j eta/(p+1) delta_j^(p+1) - m g z_j`` with delta of the bond above and below.
    """
    above = overlap(zm, zn)
    below = overlap(zn, zp)
    potential = eta / (p + 1) * (above ** (p + 1) + below ** (p + 1)) - m * g * zn
    return -sp.diff(potential, zn)


def equilibrium_increment(grain: sp.Expr, convention: str = "free-top") -> sp.Expr:
    """``z_n - z_{n-1}`` at rest: ``Delta0`` minus the overlap of the bond above grain n."""
    return Delta0 - static_overlap(bond_above_load(grain, convention))
