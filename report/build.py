"""Build audit.pdf with latexmk (or pdflatex) in a clean folder that holds only the report.

The source and the figures it names are copied into a fresh temporary folder and compiled
there with ``-no-shell-escape`` and kpathsea's ``openin_any=p`` (no absolute paths, no
parent folders, no dot files), so TeX can read nothing of the output folder but what the
template names: a stray ``injected.tex`` beside the report is never seen.  The log is
checked for undefined references and citations; the PDF is moved into place atomically.
"""

from __future__ import annotations

import os
import pathlib
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field

from store.atomic_file import copy_file

TIMEOUT_S = 300  # a run of pdflatex on this report takes seconds; a hang is an error
UNDEFINED = re.compile(r"(Reference|Citation) `[^']*' on page \d+ undefined|"
                       r"There were undefined references")


@dataclass
class BuildResult:
    """Outcome of one build: the PDF (or None), the engine, pages and problems in the log."""

    pdf: pathlib.Path | None
    engine: str
    pages: int = 0
    undefined: list[str] = field(default_factory=list)
    inputs: list[str] = field(default_factory=list)  # files TeX opened in the build folder
    error: str = ""

    @property
    def ok(self) -> bool:
        return self.pdf is not None and not self.undefined and not self.error


def engine() -> str | None:
    """'latexmk' or 'pdflatex', whichever is installed (latexmk preferred)."""
    for name in ("latexmk", "pdflatex"):
        if shutil.which(name):
            return name
    return None


def tex_available() -> bool:
    return engine() is not None


def how_to_build(folder: pathlib.Path, tex: str = "audit.tex") -> str:
    return f"cd {folder} && latexmk -pdf -halt-on-error -interaction=nonstopmode {tex}"


def _env(folder: pathlib.Path) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("TEXINPUTS", "TEXMF"))}
    env.update(openin_any="p", openout_any="p", TEXMFOUTPUT=str(folder), max_print_line="200",
               SOURCE_DATE_EPOCH=env.get("SOURCE_DATE_EPOCH", "0"))
    return env


def _command(name: str, tex: str) -> list[str]:
    flags = ["-halt-on-error", "-interaction=nonstopmode", "-no-shell-escape", "-recorder"]
    if name == "latexmk":
        return ["latexmk", "-pdf", *flags, tex]
    return ["pdflatex", *flags, tex]


def _pages(pdf: pathlib.Path, log: str) -> int:
    m = re.search(r"Output written on .*? \((\d+) pages?", log, re.S)
    if m:
        return int(m.group(1))
    return len(re.findall(rb"/Type\s*/Page[^s]", pdf.read_bytes()))


def _inputs(build: pathlib.Path, stem: str) -> list[str]:
    fls = build / f"{stem}.fls"
    if not fls.exists():
        return []
    seen = []
    for line in fls.read_text(errors="replace").splitlines():
        if line.startswith("INPUT "):
            path = line[6:].strip()
            if not os.path.isabs(path) or path.startswith(str(build)):
                seen.append(os.path.relpath(os.path.join(build, path), build))
    return sorted(set(seen))


def _run(name: str, build: pathlib.Path, tex: str) -> tuple[int, str]:
    runs = 1 if name == "latexmk" else 2  # pdflatex twice: the references settle
    proc = None
    for _ in range(runs):
        proc = subprocess.run(_command(name, tex), cwd=build, env=_env(build), text=True,
                              capture_output=True, timeout=TIMEOUT_S, stdin=subprocess.DEVNULL)
        if proc.returncode:
            break
    return proc.returncode, proc.stdout + proc.stderr


def build_pdf(folder: pathlib.Path, tex: str = "audit.tex", deps=()) -> BuildResult:
    """Compile ``folder/tex`` (with the files ``deps``, paths relative to ``folder``)."""
    folder = pathlib.Path(folder).resolve()
    name = engine()
    if name is None:
        return BuildResult(None, "none", error="no latexmk or pdflatex; " + how_to_build(folder))
    stem = pathlib.Path(tex).stem
    with tempfile.TemporaryDirectory(prefix="granaudit-tex-") as tmp:
        build = pathlib.Path(tmp)
        for rel in (tex, *deps):
            (build / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(folder / rel, build / rel)
        try:
            code, out = _run(name, build, tex)
        except subprocess.TimeoutExpired:
            return BuildResult(None, name, error=f"{name} ran past {TIMEOUT_S} s")
        log_path = build / f"{stem}.log"
        log = log_path.read_text(errors="replace") if log_path.exists() else out
        if log_path.exists():
            copy_file(log_path, folder / f"{stem}.log")
        pdf = build / f"{stem}.pdf"
        if code or not pdf.exists():
            tail = "\n".join(line for line in log.splitlines() if line.startswith("!"))[:2000]
            return BuildResult(None, name, error=f"{name} failed (exit {code}): {tail}")
        result = BuildResult(folder / f"{stem}.pdf", name, _pages(pdf, log),
                             sorted(set(m.group(0) for m in UNDEFINED.finditer(log))),
                             _inputs(build, stem))
        copy_file(pdf, folder / f"{stem}.pdf")
    return result


def pdf_text(pdf: pathlib.Path) -> str | None:
    """The PDF's text by pdftotext, or None where poppler's pdftotext is not installed."""
    if not shutil.which("pdftotext"):
        return None
    proc = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True,
                          text=True, timeout=60)
    return proc.stdout if proc.returncode == 0 else None
