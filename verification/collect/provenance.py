"""Provenance of a report: versions, commit, parameters and machine of the run."""

from __future__ import annotations

import importlib.metadata
import os
import platform
import subprocess
import sys
import time

from store.cache import ROOT, code_version

PACKAGES = ("numpy", "scipy", "sympy", "mpmath", "numba", "matplotlib", "python-flint",
            "jinja2", "rich")


def _git(*args: str) -> str:
    try:
        proc = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True,
                              timeout=10)
    except (OSError, subprocess.SubprocessError):
        return ""
    return proc.stdout.strip() if proc.returncode == 0 else ""


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _version(package: str) -> str:
    try:
        return importlib.metadata.version(package)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


def provenance(settings: dict) -> dict:
    """Versions, commit, parameters and machine of this run."""
    dirty = _git("status", "--porcelain", "--untracked-files=no")
    return {
        "granaudit": _version("granaudit"), "python": sys.version.split()[0],
        "packages": {p: _version(p) for p in PACKAGES},
        "commit": _git("rev-parse", "HEAD") or "unknown (not a git checkout)",
        "commit_date": _git("log", "-1", "--format=%cI"), "dirty": bool(dirty),
        "code_version": code_version(), "settings": settings,
        "machine": {"platform": platform.platform(), "cpu": _cpu_model(),
                    "cores": os.cpu_count(), "hostname_hidden": True},
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
    }
