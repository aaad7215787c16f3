"""Validation of ALICA programs: every reference, cardinality and weight, with where it is wrong.

A well-formed program (3.2, [157, p. 46]) has unique element names, entry points whose initial
states exist and whose cardinalities make sense (and that reach a success state if the plan's
success requires them), transitions between existing states of the same plan, synchronisations
over transitions of their own plan with positive timeouts, terminal states without outgoing
transitions, utility weights summing to one and variables with proper domains. Every problem is
reported as a :class:`PlanIssue` naming the element and the field, so that a plan file can be
fixed in one go; :class:`PlanError` carries them all (and the file, when loaded from one).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from alica.model import Behaviour, Condition, Plan, PlanType, Program, Role, StateKind

_WEIGHT_TOLERANCE = 1e-9


@dataclass(frozen=True)
class PlanIssue:
    """One problem in a program: the element (a path such as ``plan 'A' / state 'S'``) and field."""

    element: str
    field: str
    message: str

    def __str__(self) -> str:
        return f"{self.element}: {self.field}: {self.message}"


class PlanError(ValueError):
    """An invalid program; ``issues`` lists every problem found once, ``source`` the file if any."""

    def __init__(self, issues: Iterable[PlanIssue], source: str | None = None) -> None:
        self.issues = tuple(dict.fromkeys(issues))      # a name clash met twice is one problem
        self.source = source
        super().__init__(f"invalid ALICA program ({len(self.issues)} problems):\n  "
                         + "\n  ".join(self.lines()))

    def lines(self) -> list[str]:
        """One line per problem, each starting with the file when there is one."""
        prefix = f"{self.source}: " if self.source else ""
        return [f"{prefix}{issue}" for issue in self.issues]


def plan_element(plan: str, kind: str | None = None, name: str | None = None) -> str:
    """The element path used in issues, e.g. ``plan 'FreeKick' / entry point 'block'``."""
    base = f"plan {plan!r}"
    return base if kind is None else f"{base} / {kind} {name!r}"


def validate_program(program: Program) -> list[PlanIssue]:
    """Every problem of ``program``; an empty list means it is well formed."""
    plans = list(program.plans())
    issues = validate_parts(plans, program.plan_types(), program.behaviours(), program.roles,
                            program.default_priority)
    for plan in plans:
        issues.extend(validate_plan(plan))
    return issues


def validate_parts(plans: Sequence[Plan], plan_types: Iterable[PlanType], behaviours: Iterable[Behaviour],
                   roles: Sequence[Role], default_priority: float) -> list[PlanIssue]:
    """Every problem of a program but those inside its plans (:func:`validate_plan`).

    Names are checked across everything below ``plans`` together, roles against the tasks of their
    entry points. Loading a file calls it (and :func:`validate_plan`) on everything it read, so
    that a file which does not make a :class:`Program` is still checked as a whole in one pass.
    """
    issues: list[PlanIssue] = []
    _check_unique_elements(plans, issues)
    for plan_type in plan_types:
        if not plan_type.plans:
            issues.append(PlanIssue(f"plan type {plan_type.name!r}", "plans", "is empty"))
    for behaviour in behaviours:
        _check_behaviour(behaviour, issues)
    _check_roles(roles, {ep.task.name for plan in plans for ep in plan.entry_points}, issues)
    if not math.isfinite(default_priority) or default_priority > 1.0:
        issues.append(PlanIssue("program", "default_priority",
                                f"must be a finite number at most 1, got {default_priority!r}"))
    return issues


def _check_unique_elements(plans: Iterable[Plan], issues: list[PlanIssue]) -> None:
    """Names of plans, plan types and behaviours are unique together; task names are unique."""
    owners: dict[str, object] = {}
    tasks: dict[str, object] = {}
    stack: list[Plan] = list(plans)
    visited: set[int] = set()
    while stack:
        plan = stack.pop()
        if id(plan) in visited:
            continue
        visited.add(id(plan))
        _claim(owners, plan.name, plan, "plan", issues)
        for ep in plan.entry_points:
            known = tasks.setdefault(ep.task.name, ep.task)
            if known != ep.task:
                issues.append(PlanIssue(plan_element(plan.name, "entry point", ep.name), "task",
                                        f"a different task is already named {ep.task.name!r}"))
        for state in plan.states:
            for child in state.children:
                if isinstance(child, Plan):
                    stack.append(child)
                elif isinstance(child, PlanType):
                    _claim(owners, child.name, child, "plan type", issues)
                    stack.extend(child.plans)
                elif isinstance(child, Behaviour):
                    _claim(owners, child.name, child, "behaviour", issues)
                else:
                    issues.append(PlanIssue(plan_element(plan.name, "state", state.name), "children",
                                            f"{child!r} is not a plan, plan type or behaviour"))


def _claim(owners: dict[str, object], name: str, element: object, kind: str,
           issues: list[PlanIssue]) -> None:
    if not name:
        issues.append(PlanIssue(f"{kind} ''", "name", "is empty"))
        return
    if "/" in name:
        issues.append(PlanIssue(f"{kind} {name!r}", "name",
                                "may not contain '/' (it separates the places of the plan tree)"))
    known = owners.setdefault(name, element)
    if known is not element and known != element:
        issues.append(PlanIssue(f"{kind} {name!r}", "name",
                                "is used by another plan, plan type or behaviour"))


def _duplicates(names: Iterable[str]) -> list[str]:
    seen: set[str] = set()
    dups: list[str] = []
    for n in names:
        if n in seen and n not in dups:
            dups.append(n)
        seen.add(n)
    return dups


def validate_plan(plan: Plan) -> list[PlanIssue]:
    """Every problem inside ``plan``: its names, references, cardinalities, conditions, utility."""
    issues: list[PlanIssue] = []
    here = plan_element(plan.name)
    if not plan.states:
        issues.append(PlanIssue(here, "states", "a plan needs at least one state"))
    if not plan.entry_points:
        issues.append(PlanIssue(here, "entry_points", "a plan needs at least one entry point"))
    for kind, names in (("states", [s.name for s in plan.states]),
                        ("entry_points", [e.name for e in plan.entry_points]),
                        ("transitions", [t.name for t in plan.transitions]),
                        ("synchronisations", [s.name for s in plan.synchronisations]),
                        ("variables", [v.name for v in plan.variables])):
        for dup in _duplicates(names):
            issues.append(PlanIssue(here, kind, f"name {dup!r} is used twice"))
        if any(not n for n in names):
            issues.append(PlanIssue(here, kind, "an element has an empty name"))
    states = {s.name for s in plan.states}
    for state in sorted(states):
        if "/" in state:
            issues.append(PlanIssue(plan_element(plan.name, "state", state), "name",
                                    "may not contain '/' (it separates the places of the plan tree)"))
    tasks = [e.task.name for e in plan.entry_points]
    for dup in _duplicates(tasks):
        issues.append(PlanIssue(here, "entry_points", f"task {dup!r} has two entry points"))
    for ep in plan.entry_points:
        where = plan_element(plan.name, "entry point", ep.name)
        if ep.state not in states:
            issues.append(PlanIssue(where, "state", f"unknown state {ep.state!r}"))
        if ep.min < 0:
            issues.append(PlanIssue(where, "min", f"must be at least 0, got {ep.min}"))
        if ep.max is not None and (ep.max < max(ep.min, 1)):
            issues.append(PlanIssue(where, "max", f"must be at least max(min, 1) = {max(ep.min, 1)}, "
                                                  f"got {ep.max}"))
        if ep.validity is not None and not (ep.validity > 0 and math.isfinite(ep.validity)):
            issues.append(PlanIssue(where, "validity", f"must be a positive time, got {ep.validity!r}"))
        reachable = plan.reachable(ep.state) if ep.state in states else frozenset()
        if (ep.success_required is True and reachable <= states      # an unknown target is reported
                and not any(plan.state(s).kind is StateKind.SUCCESS for s in reachable)):
            issues.append(PlanIssue(where, "success_required",
                                    f"no success state is reachable from {ep.state!r}, so the plan "
                                    "could never succeed"))
    for state in plan.states:
        if state.terminal and state.children:
            issues.append(PlanIssue(plan_element(plan.name, "state", state.name), "children",
                                    f"a {state.kind.value} state is terminal and cannot host "
                                    "behaviours or plans"))
        for child in state.children:
            if isinstance(child, PlanType) and any(p.name == plan.name for p in child.plans):
                issues.append(PlanIssue(plan_element(plan.name, "state", state.name), "children",
                                        f"plan type {child.name!r} contains the plan itself"))
            if isinstance(child, Plan) and child.name == plan.name:
                issues.append(PlanIssue(plan_element(plan.name, "state", state.name), "children",
                                        "a plan cannot contain itself"))
    terminal = {s.name for s in plan.states if s.terminal}
    for t in plan.transitions:
        where = plan_element(plan.name, "transition", t.name)
        if t.source not in states:
            issues.append(PlanIssue(where, "source", f"unknown state {t.source!r}"))
        elif t.source in terminal:
            issues.append(PlanIssue(where, "source", f"state {t.source!r} is terminal"))
        if t.target not in states:
            issues.append(PlanIssue(where, "target", f"unknown state {t.target!r}"))
        _check_condition(plan, t.condition, where, "condition", issues)
    transitions = {t.name for t in plan.transitions}
    synced: dict[str, str] = {}
    for sync in plan.synchronisations:
        where = plan_element(plan.name, "synchronisation", sync.name)
        if not sync.transitions:
            issues.append(PlanIssue(where, "transitions", "a synchronisation needs transitions"))
        for fld, timeout in (("talk_timeout", sync.talk_timeout), ("sync_timeout", sync.sync_timeout)):
            if timeout is not None and not (math.isfinite(timeout) and timeout > 0):
                issues.append(PlanIssue(where, fld, f"must be a positive time or None, got {timeout!r}"))
        for name in sync.transitions:
            if name not in transitions:
                issues.append(PlanIssue(where, "transitions", f"unknown transition {name!r}"))
            elif name in synced:
                issues.append(PlanIssue(where, "transitions",
                                        f"transition {name!r} is already in synchronisation "
                                        f"{synced[name]!r}"))
            else:
                synced[name] = sync.name
    for cond, fld in ((plan.precondition, "precondition"), (plan.runtime_condition, "runtime_condition")):
        if cond is not None:
            _check_condition(plan, cond, here, fld, issues)
    eps = {e.name for e in plan.entry_points}
    for var in plan.variables:
        where = plan_element(plan.name, "variable", var.name)
        if any(c in var.name or any(c in comp for comp in var.components) for c in "/@."):
            issues.append(PlanIssue(where, "name", "variable and component names may not contain "
                                                   "'/', '@' or '.' (solver variable names use them)"))
        if not (math.isfinite(var.lo) and math.isfinite(var.hi) and var.lo <= var.hi):
            issues.append(PlanIssue(where, "lo/hi", f"need finite lo <= hi, got [{var.lo}, {var.hi}]"))
        if var.agent_scope is not None and var.agent_scope not in eps:
            issues.append(PlanIssue(where, "agent_scope", f"unknown entry point {var.agent_scope!r}"))
        for dup in _duplicates(var.components):
            issues.append(PlanIssue(where, "components", f"component {dup!r} is used twice"))
    _check_utility(plan, issues)
    return issues


def _check_condition(plan: Plan, cond: Condition, where: str, fld: str, issues: list[PlanIssue]) -> None:
    if cond.check is None and cond.constraint is None:
        issues.append(PlanIssue(where, fld, "a condition needs a check or a constraint"))
    for name in cond.variables:
        if not plan.has_variable(name):
            issues.append(PlanIssue(where, f"{fld}.variables", f"unknown variable {name!r}"))
    if cond.variables and cond.constraint is None:
        issues.append(PlanIssue(where, f"{fld}.variables", "variables are listed but no constraint"))
    if cond.constraint is not None and not cond.variables:
        issues.append(PlanIssue(where, f"{fld}.variables",
                                "a constraint must list the plan variables it constrains "
                                "(queries collect constraints by them, 3.4)"))


def _check_utility(plan: Plan, issues: list[PlanIssue]) -> None:
    where = plan_element(plan.name)
    u = plan.utility
    weights = [u.priority_weight] + [s.weight for s in u.summands]
    for i, w in enumerate(weights):
        if not (math.isfinite(w) and w >= 0):
            fld = "utility.priority_weight" if i == 0 else f"utility.summands[{i - 1}].weight"
            issues.append(PlanIssue(where, fld, f"must be a non-negative number, got {w!r}"))
    total = sum(w for w in weights if math.isfinite(w))
    if abs(total - 1.0) > _WEIGHT_TOLERANCE:
        issues.append(PlanIssue(where, "utility", f"weights must sum to 1 (equation 3.1), they sum to {total:g}"))
    if not (math.isfinite(u.threshold) and u.threshold >= 0):
        issues.append(PlanIssue(where, "utility.threshold", f"must be a non-negative number, got {u.threshold!r}"))


def _check_behaviour(behaviour: Behaviour, issues: list[PlanIssue]) -> None:
    where = f"behaviour {behaviour.name!r}"
    if not callable(behaviour.implementation):
        issues.append(PlanIssue(where, "implementation", "must be a BasicBehaviour class or factory"))
    f = behaviour.frequency
    if f is not None and not (math.isfinite(f) and f > 0):
        issues.append(PlanIssue(where, "frequency", f"must be a positive rate, got {f!r}"))
    for cond, fld in ((behaviour.precondition, "precondition"),
                      (behaviour.runtime_condition, "runtime_condition"),
                      (behaviour.postcondition, "postcondition")):
        if cond is not None and cond.check is None:
            issues.append(PlanIssue(where, fld, "a behaviour condition needs a check"))
        if cond is not None and cond.constraint is not None:
            issues.append(PlanIssue(where, f"{fld}.constraint",
                                    "behaviour conditions carry no constraints; attach them to a "
                                    "plan condition or a transition"))


def _check_roles(roles: Sequence[Role], task_names: set[str], issues: list[PlanIssue]) -> None:
    if not roles:
        issues.append(PlanIssue("program", "roles", "a program needs at least one role"))
    for dup in _duplicates(r.name for r in roles):
        issues.append(PlanIssue("program", "roles", f"role name {dup!r} is used twice"))
    for role in roles:
        where = f"role {role.name!r}"
        if not role.name:
            issues.append(PlanIssue(where, "name", "is empty"))
        for task, p in role.priorities.items():
            if task not in task_names:
                issues.append(PlanIssue(where, f"priorities[{task!r}]", "unknown task"))
            if not (isinstance(p, (int, float)) and math.isfinite(p) and p <= 1.0):
                issues.append(PlanIssue(where, f"priorities[{task!r}]",
                                        f"must be a number at most 1 (negative forbids), got {p!r}"))
