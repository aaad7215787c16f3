"""The plan base: the tree of plans and behaviours an agent currently runs (3.2.2).

A :class:`RunningPlan` is one node of the plan tree. A plan node knows the plan chosen for its
place, the agent's own entry point and state, and the assignment of every teammate to the plan's
entry points and their states as far as this agent believes it, and which agents idle in it; a
behaviour node holds the behaviour's implementation instance. An agent that idles in a plan has a
node for it without entry point, state or children. Its ``context`` names the node's place in the
tree (the path of plans and states from the root), so that agents can compare what they run in
the same place.
"""

from __future__ import annotations

import enum
import math
from typing import TYPE_CHECKING

from alica.authority import CycleDetector
from alica.model import AbstractPlan, Behaviour, Condition, EntryPoint, Plan, State, StateKind

if TYPE_CHECKING:
    from alica.behaviour import BasicBehaviour


class NodeStatus(enum.Enum):
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"


def child_context(parent_context: str, state: str, abstract: AbstractPlan) -> str:
    return f"{parent_context}/{state}/{abstract.name}"


class RunningPlan:
    """A node of the plan tree (a plan or a behaviour) with its execution state."""

    __slots__ = (
        "abstract", "element", "parent", "context", "children", "failures", "fail_handling",
        "status", "removed",
        # plan nodes
        "entry_point", "state", "entry_of", "state_of", "idle", "allocated", "allocation_needed",
        "failed_plans",
        "state_since", "task_since", "transition_condition", "cycles", "frozen_until",
        "overriding_until", "last_adaptation", "adapt_signature",
        # behaviour nodes
        "impl", "started", "last_run",
    )

    def __init__(self, abstract: AbstractPlan, element: Plan | Behaviour, parent: RunningPlan | None,
                 context: str, cycles: CycleDetector | None, now: float) -> None:
        self.abstract = abstract
        self.element = element
        self.parent = parent
        self.context = context
        self.children: list[RunningPlan] = []
        self.failures = 0
        self.fail_handling = False
        self.status = NodeStatus.RUNNING
        self.removed = False
        self.entry_point: EntryPoint | None = None
        self.state: State | None = None
        self.entry_of: dict[int, str] = {}
        self.state_of: dict[int, str] = {}
        self.idle: set[int] = set()
        self.allocated: set[int] = set()
        """The agents the last allocation adopted here covered, working or idle: when the
        available agents differ, the dynamic allocation rule repairs the assignment."""
        self.allocation_needed = False
        self.failed_plans: set[str] = set()
        self.state_since = now
        self.task_since = now
        self.transition_condition: Condition | None = None
        self.cycles = cycles
        self.frozen_until = -math.inf
        self.overriding_until = -math.inf
        self.last_adaptation = now
        self.adapt_signature: tuple[tuple[int, str | None], ...] = ()
        self.impl: BasicBehaviour | None = None
        self.started = False
        self.last_run = -math.inf

    @property
    def is_behaviour(self) -> bool:
        return isinstance(self.element, Behaviour)

    @property
    def plan(self) -> Plan:
        """The plan of a plan node (a behaviour node has none)."""
        assert isinstance(self.element, Plan)
        return self.element

    def agents_in_state(self, state: str) -> list[int]:
        """Agents this node believes to be in ``state`` of its plan, ascending."""
        return sorted(a for a, s in self.state_of.items() if s == state)

    def agents_of(self, entry_point: str) -> tuple[int, ...]:
        return tuple(sorted(a for a, e in self.entry_of.items() if e == entry_point))

    def finished(self, agent: int) -> bool:
        """Whether ``agent`` is believed to be in a success state of this plan (its task is done:
        it keeps its place in the assignment, even after it moved on)."""
        state = self.state_of.get(agent)
        return state is not None and self.plan.state(state).kind is StateKind.SUCCESS

    def assignment_valid(self) -> bool:
        """Every entry point's cardinality holds for the believed assignment."""
        counts = {ep.name: 0 for ep in self.plan.entry_points}
        for e in self.entry_of.values():
            if e in counts:
                counts[e] += 1
        return all(ep.admits(counts[ep.name]) for ep in self.plan.entry_points)

    def succeeded(self) -> bool:
        """A behaviour that reported success, or a plan whose tasks reached success states: every
        entry point that requires success has enough agents in success states
        (:attr:`alica.model.EntryPoint.successes_needed`), and at least one agent succeeded."""
        if self.is_behaviour:
            return self.status is NodeStatus.SUCCEEDED
        if self.status is not NodeStatus.RUNNING:
            return False
        plan = self.plan
        done: dict[str, int] = {}
        for agent, ep in self.entry_of.items():
            s = self.state_of.get(agent)
            if s is not None and plan.state(s).kind is StateKind.SUCCESS:
                done[ep] = done.get(ep, 0) + 1
        if not done:
            return False
        return all(done.get(ep.name, 0) >= ep.successes_needed for ep in plan.entry_points)

    def failed(self) -> bool:
        return self.status is NodeStatus.FAILED or self.fail_handling

    def walk(self) -> list[RunningPlan]:
        """This node and all below it, depth first in order."""
        out = [self]
        for child in self.children:
            out.extend(child.walk())
        return out
