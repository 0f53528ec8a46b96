"""Presentation shared by the subcommands: one JSON document, or a rich table."""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Iterable, Sequence


def _plain(obj):
    """JSON-safe copy: numpy scalars and arrays to Python, non-finite floats to null."""
    if hasattr(obj, "tolist"):
        obj = obj.tolist()
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def emit_json(document) -> None:
    """Print one JSON document on stdout (design.md: ``--json``)."""
    json.dump(_plain(document), sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")


def emit_table(title: str, columns: Sequence[str], rows: Iterable[Sequence], styles=None) -> None:
    """Print a table on the terminal with rich; ``styles`` maps a row to a rich style."""
    from rich.console import Console
    from rich.table import Table

    table = Table(title=title)
    for col in columns:
        table.add_column(col)
    for row in rows:
        style = styles(row) if styles else None
        table.add_row(*(str(c) for c in row), style=style)
    Console().print(table)
