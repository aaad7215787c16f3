"""The operational rules of ALICA (3.2.5), applied to one running plan at a time in this order.

Each rule takes the engine, a node of the plan tree and the time, and returns whether it changed
anything. :meth:`alica.engine.Engine.tick` visits the plan tree top-down applying :data:`RULES` to
every node, and repeats the visit until no rule applies or the rule-application limit is reached.

Failure handling follows the failure counts of 3.2.5: a failed behaviour is restarted once (redo)
and propagates to its plan on its second failure; a failed plan is restarted at its entry point
once (redo), replaced by another plan of its plan type on its second failure (replace, the failed
plan is excluded), and propagates to its parent on its third (propagation); a failure of the top
plan resets the program (top fail). A plan aborts when its agent reaches a failure state, its
runtime condition fails, or its assignment is invalid and cannot be repaired.

An agent that idles in a plan (:mod:`alica.allocation`) has no state there, so only the authority
override and dynamic allocation rules apply to it: they put it to work when the assignment
changes, for instance when a place frees up.
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from typing import TYPE_CHECKING

from alica.model import StateKind
from alica.running_plan import NodeStatus, RunningPlan

if TYPE_CHECKING:
    from alica.engine import Engine


class Rule(enum.Enum):
    """The rules in the order a tick applies them."""

    SYNC_TRANSITION = "synchronised transition"
    TRANSITION = "transition"
    TOP_FAIL = "top fail"
    ALLOCATION = "allocation"
    AUTHORITY_OVERRIDE = "authority override"
    DYNAMIC_ALLOCATION = "dynamic allocation"
    PLAN_ABORT = "plan abort"
    REDO = "redo"
    REPLACE = "replace"
    PROPAGATION = "propagation"


def _plan_running(node: RunningPlan) -> bool:
    return (not node.is_behaviour and node.state is not None and node.status is NodeStatus.RUNNING
            and not node.fail_handling)


def _assigned(engine: Engine, node: RunningPlan) -> bool:
    """A plan node where this agent has a task (it runs) or idles (it waits for one)."""
    if _plan_running(node):
        return node.entry_point is not None
    return (not node.is_behaviour and node.status is NodeStatus.RUNNING
            and engine.agent_id in node.idle)


def sync_transition_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """Take a synchronised transition once the handshake with all its participants completed."""
    if not _plan_running(node):
        return False
    assert node.state is not None
    plan = node.plan
    for t in plan.outgoing(node.state.name):
        sync = plan.synchronisation_of(t.name)
        if sync is None:
            continue
        holds = engine.holds(t.condition, node, now)
        if engine.sync.step((node.context, sync.name), engine.sync_participants(node, sync), holds,
                            engine.team.team, now, talk_timeout=sync.talk_timeout,
                            sync_timeout=sync.sync_timeout):
            engine.move(node, t, now)
            return True
    return False


def transition_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """Take the first outgoing transition (outside synchronisations) whose condition holds."""
    if not _plan_running(node):
        return False
    assert node.state is not None
    plan = node.plan
    if engine.committed_in_sync(node):
        return False
    for t in plan.outgoing(node.state.name):
        if plan.synchronisation_of(t.name) is None and engine.holds(t.condition, node, now):
            engine.move(node, t, now)
            return True
    return False


def top_fail_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """A failure of the top-level plan restarts the whole program (initialisation rule), at most
    once per tick, so that a team too small for the program retries each tick instead of spinning
    up to the rule limit."""
    if node.parent is not None or not node.fail_handling or engine.reset_this_tick(now):
        return False
    engine.reset_root(now)
    return True


def allocation_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """Allocate the agents in the current state to the plans and behaviours it hosts; if that is
    impossible, the plan fails (allocation failure rule) — once ``allocation_patience`` has passed
    since the state was entered, since teammates that entered it too may not have reported yet."""
    if not node.allocation_needed or not _plan_running(node):
        return False
    if engine.allocate_children(node, now):
        node.allocation_needed = False
        return True
    if now - node.state_since < engine.config.allocation_patience:
        return False
    node.allocation_needed = False
    engine.fail(node)
    return True


def authority_override_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """Adopt the assignment of an agent with authority over this one in a conflict (3.6.2)."""
    if not _assigned(engine, node):
        return False
    return engine.apply_authority(node, now)


def dynamic_allocation_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """Re-allocate when the agents available to the plan changed or the assignment became
    invalid, and periodically when another assignment is better by the plan's threshold
    (adaptation rule)."""
    if not _assigned(engine, node):
        return False
    return engine.adapt(node, now)


def plan_abort_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """Abort a plan whose agent is in a failure state, whose runtime condition fails, or whose
    assignment is invalid."""
    if not _plan_running(node) or node.entry_point is None:
        return False
    assert node.state is not None
    if (node.state.kind is StateKind.FAILURE or not node.assignment_valid()
            or not engine.holds(node.plan.runtime_condition, node, now)):
        engine.fail(node)
        return True
    return False


def redo_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """First failure: restart a behaviour, or restart the agent's task at its entry point."""
    if node.parent is None or not node.fail_handling or node.failures != 1:
        return False
    if node.is_behaviour:
        engine.restart_behaviour(node, now)
        return True
    assert node.entry_point is not None and node.state is not None
    if node.state.name == node.entry_point.state:
        node.failures += 1          # nothing to redo: escalate to the replace rule
        return True
    engine.restart_task(node, now)
    return True


def replace_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """Second failure of a plan: the parent re-allocates its state without this plan."""
    if node.parent is None or not node.fail_handling or node.is_behaviour or node.failures != 2:
        return False
    engine.replace(node, now)
    return True


def propagation_rule(engine: Engine, node: RunningPlan, now: float) -> bool:
    """Later failures (a behaviour's second, a plan's third) fail the parent plan."""
    if node.parent is None or not node.fail_handling:
        return False
    if node.failures < (2 if node.is_behaviour else 3):
        return False
    engine.propagate(node, now)
    return True


RULES: tuple[tuple[Rule, Callable[[Engine, RunningPlan, float], bool]], ...] = (
    (Rule.SYNC_TRANSITION, sync_transition_rule),
    (Rule.TRANSITION, transition_rule),
    (Rule.TOP_FAIL, top_fail_rule),
    (Rule.ALLOCATION, allocation_rule),
    (Rule.AUTHORITY_OVERRIDE, authority_override_rule),
    (Rule.DYNAMIC_ALLOCATION, dynamic_allocation_rule),
    (Rule.PLAN_ABORT, plan_abort_rule),
    (Rule.REDO, redo_rule),
    (Rule.REPLACE, replace_rule),
    (Rule.PROPAGATION, propagation_rule),
)
"""The rules in application order, as the issue and 3.2.5 list them."""
