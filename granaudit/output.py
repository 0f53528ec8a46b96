"""Presentation shared by the subcommands: one JSON document, or a rich table."""

from __future__ import annotations

import json
import sys
from collections.abc import Iterable, Sequence

from store.cache import json_safe


def emit_json(document) -> None:
    """Print one JSON document on stdout (design.md: ``--json``)."""
    json.dump(json_safe(document), sys.stdout, indent=2, allow_nan=False)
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
