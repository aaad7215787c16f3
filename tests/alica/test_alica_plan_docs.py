"""docs/alica.md's plan file example loads with the library the doc describes, shows every kind of
element, its field table lists exactly the fields loading knows, and its sample problem lines are
what loading reports."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from alica import Library, PlanError, PlanType, Program, StateKind, load_program, program_to_dict
from alica.library import StubLibrary
from alica.plan_json import FIELDS
from alica_programs import DOCS, RESCUE_CODE, doc_block, rescue_library


def load_text(text: str, tmp_path: Path, lib: Library) -> Program:
    path = tmp_path / "rescue.json"
    path.write_text(text)
    return load_program(path, lib)


def test_the_example_loads_with_exactly_the_code_the_doc_names(tmp_path: Path) -> None:
    doc = DOCS.read_text(encoding="utf-8")
    lib = rescue_library()
    program = load_text(doc_block("json"), tmp_path, lib)
    assert load_text(json.dumps(program_to_dict(program, lib)), tmp_path, lib) == program
    for name in (n for names in RESCUE_CODE.values() for n in names):
        assert f"`{name}`" in doc
        with pytest.raises(PlanError, match=f"unknown [a-z]+ '{name}'"):
            load_text(doc_block("json"), tmp_path, rescue_library(leave_out=name))


def test_the_example_shows_every_kind_of_element(tmp_path: Path) -> None:
    program = load_text(doc_block("json"), tmp_path, StubLibrary())
    plans = list(program.plans())
    states = [s for p in plans for s in p.states]
    entry_points = [e for p in plans for e in p.entry_points]
    assert {s.kind for s in states} == set(StateKind)
    assert any(isinstance(c, PlanType) for s in states for c in s.children)
    assert any(b.runtime_condition is not None for b in program.behaviours())
    assert any(p.synchronisations for p in plans) and any(p.utility.summands for p in plans)
    assert any(v.agent_scope and v.components for p in plans for v in p.variables)
    assert any(p.precondition and p.runtime_condition and p.runtime_condition.constraint for p in plans)
    assert any(e.max is None for e in entry_points) and any(e.validity for e in entry_points)
    assert len(program.roles) > 1 and any(p < 0 for r in program.roles for p in r.priorities.values())


def test_the_field_table_lists_exactly_the_fields_of_the_format() -> None:
    rows = re.findall(r"^\| ([a-z ]+) \| `(\w+)` \|", DOCS.read_text(encoding="utf-8"), re.M)
    assert len(rows) == len(set(rows)), "a field is listed twice"
    assert set(rows) == {(kind, f) for kind, fields in FIELDS.items() for f in fields}


def test_the_documented_problem_lines_are_what_loading_reports(tmp_path: Path, monkeypatch) -> None:
    """The doc plants three errors in its example; one load reports exactly its three lines."""
    data = json.loads(doc_block("json"))
    plans = {p["name"]: p for p in data["plans"]}
    plans["Drag"]["colour"] = "blue"
    plans["Stretcher"]["entry_points"][1]["min"] = 3
    next(t for t in plans["Stretcher"]["transitions"] if t["name"] == "drop")["target"] = "Droped"
    monkeypatch.chdir(tmp_path)
    Path("rescue.json").write_text(json.dumps(data))
    with pytest.raises(PlanError) as err:
        load_program("rescue.json", StubLibrary())
    assert err.value.lines() == doc_block("text").splitlines()
