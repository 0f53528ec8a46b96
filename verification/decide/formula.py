"""A user's candidate exponent formula in p, parsed without eval, and held against measured
exponents at a depth: as h -> infinity from depth studies, or fitted at one chain length.

The text is parsed by Python's ``ast`` into a tree, every node is checked against a
small grammar (numbers, the name p, + - * / **, parentheses, and a few functions), and
the tree is turned into a sympy expression node by node.  Nothing in the text is ever
executed: ``__import__``, attributes, lambdas, subscripts, keywords are refused.
"""

from __future__ import annotations

import ast
import math
from dataclasses import dataclass

import sympy as sp

P = sp.Symbol("p", positive=True)
FUNCTIONS = {"sqrt": sp.sqrt, "log": sp.log, "exp": sp.exp, "Rational": sp.Rational,
             "Abs": sp.Abs}
CONSTANTS = {"p": P, "pi": sp.pi, "E": sp.E}
MAX_LENGTH = 500
MAX_POWER = 64  # |numeric exponent| allowed: 9**9**9 must not hang the parser


def _power(base: sp.Expr, exponent: sp.Expr) -> sp.Expr:
    if exponent.is_number and abs(float(exponent)) > MAX_POWER:
        raise ValueError(f"formula has a power beyond +-{MAX_POWER}")
    return sp.Pow(base, exponent)


_BINARY = {ast.Add: sp.Add, ast.Sub: lambda a, b: a - b, ast.Mult: sp.Mul,
           ast.Div: lambda a, b: a / b, ast.Pow: _power}


def _build(node: ast.AST) -> sp.Expr:
    if isinstance(node, ast.Expression):
        return _build(node.body)
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        return sp.nsimplify(node.value) if isinstance(node.value, float) else sp.Integer(node.value)
    if isinstance(node, ast.Name) and node.id in CONSTANTS:
        return CONSTANTS[node.id]
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        return _BINARY[type(node.op)](_build(node.left), _build(node.right))
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        inner = _build(node.operand)
        return -inner if isinstance(node.op, ast.USub) else inner
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
            and node.func.id in FUNCTIONS and not node.keywords):
        return FUNCTIONS[node.func.id](*(_build(a) for a in node.args))
    what = type(node).__name__
    if isinstance(node, ast.Name):
        what = f"name {node.id!r}"
    raise ValueError(f"formula may use only numbers, p, + - * / ** and "
                     f"{', '.join(FUNCTIONS)}; found {what}")


def parse_formula(text: str) -> sp.Expr:
    """The sympy expression for ``text``, an exponent formula in p (e.g. "-(1 - 1/p)/4")."""
    if not isinstance(text, str) or not text.strip():
        raise ValueError("formula must be a non-empty string")
    if len(text) > MAX_LENGTH:
        raise ValueError(f"formula longer than {MAX_LENGTH} characters")
    try:
        tree = ast.parse(text.replace("^", "**"), mode="eval")
    except SyntaxError as exc:
        raise ValueError(f"formula is not an expression: {exc.msg}") from None
    try:
        expr = _build(tree)
    except (TypeError, ZeroDivisionError) as exc:
        raise ValueError(f"formula cannot be built: {exc}") from None
    if expr.free_symbols - {P}:
        raise ValueError("formula may depend on p only")
    return expr


# ---------------------------------------------------------------------------------------
# A candidate formula against measured exponents, at a depth (design.md: the paper's laws
# are statements as h -> infinity; a fit at one chain length decides only that chain).
# ---------------------------------------------------------------------------------------

PAPER_N = 2000  # the paper's chain: fits over its window, as the sweeps

ASYMPTOTIC_VI = 1e-3  # the depth study's impulse (granaudit depth's default)
PAPER_VI = 0.1  # the fits' impulse (granaudit exponents' default)


@dataclass(frozen=True)
class Depth:
    """Where a formula is decided: ``asymptotic`` (X_inf from the deep propagator to h_max in
    the linear limit, or, with N, from time-domain depth studies of N grains) or ``fit`` (fits
    over [N/100, N/2] at N; ``paper`` is N = PAPER_N)."""

    mode: str
    N: int | None
    label: str
    h_max: float | None = None

    def to_dict(self) -> dict:
        if self.mode == "asymptotic" and self.N is None:
            what = (f"exponent as h -> infinity (correction-to-scaling fit with a free w, deep "
                    f"propagator to h = {self.h_max:.3g}, linear limit)")
        elif self.mode == "asymptotic":
            what = (f"exponent as h -> infinity (correction-to-scaling fit, depth studies of "
                    f"N = {self.N})")
        else:
            what = f"power-law fit over h in [N/100, N/2] at N = {self.N}"
        return {"depth": self.label, "mode": self.mode, "N": self.N, "h_max": self.h_max,
                "what": what}

    @property
    def where(self) -> str:
        """The depth in a few words, for table headers."""
        if self.mode == "asymptotic" and self.N is None:
            return f"h_max {self.h_max:.3g}, v_i -> 0"
        return f"N {self.N}"


def parse_depth(text, N: int | None = None) -> Depth:
    """``asymptotic`` (the deep propagator to H_MAX; with N, time-domain studies of N grains),
    ``paper`` or an integer."""
    text = str(text).strip()
    if text == "asymptotic":
        if N is None:
            from verification.measure.deep import H_MAX

            return Depth("asymptotic", None, "asymptotic", H_MAX)
        return Depth("asymptotic", int(N), "asymptotic")
    if N is not None:
        raise ValueError(f"--N sets the depth studies' length; with --depth {text} the "
                         "depth itself is the chain length")
    if text == "paper":
        return Depth("fit", PAPER_N, "paper")
    try:
        n = int(text)
    except ValueError:
        raise ValueError(f"--depth must be asymptotic, paper or an integer N, got {text!r}"
                         ) from None
    return Depth("fit", n, str(n))


def _fit_rows(results: list[dict]) -> dict:
    out: dict = {}
    for r in results:
        for name, o in r.get("observables", {}).items():
            err = math.hypot(o["stat_err"], o["sys_err"])
            out.setdefault(name, []).append({"p": r["scene"]["p"], "measured": o["exponent"],
                                             "err": err, "deepest": None})
    return out


def _asymptotic_rows(docs: list[dict]) -> dict:
    out: dict = {}
    for d in docs:
        for name, fit in d.get("asymptotic", {}).items():
            deep = d["local"][name][-1]
            out.setdefault(name, []).append({
                "p": d["scene"]["p"], "measured": fit["exponent"], "err": fit["err"],
                "method": fit["method"],
                "deepest": {k: deep[k] for k in ("h", "exponent", "err")}})
    return out


def _failures(docs: list[dict]) -> list[dict]:
    return [{"p": d["scene"]["p"], "reason": d["failed"]} for d in docs if "failed" in d]


def measured(ps, v_i: float, depth: Depth, cache=None, progress=None) -> dict:
    """{"rows": {observable: [{p, measured, err, deepest}]}, "failed": [{p, reason}]}:
    every observable at every p, at ``depth`` (cached like sweeps)."""
    if depth.mode == "asymptotic":
        from verification.runs.depth_studies import deep_studies, studies

        by_p = (deep_studies(ps, depth.h_max, cache=cache, progress=progress) if depth.N is None
                else studies(ps, v_i, depth.N, cache=cache, progress=progress))
        docs = [by_p[float(p)] for p in ps]
        return {"rows": _asymptotic_rows(docs), "failed": _failures(docs)}
    from verification.measure.exponents import depth_scene
    from verification.runs.sweep import sweep_scenes

    results = sweep_scenes([depth_scene(p, v_i, depth.N) for p in ps], cache=cache,
                           progress=progress)
    return {"rows": _fit_rows(results), "failed": _failures(results)}


def candidate_values(expr: sp.Expr, ps) -> list[float]:
    """The candidate exponent at each p, through theory's bridge; not finite: ValueError."""
    from theory.exponents import lambdify_exponent

    fn = lambdify_exponent(expr)
    out = []
    for p in ps:
        try:
            value = float(fn(float(p)))
        except (TypeError, ValueError, ZeroDivisionError, OverflowError):
            value = math.nan
        if not math.isfinite(value):
            raise ValueError(f"formula {expr} has no finite real value at p = {p:g}")
        out.append(value)
    return out


def compare(expr: sp.Expr, rows: list[dict]) -> dict:
    """Points with z = (measured - candidate) / err, the worst point, and the verdict
    (|z| within theory.verdict's Z_BUDGET at every p: agrees)."""
    from theory.verdict import Z_BUDGET

    if not rows:
        raise ValueError("no measured point to compare with")
    want = candidate_values(expr, [r["p"] for r in rows])
    points = []
    for r, c in zip(rows, want, strict=True):
        z = (r["measured"] - c) / r["err"] if r["err"] > 0 else math.nan
        points.append(r | {"candidate": c, "z": z})
    worst = max(points, key=lambda r: abs(r["z"]) if math.isfinite(r["z"]) else math.inf)
    fails = not math.isfinite(worst["z"]) or abs(worst["z"]) > Z_BUDGET
    return {"formula": str(expr), "budget_z": Z_BUDGET, "points": points, "worst": worst,
            "verdict": "disagrees" if fails else "agrees"}


def known_formulas(path=None) -> list[dict]:
    """Every formula the project knows (theory/exponents.py SETS, per observable), plus a
    user's file of lines ``name observable expr`` ('#' starts a comment)."""
    from theory.exponents import OBSERVABLE_EXPONENTS, SETS

    out = [{"name": which, "observable": obs, "formula": table()[exp], "source": "theory"}
           for which, table in SETS.items() for obs, exp in OBSERVABLE_EXPONENTS.items()]
    if path is None:
        return out
    import pathlib

    try:
        lines = pathlib.Path(path).read_text().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"--formulas: cannot read {path}: {exc}") from None
    for number, line in enumerate(lines, 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split(maxsplit=2)
        if len(parts) != 3 or parts[1] not in OBSERVABLE_EXPONENTS:
            raise ValueError(f"--formulas {path}:{number}: want 'name observable expr' with "
                             f"observable one of {', '.join(OBSERVABLE_EXPONENTS)}")
        try:
            expr = parse_formula(parts[2])
        except ValueError as exc:
            raise ValueError(f"--formulas {path}:{number}: {exc}") from None
        out.append({"name": parts[0], "observable": parts[1], "formula": expr,
                    "source": str(path)})
    return out


def rank(formulas: list[dict], by_depth: dict[str, dict]) -> dict:
    """{observable: [entry, ...]}, each formula's worst |z| at every depth, best first
    (ranked by the first depth's worst |z|); ``by_depth``: {label: measured(...)}."""
    out: dict = {}
    first = next(iter(by_depth))
    for f in formulas:
        entry = {"name": f["name"], "formula": str(f["formula"]), "source": f["source"],
                 "depths": {}}
        for label, m in by_depth.items():
            doc = compare(f["formula"], m["rows"][f["observable"]])
            w = doc["worst"]
            entry["depths"][label] = {"worst_p": w["p"], "z": w["z"],
                                      "abs_z": abs(w["z"]), "verdict": doc["verdict"]}
        out.setdefault(f["observable"], []).append(entry)

    def key(e):
        z = e["depths"][first]["abs_z"]
        return z if math.isfinite(z) else math.inf

    return {obs: sorted(entries, key=key) for obs, entries in out.items()}
