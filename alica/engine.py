"""The ALICA engine of one agent: ``tick(now)`` runs the program one step (3.2).

An engine owns the agent's plan base (the tree of :class:`alica.running_plan.RunningPlan`), its
team observer, its synchronisation module and its variable queries; it talks to teammates only
through its :class:`alica.port.Port`. It never reads a clock: ``now`` is an argument of every call
(virtual time in a simulation, wall time on a real network), so the same engine runs in both.

One tick:

1. takes in what the port received (plan trees, roles, synchronisation talk and ready, authority
   claims, solver results) and updates the team (timeouts, persistent states);
2. folds the teammates' plan trees into the assignment of every running plan (and notices
   allocation conflicts);
3. applies the operational rules of :mod:`alica.rules` in order to every node of the plan tree,
   repeatedly, until none applies or ``max_rule_applications`` is reached;
4. runs the active behaviours that are due at their frequency;
5. publishes its plan tree (periodically, and when it changed) and any other changed message.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from cnsmt import Solver

from alica.allocation import Allocation, allocate, assignment_utility, role_priorities
from alica.authority import AuthorityOrder, ChangeReason, CycleDetector
from alica.behaviour import Status
from alica.context import Context
from alica.messages import (AuthorityInfo, MessageKind, PlanTree, PlanTreeEntry, Received,
                            RoleSwitch)
from alica.model import (Behaviour, Condition, Plan, PlanType, Program, Role, StateKind,
                         Synchronisation, Transition)
from alica.port import Port
from alica.queries import Negotiation, NegotiationMemo, QueryResult, provide_query, run_query
from alica.rules import RULES, Rule
from alica.running_plan import NodeStatus, RunningPlan, child_context
from alica.sync import SyncModule
from alica.team import TeamObserver, exclusion_count
from alica.varsync import VariableSync

_EPS = 1e-9


@dataclass(frozen=True)
class EngineConfig:
    """Engine parameters; the defaults follow the dissertation where it gives values.

    - ``max_rule_applications``: rule applications per tick before the engine stops and runs the
      behaviours anyway (the remaining changes happen next tick).
    - ``plan_tree_period``: how often the plan tree is broadcast (ALICA uses about 10 Hz, 3.3).
    - ``allocation_patience``: how long after entering a state an impossible allocation of its
      plans is retried before the plan fails (teammates entering too may not have reported yet).
    - ``burst_mean``, ``exclusion_probability``: ``lambda`` and ``p_down`` of equation 3.2; an agent
      is excluded after ``exclusion_count(...)`` missed plan trees, unless ``agent_timeout`` sets the
      timeout in seconds directly.
    - ``adaptation_period``: how often the dynamic allocation rule looks for a better assignment.
    - ``conflict_cycles``, ``cycle_window``: more than this many allocation cycles within the window
      is a conflict (3.6.2 regards more than two as one).
    - ``authority_duration``: how long an authority claim is asserted after a conflict, and
      obeyed after the claim was last seen; it doubles each time the same place conflicts again,
      up to ``authority_max_duration`` (ALICA's cycle manager backs off the same way).
    - ``authority_order``: who wins an authority election.
    - ``sync_linger``: how long a synchronisation keeps publishing after this agent left it.
    - ``success_linger``: how long the plan tree keeps reporting a plan this agent left from a
      success state, so that teammates still in it count the task as done (task success rule).
    """

    max_rule_applications: int = 100
    plan_tree_period: float = 0.1
    allocation_patience: float = 0.5
    burst_mean: float = 10.0
    exclusion_probability: float = 1e-3
    agent_timeout: float | None = None
    adaptation_period: float = 1.0
    conflict_cycles: int = 2
    cycle_window: float = 5.0
    authority_duration: float = 2.0
    authority_max_duration: float = 30.0
    authority_order: AuthorityOrder = AuthorityOrder.LOWEST_ID
    sync_linger: float = 10.0
    success_linger: float = 3.0

    def __post_init__(self) -> None:
        positive = {"plan_tree_period": self.plan_tree_period, "burst_mean": self.burst_mean,
                    "allocation_patience": self.allocation_patience,
                    "adaptation_period": self.adaptation_period, "cycle_window": self.cycle_window,
                    "authority_duration": self.authority_duration,
                    "authority_max_duration": self.authority_max_duration,
                    "sync_linger": self.sync_linger, "success_linger": self.success_linger}
        if self.agent_timeout is not None:
            positive["agent_timeout"] = self.agent_timeout
        for name, value in positive.items():
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"EngineConfig.{name} must be a positive number, got {value!r}")
        if self.max_rule_applications < 1:
            raise ValueError(f"EngineConfig.max_rule_applications must be at least 1, "
                             f"got {self.max_rule_applications}")
        if self.conflict_cycles < 0:
            raise ValueError(f"EngineConfig.conflict_cycles must be >= 0, got {self.conflict_cycles}")
        if not 0 < self.exclusion_probability < 1:
            raise ValueError(f"EngineConfig.exclusion_probability must be in (0, 1), "
                             f"got {self.exclusion_probability}")

    @property
    def timeout(self) -> float:
        """Seconds without a plan tree after which an agent leaves the team (equation 3.2)."""
        if self.agent_timeout is not None:
            return self.agent_timeout
        return exclusion_count(self.burst_mean, self.exclusion_probability) * self.plan_tree_period


@dataclass
class EngineStats:
    """Counters of what the engine did, for tests, monitoring and benchmarks."""

    ticks: int = 0
    rules: dict[Rule, int] = field(default_factory=lambda: {r: 0 for r, _ in RULES})
    limit_hits: int = 0
    allocations: int = 0
    conflicts: int = 0
    authority_overrides: int = 0
    behaviour_runs: int = 0
    dropped_roles: int = 0
    forgotten: int = 0
    """Agents the application reported gone (:meth:`Engine.forget`)."""


class Engine:
    """The ALICA engine of agent ``agent_id`` running ``program`` in role ``role``.

    ``world`` is the belief base handed to conditions, behaviours and summands (any object). The
    engine starts with the initialisation rule on its first :meth:`tick`.
    """

    def __init__(self, program: Program, agent_id: int, role: Role | str, port: Port, *,
                 world: Any = None, config: EngineConfig | None = None,
                 solver: Solver | None = None) -> None:
        if isinstance(agent_id, bool) or not isinstance(agent_id, int):
            raise TypeError(f"agent_id must be an int, got {agent_id!r}")
        name = role.name if isinstance(role, Role) else role
        if not program.has_role(name):
            raise ValueError(f"role {name!r} is not a role of the program "
                             f"(roles: {', '.join(r.name for r in program.roles)})")
        self.program = program
        self.agent_id = agent_id
        self.role = program.role(name)
        self.port = port
        self.world = world
        self.config = config or EngineConfig()
        self.team = TeamObserver(agent_id, name, self.config.timeout)
        self.sync = SyncModule(agent_id, self.config.sync_linger)
        self.varsync = VariableSync(agent_id)
        self.negotiations = NegotiationMemo()
        self.solver = solver
        self.stats = EngineStats()
        self.root: RunningPlan | None = None
        self._now = -math.inf
        self._last_reset = -math.inf
        self._seq = 0
        self._revision = 0
        self._tree_shape: tuple[tuple[str, str, str, str], ...] = ()
        self._last_tree = -math.inf
        self._tree_dirty = True
        self._role_dirty = True
        self._sense_needed = True
        self._refreshed: set[int] = set()
        self._authority_in: dict[str, dict[int, AuthorityInfo]] = {}
        self._authority_out: tuple[AuthorityInfo, ...] = ()
        self._conflicts: dict[str, int] = {}
        self._finished: dict[str, tuple[PlanTreeEntry, float]] = {}
        self._sync_eps: dict[tuple[str, str], frozenset[str]] = {}
        self._handlers: dict[MessageKind, Callable[[Received, float], None]] = {
            MessageKind.PLAN_TREE: self._on_plan_tree,
            MessageKind.ROLE: self._on_role,
            MessageKind.SYNC_TALK: self._on_sync_talk,
            MessageKind.SYNC_READY: self._on_sync_ready,
            MessageKind.AUTHORITY: self._on_authority,
            MessageKind.SOLUTION: self._on_solution,
        }

    # =========================================================================================
    # the tick
    # =========================================================================================
    def tick(self, now: float) -> None:
        """Run one engine step at time ``now`` (seconds, never decreasing)."""
        if not math.isfinite(now):
            raise ValueError(f"time must be a finite number of seconds, got {now!r}")
        if now < self._now:
            raise ValueError(f"time went backwards: {now} after {self._now}")
        self._now = now
        self.stats.ticks += 1
        for received in self.port.poll(now):
            if received.sender != self.agent_id:
                self._handlers[received.kind](received, now)
        before = self.team.team
        team_changed = self.team.update(now)
        if team_changed:
            self._sense_needed = True
            for agent in set(before) - set(self.team.team):
                self.sync.forget(agent)
                self.varsync.forget(agent)
        if self.root is None or (team_changed and self.root.entry_point is None
                                 and self.agent_id not in self.root.idle):
            self.reset_root(now)    # initialisation, or a retry once the team may allow one
        if self._sense_needed:
            self._sense_needed = False
            for node in self._plan_nodes():
                self._sense(node, now)
        elif self._refreshed:
            for node in self._plan_nodes():
                self._sense(node, now, self._refreshed)
        self._refreshed.clear()
        self._apply_rules(now)
        self._run_behaviours(now)
        self.sync.sweep(now, self._moved_on)
        self._publish(now)

    def _apply_rules(self, now: float) -> None:
        budget = self.config.max_rule_applications
        while budget > 0:
            assert self.root is not None
            applied = self._visit(self.root, now, budget)
            if applied == 0:
                return
            budget -= applied
        self.stats.limit_hits += 1

    def _visit(self, node: RunningPlan, now: float, budget: int) -> int:
        applied = 0
        for rule, apply in RULES:
            if node.removed or applied >= budget:
                return applied
            if apply(self, node, now):
                applied += 1
                self.stats.rules[rule] += 1
        for child in list(node.children):
            if applied >= budget or node.removed:
                break
            if not child.removed:
                applied += self._visit(child, now, budget - applied)
        return applied

    # =========================================================================================
    # input
    # =========================================================================================
    def _on_plan_tree(self, r: Received, now: float) -> None:
        assert isinstance(r.payload, PlanTree)
        news = self.team.on_plan_tree(r.sender, r.payload, now)
        if news is True:
            self._sense_needed = True
        elif news is False:
            self._refreshed.add(r.sender)

    def _on_role(self, r: Received, now: float) -> None:
        assert isinstance(r.payload, RoleSwitch)
        if not self.program.has_role(r.payload.role):
            self.stats.dropped_roles += 1
            return
        if self.team.role_of(r.sender) != r.payload.role:
            self.team.on_role(r.sender, r.payload.role)
            self._sense_needed = True

    def _on_sync_talk(self, r: Received, now: float) -> None:
        self.sync.on_talks(r.sender, r.payload)  # type: ignore[arg-type]

    def _on_sync_ready(self, r: Received, now: float) -> None:
        self.sync.on_readies(r.sender, r.payload)  # type: ignore[arg-type]

    def _on_authority(self, r: Received, now: float) -> None:
        for claims in self._authority_in.values():
            claims.pop(r.sender, None)
        for info in r.payload:  # type: ignore[union-attr]
            assert isinstance(info, AuthorityInfo)
            self._authority_in.setdefault(info.context, {})[r.sender] = info

    def _on_solution(self, r: Received, now: float) -> None:
        self.varsync.on_results(r.sender, r.payload)  # type: ignore[arg-type]

    # =========================================================================================
    # sensing: teammates' plan trees into the assignments
    # =========================================================================================
    def available(self, node: RunningPlan) -> list[int]:
        """The agents that work on ``node``: the team for the root, else the agents the parent
        believes to be in the state hosting ``node`` (ascending, this agent included)."""
        parent = node.parent
        if parent is None:
            return list(self.team.team)
        assert parent.state is not None
        return parent.agents_in_state(parent.state.name)

    def _sense(self, node: RunningPlan, now: float, agents: Iterable[int] | None = None) -> None:
        """Fold teammates' plan trees into ``node``'s assignment: every available agent's (when
        ``agents`` is ``None``: the team or the plans changed) or just those of ``agents`` (they
        re-sent unchanged trees, which still counts when they contradict this agent's belief)."""
        available = set(self.available(node))
        plan = node.plan
        if agents is None:
            for agent in [a for a in node.entry_of if a not in available]:
                entry = self.team.entry(agent, node.context)
                if (entry is not None and entry.succeeded and entry.plan == plan.name
                        and plan.has_state(entry.state)):
                    node.state_of[agent] = entry.state      # it finished its task and moved on
                if not node.finished(agent):
                    del node.entry_of[agent]
                    node.state_of.pop(agent, None)
            node.idle &= available
            agents = available
        # while an authority's assignment holds (our own or one we obey), teammates' contrary
        # claims (an agent it idles claiming a place, too) are not folded in: they are expected
        # to adopt it
        locked = now < node.overriding_until or now < node.frozen_until
        for agent in sorted(agents):
            if agent == self.agent_id or agent not in available:
                continue
            entry = self.team.entry(agent, node.context)
            if entry is None:
                continue
            if entry.plan != plan.name:
                if node.cycles is not None:
                    node.cycles.mismatch(now)
                continue
            if not plan.has_entry_point(entry.entry_point):
                continue
            old = node.entry_of.get(agent)
            if old != entry.entry_point:
                if locked and (old is not None or agent in node.idle):
                    continue
                node.entry_of[agent] = entry.entry_point
                node.idle.discard(agent)
                if node.cycles is not None:
                    node.cycles.record(agent, old, entry.entry_point, ChangeReason.MESSAGE, now)
            if plan.has_state(entry.state):
                node.state_of[agent] = entry.state
        if (node.cycles is not None and node.entry_point is not None
                and node.overriding_until <= now and node.cycles.conflict(now)):
            self.stats.conflicts += 1
            node.cycles.reset()
            self._conflicts[node.context] = self._conflicts.get(node.context, 0) + 1
            if self.config.authority_order.leader(available) == self.agent_id:
                self._assert_authority(node, now)

    def _assert_authority(self, node: RunningPlan, now: float) -> None:
        """Claim authority over ``node``'s assignment; a context that keeps conflicting gets
        twice the time at each repetition (up to ``authority_max_duration``)."""
        repeats = max(0, self._conflicts.get(node.context, 1) - 1)
        duration = min(self.config.authority_duration * 2.0 ** repeats,
                       self.config.authority_max_duration)
        node.overriding_until = now + duration
        alloc = self._own_allocation(node, now)    # the claim is this agent's own best view
        if alloc is not None:
            self._adopt(node, alloc, None, now)
        self._refresh_authority_out(now)

    def _own_allocation(self, node: RunningPlan, now: float) -> Allocation | None:
        """The best allocation of ``node``'s agents by this agent's beliefs; silent agents (9.5)
        and agents that finished their task keep their entry points."""
        parent = node.parent if node.parent is not None else node
        kept = {a: e for a, e in node.entry_of.items()
                if self.team.is_silent(a) or node.finished(a)}
        return self._allocate([node.plan], self._agents_of(node), parent, now,
                              fixed={node.plan.name: kept})

    def _agents_of(self, node: RunningPlan) -> list[int]:
        """The agents an allocation of ``node`` covers: those available, and those that already
        finished their task in it."""
        finished = [a for a in node.entry_of if node.finished(a)]
        return sorted(set(self.available(node)) | set(finished))

    def _refresh_authority_out(self, now: float) -> None:
        out = tuple(AuthorityInfo(n.context, n.plan.name, tuple(sorted(n.entry_of.items())))
                    for n in self._plan_nodes() if n.overriding_until > now)
        if out != self._authority_out:
            self._authority_out = out
            self.port.publish(MessageKind.AUTHORITY, out, now)

    # =========================================================================================
    # plan base operations used by the rules
    # =========================================================================================
    def holds(self, condition: Condition | None, node: RunningPlan, now: float) -> bool:
        """Evaluate a condition in ``node``; absent conditions and pure constraints hold."""
        if condition is None or condition.check is None:
            return True
        return bool(condition.check(Context(self, node, now)))

    def sync_participants(self, node: RunningPlan, sync: Synchronisation) -> list[int]:
        """Agents assigned to the tasks whose state machines contain the synchronised
        transitions' source states, within the team."""
        plan = node.plan
        key = (plan.name, sync.name)
        eps = self._sync_eps.get(key)
        if eps is None:
            sources = {t.source for t in plan.transitions if t.name in sync.transitions}
            eps = frozenset(ep.name for ep in plan.entry_points if sources & plan.reachable(ep.state))
            self._sync_eps[key] = eps
        team = set(self.team.team)
        return sorted(a for a, e in node.entry_of.items() if e in eps and a in team)

    def committed_in_sync(self, node: RunningPlan) -> bool:
        assert node.state is not None
        plan = node.plan
        for t in plan.outgoing(node.state.name):
            sync = plan.synchronisation_of(t.name)
            if sync is not None and self.sync.active((node.context, sync.name)):
                return True
        return False

    def move(self, node: RunningPlan, transition: Transition, now: float) -> None:
        """Transition rule: leave the state (its plans and behaviours end), enter the target."""
        self._leave_state(node, now)
        node.state = node.plan.state(transition.target)
        node.state_of[self.agent_id] = node.state.name
        node.state_since = now
        node.transition_condition = transition.condition
        node.allocation_needed = True
        self._tree_dirty = True

    def _leave_state(self, node: RunningPlan, now: float) -> None:
        assert node.state is not None
        plan = node.plan
        for t in plan.outgoing(node.state.name):
            sync = plan.synchronisation_of(t.name)
            if sync is not None:
                self.sync.leave((node.context, sync.name), now)
        self._clear_children(node, now)
        node.failed_plans.clear()

    def _clear_children(self, node: RunningPlan, now: float) -> None:
        for child in node.children:
            self._deactivate(child, now)
        node.children = []
        self._tree_dirty = True

    def _deactivate(self, node: RunningPlan, now: float) -> None:
        node.removed = True
        if node.is_behaviour:
            self._terminate_behaviour(node, now)
            return
        if node.state is not None:
            plan = node.plan
            for t in plan.outgoing(node.state.name):
                sync = plan.synchronisation_of(t.name)
                if sync is not None:
                    self.sync.leave((node.context, sync.name), now)
            if node.state.kind is StateKind.SUCCESS and node.entry_point is not None:
                # task success rule: teammates still in the plan must learn the task was done
                entry = PlanTreeEntry(node.context, plan.name, node.entry_point.name,
                                      node.state.name, True, None)
                self._finished[node.context] = (entry, now + self.config.success_linger)
        for child in node.children:
            self._deactivate(child, now)
        node.children = []

    def fail(self, node: RunningPlan) -> None:
        """Mark ``node`` failed (abort): its failure count grows and the repair rules take over."""
        node.failures += 1
        node.fail_handling = True
        node.status = NodeStatus.FAILED
        if not node.is_behaviour:
            self._clear_children(node, self._now)

    def restart_behaviour(self, node: RunningPlan, now: float) -> None:
        self._terminate_behaviour(node, now)
        node.started = False
        node.last_run = -math.inf
        node.status = NodeStatus.RUNNING
        node.fail_handling = False

    def restart_task(self, node: RunningPlan, now: float) -> None:
        """Plan redo: the agent starts its task again at its entry point's initial state."""
        assert node.entry_point is not None
        self._enter_task(node, node.entry_point.name, now)
        node.status = NodeStatus.RUNNING
        node.fail_handling = False

    def replace(self, node: RunningPlan, now: float) -> None:
        """Plan replace: the parent re-allocates its state without the failed plan."""
        parent = node.parent
        assert parent is not None
        parent.failed_plans.add(node.element.name)
        self._clear_children(parent, now)
        parent.allocation_needed = True

    def propagate(self, node: RunningPlan, now: float) -> None:
        parent = node.parent
        assert parent is not None
        self.fail(parent)

    def reset_this_tick(self, now: float) -> bool:
        """Whether the program was (re)initialised during the current tick."""
        return self._last_reset == now

    def reset_root(self, now: float) -> None:
        """Initialisation (and top fail): allocate the team to the master plan from scratch."""
        self._last_reset = now
        if self.root is not None:
            self._deactivate(self.root, now)
        master = self.program.master
        root = RunningPlan(master, master, None, master.name, self._cycle_detector(), now)
        self.root = root
        self._tree_dirty = True
        alloc = self._allocate([master], self.available(root), root, now,
                               fixed=self._plan_tree_fixed(root.context, [master]))
        if alloc is not None:
            self._adopt(root, alloc, ChangeReason.UTILITY, now)

    def allocate_children(self, node: RunningPlan, now: float) -> bool:
        """Allocation rule: create the running plans and behaviours of ``node``'s state."""
        assert node.state is not None
        agents = node.agents_in_state(node.state.name)
        children: list[RunningPlan] = []
        for abstract in node.state.children:
            context = child_context(node.context, node.state.name, abstract)
            if isinstance(abstract, Behaviour):
                children.append(RunningPlan(abstract, abstract, node, context, None, now))
                continue
            plans = [p for p in (abstract.plans if isinstance(abstract, PlanType) else (abstract,))
                     if p.name not in node.failed_plans
                     and self.holds(p.precondition, node, now)]
            alloc = self._allocate(plans, agents, node, now,
                                   fixed=self._plan_tree_fixed(context, plans))
            if alloc is None:
                alloc = self._allocate(plans, agents, node, now)
            if alloc is None:
                for child in children:
                    self._deactivate(child, now)
                return False
            child = RunningPlan(abstract, alloc.plan, node, context, self._cycle_detector(), now)
            self._adopt(child, alloc, ChangeReason.UTILITY, now)
            children.append(child)
        node.children = children
        self._tree_dirty = True
        for child in children:
            if not child.is_behaviour:
                self._sense(child, now)
        return True

    def adapt(self, node: RunningPlan, now: float) -> bool:
        """Dynamic allocation: repair the assignment when the available agents changed since the
        last allocation (an agent came, or left, which may free a place for an idle one) or it
        became invalid; otherwise, every ``adaptation_period``, take a better one if its utility
        exceeds the current one by more than the plan's threshold."""
        if now < node.frozen_until or now < node.overriding_until:
            return False
        available = self._agents_of(node)
        forced = set(available) != node.allocated or not node.assignment_valid()
        if not forced and now - node.last_adaptation < self.config.adaptation_period - _EPS:
            return False
        node.last_adaptation = now
        plan = node.plan
        signature = tuple((a, self.team.role_of(a)) for a in available)
        if not forced and not plan.utility.summands and signature == node.adapt_signature:
            return False    # priorities only, same agents and roles: the optimum cannot have moved
        node.adapt_signature = signature
        parent = node.parent if node.parent is not None else node
        alloc: Allocation | None = None
        if forced:
            keep = {a: e for a, e in node.entry_of.items() if a in set(available)}
            alloc = self._allocate([plan], available, parent, now, fixed={plan.name: keep})
        if alloc is None:
            alloc = self._own_allocation(node, now)
        if alloc is None:
            return False
        new = alloc.entry_of()
        if new == node.entry_of and set(alloc.idle) == node.idle:
            node.allocated = set(available)
            return False
        if not forced:
            current = assignment_utility(plan, node.entry_of, self._priorities(),
                                         Context(self, parent, now), node.idle)
            if not self.holds(plan.runtime_condition, node, now):
                current = -1.0
            if alloc.utility - current <= plan.utility.threshold:
                return False
        self._adopt(node, alloc, ChangeReason.UTILITY, now)
        return True

    def apply_authority(self, node: RunningPlan, now: float) -> bool:
        """Authority override: obey the claim of the highest-ranked agent over this context."""
        claims = self._authority_in.get(node.context)
        if not claims:
            return False
        order = self.config.authority_order
        team = set(self.team.team)
        claimants = [a for a in claims if a in team]
        if not claimants:
            return False
        leader = order.leader(claimants)
        info = claims[leader]
        if not order.outranks(leader, self.agent_id):
            if node.overriding_until <= now:
                self._assert_authority(node, now)  # we outrank the claimant: assert ours instead
            return False
        node.frozen_until = now + self.config.authority_duration
        entries = dict(info.entries)
        if info.plan == node.plan.name:
            plan = node.plan
        elif isinstance(node.abstract, PlanType):
            plan = next((p for p in node.abstract.plans if p.name == info.plan), None)
            if plan is None:
                return False
        else:
            return False
        if plan is node.plan and entries == node.entry_of:
            return False
        # without idling, a claim that leaves this agent out was made without knowing it;
        # with idling, it idles this agent like every other one the claim leaves out
        if self.agent_id not in entries and not self.program.allow_idling:
            return False
        if not all(plan.has_entry_point(e) for e in entries.values()):
            return False
        if plan is not node.plan:
            self._switch_plan(node, plan, now)
        idle = tuple(sorted(set(self._agents_of(node)) - set(entries)))
        self._adopt(node, Allocation(plan, tuple(sorted(entries.items())), math.nan, idle=idle),
                    None, now)
        self.stats.authority_overrides += 1
        return True

    def _switch_plan(self, node: RunningPlan, plan: Plan, now: float) -> None:
        """Run another plan of the node's plan type in its place (the authority chose it)."""
        if node.state is not None:
            self._leave_state(node, now)
        node.element = plan
        node.entry_point = None
        node.state = None
        node.entry_of = {}
        node.state_of = {}
        node.idle = set()
        node.allocated = set()

    # -- helpers of the operations --------------------------------------------------------------
    def _cycle_detector(self) -> CycleDetector:
        return CycleDetector(self.config.cycle_window, self.config.conflict_cycles)

    def _priorities(self) -> Callable[..., float]:
        roles: dict[int, Role] = {}
        for agent in self.team.team:
            name = self.team.role_of(agent)
            if name is not None:
                roles[agent] = self.program.role(name)
        return role_priorities(self.program, roles)

    def _allocate(self, plans: Sequence[Plan], agents: Iterable[int], where: RunningPlan, now: float,
                  fixed: dict[str, dict[int, str]] | None = None) -> Allocation | None:
        if not plans:
            return None
        self.stats.allocations += 1
        return allocate(plans, agents, self._priorities(), fixed=fixed,
                        context=Context(self, where, now), allow_idling=self.program.allow_idling)

    def _plan_tree_fixed(self, context: str, plans: Sequence[Plan]) -> dict[str, dict[int, str]]:
        """Teammates that their plan trees already show in one of ``plans`` at ``context`` keep
        their entry points (ALICA's already-assigned agents)."""
        fixed: dict[str, dict[int, str]] = {p.name: {} for p in plans}
        for agent in self.team.team:
            if agent == self.agent_id:
                continue
            entry = self.team.entry(agent, context)
            if entry is not None and entry.plan in fixed:
                fixed[entry.plan][agent] = entry.entry_point
        return fixed

    def _adopt(self, node: RunningPlan, alloc: Allocation, reason: ChangeReason | None,
               now: float) -> None:
        """Make ``alloc`` the node's assignment; move this agent if its own task changed, or
        leave its state if it is to idle."""
        new = alloc.entry_of()
        plan = alloc.plan
        if node.cycles is not None and reason is not None:
            for agent in sorted(set(new) | set(node.entry_of)):
                if agent != self.agent_id and node.entry_of.get(agent) != new.get(agent):
                    node.cycles.record(agent, node.entry_of.get(agent), new.get(agent), reason, now)
        for agent, ep in new.items():
            if node.entry_of.get(agent) != ep or agent not in node.state_of:
                node.state_of[agent] = plan.entry_point(ep).state
        for agent in [a for a in node.state_of if a not in new]:
            del node.state_of[agent]
        node.entry_of = new
        node.idle = set(alloc.idle)
        node.allocated = set(new) | node.idle
        own = new.get(self.agent_id)
        if own is not None and (node.entry_point is None or node.entry_point.name != own):
            self._enter_task(node, own, now)
        elif own is None and node.entry_point is not None:
            self._idle(node, now)
        self._tree_dirty = True

    def _enter_task(self, node: RunningPlan, entry_point: str, now: float) -> None:
        if node.state is not None:
            self._leave_state(node, now)
        ep = node.plan.entry_point(entry_point)
        node.entry_point = ep
        node.state = node.plan.state(ep.state)
        node.state_of[self.agent_id] = ep.state
        node.entry_of[self.agent_id] = ep.name
        node.state_since = now
        node.task_since = now
        node.transition_condition = None
        node.allocation_needed = True
        self._tree_dirty = True

    def _idle(self, node: RunningPlan, now: float) -> None:
        """This agent leaves its task in ``node`` to idle there: no state, nothing running."""
        if node.state is not None:
            self._leave_state(node, now)
        node.entry_point = None
        node.state = None
        node.allocation_needed = False
        self._tree_dirty = True

    def _plan_nodes(self) -> list[RunningPlan]:
        if self.root is None:
            return []
        return [n for n in self.root.walk() if not n.is_behaviour]

    def _moved_on(self, key: tuple[str, str], agent: int) -> bool:
        """Whether ``agent`` has left the source states of synchronisation ``key`` (or the team).

        An agent whose plan tree does not show the place (yet) has not: under loss its talk and
        ready can arrive before its plan tree does, and it may still need this agent's ready (the
        synchronisation's linger time ends the wait if it has in fact left the plan)."""
        context, sync_name = key
        if agent not in self.team.team:
            return True
        entry = self.team.entry(agent, context)
        if entry is None:
            return False
        plan = next((n.plan for n in self._plan_nodes() if n.context == context), None)
        if plan is None:
            return True
        sync = next((s for s in plan.synchronisations if s.name == sync_name), None)
        if sync is None:
            return True
        sources = {t.source for t in plan.transitions if t.name in sync.transitions}
        return entry.state not in sources

    # =========================================================================================
    # behaviours
    # =========================================================================================
    def _run_behaviours(self, now: float) -> None:
        if self.root is None:
            return
        for node in self.root.walk():
            if node.is_behaviour and node.status is NodeStatus.RUNNING and not node.fail_handling \
                    and not node.removed:
                self._run_behaviour(node, now)

    def _run_behaviour(self, node: RunningPlan, now: float) -> None:
        behaviour = node.element
        assert isinstance(behaviour, Behaviour)
        ctx = Context(self, node, now)
        if not node.started:
            if not self.holds(behaviour.precondition, node, now):
                return
            node.impl = behaviour.implementation()
            node.started = True
            node.impl.initialise(ctx)
        if behaviour.frequency is not None and now - node.last_run < 1.0 / behaviour.frequency - _EPS:
            return
        if not self.holds(behaviour.runtime_condition, node, now):
            self._behaviour_failed(node, now)
            return
        assert node.impl is not None
        node.last_run = now
        self.stats.behaviour_runs += 1
        status = node.impl.run(ctx)
        if status is Status.SUCCESS:
            if self.holds(behaviour.postcondition, node, now):
                node.status = NodeStatus.SUCCEEDED
                self._terminate_behaviour(node, now)
            else:
                self._behaviour_failed(node, now)
        elif status is Status.FAILURE:
            self._behaviour_failed(node, now)

    def _behaviour_failed(self, node: RunningPlan, now: float) -> None:
        """Behaviour abortion rule: the behaviour leaves the execution set with one more failure."""
        self._terminate_behaviour(node, now)
        self.fail(node)

    def _terminate_behaviour(self, node: RunningPlan, now: float) -> None:
        if node.impl is not None and node.started:
            node.impl.terminate(Context(self, node, now))
        node.impl = None
        node.started = False

    # =========================================================================================
    # output
    # =========================================================================================
    def plan_tree(self, now: float) -> tuple[PlanTreeEntry, ...]:
        """This agent's plan tree as broadcast (one entry per running plan, depth first)."""
        entries = []
        for node in self._plan_nodes():
            if node.entry_point is None or node.state is None:
                continue
            ep = node.entry_point
            validity = None if ep.validity is None else max(0.0, ep.validity - (now - node.task_since))
            entries.append(PlanTreeEntry(node.context, node.plan.name, ep.name, node.state.name,
                                         node.state.kind is StateKind.SUCCESS, validity))
        live = {e.context for e in entries}
        for context in [c for c, (_, until) in self._finished.items() if until <= now or c in live]:
            del self._finished[context]
        entries.extend(entry for _, (entry, _) in sorted(self._finished.items()))
        return tuple(entries)

    def _publish(self, now: float) -> None:
        if self._role_dirty:
            self._role_dirty = False
            self.port.publish(MessageKind.ROLE, RoleSwitch(self.role.name), now)
        if self._tree_dirty or now - self._last_tree >= self.config.plan_tree_period - _EPS:
            self._tree_dirty = False
            self._last_tree = now
            self._seq += 1
            entries = self.plan_tree(now)
            shape = tuple((e.context, e.plan, e.entry_point, e.state) for e in entries)
            if shape != self._tree_shape:
                self._tree_shape = shape
                self._revision += 1
            self.port.publish(MessageKind.PLAN_TREE, PlanTree(self._seq, self._revision, entries), now)
        if self.sync.changed:
            self.sync.changed = False
            self.port.publish(MessageKind.SYNC_TALK, self.sync.talks(), now)
            self.port.publish(MessageKind.SYNC_READY, self.sync.readies(), now)
        if self.varsync.changed:
            self.varsync.changed = False
            self.port.publish(MessageKind.SOLUTION, self.varsync.outgoing(), now)
        self._refresh_authority_out(now)

    # =========================================================================================
    # application interface
    # =========================================================================================
    def switch_role(self, role: Role | str, now: float) -> None:
        """Change this agent's role (role switch, 3.1.4); teammates learn it by a role message."""
        name = role.name if isinstance(role, Role) else role
        if not self.program.has_role(name):
            raise ValueError(f"role {name!r} is not a role of the program")
        self.role = self.program.role(name)
        self.team.own_role = name
        self._role_dirty = True
        self._sense_needed = True

    def query(self, ctx: Context, variables: Sequence[str], *, solver: Solver | None = None,
              time_budget: float | None = None, work_budget: int | None = None,
              share: bool = True) -> QueryResult:
        """Solve for ``variables`` of ``ctx``'s plan over its active constraints (3.4, 9.1).

        Uses ``solver`` or the engine's; with ``time_budget=None`` the solver runs on its work
        budget and the answer is a function of the problem and the shared seeds (deterministic).
        ``share=False`` keeps the solution from the teammates (see :mod:`alica.varsync`).
        """
        return run_query(self, ctx, variables, solver=solver, time_budget=time_budget,
                         work_budget=work_budget, share=share)

    def provide_query(self, ctx: Context, name: str, variables: Sequence[str],
                      negotiation: Negotiation | None = None, *, solver: Solver | None = None,
                      time_budget: float | None = None, work_budget: int | None = None,
                      recheck: float = 0.5) -> QueryResult | None:
        """The value negotiated as ``name`` for ``variables`` through a PROViDE variable with the
        methods of ``negotiation``, or ``None`` until one is decided (9.4). Proposes a solver
        solution when this agent has no acceptable proposal yet; see
        :func:`alica.queries.provide_query` for ``recheck``."""
        return provide_query(self, ctx, name, variables, negotiation or Negotiation(),
                             solver=solver, time_budget=time_budget, work_budget=work_budget,
                             recheck=recheck)

    def forget(self, agent: int, now: float) -> None:
        """The application saw ``agent`` leave (it announced it, or left the area): drop it from
        the team at the next tick instead of waiting for its timeout or its tasks' validity."""
        self.stats.forgotten += 1
        self.team.forget(agent)
        self.sync.forget(agent)
        self.varsync.forget(agent)
        self._sense_needed = True

    def states(self) -> dict[str, str]:
        """Context to state name of every running plan (for inspection and tests)."""
        return {n.context: n.state.name for n in self._plan_nodes() if n.state is not None}

    def node(self, context: str) -> RunningPlan | None:
        return next((n for n in self._plan_nodes() if n.context == context), None)

    def active_behaviours(self) -> list[str]:
        """Names of the behaviours currently in the execution set."""
        if self.root is None:
            return []
        return [n.element.name for n in self.root.walk()
                if n.is_behaviour and n.status is NodeStatus.RUNNING and n.started]
