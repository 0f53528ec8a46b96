"""Power counting of [HJK eq. 12] and the exponent algebra [HJK eq. 15] [HJK eq. 16]
[HJK eq. 17] [HJK eq. 18]."""

import sympy as sp

from theory import model as M
from theory.grain_velocity import frequency_relation, power_counting, solve_exponents

p, alpha, beta = M.p, M.alpha, M.beta
A_PSI = -(1 - 1 / p) / 4
VPH = (1 - 1 / p) / 2


def test_paper_beta_relation_is_the_cross_term_with_v_over_omega():
    pc = power_counting(A_PSI, 1 - 1 / p, VPH, M.v_ph / M.omega)
    assert sp.simplify(pc.relations["k/h"] - (sp.Rational(1, 4) - 5 / (4 * p) - 2 * alpha)) == 0


def test_correct_k_makes_the_system_degenerate():
    pc = power_counting(A_PSI, 1 - 1 / p, VPH, M.omega / M.v_ph)
    sol = solve_exponents(pc.relations["k k"], frequency_relation(A_PSI))
    assert sol.rank == 1 and sol.solution is None


def test_paper_solution():
    sol = solve_exponents(sp.Rational(1, 4) - 5 / (4 * p) - 2 * alpha, frequency_relation(A_PSI))
    assert sp.simplify(sol.solution[beta] + (sp.Rational(1, 3) + 1 / p) / 4) == 0
    assert sp.simplify(sol.solution[alpha] - (sp.Rational(1, 6) - 1 / (2 * p))) == 0


def test_dominant_balance_of_eq12():
    """The paper's beta relation is a subdominant term of eq. 12 with k = omega/v_ph."""
    from theory.claims import by_id
    from theory.exponents import exponent
    from theory.grain_velocity import PHYSICAL, dominant_balance

    args = (exponent("displacement"), 1 - 1 / p, exponent("phase_velocity"),
            exponent("frequency"))
    paper = by_id()["text:beta-relation"].asserted["beta"]
    b = dominant_balance(paper, *args)
    assert not b.holds and b.matches and not any(top for _, _, top in b.matches)
    top, relation = b.dominant[PHYSICAL]
    assert top is not None
    assert dominant_balance(relation, *args).holds  # the dominant term's own relation holds
