"""Numbers to verdicts: the audit's numeric answers (verdicts.py), where the laws hold
(regimes.py), a user's candidate formula (formula.py)."""
