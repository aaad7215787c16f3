"""Problems, results and the solver interface that ALICA queries call (9.1, 9.2).

A :class:`Problem` is a constraint (a formula over atoms), an optional utility term to maximise,
and its variables with their domains. Any solver implementing :class:`Solver` takes a problem,
a time or work budget and seeds (previous solutions, or solutions shared by other agents, 6.5.6)
and returns a :class:`Result`. Every SAT result carries an assignment that was re-evaluated
exactly on the original constraint (:func:`verified`); solvers never return anything else as SAT.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

from types import MappingProxyType

import numpy as np

from .exact import CompiledCheck, Evaluator, within_domains
from .terms import (Formula, FormulaLike, Op, Param, Term, TermLike, Var, as_formula, as_term, atoms_of, finite_number,
                    leaves_of)


class Status(enum.Enum):
    """Outcome of a solver call."""

    SAT = "sat"
    UNSAT = "unsat"
    UNKNOWN = "unknown"


@dataclass(frozen=True, eq=False)
class Problem:
    """A constraint satisfaction (or, with ``utility``, optimisation) problem.

    ``variables`` defaults to the variables occurring in the constraint and utility, in order of
    first occurrence; passing them fixes the order and may add variables that occur nowhere (they
    take any value in their domain). Two different variables may not share a name.

    A problem whose terms contain :class:`~cnsmt.terms.Param` leaves is a *template*:
    ``parameters`` lists them in order of first occurrence, and :meth:`bind` gives them values
    (and the variables new bounds) for one solve. A bound problem shares the template's terms, so
    solvers lower the template once and reuse it for every binding; ``values`` and ``bounds``
    hold the binding (both empty for a template and for a problem without parameters).
    """

    constraint: Formula
    utility: Term | None = None
    variables: tuple[Var, ...] = ()
    parameters: tuple[Param, ...] = ()
    values: Mapping[str, float] = field(default_factory=dict)
    bounds: Mapping[str, tuple[float, float]] = field(default_factory=dict)

    def __init__(self, constraint: FormulaLike, utility: TermLike | None = None,
                 variables: Sequence[Var] | None = None) -> None:
        f = as_formula(constraint)
        u = None if utility is None else as_term(utility)
        if u is not None and u.op is Op.CONST and not math.isfinite(u.value):
            raise ValueError(f"Problem: the utility is the constant {u.value!r}; it must be finite")
        terms: list[Term] = [t for a in atoms_of(f) for t in (a.lhs, a.rhs)]
        if u is not None:
            terms.append(u)
        occurring, params = leaves_of(terms)
        if variables is None:
            vs = tuple(occurring)
        else:
            vs = tuple(variables)
            for v in vs:
                if not isinstance(v, Var):
                    raise TypeError(f"Problem variables must be Var, got {type(v).__name__} {v!r}")
            listed = {id(v) for v in vs}
            missing = [v.name for v in occurring if id(v) not in listed]
            if missing:
                raise ValueError(f"Problem: variables {missing} occur in the terms but are not listed in variables")
        by_name: dict[str, Var] = {}
        for v in list(vs) + occurring:
            other = by_name.setdefault(v.name, v)
            if other is not v:
                raise ValueError(f"Problem: two variables named {v.name!r} with domains "
                                 f"[{other.lo}, {other.hi}] and [{v.lo}, {v.hi}]")
        if len({v.name for v in vs}) != len(vs):
            raise ValueError("Problem: a variable is listed twice")
        clash = [p.name for p in params if p.name in by_name]
        if clash:
            raise ValueError(f"Problem: {clash} name both a variable and a parameter")
        object.__setattr__(self, "constraint", f)
        object.__setattr__(self, "utility", u)
        object.__setattr__(self, "variables", vs)
        object.__setattr__(self, "parameters", tuple(params))
        object.__setattr__(self, "values", MappingProxyType({}))
        object.__setattr__(self, "bounds", MappingProxyType({}))
        object.__setattr__(self, "_template", None)  # itself; no self-reference, see template
        object.__setattr__(self, "_var_index", {v.name: i for i, v in enumerate(vs)})
        object.__setattr__(self, "_param_index", {p.name: i for i, p in enumerate(params)})
        object.__setattr__(self, "_lo", _frozen(np.array([v.lo for v in vs], dtype=float)))
        object.__setattr__(self, "_hi", _frozen(np.array([v.hi for v in vs], dtype=float)))
        object.__setattr__(self, "_param_values", None if params else _frozen(np.empty(0)))
        # lowered forms and compiled exact checks by equality tolerance, shared by the template and
        # all its bindings (and by every solver), so that a template is lowered once however
        # many solvers use it
        object.__setattr__(self, "_memo", {})

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(v.name for v in self.variables)

    @property
    def parameter_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    @property
    def bound(self) -> bool:
        """Whether every parameter has a value (always true without parameters)."""
        return self._param_values is not None  # type: ignore[attr-defined]

    @property
    def template(self) -> Problem:
        """The unbound problem this one binds (itself for a template or a problem without
        parameters). Kept as None for the latter, so that problems, their memo and their
        lowered forms hold no reference cycle: a dropped problem is freed at once, not left to
        the cyclic garbage collector, whose full passes over thousands of lowered nodes cost
        more than a small query."""
        t = self._template  # type: ignore[attr-defined]
        return self if t is None else t

    @property
    def domains(self) -> tuple[tuple[float, float], ...]:
        """Each variable's ``(lo, hi)`` for this problem: its bounds where bound, else its domain."""
        return tuple(zip(self._lo.tolist(), self._hi.tolist()))  # type: ignore[attr-defined]

    @property
    def lower_bounds(self) -> np.ndarray:
        """The variables' lower bounds (read-only array, in ``variables`` order)."""
        return self._lo  # type: ignore[attr-defined]

    @property
    def upper_bounds(self) -> np.ndarray:
        """The variables' upper bounds (read-only array, in ``variables`` order)."""
        return self._hi  # type: ignore[attr-defined]

    @property
    def parameter_values(self) -> np.ndarray:
        """The bound parameter values (read-only array, in ``parameters`` order)."""
        self.require_bound()
        return self._param_values  # type: ignore[attr-defined]

    def bind(self, values: Mapping[str, float] | None = None, /, *,
             bounds: Mapping[str, tuple[float, float]] | None = None, **named: float) -> Problem:
        """This template with every parameter given a value, and optionally some variables
        given bounds ``(lo, hi)`` that replace their declared domains for this problem.

        Values come from the mapping ``values`` and from keywords (``p.bind(a=1.0, b=2.0)``).
        Binding a bound problem binds its template afresh: every parameter needs a value again,
        and variables without ``bounds`` take their declared domains. Costs no lowering: the
        result shares the template's terms and lowered form. Errors name the parameter or
        variable and the value.
        """
        t = self.template
        given: dict[str, float] = dict(values) if values is not None else {}
        if named:
            both = sorted(set(given) & set(named))
            if both:
                raise ValueError(f"Problem.bind: parameters {both} given twice (in the mapping and as keywords)")
            given.update(named)
        index: dict[str, int] = t._param_index  # type: ignore[attr-defined]
        vec = np.empty(len(index))
        for name, val in given.items():
            i = index.get(name)
            if i is None:
                raise ValueError(_unknown_parameter(t, name))
            vec[i] = finite_number(val, f"Problem.bind: parameter {name!r}")
        if len(given) != len(index):
            missing = [p.name for p in t.parameters if p.name not in given]
            raise ValueError(f"Problem.bind: no value for parameters {_listing(missing)}")
        lo, hi = t._lo, t._hi  # type: ignore[attr-defined]
        kept: dict[str, tuple[float, float]] = {}
        if bounds:
            lo, hi = lo.copy(), hi.copy()
            var_index: dict[str, int] = t._var_index  # type: ignore[attr-defined]
            for name, pair in bounds.items():
                i = var_index.get(name)
                if i is None:
                    raise ValueError(f"Problem.bind: bounds for {name!r}, which is not a variable of the problem "
                                     f"(its variables: {_listing(list(t.names))})")
                try:
                    b_lo, b_hi = pair
                except (TypeError, ValueError):
                    raise ValueError(f"Problem.bind: bounds for {name!r} must be a pair (lo, hi), got {pair!r}") from None
                b_lo = finite_number(b_lo, f"Problem.bind: lower bound of {name!r}")
                b_hi = finite_number(b_hi, f"Problem.bind: upper bound of {name!r}")
                if b_lo > b_hi:
                    raise ValueError(f"Problem.bind: bounds for {name!r} need lo <= hi, got ({b_lo!r}, {b_hi!r})")
                lo[i], hi[i] = b_lo, b_hi
                kept[name] = (b_lo, b_hi)
        out = object.__new__(Problem)
        for attr in ("constraint", "utility", "variables", "parameters", "_var_index", "_param_index", "_memo"):
            object.__setattr__(out, attr, getattr(t, attr))
        object.__setattr__(out, "values", MappingProxyType(dict(zip(t.parameter_names, vec.tolist()))))
        object.__setattr__(out, "bounds", MappingProxyType(kept))
        object.__setattr__(out, "_template", t)
        object.__setattr__(out, "_lo", _frozen(lo))
        object.__setattr__(out, "_hi", _frozen(hi))
        object.__setattr__(out, "_param_values", _frozen(vec))
        return out

    def require_bound(self) -> None:
        """A clear error when a parameter has no value (solvers call this first)."""
        if not self.bound:
            raise ValueError(f"the problem has parameters without values ({_listing(list(self.parameter_names))}): "
                             f"solve problem.bind(...) instead")


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


def _listing(names: list[str], limit: int = 8) -> str:
    shown = ", ".join(repr(n) for n in names[:limit])
    return f"[{shown}, ...] ({len(names)} in all)" if len(names) > limit else f"[{shown}]"


def _unknown_parameter(t: Problem, name: str) -> str:
    if name in t._var_index:  # type: ignore[attr-defined]
        return (f"Problem.bind: {name!r} is a variable, not a parameter; give its range as "
                f"bounds={{{name!r}: (lo, hi)}}")
    known = list(t.parameter_names)
    return (f"Problem.bind: {name!r} is not a parameter of the problem "
            f"(its parameters: {_listing(known) if known else 'none'})")


@dataclass(frozen=True)
class Result:
    """A solver's answer. ``assignment`` (variable name -> value) is set exactly when SAT, and
    ``utility`` when the problem has one. ``stats`` holds counters such as ``decisions``,
    ``conflicts``, ``ls_calls``, ``ls_steps``, ``work`` (see docs/cnsmt.md)."""

    status: Status
    assignment: dict[str, float] | None
    utility: float | None
    elapsed_s: float
    solver: str = ""
    stats: Mapping[str, int] = field(default_factory=dict)

    @property
    def sat(self) -> bool:
        return self.status is Status.SAT


@runtime_checkable
class Solver(Protocol):
    """What ALICA queries call. ``time_budget`` in seconds; ``work_budget`` in solver-specific
    work units (for CNSMT and GSolver: batched local-search steps plus SAT conflicts). With
    ``time_budget=None`` the result is a pure function of the problem, the seeds and the solver's
    configuration (including its seed)."""

    def solve(self, problem: Problem, time_budget: float | None = None,
              seeds: Sequence[Mapping[str, float]] = (), *, work_budget: int | None = None) -> Result: ...


DEFAULT_EQ_TOLERANCE = 1e-9
COMPILE_CHECK_AFTER = 3  # exact checks of a problem by walking its terms before compiling them


def verified(problem: Problem, assignment: Mapping[str, float], eq_tolerance: float) -> tuple[bool, float | None]:
    """Exact re-evaluation (cnsmt/exact.py): whether ``assignment`` lies in the domains (the bounds of a
    bound problem) and satisfies the original constraint with the bound parameter values, and
    the utility there (None without a utility, NaN if undefined).

    After ``COMPILE_CHECK_AFTER`` checks of a problem (or of the bindings of its template), the
    evaluation runs as generated straight-line code (:class:`~cnsmt.exact.CompiledCheck`, the
    same semantics); the first checks walk the terms, so that a problem checked a few times pays
    no compilation.
    """
    problem.require_bound()
    if any(not math.isfinite(assignment[v.name]) for v in problem.variables):
        return False, None
    if not within_domains(problem.variables, assignment, problem.bounds):
        return False, None
    memo: dict = problem._memo  # type: ignore[attr-defined]
    check = memo.get(("check", eq_tolerance))
    if check is None:
        uses = memo.get(("check uses", eq_tolerance), 0)
        if uses >= COMPILE_CHECK_AFTER:
            check = CompiledCheck(problem.constraint, problem.utility, problem.variables, problem.parameters,
                                  eq_tolerance)
            memo[("check", eq_tolerance)] = check
        else:
            memo[("check uses", eq_tolerance)] = uses + 1
            ev = Evaluator(assignment, eq_tolerance, problem.values)
            if not ev.formula(problem.constraint):
                return False, None
            return True, (None if problem.utility is None else ev.term(problem.utility))
    ok, utility = check.check([float(assignment[v.name]) for v in problem.variables],
                              problem._param_values.tolist())  # type: ignore[attr-defined]
    return (True, utility) if ok else (False, None)


def check_budgets(time_budget: float | None, work_budget: int | None) -> None:
    """Clear errors for nonsensical budgets."""
    if time_budget is not None and not (isinstance(time_budget, (int, float)) and time_budget >= 0):
        raise ValueError(f"time_budget must be a non-negative number of seconds or None, got {time_budget!r}")
    if work_budget is not None and not (isinstance(work_budget, int) and work_budget > 0):
        raise ValueError(f"work_budget must be a positive integer or None, got {work_budget!r}")
