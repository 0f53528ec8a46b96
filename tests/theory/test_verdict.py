"""Verdict values and the decision rule."""

import pytest

from theory.verdict import VERDICTS, Verdict, decide


def test_decide():
    assert decide(True) == "holds"
    assert decide(False, corrected=True) == "holds-with-correction"
    assert decide(True, regime=True) == "regime-limited"
    assert decide(False) == "fails"
    assert decide(True, derivation_ok=False) == "invalid-derivation"
    assert decide(True, regime=True, derivation_ok=False) == "invalid-derivation"
    assert decide(False, corrected=True, derivation_ok=False) == "holds-with-correction"


def test_verdict_values():
    assert len(VERDICTS) == 8  # issue 13 added holds-with-tension, invalid-derivation
    assert len(set(VERDICTS)) == len(VERDICTS)
    with pytest.raises(ValueError):
        Verdict("x", "true", "")
