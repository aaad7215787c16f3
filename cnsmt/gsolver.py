"""The GSolver: plain Rprop on the fitness of the whole formula (Skubch's ``Rprop(Sigma_and, max)``).

The stand-alone local search of 6.5.4 and chapter 10's baseline: no SAT core, no interval
propagation. Conjunctions are sum-based, disjunctions take the best disjunct, and many seeds run
at once until one satisfies the formula; restarts draw fresh random seeds. With a utility it keeps
restarting until the budget ends, improving each feasible point by utility ascent.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from .localsearch import RpropConfig, ascend_utility, rprop
from .membership import FormulaFitness
from .problem import DEFAULT_EQ_TOLERANCE, Problem, Result, Status, verified
from .searchsolver import DEFAULT_WORK_BUDGET, Call, SearchSolver
from .seeds import rank_by_support


class GSolver(SearchSolver):
    """Rprop over the whole formula with random restarts (the dissertation's GSolver)."""

    name = "gsolver"

    def __init__(self, seed: int = 0, *, n_seeds: int = 64, rprop: RpropConfig = RpropConfig(),
                 eq_tolerance: float = DEFAULT_EQ_TOLERANCE, cache: bool = True, utility_steps: int = 60,
                 default_work_budget: int = DEFAULT_WORK_BUDGET) -> None:
        super().__init__(seed, n_seeds, rprop, eq_tolerance, cache, utility_steps, default_work_budget)
        self._objectives: dict[int, FormulaFitness] = {}

    def solve(self, problem: Problem, time_budget: float | None = None,
              seeds: Sequence[Mapping[str, float]] = (), *, work_budget: int | None = None) -> Result:
        call = self._begin(problem, time_budget, seeds, work_budget)
        budget, low, lo, hi = call.budget, call.low, call.lo, call.hi
        rng = np.random.default_rng(self.seed)
        ranked = rank_by_support(call.seeds, hi - lo)
        stats = dict(restarts=0, ls_steps=0)
        if low.nnf.constant is not None:
            if not low.nnf.constant:
                return self._finish(call, Status.UNSAT, None, None, stats)
            return self._checked(call, (lo + hi) / 2, stats)
        key = id(low)
        obj = self._objectives.get(key)
        if obj is None:
            obj = FormulaFitness(low.table, low.nnf.literals, low.nnf.nodes, low.utility_root)
            self._objectives = {key: obj}
        free = np.ones(low.n_vars, dtype=bool)
        best: tuple[float, np.ndarray] | None = None
        while not budget.exhausted():
            X = lo[:, None] + (hi - lo)[:, None] * rng.random((low.n_vars, self.n_seeds))
            if stats["restarts"] == 0:
                for j, s in enumerate(ranked[: self.n_seeds]):
                    X[:, j] = s
            stats["restarts"] += 1
            res = rprop(obj, X, lo, hi, free, self.rprop, budget)
            stats["ls_steps"] += res.steps
            if res.solution is None:
                continue
            ok, u = verified(problem, dict(zip(problem.names, map(float, res.solution))), self.eq_tolerance)
            if not ok:
                continue
            if low.utility_root is None:
                return self._finish(call, Status.SAT, res.solution, None, stats)
            candidates = [(u, res.solution)]
            Xu = np.repeat(res.solution[:, None], min(self.n_seeds, 8), axis=1)
            bx, _ = ascend_utility(obj, Xu, lo, hi, free, self.rprop, budget, self.utility_steps)
            if bx is not None:
                ok, ub = verified(problem, dict(zip(problem.names, map(float, bx))), self.eq_tolerance)
                if ok:
                    candidates.append((ub, bx))
            for uc, xc in candidates:
                if uc is not None and np.isfinite(uc) and (best is None or uc > best[0]):
                    best = (float(uc), xc.copy())
        if best is not None:
            return self._finish(call, Status.SAT, best[1], best[0], stats)
        return self._finish(call, Status.UNKNOWN, None, None, stats)

    def _checked(self, call: Call, point: np.ndarray, stats: dict[str, int]) -> Result:
        """A result for ``point`` after the exact check (UNKNOWN if it fails)."""
        problem = call.problem
        ok, utility = verified(problem, dict(zip(problem.names, map(float, point))), self.eq_tolerance)
        if not ok:
            return self._finish(call, Status.UNKNOWN, None, None, stats)
        return self._finish(call, Status.SAT, point, utility, stats)
