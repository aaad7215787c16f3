"""Plans written in Python, saved to JSON and loaded back; validation names file, element, field."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from alica import (Behaviour, Condition, EntryPoint, Library, Plan, PlanError, PlanType, Program, Role,
                   State, StateKind, Synchronisation, Task, Transition, Utility, Variable,
                   WeightedSummand, load_program, program_from_dict, program_to_dict, save_program)
from alica.library import CodeKind, Stub, StubLibrary
from alica.utility import AuctionSummand
from alica_programs import Scripted, alternatives_program, doc_block, lift_program, soccer_program


def rich_program() -> tuple[Program, Library]:
    """A program using every element kind, with plan and agent variables and constraints."""
    lib = Library()
    lib.behaviour(Scripted)

    @lib.check
    def go(ctx) -> bool:
        return True

    @lib.constraint
    def spread(cctx):
        return None

    bids = lib.summand("bids", AuctionSummand(lambda ctx: {}))
    t_a, t_b, t_top = Task("a"), Task("b"), Task("top")
    move = Behaviour("Move", Scripted, frequency=10.0, precondition=Condition(go),
                     runtime_condition=Condition(go), postcondition=Condition(go))
    inner = Plan(
        "Inner",
        states=(State("S1", (move,)), State("S2", (move,)), State("Ok", kind=StateKind.SUCCESS),
                State("Bad", kind=StateKind.FAILURE)),
        entry_points=(EntryPoint("a", t_a, "S1", 1, 1, validity=30.0, success_required=False),
                      EntryPoint("b", t_b, "S2", 0, None, success_required=True)),
        transitions=(Transition("S1", "Ok", Condition(go), "t1"),
                     Transition("S2", "Ok", Condition(go, spread, ("target",)), "t2"),
                     Transition("S1", "Bad", Condition(go))),
        synchronisations=(Synchronisation("both", ("t1", "t2"), talk_timeout=0.5, sync_timeout=2.0),),
        utility=Utility(0.4, (WeightedSummand(0.6, bids),), threshold=0.2),
        precondition=Condition(go),
        runtime_condition=Condition(None, spread, ("target", "slots")),
        variables=(Variable("target", -5.0, 5.0, ("x", "y")),
                   Variable("slots", 0.0, 10.0, agent_scope="b")))
    other = Plan("Other", (State("O", (move,)),), (EntryPoint("a2", t_a, "O", 1, None),))
    kind = PlanType("Kind", (inner, other))
    top = Plan("Top", (State("Run", (kind, move)),), (EntryPoint("top", t_top, "Run", 1, None),))
    return Program(top, (Role("R1", {"a": 0.9, "b": -1.0}), Role("R2")), default_priority=0.1,
                   allow_idling=False), lib


@pytest.mark.parametrize("make", ["rich", "soccer", "lift", "alternatives"])
def test_round_trip(make: str, tmp_path: Path) -> None:
    if make == "rich":
        program, lib = rich_program()
    elif make == "soccer":
        program, lib = soccer_program()
    elif make == "lift":
        lib = Library()
        program = lift_program(lib)
    else:
        lib = Library()
        lib.behaviour(Scripted)
        program = alternatives_program()
    path = tmp_path / "program.json"
    save_program(program, path, lib)
    loaded = load_program(path, lib)
    assert loaded == program
    assert program_to_dict(loaded, lib) == json.loads(path.read_text())


def test_saving_unregistered_code_names_it() -> None:
    program, _ = soccer_program()
    with pytest.raises(PlanError) as err:
        program_to_dict(program, Library())
    fields = {(i.element, i.field) for i in err.value.issues}
    assert ("behaviour 'Go'", "implementation") in fields
    assert ("plan 'Play' / transition 'Attack->Scored'", "condition.check") in fields


def _issues(data, lib, tmp_path: Path) -> set[tuple[str, str]]:
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(PlanError) as err:
        load_program(path, lib)
    assert err.value.source == str(path)
    assert str(path) in str(err.value)
    return {(i.element, i.field) for i in err.value.issues}


@pytest.fixture
def good():
    program, lib = rich_program()
    return program_to_dict(program, lib), lib


def _plan(data, name):
    return next(p for p in data["plans"] if p["name"] == name)


def test_reference_and_cardinality_errors_are_all_reported(good, tmp_path: Path) -> None:
    data, lib = good
    inner = _plan(data, "Inner")
    inner["entry_points"][0]["state"] = "Nowhere"
    inner["entry_points"][1]["min"] = 3
    inner["entry_points"][1]["max"] = 2
    inner["transitions"][0]["target"] = "Missing"
    inner["synchronisations"][0]["transitions"].append("t9")
    inner["variables"][1]["agent_scope"] = "zz"
    inner["transitions"][1]["condition"]["variables"] = ["nope"]
    issues = _issues(data, lib, tmp_path)
    assert {("plan 'Inner' / entry point 'a'", "state"),
            ("plan 'Inner' / entry point 'b'", "max"),
            ("plan 'Inner' / transition 't1'", "target"),
            ("plan 'Inner' / synchronisation 'both'", "transitions"),
            ("plan 'Inner' / variable 'slots'", "agent_scope"),
            ("plan 'Inner' / transition 't2'", "condition.variables")} <= issues


def test_unknown_names_and_types(good, tmp_path: Path) -> None:
    data, lib = good
    data["behaviours"][0]["implementation"] = "NoSuchClass"
    data["roles"][0]["priorities"]["ghost"] = 0.5
    top = _plan(data, "Top")
    top["states"][0]["children"].append({"plan": "Phantom"})
    top["entry_points"][0]["task"] = "unknown-task"
    _plan(data, "Inner")["states"][0]["kind"] = "sideways"
    _plan(data, "Inner")["utility"]["summands"][0]["summand"] = "nobody"
    _plan(data, "Other")["entry_points"][0]["min"] = "one"
    top["colour"] = "blue"
    issues = _issues(data, lib, tmp_path)
    assert {("behaviour 'Move'", "implementation"),
            ("role 'R1'", "priorities['ghost']"),
            ("plan 'Top' / state 'Run'", "children[2].plan"),
            ("plan 'Top' / entry point 'top'", "task"),
            ("plan 'Inner' / state 'S1'", "kind"),
            ("plan 'Inner'", "utility.summands[0].summand"),
            ("plan 'Other' / entry point 'a2'", "min"),
            ("plan 'Top'", "colour")} <= issues


def test_semantic_errors_after_decoding(good, tmp_path: Path) -> None:
    data, lib = good
    inner = _plan(data, "Inner")
    inner["utility"]["priority_weight"] = 0.9              # weights now sum to 1.5
    inner["transitions"].append({"name": "out", "source": "Ok", "target": "S1",
                                 "condition": {"check": "go", "constraint": None, "variables": []}})
    inner["variables"][0]["lo"] = 9.0                       # lo > hi
    issues = _issues(data, lib, tmp_path)
    assert {("plan 'Inner'", "utility"), ("plan 'Inner' / transition 'out'", "source"),
            ("plan 'Inner' / variable 'target'", "lo/hi")} <= issues


def test_idling_success_and_sync_timeouts_are_checked(good, tmp_path: Path) -> None:
    data, lib = good
    data["allow_idling"] = 1
    inner = _plan(data, "Inner")
    inner["entry_points"][0]["success_required"] = "yes"
    inner["synchronisations"][0]["talk_timeout"] = "soon"
    inner["synchronisations"][0]["sync_timeout"] = -1.0
    _plan(data, "Other")["entry_points"][0]["success_required"] = True    # O reaches no success
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(PlanError) as err:
        load_program(path, lib)
    found = {(i.element, i.field): i.message for i in err.value.issues}
    assert found[("program", "allow_idling")] == "expected true or false, got 1"
    assert found[("plan 'Inner' / entry point 'a'", "success_required")] == \
        "expected true, false or null, got 'yes'"
    assert found[("plan 'Inner' / synchronisation 'both'", "talk_timeout")] == \
        "expected a number or null, got 'soon'"
    # the type errors stop the loading before the whole program is validated: fix them and the
    # semantic ones remain
    data["allow_idling"] = False
    inner["entry_points"][0]["success_required"] = None
    inner["synchronisations"][0]["talk_timeout"] = None
    path.write_text(json.dumps(data))
    with pytest.raises(PlanError) as err:
        load_program(path, lib)
    found = {(i.element, i.field): i.message for i in err.value.issues}
    assert "must be a positive time" in found[("plan 'Inner' / synchronisation 'both'", "sync_timeout")]
    assert "no success state is reachable from 'O'" in \
        found[("plan 'Other' / entry point 'a2'", "success_required")]


def test_files_without_the_newer_fields_load_with_the_defaults(good) -> None:
    data, lib = good
    del data["allow_idling"]
    for plan in data["plans"]:
        for ep in plan["entry_points"]:
            del ep["success_required"]
        for sync in plan["synchronisations"]:
            del sync["talk_timeout"], sync["sync_timeout"]
    program = program_from_dict(data, lib)
    assert program.allow_idling
    inner = next(p for p in program.plans() if p.name == "Inner")
    assert [ep.success_required for ep in inner.entry_points] == [None, None]
    sync = inner.synchronisations[0]
    assert sync.talk_timeout is None and sync.sync_timeout is None


def test_cyclic_hierarchy_and_bad_files(good, tmp_path: Path) -> None:
    data, lib = good
    cyclic = copy.deepcopy(data)
    _plan(cyclic, "Other")["states"][0]["children"].append({"plan": "Top"})
    with pytest.raises(PlanError, match=r"the plan hierarchy is cyclic: (Top|Other|Inner)") as err:
        program_from_dict(cyclic, lib, source="cyclic.json")
    assert [str(i) for i in err.value.issues] == ["plan 'Other' / state 'O': children[1].plan: "
                                                  "the plan hierarchy is cyclic: Top -> Kind -> Other -> Top"]
    through_type = copy.deepcopy(data)      # a cycle through a plan type is one too
    _plan(through_type, "Other")["states"][0]["children"].append({"plantype": "Kind"})
    with pytest.raises(PlanError, match=r"children\[1\]\.plantype: the plan hierarchy is cyclic: "
                                        r"Kind -> Other -> Kind"):
        program_from_dict(through_type, lib)
    path = tmp_path / "broken.json"
    path.write_text('{"format": "alica-program", ')
    with pytest.raises(PlanError, match="not valid JSON"):
        load_program(path, lib)
    with pytest.raises(PlanError, match="cannot read"):
        load_program(tmp_path / "absent.json", lib)
    wrong = dict(data, version=7)
    assert ("program", "version") in _issues(wrong, lib, tmp_path)


def test_python_construction_validates_too() -> None:
    t = Task("t")
    bad = Plan("P", (State("S"), State("S")), (EntryPoint("e", t, "Z", 2, 1),),
               transitions=(Transition("S", "Q", Condition(lambda c: True)),))
    with pytest.raises(PlanError) as err:
        Program(bad, (Role("R", {"t": 2.0}),))
    fields = {(i.element, i.field) for i in err.value.issues}
    assert {("plan 'P'", "states"), ("plan 'P' / entry point 'e'", "state"),
            ("plan 'P' / entry point 'e'", "max"), ("plan 'P' / transition 'S->Q'", "target"),
            ("role 'R'", "priorities['t']")} <= fields


def test_two_different_plans_with_one_name_are_rejected() -> None:
    t = Task("t")
    a = Plan("Same", (State("A"),), (EntryPoint("e", t, "A"),))
    b = Plan("Same", (State("B"),), (EntryPoint("e", t, "B"),))
    top = Plan("Top", (State("S", (a, b)),), (EntryPoint("top", Task("top"), "S", 1, None),))
    with pytest.raises(PlanError, match="is used by another plan"):
        Program(top, (Role("R"),))


def test_loading_builds_nothing_runnable_from_an_invalid_file(good) -> None:
    data, lib = good
    _plan(data, "Inner")["entry_points"][0]["min"] = -1
    with pytest.raises(PlanError):
        program_from_dict(data, lib)


def _all_problems(data, lib, tmp_path: Path) -> dict[tuple[str, str], str]:
    """Every problem loading ``data`` reports, by (element, field), with its full line."""
    path = tmp_path / "planted.json"
    path.write_text(json.dumps(data))
    with pytest.raises(PlanError) as err:
        load_program(path, lib)
    lines = err.value.lines()
    assert all(line.startswith(f"{path}: ") and "\n" not in line for line in lines)
    found = {(i.element, i.field): line for i, line in zip(err.value.issues, lines)}
    assert len(found) == len(lines), "a problem is reported twice"
    return found


def test_one_load_reports_every_planted_problem_once(good, tmp_path: Path) -> None:
    """Fourteen independent errors of different kinds: all reported by one load, each once, with
    its value, and nothing else (no line follows from another problem)."""
    data, lib = good
    top, inner, other = _plan(data, "Top"), _plan(data, "Inner"), _plan(data, "Other")
    planted = {   # (element, field): the value the line must show, or None
        ("plan 'Top' / state 'Run'", "children[2].behaviour"): "'Nope'",     # unknown behaviour
        ("plan 'Inner' / transition 't1'", "condition.check"): "'nosuch'",   # unknown code
        ("plan 'Inner' / transition 't2'", "target"): "'Missing'",          # unknown state
        ("plan 'Inner' / entry point 'a'", "state"): "'Nowhere'",
        ("plan 'Other' / entry point 'a2'", "task"): "'ghost'",             # unknown task
        ("plan 'Inner' / entry point 'b'", "max"): "got 2",                 # min > max
        ("behaviour 'Move'", "frequency"): "'fast'",                        # wrong type
        ("plan 'Inner'", "states"): "'S1'",                                 # duplicate state
        ("plan 'Inner' / synchronisation 'both'", "transitions"): "'t9'",   # unknown transition
        ("plan 'Other'", "colour"): None,                                   # unknown field
        ("plan 'Inner' / variable 'slots'", "hi"): None,                    # missing field
        ("plan 'Top'", "utility"): "0.5",                                   # weights sum to 0.5
        ("plan 'Inner' / transition 'S1->Bad'", "condition"): None,         # missing, no stand-in line
        ("plan 'Inner'", "utility.summands[0].weight"): "'heavy'",          # not summed any more
    }
    top["states"][0]["children"].append({"behaviour": "Nope"})
    inner["transitions"][0]["condition"]["check"] = "nosuch"
    inner["transitions"][1]["target"] = "Missing"
    inner["entry_points"][0]["state"] = "Nowhere"
    other["entry_points"][0]["task"] = "ghost"
    inner["entry_points"][1].update(min=3, max=2)
    data["behaviours"][0]["frequency"] = "fast"
    inner["states"].append({"name": "S1"})
    inner["synchronisations"][0]["transitions"].append("t9")
    other["colour"] = "blue"
    del inner["variables"][1]["hi"]
    top["utility"]["priority_weight"] = 0.5
    del inner["transitions"][2]["condition"]
    inner["utility"]["summands"][0]["weight"] = "heavy"
    found = _all_problems(data, lib, tmp_path)
    assert set(found) == set(planted)
    for key, value in planted.items():
        assert value is None or value in found[key], found[key]


def test_broken_structure_still_checks_the_rest(good, tmp_path: Path) -> None:
    """A plan whose states are not a list cannot have its references checked, but its other
    fields, its siblings and a nameless element (named by its position) still are."""
    data, lib = good
    inner, other = _plan(data, "Inner"), _plan(data, "Other")
    inner["states"] = "S1, S2"                          # entry points and transitions point into it
    inner["entry_points"][0]["min"] = "one"
    other["states"].append({"kind": "sideways"})         # no name, and a bad kind
    other["entry_points"][0]["max"] = 0
    data["roles"][0]["priorities"]["a"] = "high"
    found = _all_problems(data, lib, tmp_path)
    assert set(found) == {("plan 'Inner'", "states"), ("plan 'Inner' / entry point 'a'", "min"),
                          ("plan 'Other' / state '#1'", "name"), ("plan 'Other' / state '#1'", "kind"),
                          ("plan 'Other' / entry point 'a2'", "max"), ("role 'R1'", "priorities['a']")}


def test_a_stub_library_checks_the_structure_alone(good, tmp_path: Path) -> None:
    """Without the code, every library name is a stub: the file loads, saves back unchanged, and
    still has its structural problems reported; a stub refuses to run."""
    data, _ = good
    loaded = program_from_dict(copy.deepcopy(data), StubLibrary())
    assert program_to_dict(loaded, StubLibrary()) == data
    move = next(b for b in loaded.behaviours() if b.name == "Move")
    assert move.implementation == Stub(CodeKind.BEHAVIOUR, "Scripted")
    with pytest.raises(RuntimeError, match="behaviour 'Scripted' is a stub"):
        move.implementation()
    _plan(data, "Inner")["transitions"][0]["target"] = "Missing"
    assert set(_all_problems(data, StubLibrary(), tmp_path)) == {("plan 'Inner' / transition 't1'", "target")}


def test_a_name_clash_met_twice_is_one_problem(tmp_path: Path) -> None:
    """In the doc's example, calling the plan Stretcher 'Lift' like the behaviour that runs in two
    of its states is one clash, reported once."""
    text = doc_block("json").replace('"Stretcher"', '"Lift"')
    assert "Stretcher" not in text
    found = _all_problems(json.loads(text), StubLibrary(), tmp_path)
    assert list(found) == [("behaviour 'Lift'", "name")]
    assert "is used by another plan, plan type or behaviour" in found["behaviour 'Lift'", "name"]
