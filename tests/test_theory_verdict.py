"""Verdict values and the decision rule."""

import pytest

from theory.verdict import VERDICTS, Verdict, decide


def test_decide():
    assert decide(True) == "holds"
    assert decide(False, corrected=True) == "holds-with-correction"
    assert decide(True, regime=True) == "regime-limited"
    assert decide(False) == "fails"


def test_verdict_values():
    assert len(VERDICTS) == 6
    with pytest.raises(ValueError):
        Verdict("x", "true", "")
