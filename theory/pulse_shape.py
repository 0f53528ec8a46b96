"""Auditor's derivation (not in the paper): the leading pulse in closed form as h -> infinity.

theory/leading_pulse.py derives the exponents; this module the pulse itself.  The linearized
chain [HJK eq. 3] with k_n = K n^a (a = 1 - 1/p, contact n below grain n) in its continuum
limit [HJK eq. 5] has the free-top modes ``h^xi J_{-nu}(lambda zeta h^gamma)`` [HJK eq. 7]
(here zeta is the angular frequency in program units, lambda = sqrt(m/K)/gamma).  Normalized
with the weight m and summed against the impulse m v_i on the top grain, their retarded half
is, in the frame of the front s = t - tau_h,

    u_h(s) = (1/pi) Re int_0^oo C h^(xi - gamma/2) (-i omega)^beta
             e^(i omega^3 D_h - i omega s) d omega,

beta = -nu - 1/2, with the lattice's cubic dispersion D_h = sum_{j<h} 1/(24 c_j^3) (theory/
lattice_dispersion.py) on top.  Scaled by (3 D_h)^(1/3) this is a Weyl fractional derivative of
Airy's function, ``A_mu(x) = (1/pi) Re int_0^oo (-i k)^mu e^(i(k^3/3 + k x)) dk`` (mu = 0: Ai,
DLMF 9.5.1; mu = -1: int_x^oo Ai), an entire function whose Maclaurin series is derived here
term by term on the ray k = r e^(i pi/6).  The first maxima of u and v, their times and the
shape ratio follow; with D_h ~ d h^g (g = (3 - p)/(2p) > 0, p < 3) they are the power laws of
theory/leading_pulse.py with their prefactors.  For p >= 3 D_h does not grow (p = 3: ln h),
omega_h = D_h^(-1/3) stays at the top's own band and the low-frequency weight no longer
describes the pulse: there the prefactor belongs to the first grains' discrete spectrum.

Steps (``derivation()``, each named): stiffness prefactor; free-top mode; its top value and
envelope (DLMF 10.7.3, 10.17.3); normalization; the retarded mode sum (C, beta, phase); the
same C from the top's force balance (check); the phase as (-i omega)^beta; D_h in closed form
(Hurwitz zeta, DLMF 25.11.1) and its large-h form (DLMF 25.11.43); the scaled integral; the
series of A_mu; the peaks; exponents and prefactors; the leading correction's form.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from theory import model as M
from theory.derivation import Derivation, exponent_of, simplify_positive, vanishes
from theory.leading_pulse import envelope, norm_density, top_value

K = sp.Symbol("K", positive=True)  # k_n = K n^a, program units
V_I = sp.Symbol("v_i", positive=True)
MU = sp.Symbol("mu", real=True)  # order of the fractional derivative of Ai
X = sp.Symbol("x", real=True)  # Airy variable -s / (3 D_h)^(1/3)
S = sp.Symbol("s", real=True)  # time from the front
J = sp.Symbol("j", integer=True, nonnegative=True)
R = sp.Symbol("r", positive=True)
D = sp.Symbol("D_h", positive=True)
E_SYM = sp.Symbol("E_h", positive=True)  # the quintic dispersion sum
SIGMA = sp.Symbol("sigma", real=True)  # the first grains' omega^2 correction of the spectrum
X_U, X_V = sp.symbols("x_u x_v", real=True)  # first zeros of A_{beta+1}, A_{beta+2}
AIRY = sp.Function("A")  # A(mu, x): the fractional derivative of Ai (module doc)


def exponent_a() -> sp.Expr:
    """a in k_n = K n^a: the power of the linearized stiffness [HJK eq. 3], 1 - 1/p."""
    return 1 - 1 / M.p


def stiffness_prefactor() -> sp.Expr:
    """``K = k_n / n^a``, k_n = dF/ddelta = p eta delta_n^(p-1) at the static overlap
    [HJK eq. 19]."""
    k_n = M.p * M.eta * M.static_overlap(M.n) ** (M.p - 1)
    return simplify_positive(k_n / M.n ** exponent_a())


def mode(values: dict) -> sp.Expr:
    """The free-top mode ``h^xi J_{-nu}(lambda zeta h^gamma)`` of ``(K h^a u')' + m zeta^2 u
    = 0`` [HJK eq. 7]."""
    lam = sp.sqrt(M.m / K) / values["gamma"]
    return M.h ** values["xi"] * sp.besselj(-values["nu"], lam * M.zeta * M.h ** values["gamma"])


def mode_residual(values: dict) -> sp.Expr:
    u = mode(values)
    return sp.diff(K * M.h ** exponent_a() * sp.diff(u, M.h), M.h) + M.m * M.zeta**2 * u


def retarded_sum(top: sp.Expr, env: sp.Expr, norm: sp.Expr) -> sp.Expr:
    """The amplitude of u_h in ``int d zeta m v_i phi(0) phi(h) / N sin(zeta t)/zeta``.

    With phi(h) ~ E cos(zeta tau_h + chi) and sin(zeta t) cos(zeta tau + chi) = (sin(zeta s -
    chi) + sin(zeta (t + tau) + chi))/2, the first (retarded) half survives at the front:
    ``u = (1/2) int m v_i phi0 E / (N zeta) sin(zeta s - chi)``; in the form (1/pi) Re int
    C' e^(i phase) e^(-i zeta s) the amplitude is C' = (pi/2) m v_i phi0 E / (N zeta).
    """
    return simplify_positive(sp.pi / 2 * M.m * V_I * top * env / (norm * M.zeta))


def named_constant(values: dict) -> sp.Expr:
    """``C = sqrt(pi/2) gamma (2/lambda)^nu lambda^(3/2) / Gamma(1 - nu)``, lambda =
    sqrt(m/K)/gamma: (pi/2) m phi0 E / (N zeta^(1+beta)) with phi0 = (lambda zeta/2)^-nu /
    Gamma(1-nu), E = sqrt(2/(pi lambda zeta)), N = m/(gamma lambda^2 zeta) [HJK eq. 7]."""
    gam, nu = values["gamma"], values["nu"]
    lam = sp.sqrt(M.m / K) / gam
    return sp.sqrt(sp.pi / 2) * gam * (2 / lam) ** nu * lam ** sp.Rational(3, 2) / sp.gamma(1 - nu)


def flux_constant(values: dict) -> sp.Expr:
    """C from the top's force balance: U = C0 h^xi H^(1)_nu(lambda zeta h^gamma) (outgoing)
    with ``-K h^a U' -> m v_i`` as h -> 0, whose flux comes from J_nu's part of H^(1)_nu =
    (J_{-nu} - e^(-i nu pi) J_nu)/(i sin nu pi) (DLMF 10.4.7) and J_nu ~ (z/2)^nu/Gamma(1+nu)
    (DLMF 10.7.3); then |C0| times the Hankel envelope sqrt(2/(pi lambda zeta)) (DLMF 10.17.5)."""
    xi, gam, nu = values["xi"], values["gamma"], values["nu"]
    lam = sp.sqrt(M.m / K) / gam
    flux_power = M.h ** (xi + gam * nu)  # h^xi (lambda zeta h^gamma / 2)^nu / Gamma(1+nu)
    per_unit = simplify_positive(K * M.h ** exponent_a() * sp.diff(flux_power, M.h))
    if M.h in per_unit.free_symbols:
        raise ArithmeticError(f"the top flux of the J_nu part depends on h: {per_unit}")
    c0 = (M.m * V_I * sp.sin(nu * sp.pi) * sp.gamma(1 + nu)
          / (per_unit * (lam * M.zeta / 2) ** nu))
    return simplify_positive(c0 * sp.sqrt(2 / (sp.pi * lam * M.zeta)))


def dispersion_sum() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``(D_h, its large-h form, s)``: D_h = (m/K)^(3/2)/24 sum_{j=1}^{h-1} j^(-s), s = 3a/2,
    = (m/K)^(3/2)/24 (zeta(s) - zeta(s, h)) (DLMF 25.11.1 with 25.11.4), and by DLMF 25.11.43
    ``zeta(s, h) = h^(1-s)/(s-1) + h^(-s)/2 + O(h^(-s-1))``: the growing part h^g/g, g = 1 - s,
    and the constant zeta(s) that the first grains fix (s != 1; s = 1, p = 3: ln h + gamma_E)."""
    s = sp.Rational(3, 2) * exponent_a()
    pre = (M.m / K) ** sp.Rational(3, 2) / 24
    # s = 1 (p = 3): zeta(s) - zeta(s, h) -> psi(h) + gamma_E: the Laurent terms 1/(s - 1) of
    # both cancel, their constants are gamma_E and -psi(h) (DLMF 25.2.4, DLMF section 25.11)
    exact = pre * sp.Piecewise((sp.digamma(M.h) + sp.EulerGamma, sp.Eq(M.p, 3)),
                               (sp.zeta(s) - sp.zeta(s, M.h), True))
    large = pre * (M.h ** (1 - s) / (1 - s) + sp.zeta(s))
    return exact, large, s


def front_times() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``(tau(h), tau_h, offset)``: the continuum front time of the mode's phase, lambda zeta
    h^gamma = zeta tau(h), tau(h) = sqrt(m/K) h^gamma/gamma; the lattice's, tau_h = sum_{j<h}
    1/c_j = sqrt(m/K) (zeta(a/2) - zeta(a/2, h)) (DLMF 25.11.1); and tau(h) - tau_h ->
    -sqrt(m/K) zeta(a/2) as h -> oo (DLMF 25.11.43): the first grains' constant delay, by
    which the closed form's times move into the frame of the lattice's front."""
    a, gam = exponent_a(), 1 - exponent_a() / 2
    pre = sp.sqrt(M.m / K)
    return (pre * M.h**gam / gam, pre * (sp.zeta(a / 2) - sp.zeta(a / 2, M.h)),
            -pre * sp.zeta(a / 2))


def quintic_sum() -> tuple[sp.Expr, sp.Expr]:
    """``(E_h, coefficient)``: the next lattice term, k = omega/c + omega^3/(24 c^3) + q omega^5
    /c^5 (the series of 2 asin(omega/(2c))), summed over the contacts: E_h = q sum_{j<h}
    c_j^-5 = q (m/K)^(5/2) (zeta(5a/2) - zeta(5a/2, h)) (psi(h) + gamma_E at p = 5/3)."""
    w, c = sp.symbols("omega c", positive=True)
    q = sp.series(2 * sp.asin(w / (2 * c)), w, 0, 6).removeO().coeff(w, 5) * c**5
    s5 = sp.Rational(5, 2) * exponent_a()
    pre = q * (M.m / K) ** sp.Rational(5, 2)
    exact = pre * sp.Piecewise((sp.digamma(M.h) + sp.EulerGamma, sp.Eq(M.p, sp.Rational(5, 3))),
                               (sp.zeta(s5) - sp.zeta(s5, M.h), True))
    return exact, q


def top_correction() -> sp.Expr:
    """sigma in W -> W (1 - sigma omega^2): with grain n at x = n - 1/2 (free end at x = 0) the
    lattice's regular and flux-carrying solutions at omega -> 0 are the continuum's plus
    constants; the flux-carrying one's flux 1 - m omega^2 sum_{j<=n} Q_j, Q_j = H_{j-1}^(a)/K,
    against the continuum's 1 - m omega^2 int_0^n q renormalizes the impulse's amplitude by
    1 - sigma omega^2; the sums by DLMF 25.11.43 leave sigma = -(m/K) zeta(a - 1) (a > 0)."""
    return sp.Piecewise((0, sp.Eq(M.p, 1)), (-(M.m / K) * sp.zeta(exponent_a() - 1), True))


def airy_series_term() -> sp.Expr:
    """The j-th Maclaurin term of A_mu(x) (module doc), integrated on the ray k = r e^(i pi/6)
    where e^(i k^3/3) = e^(-r^3/3): (-i k)^mu = e^(-i pi mu/3) r^mu and e^(i k x) expanded."""
    moment = sp.integrate(R ** (MU + J) * sp.exp(-R**3 / 3), (R, 0, sp.oo), conds="none")
    # the argument of e^(-i pi mu/3) e^(i pi/6) (i e^(i pi/6))^j
    phase = sp.pi / 6 - sp.pi * MU / 3 + 2 * sp.pi * J / 3
    return simplify_positive(sp.cos(phase) * moment / sp.pi) * X**J / sp.factorial(J)


def scaled_pulse(c: sp.Expr, beta: sp.Expr, k: int) -> sp.Expr:
    """d^k u/ds^k = C (3 D)^(-(beta + k + 1)/3) A_{beta + k}(-s/(3D)^(1/3)): omega =
    kappa (3D)^(-1/3) maps omega^3 D to kappa^3/3, and (-i omega)^k is the k-th s-derivative."""
    return c * (3 * D) ** (-(beta + k + 1) / 3) * AIRY(beta + k, -S / (3 * D) ** sp.Rational(1, 3))


@lru_cache(maxsize=1)
def derivation() -> Derivation:
    """The chain of steps (module doc); attributes carry the named results."""
    from theory.mode_chain import mode_chain

    d = Derivation("the leading pulse in closed form")
    values = mode_chain().values
    d.K = d.add("substitute", ["eq3", "eq19"], stiffness_prefactor(),
                "K in k_n = K n^a, a = 1 - 1/p", key="stiffness")
    residual = mode_residual(values)
    ok, how = vanishes(residual)
    if not ok:
        raise ArithmeticError(f"the free-top mode does not solve the continuum equation: {how}")
    d.mode = d.add("separate variables", ["eq5", "eq7"], mode(values),
                   f"the free-top mode of (K h^a u')' + m zeta^2 u = 0 ({how})", key="mode")
    lam = sp.sqrt(M.m / K) / values["gamma"]
    scaled = dict(values, theta=lam * M.zeta)
    top = d.add("limit", ["eq7"], top_value(scaled), "its top value (DLMF 10.7.3)", key="top")
    env = d.add("asymptotic expansion", ["eq7"], envelope(scaled),
                "its envelope at large h (DLMF 10.17.3)", key="envelope")
    norm = d.add("integrate", ["eq7"], norm_density(scaled, env, M.m),
                 "the normalization density with the weight m", key="norm")
    amp = retarded_sum(top, env, norm)
    d.amplitude_exponent = exponent_of(amp, M.h)
    d.beta = d.add("power counting", ["eq7"], exponent_of(amp, M.zeta),
                   "beta: the displacement's spectral exponent", key="beta")
    raw = simplify_positive(amp / (V_I * M.h**d.amplitude_exponent * M.zeta**d.beta))
    d.C = named_constant(values)
    ok, how = vanishes(raw - d.C)
    if not ok:
        raise ArithmeticError(f"C of the mode sum is not its named form: {how}")
    d.add("substitute", ["eq7"], d.C, "C per unit impulse: the retarded half of the mode sum, "
          f"in the form sqrt(pi/2) gamma (2/lambda)^nu lambda^(3/2)/Gamma(1 - nu) ({how})",
          key="C")
    nu = values["nu"]
    chi = nu * sp.pi / 2 - sp.pi / 4  # J_{-nu}(z) ~ sqrt(2/(pi z)) cos(z + nu pi/2 - pi/4)
    d.phase = d.add("constant phase", ["eq7"], sp.expand(chi + sp.pi / 2),
                    "the phase: sin(omega s - chi) = cos(omega s - chi - pi/2)", key="phase")
    flux = flux_constant(values) / (V_I * M.zeta**d.beta)
    ok, how = vanishes(flux - d.C)
    d.add("compare", ["eq7"], sp.Eq(d.C, flux), f"the same C from the top's force balance "
          f"and the outgoing Hankel wave: {'equal' if ok else 'DIFFERENT'} ({how})",
          key="flux check")
    d.flux_agrees = ok
    frac_ok, _ = vanishes(sp.expand(d.phase + d.beta * sp.pi / 2))
    d.fractional = frac_ok  # e^(i phase) omega^beta = (-i omega)^beta
    d.add("compare", ["eq7"], sp.Eq(d.phase, -d.beta * sp.pi / 2),
          "so C e^(i phase) omega^beta = C (-i omega)^beta: u is a fractional integral "
          "of order -beta of the front", key="fractional")
    exact, large, s = dispersion_sum()
    d.D_exact = d.add("integrate", ["eq3"], exact, "D_h = sum_{j<h} 1/(24 c_j^3) in closed "
                      "form (DLMF 25.11.1)", key="dispersion")
    d.D_large = d.add("asymptotic expansion", ["eq3"], large,
                      "its large-h form: growth h^g/g and the first grains' constant zeta(s) "
                      "(DLMF 25.11.43)", key="dispersion large h")
    d.s, d.g = s, sp.factor(1 - s)
    _, tau_lattice, offset = front_times()
    d.tau_h = d.add("integrate", ["eq3"], tau_lattice, "the lattice's front time tau_h = "
                    "sum_{j<h} 1/c_j (DLMF 25.11.1)", key="front time")
    d.front_offset = d.add("asymptotic expansion", ["eq3", "eq11"], offset,
                           "tau(h) - tau_h as h -> oo: the continuum front time lambda h^gamma "
                           "less the lattice's (DLMF 25.11.43)", key="front offset")
    d.term = d.add("integrate", ["eq7"], airy_series_term(),
                   "the Maclaurin term of A_mu on the ray k = r e^(i pi/6)", key="airy series")
    d.pole_term = d.add("limit", ["eq7"], sp.limit(d.term.subs(J, 0), MU, -1),
                        "its j = 0 term at mu = -1 (Gamma's pole times cos = 0): int_0^oo Ai",
                        key="airy series at mu = -1")
    d.u = d.add("substitute", ["eq3", "eq7"], scaled_pulse(d.C, d.beta, 0),
                "u per unit impulse (times h^(xi - gamma/2)) in the front's frame", key="u")
    d.v = d.add("differentiate", ["eq3", "eq7"], scaled_pulse(d.C, d.beta, 1),
                "v = du/ds", key="v")
    _peaks(d)
    return d


def _peaks(d: Derivation) -> None:
    """A_max, v_max at the last zeros x_u, x_v of A_{beta+1}, A_{beta+2}; exponents, prefactors."""
    b, amp = d.beta, M.h**d.amplitude_exponent
    d.A_max = d.add("substitute", ["eq10"], amp * d.C * (3 * D) ** (-(b + 1) / 3) * AIRY(b, X_U),
                    "A_max: u at the last zero x_u of A_{beta+1} (the first maximum)", key="A_max")
    d.v_max = d.add("substitute", ["eq10"],
                    amp * d.C * (3 * D) ** (-(b + 2) / 3) * AIRY(b + 1, X_V),
                    "v_max: v at the last zero x_v of A_{beta+2}", key="v_max")
    d.s_u = d.add("substitute", ["eq3"], -(3 * D) ** sp.Rational(1, 3) * X_U + d.front_offset,
                  "t_u_max - tau_h: the first maximum of u after the lattice's front", key="s_u")
    d.s_v = -(3 * D) ** sp.Rational(1, 3) * X_V + d.front_offset
    d.delay = (3 * D) ** sp.Rational(1, 3) * (X_V - X_U)  # t_u_max - t_v_max
    d.shape_ratio = d.add("substitute", ["eq10"],
                          sp.simplify(d.A_max / (d.v_max * d.delay)),
                          "the shape ratio A_max / (v_max (t_u_max - t_v_max)): p alone",
                          key="shape ratio")
    growth = d.D_large.subs(sp.zeta(d.s), 0)  # d h^g / g: the growing part (p < 3)
    d.d_coef = simplify_positive(growth / M.h**d.g)
    grows = M.p < 3  # g > 0; at p = 3 D_h ~ ln h (no power), beyond it D_h -> a constant
    x_a = sp.factor(d.amplitude_exponent - d.g * (b + 1) / 3)
    x_v = sp.factor(x_a - d.g / 3)
    bounded = (d.amplitude_exponent, True)
    d.X_A = d.add("power counting", ["eq10"], sp.Piecewise((x_a, grows), bounded),
                  "X_A: D_h ~ d h^g for p < 3; D_h bounded (up to ln h at p = 3) beyond", key="X_A")
    d.X_v = d.add("power counting", ["eq10"], sp.Piecewise((x_v, grows), bounded),
                  "X_v = X_A - g/3 for p < 3 (v is u's s-derivative)", key="X_v")
    for name, peak, x in (("X_A", d.A_max, x_a), ("X_v", d.v_max, x_v)):
        counted = exponent_of(peak.subs(D, d.d_coef * M.h**d.g), M.h)
        if not vanishes(counted - x)[0]:
            raise ArithmeticError(f"{name} = {x} is not the power of h in {peak}")
    d.C_A = d.add("substitute", ["eq10"], d.C * (3 * d.d_coef) ** (-(b + 1) / 3) * AIRY(b, X_U),
                  "C_A in A_max ~ C_A v_i h^X_A (p < 3), d = (m/K)^(3/2)/(24 g)", key="C_A")
    d.C_v = d.add("substitute", ["eq10"],
                  d.C * (3 * d.d_coef) ** (-(b + 2) / 3) * AIRY(b + 1, X_V),
                  "C_v in v_max ~ C_v v_i h^X_v (p < 3)", key="C_v")
    c1 = sp.sqrt(K / M.m)
    d.epsilon = d.add("power counting", ["eq3"], (c1**3 * D) ** sp.Rational(-2, 3),
                      "the leading correction's size (omega_h/c_1)^2, omega_h = D_h^(-1/3): the "
                      "lattice's first correction to the top's spectrum is relative O(omega^2/"
                      "c_1^2) (k = omega/c + omega^3/(24 c^3)); its coefficient is measured, "
                      "not derived; at p >= 3 it does not fall with h", key="correction")
    E_h, q = quintic_sum()
    d.E_exact = d.add("integrate", ["eq3"], E_h, f"the quintic term of k(omega), {q} omega^5/"
                      "c^5, summed over the contacts (DLMF 25.11.1)", key="quintic dispersion")
    d.quintic_size = E_SYM * (3 * D) ** sp.Rational(-5, 3)
    d.quintic_v = d.add("expand to first order", ["eq3"],
                        -d.quintic_size * AIRY(d.beta + 6, X_V) / AIRY(d.beta + 1, X_V),
                        "its first-order change of v_max: e^(i omega^5 E) ~ 1 - E (-i omega)^5; "
                        "relative E (3D)^(-5/3) ~ h^(-2/3) for p < 5/3, faster beyond: the "
                        "whole leading correction at p = 1 (whose top is exact: U_1 = (v_i/c) "
                        "(i/omega) e^(ik/2)), a part of it for p > 1", key="quintic correction")
    d.top_sigma = d.add("expand to first order", ["eq3", "eq7"], top_correction(),
                        "the first grains' correction of the spectrum, W -> W (1 - sigma omega^2)"
                        " (p > 1): the lattice's flux-carrying solution matched to the "
                        "continuum's (grain n at x = n - 1/2), its flux constant by Hurwitz "
                        "sums (DLMF 25.11.43); relative -sigma (3D)^(-2/3) A_{beta+2}/A_beta at "
                        "the peak of u; p = 1: 0 (U_1 = (v_i/c)(i/omega) e^(ik/2) exactly; the "
                        "limit p -> 1 is not uniform)", key="top correction")
    d.top_size = SIGMA * (3 * D) ** sp.Rational(-2, 3)
    d.D_infinity = d.add("limit", ["eq3"], d.D_large.subs(M.h ** (1 - d.s), 0),
                         "p > 3 (s = 3a/2 > 1): D_h -> (m/K)^(3/2) zeta(s)/24, a constant the "
                         "first grains fix; the pulse stops spreading", key="D beyond p = 3")
    d.epsilon_infinity = d.add(
        "limit", ["eq3"], simplify_positive(d.epsilon.subs(D, d.D_infinity)),
        "so eps_h -> (24/zeta(s))^(2/3), > 1 from p = 3.28 on: the low-frequency closed form "
        "has no small parameter; the prefactor is the first grains' exact discrete spectrum "
        "(the deep propagator's recursion to h0, the outgoing wave below)", key="eps beyond p = 3")


AIRY_VALUES = sp.symbols("A_u A_v", real=True)  # A_beta(x_u), A_{beta+1}(x_v) as numbers
NUMERIC_ARGS = (M.p, M.eta, M.m, M.g, M.h, D, X_U, X_V, *AIRY_VALUES)


def numeric_forms() -> dict[str, sp.Expr]:
    """The closed form's expressions for the bridge: K substituted, A at the zeros as symbols
    A_u, A_v; every free symbol among NUMERIC_ARGS (numerics/closed_pulse.py lambdifies them)."""
    d = derivation()
    at_zero = {X_U: AIRY_VALUES[0], X_V: AIRY_VALUES[1]}  # A(beta, x_u), A(beta + 1, x_v)
    names = ("beta", "C", "X_A", "X_v", "C_A", "C_v", "A_max", "v_max", "shape_ratio",
             "D_exact", "epsilon", "g", "amplitude_exponent", "s_u", "s_v", "front_offset")
    out = {k: sp.sympify(getattr(d, k)).replace(AIRY, lambda mu, x: at_zero[x]).subs(K, d.K)
           for k in names}
    out["quintic_size"] = d.quintic_size.subs(E_SYM, d.E_exact).subs(K, d.K)
    out["top_size"] = d.top_size.subs(SIGMA, d.top_sigma).subs(K, d.K)
    out["delay"] = d.delay
    out["c_1"] = sp.sqrt(d.K / M.m)
    return out


def formulas() -> dict[str, str]:
    """The closed form's named results as LaTeX (the command line and the report print them)."""
    from theory.latex import to_latex

    d = derivation()
    names = ("C", "beta", "phase", "D_exact", "D_large", "term", "u", "v", "A_max", "v_max",
             "shape_ratio", "X_A", "X_v", "C_A", "C_v", "epsilon", "tau_h", "front_offset",
             "s_u", "top_sigma", "E_exact")
    return {k: to_latex(getattr(d, k)) for k in names}
