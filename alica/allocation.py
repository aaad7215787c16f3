"""Task allocation by A* over partial assignments (3.2.3, 3.2.4).

Agents are assigned one at a time, in ascending id, to the entry points of the candidate plans
(the plans of a plan type, or a single plan); a search node is a partial assignment. Nodes are
expanded best first by the utility function's bound (:func:`alica.utility.evaluate_utility`),
which is admissible, so the first complete assignment taken from the queue is optimal over all
candidate plans: this is how a plan type's best plan is chosen. Nodes that cannot meet the minimum
cardinalities with the agents left, or that a priority or summand forbids, are pruned.

With idling allowed (:attr:`alica.model.Program.allow_idling`, on by default) every plan has an
implicit idle entry point after its own ones, as in rapyuta-robotics/alica: cardinality 0 to
unbounded, priority 0, never part of the plan's success. An agent assigned to it idles: it runs
nothing of the plan and adds nothing to the utility, whose means still divide by all agents of
the allocation (so employing one more agent at a positive priority is worth more).
Surplus agents, and agents that every open entry point forbids, then idle instead of making the
allocation fail; minimum cardinalities must still be met. Without idling, every agent needs an
entry point.

Among nodes of equal bound the deeper one is expanded first (so that ties among equally good
assignments do not turn the search breadth-first), then by plan order, then lexicographically by
the entry-point indices of the agents in id order (idle last, so that a tie goes to working). The
order is total, so every agent computing the same allocation from the same beliefs gets the same
answer.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from alica.model import EntryPoint, Plan, Program, Role
from alica.utility import AssignmentView, evaluate_utility

if TYPE_CHECKING:
    from alica.context import Context

PriorityFn = Callable[[int, EntryPoint], float]


@dataclass(frozen=True)
class Allocation:
    """The result of a task allocation: the plan, each working agent's entry point, the utility,
    and the agents that idle (in none of the plan's entry points)."""

    plan: Plan
    entries: tuple[tuple[int, str], ...]
    utility: float
    expanded: int = 0
    idle: tuple[int, ...] = ()

    def entry_of(self) -> dict[int, str]:
        return dict(self.entries)

    def agents_of(self, entry_point: str) -> tuple[int, ...]:
        return tuple(a for a, e in self.entries if e == entry_point)


def role_priorities(program: Program, roles: Mapping[int, Role]) -> PriorityFn:
    """The priority of agent ``a`` for entry point ``ep``: its role's priority for the task (3.1.4)."""
    cache: dict[tuple[int, str], float] = {}

    def priority(agent: int, ep: EntryPoint) -> float:
        key = (agent, ep.task.name)
        p = cache.get(key)
        if p is None:
            role = roles.get(agent)
            p = program.default_priority if role is None else program.priority(role, ep.task)
            cache[key] = p
        return p

    return priority


class _Candidate:
    """Per-plan data of one search: entry points, free agents and the pre-assigned ones.

    A partial assignment gives each free agent in turn an entry-point index; the index
    ``len(eps)`` (:attr:`idle`) is the implicit idle entry point."""

    __slots__ = ("plan", "eps", "idle", "free", "fixed", "fixed_counts")

    def __init__(self, plan: Plan, free: tuple[int, ...], fixed: dict[int, EntryPoint]) -> None:
        self.plan = plan
        self.eps = plan.entry_points
        self.idle = len(self.eps)
        self.free = free
        self.fixed = fixed
        counts = [0] * len(self.eps)
        index = {ep.name: i for i, ep in enumerate(self.eps)}
        for ep in fixed.values():
            counts[index[ep.name]] += 1
        self.fixed_counts = counts

    def counts(self, partial: tuple[int, ...]) -> list[int]:
        counts = list(self.fixed_counts)
        for ei in partial:
            if ei != self.idle:
                counts[ei] += 1
        return counts

    def view(self, partial: tuple[int, ...], counts: list[int], agents: tuple[int, ...],
             priority: PriorityFn, context: Context | None, cache: dict[Any, Any],
             allow_idling: bool) -> AssignmentView:
        entry_of = dict(self.fixed)
        idle = []
        for a, ei in zip(self.free, partial):
            if ei == self.idle:
                idle.append(a)
            else:
                entry_of[a] = self.eps[ei]
        return AssignmentView(
            plan=self.plan, agents=agents, entry_of=entry_of, unassigned=self.free[len(partial):],
            counts={ep.name: c for ep, c in zip(self.eps, counts)}, priority=priority,
            context=context, cache=cache, idle=tuple(idle), allow_idling=allow_idling)

    def deficit(self, counts: list[int]) -> int:
        return sum(max(0, ep.min - c) for ep, c in zip(self.eps, counts))

    def over(self, counts: list[int]) -> bool:
        return any(ep.max is not None and c > ep.max for ep, c in zip(self.eps, counts))


def allocate(plans: Sequence[Plan], agents: Iterable[int], priority: PriorityFn, *,
             fixed: Mapping[str, Mapping[int, str]] | None = None,
             context: Context | None = None, allow_idling: bool = True) -> Allocation | None:
    """The best assignment of ``agents`` to one of ``plans``, or ``None`` if none is valid.

    ``fixed`` pre-assigns agents per plan name (agent id to entry point name), for instance the
    agents whose plan trees already show them in the plan, or silent agents kept in their task by
    their validity time (9.5); entries naming unknown agents or entry points are ignored.
    ``allow_idling`` lets agents idle (the engine passes :attr:`Program.allow_idling`).
    """
    ordered = tuple(sorted(set(agents)))
    candidates: list[_Candidate] = []
    for plan in plans:
        pre = (fixed or {}).get(plan.name, {})
        fixed_eps = {a: plan.entry_point(e) for a, e in sorted(pre.items())
                     if a in ordered and any(ep.name == e for ep in plan.entry_points)}
        free = tuple(a for a in ordered if a not in fixed_eps)
        candidates.append(_Candidate(plan, free, fixed_eps))
    cache: dict[Any, Any] = {}
    heap: list[tuple[float, int, int, tuple[int, ...]]] = []
    for ci, cand in enumerate(candidates):
        counts = cand.fixed_counts
        if cand.over(counts) or cand.deficit(counts) > len(cand.free):
            continue
        bound = evaluate_utility(cand.plan, cand.view((), counts, ordered, priority, context, cache,
                                                      allow_idling))
        if bound >= 0:
            heap.append((-bound, 0, ci, ()))
    heapq.heapify(heap)
    expanded = 0
    while heap:
        neg_bound, _, ci, partial = heapq.heappop(heap)
        cand = candidates[ci]
        if len(partial) == len(cand.free):
            entries = {a: ep.name for a, ep in cand.fixed.items()}
            entries.update((a, cand.eps[ei].name) for a, ei in zip(cand.free, partial)
                           if ei != cand.idle)
            idle = tuple(a for a, ei in zip(cand.free, partial) if ei == cand.idle)
            return Allocation(cand.plan, tuple(sorted(entries.items())), -neg_bound, expanded, idle)
        expanded += 1
        counts = cand.counts(partial)
        left = len(cand.free) - len(partial) - 1
        choices = range(cand.idle + 1 if allow_idling else cand.idle)
        for ei in choices:
            if ei != cand.idle:
                cap = cand.eps[ei].max
                if cap is not None and counts[ei] >= cap:
                    continue
                counts[ei] += 1
            if cand.deficit(counts) <= left:
                child = partial + (ei,)
                bound = evaluate_utility(cand.plan, cand.view(child, counts, ordered, priority,
                                                              context, cache, allow_idling))
                if bound >= 0:
                    heapq.heappush(heap, (-bound, -len(child), ci, child))
            if ei != cand.idle:
                counts[ei] -= 1
    return None


def assignment_utility(plan: Plan, entry_of: Mapping[int, str], priority: PriorityFn,
                       context: Context | None = None, idle: Iterable[int] = ()) -> float:
    """The utility (equation 3.1) of a complete assignment, ``-1`` if it is forbidden or invalid;
    the ``idle`` agents count among the assignment's agents but work on no entry point."""
    idle = tuple(a for a in idle if a not in entry_of)
    agents = tuple(sorted((*entry_of, *idle)))
    eps = {a: plan.entry_point(e) for a, e in entry_of.items()}
    counts = {ep.name: 0 for ep in plan.entry_points}
    for ep in eps.values():
        counts[ep.name] += 1
    if not all(ep.admits(counts[ep.name]) for ep in plan.entry_points):
        return -1.0
    view = AssignmentView(plan, agents, eps, (), counts, priority, context, {}, idle=idle)
    return evaluate_utility(plan, view)
