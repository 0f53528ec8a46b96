"""Checks of the abstract and the introduction: the power laws as the paper announces them and
the earlier results it cites."""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.checks.comparison import fmt, formula, power, same
from theory.checks.exponent_algebra import judged
from theory.checks.registry import check, verdict
from theory.derivation import Derivation, exponent_of
from theory.exponents import exponent as _exp
from theory.linearization import force_constant
from theory.mode_chain import mode_chain
from theory.verdict import decide

p, n = M.p, M.n


@check("abstract:displacement")
def _abstract_displacement(c, claims):
    ok = same(c.asserted["exponent"], _exp("displacement"))
    return verdict(c, decide(ok), f"asserted {fmt(c.asserted['exponent'])} vs envelope of eq. 9 "
                   f"{fmt(_exp('displacement'))}", rules=("asymptotic expansion",),
                   derivation=mode_chain().mode.part("amplitude"))


@check("abstract:grain-velocity")
def _abstract_velocity(c, claims):
    a = c.asserted["exponent"]
    ok = same(a, _exp("grain_velocity"))
    note = f"asserted {fmt(a)} vs eq. 15 algebra {fmt(_exp('grain_velocity'))}"
    return judged(c, claims, a, ok, note, "grain_velocity")


@check("abstract:phase-velocity")
def _abstract_phase(c, claims):
    ok = same(c.asserted["exponent"], _exp("phase_velocity"))
    return verdict(c, decide(ok), f"asserted {fmt(c.asserted['exponent'])} vs constant phase of "
                   f"eq. 9: {fmt(_exp('phase_velocity'))}", rules=("constant phase",),
                   derivation=mode_chain().phase.part("exponent"))


@check("abstract:combinations")
def _abstract_combinations(c, claims):
    sub = {sp.Symbol("e_v"): _exp("grain_velocity"), sp.Symbol("e_A"): _exp("displacement"),
           sp.Symbol("e_ph"): _exp("phase_velocity")}
    bad = [k for k in ("frequency", "period", "wavelength")
           if not same(c.asserted[k].subs(sub), _exp(k))]
    return verdict(c, decide(not bad), "omega = v/A, T = A/v, lambda = T v_ph reproduce eqs. "
                   "16-18" if not bad else f"combination does not give {bad}",
                   rules=("substitute",))


@check("intro:goddard")
def _goddard(c, claims):
    e = _exp("phase_velocity").subs(p, c.asserted["p"])
    load = exponent_of(n * M.m * M.g, n)  # static load of contact n is n m g [HJK eq. 19]
    ok = same(e, c.asserted["exponent"]) and same(load, c.asserted["pressure_exponent_in_h"])
    return verdict(c, decide(ok), f"eq. 11 exponent at p=3/2 is {e}; static load ~ n^{load}, so "
                   f"P ~ h and v ~ P^{e}", rules=("substitute", "power counting"))


@check("intro:sinkovits-sen")
def _sinkovits(c, claims):
    ok = same(c.asserted["exponent"], _exp("phase_velocity"))
    return verdict(c, decide(ok), f"asserted {fmt(c.asserted['exponent'])} vs eq. 11 "
                   f"{fmt(_exp('phase_velocity'))}", rules=("constant phase",),
                   derivation=mode_chain().phase.part("exponent"))


@check("intro:elastic-constant")
def _intro_mu(c, claims):
    derived = exponent_of(force_constant(n), n)  # mu_n ~ n^(1-1/p) by linearization
    half_ok = same(derived / 2, _exp("phase_velocity"))
    exact = same(c.asserted["mu_exponent"], derived)
    d = Derivation.single("exponent of the force constant", "power counting", ["eq3"], derived,
                          "exponent of mu_n")
    return verdict(c, decide(exact and half_ok, corrected=half_ok), f"linearized force constant "
                   f"~ {power('h', derived)}, asserted {power('h', c.asserted['mu_exponent'])}; "
                   + formula("sqrt(mu)", sp.sqrt(sp.Symbol("mu")))
                   + f" ~ {power('h', derived / 2)} = v_ph",
                   None if exact else f"mu ~ {power('h', derived)}",
                   ("expand to first order", "power counting"), derivation=d)
