"""A disk cache of computed results, keyed by the job, its arguments and the code.

Entries are JSON files written atomically (store/atomic_file.py), so an
interrupted or concurrent writer never leaves half an entry; each holds a sha256 of its
payload, so a corrupt entry is detected, dropped and recomputed.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import pathlib
from functools import lru_cache

import numpy as np

from store.atomic_file import write_text

ROOT = pathlib.Path(__file__).resolve().parents[1]
CODE_PACKAGES = ("theory", "numerics", "verification")


@lru_cache(maxsize=1)
def code_version() -> str:
    """sha256 over the sources that produce results: any edit invalidates the cache."""
    digest = hashlib.sha256()
    for package in CODE_PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):  # subpackages too (theory/checks)
            digest.update(str(path.relative_to(ROOT)).encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def default_folder() -> pathlib.Path:
    env = os.environ.get("GRANAUDIT_CACHE")
    if env:
        return pathlib.Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or pathlib.Path.home() / ".cache"
    return pathlib.Path(base) / "granaudit"


def json_safe(obj):
    """JSON-safe copy of a result: numpy to Python, non-finite floats to None, keys to str."""
    if isinstance(obj, np.ndarray):
        obj = obj.tolist()
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, dict):
        return {str(k): json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def _digest(payload) -> str:
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


class Cache:
    """``get(job, **args)`` / ``put(job, result, **args)`` on a folder of JSON entries."""

    def __init__(self, folder: os.PathLike | None = None):
        self.folder = pathlib.Path(folder) if folder is not None else default_folder()

    def key(self, job: str, **args) -> str:
        return _digest({"job": job, "args": args, "code": code_version()})[:32]

    def path(self, job: str, **args) -> pathlib.Path:
        return self.folder / f"{job}-{self.key(job, **args)}.json"

    def get(self, job: str, **args):
        """The cached result, or None when absent or corrupt (a corrupt file is removed)."""
        path = self.path(job, **args)
        try:
            entry = json.loads(path.read_text())
            intact = entry["sha256"] == _digest(entry["payload"])
            if intact and entry["key"] == self.key(job, **args):
                return entry["payload"]
        except FileNotFoundError:
            return None
        except (OSError, ValueError, KeyError, TypeError):
            pass
        path.unlink(missing_ok=True)
        return None

    @staticmethod
    def intact(path: pathlib.Path) -> bool:
        """Whether the file at ``path`` is a whole entry whose payload matches its checksum."""
        try:
            entry = json.loads(path.read_text())
            return entry["sha256"] == _digest(entry["payload"])
        except (OSError, ValueError, KeyError, TypeError):
            return False

    def get_or_compute(self, job: str, compute, refresh: bool = False, **args):
        """``(payload, cached)``: the entry for (job, args), or ``compute()`` stored under it
        (``refresh``: computed and stored whatever the cache holds)."""
        hit = None if refresh else self.get(job, **args)
        if hit is not None:
            return hit, True
        payload = compute()
        self.put(job, payload, **args)
        return payload, False

    def put(self, job: str, payload, **args) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        entry = {"key": self.key(job, **args), "args": args, "sha256": _digest(payload),
                 "payload": payload}
        write_text(self.path(job, **args), json.dumps(entry, sort_keys=True))


