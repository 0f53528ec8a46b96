"""``granaudit audit``: every claim of the paper with its computed verdict (theory/audit.py).

``--numerics`` lets the harness answer the typed requests of the ``needs-numerics`` claims (the
paper's fitted exponents, Fig. 3) from simulations, cached (verification/verdicts.py); the
symbolic audit runs once.
"""

from __future__ import annotations

from granaudit import executor
from theory.verdict import STYLES


def add_arguments(parser) -> None:
    parser.add_argument("--numerics", action="store_true",
                        help="decide the needs-numerics claims by simulation (cached)")
    parser.add_argument("--cache-dir", default=None, help="cache folder for --numerics")
    executor.add_arguments(parser)  # where --numerics simulates


def run(args) -> int:
    """Run the audit and present it; exit 0 whenever the audit ran, whatever it found."""
    from granaudit.output import emit_json, emit_table
    from theory.audit import run_audit

    executor.validate(args)
    if not args.numerics and (args.workers is not None or args.scheduler is not None):
        raise ValueError("--workers and --scheduler say where --numerics simulates: add it")
    audit = run_audit()
    if args.numerics:
        from granaudit.progress import ProgressBar
        from verification.cache import Cache
        from verification.verdicts import numeric_results

        with executor.grid_executor(args) as pool, ProgressBar() as bar:
            results = numeric_results(audit.requests(), executor=pool,
                                      cache=Cache(args.cache_dir),
                                      progress=bar.stage("simulating the needs-numerics claims"))
        audit = audit.with_numerics(results)
    if args.json:
        emit_json(audit.to_dict())
        return 0
    rows = [(v.claim_id, v.verdict, v.summary_line) for v in audit.verdicts]
    emit_table("Hong, Ji & Kim, PRL 82, 3058 (1999): claims and computed verdicts",
               ("claim", "verdict", "evidence"), rows, styles=lambda row: STYLES[row[1]])
    summary = ", ".join(f"{k}: {n}" for k, n in audit.summary.items())
    print(f"{summary}  ({audit.seconds:.1f} s)")
    return 0
