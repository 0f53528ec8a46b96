"""Claims as data: numbering, verbatim quotes, and mutation tests (a changed transcription must
change the computed verdict)."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest
import sympy as sp

from theory import model as M
from theory.audit import check_claim
from theory.claims import CLAIMS, by_id, equations

PAPER = Path(__file__).resolve().parents[2] / "shared" / "paper"
if not PAPER.exists():
    PAPER = Path("/work/shared/paper")
R = sp.Rational
p, n, h, t = M.p, M.n, M.h, M.t


def _tex() -> str:
    files = sorted(PAPER.glob("*.tex"))
    if not files:
        pytest.skip("paper source not available")
    return files[0].read_text()


def _norm(s: str) -> str:
    return re.sub(r"\s+", " ", s).strip()


def _numbered_equations(tex: str) -> list[str]:
    """Bodies of the compiled paper's numbered equations, in order (eqnarray: per line)."""
    out = []
    for env, body in re.findall(r"\\begin\{(equation|eqnarray)\}(.*?)\\end\{\1\}", tex, re.S):
        lines = [body] if env == "equation" else re.split(r"\\\\", body)
        pending = ""
        for line in lines:
            pending += line
            if "\\nonumber" in line:
                continue
            out.append(pending)
            pending = ""
    return out


def test_nineteen_equations_numbered_as_compiled():
    eqs = _numbered_equations(_tex())
    assert len(eqs) == 19
    claims = equations()
    assert [c.paper_ref for c in claims] == [f"eq:{k}" for k in range(1, 20)]
    for k, claim in enumerate(claims):
        assert _norm(claim.quote.replace("\\nonumber \\\\", "\\nonumber")) in _norm(
            eqs[k].replace("\\\\", "")) or _norm(claim.quote) in _norm(eqs[k]), claim.id


def test_every_quote_is_verbatim():
    text = _norm(_tex())
    missing = [c.id for c in CLAIMS if _norm(c.quote) not in text]
    assert not missing


def test_ids_unique_and_refs_well_formed():
    ids = [c.id for c in CLAIMS]
    assert len(ids) == len(set(ids))
    assert all(re.fullmatch(r"eq:\d+|text:[a-z0-9-]+", c.paper_ref) for c in CLAIMS)
    assert all(not hasattr(c, "verdict") for c in CLAIMS)  # no stored verdicts


def _mutate(claim_id, key, value):
    claim = by_id()[claim_id]
    return dataclasses.replace(claim, asserted={**claim.asserted, key: value})


MUTATIONS = [
    ("eq1", "rhs", M.eta * ((M.Delta0 - (M.z_n - M.z_prev)) ** p
                            - (M.Delta0 - (M.z_next - M.z_n)) ** p) - M.m * M.g),
    ("eq2", "psi_n", M.z(n) - n * M.Delta0
     + sp.Sum((M.m * M.g * M.l / M.eta) ** (1 / p), (M.l, 1, n - 1))),
    ("eq3", "rhs", M.mu(n) * (M.psi_n - M.psi_prev) + M.mu(n + 1) * (M.psi_next - M.psi_n)),
    ("text:mu_n", "mu_n", M.mu_1 * n ** (1 - p)),
    ("text:mu_1", "mu_1", M.m * M.g * (M.eta / (M.m * M.g)) ** (1 / p)),
    ("eq4", "scale", (M.m * M.g * n / M.eta) ** p),
    ("eq5", "rhs", M.a ** (1 / p + 1) * sp.Derivative(M.mu(h) * sp.Derivative(M.psi(h, t), h), h)),
    ("eq6", "lhs", sp.Derivative(M.u(h), (h, 2)) + (1 - 1 / p) / h * sp.Derivative(M.u(h), h)
     + M.zeta**2 / h ** (1 + 1 / p) * M.u(h)),
    ("eq7", "u", h ** (-M.xi) * sp.hankel1(M.nu, M.theta * h**M.gamma)),
    ("eq7", "u", h**M.xi * sp.hankel2(M.nu, M.theta * h**M.gamma)),
    ("text:xi", "xi", 1 / p),
    ("text:nu", "nu_p", 1 / (2 + p)),
    ("text:gamma", "gamma_p", R(1, 2) * (1 - 1 / p)),
    ("text:theta", "theta", M.zeta * M.gamma),
    ("eq8", "u", sp.sqrt(2 / (sp.pi * M.theta)) * h ** (M.xi - M.gamma / 2)
     * sp.exp(sp.I * (M.theta * h**M.gamma - sp.pi / 2 * M.nu + sp.pi / 4))),
    ("eq9", "psi", h ** (M.xi - M.gamma / 2) * sp.exp(sp.I * (
        M.zeta / M.gamma * h**M.gamma + M.c_1 * M.a ** (1 / (2 * p) - R(1, 2)) * M.zeta * t))),
    ("eq10", "exponent", R(1, 4) * (1 - 1 / p)),
    ("eq11", "v_ph", M.c_1 * M.a ** (R(1, 2) * (1 / p - 1)) * h ** (R(1, 2) * (1 / p - 1))),
    ("eq12", "rhs", sp.Derivative(M.mu(h) * sp.Derivative(M.psi(h, t), h), h, 2)),
    ("eq13", "amplitude_exponent", -R(1, 4) * (1 + 1 / p)),
    ("text:wavenumber", "k", M.omega / M.v_ph),
    ("text:beta-relation", "beta", M.alpha - R(1, 4) + 1 / (4 * p)),
    ("text:alpha-relation", "alpha", M.beta - R(1, 4) + 1 / (4 * p)),
    ("eq15", "exponent", -R(1, 4) * (R(1, 2) + 1 / p)),
    ("eq16", "exponent", R(1, 6) + 1 / (2 * p)),
    ("eq17", "exponent", R(1, 6) + 1 / (2 * p)),
    ("eq18", "exponent", R(1, 2)),
    ("eq19", "lhs", M.m * M.g * (n + 1)),
    ("intro:elastic-constant", "mu_exponent", 1 - 1 / p),
    ("intro:goddard", "exponent", R(1, 3)),
    ("intro:sinkovits-sen", "exponent", (1 + 1 / p) / 2),
    ("abstract:displacement", "exponent", -R(1, 4) * (1 + 1 / p)),
    ("abstract:grain-velocity", "exponent", -R(1, 4) * (R(1, 2) + 1 / p)),
    ("abstract:phase-velocity", "exponent", R(1, 2) * (1 + 1 / p)),
    ("text:overlap", "delta_n", M.Delta0 - (M.z_n - M.z_prev)),
    ("text:continuum-definitions", "mu_h", h ** (1 - p)),
    ("text:string-speed", "c_1", sp.sqrt(M.rho / M.tau_1)),
    # 1.0098e-3 s is what standard gravity gives, so the mutation is a unit no round g gives
    ("text:units-g", "time_s", R("1.0300e-3")),
    ("text:grain", "mass", R(1, 10)),
    ("text:weak-impulse", "v_i", R(1, 1000)),
    ("text:fig2-caption", "A_max", R("-0.0900")),
    ("text:wavelength-independent-of-p", "d_exponent_dp", 1),
]


@pytest.mark.parametrize("claim_id,key,value", MUTATIONS,
                         ids=[f"{m[0]}:{m[1]}:{i}" for i, m in enumerate(MUTATIONS)])
def test_mutation_changes_verdict(claim_id, key, value):
    original = check_claim(by_id()[claim_id]).verdict
    mutated = check_claim(_mutate(claim_id, key, value)).verdict
    assert mutated != original, (claim_id, original)


def test_mutated_fit_changes_agreement():
    claims = by_id()
    claims["text:fit-period"] = _mutate("text:fit-period", "value", R("0.180"))
    before = check_claim(by_id()["text:fit-agreement"]).verdict
    after = check_claim(claims["text:fit-agreement"], claims).verdict
    assert (before, after) == ("holds", "fails")


def test_ansatz_phase_correction_follows_transcription():
    # eq. 14 is an ansatz (not-checkable either way); what changes is the correction
    as_printed = check_claim(by_id()["eq14"])
    fixed = check_claim(_mutate("eq14", "phase", sp.I * M.k * h - sp.I * M.omega * t
                                + sp.I * M.phi))
    assert as_printed.correction is not None and fixed.correction is None


def test_no_verdict_is_transcribed():
    from theory.verdict import VERDICTS

    source = (Path(__file__).resolve().parents[2] / "theory" / "claims.py").read_text()
    assert not [v for v in VERDICTS if f'"{v}"' in source]


def test_exponents_follow_the_transcribed_beta_relation():
    # with the dominant (degenerate) balance in place of the paper's, eq. 15 has no solution
    claims = by_id()
    claims["text:beta-relation"] = _mutate("text:beta-relation", "beta",
                                           M.alpha - R(1, 4) + 1 / (4 * p))
    before = check_claim(by_id()["eq15"]).verdict
    after = check_claim(claims["eq15"], claims).verdict
    # as printed: right exponents on p < 3 (lattice dispersion), but by a beta relation that is
    # not the dominant balance of eq. 12
    assert (before, after) == ("invalid-derivation", "fails")
