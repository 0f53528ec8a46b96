"""``granaudit audit``: every claim of the paper with its computed verdict (theory/audit.py)."""

from __future__ import annotations

from theory.verdict import STYLES


def add_arguments(parser) -> None:
    """No options beyond ``--json`` (added by the dispatcher)."""


def run(args) -> int:
    """Run the audit and present it; exit 0 whenever the audit ran, whatever it found."""
    from granaudit.output import emit_json, emit_table
    from theory.audit import run_audit

    audit = run_audit()
    if args.json:
        emit_json(audit.to_json())
        return 0
    rows = [(v.claim_id, v.verdict, v.summary_line) for v in audit.verdicts]
    emit_table("Hong, Ji & Kim, PRL 82, 3058 (1999): claims and computed verdicts",
               ("claim", "verdict", "evidence"), rows, styles=lambda row: STYLES[row[1]])
    summary = ", ".join(f"{k}: {n}" for k, n in audit.summary.items())
    print(f"{summary}  ({audit.seconds:.1f} s)")
    return 0
