"""The code passes ruff as configured in pyproject.toml and cites each equation on its own."""

import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_ruff_passes():
    proc = subprocess.run([sys.executable, "-m", "ruff", "check", str(ROOT)], capture_output=True,
                          text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stdout + proc.stderr


# a citation of several equations at once: "[HJK eqs. 15-18]", "[HJK eq. 10, 15]", "eq. 6 -> eq. 7"
RANGE_CITATION = re.compile(r"\[HJK eqs\b|\[HJK eq\.\s*\d+\s*(?:[-\u2013,]\s*\d|->)")
CITED = (".py", ".md", ".j2", ".toml", ".c")
SELF = pathlib.Path(__file__).resolve()  # its examples of bad citations are the test's own


def _sources():
    for path in sorted(ROOT.rglob("*")):
        rel = path.relative_to(ROOT)
        if path.is_file() and path.suffix in CITED and path != SELF and not any(
                part.startswith(".") or part in ("build", "node_modules") for part in rel.parts):
            yield path


def range_citations(text: str) -> list[str]:
    """The citations in ``text`` that name more than one equation."""
    return [m.group(0) for m in RANGE_CITATION.finditer(text)]


def test_the_range_check_catches_ranges_and_lists():
    assert range_citations("[HJK eqs. 15-18]") and range_citations("[HJK eq. 10, 15]")
    assert range_citations("[HJK eq. 6 -> eq. 7]") and range_citations("[HJK eqs. 5, 12]")
    assert not range_citations("[HJK eq. 15] [HJK eq. 16] [HJK eq. 3, text after]")


def test_each_equation_is_cited_on_its_own():
    """A grep for an equation number finds its code: no "[HJK eqs. 15-18]"."""
    bad = [f"{path.relative_to(ROOT)}:{n}: {hit}"
           for path in _sources()
           for n, line in enumerate(path.read_text(errors="replace").splitlines(), start=1)
           for hit in range_citations(line)]
    assert not bad, "cite each equation on its own ([HJK eq. 15] [HJK eq. 16]):\n" + "\n".join(
        bad)
