"""Exact re-evaluation of terms and formulas at a point, in Python floats.

This is the independent check behind every answer: every solution a solver reports is re-evaluated
here on the *original* terms (not the compiled, flattened program the search used), and only an
assignment under which the constraint evaluates to true is returned as SAT. Operations follow IEEE
double semantics of Python's ``math`` module; an undefined value (``log(-1)``, ``0/0``) makes every
comparison with it false, so a solver can never pass a point where its constraint is undefined.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from .terms import And, Atom, BoolConst, Formula, Not, Op, Or, Rel, Term, Var, walk_terms


_ADD, _SUB, _MUL, _POW, _CONST, _VAR = Op.ADD, Op.SUB, Op.MUL, Op.POW, Op.CONST, Op.VAR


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

    def __init__(self, point: Mapping[str, float], eq_tolerance: float,
                 params: Mapping[str, float] | None = None) -> None:
        self._point = point
        self._params = {} if params is None else params
        self._eq_tolerance = eq_tolerance
        self._values: dict[int, float] = {}
        self._keep: list[Term] = []  # keeps memoised terms alive so their ids stay unique

    def term(self, t: Term) -> float:
        if t.op is _CONST:  # an atom's constant side: no memo, no walk
            return t.value
        values = self._values
        found = values.get(id(t))
        if found is not None:
            return found
        # post-order over the subterms not yet known (iterative: no recursion limit); constants
        # and variables are valued on sight, not pushed
        stack = [t]
        keep = self._keep
        while stack:
            s = stack[-1]
            args = s.args
            ready = True
            for a in args:
                if id(a) in values:
                    continue
                op = a.op
                if op is _CONST:
                    values[id(a)] = a.value
                elif op is _VAR:
                    values[id(a)] = self._variable(a)  # type: ignore[arg-type]
                else:
                    stack.append(a)
                    ready = False
                    continue
                keep.append(a)
            if not ready:
                continue
            stack.pop()
            if id(s) in values:  # a shared subterm pushed twice
                continue
            op = s.op
            # float sums, differences and products raise nothing: no call to apply_op
            if op is _ADD:
                v = values[id(args[0])] + values[id(args[1])]
            elif op is _SUB:
                v = values[id(args[0])] - values[id(args[1])]
            elif op is _MUL:
                v = values[id(args[0])] * values[id(args[1])]
            elif op is _POW:
                v = _pow(values[id(args[0])], values[id(args[1])])
            elif op is _VAR:
                v = self._variable(s)  # type: ignore[arg-type]
            elif op is Op.PARAM:
                try:
                    v = float(self._params[s.name])  # type: ignore[attr-defined]
                except KeyError:
                    raise KeyError(f"no value for parameter {s.name!r} (bind the problem first)") from None
            else:
                v = apply_op(op, tuple([values[id(a)] for a in args]))
            values[id(s)] = v
            keep.append(s)
        return values[id(t)]

    def _variable(self, v: Var) -> float:
        try:
            return float(self._point[v.name])
        except KeyError:
            raise KeyError(f"assignment has no value for variable {v.name!r}") from None

    def atom(self, a: Atom) -> bool:
        return compare(self.term(a.lhs), a.rel, self.term(a.rhs), self._eq_tolerance)

    def formula(self, f: Formula) -> bool:
        cls = type(f)  # the formula classes are final: exact-class dispatch
        if cls is Atom:
            return self.atom(f)  # type: ignore[arg-type]
        if cls is And:
            return all(map(self.formula, f.args))  # type: ignore[attr-defined]
        if cls is Or:
            return any(map(self.formula, f.args))  # type: ignore[attr-defined]
        if cls is Not:
            return not self.formula(f.arg)  # type: ignore[attr-defined]
        if cls is BoolConst:
            return f.value  # type: ignore[attr-defined]
        raise TypeError(f"not a formula: {f!r}")


def holds(f: Formula, point: Mapping[str, float], eq_tolerance: float = 0.0,
          params: Mapping[str, float] | None = None) -> bool:
    """Whether ``f`` is true at ``point`` (variable name -> value, parameter name -> value in
    ``params``), evaluated exactly."""
    return Evaluator(point, eq_tolerance, params).formula(f)


def value(t: Term, point: Mapping[str, float], params: Mapping[str, float] | None = None) -> float:
    """The value of ``t`` at ``point``, evaluated exactly (NaN where undefined)."""
    return Evaluator(point, 0.0, params).term(t)


def within_domains(variables: tuple[Var, ...], point: Mapping[str, float],
                   bounds: Mapping[str, tuple[float, float]] | None = None) -> bool:
    """Whether every variable's value lies in its domain, or in its entry of ``bounds`` where it
    has one (part of a valid solution)."""
    if not bounds:
        return all(v.lo <= point[v.name] <= v.hi for v in variables)
    for v in variables:
        lo, hi = bounds.get(v.name, (v.lo, v.hi))
        if not lo <= point[v.name] <= hi:
            return False
    return True


# --------------------------------------------------------------------------------------------
# compiled exact checks

_NAN = math.nan


def _sqrt(a: float) -> float:
    return math.sqrt(a) if a >= 0.0 else _NAN


def _periodic(fn):
    def f(a: float) -> float:
        return fn(a) if a - a == 0.0 else _NAN  # finite (sin(inf) raises, sin(nan) is nan)
    return f


def _exp(a: float) -> float:
    try:
        return math.exp(a)
    except OverflowError:
        return _NAN


def _log(a: float) -> float:
    return math.log(a) if a > 0.0 else _NAN


def _min(a: float, b: float) -> float:
    return min(a, b) if not math.isnan(a + b) else _NAN


def _max(a: float, b: float) -> float:
    return max(a, b) if not math.isnan(a + b) else _NAN


def _pow(a: float, b: float) -> float:
    """``math.pow``, NaN where it is undefined or overflows."""
    try:
        return math.pow(a, b)
    except (ValueError, OverflowError):
        return _NAN


_FUNCTIONS = {Op.SQRT: "_sqrt", Op.SIN: "_sin", Op.COS: "_cos", Op.TAN: "_tan", Op.EXP: "_exp", Op.LOG: "_log",
              Op.ABS: "abs", Op.MIN: "_min", Op.MAX: "_max", Op.POW: "_pow"}
_INFIX = {Op.ADD: "+", Op.SUB: "-", Op.MUL: "*"}


class CompiledCheck:
    """The exact evaluation of a constraint and a utility, generated as straight-line Python.

    The same float semantics as :class:`Evaluator` (``math`` functions, NaN where an operator is
    undefined, so every comparison with it is false), generated from the original terms rather
    than from the search's lowered program, so the check stays independent of it; it only saves
    the interpretive overhead of walking the terms for every candidate solution.
    ``check(x, p)`` takes the variable values and the parameter values as sequences in the given
    orders and returns whether the constraint holds and the utility (None without one).
    """

    def __init__(self, constraint: Formula, utility: Term | None, variables: tuple[Var, ...],
                 parameters: tuple, eq_tolerance: float) -> None:
        ns: dict[str, object] = {"_sqrt": _sqrt, "_sin": _periodic(math.sin), "_cos": _periodic(math.cos),
                                 "_tan": _periodic(math.tan), "_exp": _exp, "_log": _log, "_min": _min,
                                 "_max": _max, "_pow": _pow, "NAN": _NAN, "TOL": eq_tolerance}
        var_index = {id(v): i for i, v in enumerate(variables)}
        param_index = {id(p): i for i, p in enumerate(parameters)}
        formulas = _formulas_of(constraint)
        atoms = [f for f in formulas if isinstance(f, Atom)]
        roots: list[Term] = [t for a in atoms for t in (a.lhs, a.rhs)] + ([utility] if utility is not None else [])
        name: dict[int, str] = {}
        lines: list[str] = []
        for i, t in enumerate(walk_terms(roots)):
            n = f"t{i}"
            name[id(t)] = n
            a = [name[id(c)] for c in t.args]
            op = t.op
            if op is Op.VAR:
                expr = f"x[{var_index[id(t)]}]"
            elif op is Op.PARAM:
                expr = f"p[{param_index[id(t)]}]"
            elif op is Op.CONST:
                ns[f"c{i}"] = t.value
                expr = f"c{i}"
            elif op in _INFIX:
                expr = f"{a[0]} {_INFIX[op]} {a[1]}"
            elif op is Op.NEG:
                expr = f"-{a[0]}"
            elif op is Op.DIV:
                expr = f"({a[0]} / {a[1]} if {a[1]} else NAN)"  # x / 0 is undefined, as in apply_op
            else:
                expr = f"{_FUNCTIONS[op]}({', '.join(a)})"
            lines.append(f"{n} = {expr}")
        fname: dict[int, str] = {}
        for i, f in enumerate(formulas):
            n = f"f{i}"
            fname[id(f)] = n
            if isinstance(f, BoolConst):
                expr = repr(f.value)
            elif isinstance(f, Atom):
                lhs, rhs = name[id(f.lhs)], name[id(f.rhs)]
                expr = f"abs({lhs} - {rhs}) <= TOL" if f.rel is Rel.EQ else f"{lhs} {f.rel.value} {rhs}"
            elif isinstance(f, Not):
                expr = f"not {fname[id(f.arg)]}"
            else:
                joiner = " and " if isinstance(f, And) else " or "
                expr = joiner.join(fname[id(g)] for g in f.args)  # type: ignore[attr-defined]
            lines.append(f"{n} = {expr}")
        result = f"{fname[id(constraint)]}, " + (name[id(utility)] if utility is not None else "None")
        src = "def check(x, p):\n" + "".join(f"    {line}\n" for line in lines) + f"    return {result}\n"
        exec(compile(src, "<cnsmt exact check>", "exec"), ns)  # noqa: S102 - generated from the terms above
        self.check = ns.pop("check")  # not left in its own globals (a reference cycle)


def _formulas_of(f: Formula) -> list[Formula]:
    """The distinct subformulas of ``f``, children before parents (iterative)."""
    order: list[Formula] = []
    seen: set[int] = set()
    stack: list[tuple[Formula, bool]] = [(f, False)]
    while stack:
        g, expanded = stack.pop()
        if id(g) in seen:
            continue
        children = [g.arg] if isinstance(g, Not) else list(g.args) if isinstance(g, (And, Or)) else []
        if expanded or not children:
            seen.add(id(g))
            order.append(g)
        else:
            stack.append((g, True))
            stack.extend((c, False) for c in reversed(children) if id(c) not in seen)
    return order
