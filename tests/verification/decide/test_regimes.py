"""The regime map against both theories and the claim verdicts (verification/decide/regimes.py)."""

from verification.decide.regimes import beyond, map_against_claims, regime_runs


def point(p, v_i, z, z_alt):
    obs = {"A_max": {"z": z, "z_lattice_dispersion": z_alt}}
    return {"scene": {"p": p, "v_i": v_i}, "observables": obs}


SWEEP = [point(1.0, 0.1, 0.5, 0.5), point(2.0, 0.1, 2.5, 2.5), point(3.0, 0.1, 9.0, 1.0),
         point(4.0, 0.1, 9.0, 1.5)]
AUDIT = {"claims": [{"id": "text:fig3-fit", "verdict": "holds",
                     "request": {"kind": "agreement-up-to", "observables": ["A_max"],
                                 "scenes": {"p_values": [1.0, 2.0], "v_i": 0.1, "N": 2000}}}]}


def test_runs_per_theory():
    runs = regime_runs(SWEEP)
    assert runs["paper"]["A_max"]["0.1"] == [[1.0, 1.0]]
    assert runs["lattice-dispersion"]["A_max"]["0.1"] == [[1.0, 1.0], [3.0, 4.0]]


def test_map_and_claim_budgets_are_counted_apart():
    (row,) = map_against_claims(SWEEP, AUDIT)
    assert (row["points"], row["map_agrees"], row["within_budget"]) == (2, 1, 2)


def test_beyond_the_agreement_claim():
    assert beyond(SWEEP, AUDIT) == {"p_max": 2.0, "points": 2,
                                    "agree": {"paper": 0, "lattice-dispersion": 2}}
