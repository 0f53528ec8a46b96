"""The continuum normal modes of [HJK eq. 5] [HJK eq. 6] [HJK eq. 7] [HJK eq. 8] in mpmath,
at any working precision.

The depth function is ``u_zeta(h) = h^xi H^(1)_nu(theta h^gamma)`` [HJK eq. 7] with
``xi = 1/(2p)``, ``gamma = (1 + 1/p)/2``, ``theta = zeta/gamma``, ``nu = xi/gamma = 1/(1+p)``
(text after [HJK eq. 7]); the normal mode is
``psi_zeta(h, t) = u_zeta(h) exp(-i c1 a^(1/(2p) - 1/2) zeta t)`` (text before [HJK eq. 6]).

Every function takes ``dps`` (decimal digits) and works inside ``mp.workdps(dps)``, so the
caller's mpmath precision is restored afterwards; results are mpmath numbers at ``dps``.
Derivatives in h come from the chain rule on mpmath's own Bessel derivatives
(``besselj``/``bessely`` with ``derivative=k``, hypergeometric closed forms), never from
Bessel's equation, so the residual of [HJK eq. 6] is an independent check of eq. 7.
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath as mp


@dataclass(frozen=True)
class ModeIndices:
    """xi, gamma, nu of the text after [HJK eq. 7], as mpmath numbers at the caller's dps."""

    p: object
    xi: object
    gamma: object
    nu: object

    @classmethod
    def of(cls, p) -> ModeIndices:
        """xi = 1/(2p), gamma = 1/2 + xi, nu = xi/gamma = 1/(1+p) (text after [HJK eq. 7])."""
        p = mp.mpf(p)
        if not (mp.isfinite(p) and p > 0):
            raise ValueError(f"p must be finite and > 0, got {p}")
        xi = 1 / (2 * p)
        gamma = mp.mpf(1) / 2 + xi
        return cls(p=p, xi=xi, gamma=gamma, nu=xi / gamma)


def hankel1_derivative(nu, x, k: int = 0):
    """d^k/dx^k H^(1)_nu(x) = J^(k)_nu(x) + i Y^(k)_nu(x), k = 0, 1, 2 (DLMF 10.4.3, 10.6.7)."""
    return mp.mpc(mp.besselj(nu, x, k), mp.bessely(nu, x, k))


def u_zeta(h, zeta, p, dps: int = 30, derivative: int = 0):
    """d^k u_zeta/dh^k for u_zeta(h) = h^xi H^(1)_nu(theta h^gamma), k = 0, 1, 2 [HJK eq. 7].

    With x = theta h^gamma, x' = gamma x / h, x'' = gamma (gamma - 1) x / h^2:
    u' = h^xi (xi/h H + x' H'),  u'' = h^xi (xi (xi-1)/h^2 H + 2 xi x'/h H' + x'' H' + x'^2 H'').
    """
    if derivative not in (0, 1, 2):
        raise ValueError(f"derivative must be 0, 1 or 2, got {derivative!r}")
    with mp.workdps(dps):
        h, zeta = mp.mpf(h), mp.mpf(zeta)
        if not h > 0:
            raise ValueError(f"depth h must be > 0, got {h}")
        with mp.workdps(15):
            ind15 = ModeIndices.of(p)
            log10_x = mp.log10(abs(zeta) / ind15.gamma) + ind15.gamma * mp.log10(h)
        guard = _chain_rule_guard(h, derivative) + max(0, int(mp.ceil(log10_x)))
    with mp.workdps(dps + guard):
        ind = ModeIndices.of(p)
        theta = zeta / ind.gamma
        x = theta * h**ind.gamma
        hx = h**ind.xi
        H0 = hankel1_derivative(ind.nu, x, 0)
        dx = ind.gamma * x / h
        if derivative == 0:
            out = hx * H0
        elif derivative == 1:
            out = hx * (ind.xi / h * H0 + dx * hankel1_derivative(ind.nu, x, 1))
        else:
            H1 = hankel1_derivative(ind.nu, x, 1)
            H2 = hankel1_derivative(ind.nu, x, 2)
            ddx = ind.gamma * (ind.gamma - 1) * x / h**2
            out = hx * (ind.xi * (ind.xi - 1) / h**2 * H0 + 2 * ind.xi / h * dx * H1
                        + ddx * H1 + dx**2 * H2)
    with mp.workdps(dps):
        return +out


def _chain_rule_guard(h, derivative: int) -> int:
    """Extra digits for the chain rule at small h: its terms reach h^-k times the result.

    (u_zeta adds log10(x) more for large x = theta h^gamma: the phase of H is x itself.)

    For h < 1 the k-th derivative's terms are up to h^-k |H| while u^(k) ~ h^(2 gamma - k)
    near the top, so ~ (k + 2) log10(1/h) digits cancel (gamma <= 1); 10 more as margin.
    """
    if derivative == 0 or h >= 1:
        return 10
    return 10 + int(mp.ceil((derivative + 2) * mp.log10(1 / h)))


def mode_frequency(zeta, p, c1=1, a=1, dps: int = 30):
    """omega = c1 a^(1/(2p) - 1/2) zeta, the time factor of psi_zeta (text before [HJK eq. 6])."""
    with mp.workdps(dps):
        p = mp.mpf(p)
        return +(mp.mpf(c1) * mp.mpf(a) ** (1 / (2 * p) - mp.mpf(1) / 2) * mp.mpf(zeta))


def psi_zeta(h, t, zeta, p, c1=1, a=1, dps: int = 30, dh: int = 0, dt: int = 0):
    """d^dh/dh^dh d^dt/dt^dt of psi_zeta(h, t) = u_zeta(h) e^{-i omega t} (before [HJK eq. 6])."""
    if dt not in (0, 1, 2):
        raise ValueError(f"dt must be 0, 1 or 2, got {dt!r}")
    with mp.workdps(dps):
        wt = abs(mode_frequency(zeta, p, c1, a, 15) * mp.mpf(t))
        guard = 5 + (max(0, int(mp.ceil(mp.log10(wt)))) if wt > 0 else 0)  # phase omega t
    with mp.workdps(dps + guard):
        omega = mode_frequency(zeta, p, c1, a, dps + guard)
        out = u_zeta(h, zeta, p, dps + guard, dh) * mp.expj(-omega * mp.mpf(t)) \
            * (-1j * omega) ** dt
    with mp.workdps(dps):
        return +out


def residual_eq6(h, zeta, p, dps: int = 30):
    """Relative residual of [HJK eq. 6] at u = u_zeta: |u'' + s u'/h + zeta^2 h^-s u| / scale.

    s = 1 - 1/p; scale = |u''| + |s u'/h| + |zeta^2 h^-s u| (the sizes of the three terms),
    so the result is the fraction of the terms' size left over: ~10^-dps for a true solution.
    """
    with mp.workdps(dps):
        p_, h_, zeta_ = mp.mpf(p), mp.mpf(h), mp.mpf(zeta)
        s = 1 - 1 / p_
        terms = (u_zeta(h, zeta, p, dps, 2), s / h_ * u_zeta(h, zeta, p, dps, 1),
                 zeta_**2 * h_**(-s) * u_zeta(h, zeta, p, dps, 0))
        scale = sum(abs(t) for t in terms)
        return +(abs(sum(terms)) / scale)


def residual_eq5(h, t, zeta, p, c1=1, a=1, dps: int = 30):
    """Relative residual of [HJK eq. 5] at psi_zeta, with rho/tau1 = 1/c1^2, mu(h) = h^(1-1/p).

    (1/c1^2) psi_tt - a^(1/p-1) (mu psi_h)_h, with (mu psi_h)_h = h^s psi_hh + s h^(s-1) psi_h,
    divided by the sum of the terms' sizes.
    """
    with mp.workdps(dps):
        p_, h_ = mp.mpf(p), mp.mpf(h)
        s = 1 - 1 / p_
        args = (h, t, zeta, p, c1, a, dps)
        lhs = psi_zeta(*args, dt=2) / mp.mpf(c1) ** 2
        k = mp.mpf(a) ** (1 / p_ - 1)
        r1 = k * h_**s * psi_zeta(*args, dh=2)
        r2 = k * s * h_**(s - 1) * psi_zeta(*args, dh=1)
        return +(abs(lhs - r1 - r2) / (abs(lhs) + abs(r1) + abs(r2)))


def hankel_coefficient(nu, k: int):
    """a_k(nu) = (4nu^2 - 1)(4nu^2 - 9)...(4nu^2 - (2k-1)^2) / (k! 8^k)  (DLMF 10.17.1)."""
    c = mp.mpf(1)
    for j in range(1, k + 1):
        c *= (4 * nu**2 - (2 * j - 1) ** 2) / (8 * j)
    return c


def hankel1_asymptotic(nu, x, terms: int = 1, dps: int = 30):
    """sqrt(2/(pi x)) e^{i(x - nu pi/2 - pi/4)} sum_{k<terms} i^k a_k(nu) / x^k (DLMF 10.17.5).

    ``terms = 1`` is the leading form used in [HJK eq. 8]; each extra term lowers the error's
    order in 1/x by one.  For real nu, x > 0 and |nu| <= 1/2 the remainders of the real and
    imaginary sums are bounded by their first neglected terms (DLMF 10.17(iii)).
    """
    with mp.workdps(dps):
        nu, x = mp.mpf(nu), mp.mpf(x)
        guard = 10 + max(0, int(mp.ceil(mp.log10(x))))  # the phase x needs log10(x) more
    with mp.workdps(dps + guard):
        series = mp.fsum(mp.mpc(0, 1) ** k * hankel_coefficient(nu, k) / x**k
                         for k in range(terms))
        out = mp.sqrt(2 / (mp.pi * x)) * mp.expj(x - nu * mp.pi / 2 - mp.pi / 4) * series
    with mp.workdps(dps):
        return +out


def u_zeta_asymptotic(h, zeta, p, terms: int = 1, dps: int = 30):
    """sqrt(2/(pi theta)) h^(xi - gamma/2) e^{i[theta h^gamma - pi nu/2 - pi/4]} [HJK eq. 8].

    ``terms > 1`` multiplies by the next terms of DLMF 10.17.5 in 1/(theta h^gamma).
    """
    with mp.workdps(dps + 20):  # x = theta h^gamma is rounded once; the guard covers the phase
        ind = ModeIndices.of(p)
        h = mp.mpf(h)
        x = mp.mpf(zeta) / ind.gamma * h**ind.gamma
        out = h**ind.xi * hankel1_asymptotic(ind.nu, x, terms, dps + 20)
    with mp.workdps(dps):
        return +out


def asymptotic_relative_error(h, zeta, p, terms: int = 1, dps: int = 40):
    """|u_asymptotic - u_zeta| / |u_zeta| [HJK eq. 8 against eq. 7], computed at ``dps``."""
    with mp.workdps(dps):
        exact = u_zeta(h, zeta, p, dps)
        approx = u_zeta_asymptotic(h, zeta, p, terms, dps)
        return +(abs(approx - exact) / abs(exact))
