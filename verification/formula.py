"""A user's candidate exponent formula in p, parsed without eval.

The text is parsed by Python's ``ast`` into a tree, every node is checked against a
small grammar (numbers, the name p, + - * / **, parentheses, and a few functions), and
the tree is turned into a sympy expression node by node.  Nothing in the text is ever
executed: ``__import__``, attributes, lambdas, subscripts, keywords are refused.
"""

from __future__ import annotations

import ast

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
