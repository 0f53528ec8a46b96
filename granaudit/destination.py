"""Where a subcommand writes (``--out``): checked before any work, so a run never computes
for minutes and then dies on its output (design.md: bad input, one line, exit 2)."""

from __future__ import annotations

import os
import pathlib
import tempfile


def _probe(folder: pathlib.Path, flag: str, what: str) -> None:
    try:
        fd, name = tempfile.mkstemp(dir=folder, prefix=".granaudit-probe-")
        os.close(fd)
        os.remove(name)
    except OSError as exc:
        raise ValueError(f"{flag} {what!r} cannot be written: {exc.strerror or exc}") from None


def writable_folder(path: str, flag: str = "--out") -> pathlib.Path:
    """Create ``path`` (with parents) and prove a file can be written in it."""
    folder = pathlib.Path(path)
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"{flag} must be a folder, got the file {path!r}")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"{flag} {path!r} cannot be created: {exc.strerror or exc}") from None
    _probe(folder, flag, path)
    return folder


def writable_file(path: str, flag: str = "--out") -> pathlib.Path:
    """``path`` names a file whose folder exists and takes a new file (nothing created)."""
    target = pathlib.Path(path)
    if target.is_dir():
        raise ValueError(f"{flag} must name a file, got the folder {path!r}")
    folder = target.parent if str(target.parent) else pathlib.Path(".")
    if not folder.is_dir():
        raise ValueError(f"{flag} {path!r}: the folder {str(folder)!r} does not exist")
    _probe(folder, flag, path)
    return target
