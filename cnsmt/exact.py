"""Exact re-evaluation of terms and formulas at a point, in Python floats.

This is the independent check behind item 9: every solution a solver reports is re-evaluated
here on the *original* terms (not the compiled, flattened program the search used), and only an
assignment under which the constraint evaluates to true is returned as SAT. Operations follow IEEE
double semantics of Python's ``math`` module; an undefined value (``log(-1)``, ``0/0``) makes every
comparison with it false, so a solver can never pass a point where its constraint is undefined.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from .terms import And, Atom, BoolConst, Formula, Not, Op, Or, Rel, Term, Var, walk_terms


def apply_op(op: Op, args: tuple[float, ...]) -> float:
    """One operator on floats; NaN where the operator is undefined or overflows to an error."""
    try:
        if op is Op.ADD:
            return args[0] + args[1]
        if op is Op.SUB:
            return args[0] - args[1]
        if op is Op.NEG:
            return -args[0]
        if op is Op.MUL:
            return args[0] * args[1]
        if op is Op.DIV:
            return args[0] / args[1]
        if op is Op.POW:
            return math.pow(args[0], args[1])
        if op is Op.SQRT:
            return math.sqrt(args[0])
        if op is Op.SIN:
            return math.sin(args[0])
        if op is Op.COS:
            return math.cos(args[0])
        if op is Op.TAN:
            return math.tan(args[0])
        if op is Op.EXP:
            return math.exp(args[0])
        if op is Op.LOG:
            return math.log(args[0])
        if op is Op.ABS:
            return abs(args[0])
        if op is Op.MIN:
            return min(args[0], args[1]) if not math.isnan(args[0] + args[1]) else math.nan
        if op is Op.MAX:
            return max(args[0], args[1]) if not math.isnan(args[0] + args[1]) else math.nan
    except (ValueError, ZeroDivisionError, OverflowError):
        return math.nan
    raise ValueError(f"operator {op} is not evaluable")


def compare(a: float, rel: Rel, b: float, eq_tolerance: float) -> bool:
    """``a rel b``; equality holds within an absolute tolerance (0 means exact)."""
    if rel is Rel.LT:
        return a < b
    if rel is Rel.LE:
        return a <= b
    return abs(a - b) <= eq_tolerance


class Evaluator:
    """Evaluates terms and formulas at one point, memoising shared subterms (the DAG)."""

    def __init__(self, point: Mapping[str, float], eq_tolerance: float) -> None:
        self._point = point
        self._eq_tolerance = eq_tolerance
        self._values: dict[int, float] = {}
        self._keep: list[Term] = []  # keeps memoised terms alive so their ids stay unique

    def term(self, t: Term) -> float:
        values = self._values
        if id(t) in values:
            return values[id(t)]
        for s in walk_terms([t]):
            if id(s) in values:
                continue
            if isinstance(s, Var):
                try:
                    v = float(self._point[s.name])
                except KeyError:
                    raise KeyError(f"assignment has no value for variable {s.name!r}") from None
            elif s.op is Op.CONST:
                v = s.value
            else:
                v = apply_op(s.op, tuple(values[id(a)] for a in s.args))
            values[id(s)] = v
            self._keep.append(s)
        return values[id(t)]

    def atom(self, a: Atom) -> bool:
        return compare(self.term(a.lhs), a.rel, self.term(a.rhs), self._eq_tolerance)

    def formula(self, f: Formula) -> bool:
        if isinstance(f, BoolConst):
            return f.value
        if isinstance(f, Atom):
            return self.atom(f)
        if isinstance(f, Not):
            return not self.formula(f.arg)
        if isinstance(f, And):
            return all(self.formula(g) for g in f.args)
        if isinstance(f, Or):
            return any(self.formula(g) for g in f.args)
        raise TypeError(f"not a formula: {f!r}")


def holds(f: Formula, point: Mapping[str, float], eq_tolerance: float = 0.0) -> bool:
    """Whether ``f`` is true at ``point`` (variable name -> value), evaluated exactly."""
    return Evaluator(point, eq_tolerance).formula(f)


def value(t: Term, point: Mapping[str, float]) -> float:
    """The value of ``t`` at ``point``, evaluated exactly (NaN where undefined)."""
    return Evaluator(point, 0.0).term(t)


def within_domains(variables: tuple[Var, ...], point: Mapping[str, float]) -> bool:
    """Whether every variable's value lies in its domain (part of a valid solution)."""
    return all(v.lo <= point[v.name] <= v.hi for v in variables)
