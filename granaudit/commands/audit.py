"""``granaudit audit``: every claim of the paper with its computed verdict (theory/audit.py).

``--numerics`` lets the harness answer the typed requests of the ``needs-numerics`` claims (the
paper's fitted exponents, Fig. 3) from simulations, cached (verification/decide/verdicts.py); the
symbolic audit runs once.
"""

from __future__ import annotations

from granaudit import executor
from theory.verdict import STYLES


def add_arguments(parser) -> None:
    parser.add_argument("--numerics", action="store_true",
                        help="decide the needs-numerics claims by simulation (cached)")
    parser.add_argument("--asymptotic", action="store_true",
                        help="with --numerics: each exponent claim's verdict as h -> infinity "
                             "too, from the deep propagator to h = 1e12 (verification/measure/"
                             "deep.py, cached)")
    parser.add_argument("--depth-N", type=int, default=None, dest="depth_N",
                        help="with --asymptotic: time-domain depth studies of this many grains "
                             "at the claims' impulse instead of the deep propagator")
    parser.add_argument("--cache-dir", default=None, help="cache folder for --numerics")
    executor.add_arguments(parser)  # where --numerics simulates


def run(args) -> int:
    """Run the audit and present it; exit 0 whenever the audit ran, whatever it found."""
    from granaudit.output import emit_json, emit_table
    from theory.audit import run_audit

    executor.validate(args)
    if not args.numerics and (args.workers is not None or args.scheduler is not None
                              or args.asymptotic):
        raise ValueError("--workers and --scheduler say where --numerics simulates, and "
                         "--asymptotic adds to what it decides: add --numerics")
    if args.depth_N is not None and not args.asymptotic:
        raise ValueError("--depth-N sets the depth of --asymptotic: add it")
    audit, asymptotic = run_audit(), {}
    if args.numerics:
        from granaudit.progress import ProgressBar
        from store.cache import Cache
        from theory.request import asymptotic_requests
        from verification.decide.verdicts import asymptotic_results, numeric_results
        from verification.precision.document import cached_document

        cache = Cache(args.cache_dir)
        with executor.grid_executor(args) as pool, ProgressBar() as bar:
            results = numeric_results(audit.requests(), executor=pool, cache=cache,
                                      progress=bar.stage("simulating the needs-numerics claims"),
                                      precision=cached_document(cache))
            if args.asymptotic:
                asymptotic = asymptotic_results(
                    asymptotic_requests(audit.verdicts), N=args.depth_N, executor=pool,
                    cache=cache, progress=bar.stage("depth studies"),
                    method="deep" if args.depth_N is None else "time")[0]
        audit = audit.with_numerics(results)
    if args.json:
        doc = audit.to_dict()
        if asymptotic:
            from verification.decide.verdicts import with_asymptotic

            doc = with_asymptotic(doc, asymptotic)
        emit_json(doc)
        return 0
    rows = [(v.claim_id, v.verdict, v.summary_line) for v in audit.verdicts]
    emit_table("Hong, Ji & Kim, PRL 82, 3058 (1999): claims and computed verdicts",
               ("claim", "verdict", "evidence"), rows, styles=lambda row: STYLES[row[1]])
    for cid, answer in asymptotic.items():
        print(f"{cid}: {answer.get('verdict', 'undecided')}: "
              f"{answer.get('summary', answer.get('evidence', ''))}")
    summary = ", ".join(f"{k}: {n}" for k, n in audit.summary.items())
    print(f"{summary}  ({audit.seconds:.1f} s)")
    return 0
