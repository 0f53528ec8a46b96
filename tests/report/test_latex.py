"""report/latex.py: every data string escaped once, the paper's LaTeX made to stand alone.

The round trip (escape -> pdflatex -> pdftotext gives the string back) runs where TeX is
installed; in CI (which installs it) a missing TeX fails instead of skipping.
"""

import os
import re
import shutil
import subprocess
import unicodedata

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from report.latex import (
    LATIN,
    SPECIALS,
    TEX_MINUS,
    UNICODE,
    Tex,
    environment,
    escape,
    paper_math,
    paper_text,
)

ASCII = st.text(alphabet=st.characters(min_codepoint=32, max_codepoint=126), max_size=60)
# Latin-1 letters come back from pdftotext as themselves (accents of Latin Extended-A
# are composed by TeX, e.g. t + caron, and extract as two glyphs)
LETTERS = sorted(c for c in LATIN if ord(c) <= 0xFF and unicodedata.category(c).startswith("L"))
TEXT = st.text(alphabet=st.one_of(st.characters(min_codepoint=32, max_codepoint=126),
                                  st.sampled_from(LETTERS)), max_size=60)
ANY = st.text(max_size=60)
SEQUENCES = sorted(set(SPECIALS.values()) | set(UNICODE.values()) | {r"\allowbreak{}", TEX_MINUS},
                   key=len, reverse=True)


def _bare(tex: str) -> str:
    """The escaped text with every sequence escape() emits removed."""
    tex = re.sub(r"\\texttt\{\[U\+[0-9A-F]{4,6}\]\}", "", tex)
    for seq in SEQUENCES:
        tex = tex.replace(seq, "")
    return tex.replace("{}", "")


@given(ANY)
def test_no_special_survives(s):
    bare = _bare(escape(s))
    assert not set(bare) & set("\\{}$&#^_%~"), bare


@given(ANY)
def test_output_is_printable_ascii_or_latin(s):
    out = escape(s)
    assert all(32 <= ord(c) <= 126 or c in LATIN for c in out), out


@given(ANY)
def test_escaping_twice_is_escaping_once(s):
    once = escape(s)
    assert isinstance(once, Tex)
    assert escape(once) == once


def test_tex_passes_unchanged():
    sympy_latex = Tex(r"\frac{1}{4} \left(1 - \frac{1}{p}\right)")
    assert escape(sympy_latex) is sympy_latex


def test_template_escapes_data_but_not_tex():
    env = environment()
    out = env.from_string(r"\VAR{a} | \VAR{b}").render(a="50% of $x_1$", b=Tex(r"\alpha_1"))
    assert out == r"50\% of \$x\_1\$ | \alpha_1"


def test_paper_math_drops_eqnarray_markup():
    quote = r"v(h)&\propto&h^{-\frac{1}{4}}" "\n" r"\nonumber \\ &+&mg,"
    assert paper_math(quote) == r"v(h) \propto h^{-\frac{1}{4}} + mg"


def test_paper_text_balances_a_cut_dollar_and_resolves_refs():
    assert paper_text(r"$T_{max}\sim h^{0.170}").count("$") == 2
    assert paper_text(r"N\sim h^{0.338}$").startswith("$")
    assert "12" in paper_text(r"into Eq. (\ref{velocity})")


def _tex_or_fail():
    if shutil.which("pdflatex") and shutil.which("pdftotext"):
        return
    if os.environ.get("CI"):
        pytest.fail("CI must have pdflatex and pdftotext (.ci/run installs them)")
    pytest.skip("pdflatex or pdftotext not installed")


@settings(max_examples=5)
@given(st.lists(TEXT.filter(str.strip), min_size=8, max_size=8))
def test_round_trip_through_pdflatex(tmp_path_factory, strings):
    _tex_or_fail()
    folder = tmp_path_factory.mktemp("roundtrip")
    # a sentinel after each string: pdftotext joins a line that ends in "-" to the next as a
    # hyphenated word and drops the "-" (found with the string "-")
    body = "\n".join(rf"\par Q{i}: {escape(s)} |" for i, s in enumerate(strings))
    (folder / "t.tex").write_text(
        "\\documentclass{article}\\usepackage[T1]{fontenc}\\usepackage{textcomp}"
        "\\usepackage{mathptmx}\\begin{document}\\raggedright\\hyphenpenalty=10000"
        "\\exhyphenpenalty=10000\n" + body + "\n\\end{document}\n")
    run = subprocess.run(["pdflatex", "-halt-on-error", "-interaction=nonstopmode",
                          "-no-shell-escape", "t.tex"], cwd=folder, capture_output=True,
                         text=True, timeout=60)
    assert run.returncode == 0, run.stdout[-2000:]
    text = subprocess.run(["pdftotext", "t.pdf", "-"], cwd=folder, capture_output=True,
                          text=True, timeout=60).stdout
    def flat(x: str) -> str:  # a number's sign is typeset as a minus, which extracts as U+2212
        return re.sub(r"\s+", "", unicodedata.normalize("NFKC", x)).replace("\u2212", "-")

    for i, s in enumerate(strings):
        assert flat(f"Q{i}:{s}|") in flat(text), (s, text)


def test_evidence_parts_escape_text_and_keep_math():
    from report.latex import first_clauses, parts_tex

    parts = [["text", r"a \input{x} & b; second"], ["math", r"\frac{1}{p}"],
             ["text", "; third clause that is long"]]
    tex = parts_tex(parts)
    assert r"\input{x}" not in tex and r"$\frac{1}{p}$" in tex
    assert "third" not in first_clauses(parts, 12) and "a " in first_clauses(parts, 12)


def test_prose_typesets_the_checks_ascii_notation():
    from report.latex import prose

    out = prose("X_inf -> oo: 0.1 +- 0.02, |z| <= 3, eta = 1.0342E+8, p in [3, oo)")
    for ascii_sign in ("->", "+-", "<=", "E+8", "oo"):
        assert ascii_sign not in out
    assert r"\pm" in out and r"\le" in out and r"\times 10^{8}" in out and r"\infty" in out


def test_fixed_never_prints_a_negative_zero():
    from report.latex import fixed

    assert fixed(-0.00001) == "0.0000" and fixed(-0.5, 1) == "-0.5"


@pytest.mark.parametrize("text,minus", [
    ("z = -0.8", 1), ("(-0.0740, -0.0835)", 2), ("[-1, 3)", 1), ("x=-.5", 1), (-0.074, 1),
    ("p-1", 0), ("(p-1)(p-3)", 0), ("0.5-1", 0), ("1.2E-3", 0), ("--N 5", 0),
    ("a_very_long_word_with_no_space(-0.5,-0.3)", 2)])
def test_a_numbers_sign_is_a_minus_and_a_hyphen_stays_one(text, minus):
    from report.latex import prose

    out = prose(text)
    assert out.count(TEX_MINUS) == minus, out
    # a hyphen before a digit outside a word, a number or a power of ten's braces
    assert re.search(r"(?<![\w.{])-(\{\})?(\\allowbreak\{\})?\.?\d", out) is None, out


def test_commands_keep_their_hyphens():
    from report.latex import texttt

    assert TEX_MINUS not in texttt("granaudit depth --h-max -1")


def test_the_templates_numbers_are_typeset_with_sensible_digits():
    env = environment()
    out = env.from_string(r"\VAR{h|number} \VAR{e|number(1)} \VAR{z|fixed(1)} \VAR{s|fixed(1)}"
                          ).render(h=1e12, e=3e-6, z=-79628.4, s=-1.53)
    assert out == (r"1\ensuremath{\times 10^{12}} 3\ensuremath{\times 10^{-6}} "
                   r"\ensuremath{-}7.96\ensuremath{\times 10^{4}} \ensuremath{-}1.5")


def test_prose_typesets_the_checks_symbol_names():
    from report.latex import prose

    out = prose("A_max at v_i = 0.1; omega = v/A; chi^2 = 4.45; mu_1; X_inf; theta and a word")
    for sym in (r"\ensuremath{A_{max}}", r"\ensuremath{v_{i}}", r"\ensuremath{\omega}",
                r"\ensuremath{\chi^{2}}", r"\ensuremath{\mu_{1}}", r"\ensuremath{X_{\infty}}",
                r"\ensuremath{\theta}"):
        assert sym in out, (sym, out)
    assert r"\_" not in out and "textasciicircum" not in out
    assert prose("metadata and a theorem") == "metadata and a theorem"  # words stay words


def test_first_clauses_never_cut_inside_parentheses():
    from report.latex import first_clauses

    parts = [["text", "a parameter; 9.8E+9 Pa for d = 1 mm (6.9E+9 Pa if R = 1 mm; Johnson eq. "
                      "4.22); steel 2.2E+11 Pa, a long tail that is cut off here; and more"]]
    out = first_clauses(parts, 60)  # the old cut fell after "R = 1 mm"
    assert out.count("(") == out.count(")") and "Johnson" in out and "more" not in out


def test_prose_typesets_powers_of_symbols_and_the_tilde_of_scaling():
    from report.latex import prose

    out = prose("eta delta^p; delta_1^(p-1); a^(1/p-1); C_nu; P ~ h; v ~ P^1/6; N m^(-3/2)")
    for sym in (r"\ensuremath{\delta^{p}}", r"\ensuremath{\delta_{1}^{p-{}1}}",
                r"\ensuremath{a^{1/p-{}1}}", r"\ensuremath{C_{\nu}}", r"\ensuremath{\sim}",
                r"\ensuremath{m^{\ensuremath{-}3/2}}"):
        assert sym in out, (sym, out)
    assert r"P\textasciicircum{}1/6" in out  # "P^1/6" is ambiguous ASCII: left as written


def test_e_notation_without_a_sign_is_a_power_of_ten_too():
    from report.latex import prose

    assert prose("h = 1e12") == r"h = 1\ensuremath{\times 10^{12}}"
    assert prose("key 3e5a") == "key 3e5a"  # not a number
