"""``granaudit report --out DIR``: the whole audit as LaTeX, figures, data and (with TeX) PDF.

Collects every result (verification/collect/bundle.py, cached), writes the report (report/), and
prints a summary table: verdict counts, the files, the page count and the wall times.
Exit 0 when the report was written (and built, where TeX exists), 1 when the PDF build
failed or left undefined references, 2 on bad input.
"""

from __future__ import annotations

import pathlib
import time

from granaudit import executor


def add_arguments(parser) -> None:
    parser.add_argument("--out", required=True, help="output folder (created if missing)")
    parser.add_argument("--quick", action="store_true",
                        help="reduced sweeps (p = 1, 1.5, 2, 3 at N = 500): for tests")
    parser.add_argument("--title", default=None, help="the report's title (any text)")
    parser.add_argument("--no-cache", action="store_true", help="recompute everything")
    parser.add_argument("--cache-dir", default=None, help="cache folder (default: "
                        "$GRANAUDIT_CACHE or ~/.cache/granaudit)")
    parser.add_argument("--no-pdf", action="store_true", help="write the .tex only")
    executor.add_arguments(parser)


def _validated(args) -> pathlib.Path:
    executor.validate(args)
    if args.title is not None and not args.title.strip():
        raise ValueError("--title must not be empty")
    from granaudit.destination import writable_folder

    return writable_folder(args.out)


def _summary(doc: dict) -> None:
    from granaudit.output import emit_table
    from theory.verdict import STYLES

    emit_table("granaudit report: verdicts", ("verdict", "claims"),
               [(k, n) for k, n in doc["summary"].items()], styles=lambda r: STYLES[r[0]])
    rows = [("folder", doc["out"]), ("tex", doc["tex"]),
            ("pdf", doc["pdf"] or doc["pdf_note"]), ("pages", doc["pages"]),
            ("figures", len(doc["figures"])), ("wall time", f"{doc['wall_s']:.1f} s"),
            ("cached stages", ", ".join(doc["cached"]) or "none")]
    emit_table("granaudit report: output", ("item", "value"), rows)


def run(args) -> int:
    out = _validated(args)
    from granaudit.output import emit_json
    from granaudit.progress import ProgressBar
    from report.document import write_report
    from store.cache import Cache
    from verification.collect.bundle import collect

    start = time.perf_counter()
    cache = None if args.no_cache else Cache(args.cache_dir)
    with executor.cluster(args) as pool, ProgressBar() as bar:
        bundle = collect(quick=args.quick, cache=cache, progress=bar.tick, workers=args.workers,
                         executor=pool)
        rep = write_report(bundle, out, args.title, build=not args.no_pdf, progress=bar.tick,
                           figure_cache=cache.folder / "figures" if cache else None)
    doc = {  # the written report (report.document.Report.to_dict), and what collect did
        **rep.to_dict(), "summary": bundle.audit["summary"], "quick": args.quick,
        "timings": {**{k: v[0] for k, v in bundle.timings.items()}, **rep.timings},
        "cached": [k for k, v in bundle.timings.items() if v[1]],
        "wall_s": time.perf_counter() - start,
    }
    if args.json:
        emit_json(doc)
    else:
        _summary(doc)
        if rep.build is None and not args.no_pdf:
            print(doc["pdf_note"])
    return 1 if rep.build is not None and not rep.build.ok else 0
