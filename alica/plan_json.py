"""Saving ALICA programs to JSON and loading them back, with validation (3.1).

The file holds the structure of a program; code is referenced by its name in a
:class:`alica.library.Library`. Loading checks every field's type, every name reference (tasks,
plans, plan types, behaviours, states, transitions, variables, library code), rejects unknown
fields and cyclic plan hierarchies, and validates the program as a whole
(:mod:`alica.validation`), all in one pass: one :class:`PlanError` lists every problem, each
naming the file, the element and the field. Nothing is built from an invalid file.

The format (version 1) is described field by field, with a complete example, in docs/alica.md
("Plan files"); :data:`FIELDS` lists the fields of each element.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from types import MappingProxyType
from typing import Any

from alica.library import CodeKind, Library, Stub
from alica.model import (AbstractPlan, Behaviour, Condition, EntryPoint, Plan, PlanType, Program,
                         Role, State, StateKind, Synchronisation, Task, Transition, Utility,
                         Variable, WeightedSummand)
from alica.validation import PlanError, PlanIssue, plan_element, validate_parts, validate_plan

FORMAT = "alica-program"
VERSION = 1


# =============================================================================================
# saving
# =============================================================================================
def program_to_dict(program: Program, library: Library) -> dict[str, Any]:
    """The JSON-ready form of ``program``; every piece of code must be registered in ``library``."""
    missing: list[PlanIssue] = []

    def code(kind: CodeKind, obj: Any, element: str, fld: str) -> str | None:
        if obj is None:
            return None
        name = library.name_of(kind, obj)
        if name is None:
            missing.append(PlanIssue(element, fld, f"{kind.value} {obj!r} is not registered in the library"))
        return name

    def condition(cond: Condition | None, element: str, fld: str) -> dict[str, Any] | None:
        if cond is None:
            return None
        return {"check": code(CodeKind.CHECK, cond.check, element, f"{fld}.check"),
                "constraint": code(CodeKind.CONSTRAINT, cond.constraint, element, f"{fld}.constraint"),
                "variables": list(cond.variables)}

    def child(c: AbstractPlan) -> dict[str, str]:
        kind = "plan" if isinstance(c, Plan) else "plantype" if isinstance(c, PlanType) else "behaviour"
        return {kind: c.name}

    plans = []
    for plan in program.plans():
        here = plan_element(plan.name)
        plans.append({
            "name": plan.name,
            "states": [{"name": s.name, "kind": s.kind.value, "children": [child(c) for c in s.children]}
                       for s in plan.states],
            "entry_points": [{"name": e.name, "task": e.task.name, "state": e.state, "min": e.min,
                              "max": e.max, "validity": e.validity,
                              "success_required": e.success_required} for e in plan.entry_points],
            "transitions": [{"name": t.name, "source": t.source, "target": t.target,
                             "condition": condition(t.condition, plan_element(plan.name, "transition", t.name),
                                                    "condition")}
                            for t in plan.transitions],
            "synchronisations": [{"name": s.name, "transitions": list(s.transitions),
                                  "talk_timeout": s.talk_timeout, "sync_timeout": s.sync_timeout}
                                 for s in plan.synchronisations],
            "utility": {"priority_weight": plan.utility.priority_weight,
                        "threshold": plan.utility.threshold,
                        "summands": [{"weight": ws.weight,
                                      "summand": code(CodeKind.SUMMAND, ws.summand, here,
                                                      f"utility.summands[{i}]")}
                                     for i, ws in enumerate(plan.utility.summands)]},
            "precondition": condition(plan.precondition, here, "precondition"),
            "runtime_condition": condition(plan.runtime_condition, here, "runtime_condition"),
            "variables": [{"name": v.name, "lo": v.lo, "hi": v.hi, "components": list(v.components),
                           "agent_scope": v.agent_scope} for v in plan.variables],
        })
    behaviours = []
    for b in program.behaviours():
        here = f"behaviour {b.name!r}"
        behaviours.append({
            "name": b.name,
            "implementation": code(CodeKind.BEHAVIOUR, b.implementation, here, "implementation"),
            "frequency": b.frequency,
            "precondition": condition(b.precondition, here, "precondition"),
            "runtime_condition": condition(b.runtime_condition, here, "runtime_condition"),
            "postcondition": condition(b.postcondition, here, "postcondition"),
        })
    if missing:
        raise PlanError(missing)
    return {
        "format": FORMAT, "version": VERSION, "master": program.master.name,
        "default_priority": program.default_priority, "allow_idling": program.allow_idling,
        "tasks": [{"name": t.name} for t in program.tasks()],
        "roles": [{"name": r.name, "priorities": dict(r.priorities)} for r in program.roles],
        "behaviours": behaviours,
        "plans": plans,
        "plantypes": [{"name": pt.name, "plans": [p.name for p in pt.plans]}
                      for pt in program.plan_types()],
    }


def save_program(program: Program, path: str | Path, library: Library) -> None:
    """Write ``program`` to ``path`` as JSON (see the module docstring for the format)."""
    data = program_to_dict(program, library)
    Path(path).write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")


# =============================================================================================
# loading
# =============================================================================================
FIELDS: Mapping[str, frozenset[str]] = MappingProxyType({
    "program": frozenset({"format", "version", "master", "default_priority", "allow_idling", "tasks",
                          "roles", "behaviours", "plans", "plantypes"}),
    "task": frozenset({"name"}),
    "role": frozenset({"name", "priorities"}),
    "behaviour": frozenset({"name", "implementation", "frequency", "precondition",
                            "runtime_condition", "postcondition"}),
    "plan": frozenset({"name", "states", "entry_points", "transitions", "synchronisations",
                       "utility", "precondition", "runtime_condition", "variables"}),
    "state": frozenset({"name", "kind", "children"}),
    "child": frozenset({"plan", "plantype", "behaviour"}),
    "entry point": frozenset({"name", "task", "state", "min", "max", "validity", "success_required"}),
    "transition": frozenset({"name", "source", "target", "condition"}),
    "synchronisation": frozenset({"name", "transitions", "talk_timeout", "sync_timeout"}),
    "utility": frozenset({"priority_weight", "threshold", "summands"}),
    "summand": frozenset({"weight", "summand"}),
    "variable": frozenset({"name", "lo", "hi", "components", "agent_scope"}),
    "condition": frozenset({"check", "constraint", "variables"}),
    "plan type": frozenset({"name", "plans"}),
})
"""The fields of each element of a plan file; any other field is reported as unknown."""

_KINDS = frozenset(k.value for k in StateKind)
_CHILD_KINDS = {"plan": "plan", "plantype": "plan type", "behaviour": "behaviour"}


def load_program(path: str | Path, library: Library) -> Program:
    """Load and validate a program; :class:`PlanError` names the file, element and field of
    every problem."""
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise PlanError([PlanIssue("file", "-", f"cannot read: {exc.strerror or exc}")], source) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise PlanError([PlanIssue("file", f"line {exc.lineno} column {exc.colno}",
                                   f"not valid JSON: {exc.msg}")], source) from None
    return program_from_dict(data, library, source=source)


def program_from_dict(data: Any, library: Library, *, source: str | None = None) -> Program:
    """Build and validate a program from its JSON form; :class:`PlanError` lists every problem."""
    decoder = _Decoder(library)
    program = decoder.program(data)
    if program is None:
        raise PlanError(decoder.issues, source)
    return program


class _Decoder:
    """Reads a program leniently, so that one pass finds every problem.

    A field that cannot be used is reported and replaced by a stand-in (its default, an empty
    reference, a stub for unknown code, ``#i`` for a missing name), so that the rest of its element
    and the references to the element are still checked. Validation then runs over what was read
    and stays silent about the fields already reported: one problem, one line. Only a plan whose
    states, entry points, transitions or variables could not be read as a list of objects is left
    out of validation, as references into it cannot be checked; its own fields still are.
    """

    def __init__(self, library: Library) -> None:
        self.library = library
        self.issues: list[PlanIssue] = []
        self.reported: set[tuple[str, str]] = set()     # (element, field) with a reported problem
        self.tasks: dict[str, Task] = {}
        self.behaviours: dict[str, Behaviour] = {}      # the first of each name, for references
        self.all_behaviours: list[Behaviour] = []
        self.plan_data: dict[str, dict[str, Any]] = {}
        self.plantype_data: dict[str, dict[str, Any]] = {}
        self.plans: dict[str, Plan] = {}
        self.plantypes: dict[str, PlanType] = {}
        self.building: list[tuple[str, str]] = []       # (child kind, name) being read, for cycles
        self.read_plans: list[tuple[Plan, bool]] = []   # every plan read, and if it can be validated
        self.read_plantypes: list[PlanType] = []

    # -- primitives ----------------------------------------------------------------------------
    def issue(self, element: str, fld: str, message: str) -> None:
        self.issues.append(PlanIssue(element, fld, message))
        self.reported.add((element, fld))

    @contextmanager
    def part(self, element: str, fld: str) -> Iterator[None]:
        """A problem inside the block counts for ``fld`` as a whole too (whose validation, such as
        weights summing to one, needs every piece)."""
        before = len(self.issues)
        yield
        if len(self.issues) > before:
            self.reported.add((element, fld))

    def is_object(self, value: Any, element: str, fld: str) -> bool:
        if isinstance(value, dict):
            return True
        self.issue(element, fld, f"expected an object, got {_kind(value)}")
        return False

    def get(self, d: dict[str, Any], key: str, check: Callable[[Any], bool], expected: str,
            element: str, fallback: Any, *, required: bool = False, within: str = "") -> Any:
        """``d[key]`` if it passes ``check``; else (or when it is missing and required) the problem
        is reported and ``fallback`` stands in. A missing optional field is ``fallback`` too."""
        fld = _path(within, key)
        if key not in d:
            if required:
                self.issue(element, fld, "is required")
            return fallback
        value = d[key]
        if not check(value):
            self.issue(element, fld, f"expected {expected}, got {value!r}")
            return fallback
        return value

    def items(self, d: dict[str, Any], key: str, element: str, *, required: bool = False,
              within: str = "") -> tuple[list[tuple[int, dict[str, Any]]], bool]:
        """The objects of the list ``d[key]`` with their positions, and whether all were objects."""
        before = len(self.issues)
        raw = self.get(d, key, lambda v: isinstance(v, list), "a list", element, [], required=required,
                       within=within)
        objects = [(i, item) for i, item in enumerate(raw)
                   if self.is_object(item, element, _path(within, f"{key}[{i}]"))]
        return objects, len(self.issues) == before

    def names(self, d: dict[str, Any], key: str, what: str, element: str, *, required: bool = False,
              within: str = "") -> list[str]:
        """The list of names ``d[key]``; an entry that is not a name is reported and left out."""
        fld = _path(within, key)
        raw = self.get(d, key, lambda v: isinstance(v, list), f"a list of {what} names", element, [],
                       required=required, within=within)
        names = []
        for j, name in enumerate(raw):
            if _is_name(name):
                names.append(name)
            else:
                self.issue(element, f"{fld}[{j}]", f"expected a {what} name, got {name!r}")
        if raw and not names:
            self.reported.add((element, fld))       # left empty by the problems just reported
        return names

    def unknown(self, d: dict[str, Any], kind: str, element: str, within: str = "") -> None:
        allowed = FIELDS[kind]
        for key in sorted(set(d) - allowed):
            self.issue(element, _path(within, key),
                       f"unknown field (a {kind} has: {', '.join(sorted(allowed))})")

    def named(self, d: dict[str, Any], i: int, kind: str, path: Callable[[str], str]) -> tuple[str, str]:
        """The name of the element ``d`` (``#i`` when it has none) and its path in issues; reports
        a bad name and unknown fields."""
        raw = d.get("name")
        name = raw if _is_name(raw) else f"#{i}"
        where = path(name)
        self.get(d, "name", _is_name, "a non-empty string", where, name, required=True)
        self.unknown(d, kind, where)
        return name, where

    def code(self, kind: CodeKind, name: str | None, element: str, fld: str) -> Any:
        if name is None:
            return None
        code = self.library.get(kind, name)
        if code is None:
            known = ", ".join(self.library.names(kind)) or "none"
            self.issue(element, fld, f"unknown {kind.value} {name!r} (library has: {known})")
            return Stub(kind, name)
        return code

    # -- the program -----------------------------------------------------------------------------
    def program(self, data: Any) -> Program | None:
        if not self.is_object(data, "program", "-"):
            return None
        self.unknown(data, "program", "program")
        for key, expected in (("format", FORMAT), ("version", VERSION)):
            if data.get(key) != expected:
                self.issue("program", key, f"expected {expected!r}, got {data.get(key)!r}")
        default_priority = self.get(data, "default_priority", _is_number, "a number", "program", 0.0)
        allow_idling = self.get(data, "allow_idling", _is_bool, "true or false", "program", True)
        for i, t in self.items(data, "tasks", "program")[0]:
            name, where = self.named(t, i, "task", lambda n: f"task {n!r}")
            if name in self.tasks:
                self.issue(where, "name", "is used twice")
            self.tasks.setdefault(name, Task(name))
        for i, b in self.items(data, "behaviours", "program")[0]:
            self.behaviour(i, b)
        plans = self.declare(data, "plans", "plan", plan_element, self.plan_data)
        plantypes = self.declare(data, "plantypes", "plan type", lambda n: f"plan type {n!r}",
                                 self.plantype_data)
        roles = [self.role(i, r) for i, r in self.items(data, "roles", "program", required=True)[0]]
        master = self.get(data, "master", _is_name, "a plan name", "program", None, required=True)
        if master is not None and master not in self.plan_data:
            self.issue("program", "master", f"unknown plan {master!r}")
        for name, p in plans:           # in file order, each checked even if nothing uses it
            if self.plan_data[name] is p:
                self.plan(name)
            else:
                self.read_plans.append(self._plan(name, p))
        for name, pt in plantypes:
            if self.plantype_data[name] is pt:
                self.plan_type(name)
            else:
                self.read_plantypes.append(self._plan_type(name, pt))
        self.validate(roles, float(default_priority))
        if self.issues:
            return None
        try:
            return Program(self.plans[master], tuple(roles), default_priority=float(default_priority),
                           allow_idling=allow_idling)
        except PlanError as exc:        # what only the master's hierarchy shows (e.g. a role's task)
            self.issues.extend(exc.issues)
            return None

    def declare(self, data: dict[str, Any], key: str, kind: str, path: Callable[[str], str],
                known: dict[str, dict[str, Any]]) -> list[tuple[str, dict[str, Any]]]:
        """Names the plans (or plan types) of the file before any is read, so that references
        can go forward; the first of a name is the one referenced."""
        entries = []
        for i, d in self.items(data, key, "program")[0]:
            name, where = self.named(d, i, kind, path)
            if name in known:
                self.issue(where, "name", "is used twice")
            known.setdefault(name, d)
            entries.append((name, d))
        return entries

    def validate(self, roles: list[Role], default_priority: float) -> None:
        """Validation of everything read, but the fields already reported."""
        found = validate_parts([plan for plan, _ in self.read_plans], self.read_plantypes,
                               self.all_behaviours, roles, default_priority)
        for plan, checkable in self.read_plans:
            if checkable:
                found.extend(validate_plan(plan))
        self.issues.extend(i for i in found if (i.element, i.field) not in self.reported)

    def role(self, i: int, r: dict[str, Any]) -> Role:
        name, where = self.named(r, i, "role", lambda n: f"role {n!r}")
        priorities = self.get(r, "priorities", lambda v: isinstance(v, dict), "an object", where, {})
        clean: dict[str, float] = {}
        for task, p in sorted(priorities.items()):
            if task not in self.tasks:
                self.issue(where, f"priorities[{task!r}]", f"unknown task ({self.task_list()})")
            elif not _is_number(p):
                self.issue(where, f"priorities[{task!r}]", f"expected a number, got {p!r}")
            else:
                clean[task] = float(p)
        return Role(name, clean)

    def task_list(self) -> str:
        return f"the tasks are: {', '.join(sorted(self.tasks)) or 'none'}"

    def condition(self, d: dict[str, Any], key: str, element: str, *,
                  required: bool = False) -> Condition | None:
        c = self.get(d, key, lambda v: isinstance(v, dict) or (v is None and not required),
                     "a condition object" if required else "a condition object or null", element, None,
                     required=required)
        if c is None:
            return None
        with self.part(element, key):
            self.unknown(c, "condition", element, within=key)
            check = self.get(c, "check", _is_optional_name, "a check name or null", element, None,
                             within=key)
            constraint = self.get(c, "constraint", _is_optional_name, "a constraint name or null",
                                  element, None, within=key)
            check = self.code(CodeKind.CHECK, check, element, f"{key}.check")
            constraint = self.code(CodeKind.CONSTRAINT, constraint, element, f"{key}.constraint")
        variables = self.names(c, "variables", "variable", element, within=key)
        return Condition(check, constraint, tuple(variables))

    def behaviour(self, i: int, b: dict[str, Any]) -> None:
        name, where = self.named(b, i, "behaviour", lambda n: f"behaviour {n!r}")
        implementation = self.get(b, "implementation", _is_name, "a behaviour name", where, None,
                                  required=True)
        frequency = self.get(b, "frequency", lambda v: v is None or _is_number(v), "a number or null",
                             where, None)
        behaviour = Behaviour(name, self.code(CodeKind.BEHAVIOUR, implementation, where, "implementation"),
                              None if frequency is None else float(frequency),
                              **{fld: self.condition(b, fld, where)
                                 for fld in ("precondition", "runtime_condition", "postcondition")})
        if name in self.behaviours:
            self.issue(where, "name", "is used twice")
        self.behaviours.setdefault(name, behaviour)
        self.all_behaviours.append(behaviour)

    # -- plans and plan types ----------------------------------------------------------------------
    def plan(self, name: str) -> Plan:
        if name not in self.plans:
            self.building.append(("plan", name))
            plan, checkable = self._plan(name, self.plan_data[name])
            self.building.pop()
            self.plans[name] = plan
            self.read_plans.append((plan, checkable))
        return self.plans[name]

    def plan_type(self, name: str) -> PlanType:
        if name not in self.plantypes:
            self.building.append(("plantype", name))
            plan_type = self._plan_type(name, self.plantype_data[name])
            self.building.pop()
            self.plantypes[name] = plan_type
            self.read_plantypes.append(plan_type)
        return self.plantypes[name]

    def below(self, kind: str, name: str, element: str, fld: str) -> Plan | PlanType | None:
        """The plan or plan type a reference names; ``None`` (reported) when it closes a cycle."""
        if (kind, name) in self.building:
            start = self.building.index((kind, name))
            cycle = " -> ".join([n for _, n in self.building[start:]] + [name])
            self.issue(element, fld, f"the plan hierarchy is cyclic: {cycle}")
            return None
        return self.plan(name) if kind == "plan" else self.plan_type(name)

    def _plan_type(self, name: str, pt: dict[str, Any]) -> PlanType:
        where = f"plan type {name!r}"
        plans = []
        with self.part(where, "plans"):      # left empty by problems reported here: no second one
            raw = self.get(pt, "plans", lambda v: isinstance(v, list), "a list of plan names", where, [],
                           required=True)
            for j, pname in enumerate(raw):
                if not _is_name(pname):
                    self.issue(where, f"plans[{j}]", f"expected a plan name, got {pname!r}")
                elif pname not in self.plan_data:
                    self.issue(where, f"plans[{j}]", f"unknown plan {pname!r}")
                elif isinstance(plan := self.below("plan", pname, where, f"plans[{j}]"), Plan):
                    plans.append(plan)
        return PlanType(name, tuple(plans))

    def _plan(self, name: str, p: dict[str, Any]) -> tuple[Plan, bool]:
        """The plan, and whether it can be validated (its named elements could all be read)."""
        here = plan_element(name)
        states, states_read = self.items(p, "states", here, required=True)
        entry_points, entry_points_read = self.items(p, "entry_points", here, required=True)
        transitions, transitions_read = self.items(p, "transitions", here)
        variables, variables_read = self.items(p, "variables", here)
        plan = Plan(name,
                    tuple(self.state(name, i, s) for i, s in states),
                    tuple(self.entry_point(name, i, e) for i, e in entry_points),
                    tuple(self.transition(name, i, t) for i, t in transitions),
                    tuple(self.synchronisation(name, i, s)
                          for i, s in self.items(p, "synchronisations", here)[0]),
                    self.utility(p, here),
                    self.condition(p, "precondition", here),
                    self.condition(p, "runtime_condition", here),
                    tuple(self.variable(name, i, v) for i, v in variables))
        return plan, states_read and entry_points_read and transitions_read and variables_read

    def state(self, plan: str, i: int, s: dict[str, Any]) -> State:
        name, where = self.named(s, i, "state", lambda n: plan_element(plan, "state", n))
        kind = self.get(s, "kind", lambda v: isinstance(v, str) and v in _KINDS,
                        "one of normal, success, failure", where, "normal")
        children = (self.child(c, where, f"children[{j}]") for j, c in self.items(s, "children", where)[0])
        return State(name, tuple(c for c in children if c is not None), StateKind(kind))

    def child(self, c: dict[str, Any], element: str, fld: str) -> AbstractPlan | None:
        self.unknown(c, "child", element, within=fld)
        given = [k for k in _CHILD_KINDS if k in c]
        if len(given) != 1:
            if len(given) > 1 or set(c) <= FIELDS["child"]:   # else the unknown field says it
                self.issue(element, fld, "name exactly one of plan, plantype, behaviour")
            return None
        kind, name = given[0], c[given[0]]
        ref = f"{fld}.{kind}"
        known = {"plan": self.plan_data, "plantype": self.plantype_data, "behaviour": self.behaviours}[kind]
        if not _is_name(name):
            self.issue(element, ref, f"expected a {_CHILD_KINDS[kind]} name, got {name!r}")
            return None
        if name not in known:
            self.issue(element, ref, f"unknown {_CHILD_KINDS[kind]} {name!r}")
            return None
        return self.behaviours[name] if kind == "behaviour" else self.below(kind, name, element, ref)

    def entry_point(self, plan: str, i: int, e: dict[str, Any]) -> EntryPoint:
        name, where = self.named(e, i, "entry point", lambda n: plan_element(plan, "entry point", n))
        task = self.get(e, "task", _is_name, "a task name", where, None, required=True)
        if task is not None and task not in self.tasks:
            self.issue(where, "task", f"unknown task {task!r} ({self.task_list()})")
        state = self.get(e, "state", _is_name, "a state name", where, "", required=True)
        lo = self.get(e, "min", _is_int, "an integer", where, 1)
        hi = self.get(e, "max", lambda v: v is None or _is_int(v), "an integer or null", where, 1)
        validity = self.get(e, "validity", lambda v: v is None or _is_number(v), "a number or null",
                            where, None)
        required = self.get(e, "success_required", lambda v: v is None or _is_bool(v),
                            "true, false or null", where, None)
        return EntryPoint(name, self.tasks.get(task) or Task(task or f"#{i}"), state, lo, hi,
                          None if validity is None else float(validity), required)

    def transition(self, plan: str, i: int, t: dict[str, Any]) -> Transition:
        name, source, target = t.get("name"), t.get("source"), t.get("target")
        if not _is_name(name):      # the name validation gives it: source->target, or its position
            name = f"{source}->{target}" if _is_name(source) and _is_name(target) else f"#{i}"
        where = plan_element(plan, "transition", name)
        self.unknown(t, "transition", where)
        self.get(t, "name", lambda v: isinstance(v, str), "a string", where, "")
        return Transition(self.get(t, "source", _is_name, "a state name", where, "", required=True),
                          self.get(t, "target", _is_name, "a state name", where, "", required=True),
                          self.condition(t, "condition", where, required=True) or Condition(), name)

    def synchronisation(self, plan: str, i: int, s: dict[str, Any]) -> Synchronisation:
        name, where = self.named(s, i, "synchronisation", lambda n: plan_element(plan, "synchronisation", n))
        transitions = tuple(self.names(s, "transitions", "transition", where, required=True))
        talk, sync = (self.get(s, key, lambda v: v is None or _is_number(v), "a number or null", where, None)
                      for key in ("talk_timeout", "sync_timeout"))
        return Synchronisation(name, transitions, None if talk is None else float(talk),
                               None if sync is None else float(sync))

    def variable(self, plan: str, i: int, v: dict[str, Any]) -> Variable:
        name, where = self.named(v, i, "variable", lambda n: plan_element(plan, "variable", n))
        with self.part(where, "lo/hi"):     # the domain is checked only when both bounds were read
            lo = self.get(v, "lo", _is_number, "a number", where, 0.0, required=True)
            hi = self.get(v, "hi", _is_number, "a number", where, 0.0, required=True)
        components = self.names(v, "components", "component", where)
        scope = self.get(v, "agent_scope", _is_optional_name, "an entry point name or null", where, None)
        return Variable(name, float(lo), float(hi), tuple(components), scope)

    def utility(self, p: dict[str, Any], here: str) -> Utility:
        with self.part(here, "utility"):     # the weights are summed only when all were read
            u = self.get(p, "utility", lambda v: isinstance(v, dict), "an object", here, {})
            entries = self.items(u, "summands", here, within="utility")[0]
            w0 = self.get(u, "priority_weight", _is_number, "a number", here, 1.0, within="utility")
            weights = [self.get(s, "weight", _is_number, "a number", here, 0.0, required=True,
                                within=f"utility.summands[{i}]") for i, s in entries]
        self.unknown(u, "utility", here, within="utility")
        threshold = self.get(u, "threshold", _is_number, "a number", here, 0.1, within="utility")
        summands = []
        for (i, s), weight in zip(entries, weights):
            at = f"utility.summands[{i}]"
            self.unknown(s, "summand", here, within=at)
            name = self.get(s, "summand", _is_name, "a summand name", here, None, required=True, within=at)
            summand = self.code(CodeKind.SUMMAND, name, here, f"{at}.summand")
            summands.append(WeightedSummand(float(weight), summand))
        return Utility(float(w0), tuple(summands), float(threshold))


def _path(within: str, key: str) -> str:
    return f"{within}.{key}" if within else key


def _kind(value: Any) -> str:
    return type(value).__name__


def _is_name(value: Any) -> bool:
    return isinstance(value, str) and bool(value)


def _is_optional_name(value: Any) -> bool:
    return value is None or _is_name(value)


def _is_bool(value: Any) -> bool:
    return isinstance(value, bool)


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
