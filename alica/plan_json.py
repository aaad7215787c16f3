"""Saving ALICA programs to JSON and loading them back, with validation (3.1, issue item 2).

The file holds the structure of a program; code is referenced by its name in a
:class:`alica.library.Library`. Loading checks every field's type, every name reference (tasks,
plans, plan types, behaviours, states, transitions, variables, library code), rejects unknown
fields and cyclic plan hierarchies, then validates the program as a whole
(:mod:`alica.validation`). All problems are reported together in one :class:`PlanError` naming
the file, the element and the field; nothing is built from an invalid file.

Format (version 1)::

    {"format": "alica-program", "version": 1, "master": "<plan>", "default_priority": 0.0,
     "allow_idling": true,
     "tasks": [{"name": ...}],
     "roles": [{"name": ..., "priorities": {"<task>": 0.5}}],
     "behaviours": [{"name": ..., "implementation": "<behaviour code>", "frequency": null,
                     "precondition": <condition>, "runtime_condition": ..., "postcondition": ...}],
     "plans": [{"name": ..., "states": [{"name": ..., "kind": "normal|success|failure",
                                          "children": [{"plan"|"plantype"|"behaviour": "<name>"}]}],
                "entry_points": [{"name", "task", "state", "min", "max", "validity",
                                  "success_required": true | false | null}],
                "transitions": [{"name", "source", "target", "condition"}],
                "synchronisations": [{"name", "transitions": [...], "talk_timeout", "sync_timeout"}],
                "utility": {"priority_weight", "threshold", "summands": [{"weight", "summand"}]},
                "precondition", "runtime_condition",
                "variables": [{"name", "lo", "hi", "components", "agent_scope"}]}],
     "plantypes": [{"name": ..., "plans": ["<plan>", ...]}]}

    <condition> = null | {"check": "<check code>" | null, "constraint": "<constraint code>" | null,
                          "variables": ["<plan variable>", ...]}

``allow_idling`` (default true), ``success_required`` (default null) and ``talk_timeout`` and
``sync_timeout`` (default null: no timeout) are optional, so files written without them load
with the model's defaults.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

from alica.library import CodeKind, Library
from alica.model import (AbstractPlan, Behaviour, Condition, EntryPoint, Plan, PlanType, Program,
                         Role, State, StateKind, Synchronisation, Task, Transition, Utility,
                         Variable, WeightedSummand)
from alica.validation import PlanError, PlanIssue, plan_element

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
    """Build and validate a program from its JSON form."""
    decoder = _Decoder(library)
    program = decoder.program(data)
    if decoder.issues or program is None:
        raise PlanError(decoder.issues, source)
    return program


_MISSING = object()


class _Decoder:
    def __init__(self, library: Library) -> None:
        self.library = library
        self.issues: list[PlanIssue] = []
        self.tasks: dict[str, Task] = {}
        self.behaviours: dict[str, Behaviour] = {}
        self.plan_data: dict[str, dict[str, Any]] = {}
        self.plans: dict[str, Plan | None] = {}
        self.plantype_data: dict[str, list[Any]] = {}
        self.plantypes: dict[str, PlanType | None] = {}
        self.building: list[str] = []

    # -- primitives ----------------------------------------------------------------------------
    def issue(self, element: str, fld: str, message: str) -> None:
        self.issues.append(PlanIssue(element, fld, message))

    def obj(self, value: Any, element: str, fld: str, allowed: set[str]) -> dict[str, Any] | None:
        if not isinstance(value, dict):
            self.issue(element, fld, f"expected an object, got {_kind(value)}")
            return None
        for key in sorted(set(value) - allowed):
            self.issue(element, f"{fld}.{key}" if fld != "-" else key, "unknown field")
        return value

    def get(self, d: dict[str, Any], key: str, check: Callable[[Any], bool], expected: str,
            element: str, default: Any = _MISSING) -> Any:
        if key not in d:
            if default is _MISSING:
                self.issue(element, key, "is required")
                return None
            return default
        value = d[key]
        if not check(value):
            self.issue(element, key, f"expected {expected}, got {value!r}")
            return None if default is _MISSING else default
        return value

    def list_of(self, d: dict[str, Any], key: str, element: str, required: bool = False) -> list[Any]:
        value = self.get(d, key, lambda v: isinstance(v, list), "a list", element,
                         _MISSING if required else [])
        return value if isinstance(value, list) else []

    def name(self, d: dict[str, Any], element: str) -> str | None:
        return self.get(d, "name", _is_name, "a non-empty string", element)

    def code(self, kind: CodeKind, name: Any, element: str, fld: str) -> Any:
        if name is None:
            return None
        if not _is_name(name):
            self.issue(element, fld, f"expected the name of a {kind.value}, got {name!r}")
            return None
        code = self.library.get(kind, name)
        if code is None:
            known = ", ".join(self.library.names(kind)) or "none"
            self.issue(element, fld, f"unknown {kind.value} {name!r} (library has: {known})")
        return code

    # -- elements ------------------------------------------------------------------------------
    def program(self, data: Any) -> Program | None:
        top = self.obj(data, "program", "-", {"format", "version", "master", "default_priority", "tasks",
                                               "roles", "behaviours", "plans", "plantypes",
                                               "allow_idling"})
        if top is None:
            return None
        if top.get("format") != FORMAT:
            self.issue("program", "format", f"expected {FORMAT!r}, got {top.get('format')!r}")
        if top.get("version") != VERSION:
            self.issue("program", "version", f"expected {VERSION}, got {top.get('version')!r}")
        default_priority = self.get(top, "default_priority", _is_number, "a number", "program", 0.0)
        allow_idling = self.get(top, "allow_idling", _is_bool, "true or false", "program", True)
        for i, t in enumerate(self.list_of(top, "tasks", "program")):
            t = self.obj(t, "program", f"tasks[{i}]", {"name"})
            if t is None:
                continue
            name = self.name(t, f"task #{i}")
            if name is not None:
                if name in self.tasks:
                    self.issue(f"task {name!r}", "name", "is used twice")
                self.tasks[name] = Task(name)
        for i, b in enumerate(self.list_of(top, "behaviours", "program")):
            self.behaviour(b, i)
        for i, p in enumerate(self.list_of(top, "plans", "program")):
            p = self.obj(p, "program", f"plans[{i}]", {"name", "states", "entry_points", "transitions",
                                                       "synchronisations", "utility", "precondition",
                                                       "runtime_condition", "variables"})
            if p is None:
                continue
            name = self.name(p, f"plan #{i}")
            if name is not None:
                if name in self.plan_data:
                    self.issue(plan_element(name), "name", "is used twice")
                self.plan_data[name] = p
        for i, pt in enumerate(self.list_of(top, "plantypes", "program")):
            pt = self.obj(pt, "program", f"plantypes[{i}]", {"name", "plans"})
            if pt is None:
                continue
            name = self.name(pt, f"plan type #{i}")
            if name is not None:
                if name in self.plantype_data:
                    self.issue(f"plan type {name!r}", "name", "is used twice")
                self.plantype_data[name] = self.list_of(pt, "plans", f"plan type {name!r}", required=True)
        roles = []
        for i, r in enumerate(self.list_of(top, "roles", "program", required=True)):
            role = self.role(r, i)
            if role is not None:
                roles.append(role)
        master_name = self.get(top, "master", _is_name, "a plan name", "program")
        master = None
        if master_name is not None:
            if master_name not in self.plan_data:
                self.issue("program", "master", f"unknown plan {master_name!r}")
            else:
                master = self.plan(master_name)
        for name in self.plan_data:        # report problems of plans below no one, too
            self.plan(name)
        if self.issues or master is None:
            return None
        try:
            return Program(master, tuple(roles), default_priority=float(default_priority),
                           allow_idling=allow_idling)
        except PlanError as exc:
            self.issues.extend(exc.issues)
            return None

    def role(self, data: Any, i: int) -> Role | None:
        r = self.obj(data, "program", f"roles[{i}]", {"name", "priorities"})
        if r is None:
            return None
        name = self.name(r, f"role #{i}")
        where = f"role {name!r}" if name else f"role #{i}"
        priorities = self.get(r, "priorities", lambda v: isinstance(v, dict), "an object", where, {})
        clean: dict[str, float] = {}
        for task, p in sorted((priorities or {}).items()):
            if task not in self.tasks:
                self.issue(where, f"priorities[{task!r}]", "unknown task")
            elif not _is_number(p):
                self.issue(where, f"priorities[{task!r}]", f"expected a number, got {p!r}")
            else:
                clean[task] = float(p)
        return None if name is None else Role(name, clean)

    def condition(self, data: Any, element: str, fld: str) -> Condition | None:
        if data is None:
            return None
        c = self.obj(data, element, fld, {"check", "constraint", "variables"})
        if c is None:
            return None
        check = self.code(CodeKind.CHECK, c.get("check"), element, f"{fld}.check")
        constraint = self.code(CodeKind.CONSTRAINT, c.get("constraint"), element, f"{fld}.constraint")
        variables = c.get("variables", [])
        if not isinstance(variables, list) or not all(_is_name(v) for v in variables):
            self.issue(element, f"{fld}.variables", f"expected a list of variable names, got {variables!r}")
            variables = []
        if c.get("check") is None and c.get("constraint") is None:
            self.issue(element, fld, "a condition needs a check or a constraint")
        return Condition(check, constraint, tuple(variables))

    def behaviour(self, data: Any, i: int) -> None:
        b = self.obj(data, "program", f"behaviours[{i}]", {"name", "implementation", "frequency",
                                                           "precondition", "runtime_condition",
                                                           "postcondition"})
        if b is None:
            return
        name = self.name(b, f"behaviour #{i}")
        where = f"behaviour {name!r}" if name else f"behaviour #{i}"
        impl = self.code(CodeKind.BEHAVIOUR, self.get(b, "implementation", _is_name, "a behaviour name", where),
                         where, "implementation")
        frequency = self.get(b, "frequency", lambda v: v is None or _is_number(v), "a number or null",
                             where, None)
        conds = {fld: self.condition(b.get(fld), where, fld)
                 for fld in ("precondition", "runtime_condition", "postcondition")}
        if name is None or impl is None:
            return
        if name in self.behaviours:
            self.issue(where, "name", "is used twice")
        self.behaviours[name] = Behaviour(name, impl, None if frequency is None else float(frequency), **conds)

    def plantype(self, name: str) -> PlanType | None:
        if name in self.plantypes:
            return self.plantypes[name]
        self.plantypes[name] = None     # guards against cycles through the plan type
        plans = []
        for j, pname in enumerate(self.plantype_data[name]):
            if not _is_name(pname) or pname not in self.plan_data:
                self.issue(f"plan type {name!r}", f"plans[{j}]", f"unknown plan {pname!r}")
                continue
            plan = self.plan(pname)
            if plan is not None:
                plans.append(plan)
        if len(plans) != len(self.plantype_data[name]):
            return None
        pt = PlanType(name, tuple(plans))
        self.plantypes[name] = pt
        return pt

    def plan(self, name: str) -> Plan | None:
        if name in self.plans:
            return self.plans[name]
        if name in self.building:
            cycle = " -> ".join(self.building[self.building.index(name):] + [name])
            self.issue(plan_element(name), "states", f"the plan hierarchy is cyclic: {cycle}")
            return None
        self.building.append(name)
        try:
            plan = self._plan(name, self.plan_data[name])
        finally:
            self.building.pop()
        self.plans[name] = plan
        return plan

    def _plan(self, name: str, p: dict[str, Any]) -> Plan | None:
        here = plan_element(name)
        before = len(self.issues)
        states = []
        for i, s in enumerate(self.list_of(p, "states", here, required=True)):
            s = self.obj(s, here, f"states[{i}]", {"name", "kind", "children"})
            if s is None:
                continue
            sname = self.name(s, f"{here} / state #{i}")
            where = plan_element(name, "state", sname)
            kind = self.get(s, "kind", lambda v: v in {k.value for k in StateKind},
                            "one of normal, success, failure", where, "normal")
            children: list[AbstractPlan] = []
            for j, c in enumerate(self.list_of(s, "children", where)):
                child = self.child(c, where, f"children[{j}]")
                if child is not None:
                    children.append(child)
            if sname is not None:
                states.append(State(sname, tuple(children), StateKind(kind)))
        eps = []
        for i, e in enumerate(self.list_of(p, "entry_points", here, required=True)):
            e = self.obj(e, here, f"entry_points[{i}]", {"name", "task", "state", "min", "max", "validity",
                                                         "success_required"})
            if e is None:
                continue
            ename = self.name(e, f"{here} / entry point #{i}")
            where = plan_element(name, "entry point", ename)
            task = self.get(e, "task", _is_name, "a task name", where)
            if task is not None and task not in self.tasks:
                self.issue(where, "task", f"unknown task {task!r}")
                task = None
            state = self.get(e, "state", _is_name, "a state name", where)
            lo = self.get(e, "min", _is_int, "an integer", where, 1)
            hi = self.get(e, "max", lambda v: v is None or _is_int(v), "an integer or null", where, 1)
            validity = self.get(e, "validity", lambda v: v is None or _is_number(v), "a number or null",
                                where, None)
            required = self.get(e, "success_required", lambda v: v is None or _is_bool(v),
                                "true, false or null", where, None)
            if None not in (ename, task, state):
                eps.append(EntryPoint(ename, self.tasks[task], state, lo, hi,
                                      None if validity is None else float(validity), required))
        transitions = []
        for i, t in enumerate(self.list_of(p, "transitions", here)):
            t = self.obj(t, here, f"transitions[{i}]", {"name", "source", "target", "condition"})
            if t is None:
                continue
            where = plan_element(name, "transition", t.get("name") or f"#{i}")
            source = self.get(t, "source", _is_name, "a state name", where)
            target = self.get(t, "target", _is_name, "a state name", where)
            tname = self.get(t, "name", lambda v: isinstance(v, str), "a string", where, "")
            cond = self.condition(self.get(t, "condition", lambda v: isinstance(v, dict), "a condition",
                                           where), where, "condition")
            if None not in (source, target, cond):
                transitions.append(Transition(source, target, cond, tname))
        syncs = []
        for i, s in enumerate(self.list_of(p, "synchronisations", here)):
            s = self.obj(s, here, f"synchronisations[{i}]", {"name", "transitions", "talk_timeout",
                                                             "sync_timeout"})
            if s is None:
                continue
            sname = self.name(s, f"{here} / synchronisation #{i}")
            where = plan_element(name, "synchronisation", sname)
            names = self.list_of(s, "transitions", where, required=True)
            timeouts = [self.get(s, fld, lambda v: v is None or _is_number(v), "a number or null",
                                 where, None) for fld in ("talk_timeout", "sync_timeout")]
            if not all(_is_name(n) for n in names):
                self.issue(where, "transitions", f"expected transition names, got {names!r}")
            elif sname is not None:
                talk, sync = (None if t is None else float(t) for t in timeouts)
                syncs.append(Synchronisation(sname, tuple(names), talk, sync))
        utility = self.utility(p.get("utility", {}), here)
        variables = []
        for i, v in enumerate(self.list_of(p, "variables", here)):
            v = self.obj(v, here, f"variables[{i}]", {"name", "lo", "hi", "components", "agent_scope"})
            if v is None:
                continue
            vname = self.name(v, f"{here} / variable #{i}")
            where = plan_element(name, "variable", vname)
            lo = self.get(v, "lo", _is_number, "a number", where)
            hi = self.get(v, "hi", _is_number, "a number", where)
            comps = self.get(v, "components", lambda c: isinstance(c, list) and all(_is_name(x) for x in c),
                             "a list of names", where, [])
            scope = self.get(v, "agent_scope", lambda s: s is None or _is_name(s), "an entry point name",
                             where, None)
            if None not in (vname, lo, hi):
                variables.append(Variable(vname, float(lo), float(hi), tuple(comps), scope))
        pre = self.condition(p.get("precondition"), here, "precondition")
        run = self.condition(p.get("runtime_condition"), here, "runtime_condition")
        if len(self.issues) > before or utility is None:
            return None
        return Plan(name, tuple(states), tuple(eps), tuple(transitions), tuple(syncs), utility,
                    pre, run, tuple(variables))

    def child(self, data: Any, where: str, fld: str) -> AbstractPlan | None:
        c = self.obj(data, where, fld, {"plan", "plantype", "behaviour"})
        if c is None:
            return None
        if len(c) != 1:
            self.issue(where, fld, "name exactly one of plan, plantype, behaviour")
            return None
        (kind, name), = c.items()
        if not _is_name(name):
            self.issue(where, f"{fld}.{kind}", f"expected a name, got {name!r}")
            return None
        if kind == "plan":
            if name not in self.plan_data:
                self.issue(where, f"{fld}.plan", f"unknown plan {name!r}")
                return None
            return self.plan(name)
        if kind == "plantype":
            if name not in self.plantype_data:
                self.issue(where, f"{fld}.plantype", f"unknown plan type {name!r}")
                return None
            return self.plantype(name)
        if name not in self.behaviours:
            self.issue(where, f"{fld}.behaviour", f"unknown behaviour {name!r}")
            return None
        return self.behaviours[name]

    def utility(self, data: Any, here: str) -> Utility | None:
        u = self.obj(data, here, "utility", {"priority_weight", "threshold", "summands"})
        if u is None:
            return None
        w0 = self.get(u, "priority_weight", _is_number, "a number", here, 1.0)
        threshold = self.get(u, "threshold", _is_number, "a number", here, 0.1)
        summands = []
        for i, s in enumerate(self.list_of(u, "summands", here)):
            s = self.obj(s, here, f"utility.summands[{i}]", {"weight", "summand"})
            if s is None:
                continue
            weight = self.get(s, "weight", _is_number, "a number", here)
            summand = self.code(CodeKind.SUMMAND, s.get("summand"), here, f"utility.summands[{i}].summand")
            if weight is not None and summand is not None:
                summands.append(WeightedSummand(float(weight), summand))
        return Utility(float(w0), tuple(summands), float(threshold))


def _kind(value: Any) -> str:
    return type(value).__name__


def _is_name(value: Any) -> bool:
    return isinstance(value, str) and bool(value)


def _is_bool(value: Any) -> bool:
    return isinstance(value, bool)


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
