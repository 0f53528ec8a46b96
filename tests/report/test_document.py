"""``granaudit report --quick``: the files, the PDF's text, and a hostile title.

One quick report is built per session (cold cache); the hostile-title report reuses its
cache.  Where TeX is missing the PDF checks skip locally and fail in CI (.ci/run installs
latexmk, TeX Live and poppler's pdftotext).
"""

import json
import os
import re
import subprocess
import sys

import pytest

from report.build import pdf_text, tex_available

FIGURES = ("fig1_snapshots", "fig2_leading_peaks", "fig3_exponents", "regime_map",
           "spectrum_convergence", "hankel_accuracy", "depth_running_exponents")
HOSTILE = r"a_b & 100% $x$ \input{injected}"
MARKER = "INJECTED-MARKER-5Q7Z"


def _report(out, cache, *extra):
    proc = subprocess.run([sys.executable, "-m", "granaudit", "report", "--out", str(out),
                           "--quick", "--cache-dir", str(cache), "--json", *extra],
                          capture_output=True, text=True, timeout=300)
    return proc


def _needs_tex():
    if tex_available() and _has_pdftotext():
        return
    if os.environ.get("CI"):
        pytest.fail("CI must install latexmk, TeX Live and pdftotext (.ci/run)")
    pytest.skip("no TeX or pdftotext here")


def _has_pdftotext() -> bool:
    import shutil

    return shutil.which("pdftotext") is not None


def _flat(text: str) -> str:
    return re.sub(r"\s+", " ", text.replace("\u2019", "'"))


@pytest.fixture(scope="session")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("report-cache")


@pytest.fixture(scope="session")
def quick(tmp_path_factory, cache):
    out = tmp_path_factory.mktemp("report")
    proc = _report(out, cache)
    return out, proc


@pytest.mark.slow
def test_quick_report_writes_tex_figures_and_data(quick):
    out, proc = quick
    assert proc.returncode in (0, 1), proc.stderr[-3000:]
    doc = json.loads(proc.stdout)
    assert (out / "audit.tex").exists()
    for name in FIGURES:
        for path in (f"figures/{name}.pdf", f"figures/{name}.png", f"data/{name}.csv"):
            assert (out / path).stat().st_size > 0, path
    assert (out / "data" / "verdicts.csv").read_text().startswith("claim,paper_ref,verdict")
    assert sum(doc["summary"].values()) == len(
        (out / "data" / "verdicts.csv").read_text().splitlines()) - 1
    assert not [p for p in out.rglob("*.tmp")], "half-written files left behind"
    # issue 12 section 4: the depth study's tables behind the section
    for name in ("depth_asymptotic", "depth_verdict_changes"):
        assert len((out / "data" / f"{name}.csv").read_text().splitlines()) > 1, name


@pytest.mark.slow
def test_quick_report_pdf_has_the_verdict_table_and_figures(quick):
    _needs_tex()
    out, proc = quick
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    doc = json.loads(proc.stdout)
    assert doc["pdf"] and doc["pages"] > 5
    assert doc["undefined_references"] == []
    text = _flat(pdf_text(out / "audit.pdf"))
    assert "Verdicts, claim by claim" in text
    assert "# claim where in the paper verdict" in text
    assert "Verdict counts" in text
    for n in range(1, 8):
        assert f"Figure {n}:" in text, n
    assert "Reproduction of the paper's Fig. 1" in text
    assert "Reproduction of the paper's Fig. 2" in text
    # issue 13: a built PDF never says TeX was missing; the default title is not the author
    assert "No TeX installation" not in text
    from report.document import DEFAULT_TITLE

    assert text.count(DEFAULT_TITLE) == 1
    assert "Synthesis" in text and "Findings" in text and "Conclusion" in text
    # the depth study: its section, figure, tables and the synthesis's paragraph
    assert "Asymptotic verdicts: the depth study" in text
    assert "Running exponents d ln X/d ln h against depth h" in text
    assert "Exponents as h → ∞" in text and "How the verdicts of the exponent claims" in text
    assert "What the depth study found." in text and "reused from the cache" in text


@pytest.mark.slow
def test_hostile_title_is_literal_and_reads_no_stray_file(tmp_path, cache, quick):
    _needs_tex()
    (tmp_path / "injected.tex").write_text(MARKER + "\n")
    proc = _report(tmp_path, cache, "--title", HOSTILE)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    doc = json.loads(proc.stdout)
    text = _flat(pdf_text(tmp_path / "audit.pdf"))
    assert HOSTILE in text
    assert MARKER not in text
    assert not [f for f in doc["tex_inputs"] if "injected" in f]
    assert "injected.tex" not in (tmp_path / "audit.log").read_text()


# a hyphen-minus as a number's sign in running text or a table: not in a word, a number, a
# dash (--), a power's braces or a command's name
HYPHEN_NUMBER = re.compile(r"(?<![\w.{^_\\-])-(\{\})?(\\allowbreak\{\})?(?!-)\.?\d")
MATH = re.compile(r"(?<!\\)\$.*?(?<!\\)\$|\\\[.*?\\\]|\\eqbox\{.*|\\texttt\{[^}]*\}", re.S)


def hyphens_before_numbers(tex: str) -> list[str]:
    """The places in ``tex`` outside math and commands where a number's sign is a hyphen."""
    body = tex.split(r"\begin{document}", 1)[-1]
    text = "\n".join(MATH.sub(" ", line) for line in body.splitlines())
    return [text[max(0, m.start() - 30): m.end() + 10] for m in HYPHEN_NUMBER.finditer(text)]


def test_the_minus_scan_finds_a_hyphen_sign_and_passes_math_words_and_dashes():
    assert hyphens_before_numbers(r"\begin{document} z = -{}0.8 and (-3)") != []
    assert len(hyphens_before_numbers(r"\begin{document} z = -{}0.8 and (-3)")) == 2
    clean = (r"\begin{document} z = \ensuremath{-}0.8, $x = -1$, p-{}1, 1e-4, Figs.~1--2,"
             "\n" r"\eqbox{h^{-1/3} = -2} \texttt{--h-max -1}")
    assert hyphens_before_numbers(clean) == []


@pytest.mark.slow
def test_quick_report_typesets_every_numbers_sign_as_a_minus(quick):
    out, _ = quick
    assert hyphens_before_numbers((out / "audit.tex").read_text()) == []


def written_report(folder, build=True):
    """A Report as write_report returns it, without writing one."""
    from report.build import BuildResult
    from report.document import Report
    from report.figures import Figure

    fig = Figure("fig1_snapshots", "figures/fig1_snapshots.pdf", "figures/fig1_snapshots.png",
                 "data/fig1_snapshots.csv")
    result = BuildResult(folder / "audit.pdf", "latexmk", pages=9) if build else None
    return Report(folder, "audit.tex", [fig], ["data/verdicts.csv"], result, {"pdf": 1.5},
                  ["figures/work_precision.pdf"])


def test_report_to_dict_says_what_was_written(tmp_path):
    doc = json.loads(json.dumps(written_report(tmp_path).to_dict()))  # JSON-able as it is
    assert doc["out"] == str(tmp_path) and doc["tex"] == str(tmp_path / "audit.tex")
    assert doc["pdf"] == str(tmp_path / "audit.pdf") and doc["pages"] == 9
    assert doc["pdf_note"] == "" and doc["undefined_references"] == []
    assert doc["figures"] == ["figures/fig1_snapshots.pdf", "figures/fig1_snapshots.png",
                              "figures/work_precision.pdf"]
    assert doc["data"] == ["data/fig1_snapshots.csv", "data/verdicts.csv"]
    assert doc["timings"] == {"pdf": 1.5}
    unbuilt = written_report(tmp_path, build=False).to_dict()
    assert unbuilt["pdf"] is None and unbuilt["pages"] == 0
    assert unbuilt["pdf_note"].startswith("not built: no TeX found; build it with: cd ")


def test_report_json_prints_the_reports_to_dict(tmp_path, monkeypatch, capsys):
    """``granaudit report --json``: Report.to_dict(), with collect's summary and timings."""
    from types import SimpleNamespace

    import report.document
    import verification.collect.bundle
    from granaudit.cli import main

    rep = written_report(tmp_path / "out")
    bundle = SimpleNamespace(audit={"summary": {"holds": 3}}, timings={"sweep": (2.0, True)})
    monkeypatch.setattr(verification.collect.bundle, "collect", lambda **kw: bundle)
    monkeypatch.setattr(report.document, "write_report", lambda *a, **kw: rep)
    assert main(["report", "--out", str(tmp_path / "out"), "--quick", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    expected = rep.to_dict()
    assert {k: doc[k] for k in expected if k != "timings"} == {
        k: v for k, v in expected.items() if k != "timings"}
    assert doc["timings"] == {"sweep": 2.0, "pdf": 1.5} and doc["cached"] == ["sweep"]
    assert doc["summary"] == {"holds": 3} and doc["quick"] is True


def test_bad_out_is_exit_2(tmp_path):
    target = tmp_path / "a-file"
    target.write_text("x")
    proc = subprocess.run([sys.executable, "-m", "granaudit", "report", "--out", str(target)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1


@pytest.mark.slow
def test_full_grid_covers_every_scene_the_verdicts_need():
    """The report's sweep holds every scene verification/decide/verdicts.py asks for (reuse,
    speed)."""
    from theory.audit import run_audit
    from verification.collect.bundle import FULL
    from verification.decide.verdicts import _grid

    need = _grid(run_audit().requests())
    have = {(float(p), float(v), FULL["N"]) for v, ps in FULL["grid"].items() for p in ps}
    assert need <= have, sorted(need - have)
