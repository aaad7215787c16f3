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

from .exact import Evaluator, within_domains
from .terms import Formula, FormulaLike, Term, TermLike, Var, as_formula, as_term, atoms_of, variables_of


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
    """

    constraint: Formula
    utility: Term | None = None
    variables: tuple[Var, ...] = ()

    def __init__(self, constraint: FormulaLike, utility: TermLike | None = None,
                 variables: Sequence[Var] | None = None) -> None:
        f = as_formula(constraint)
        u = None if utility is None else as_term(utility)
        terms: list[Term] = [t for a in atoms_of(f) for t in (a.lhs, a.rhs)]
        if u is not None:
            terms.append(u)
        occurring = variables_of(terms)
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
        object.__setattr__(self, "constraint", f)
        object.__setattr__(self, "utility", u)
        object.__setattr__(self, "variables", vs)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(v.name for v in self.variables)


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


def verified(problem: Problem, assignment: Mapping[str, float], eq_tolerance: float) -> tuple[bool, float | None]:
    """Exact re-evaluation (item 9): whether ``assignment`` lies in the domains and satisfies the
    original constraint, and the utility there (None without a utility, NaN if undefined)."""
    if any(not math.isfinite(assignment[v.name]) for v in problem.variables):
        return False, None
    if not within_domains(problem.variables, assignment):
        return False, None
    ev = Evaluator(assignment, eq_tolerance)
    if not ev.formula(problem.constraint):
        return False, None
    return True, (None if problem.utility is None else ev.term(problem.utility))


def check_budgets(time_budget: float | None, work_budget: int | None) -> None:
    """Clear errors for nonsensical budgets."""
    if time_budget is not None and not (isinstance(time_budget, (int, float)) and time_budget >= 0):
        raise ValueError(f"time_budget must be a non-negative number of seconds or None, got {time_budget!r}")
    if work_budget is not None and not (isinstance(work_budget, int) and work_budget > 0):
        raise ValueError(f"work_budget must be a positive integer or None, got {work_budget!r}")
