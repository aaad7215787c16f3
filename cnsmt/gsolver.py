"""The GSolver: plain Rprop on the fitness of the whole formula (Skubch's ``Rprop(Sigma_and, max)``).

The stand-alone local search of 6.5.4 and chapter 10's baseline: no SAT core, no interval
propagation. Conjunctions are sum-based, disjunctions take the best disjunct, and many seeds run
at once until one satisfies the formula; restarts draw fresh random seeds. With a utility it keeps
restarting until the budget ends, improving each feasible point by utility ascent.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence

import numpy as np

from .localsearch import Budget, RpropConfig, ascend_utility, rprop
from .lowering import LoweringCache
from .membership import FormulaFitness
from .problem import DEFAULT_EQ_TOLERANCE, Problem, Result, Status, check_budgets, verified
from .seeds import rank_by_support, seed_matrix

DEFAULT_WORK_BUDGET = 50_000


class GSolver:
    """Rprop over the whole formula with random restarts (the dissertation's GSolver)."""

    name = "gsolver"

    def __init__(self, seed: int = 0, *, n_seeds: int = 64, rprop: RpropConfig = RpropConfig(),
                 eq_tolerance: float = DEFAULT_EQ_TOLERANCE, cache: bool = True, utility_steps: int = 60,
                 default_work_budget: int = DEFAULT_WORK_BUDGET) -> None:
        if n_seeds < 1 or utility_steps < 0:
            raise ValueError("GSolver needs n_seeds >= 1 and utility_steps >= 0")
        self.seed = seed
        self.n_seeds = n_seeds
        self.rprop = rprop
        self.eq_tolerance = eq_tolerance
        self.cache = cache
        self.utility_steps = utility_steps
        self.default_work_budget = default_work_budget
        self._lowerings = LoweringCache()
        self._solutions: dict[tuple[str, ...], dict[str, float]] = {}
        self._objectives: dict[int, FormulaFitness] = {}

    def solve(self, problem: Problem, time_budget: float | None = None,
              seeds: Sequence[Mapping[str, float]] = (), *, work_budget: int | None = None) -> Result:
        t0 = time.perf_counter()
        check_budgets(time_budget, work_budget)
        if work_budget is None and time_budget is None:
            work_budget = self.default_work_budget
        budget = Budget(work_budget, time_budget)
        low = self._lowerings.get(problem, self.eq_tolerance)
        rng = np.random.default_rng(self.seed)
        given = list(seeds)
        if self.cache and problem.names in self._solutions:
            given.append(self._solutions[problem.names])
        ranked = rank_by_support(seed_matrix(problem.variables, given), low.hi - low.lo)
        stats = dict(restarts=0, ls_steps=0)
        if low.nnf.constant is not None:
            status = Status.SAT if low.nnf.constant else Status.UNSAT
            point = (low.lo + low.hi) / 2 if low.nnf.constant else None
            return self._result(problem, status, point, low, t0, budget, stats)
        key = id(low)
        obj = self._objectives.get(key)
        if obj is None:
            obj = FormulaFitness(low.table, low.nnf.literals, low.nnf.nodes, low.utility_root)
            self._objectives = {key: obj}
        free = np.ones(low.n_vars, dtype=bool)
        best: tuple[float, np.ndarray] | None = None
        while not budget.exhausted():
            X = low.lo[:, None] + (low.hi - low.lo)[:, None] * rng.random((low.n_vars, self.n_seeds))
            if stats["restarts"] == 0:
                for j, s in enumerate(ranked[: self.n_seeds]):
                    X[:, j] = s
            stats["restarts"] += 1
            res = rprop(obj, X, low.lo, low.hi, free, self.rprop, budget)
            stats["ls_steps"] += res.steps
            if res.solution is None:
                continue
            ok, u = verified(problem, dict(zip(problem.names, map(float, res.solution))), self.eq_tolerance)
            if not ok:
                continue
            if low.utility_root is None:
                return self._result(problem, Status.SAT, res.solution, low, t0, budget, stats)
            candidates = [(u, res.solution)]
            Xu = np.repeat(res.solution[:, None], min(self.n_seeds, 8), axis=1)
            bx, _ = ascend_utility(obj, Xu, low.lo, low.hi, free, self.rprop, budget, self.utility_steps)
            if bx is not None:
                ok, ub = verified(problem, dict(zip(problem.names, map(float, bx))), self.eq_tolerance)
                if ok:
                    candidates.append((ub, bx))
            for uc, xc in candidates:
                if uc is not None and np.isfinite(uc) and (best is None or uc > best[0]):
                    best = (float(uc), xc.copy())
        if best is not None:
            return self._result(problem, Status.SAT, best[1], low, t0, budget, stats)
        return self._result(problem, Status.UNKNOWN, None, low, t0, budget, stats)

    def _result(self, problem: Problem, status: Status, point: np.ndarray | None, low, t0: float,
                budget: Budget, stats: dict[str, int]) -> Result:
        assignment = None if point is None else dict(zip(problem.names, map(float, point)))
        utility = None
        if assignment is not None:
            ok, utility = verified(problem, assignment, self.eq_tolerance)
            if not ok:  # the constant-true case with an undefined utility, or a rounding slip
                status, assignment, utility = Status.UNKNOWN, None, None
            elif self.cache:
                self._solutions[problem.names] = assignment
        return Result(status, assignment, utility, time.perf_counter() - t0, self.name,
                      dict(stats, work=budget.work))
