"""Utility functions of plans: weighted summands with the priority summand (3.2.4) and auctions (9.6).

A summand maps an assignment of agents to a plan's entry points to ``[0, 1]``; a negative value
forbids the assignment. For the A* search of :mod:`alica.allocation` every summand is also its own
heuristic: evaluated on a *partial* assignment it returns an upper bound of its value over every
completion (admissible, ``U(n) <= H(n)``), and the exact value once the assignment is complete. The
utility of a plan is then equation 3.1, ``U = w_0 pri + sum_i w_i f_i`` with the weights summing to
one, and ``-1`` as soon as any part forbids the assignment.

Idle agents (see :mod:`alica.allocation`) are among the assignment's agents but on none of its
entry points: a summand gives them nothing, and while idling is allowed its bound must also cover
an unassigned agent idling.
"""

from __future__ import annotations

import enum
import heapq
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

from alica.model import EntryPoint, Plan

if TYPE_CHECKING:
    from alica.context import Context

FORBIDDEN = -1.0
"""The utility of an assignment that a priority or summand forbids (equations 3.1 and 9.1)."""


class AssignmentView:
    """A (partial) assignment of agents to the entry points of one plan, as summands see it.

    ``agents`` are all agents to be assigned, in ascending id; ``entry_of`` maps the working ones
    to their entry point, ``idle`` lists those assigned to idle, ``unassigned`` the others, who
    may still idle if ``allow_idling``. ``cache`` is shared by all views of one allocation so that
    a summand can compute its per-allocation data (say, a bid matrix) once.
    """

    __slots__ = ("plan", "agents", "entry_of", "unassigned", "counts", "priority", "context", "cache",
                 "idle", "allow_idling")

    def __init__(self, plan: Plan, agents: tuple[int, ...], entry_of: Mapping[int, EntryPoint],
                 unassigned: tuple[int, ...], counts: Mapping[str, int],
                 priority: Callable[[int, EntryPoint], float], context: Context | None,
                 cache: dict[Any, Any], *, idle: tuple[int, ...] = (),
                 allow_idling: bool = False) -> None:
        self.plan = plan
        self.agents = agents
        self.entry_of = entry_of
        self.unassigned = unassigned
        self.counts = counts
        self.priority = priority
        self.context = context
        self.cache = cache
        self.idle = idle
        self.allow_idling = allow_idling

    @property
    def complete(self) -> bool:
        return not self.unassigned

    def open_entry_points(self) -> list[EntryPoint]:
        """Entry points that can still take an agent."""
        return [ep for ep in self.plan.entry_points
                if ep.max is None or self.counts.get(ep.name, 0) < ep.max]

    def agents_of(self, entry_point: str) -> tuple[int, ...]:
        return tuple(a for a in self.agents if a in self.entry_of and self.entry_of[a].name == entry_point)


class Summand(Protocol):
    """A utility summand ``f_i``: its upper bound on a partial assignment, exact when complete."""

    def evaluate(self, view: AssignmentView) -> float:
        """A value in ``[0, 1]`` (an upper bound while ``view`` is partial), or negative to forbid."""
        ...


class AgentSummand:
    """A summand that is a sum of per-agent contributions, ``f = sum_a c(a, ep_a)``.

    Subclasses implement :meth:`contribution` (non-negative, and summing to at most 1 over any
    assignment). The search does not bound such summands one by one: it folds all of them and the
    priority summand into one table of what each agent would add on each entry point and bounds
    that jointly (see :func:`evaluate_utility`), which keeps it tight when, say, the priorities
    favour one agent for a task and a distance summand another.
    """

    def contribution(self, agent: int, entry_point: EntryPoint, context: Context | None) -> float:
        raise NotImplementedError

    def evaluate(self, view: AssignmentView) -> float:
        total = sum(self.contribution(a, ep, view.context) for a, ep in view.entry_of.items())
        open_eps = view.open_entry_points()
        for agent in view.unassigned:
            total += max((self.contribution(agent, ep, view.context) for ep in open_eps), default=0.0)
        return total


def _joint_table(plan: Plan, view: AssignmentView) -> tuple[Any, ...]:
    """Per search: ``W[a][e] = w_0 pri(a, e) / n + sum_i w_i c_i(a, e)`` over the priority and the
    agent summands (``None`` where a negative priority forbids), with every agent's entry points
    and every entry point's agents sorted by descending ``W``."""
    key = ("joint", plan.name)
    joint = view.cache.get(key)
    if joint is not None:
        return joint
    n = len(view.agents)
    eps = plan.entry_points
    w0 = plan.utility.priority_weight
    additive = [(ws.weight, ws.summand) for ws in plan.utility.summands
                if isinstance(ws.summand, AgentSummand)]
    table: dict[int, list[float | None]] = {}
    for agent in view.agents:
        row: list[float | None] = []
        for ep in eps:
            p = view.priority(agent, ep)
            if p < 0:
                row.append(None)
                continue
            row.append(w0 * p / n + sum(w * s.contribution(agent, ep, view.context) for w, s in additive))
        table[agent] = row
    rows = {a: sorted(((v, i) for i, v in enumerate(row) if v is not None), key=lambda t: (-t[0], t[1]))
            for a, row in table.items()}
    columns = [sorted(((row[i], a) for a, row in table.items() if row[i] is not None),
                      key=lambda t: (-t[0], t[1])) for i in range(len(eps))]
    joint = view.cache[key] = (table, rows, columns, {ep.name: i for i, ep in enumerate(eps)})
    return joint


def joint_bound(plan: Plan, view: AssignmentView) -> float:
    """The priority summand ``pri`` of equation 3.1 together with the agent summands, weighted.

    Assigned agents count exactly (``-1`` if a negative priority forbids one). The unassigned
    agents are bounded twice and the smaller bound is taken: by each agent's best entry point with
    room left, and by filling each entry point's remaining room with the best values any unassigned
    agent has for it (as many as there are unassigned agents). The second bound sees that only so
    many agents fit a popular task, which keeps the search near-linear where many agents share a
    role. Too few permitted places for the unassigned agents make the node infeasible, unless they
    may idle (worth 0; every other value is non-negative).
    """
    if not view.agents:
        return 0.0
    table, rows, columns, index = _joint_table(plan, view)
    total = 0.0
    for agent, ep in view.entry_of.items():
        v = table[agent][index[ep.name]]
        if v is None:
            return FORBIDDEN
        total += v
    unassigned = view.unassigned
    if not unassigned:
        return total
    counts = view.counts
    eps = plan.entry_points
    room = [len(unassigned) if ep.max is None else min(len(unassigned), ep.max - counts.get(ep.name, 0))
            for ep in eps]
    row_total = 0.0
    for agent in unassigned:
        best = next((v for v, i in rows[agent] if room[i] > 0), 0.0 if view.allow_idling else None)
        if best is None:
            return FORBIDDEN
        row_total += best
    free = set(unassigned)
    slots: list[float] = []
    for i, column in enumerate(columns):
        left = room[i]
        for v, agent in column:
            if left <= 0:
                break
            if agent in free:
                slots.append(v)
                left -= 1
    if len(slots) < len(free) and not view.allow_idling:
        return FORBIDDEN
    return total + min(row_total, sum(heapq.nlargest(len(free), slots)))


def evaluate_utility(plan: Plan, view: AssignmentView) -> float:
    """Equation 3.1 on ``view``: ``-1`` if anything forbids it, else the weighted sum (or its bound)."""
    total = joint_bound(plan, view)
    if total < 0:
        return FORBIDDEN
    for ws in plan.utility.summands:
        if isinstance(ws.summand, AgentSummand):
            continue
        v = ws.summand.evaluate(view)
        if v < 0:
            return FORBIDDEN
        total += ws.weight * v
    return total


class AuctionHeuristic(enum.Enum):
    """The two heuristics of section 9.6 for the auction summand.

    The dissertation's indices are inconsistent between the formulas and the prose (equation 9.2
    takes column maxima but equation 9.3 sums them over agents). We implement the two readings its
    prose describes, both admissible for any cardinalities:

    - ``TASK_MAXIMA`` (equations 9.2-9.4): for every task the best bid of any still unassigned
      agent (the column maximum of ``E``); the unassigned agents are bounded by the largest of these
      values, each task counted as often as it has room left. It holds back the agents that bid
      highest on tasks nobody else wants.
    - ``AGENT_MAXIMA`` (equations 9.5-9.7): every unassigned agent is bounded by its own best bid
      over the tasks with room left (the row maximum of ``E``), i.e. ``h = h_max - sum_i (e_{a_i} -
      E_{a_i, tau_i})``. It is exact when every agent bids highest on the task it gets.
    """

    TASK_MAXIMA = "task-maxima"
    AGENT_MAXIMA = "agent-maxima"


Bids = Mapping[int, Mapping[str, float]]
"""An auction matrix ``E``: agent id to task name to the agent's estimated utility for the task."""


@dataclass(frozen=True)
class AuctionSummand:
    """The auction-based task allocation summand of equation 9.1.

    ``bids(ctx)`` returns the current matrix ``E`` (typically the agents' bids replicated through a
    PROViDE variable: :class:`alica.provide_port.AuctionBoard`). The summand is ``-1`` if an
    assigned agent bid ``<= 0`` on its task, ``0`` while an assigned agent has not bid on its task,
    and otherwise the sum of the working agents' bids divided by the number of all agents (an idle
    agent bids nothing).
    """

    bids: Callable[[Context | None], Bids]
    heuristic: AuctionHeuristic = AuctionHeuristic.AGENT_MAXIMA

    def evaluate(self, view: AssignmentView) -> float:
        key = ("auction-bids", id(self))
        matrix: Bids | None = view.cache.get(key)
        if matrix is None:
            matrix = self.bids(view.context)
            view.cache[key] = matrix
        n = len(view.agents)
        if n == 0:
            return 0.0
        total = 0.0
        unknown = False
        for agent, ep in view.entry_of.items():
            e = matrix.get(agent, {}).get(ep.task.name)
            if e is None:
                unknown = True
            elif e <= 0:
                return FORBIDDEN
            else:
                total += e
        if view.unassigned:
            bound = self._unassigned_bound(view, matrix)
            if bound is None:
                return FORBIDDEN
            if bound < 0:
                unknown = True
            else:
                total += bound
        return 0.0 if unknown else total / n

    def _unassigned_bound(self, view: AssignmentView, matrix: Bids) -> float | None:
        """Bound on the bids of the unassigned agents: ``None`` if one can only get a forbidden
        task, negative if one can get nothing better than an unknown bid (the summand is then 0);
        an agent that may idle instead adds 0."""
        open_eps = view.open_entry_points()
        best_of: dict[int, float] = {}
        for agent in view.unassigned:
            row = matrix.get(agent, {})
            positive = [row[ep.task.name] for ep in open_eps
                        if ep.task.name in row and row[ep.task.name] > 0]
            if positive:
                best_of[agent] = max(positive)
            elif view.allow_idling:
                best_of[agent] = 0.0
            elif any(ep.task.name not in row for ep in open_eps):
                return -1.0
            else:
                return None
        if self.heuristic is AuctionHeuristic.AGENT_MAXIMA:
            return sum(best_of.values())
        slots: list[float] = []
        for ep in open_eps:
            column = [matrix.get(a, {}).get(ep.task.name, 0.0) for a in view.unassigned]
            top = max(column, default=0.0)
            if top <= 0:
                continue
            room = len(view.unassigned) if ep.max is None else ep.max - view.counts.get(ep.name, 0)
            slots.extend([top] * min(room, len(view.unassigned)))
        return sum(heapq.nlargest(len(view.unassigned), slots))

