"""Property: at random rational p in (1, 5/2], the leading-pulse laws (theory/leading_pulse.py)
agree with the depth study's exponents as h -> infinity, within the study's errors.

Depth: N = 32000, check-formula's default (a study of two runs, 1.4-3 s; eight examples,
15 s here, so not marked slow), the deepest the default suite can afford.  p = 1 itself is left
out: there the depth study's dt variant (pefrl at 2 dt, dt omega_max = 2.4) is unstable and
the study refuses (NumericalFailure), which tests/golden/exponents.json records.
"""

from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from theory.exponents import OBSERVABLE_EXPONENTS, SETS
from verification.decide.formula import ASYMPTOTIC_VI, compare
from verification.measure.depth import study

N = 32000
P = st.fractions(min_value=Fraction(9, 8), max_value=Fraction(5, 2), max_denominator=8)


def assert_leading_pulse_laws(doc: dict, p) -> None:
    """Every observable's X_inf in ``doc`` agrees with its leading-pulse law at p."""
    laws = SETS["leading-pulse"]()
    for obs, name in OBSERVABLE_EXPONENTS.items():
        fit = doc["asymptotic"][obs]
        row = {"p": float(p), "measured": fit["exponent"], "err": fit["err"]}
        out = compare(laws[name], [row])
        assert out["verdict"] == "agrees", (obs, out["worst"])


@settings(max_examples=8)  # 1.4-3 s each: the profile's derandomization, fewer examples
@given(p=P)
def test_leading_pulse_laws_agree_with_the_depth_study(p):
    doc = study(float(p), ASYMPTOTIC_VI, N)
    assert_leading_pulse_laws(doc, p)



@settings(max_examples=4)  # ~8 s each: the deep propagator to h = 1e12
@given(p=P)
def test_leading_pulse_laws_agree_with_the_deep_propagator(p):
    """The same property as h -> infinity from the deep propagator (linear limit, h = 10 ..
    1e12, corrections fitted freely): a test of the laws, not of one chain length.  Restored
    once the estimator's error covered two corrections of opposite sign (p = 17/8's T_max)."""
    from verification.measure.deep import deep_study

    assert_leading_pulse_laws(deep_study(float(p)), p)
