"""Large-depth asymptotics of the normal mode [HJK eq. 8] [HJK eq. 9] [HJK eq. 10] and its
phase velocity [HJK eq. 11].

Rule (DLMF 10.17.5, A&S 9.2.3): ``H^(1)_nu(z) ~ sqrt(2/(pi z)) exp(i(z - nu pi/2 - pi/4))`` as
z -> oo at fixed nu; the first correction is relative ``(4 nu^2 - 1)/(8 i z)``.
"""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.derivation import Derivation, exponent_of, simplify_positive


def hankel1_leading(nu: sp.Expr, z: sp.Expr) -> sp.Expr:
    """Leading term of H^(1)_nu(z) at large z (DLMF 10.17.5)."""
    return sp.sqrt(2 / (sp.pi * z)) * sp.exp(sp.I * (z - nu * sp.pi / 2 - sp.pi / 4))


def hankel_rule_error(nus, z: float = 500.0) -> float:
    """Largest relative error of DLMF 10.17.5 at argument ``z`` over ``nus`` (20-digit evalf)."""
    worst = 0.0
    for nu in nus:
        exact = sp.hankel1(nu, z).evalf(20)
        approx = hankel1_leading(nu, sp.Float(z, 20)).evalf(20)
        worst = max(worst, float(abs(exact / approx - 1)))
    return worst


def asymptotic_mode(values: dict, frequency: sp.Expr) -> Derivation:
    """``u`` and ``psi`` at large h from ``u = h^xi H^(1)_nu(theta h^gamma)`` [HJK eq. 7]
    [HJK eq. 8] [HJK eq. 9]."""
    d = Derivation("asymptotic expansion")
    xi, gam, th, nu = (values[s] for s in ("xi", "gamma", "theta", "nu"))
    z = th * M.h**gam
    u = d.add("asymptotic expansion", ["eq7"], M.h**xi * hankel1_leading(nu, z),
              "DLMF 10.17.5", key="hankel")
    envelope = simplify_positive(M.h**xi * sp.sqrt(2 / (sp.pi * z)))
    phase = z - nu * sp.pi / 2 - sp.pi / 4 - frequency * M.t
    d.psi = d.add("substitute", ["text:normal-mode"], envelope * sp.exp(sp.I * phase),
                  key="psi")
    d.u, d.envelope, d.phase = u, envelope, phase
    d.amplitude_exponent = d.add("power counting", ["eq9"], exponent_of(envelope, M.h),
                                 key="amplitude")
    return d


def phase_velocity(phase: sp.Expr) -> Derivation:
    """``dh/dt`` on a line of constant phase: ``-Phi_t / Phi_h`` [HJK eq. 11]."""
    d = Derivation("phase velocity")
    d.v_ph = d.add("constant phase", ["eq9"],
                   simplify_positive(-sp.diff(phase, M.t) / sp.diff(phase, M.h)), key="v_ph")
    d.exponent = d.add("power counting", ["eq11"], exponent_of(d.v_ph, M.h), key="exponent")
    return d


def group_velocity(phase: sp.Expr) -> Derivation:
    """Local dispersion relation of the asymptotic mode: ``k = Phi_h``, ``omega = -Phi_t``.

    The family is parametrized by zeta; ``v_g = (d omega/d zeta)/(d k/d zeta)`` at fixed h.
    """
    d = Derivation("group velocity")
    k_loc = sp.diff(phase, M.h)
    w_loc = -sp.diff(phase, M.t)
    v_g = d.add("dispersion relation", ["eq9"],
                simplify_positive(sp.diff(w_loc, M.zeta) / sp.diff(k_loc, M.zeta)))
    d.ratio = simplify_positive(v_g / (w_loc / k_loc))
    # d^2 omega / dk^2 at fixed h: omega is linear in zeta and k is linear in zeta
    d.curvature = simplify_positive(sp.diff(w_loc, M.zeta, 2) * sp.diff(k_loc, M.zeta)
                                    - sp.diff(k_loc, M.zeta, 2) * sp.diff(w_loc, M.zeta))
    return d
