"""Auditor's derivation (not in the paper): the outgoing wave of the graded lattice [HJK eq. 3]
to third order in the gradient, exact in the lattice dispersion.

The linearized chain in the frequency domain (grain n, contact n below it, stiffness k(n)):

    k(n-1) (U_n - U_{n-1}) + k(n) (U_n - U_{n+1}) = m omega^2 U_n        [HJK eq. 3]

For the ratio R(n) = U_{n+1}/U_n of the wave that leaves downwards, L(n) = ln R(n) obeys the
Riccati difference equation

    k(n-1) (1 - exp(-L(n-1))) + k(n) (1 - exp(L(n))) = m omega^2.

With k smooth on the scale n (k = K n^a), L = L0 + L1 + L2 + L3, L_j of order n^-j (each
n-derivative one order; shifts by Taylor's series).  Order 0 is the uniform lattice,
L0 = 2 i asin(x), x = omega/(2 c(n)), c^2 = k(n)/m (the dispersion of
theory/lattice_dispersion.py); order 1 gives the WKB amplitude (k sin q)^(-1/2) up to the
placement of k; orders 2 and 3 are the continuum's 1/z and 1/z^2 Hankel corrections
(DLMF 10.17.3) with their lattice form.  For k = K n^a every L_j is n^-j g_j(x, a): ``g``.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory.derivation import Derivation

ORDER = 3  # the highest gradient order derived (L3: relative n^-3 q^-2)

N = sp.Symbol("n", positive=True)
A = sp.Symbol("a", real=True)  # k ~ n^a, a = 1 - 1/p
XS = sp.Symbol("x")  # omega / (2 c(n)), complex on a shifted contour
_E = sp.Symbol("epsilon")  # bookkeeping: one order per n-derivative


def _shift(f: sp.Expr, order: int) -> sp.Expr:
    """f(n - 1) by Taylor's series, d/dn counted as one order of epsilon."""
    return sum((-_E) ** j / sp.factorial(j) * sp.diff(f, N, j) for j in range(order + 1))


@lru_cache(maxsize=1)
def generic_orders(order: int = ORDER) -> tuple[sp.Expr, ...]:
    """(L1, ..., L_order) in terms of K(n), L0(n) and their derivatives (generic k)."""
    K = sp.Function("K")(N)
    L = [sp.Function(f"L{j}")(N) for j in range(order + 1)]
    m, w = sp.symbols("m omega", positive=True)
    lam = sum(_E**j * L[j] for j in range(order + 1))
    lam_up = sum(_E**j * _shift(L[j], order) for j in range(order + 1))
    riccati = _shift(K, order) * (1 - sp.exp(-lam_up)) + K * (1 - sp.exp(lam)) - m * w**2
    coeffs, d = [], riccati  # Taylor coefficients in epsilon (faster than sp.series here)
    for j in range(order + 1):
        coeffs.append(sp.expand(d.subs(_E, 0)) / sp.factorial(j))
        d = sp.diff(d, _E)
    out: dict = {}
    for j in range(1, order + 1):
        cj = sp.expand(coeffs[j].subs(out).doit())
        slope = sp.diff(cj, L[j])  # the order-j equation is linear in L_j
        out[L[j]] = -cj.subs(L[j], 0) / slope
    return tuple(out[L[j]] for j in range(1, order + 1))


@lru_cache(maxsize=1)
def power_law_orders(order: int = ORDER) -> tuple[sp.Expr, ...]:
    """(g_1, ..., g_order)(x, a) with L_j(n) = n^-j g_j(x(n)) for k = K n^a, x ~ n^(-a/2)."""
    K = sp.Function("K")(N)
    L = [sp.Function(f"L{j}")(N) for j in range(order + 1)]
    X0 = sp.Symbol("X0", positive=True)
    # K(n) = n^a: the prefactor of k cancels (only k(n-1)/k(n) and derivatives over k enter)
    explicit = {K: N**A, L[0]: 2 * sp.I * sp.asin(X0 * N ** (-A / 2))}
    gs, done = [], {}
    for j, expr in enumerate(generic_orders(order), start=1):
        e = expr.subs(explicit)
        for i, prev in done.items():
            e = e.subs(L[i], prev)
        e = e.doit()
        done[j] = e
        gs.append(e.subs(N, 1).subs(X0, XS))  # n^j L_j at n = 1, x(1) = X0
    return tuple(gs)


@lru_cache(maxsize=1)
def derivation() -> Derivation:
    """The steps of the module doc, with the named results as attributes."""
    d = Derivation("outgoing wave of the graded lattice to third order in the gradient")
    d.add("dispersion relation", ["eq3"], 2 * sp.I * sp.asin(XS),
          "L0 = i q, q = 2 asin(omega/(2c)): the uniform lattice, outgoing for Im omega > 0")
    gs = power_law_orders()
    for j, g in enumerate(gs, start=1):
        d.add("asymptotic expansion", ["eq3"], g, f"n^{j} L{j} for k = K n^a (Taylor shifts)")
    d.orders = gs
    return d


STORED = "lattice_wkb_orders.py"  # power_law_orders() as srepr, written by ``write_stored``


def write_stored() -> str:
    """Write power_law_orders() to theory/lattice_wkb_orders.py (``python -m
    theory.lattice_wkb``); tests/test_deep_propagator.py checks it against the derivation."""
    import pathlib

    body = ",\n".join(f"    {sp.srepr(g)!r}" for g in power_law_orders())
    text = ('# ruff: noqa: E501 - generated: one srepr per line\n'
            '"""Stored result of theory/lattice_wkb.power_law_orders() (srepr): loading it costs\n'
            '0.1 s against the derivation\'s 5 s.  Made by `python -m theory.lattice_wkb`;\n'
            'tests/test_deep_propagator.py holds it equal to the derivation."""\n\n'
            f"ORDERS = (\n{body},\n)\n")
    path = pathlib.Path(__file__).with_name(STORED)
    path.write_text(text)
    return str(path)


@lru_cache(maxsize=1)
def stored_orders() -> tuple[sp.Expr, ...]:
    """(g_1, g_2, g_3) from the stored file (the derivation's result, see write_stored)."""
    from theory.lattice_wkb_orders import ORDERS

    names = {name: getattr(sp, name) for name in dir(sp) if not name.startswith("_")}
    return tuple(eval(s, names) for s in ORDERS)  # noqa: S307 - our own srepr, not input


if __name__ == "__main__":
    print(write_stored())
