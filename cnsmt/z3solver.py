"""z3 behind the solver interface, for comparisons (the optional ``bench`` extra).

Terms map to z3 real arithmetic (bound parameters as exact constants): ``+ - * /``, integer powers, ``sqrt`` as a fresh ``s >= 0`` with
``s * s == arg``, ``abs``/``min``/``max`` as if-then-else. z3 has no ``sin``, ``cos``, ``tan``,
``exp`` or ``log``; problems using them raise :class:`UnsupportedByZ3`. A utility is evaluated at
the solution but not optimised (z3's optimiser handles linear objectives only). ``work_budget``
maps to z3's deterministic resource limit (``rlimit``). Models are converted to floats and checked
exactly like every other solver's; a model that fails the float check is reported as UNKNOWN.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from typing import Any

from .problem import DEFAULT_EQ_TOLERANCE, Problem, Result, Status, check_budgets, verified
from .terms import And, Atom, BoolConst, Formula, Not, Op, Or, Param, Rel, Term, Var, walk_terms


class UnsupportedByZ3(ValueError):
    """The problem uses an operator z3 cannot express."""


def _import_z3() -> Any:
    try:
        import z3
    except ImportError:
        raise ImportError("Z3Solver needs the z3 solver: pip install 'witsch-decisions[bench]' "
                          "(or pip install z3-solver)") from None
    return z3


class Z3Solver:
    """z3 as a :class:`~cnsmt.problem.Solver`. ``tactic`` selects a z3 tactic such as
    ``"qfnra-nlsat"`` (z3's strongest for these problems); None uses z3's default solver."""

    name = "z3"

    def __init__(self, tactic: str | None = "qfnra-nlsat", eq_tolerance: float = DEFAULT_EQ_TOLERANCE) -> None:
        self._z3 = _import_z3()
        self.tactic = tactic
        self.eq_tolerance = eq_tolerance

    def solve(self, problem: Problem, time_budget: float | None = None,
              seeds: Sequence[Mapping[str, float]] = (), *, work_budget: int | None = None) -> Result:
        t0 = time.perf_counter()
        check_budgets(time_budget, work_budget)
        problem.require_bound()
        z3 = self._z3
        ctx = z3.Context()
        solver = z3.Tactic(self.tactic, ctx=ctx).solver() if self.tactic else z3.Solver(ctx=ctx)
        if time_budget is not None:
            solver.set("timeout", max(1, int(time_budget * 1000)))
        if work_budget is not None:
            solver.set("rlimit", work_budget)
        # variables and (bound) parameters by name; a problem never uses one name for both
        vars_ = {v.name: z3.Real(v.name, ctx) for v in problem.variables}
        vars_.update({name: z3.RealVal(repr(val), ctx) for name, val in problem.values.items()})
        side: list[Any] = []
        memo: dict[int, Any] = {}
        for v, (lo, hi) in zip(problem.variables, problem.domains):
            solver.add(vars_[v.name] >= lo, vars_[v.name] <= hi)
        solver.add(self._formula(problem.constraint, vars_, memo, side, ctx))
        for s in side:
            solver.add(s)
        answer = solver.check()
        stats = {"z3_" + k.replace(" ", "_"): int(v) for k, v in solver.statistics()
                 if isinstance(v, int)} if answer != z3.unknown else {}
        if answer == z3.unsat:
            return Result(Status.UNSAT, None, None, time.perf_counter() - t0, self.name, stats)
        if answer != z3.sat:
            return Result(Status.UNKNOWN, None, None, time.perf_counter() - t0, self.name, stats)
        model = solver.model()
        assignment = {}
        for v in problem.variables:
            val = model.eval(vars_[v.name], model_completion=True)
            if z3.is_algebraic_value(val):
                val = val.approx(20)
            assignment[v.name] = float(val.numerator_as_long()) / float(val.denominator_as_long())
        ok, utility = verified(problem, assignment, self.eq_tolerance)
        if not ok:
            return Result(Status.UNKNOWN, None, None, time.perf_counter() - t0, self.name,
                          dict(stats, rejected_models=1))
        return Result(Status.SAT, assignment, utility, time.perf_counter() - t0, self.name, stats)

    def _formula(self, f: Formula, vars_: dict, memo: dict, side: list, ctx: Any) -> Any:
        z3 = self._z3
        if isinstance(f, BoolConst):
            return z3.BoolVal(f.value, ctx)
        if isinstance(f, Atom):
            a, b = self._term(f.lhs, vars_, memo, side, ctx), self._term(f.rhs, vars_, memo, side, ctx)
            if f.rel is Rel.LT:
                return a < b
            if f.rel is Rel.LE:
                return a <= b
            d = a - b
            return z3.And(d <= self.eq_tolerance, d >= -self.eq_tolerance)
        if isinstance(f, Not):
            return z3.Not(self._formula(f.arg, vars_, memo, side, ctx))
        parts = [self._formula(g, vars_, memo, side, ctx) for g in f.args]  # type: ignore[attr-defined]
        return z3.And(*parts) if isinstance(f, And) else z3.Or(*parts)

    def _term(self, t: Term, vars_: dict, memo: dict, side: list, ctx: Any) -> Any:
        z3 = self._z3
        for s in walk_terms([t]):
            if id(s) in memo:
                continue
            a = [memo[id(c)] for c in s.args]
            op = s.op
            if isinstance(s, (Var, Param)):
                r = vars_[s.name]
            elif op is Op.CONST:
                r = z3.RealVal(repr(s.value), ctx)
            elif op is Op.ADD:
                r = a[0] + a[1]
            elif op is Op.SUB:
                r = a[0] - a[1]
            elif op is Op.NEG:
                r = -a[0]
            elif op is Op.MUL:
                r = a[0] * a[1]
            elif op is Op.DIV:
                r = a[0] / a[1]
            elif op is Op.POW and s.args[1].op is Op.CONST and float(s.args[1].value).is_integer():
                r = a[0] ** int(s.args[1].value)
            elif op is Op.SQRT or (op is Op.POW and s.args[1].op is Op.CONST and s.args[1].value == 0.5):
                r = z3.FreshReal("sqrt", ctx)
                side += [r >= 0, r * r == a[0]]
            elif op is Op.ABS:
                r = z3.If(a[0] >= 0, a[0], -a[0])
            elif op is Op.MIN:
                r = z3.If(a[0] <= a[1], a[0], a[1])
            elif op is Op.MAX:
                r = z3.If(a[0] >= a[1], a[0], a[1])
            else:
                raise UnsupportedByZ3(f"z3 cannot express {op.value} (in {s!r})")
            memo[id(s)] = r
        return memo[id(t)]
