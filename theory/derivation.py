"""A derivation as a list of steps, each applying a named rule to named inputs.

Physics Derivation Graph style: the rule names are the vocabulary of the audit (substitute,
expand to first order, continuum limit, match to Bessel's equation, ...).  ``vanishes`` is the
one place where "is this residual zero?" is decided, symbolically first, then at many numeric
points when sympy cannot decide.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

import sympy as sp

from theory.latex import markup, to_latex

RULES = (
    "definition", "substitute", "differentiate", "expand to first order", "equilibrium",
    "continuum limit", "separate variables", "match to Bessel's equation",
    "asymptotic expansion", "constant phase", "power counting", "solve a linear system",
    "dimensional analysis", "unit conversion", "limit", "compare", "integrate",
    "dispersion relation", "statistics",
)


@dataclass(frozen=True)
class Step:
    """One application of a named rule: inputs (names) -> output (a sympy object or a number)."""

    rule: str
    inputs: tuple[str, ...]
    output: object
    note: str = ""
    key: str = ""  # the step's name inside its derivation, for ``Derivation.part``

    def __post_init__(self) -> None:
        if self.rule not in RULES:
            raise ValueError(f"unknown rule {self.rule!r}")

    def to_json(self) -> dict:
        """The step with its output as LaTeX."""
        return {"rule": self.rule, "inputs": list(self.inputs), "latex": to_latex(self.output),
                "note": self.note, "note_parts": markup(self.note)}


@dataclass
class Derivation:
    """A named chain of steps; ``result`` is the output of the last step.

    The name is stable: a derivation several claims rest on is one object under one name.
    """

    name: str
    steps: list[Step] = field(default_factory=list)
    _parts: dict = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def single(cls, name: str, rule: str, inputs, output, note: str = "") -> Derivation:
        """A derivation of one step."""
        d = cls(name)
        d.add(rule, inputs, output, note)
        return d

    def add(self, rule: str, inputs, output, note: str = "", key: str = ""):
        self.steps.append(Step(rule, tuple(inputs), output, note, key))
        return output

    def index(self, key: str | int) -> int:
        """The position of the step named ``key`` (an int is a position already); KeyError
        naming the known keys."""
        if isinstance(key, int):
            return key
        for i, s in enumerate(self.steps):
            if s.key == key:
                return i
        raise KeyError(f"{self.name!r} has no step {key!r}; named: "
                       f"{[s.key for s in self.steps if s.key]}")

    def part(self, first: str | int, last: str | int | None = None) -> Derivation:
        """The steps from the one named ``first`` through the one named ``last`` (default: to
        the end) as a derivation of their own, one object per slice; positions as integers
        are ``first:last`` as a slice."""
        start = self.index(first)
        stop = (len(self.steps) if last is None else
                last if isinstance(last, int) else self.index(last) + 1)
        if (start, stop) not in self._parts:
            which = f"step {start + 1}" if stop == start + 1 else f"steps {start + 1}-{stop}"
            self._parts[start, stop] = Derivation(f"{self.name}, {which}",
                                                  list(self.steps[start:stop]))
        return self._parts[start, stop]

    def to_json(self) -> dict:
        """The name and the steps, each output rendered as LaTeX."""
        return {"name": self.name, "steps": [s.to_json() for s in self.steps]}

    @property
    def result(self):
        return self.steps[-1].output if self.steps else None

    @property
    def rules(self) -> list[str]:
        return [s.rule for s in self.steps]


def _factored_bases(expr: sp.Expr) -> sp.Expr:
    """Powers with their polynomial bases factored, so (g m n + g m)^x splits as (g m)^x (n+1)^x."""
    return expr.replace(lambda e: e.is_Pow and e.base.is_Add and not e.exp.is_Integer,
                        lambda e: sp.factor(e.base) ** e.exp)


def _light(expr: sp.Expr) -> sp.Expr:
    """Expanded form with powers of positive factors split and merged (cheap)."""
    expr = sp.expand_power_base(_factored_bases(expr), force=True)
    return sp.expand(sp.powsimp(expr, force=True))


def tidy(expr: sp.Expr) -> sp.Expr:
    """Cheap normal form for positive symbols: split, denest and merge powers."""
    expr = sp.expand_power_base(sp.sympify(expr), force=True)
    return sp.powsimp(sp.powdenest(expr, force=True), force=True)


def simplify_positive(expr: sp.Expr) -> sp.Expr:
    """Simplify for positive symbols: split and merge powers, then simplify."""
    expr = sp.sympify(expr)
    if expr.is_Atom:
        return expr
    light = _light(expr)
    if light == 0:
        return light
    expr = tidy(expr)
    if expr.is_number or not expr.free_symbols:
        return sp.nsimplify(expr) if expr.is_Float else sp.simplify(expr)
    quick = sp.factor_terms(sp.expand(expr))
    if quick == 0 or quick.is_Symbol or quick.is_Number:
        return quick
    return sp.simplify(expr)


def _random_point(symbols, rng: random.Random) -> dict:
    point = {}
    for s in symbols:
        if s.is_integer:
            point[s] = rng.randint(2, 40)
        else:
            # a 40-digit Float: exact rational powers of integers can overflow sympy
            point[s] = sp.Float(sp.Rational(rng.randint(11, 97), rng.randint(7, 31)), 40)
    return point


def _generic(expr: sp.Expr) -> sp.Expr:
    """Unknown functions and their derivatives replaced by independent positive symbols."""
    expr = expr.doit()
    kinds = (sp.Subs, sp.Derivative, sp.core.function.AppliedUndef)
    atoms = [a for kind in kinds for a in sorted(expr.atoms(kind), key=sp.default_sort_key)]
    # xreplace matches whole subtrees top-down: a higher derivative is one symbol
    return expr.xreplace({a: sp.Symbol(f"_g{i}", positive=True) for i, a in enumerate(atoms)})


def _sampled(expr: sp.Expr, samples: int, seed: int) -> float:
    """Largest |expr| at ``samples`` random rational points of its free symbols, 30 digits."""
    expr = _generic(expr)
    free = sorted(expr.free_symbols, key=str)
    rng = random.Random(seed)
    worst = 0.0
    for _ in range(samples):
        value = complex(sp.N(expr.subs(_random_point(free, rng)), 30))
        worst = max(worst, abs(value))
        if worst >= 1e-20:  # one clearly nonzero point decides
            break
    return worst


def vanishes(expr: sp.Expr, samples: int = 24, seed: int = 1999) -> tuple[bool, str]:
    """Whether ``expr`` is identically zero; returns (answer, how it was decided).

    A cheap normal form first; then one random rational point of all free symbols (p in
    (11/31, 97/7) as 40-digit floats, integers in 2..40) evaluated to 30 digits: a nonzero
    value decides "nonzero"; otherwise full simplification is tried to say "symbolically
    zero"; where sympy cannot decide, ``samples`` random points give the numeric verdict.
    """
    expr = sp.sympify(expr)
    quick = _light(expr)
    if quick == 0:
        return True, "symbolically zero"
    if not quick.free_symbols:
        value = complex(sp.N(quick, 30))
        return abs(value) < 1e-25, f"constant {sp.N(quick, 6)}"
    # 30-digit evaluation: a true zero leaves round-off below 1e-20
    worst = _sampled(quick, 1, seed)
    if worst >= 1e-20:
        return False, f"nonzero (|residual| = {worst:.3g} at a random rational point)"
    if simplify_positive(expr) == 0:
        return True, "symbolically zero"
    worst = _sampled(quick, samples, seed + 1)
    if worst >= 1e-20:
        return False, f"nonzero (|residual| = {worst:.3g} at a random rational point)"
    return True, f"zero at {samples} random numeric points (|residual| < 1e-20)"


def exponent_of(expr: sp.Expr, var: sp.Symbol) -> sp.Expr:
    """The power-law exponent of ``expr`` in ``var`` (``var d/dvar log|expr|``)."""
    expr = tidy(sp.sympify(expr))
    coeff, power = sp.powsimp(expr, force=True).as_coeff_exponent(var)
    if var not in coeff.free_symbols:
        return sp.expand(power)
    return simplify_positive(sp.expand_log(sp.log(sp.Abs(expr)).diff(var) * var, force=True))


def limit_positive(expr: sp.Expr, var: sp.Symbol) -> sp.Expr:
    """``lim expr`` as ``var -> oo`` for a positive product of powers, taken on its logarithm."""
    log_expr = sp.expand(sp.expand_log(sp.log(tidy(expr)), force=True))
    return sp.exp(sp.limit(log_expr, var, sp.oo))
