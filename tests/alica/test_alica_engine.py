"""The engine's tick: operational rules in order, behaviours, repair rules, rule limit, time."""

from __future__ import annotations

import pytest

from alica import (Behaviour, Condition, Engine, EngineConfig, EntryPoint, Plan, Program, Role, Rule,
                   State, StateKind, Status, Task, Transition)
from alica.messages import MessageKind
from alica_memory_port import MemoryHub, run
from alica_programs import Scripted, World, alternatives_program, flag, soccer_program


def soccer_team(ids=(1, 2, 3), striker=2, loss=0.0, seed=0, world=None, config=None):
    program, _ = soccer_program()
    hub = MemoryHub(seed=seed, loss=loss)
    world = world or World()
    engines = [Engine(program, i, "Striker" if i == striker else "Defender", hub.port(i),
                      world=world, config=config) for i in ids]
    return hub, engines, world


def play(engine: Engine) -> dict[int, str]:
    node = engine.node("Match/Playing/Play")
    return {} if node is None else dict(node.entry_of)


def test_team_allocates_tasks_by_role_priority() -> None:
    hub, engines, _ = soccer_team()
    run(engines, hub, 0.0, 0.5)
    for e in engines:
        assert play(e) == {1: "defend", 2: "attack", 3: "defend"}
    assert engines[1].states()["Match/Playing/Play"] == "Attack"
    assert engines[0].active_behaviours() == ["Hold"]


def test_behaviour_lifecycle_frequency_and_success_transition() -> None:
    world = World(outcomes={"Go": [Status.RUNNING, Status.RUNNING, Status.SUCCESS]})
    hub, engines, _ = soccer_team(ids=(1, 2), world=world)
    run(engines, hub, 0.0, 0.1)                       # the team forms
    striker = engines[1]
    assert striker.active_behaviours() == ["Go"]
    runs_before = sum(1 for kind, name in world.log if (kind, name) == ("run", "Go"))
    run(engines, hub, 0.2, 0.5)                       # 4 ticks at 10 Hz, Go runs at 5 Hz
    runs = sum(1 for kind, name in world.log if (kind, name) == ("run", "Go")) - runs_before
    assert runs == 2
    run(engines, hub, 0.6, 1.0)
    assert striker.states()["Match/Playing/Play"] == "Scored"
    assert striker.active_behaviours() == []
    go_events = [k for k, name in world.log if name == "Go"]
    assert go_events[0] == "init" and go_events[-1] == "terminate" and go_events.count("init") == 1
    assert striker.stats.rules[Rule.TRANSITION] == 1
    # the success state is reported in the plan tree and seen by teammates
    assert engines[0].node("Match/Playing/Play").state_of[2] == "Scored"


def test_repair_rules_redo_replace_propagate_and_top_fail() -> None:
    program = alternatives_program()
    world = World(outcomes={"Work": [Status.FAILURE, Status.FAILURE],
                            "FallbackWork": [Status.FAILURE, Status.FAILURE]})
    hub = MemoryHub()
    engine = Engine(program, 1, "Worker", hub.port(1), world=world)
    engine.tick(0.0)
    assert engine.node("Top/Run/Ways").plan.name == "Preferred"
    engine.tick(0.1)      # Work failed once: redo restarts it
    assert engine.stats.rules[Rule.REDO] == 1
    engine.tick(0.2)      # second failure: propagation to Preferred, which is replaced by Fallback
    assert engine.node("Top/Run/Ways").plan.name == "Fallback"
    assert engine.stats.rules[Rule.PROPAGATION] == 1 and engine.stats.rules[Rule.REPLACE] == 1
    engine.tick(0.3)
    engine.tick(0.4)      # Fallback fails likewise: both plans failed, nothing left to allocate
    assert engine.node("Top/Run/Ways") is None and engine.stats.rules[Rule.TOP_FAIL] == 0
    engine.tick(0.5)      # after the allocation patience, Top fails and the program restarts
    assert engine.stats.rules[Rule.TOP_FAIL] == 1
    assert engine.node("Top/Run/Ways").plan.name == "Preferred"
    engine.tick(0.6)
    assert engine.active_behaviours() == ["Work"]
    inits = [name for kind, name in world.log if kind == "init"]
    assert inits == ["Work", "Work", "FallbackWork", "FallbackWork", "Work"]
    assert [k for k, n in world.log].count("terminate") == 4


def _runtime_program() -> Program:
    t, top = Task("t"), Task("top")
    step = Behaviour("Step", Scripted)
    inner = Plan("Inner", (State("A", (step,)), State("B", (step,))),
                 (EntryPoint("t", t, "A", 1, None),),
                 transitions=(Transition("A", "B", flag("advance")),),
                 runtime_condition=flag("ok"))
    outer = Plan("Outer", (State("Run", (inner,)), State("Gave up", kind=StateKind.FAILURE)),
                 (EntryPoint("top", top, "Run", 1, None),))
    return Program(outer, (Role("R"),))


def test_runtime_condition_aborts_and_redo_returns_to_the_entry_state() -> None:
    world = World(flags={"ok": True, "advance": True})
    hub = MemoryHub()
    engine = Engine(_runtime_program(), 1, "R", hub.port(1), world=world)
    engine.tick(0.0)
    assert engine.states()["Outer/Run/Inner"] == "B"
    world.flags.update(ok=False, advance=False)
    engine.tick(0.1)
    # aborted in B, redone at the entry state A, aborted again there, so replaced: Outer has no
    # other plan for its state and waits for the allocation patience
    rules = engine.stats.rules
    assert (rules[Rule.PLAN_ABORT], rules[Rule.REDO], rules[Rule.REPLACE]) == (2, 1, 1)
    assert ("init", "Step") in world.log and "Outer/Run/Inner" not in engine.states()
    world.flags["ok"] = True
    for k in range(2, 5):
        engine.tick(k / 10)
    assert rules[Rule.TOP_FAIL] == 0
    engine.tick(0.5)      # Outer's allocation failure ends the program; it restarts
    assert rules[Rule.TOP_FAIL] == 1
    assert engine.states()["Outer/Run/Inner"] == "A"


def test_rule_application_limit() -> None:
    t = Task("t")
    always = Condition(lambda ctx: True)
    loop = Plan("Loop", (State("A"), State("B")), (EntryPoint("t", t, "A", 1, None),),
                transitions=(Transition("A", "B", always), Transition("B", "A", always)))
    hub = MemoryHub()
    engine = Engine(Program(loop, (Role("R"),)), 1, "R", hub.port(1),
                    config=EngineConfig(max_rule_applications=7))
    engine.tick(0.0)
    assert engine.stats.limit_hits == 1
    assert sum(engine.stats.rules.values()) == 7
    engine.tick(0.1)
    assert sum(engine.stats.rules.values()) == 14


def test_time_is_an_argument_and_runs_are_reproducible() -> None:
    def trace(seed: int) -> list:
        hub, engines, _ = soccer_team(ids=(1, 2, 3, 4), loss=0.3, seed=seed)
        out = []
        for k in range(30):
            for e in engines:
                e.tick(k * 0.1)
            hub.resend()
            out.append([(e.states(), play(e)) for e in engines])
        return out + [[p.published for p in hub.ports.values()]]

    assert trace(5) == trace(5)
    hub, engines, _ = soccer_team()
    engines[0].tick(1.0)
    with pytest.raises(ValueError, match="time went backwards"):
        engines[0].tick(0.5)


def test_agent_timeout_follows_equation_3_2_and_tasks_are_reallocated() -> None:
    hub, engines, _ = soccer_team()
    assert engines[0].config.timeout == pytest.approx(2.2)
    run(engines, hub, 0.0, 1.0)
    striker_left = [e for e in engines if e.agent_id != 2]
    t = run(striker_left, hub, 1.1, 3.1)              # 2.1 s of silence: still in the team
    assert all(play(e).get(2) == "attack" for e in striker_left)
    run(striker_left, hub, t + 0.1, t + 0.5)
    assignments = [play(e) for e in striker_left]
    assert assignments[0] == assignments[1]
    assert 2 not in assignments[0] and sorted(assignments[0].values()) == ["attack", "defend"]


def test_newcomer_joins_and_everyone_agrees() -> None:
    hub, engines, _ = soccer_team(ids=(1, 2, 3, 4), striker=4)
    run(engines[:2], hub, 0.0, 1.0)
    first = play(engines[0])
    assert first == play(engines[1]) and sorted(first.values()) == ["attack", "defend"]
    run(engines, hub, 1.1, 1.5)       # newcomers first join keeping the running assignment
    for e in engines:
        assert play(e) == {**first, 3: "defend", 4: "defend"}
    run(engines, hub, 1.6, 3.0)       # then adaptation gives the striker the attack
    for e in engines:
        assert play(e) == {1: "defend", 2: "defend", 3: "defend", 4: "attack"}


def test_role_switch_is_announced_and_adapts_the_assignment() -> None:
    hub, engines, _ = soccer_team(ids=(1, 3), striker=None)
    run(engines, hub, 0.0, 1.0)
    first = play(engines[0])
    assert first == play(engines[1]) and sorted(first.values()) == ["attack", "defend"]
    defender = next(e for e in engines if first[e.agent_id] == "defend")
    defender.switch_role("Striker", 1.05)
    run(engines, hub, 1.1, 3.0)
    for e in engines:
        assert play(e)[defender.agent_id] == "attack"
        assert sorted(play(e).values()) == ["attack", "defend"]
    assert sum(e.stats.rules[Rule.DYNAMIC_ALLOCATION] for e in engines) >= 2
    roles = [p for kind, p in hub.ports[defender.agent_id].published if kind is MessageKind.ROLE]
    assert [r.role for r in roles] == ["Defender", "Striker"]


def test_unknown_role_and_bad_arguments() -> None:
    program, _ = soccer_program()
    hub = MemoryHub()
    with pytest.raises(ValueError, match="not a role"):
        Engine(program, 1, "Goalie", hub.port(1))
    with pytest.raises(TypeError):
        Engine(program, "one", "Striker", hub.port(1))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="plan_tree_period"):
        EngineConfig(plan_tree_period=0.0)


def test_forgetting_an_agent_reallocates_at_once() -> None:
    program, _ = soccer_program(validity=30.0)          # it would persist for 30 s otherwise
    hub = MemoryHub()
    engines = [Engine(program, i, "Striker" if i == 2 else "Defender", hub.port(i), world=World())
               for i in (1, 2, 3)]
    run(engines, hub, 0.0, 1.0)
    others = [engines[0], engines[2]]
    run(others, hub, 1.05, 1.05)          # what agent 2 sent last has arrived
    for e in others:
        e.forget(2, 1.05)
    run(others, hub, 1.1, 1.3)
    for e in others:
        assert 2 not in e.team.team and 2 not in play(e)
        assert sorted(play(e).values()) == ["attack", "defend"]
        assert e.stats.forgotten == 1


def _helpers_program() -> Program:
    t, top = Task("t"), Task("top")
    waited = Condition(lambda ctx: ctx.time_in_state() >= 0.3)
    broke = Condition(lambda ctx: ctx.any_child_failed())
    both = Condition(lambda ctx: ctx.all_children_succeeded())
    inner = Plan("Inner", (State("Wait"), State("Work", (Behaviour("One", Scripted), Behaviour("Two", Scripted))),
                           State("Broken"), State("Done", kind=StateKind.SUCCESS)),
                 (EntryPoint("t", t, "Wait", 1, None),),
                 transitions=(Transition("Wait", "Work", waited), Transition("Work", "Broken", broke),
                              Transition("Work", "Done", both)))
    outer = Plan("Outer", (State("Run", (inner,)),), (EntryPoint("top", top, "Run", 1, None),))
    return Program(outer, (Role("R"),))


@pytest.mark.parametrize("outcomes, end", [
    ({"One": [Status.SUCCESS], "Two": [Status.RUNNING, Status.SUCCESS]}, "Done"),
    ({"One": [Status.SUCCESS], "Two": [Status.FAILURE]}, "Broken"),
])
def test_condition_helpers_see_time_in_state_and_children(outcomes, end: str) -> None:
    world = World(outcomes={k: list(v) for k, v in outcomes.items()})
    hub = MemoryHub()
    engine = Engine(_helpers_program(), 1, "R", hub.port(1), world=world)
    for k in range(3):
        engine.tick(k / 10)
        assert engine.states()["Outer/Run/Inner"] == "Wait"
    engine.tick(0.3)
    assert engine.states()["Outer/Run/Inner"] == "Work"
    for k in range(4, 8):
        engine.tick(k / 10)
    assert engine.states()["Outer/Run/Inner"] == end
