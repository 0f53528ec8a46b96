"""A file written atomically: readers see the old file or the whole new one, never half.

The content goes to a temporary file in the destination's folder (same file system), is
flushed to disk, and is renamed over the destination (``os.replace``); on any error or
interruption the temporary file is removed and the destination is left as it was.  Every
writer of results (cache entries, tables, figures, reports, series) goes through here.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import tempfile
from collections.abc import Callable


def write_file(path: os.PathLike | str, fill: Callable[[pathlib.Path], object]) -> pathlib.Path:
    """Atomically create ``path`` by ``fill(tmp)``, which writes the content to ``tmp``.

    ``tmp`` ends with the destination's suffix (so np.savez and savefig keep their format).
    """
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.",
                                suffix=f".tmp{path.suffix}")
    os.close(fd)
    tmp = pathlib.Path(name)
    try:
        fill(tmp)
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_text(path: os.PathLike | str, text: str) -> pathlib.Path:
    """Atomically write ``text`` (UTF-8) to ``path``."""
    return write_file(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def copy_file(src: os.PathLike | str, dst: os.PathLike | str) -> pathlib.Path:
    """Atomically copy the file ``src`` to ``dst``."""
    return write_file(dst, lambda tmp: shutil.copyfile(src, tmp))
