"""Auditor's derivation (not in the paper): the leading pulse as h -> infinity, with the
spectrum an impulse on the free top really excites.

Both the paper and theory/lattice_dispersion.py let the impulse feed every frequency alike.
Here the continuum modes of [HJK eq. 7] with the free-top solution ``u = h^xi J_{-nu}(theta
h^gamma)`` are normalized with the Sturm-Liouville weight of [HJK eq. 6] (uniform mass: weight
1), which makes the top value of a normalized mode, and so the excited spectrum, scale as
``zeta^(1/2 - nu)``.  Lattice dispersion [HJK eq. 3] then limits the band of the leading
pulse to ``omega < omega_c(h) ~ J(h)^(-1/3)``, ``J = int c^-3 dh`` (Airy scaling), and the
peaks are ``h^a omega_c^(1+s)`` with a the WKB amplitude exponent [HJK eq. 10] and s the
spectral exponent of the observable.

Steps (each a named rule, see ``derivation()``): Sturm-Liouville weight; top value and large-h
envelope of the free-top mode (DLMF 10.7.3, DLMF 10.17.3); delta-normalization; excited
spectrum; band edge from the third-order dispersion; band-limited peak; exponents; leading
corrections (J's lower limit, and the next term of the Airy/Hankel expansion).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.derivation import Derivation, exponent_of, simplify_positive
from theory.lattice_dispersion import broadening

W = sp.Symbol("omega", positive=True)
S = sp.Symbol("s", positive=True)  # s = h^gamma, the argument of the mode over theta
X = sp.Symbol("x", positive=True)


def sturm_liouville_weight(coefficients: dict) -> tuple[sp.Expr, sp.Expr]:
    """``(r, w)`` of ``(r u')' + zeta^2 w u = 0`` equivalent to [HJK eq. 6]: r = exp int P."""
    r = simplify_positive(sp.exp(sp.integrate(coefficients["u'"], M.h)))
    return r, simplify_positive(r * coefficients["u"] / M.zeta**2)


def top_value(values: dict) -> sp.Expr:
    """``lim_{h->0} h^xi J_{-nu}(theta h^gamma)``, by the leading term of DLMF 10.7.3."""
    xi, gam, th, nu = (values[k] for k in ("xi", "gamma", "theta", "nu"))
    leading = M.h**xi * (th * M.h**gam / 2) ** (-nu) / sp.gamma(1 - nu)
    return simplify_positive(leading)


def envelope(values: dict) -> sp.Expr:
    """Large-h envelope of ``h^xi J_{-nu}(theta h^gamma)``: DLMF 10.17.3 (sqrt(2/(pi z)))."""
    xi, gam, th = (values[k] for k in ("xi", "gamma", "theta"))
    return simplify_positive(M.h**xi * sp.sqrt(2 / (sp.pi * th * M.h**gam)))


def norm_density(values: dict, env: sp.Expr, weight: sp.Expr) -> sp.Expr:
    """``N(zeta)`` in ``int w u_zeta u_zeta' dh = N delta(zeta - zeta')``.

    With ``s = h^gamma`` the integrand is ``w E^2 dh/ds cos(theta s) cos(theta' s)``; when
    ``w E^2 dh/ds`` is independent of h (checked), ``int_0^oo cos cos ds = (pi/2)
    delta(theta - theta')`` and ``delta(theta - theta') = delta(zeta - zeta')/theta_zeta``.
    """
    gam, th = values["gamma"], values["theta"]
    per_s = simplify_positive(weight * env**2 / sp.diff(M.h**gam, M.h))
    if M.h in per_s.free_symbols:
        raise ArithmeticError(f"w E^2 dh/ds depends on h: {per_s}; not a WKB-normalizable mode")
    return simplify_positive(per_s * sp.pi / 2 / sp.diff(th, M.zeta))


def band_edge() -> dict:
    """Exponent of ``omega_c ~ J^(-1/3)`` and J's own growth (theory/lattice_dispersion.py)."""
    d = broadening()
    growth = d.growth_exponent  # J(h) ~ h^growth for growth > 0
    alpha = sp.Piecewise((-growth / 3, d.condition), (0, True))
    return {"growth": growth, "alpha": alpha, "c_exponent": d.c_exponent}


def band_limited_peak(amplitude: sp.Expr, s: sp.Expr, alpha: sp.Expr) -> sp.Expr:
    """Exponent of ``h^a int_0^omega_c omega^s d omega`` with ``omega_c ~ h^alpha``.

    The integral converges at 0 for s > -1 (sigma = 1 + s > 0); at s = -1 (p = 1, the
    displacement) it is a logarithm of the lower cut, the displacement step, exponent 0 as
    sigma -> 0 gives: the expression is continuous there.
    """
    wc, sigma = sp.Symbol("omega_c", positive=True), sp.Symbol("sigma", positive=True)
    integral = sp.integrate(W ** (sigma - 1), (W, 0, wc))
    return sp.expand(amplitude + exponent_of(integral, wc).subs(sigma, 1 + s) * alpha)


def corrections(growth: sp.Expr, gamma: sp.Expr, alpha: sp.Expr) -> dict:
    """Leading corrections to the laws: relative ``h^(-w)`` from each source.

    J's lower limit: ``J = (h^g - 1)/g``, relative ``h^(-|g|)`` (both signs of g); the next
    term of the Airy/Hankel expansion (DLMF 10.17.3): relative ``1/z`` with ``z = theta
    h^gamma`` at ``omega_c``, i.e. ``h^-(gamma + alpha)``.
    """
    g = sp.Symbol("g", real=True, nonzero=True)
    J = (X**g - 1) / g
    lead_up, lead_down = X**g / g, -1 / g
    w_up = -exponent_of(sp.expand((J - lead_up) / lead_up), X)
    w_down = -exponent_of(sp.expand((J - lead_down) / lead_down), X)
    w_J = sp.Piecewise((w_up.subs(g, growth), growth > 0), (w_down.subs(g, growth), True))
    w_airy = sp.piecewise_fold(gamma + alpha)
    return {"J": w_J, "airy": w_airy}


@lru_cache(maxsize=1)
def derivation() -> Derivation:
    """The whole chain of steps; attributes carry the named results (see module doc)."""
    from theory.bessel import eq6_coefficients
    from theory.claims import by_id
    from theory.mode_chain import mode_chain

    d = Derivation("leading pulse with the excited spectrum")
    values = mode_chain().values
    r, weight = sturm_liouville_weight(eq6_coefficients(by_id()))
    d.add("definition", ["eq6"], weight, "the weight w of the Sturm-Liouville form of eq. 6")
    d.weight = weight
    xi, gam, nu = values["xi"], values["gamma"], values["nu"]
    d.top_power = d.add("limit", ["eq7"], sp.expand(xi - gam * nu),
                        "the power of h in the free-top mode as h -> 0 (DLMF 10.7.3)")
    u0 = d.add("limit", ["eq7"], top_value(values), "free-top value of the mode")
    env = d.add("asymptotic expansion", ["eq7"], envelope(values),
              "the mode's envelope at large h (DLMF 10.17.3)")
    d.wkb_power = sp.expand(2 * xi - 2 * gam + 1)  # w E^2 dh/ds ~ h^(2 xi - 2 gamma + 1)
    norm = d.add("integrate", ["eq7"], norm_density(values, env, weight),
                 "the normalization density of the modes (weight w)")
    top = d.add("substitute", ["eq7"], simplify_positive(u0 / sp.sqrt(norm)),
                "top value of the normalized mode")
    deep = simplify_positive(env / sp.sqrt(norm))
    d.top_spectral = exponent_of(top, M.zeta)
    v_spec = d.add("power counting", ["eq7"], exponent_of(simplify_positive(top * deep), M.zeta),
                   "the spectral exponent of the velocity at depth: top value times mode there")
    d.spectral = {"velocity": v_spec}
    d.spectral["displacement"] = sp.expand(d.spectral["velocity"] - 1)  # u = int v dt: / omega
    d.amplitude = d.add("power counting", ["eq10"], exponent_of(deep, M.h),
                        "the WKB amplitude exponent")
    edge = band_edge()
    d.alpha = d.add("power counting", ["eq3"], edge["alpha"],
                    "the band edge's exponent: third-order dispersion has spread the pulse by "
                    "one period there (Airy scaling)")
    d.growth, d.c_exponent = edge["growth"], edge["c_exponent"]
    d.peaks = {kind: d.add("integrate", ["eq10"],
                           _simplified(band_limited_peak(d.amplitude, s, d.alpha)),
                           f"the {kind} peak: WKB amplitude times the excited spectrum "
                           "integrated up to the band edge")
               for kind, s in d.spectral.items()}
    d.corrections = corrections(d.growth, gam, d.alpha)
    return d


def _simplified(expr: sp.Expr) -> sp.Expr:
    """Each arm of a Piecewise simplified (the arms are rational functions of p)."""
    expr = sp.piecewise_fold(expr)
    if isinstance(expr, sp.Piecewise):
        return sp.Piecewise(*[(sp.factor(sp.simplify(e)), c) for e, c in expr.args])
    return sp.factor(sp.simplify(expr))


@lru_cache(maxsize=1)
def exponents() -> dict[str, sp.Expr]:
    """The six depth exponents of the derived laws (theory/exponents.py NAMES)."""
    d = derivation()
    alpha = d.alpha
    return {
        "displacement": _simplified(d.peaks["displacement"]),
        "grain_velocity": _simplified(d.peaks["velocity"]),
        "phase_velocity": d.c_exponent,
        "frequency": alpha,
        "period": _simplified(-alpha),
        "wavelength": _simplified(d.c_exponent - alpha),
    }


def correction_exponent(p) -> sp.Expr:
    """The leading correction exponent w (relative h^-w) at one p; 0 at p = 3 (logarithm)."""
    c = derivation().corrections
    values = [sp.simplify(c[k].subs(M.p, p)) for k in ("J", "airy")]
    return sp.Min(*values)
