"""Rprop local search over many seeds at once (6.5.4; Riedmiller and Braun's resilient propagation).

Rprop ignores the gradient's length: each variable of each seed has its own step, grown by
``eta_plus`` while the gradient keeps its sign and shrunk by ``eta_minus`` when it flips (a passed
optimum; the iRprop- variant then skips that move). Steps are bounded relative to the width of the
search box. All seeds are columns of one matrix, so a step is a handful of numpy calls whatever the
number of seeds, and the first seed that satisfies the objective ends the search.

A budget object counts work: one unit per batched step (one compiled value-and-gradient evaluation
over all seeds). Budgets stop on work or on wall-clock time, whichever the caller set.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .membership import Objective


@dataclass(frozen=True)
class RpropConfig:
    """Parameters of Rprop. Steps are fractions of each variable's box width."""

    eta_plus: float = 1.2
    eta_minus: float = 0.5
    initial_step: float = 0.05
    min_step: float = 1e-14
    max_step: float = 0.5
    max_steps: int = 300
    patience: int = 40

    def __post_init__(self) -> None:
        if not (self.eta_plus > 1.0 and 0.0 < self.eta_minus < 1.0):
            raise ValueError(f"Rprop needs eta_plus > 1 and 0 < eta_minus < 1, got {self.eta_plus}, {self.eta_minus}")
        if not (0.0 < self.min_step <= self.initial_step <= self.max_step):
            raise ValueError("Rprop steps must satisfy 0 < min_step <= initial_step <= max_step")
        if self.max_steps < 1 or self.patience < 1:
            raise ValueError("Rprop max_steps and patience must be positive")


class Budget:
    """Work and time limits shared by every part of one solver call.

    ``work`` counts batched local-search steps and SAT conflicts; with no time limit, everything a
    solver does is a function of its inputs and this count, never of the clock.
    """

    def __init__(self, work_limit: int | None, time_limit: float | None) -> None:
        self.work_limit = work_limit
        self.work = 0
        self.deadline = None if time_limit is None else time.perf_counter() + time_limit

    def spend(self, units: int = 1) -> None:
        self.work += units

    def exhausted(self) -> bool:
        if self.work_limit is not None and self.work >= self.work_limit:
            return True
        return self.deadline is not None and time.perf_counter() >= self.deadline


@dataclass
class SearchResult:
    """Outcome of one local search: the first satisfying seed, if any, and the best seen."""

    solution: np.ndarray | None
    best: np.ndarray
    best_fitness: float
    steps: int


UTILITY_WEIGHT = 0.5  # weight of the utility's gradient at infeasible points of a utility ascent


class _Steps:
    """Per-variable, per-seed Rprop step sizes and the update rule (iRprop-), kept for the free
    variables only: a clause search moves two variables of hundreds, and every numpy call here
    then works on a few rows."""

    def __init__(self, X: np.ndarray, lo: np.ndarray, hi: np.ndarray, free: np.ndarray, config: RpropConfig,
                 scales: np.ndarray | None = None) -> None:
        self.rows = None if free.all() else np.flatnonzero(free)
        if self.rows is not None:
            lo, hi = lo[self.rows], hi[self.rows]
        width = np.maximum(hi - lo, 1e-300)[:, None]
        self.config = config
        self.step = np.broadcast_to(width * config.initial_step, (len(lo), X.shape[1])).copy()
        if scales is not None:
            self.step *= scales
        self.smin, self.smax = width * config.min_step, width * config.max_step
        self.prev = np.zeros_like(self.step)
        self.lo, self.hi = lo[:, None], hi[:, None]
        # the step factor for a sign product (turn) t in {-1, 0, 1} is 1 + t (a + b t): eta_minus
        # where the sign flipped, eta_plus where it persisted, 1 otherwise
        self._a = (config.eta_plus - config.eta_minus) / 2.0
        self._b = (config.eta_plus + config.eta_minus) / 2.0 - 1.0

    def move(self, X: np.ndarray, grad: np.ndarray) -> None:
        """One ascent step of ``X`` (in place) along the signs of ``grad``."""
        rows = self.rows
        if rows is not None:
            grad = grad.take(rows, 0)
        # the sign of the gradient, 0 where it is 0 or NaN (a NaN gradient must not move a seed)
        s = np.subtract(grad > 0, grad < 0, dtype=float)
        turn = s * self.prev
        # grow where the sign persists, shrink where it flipped (and then skip the move)
        factor = turn * self._b
        factor += self._a
        factor *= turn
        factor += 1.0
        step = self.step
        step *= factor
        np.maximum(step, self.smin, out=step)
        np.minimum(step, self.smax, out=step)
        s *= turn >= 0
        s *= step
        moved = X if rows is None else X.take(rows, 0)
        moved += s
        np.maximum(moved, self.lo, out=moved)
        np.minimum(moved, self.hi, out=moved)
        if rows is not None:
            X[rows] = moved
        np.sign(s, out=s)
        self.prev = s


def rprop(objective: Objective, X: np.ndarray, lo: np.ndarray, hi: np.ndarray, free: np.ndarray,
          config: RpropConfig, budget: Budget) -> SearchResult:
    """Maximise ``objective`` from the seeds in the columns of ``X`` (modified in place).

    Only variables with ``free`` set move; the others keep their seed values. Stops at the first
    feasible seed, after ``config.max_steps`` steps, when the best fitness has not improved for
    ``config.patience`` steps, or when the budget is exhausted.
    """
    steps = _Steps(X, lo, hi, free, config)
    best_fit, best_x, stall = -np.inf, X[:, 0].copy(), 0
    seed_best = None
    n = 0
    with np.errstate(all="ignore"):
        while True:
            fitness, feasible, _, gradient = objective.score(X)
            budget.spend()
            n += 1
            if feasible.any():
                k = int(np.argmax(feasible))
                return SearchResult(X[:, k].copy(), X[:, k].copy(), 1.0, n)
            fitness = np.fmax(fitness, -np.inf)  # NaN (an undefined point) ranks last
            k = int(np.argmax(fitness))
            if fitness[k] > best_fit:
                best_fit, best_x = float(fitness[k]), X[:, k].copy()
            # stalled when no seed improves on its own best by 0.1 % (the sum-based fitness of
            # one seed may worsen on its way to a solution, so the overall best is the wrong
            # yardstick); a seed's first finite fitness is an improvement
            if seed_best is None:
                seed_best, improved = np.maximum(fitness, -1e300), True  # finite: a NaN seed may recover
            else:
                target = np.abs(seed_best)
                target *= 1e-3
                target += seed_best
                target += 1e-12
                improved = bool((fitness > target).any())
                np.maximum(seed_best, fitness, out=seed_best)
            stall = 0 if improved else stall + 1
            if n >= config.max_steps or stall >= config.patience or budget.exhausted():
                return SearchResult(None, best_x, best_fit, n)
            steps.move(X, gradient(None))


def ascend_utility(objective: Objective, X: np.ndarray, lo: np.ndarray, hi: np.ndarray, free: np.ndarray,
                   config: RpropConfig, budget: Budget, n_steps: int) -> tuple[np.ndarray | None, float]:
    """Improve a utility while staying feasible (6.5.5): at feasible seeds follow the utility's
    gradient, at infeasible ones the constraints' gradient, and keep the best feasible point seen.

    Seed ``j`` starts with ``2^-j`` times the configured initial step, so that seeds started at
    one point fan out: in the first steps they probe how far the utility's direction stays
    feasible at every scale at once, and the smallest ones refine near the start. Stops when the
    best feasible utility has not moved (relative 1e-6) for ``config.patience // 2`` steps.

    ``objective`` must carry a utility root. Returns ``(best feasible point, its utility)`` or
    ``(None, -inf)`` when no seed was ever feasible.
    """
    block = objective.block
    steps = _Steps(X, lo, hi, free, config, scales=0.5 ** np.arange(X.shape[1]))
    best_u, best_x, stall = -np.inf, None, 0
    with np.errstate(all="ignore"):
        for _ in range(n_steps):
            # outside, the constraints' gradient plus the damped utility's (6.5.5 adds the utility
            # to the fitness): the signs then slide along the boundary towards the constrained
            # optimum instead of bouncing straight back
            _, feasible, grad, V = objective.evaluate(X, ascent=(1.0, UTILITY_WEIGHT))
            budget.spend()
            u = np.fmax(np.where(feasible, block.utility(V), -np.inf), -np.inf)
            k = int(np.argmax(u))
            gain = u[k] - best_u
            if u[k] > best_u:
                best_u, best_x = float(u[k]), X[:, k].copy()
            stall = stall + 1 if not gain > 1e-6 * (1.0 + abs(best_u)) else 0
            if budget.exhausted() or stall >= config.patience // 2:
                break
            steps.move(X, grad)
    return best_x, best_u

