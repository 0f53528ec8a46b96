"""The paper's claims as data: every displayed equation (numbered as the compiled paper numbers
them, 19 in all) and every formula or quantitative statement of the abstract and the text.

Each claim carries the verbatim LaTeX (``quote``) and ``asserted``: a dict of sympy objects
transcribing what the paper asserts, nothing re-derived.  The checks (theory/audit.py) compare
``asserted`` with what the derivation modules obtain from the model; altering a transcription
(tests/theory/test_claims.py) must change the verdict.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from theory import model as M

R = sp.Rational
p, h, t, a, n, l = M.p, M.h, M.t, M.a, M.n, M.l
D = sp.Derivative
PSI = M.psi(h, t)


@dataclass(frozen=True)
class Claim:
    """One claim: ``paper_ref`` is ``eq:N`` or ``text:<where>``; ``kind`` says how it is judged."""

    id: str
    paper_ref: str
    quote: str
    asserted: dict = field(default_factory=dict)
    kind: str = "equation"  # equation | definition | ansatz | statement | parameter | fit


def _claims() -> list[Claim]:
    c = []
    add = c.append
    # --- abstract -------------------------------------------------------------------------
    add(Claim("abstract:displacement", "text:abstract",
              r"The power-law for grain displacement signal is given by "
              r"$h^{-\frac{1}{4}(1-\frac{1}{p})}$",
              {"exponent": -R(1, 4) * (1 - 1 / p)}, "statement"))
    add(Claim("abstract:grain-velocity", "text:abstract",
              r"the power-law for the grain velocity is "
              r"$h^{-\frac{1}{4}(\frac{1}{3}+\frac{1}{p})}$",
              {"exponent": -R(1, 4) * (R(1, 3) + 1 / p)}, "statement"))
    add(Claim("abstract:phase-velocity", "text:abstract",
              r"the phase velocity power-law $h^{\frac{1}{2}(1-\frac{1}{p})}$",
              {"exponent": R(1, 2) * (1 - 1 / p)}, "statement"))
    add(Claim("abstract:combinations", "text:abstract",
              r"Other depth-dependent power-laws for oscillation frequency, wavelength, and period "
              r"are given by combining above two and the phase velocity power-law",
              {"frequency": sp.Symbol("e_v") - sp.Symbol("e_A"),
               "period": sp.Symbol("e_A") - sp.Symbol("e_v"),
               "wavelength": sp.Symbol("e_A") - sp.Symbol("e_v") + sp.Symbol("e_ph")},
              "statement"))
    # --- introduction ---------------------------------------------------------------------
    add(Claim("intro:goddard", "text:introduction",
              r"the velocity of an elastic impulse scales as $P^{1/6}$ or $h^{1/6}$ for the "
              r"Hertzian chain",
              {"exponent": R(1, 6), "p": M.HERTZ_P, "pressure_exponent_in_h": 1}, "statement"))
    add(Claim("intro:sinkovits-sen", "text:introduction",
              r"the signal velocity $v_{ph}$ scales as $h^{(1-\frac{1}{p})\frac{1}{2}}$ for "
              r"$p\geq 1$ at large $h$",
              {"exponent": (1 - 1 / p) * R(1, 2)}, "statement"))
    add(Claim("intro:elastic-constant", "text:introduction",
              r"$v_{ph}\propto\sqrt{\mu}$, where $\mu$ is the elastic constant which is given by "
              r"$\mu\sim h^{1-p}$",
              {"mu_exponent": 1 - p, "vph_over_sqrt_mu": 0}, "statement"))
    # --- model ----------------------------------------------------------------------------
    add(Claim("eq1", "eq:1",
              r"m\ddot{z}_n&=&\eta[\{\Delta_0-(z_n-z_{n-1})\}^{p}-\{\Delta_0-(z_{n+1}-z_{n})\}^{p}]"
              "\n\\nonumber \\\\ &+&mg,",
              {"rhs": M.eta * ((M.Delta0 - (M.z_n - M.z_prev)) ** p
                               - (M.Delta0 - (M.z_next - M.z_n)) ** p) + M.m * M.g}))
    add(Claim("text:overlap", "text:after-eq1",
              r"the overlap between adjacent grains at $n$th contact is "
              r"$\delta_{n}=\Delta_0-(z_{n+1}-z_{n})$",
              {"delta_n": M.Delta0 - (M.z_next - M.z_n)}, "definition"))
    add(Claim("eq2", "eq:2",
              r"\psi_n=z_n-n\Delta_0+\sum_{l=1}^n\left(\frac{mgl}{\eta}\right)^{1/p},",
              {"psi_n": M.z(n) - n * M.Delta0
               + sp.Sum((M.m * M.g * l / M.eta) ** (1 / p), (l, 1, n)),
               "psi_0": 0}))
    add(Claim("text:change-of-variable", "text:after-eq2",
              r"This change of variable makes Eq. (1) into an equation for the linearized "
              r"horizontal chain",
              {"exactly_linear": True}, "statement"))
    add(Claim("eq3", "eq:3",
              r"m\frac{\partial^2}{\partial t^2}\psi_n=-\mu_n(\psi_n-\psi_{n-1})+\mu_{n+1}"
              r"(\psi_{n+1}-\psi_{n})",
              {"rhs": -M.mu(n) * (M.psi_n - M.psi_prev) + M.mu(n + 1) * (M.psi_next - M.psi_n)}))
    add(Claim("text:mu_n", "text:after-eq3",
              r"$\mu_n=\mu_1n^{1-\frac{1}{p}}$ is the force constant of the $n$th contact",
              {"mu_n": M.mu_1 * n ** (1 - 1 / p)}, "statement"))
    add(Claim("text:mu_1", "text:after-eq3",
              r"$\mu_1=mpg\left(\frac{\eta}{mg}\right)^{1/p}$ is the force constant of the first "
              r"contact",
              {"mu_1": M.m * p * M.g * (M.eta / (M.m * M.g)) ** (1 / p)}, "statement"))
    add(Claim("eq4", "eq:4",
              r"|\psi_n-\psi_{n-1}|\ll\left(\frac{mgn}{\eta}\right)^{1/p}",
              {"bond": M.psi_n - M.psi_prev, "scale": (M.m * M.g * n / M.eta) ** (1 / p)}))
    # --- continuum ------------------------------------------------------------------------
    add(Claim("eq5", "eq:5",
              r"\frac{\rho}{\tau_1}\frac{\partial^2}{\partial t^2}\psi(h,t)=a^{\frac{1}{p}-1}"
              r"\frac{\partial}{\partial h}" "\n"
              r"\left[\mu(h)\frac{\partial}{\partial h}\psi(h,t)\right]",
              {"lhs": M.rho / M.tau_1 * D(PSI, (t, 2)),
               "rhs": a ** (1 / p - 1) * D(M.mu(h) * D(PSI, h), h)}))
    add(Claim("text:continuum-definitions", "text:after-eq5",
              r"$\mu(h)=h^{1-\frac{1}{p}}$ denotes the depth-dependence of force constant, "
              "\n"
              r"and $\rho=m/a$ and $\tau_1=\mu_1a$ are the linear density and the tension of a "
              r"chain at the first contact",
              {"mu_h": h ** (1 - 1 / p), "rho": M.m / a, "tau_1": M.mu_1 * a}, "definition"))
    add(Claim("text:string-speed", "text:after-eq5",
              r"We set $c_1=\sqrt{\tau_1/\rho}$ which is the well-known speed of wave in the "
              r"string of " "\n" r"tension $\tau_1$ and line density $\rho$",
              {"c_1": sp.sqrt(M.tau_1 / M.rho)}, "definition"))
    add(Claim("text:normal-mode", "text:before-eq6",
              r"$\psi_\zeta(h,t)=u_\zeta(h)e^{-ic_1a^{\frac{1}{2p}-\frac{1}{2}}\zeta t}$ as a "
              r"normal mode " "\n" r"solution",
              {"frequency": M.c_1 * a ** (1 / (2 * p) - R(1, 2)) * M.zeta}, "ansatz"))
    add(Claim("eq6", "eq:6",
              r"\frac{d^2}{dh^2}u_\zeta(h)+\frac{1-\frac{1}{p}}{h}\frac{d}{dh}u_\zeta(h)+"
              "\n" r"\frac{\zeta^2}{h^{1-\frac{1}{p}}}u_\zeta(h)=0,",
              {"lhs": D(M.u(h), (h, 2)) + (1 - 1 / p) / h * D(M.u(h), h)
               + M.zeta**2 / h ** (1 - 1 / p) * M.u(h)}))
    # --- Bessel and Hankel ----------------------------------------------------------------
    add(Claim("eq7", "eq:7", r"u_\zeta(h)=h^\xi H_\nu^{(1)}(\theta h^\gamma),",
              {"u": h**M.xi * sp.hankel1(M.nu, M.theta * h**M.gamma)}))
    add(Claim("text:xi", "text:after-eq7", r"\xi =\frac{1}{2p}", {"xi": 1 / (2 * p)},
              "statement"))
    add(Claim("text:gamma", "text:after-eq7",
              r"\gamma=\frac{1}{2}+\xi=\frac{1}{2}\left(1+\frac{1}{p}\right)",
              {"gamma": R(1, 2) + M.xi, "gamma_p": R(1, 2) * (1 + 1 / p)}, "statement"))
    add(Claim("text:theta", "text:after-eq7", r"\theta=\frac{\zeta}{\gamma}",
              {"theta": M.zeta / M.gamma}, "statement"))
    add(Claim("text:nu", "text:after-eq7", r"\nu=\frac{\xi}{\gamma}=\frac{1}{1+p}",
              {"nu": M.xi / M.gamma, "nu_p": 1 / (1 + p)}, "statement"))
    add(Claim("eq8", "eq:8",
              r"u_\zeta(h)\approx \sqrt{\frac{2}{\pi\theta}}h^{\xi-\frac{\gamma}{2}}" "\n"
              r"e^{i[\theta h^\gamma-\frac{\pi}{2}\nu-\frac{\pi}{4}]}",
              {"u": sp.sqrt(2 / (sp.pi * M.theta)) * h ** (M.xi - M.gamma / 2)
               * sp.exp(sp.I * (M.theta * h**M.gamma - sp.pi / 2 * M.nu - sp.pi / 4))}))
    add(Claim("eq9", "eq:9",
              r"\psi_\zeta(h,t)\sim h^{\xi-\frac{\gamma}{2}}"
              r"e^{i\left[\frac{\zeta}{\gamma}h^\gamma-c_1"
              "\n" r"a^{\frac{1}{2p}-\frac{1}{2}}\zeta t\right]}",
              {"psi": h ** (M.xi - M.gamma / 2) * sp.exp(sp.I * (
                  M.zeta / M.gamma * h**M.gamma
                  - M.c_1 * a ** (1 / (2 * p) - R(1, 2)) * M.zeta * t))}))
    add(Claim("eq10", "eq:10",
              r"A(h)\sim h^{\xi-\frac{\gamma}{2}}=h^{-\frac{1}{4}\left(1-\frac{1}{p}\right)}",
              {"exponent_xi_gamma": M.xi - M.gamma / 2, "exponent": -R(1, 4) * (1 - 1 / p)}))
    add(Claim("eq11", "eq:11",
              r"v_{ph}=\frac{dh}{dt}=c_1a^{\frac{1}{2}\left(\frac{1}{p}-1\right)}h^{\frac{1}{2}"
              "\n" r"\left(1-\frac{1}{p}\right)}",
              {"v_ph": M.c_1 * a ** (R(1, 2) * (1 / p - 1)) * h ** (R(1, 2) * (1 - 1 / p))}))
    add(Claim("text:group-velocity", "text:after-eq11",
              r"The group velocity scales as that of phase velocity and the dispersion relation is "
              "\n" r"linear but depth-dependent in this case.",
              {"group_minus_phase_exponent": 0, "d2omega_dk2": 0}, "statement"))
    # --- grain velocity and exponent algebra ----------------------------------------------
    add(Claim("eq12", "eq:12",
              r"\frac{\partial}{\partial t}v(h,t)=\frac{\partial}{\partial h}" "\n"
              r"\left[\mu(h)\frac{\partial}{\partial h}\psi(h,t)\right]",
              {"lhs": D(M.v(h, t), t), "rhs": D(M.mu(h) * D(PSI, h), h)}))
    add(Claim("eq13", "eq:13",
              r"\psi(h,t)\sim h^{-\frac{1}{4}\left(1-\frac{1}{p}\right)}e^{ik(h)h-i\omega(h)t},",
              {"amplitude_exponent": -R(1, 4) * (1 - 1 / p),
               "phase": sp.I * M.k * h - sp.I * M.omega * t}, "ansatz"))
    add(Claim("eq14", "eq:14", r"v(h,t)\sim h^{\beta}e^{ik(h)h-i\omega(h)t+\phi},",
              {"amplitude_exponent": M.beta,
               "phase": sp.I * M.k * h - sp.I * M.omega * t + M.phi}, "ansatz"))
    add(Claim("text:wavenumber", "text:after-eq14",
              r"The depth-dependent wavenumber $k(h)$ is given by $k(h)=v_{ph}(h)/\omega(h)$.",
              {"k": M.v_ph / M.omega}, "definition"))
    add(Claim("text:beta-relation", "text:exponent-derivation",
              r"Substituting Eqs. (\ref{dis}) and (\ref{vel}) into Eq. (\ref{velocity}) gives rise "
              r"to" "\n" r"$\beta=\frac{1}{4}-\frac{5}{4p}-2\alpha$",
              {"beta": R(1, 4) - 5 / (4 * p) - 2 * M.alpha}, "statement"))
    add(Claim("text:alpha-relation", "text:exponent-derivation",
              r"the relation $\omega(h)\sim v(h)/\psi(h)$ yields " "\n"
              r"$\alpha=\beta+\frac{1}{4}-\frac{1}{4p}$",
              {"alpha": M.beta + R(1, 4) - 1 / (4 * p)}, "statement"))
    add(Claim("eq15", "eq:15", r"v(h)&\propto&h^{-\frac{1}{4}\left(\frac{1}{3}+\frac{1}{p}\right)}",
              {"exponent": -R(1, 4) * (R(1, 3) + 1 / p)}))
    add(Claim("eq16", "eq:16", r"\omega(h)&\propto&h^{\frac{1}{6}-\frac{1}{2p}}",
              {"exponent": R(1, 6) - 1 / (2 * p)}))
    add(Claim("eq17", "eq:17",
              r"T(h)= \frac{A(h)}{v(h)}\propto \omega(h)^{-1} \sim h^{-\frac{1}{6}+\frac{1}{2p}}",
              {"exponent": -R(1, 6) + 1 / (2 * p)}))
    add(Claim("eq18", "eq:18", r"\lambda(h)=T(h)v_{ph}(h)\sim h^{1/3}",
              {"exponent": R(1, 3)}))
    add(Claim("text:wavelength-independent-of-p", "text:after-eq18",
              r"characteristic length of oscillation does not depend on contact force within "
              "\n" r"the linear approximation of Eq. (3)",
              {"d_exponent_dp": 0}, "statement"))
    # --- simulation -----------------------------------------------------------------------
    add(Claim("text:chain-length", "text:simulation",
              r"we choose a vertical chain of $N=2\times10^3$ grains",
              {"N": 2000}, "parameter"))
    add(Claim("text:gear", "text:simulation",
              r"As a calculational tool, we use the third-order Gear predictor-corrector "
              r"algorithm",
              {"order": 3}, "statement"))
    add(Claim("text:units-g", "text:simulation",
              r"We choose $10^{-5}$m, $2.36\times10^{-5}$kg, and $1.0102\times 10^{-3}$s as the "
              r"units of distance, " "\n" r"mass, and time, respectively. These units gives the "
              r"gravitational acceleration $g=1$.",
              {"length_m": R("1e-5"), "mass_kg": R("2.36e-5"), "time_s": R("1.0102e-3"), "g": 1},
              "parameter"))
    add(Claim("text:grain", "text:simulation", r"We set the grain diameter 100, mass 1",
              {"diameter": 100, "mass": 1}, "parameter"))
    add(Claim("text:elastic-constant", "text:simulation",
              r"the elastic constant $\eta$ of Eq. (1) is given by " "\n"
              r"$\eta=(1+p)b$, where $b$ depending on modulus is chosen as 5657",
              {"eta": (1 + p) * 5657, "b": 5657}, "parameter"))
    add(Claim("eq19", "eq:19", r"mgn=\eta\delta^{p}_{n}",
              {"lhs": M.m * M.g * n, "rhs": M.eta * M.delta_n ** p,
               "contact_above_grain": n + 1}))
    add(Claim("text:weak-impulse", "text:simulation",
              r"we choose a rather weak initial impulse $v_i=0.1$ in our program units",
              {"v_i": R(1, 10)}, "parameter"))
    add(Claim("text:impulse-regime", "text:simulation",
              r"There is a regime of " "\n"
              r"initial impulse in which the signal follows the same power-laws.",
              {"p": M.HERTZ_P, "v_i": R(1, 10)}, "statement"))
    add(Claim("text:fig1-correspondence", "text:simulation-results",
              r"The leading amplitude of displacement " "\n"
              r"of each signal in Fig. 1(a) corresponds to the leading part of each velocity "
              r"signal in Fig. 1(b).",
              {"p": M.HERTZ_P, "v_i": R(1, 10)}, "statement"))
    fits = (("text:fit-displacement", "A_max", r"$A_{max}(h)\propto h^{-0.0835\pm0.0003}$",
             "-0.0835", "0.0003"),
            ("text:fit-grain-velocity", "v_max", r"$v_{max}(h)\propto h^{-0.2500\pm0.0001}$",
             "-0.2500", "0.0001"),
            ("text:fit-period", "T_max", r"$T_{max}\sim h^{0.170\pm0.002}", "0.170", "0.002"),
            ("text:fit-wavelength", "N_lead", r"N\sim h^{0.338\pm0.004}$", "0.338", "0.004"))
    for cid, obs, quote, value, err in fits:
        add(Claim(cid, "text:simulation-results", quote,
                  {"observable": obs, "value": R(value), "err": R(err), "p": M.HERTZ_P,
                   "v_i": R(1, 10)}, "fit"))
    add(Claim("text:fit-agreement", "text:simulation-results",
              r"These values are in good agreement with " "\n"
              r"theoretical predictions for the Hertzian $p=3/2$.",
              {"p": M.HERTZ_P}, "statement"))
    add(Claim("text:fig2-caption", "text:figure-captions",
              r"Slopes of the straight lines are $-0.0835$ (displacement) and $-0.250$ (velocity)",
              {"A_max": R("-0.0835"), "v_max": R("-0.250")}, "statement"))
    add(Claim("text:fig3-fit", "text:simulation-results",
              r"One can see a very nice fit to the theoretical curves up to $p=2$.",
              {"observables": ("A_max", "v_max"), "p_max": 2}, "fit"))
    add(Claim("text:fig3-deviation", "text:simulation-results",
              r"For large " "\n" r"values of $p$, the deviation from theory occurs especially in "
              r"grain velocity.",
              {"observables": ("A_max", "v_max"), "p_min": 2}, "fit"))
    add(Claim("text:fig3-cause", "text:simulation-results",
              r"This is understandable " "\n"
              r"because nonlinearity becomes stronger as $p$ increases and grain velocity "
              r"contains more " "\n" r"nonlinearity than displacement.",
              {"observables": ("v_max",), "p_min": 2, "cause": "nonlinearity"}, "statement"))
    # --- conclusion -----------------------------------------------------------------------
    add(Claim("conclusion:dispersive", "text:conclusion",
              r"the propagating feature in vertical chain is dispersive due to gravity " "\n"
              r"even though total energy and momentum are conserved.",
              {"g": 1, "horizontal_g": 0}, "statement"))
    add(Claim("conclusion:no-soliton", "text:conclusion",
              r"Therefore, the signal is no longer a soliton which is " "\n"
              r"the propagating mode in horizontal chain",
              {"g": 1, "horizontal_g": 0}, "statement"))
    return c


CLAIMS: tuple[Claim, ...] = tuple(_claims())


def by_id() -> dict[str, Claim]:
    """The claims keyed by id."""
    return {c.id: c for c in CLAIMS}


def equations() -> list[Claim]:
    """The displayed equations, in the paper's numbering (1 to 19)."""
    eqs = [c for c in CLAIMS if c.paper_ref.startswith("eq:")]
    return sorted(eqs, key=lambda c: int(c.paper_ref[3:]))
