"""What CNSMT and the GSolver share: configuration checks, budgets, the lowering cache, and the
cache of last solutions that seeds the next call (6.5.4, 6.5.6)."""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from .localsearch import Budget, RpropConfig
from .lowering import Lowered, LoweringCache
from .problem import Problem, Result, Status, check_budgets
from .seeds import seed_matrix

DEFAULT_WORK_BUDGET = 50_000


@dataclass
class Call:
    """The start of one ``solve`` call: its clock, budget, problem (bound, if it has parameters),
    lowered problem, search box and seed vectors (the caller's seeds, then the cached last
    solution)."""

    t0: float
    budget: Budget
    problem: Problem
    low: Lowered
    lo: np.ndarray
    hi: np.ndarray
    seeds: list[np.ndarray]


class SearchSolver:
    """Base of the local-search solvers; subclasses implement ``solve`` with :meth:`_begin` and
    :meth:`_finish`."""

    name = ""

    def __init__(self, seed: int, n_seeds: int, rprop: RpropConfig, eq_tolerance: float, cache: bool,
                 utility_steps: int, default_work_budget: int, lowerings: LoweringCache | None = None) -> None:
        if n_seeds < 1 or utility_steps < 0 or default_work_budget < 1:
            raise ValueError(f"{type(self).__name__} needs n_seeds >= 1, utility_steps >= 0 and a positive "
                             f"default_work_budget, got {n_seeds}, {utility_steps}, {default_work_budget}")
        if not eq_tolerance >= 0.0:
            raise ValueError(f"eq_tolerance must be >= 0, got {eq_tolerance!r}")
        self.seed = seed
        self.n_seeds = n_seeds
        self.rprop = rprop
        self.eq_tolerance = eq_tolerance
        self.cache = cache
        self.utility_steps = utility_steps
        self.default_work_budget = default_work_budget
        self._lowerings = LoweringCache() if lowerings is None else lowerings
        self._solutions: dict[tuple[str, ...], dict[str, float]] = {}

    def _begin(self, problem: Problem, time_budget: float | None, seeds: Sequence[Mapping[str, float]],
               work_budget: int | None) -> Call:
        t0 = time.perf_counter()
        check_budgets(time_budget, work_budget)
        problem.require_bound()
        if work_budget is None and time_budget is None:
            work_budget = self.default_work_budget
        budget = Budget(work_budget, time_budget)
        low = self._lowerings.get(problem, self.eq_tolerance)
        low.program.set_parameters(problem.parameter_values)
        lo, hi = problem.lower_bounds, problem.upper_bounds
        given = list(seeds)
        cached = self._solutions.get(problem.names) if self.cache else None
        if cached is not None:
            given.append(cached)
        return Call(t0, budget, problem, low, lo, hi, seed_matrix(problem.variables, given, lo, hi))

    def _finish(self, call: Call, status: Status, point: np.ndarray | None, utility: float | None,
                stats: Mapping[str, int]) -> Result:
        """The result; ``point`` must already have passed the exact check."""
        problem = call.problem
        assignment = None if point is None else dict(zip(problem.names, map(float, point)))
        if assignment is not None and self.cache:
            self._solutions[problem.names] = assignment
        return Result(status, assignment, utility, time.perf_counter() - call.t0, self.name,
                      dict(stats, work=call.budget.work))
