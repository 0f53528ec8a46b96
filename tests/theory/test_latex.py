"""sympy to LaTeX on the symbolic side (theory/latex.py) and a Derivation's JSON."""

import sympy as sp

from theory import model as M
from theory.derivation import Derivation
from theory.latex import to_latex, transcription


def test_subscripted_symbols_keep_their_backslash():
    psi_next = sp.Symbol("psi_{n+1}")
    assert to_latex(psi_next) == r"\psi_{n+1}"


def test_dicts_and_sequences():
    assert to_latex({"xi": sp.Rational(1, 2)}) == r"\xi = \frac{1}{2}"
    assert to_latex([1, M.p]) == r"1,\quad p"


def test_transcription_leaves_words_out():
    rows = transcription({"exponent": 1 - 1 / M.p, "observable": "A_max", "flag": True})
    assert [r["key"] for r in rows] == ["exponent"]


def test_derivation_json_and_parts():
    d = Derivation("demo")
    d.add("definition", ["eq1"], M.p)
    d.add("differentiate", ["eq1"], M.p**2, "a note")
    # each step's note also comes split into text and formulas (markup), for the report
    assert d.to_json() == {"name": "demo", "steps": [
        {"rule": "definition", "inputs": ["eq1"], "latex": "p", "note": "", "note_parts": []},
        {"rule": "differentiate", "inputs": ["eq1"], "latex": "p^{2}", "note": "a note",
         "note_parts": [["text", "a note"]]}]}
    assert d.part(1) is d.part(1)  # one object per slice: shared by the claims that use it
    assert d.part(1).name == "demo, step 2" and d.part(0).name == "demo, steps 1-2"


def test_markup_typesets_registered_formulas_only():
    from theory.latex import markup, register

    register("(p - 7)/(9*p)", r"\frac{p - 7}{9 p}")
    register("12", "12")  # a bare number stays text
    parts = markup("exponent (p - 7)/(9*p) at 12 grains")
    assert parts == [["text", "exponent "], ["math", r"\frac{p - 7}{9 p}"],
                     ["text", " at 12 grains"]]
    assert markup(None) == []


def test_transcription_keys_are_labelled_as_symbols_or_words():
    from theory.latex import key_label

    assert key_label("c_1") == "c_{1}" and key_label("psi_n") == r"\psi_{n}"
    assert key_label("v_max") == "v_{max}"
    assert key_label("d2omega_dk2") == r"\partial^{2}\omega/\partial k^{2}"
    assert key_label("mu_exponent") == r"\text{exponent of }\mu"  # not the symbol mu_exponent
    assert key_label("contact_above_grain") == r"\text{contact above grain}"
    rows = transcription({"d2omega_dk2": 0})
    assert "_" not in rows[0]["label"] and "d2omega" not in rows[0]["label"]
