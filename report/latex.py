"""LaTeX text: escaping of every string from data, and the jinja2 environment.

``Tex`` marks a string that already is LaTeX (sympy's output, our own markup): the
environment escapes every value it prints unless it is a ``Tex``, so data are escaped once
and sympy's LaTeX never twice.  Template syntax, safe beside LaTeX's braces:
``\\VAR{x}``, ``\\BLOCK{for ...}``, ``\\#{comment}``.
"""

from __future__ import annotations

import math
import pathlib
import re

import jinja2

TEMPLATES = pathlib.Path(__file__).parent / "templates"

SPECIALS = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "#": r"\#",
    "^": r"\textasciicircum{}", "_": r"\_", "%": r"\%", "~": r"\textasciitilde{}",
    "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}",
    "`": r"\textasciigrave{}", "'": r"\textquotesingle{}", '"': r"\textquotedbl{}",
    "-": "-{}",  # no -- or --- ligatures (dashes)
}
UNICODE = {
    "±": r"\ensuremath{\pm}", "×": r"\ensuremath{\times}", "−": r"\ensuremath{-}", "–": "--",
    "—": "---",
    "≤": r"\ensuremath{\le}", "≥": r"\ensuremath{\ge}", "≈": r"\ensuremath{\approx}",
    "µ": r"\ensuremath{\mu}", "°": r"\ensuremath{^\circ}", "’": "'", "‘": "`", "“": "``",
    "”": "''", "…": r"\ldots{}", "∞": r"\ensuremath{\infty}", " ": "~",
    "→": r"\ensuremath{\to}", "≪": r"\ensuremath{\ll}", "≫": r"\ensuremath{\gg}",
    "∼": r"\ensuremath{\sim}",
}
# ASCII notation in evidence and data ("h -> oo", "+-", "<=") as the sign it stands for
ASCII_SIGNS = ((" -> oo", " → ∞"), (" -> infinity", " → ∞"), ("->oo", "→∞"), (", oo)", ", ∞)"),
               (" -> ", " → "),
               ("+-", "±"),
               ("<=", "≤"), (">=", "≥"), (" >> ", " ≫ "), (" << ", " ≪ "), (" ~ ", " ∼ "))
# a hyphen-minus as a number's sign, escaped ("-{}0.07", "(-{}3", "= -{}1"; in a long word with
# its break point): not inside a word or number ("p-{}1", "1e-{}4", "0.5-{}1"); typeset as a minus
MINUS = re.compile(r"(?<![\w.])(?<!-\{\})-\{\}(?:\\allowbreak\{\})?(?=\.?\d)")
TEX_MINUS = r"\ensuremath{-}"
# the checks' symbol names in prose, escaped ("A\_max", "v\_i", "omega", "mu\_1", "chi^2",
# "delta^p", "a^(1/p-1)"), as math: a Greek letter's name or one letter, a short subscript (inf:
# infinity), a power (digits not followed by "/", one letter, a Greek name, or a short group)
GREEK = ("alpha|beta|gamma|delta|Delta|epsilon|zeta|eta|theta|lambda|mu|nu|xi|rho|tau|phi|chi|"
         "psi|omega|Omega")
POWER = (rf"\\textasciicircum\{{\}}(\d+(?![/\d])|{GREEK}|[A-Za-z]"
         r"|\((?:[^()\\$]|\\ensuremath\{-\}){1,16}\))")
SYMBOL = re.compile(rf"(?<![\w\\{{])({GREEK}|[A-Za-z])(?:\\_([A-Za-z0-9]{{1,4}}))?(?:{POWER})?"
                    r"(?!\w|\\_|\\textasciicircum)")
# a number in E notation, escaped (1.0342E+8, 2.5E-{}3, 1e12): mantissa, sign, exponent
E_NUMBER = re.compile(r"(?<![\w.])(\d(?:\.\d+)?)[Ee](?:\+|(-)\{\})?0*(\d+)(?!\w|\.\d)")
# Latin-1 and Latin Extended-A letters and signs LaTeX's utf8 input typesets with T1 and
# textcomp (each compiled with pdflatex); the rest of Unicode is written as [U+XXXX]
NOT_SET_UP = {0xAD, 0x126, 0x127, 0x138, 0x13F, 0x140, 0x149, 0x166, 0x167, 0x17F}
LATIN = frozenset(chr(c) for c in range(0xA1, 0x180) if c not in NOT_SET_UP)
LONG_WORD = 24  # characters without a space after which break points are offered


class Tex(str):
    """A string that is LaTeX already: printed as is."""

    __slots__ = ()


def _char(c: str) -> str:
    if c in SPECIALS:
        return SPECIALS[c]
    if c in UNICODE:
        return UNICODE[c]
    if c in "\n\r\t\f\v":
        return " "
    if ord(c) < 32 or ord(c) == 127:
        return ""
    if c in LATIN:
        return c
    if ord(c) > 126:
        return rf"\texttt{{[U+{ord(c):04X}]}}"
    return c


def _breakable(word: str) -> str:
    """Offer line breaks after punctuation inside a long run of characters."""
    if len(word) <= LONG_WORD:
        return "".join(_char(c) for c in word)
    return "".join(_char(c) + (r"\allowbreak{}" if c in ",;/*=+-)]" else "") for c in word)


def escape(value, minus: bool = True) -> Tex:
    """Any value as LaTeX text: specials, control and non-ASCII characters made literal, a
    number's sign a minus (``minus=False``: every hyphen kept, for commands and file names).

    A ``Tex`` passes unchanged (so escaping is never applied twice); None is empty.
    """
    if isinstance(value, Tex):
        return value
    if value is None:
        return Tex("")
    if isinstance(value, float):
        return prose(value)  # a number: E notation typeset too
    text = str(value)
    out = "".join(_breakable(w) if w.strip() else _spaces(w) for w in re.split(r"(\s+)", text))
    out = MINUS.sub(lambda m: TEX_MINUS, out) if minus else out
    return Tex(out.replace(",,", ",{},").replace(",,", ",{},"))  # no ,, ligature


def prose(value) -> Tex:
    """Evidence or other prose from data as LaTeX: ``escape`` (which keeps every character),
    after the ASCII notation of the checks ("h -> oo", "+-", "<=") is turned into the signs
    it stands for, with numbers in E notation typeset as powers of ten and the checks' symbol
    names ("A_max", "v_i", "omega", "mu_1", "chi^2") as symbols."""
    if isinstance(value, Tex) or value is None:
        return escape(value)
    text = number(value) if isinstance(value, float) else str(value)
    for ascii_sign, sign in ASCII_SIGNS:
        text = text.replace(ascii_sign, sign)
    out = E_NUMBER.sub(lambda m: rf"{m[1]}\ensuremath{{\times 10^{{{m[2] or ''}{m[3]}}}}}",
                       escape(text))
    return Tex(SYMBOL.sub(_symbol, out))


def _symbol(m: re.Match) -> str:
    """One matched symbol name as inline math (a lone Latin letter without a subscript or a
    power stays text: it is a word, "a", or a variable already plain)."""
    base, sub, power = m[1], m[2], m[3]
    if len(base) == 1 and not (sub or power):
        return m[0]
    tex = "\\" + base if len(base) > 1 else base
    if sub:
        sub = r"\infty" if sub == "inf" else "\\" + sub if re.fullmatch(GREEK, sub) else sub
        tex += "_{" + sub + "}"
    if power:
        power = power[1:-1] if power.startswith("(") else power
        tex += "^{" + ("\\" + power if re.fullmatch(GREEK, power) else power) + "}"
    return r"\ensuremath{" + tex + "}"


def _spaces(run: str) -> str:
    return " " if run else ""


def number(x, digits: int = 4) -> str:
    """A float for a table: ``digits`` significant digits, "n/a" when missing or not finite."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    if isinstance(x, int):
        return str(x)
    return f"{x:.{digits}g}"


def fixed(x, decimals: int = 4) -> str:
    """A float with fixed decimals (exponents, errors), "n/a" when missing or not finite."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    out = f"{x:.{decimals}f}"
    return out.lstrip("-") if float(out) == 0 else out  # no "-0.0000"


LARGE = 1e4  # a fixed-decimal number this large prints three significant digits (z = -7.96e4)


def tex_number(x, digits: int = 4) -> Tex:
    """``number`` typeset: E notation as a power of ten, the sign a minus (the template's
    ``number`` filter)."""
    return prose(number(x, digits))


def tex_fixed(x, decimals: int = 4) -> Tex:
    """``fixed`` typeset; beyond LARGE in size, three significant digits as a power of ten
    (the template's ``fixed`` filter)."""
    big = isinstance(x, (int, float)) and math.isfinite(x) and abs(x) >= LARGE
    return tex_number(x, 3) if big else escape(fixed(x, decimals))


def texttt(value) -> Tex:
    return Tex(r"\texttt{" + escape(value, minus=False) + "}")


def _finalize(value):
    return escape(value)


def environment() -> jinja2.Environment:
    """jinja2 with LaTeX-safe delimiters; every printed value goes through ``escape``."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)),
        block_start_string=r"\BLOCK{", block_end_string="}",
        variable_start_string=r"\VAR{", variable_end_string="}",
        comment_start_string=r"\#{", comment_end_string="}",
        line_statement_prefix=None, line_comment_prefix="%#",
        trim_blocks=True, lstrip_blocks=True, autoescape=False,
        finalize=_finalize, undefined=jinja2.StrictUndefined, keep_trailing_newline=True,
    )
    env.filters.update(e=escape, tex=Tex, number=tex_number, fixed=tex_fixed, tt=texttt,
                       prose=prose)
    return env


def render(template: str, **context) -> str:
    """Render ``templates/<template>`` with ``context``."""
    return environment().get_template(template).render(**context)


# --- the paper's own LaTeX ----------------------------------------------------------------

# the paper's \label names -> the numbers of the compiled paper (design.md's [HJK eq. N])
PAPER_LABELS = {"vari": 2, "linear": 3, "continuum": 5, "position": 6, "sol": 7, "asymp": 9,
                "ampli": 10, "phase": 11, "velocity": 12, "dis": 13, "vel": 14, "time": 17}


def _refs(tex: str) -> str:
    return re.sub(r"\\ref\{(\w+)\}", lambda m: str(PAPER_LABELS.get(m.group(1), "?")), tex)


def is_math(quote: str) -> bool:
    """Whether a quote is bare math (no ``$``, but commands, sub- or superscripts)."""
    return "$" not in quote and re.search(r"\\[a-zA-Z]|[_^=]", quote) is not None


def paper_math(quote: str) -> Tex:
    """A displayed equation as printed, made to stand alone: eqnarray's ``&``, line breaks,
    ``\\nonumber`` and ``\\label`` removed, the trailing punctuation dropped."""
    tex = re.sub(r"\\nonumber|\\label\{[^}]*\}", "", quote)
    tex = tex.replace("&", " ").replace(r"\\", " ")
    tex = re.sub(r"\s+", " ", tex).strip().rstrip(",.").strip()
    return Tex(_refs(tex))


def paper_text(quote: str) -> Tex:
    """A quoted sentence as printed, its inline math balanced (the quote may cut a $...$)."""
    tex = re.sub(r"\s+", " ", _refs(quote)).strip()
    if tex.count("$") % 2:
        tex = tex + "$" if tex.startswith("$") else "$" + tex
    return Tex(tex)


def parts_tex(parts: list) -> Tex:
    """Evidence split by theory/latex.markup as LaTeX: text escaped, formulas as inline math."""
    return Tex("".join(f"${chunk}$" if kind == "math" else prose(chunk)
                       for kind, chunk in parts))


def first_clauses(parts: list, width: int) -> Tex:
    """The first clauses ("; "-separated) of split evidence, at most ``width`` characters of
    text and formulas (the first clause always; never cut inside parentheses), as LaTeX."""
    out, used, depth = [], 0, 0  # depth: parentheses open in the text so far (never cut there)
    for kind, chunk in parts:
        if kind == "math":
            out.append([kind, chunk])
            used += len(chunk) // 3  # a formula typesets shorter than its source
            continue
        pieces = chunk.split("; ")
        for i, piece in enumerate(pieces):
            if i and depth == 0 and (used + len(piece) > width):
                return parts_tex(out)
            out.append(["text", ("; " if i else "") + piece])
            used += len(piece)
            depth += piece.count("(") - piece.count(")")
    return parts_tex(out)
