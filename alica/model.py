"""The ALICA plan model: behaviours, plans, plan types, tasks, roles, variables (chapter 3.1).

Elements are frozen dataclasses written bottom-up in Python: behaviours first, then the plans that
host them in their states, then the plans above those, up to the master plan at the root of the
plan tree. Inside a plan, states, entry points and transitions refer to each other by name (the
names are also what the JSON form stores); across plans, a state holds the child elements
themselves. Code (condition checks, constraint builders, behaviour implementations, utility
summands) is held directly; :mod:`alica.library` names it for saving and loading.

:class:`Program` ties a master plan to its roles and validates the whole hierarchy with
:func:`alica.validation.validate_program`; nothing runs from an invalid program.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Union

if TYPE_CHECKING:
    from alica.behaviour import BasicBehaviour
    from alica.context import ConstraintContext, Context
    from alica.utility import Summand


class StateKind(enum.Enum):
    """Normal states host behaviours and plans; success and failure states are terminal (3.1.2)."""

    NORMAL = "normal"
    SUCCESS = "success"
    FAILURE = "failure"


@dataclass(frozen=True)
class Task:
    """A part of a plan executed by one or more agents (3.1.2). Names are unique in a program."""

    name: str


@dataclass(frozen=True)
class Condition:
    """A condition over the belief base, optionally carrying a constraint (3.1.5, 3.4).

    ``check(ctx)`` decides the condition. ``constraint(ctx)`` builds the solver term this condition
    contributes to queries over the plan variables named in ``variables`` (and the agent variables
    among them); it returns a term, or a ``(term, utility_term)`` pair for optimisation (6.5).
    A condition without a check but with a constraint holds whenever it is evaluated: it exists to
    put its constraint into the store.
    """

    check: Callable[[Context], bool] | None = None
    constraint: Callable[[ConstraintContext], Any] | None = None
    variables: tuple[str, ...] = ()


@dataclass(frozen=True)
class Variable:
    """A plan variable, or an agent variable when ``agent_scope`` names an entry point (3.1.5).

    A plan variable has one value for everyone executing the plan. An agent variable has one value
    per agent assigned to the entry point ``agent_scope``, so the number of values follows the
    assignment at run time. ``components`` makes the variable a vector (for example ``("x", "y")``
    for a position); each component ranges over ``[lo, hi]``.
    """

    name: str
    lo: float
    hi: float
    components: tuple[str, ...] = ()
    agent_scope: str | None = None


@dataclass(frozen=True)
class Behaviour:
    """An atomic single-agent activity (3.1.1), run by an instance of ``implementation``.

    ``implementation`` is a :class:`alica.behaviour.BasicBehaviour` subclass (or a factory making
    one); one instance lives for each activation. ``frequency`` limits how often it runs, in runs
    per second of the engine's time; ``None`` runs it on every engine tick. The precondition must
    hold before it starts, the runtime condition while it runs (else it fails), and the
    postcondition when it reports success (else the success counts as a failure).
    """

    name: str
    implementation: Callable[[], BasicBehaviour]
    frequency: float | None = None
    precondition: Condition | None = None
    runtime_condition: Condition | None = None
    postcondition: Condition | None = None


@dataclass(frozen=True)
class State:
    """A state of a plan's state machine; it hosts behaviours, plans and plan types (3.1.2)."""

    name: str
    children: tuple[AbstractPlan, ...] = ()
    kind: StateKind = StateKind.NORMAL

    @property
    def terminal(self) -> bool:
        return self.kind is not StateKind.NORMAL


@dataclass(frozen=True)
class EntryPoint:
    """The initial state of one task's state machine, with its cardinality (3.1.2).

    Between ``min`` and ``max`` agents (``None``: unbounded) execute the task. ``validity`` is the
    estimated execution time of the task in seconds (9.5): teammates keep an agent that falls
    silent in its task for that long after it last reported, instead of re-allocating at once.

    ``success_required`` says whether the plan's success waits for this task: ``True`` requires
    at least ``max(min, 1)`` of its agents in success states, ``False`` never waits for it (a
    watcher task with no success state, say), and ``None``, the default, requires it exactly when
    ``min >= 1``, the rule plans had before the flag existed.
    """

    name: str
    task: Task
    state: str
    min: int = 1
    max: int | None = 1
    validity: float | None = None
    success_required: bool | None = None

    def admits(self, count: int) -> bool:
        """Whether ``count`` agents satisfy this entry point's cardinality."""
        return count >= self.min and (self.max is None or count <= self.max)

    @property
    def successes_needed(self) -> int:
        """How many of this task's agents must be in success states for the plan to succeed."""
        required = self.min >= 1 if self.success_required is None else self.success_required
        return max(self.min, 1) if required else 0


@dataclass(frozen=True)
class Transition:
    """A directed edge between two states of a plan with its condition (3.1.2, 3.6.1)."""

    source: str
    target: str
    condition: Condition
    name: str = ""

    def __post_init__(self) -> None:
        if not self.name:
            object.__setattr__(self, "name", f"{self.source}->{self.target}")


@dataclass(frozen=True)
class Synchronisation:
    """Transitions of one plan that all agents in their source states take together (3.1.3).

    The timeouts bound one attempt of the handshake (:mod:`alica.sync`), in seconds on each
    agent's own clock from the attempt's first talk; ``None`` waits for ever. ``talk_timeout``
    bounds the talk phase, the wait for every participant's condition to hold: past it the agent
    starts the attempt afresh. ``sync_timeout`` bounds the attempt up to the transition: past it
    the agent abandons the attempt and does not take the transition for it. Either way a new
    attempt starts at once while the agent's condition holds. Under message loss a timeout can
    split the participants (some took the transition, the others abandoned it): no handshake
    bounded in time avoids that (see :mod:`alica.sync`).
    """

    name: str
    transitions: tuple[str, ...]
    talk_timeout: float | None = None
    sync_timeout: float | None = None


@dataclass(frozen=True)
class WeightedSummand:
    """One summand ``w_i f_i`` of a plan's utility function (equation 3.1)."""

    weight: float
    summand: Summand


@dataclass(frozen=True)
class Utility:
    """A plan's utility function: ``w_0 pri + sum w_i f_i`` (equation 3.1).

    The weights (``priority_weight`` and those of ``summands``) must sum to one. ``threshold`` is
    the adaptation margin of the dynamic allocation rule (3.2.5): a running assignment is replaced
    only by one whose utility is higher by more than this.
    """

    priority_weight: float = 1.0
    summands: tuple[WeightedSummand, ...] = ()
    threshold: float = 0.1


@dataclass(frozen=True)
class Plan:
    """A multi-agent plan: one state machine per task, its conditions, variables and utility."""

    name: str
    states: tuple[State, ...]
    entry_points: tuple[EntryPoint, ...]
    transitions: tuple[Transition, ...] = ()
    synchronisations: tuple[Synchronisation, ...] = ()
    utility: Utility = field(default_factory=Utility)
    precondition: Condition | None = None
    runtime_condition: Condition | None = None
    variables: tuple[Variable, ...] = ()
    # Name indexes for the engine, built once (excluded from comparison and repr).
    _state: Mapping[str, State] = field(init=False, repr=False, compare=False)
    _entry_point: Mapping[str, EntryPoint] = field(init=False, repr=False, compare=False)
    _outgoing: Mapping[str, tuple[Transition, ...]] = field(init=False, repr=False, compare=False)
    _sync_of: Mapping[str, Synchronisation] = field(init=False, repr=False, compare=False)
    _variable: Mapping[str, Variable] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        outgoing: dict[str, list[Transition]] = {}
        for t in self.transitions:
            outgoing.setdefault(t.source, []).append(t)
        sync_of = {name: s for s in self.synchronisations for name in s.transitions}
        indexes = {
            "_state": {s.name: s for s in self.states},
            "_entry_point": {e.name: e for e in self.entry_points},
            "_outgoing": {k: tuple(v) for k, v in outgoing.items()},
            "_sync_of": sync_of,
            "_variable": {v.name: v for v in self.variables},
        }
        for key, value in indexes.items():
            object.__setattr__(self, key, MappingProxyType(value))

    def state(self, name: str) -> State:
        return self._state[name]

    def entry_point(self, name: str) -> EntryPoint:
        return self._entry_point[name]

    def outgoing(self, state: str) -> tuple[Transition, ...]:
        """Transitions leaving ``state``, in declaration order."""
        return self._outgoing.get(state, ())

    def synchronisation_of(self, transition: str) -> Synchronisation | None:
        return self._sync_of.get(transition)

    def variable(self, name: str) -> Variable:
        return self._variable[name]

    def has_variable(self, name: str) -> bool:
        return name in self._variable

    def has_state(self, name: str) -> bool:
        return name in self._state

    def has_entry_point(self, name: str) -> bool:
        return name in self._entry_point

    def reachable(self, start: str) -> frozenset[str]:
        """States reachable from ``start`` by transitions, ``start`` included."""
        seen = {start}
        frontier = [start]
        while frontier:
            for t in self.outgoing(frontier.pop()):
                if t.target not in seen:
                    seen.add(t.target)
                    frontier.append(t.target)
        return frozenset(seen)


@dataclass(frozen=True)
class PlanType:
    """A set of alternative plans for the same goal; the best one is chosen by utility (3.1.2)."""

    name: str
    plans: tuple[Plan, ...]


AbstractPlan = Union[Plan, PlanType, Behaviour]


@dataclass(frozen=True)
class Role:
    """A role with its task priorities (3.1.4): values up to 1; a negative priority forbids."""

    name: str
    priorities: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "priorities", MappingProxyType(dict(self.priorities)))


@dataclass(frozen=True)
class Program:
    """A master plan with everything below it and the roles agents may hold.

    Construction validates the whole program (see :mod:`alica.validation`) and raises
    :class:`alica.validation.PlanError` listing every problem with its element and field.
    ``default_priority`` is the priority of a task that a role does not mention.

    ``allow_idling`` gives every plan an implicit idle entry point (cardinality 0 to unbounded,
    priority 0): agents that do not fit the plan's entry points, or that no entry point admits,
    idle in it instead of making the allocation fail (:mod:`alica.allocation`). It belongs to the
    program, not to one agent's configuration, because every agent must allocate alike.
    """

    master: Plan
    roles: tuple[Role, ...]
    default_priority: float = 0.0
    allow_idling: bool = True
    _role: Mapping[str, Role] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        from alica.validation import PlanError, validate_program

        issues = validate_program(self)
        if issues:
            raise PlanError(issues)
        object.__setattr__(self, "_role", MappingProxyType({r.name: r for r in self.roles}))

    def role(self, name: str) -> Role:
        return self._role[name]

    def has_role(self, name: str) -> bool:
        return name in self._role

    def priority(self, role: Role, task: Task) -> float:
        return role.priorities.get(task.name, self.default_priority)

    def plans(self) -> Iterator[Plan]:
        """Every plan of the program once, the master first, then depth-first."""
        seen: set[str] = set()
        stack: list[Plan] = [self.master]
        while stack:
            plan = stack.pop()
            if plan.name in seen:
                continue
            seen.add(plan.name)
            yield plan
            below: list[Plan] = []
            for state in plan.states:
                for child in state.children:
                    if isinstance(child, Plan):
                        below.append(child)
                    elif isinstance(child, PlanType):
                        below.extend(child.plans)
            stack.extend(reversed(below))

    def plan_types(self) -> Iterator[PlanType]:
        seen: set[str] = set()
        for plan in self.plans():
            for state in plan.states:
                for child in state.children:
                    if isinstance(child, PlanType) and child.name not in seen:
                        seen.add(child.name)
                        yield child

    def behaviours(self) -> Iterator[Behaviour]:
        seen: set[str] = set()
        for plan in self.plans():
            for state in plan.states:
                for child in state.children:
                    if isinstance(child, Behaviour) and child.name not in seen:
                        seen.add(child.name)
                        yield child

    def tasks(self) -> Iterator[Task]:
        seen: set[str] = set()
        for plan in self.plans():
            for ep in plan.entry_points:
                if ep.task.name not in seen:
                    seen.add(ep.task.name)
                    yield ep.task
