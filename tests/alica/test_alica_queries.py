"""Queries: constraint collection and unfolding (3.4), solver calls, seeding (9.3), PROViDE (9.4)."""

from __future__ import annotations

import pytest

from cnsmt import CNSMT, And, Status
from provide import Node, NodeConfig, SimNetwork, UniformChannel

from alica import (Condition, Engine, EntryPoint, Negotiation, Plan, Program, Role, State, Task,
                   Transition, Variable)
from alica.context import Context
from alica.messages import MessageKind
from alica.provide_port import ProvidePort
from alica.queries import build_problem, constraint_store, unfold
from alica_memory_port import MemoryHub, run
from alica_programs import World


def _x_near_y(c):
    x, y = c.var("x"), c.var("y")
    return (x - y) * (x - y) < 0.01


def _y_is_two(c):
    return c.var("y") > 1.9


def _z_far(c):
    return c.var("z") > 5.0


def _slots_apart(c):
    """Agent variable ``slot``: every agent's slot at least 1 apart and within [0, 3]; prefer low."""
    slots = list(c.agent_vars("slot").values())
    terms = [(a - b) * (a - b) > 1.0 for i, a in enumerate(slots) for b in slots[i + 1:]]
    from cnsmt import And, sum_
    return And(*terms, *(s < 3.0 for s in slots)), sum_(10.0 - s for s in slots)


def query_program() -> Program:
    t, top = Task("t"), Task("top")
    after = Condition(lambda ctx: ctx.world.flag("go"), _z_far, ("z",))
    plan = Plan(
        "Work", (State("A"), State("B")), (EntryPoint("t", t, "A", 1, None),),
        transitions=(Transition("A", "B", after),),
        precondition=Condition(None, _y_is_two, ("y",)),
        runtime_condition=Condition(None, _x_near_y, ("x", "y")),
        variables=(Variable("x", -10, 10), Variable("y", -10, 10), Variable("z", 0, 10),
                   Variable("w", 0, 1), Variable("slot", 0, 10, agent_scope="t")))
    slots = Plan("Slots", (State("S"),), (EntryPoint("t2", Task("t2"), "S", 1, None),),
                 runtime_condition=Condition(None, _slots_apart, ("slot",)),
                 variables=(Variable("slot", 0, 10, agent_scope="t2"),))
    master = Plan("Top", (State("Run", (plan, slots)),), (EntryPoint("top", top, "Run", 1, None),))
    return Program(master, (Role("R"),))


def team(n: int = 1, world: World | None = None):
    hub = MemoryHub()
    world = world or World()
    engines = [Engine(query_program(), i, "R", hub.port(i), world=world, solver=CNSMT(seed=3))
               for i in range(1, n + 1)]
    run(engines, hub, 0.0, 0.3)
    return hub, engines, world


def ctx_of(engine: Engine, plan: str, now: float = 0.3) -> Context:
    return Context(engine, engine.node(f"Top/Run/{plan}"), now)


def test_unfolding_follows_shared_variables_and_skips_the_rest() -> None:
    _, (engine,), world = team()
    node = engine.node("Top/Run/Work")
    store = constraint_store(node)
    assert len(store) == 2                          # pre- and runtime condition; no transition yet
    chosen, wanted = unfold(store, ["x"])
    assert wanted == {"x", "y"} and len(chosen) == 2  # x brings y, y brings the precondition
    chosen, wanted = unfold(store, ["w"])
    assert chosen == [] and wanted == {"w"}
    world.flags["go"] = True
    run([engine], engine.port.hub, 0.4, 0.4)
    assert engine.states()["Top/Run/Work"] == "B"
    assert len(constraint_store(node)) == 3         # the taken transition's constraint joined
    assert unfold(constraint_store(node), ["z"])[1] == {"z"}


def test_query_solves_the_unfolded_problem() -> None:
    _, (engine,), _ = team()
    result = engine.query(ctx_of(engine, "Work"), ["x"])
    assert result.sat and result.constraints == 2
    assert set(result.values) == {"x", "y"}
    assert result.value("y") > 1.9 and abs(result.value("x") - result.value("y")) < 0.1
    assert sorted(result.assignment) == ["Top/Run/Work/x", "Top/Run/Work/y"]


def test_agent_variables_have_one_instance_per_assigned_agent() -> None:
    _, engines, _ = team(3)
    ctx = ctx_of(engines[0], "Slots")
    built = build_problem(ctx, ["slot"])
    assert sorted(built.agent_vars["slot"]) == [1, 2, 3]
    assert sorted(v.name for v in built.problem.variables) == [f"Top/Run/Slots/slot@{a}" for a in (1, 2, 3)]
    result = engines[0].query(ctx, ["slot"])
    assert result.sat
    slots = result.values["slot"]
    assert all(abs(slots[a] - slots[b]) > 1.0 for a in slots for b in slots if a < b)
    assert result.value("slot") == slots[1] and result.value("slot", agent=3) == slots[3]


def test_solutions_are_shared_and_seed_the_teammates() -> None:
    hub, engines, _ = team(2)
    result = engines[0].query(ctx_of(engines[0], "Work"), ["x"])
    run(engines, hub, 0.4, 0.5)
    published = [p for kind, p in hub.ports[1].published if kind is MessageKind.SOLUTION]
    assert published and dict(published[-1][0].values) == pytest.approx(dict(result.assignment))
    seeds = engines[1].varsync.seeds("Top/Run/Work")
    assert seeds == [pytest.approx(dict(result.assignment))]
    again = engines[1].query(ctx_of(engines[1], "Work", 0.5), ["x"])
    assert again.sat


def test_an_unshared_solution_seeds_only_its_own_agent() -> None:
    hub, engines, _ = team(2)
    result = engines[0].query(ctx_of(engines[0], "Work"), ["x"], share=False)
    run(engines, hub, 0.4, 0.5)
    assert result.sat
    assert not [p for kind, p in hub.ports[1].published if kind is MessageKind.SOLUTION]
    assert engines[1].varsync.seeds("Top/Run/Work") == []
    assert engines[0].varsync.seeds("Top/Run/Work") == [pytest.approx(dict(result.assignment))]
    shared = engines[0].query(ctx_of(engines[0], "Work", 0.5), ["x"])
    run(engines, hub, 0.6, 0.7)
    published = [p for kind, p in hub.ports[1].published if kind is MessageKind.SOLUTION]
    assert [dict(r.values) for r in published[-1]] == [pytest.approx(dict(shared.assignment))]


def test_query_errors_are_clear() -> None:
    hub = MemoryHub()
    engine = Engine(query_program(), 1, "R", hub.port(1), world=World())
    run([engine], hub, 0.0, 0.1)
    with pytest.raises(KeyError, match="plan 'Work' has no variables \\['nope'\\]"):
        engine.query(ctx_of(engine, "Work", 0.1), ["nope"])
    with pytest.raises(RuntimeError, match="needs a solver"):
        engine.query(ctx_of(engine, "Work", 0.1), ["x"])
    with pytest.raises(TypeError, match="needs a port that negotiates"):
        engine.provide_query(ctx_of(engine, "Work", 0.1), "xy", ["x"], solver=CNSMT(seed=1))


def test_provide_query_returns_only_the_negotiated_value() -> None:
    net = SimNetwork(seed=4, channel=UniformChannel(loss=0.3, delay=0.005, diversity=0.001))
    world = World()
    engines = {}
    answers: dict[int, list] = {1: [], 2: [], 3: []}
    for agent in (1, 2, 3):
        node = Node(agent, NodeConfig(heartbeat_period=0.2, seed=4))
        net.add(node)
        # different solver seeds: the agents propose different solutions at first
        engines[agent] = Engine(query_program(), agent, "R", ProvidePort(node), world=world,
                                solver=CNSMT(seed=agent))

        def tick(e=engines[agent]) -> None:
            now = net.local_time(e.agent_id)
            e.tick(now)
            node_ = e.node("Top/Run/Slots")
            if node_ is not None and len(node_.entry_of) == 3:
                answer = e.provide_query(Context(e, node_, now), "slots", ["slot"], Negotiation())
                key = "/alica/negotiation/Top/Run/Slots/slots"
                answers[e.agent_id].append((answer, e.port.decided(key, now)))

        net.every(0.1, tick, start=0.0)
    net.run_until(4.0)
    assert any(seen[0][0] is None for seen in answers.values())    # someone had to propose first
    for agent, seen in answers.items():
        for answer, decided in seen:                  # only ever the decided value, or nothing
            if answer is not None:
                assert answer.negotiated and answer.status is Status.SAT
                assert answer.assignment == pytest.approx(decided)
        assert seen[-1][0] is not None
    answers = {a: [r for r, _ in seen] for a, seen in answers.items()}
    finals = [answers[a][-1].values["slot"] for a in (1, 2, 3)]
    assert finals[0] == finals[1] == finals[2]
    slots = finals[0]
    assert all(abs(slots[a] - slots[b]) > 1.0 for a in slots for b in slots if a < b)
    key = "/alica/negotiation/Top/Run/Slots/slots"
    proposals = engines[1].port.proposals(key, net.local_time(1))
    assert sorted(proposals) == [1, 2, 3]


def _near_target(c):
    """z within 0.5 of the world's target, preferring it high; written with a parameter, or with
    the number in place when the world says so (the same problem, but a new one every time)."""
    target = c.world.target if c.world.flag("inline") else c.param("target", c.world.target)
    z = c.var("z")
    return And((z - target) * (z - target) < 0.25, z > 0.5 * c.param("half", 2.0)), z


def _twice(c):
    return c.var("z") > c.param("target", c.world.target) + c.param("target", c.world.target + 1.0)


def _param_program(condition) -> Program:
    plan = Plan("P", (State("S"),), (EntryPoint("t", Task("t"), "S", 1, None),),
                runtime_condition=Condition(None, condition, ("z",)), variables=(Variable("z", 0, 10),))
    return Program(Plan("Top", (State("Run", (plan,)),), (EntryPoint("top", Task("top"), "Run", 1, None),)),
                   (Role("R"),))


def test_parameters_give_the_answer_of_the_numbers_and_keep_the_terms_from_query_to_query() -> None:
    hub = MemoryHub()
    world = World()
    engine = Engine(_param_program(_near_target), 1, "R", hub.port(1), world=world, solver=CNSMT(seed=3, cache=False))
    run([engine], hub, 0.0, 0.3)
    ctx = Context(engine, engine.node("Top/Run/P"), 0.3)
    answers, terms = [], set()
    for target in (3.0, 7.0):
        world.target = target                                  # type: ignore[attr-defined]
        built = build_problem(ctx, ["z"])
        assert built.problem.values == {"target": target, "half": 2.0}
        terms.add(id(built.problem.constraint))
        answers.append(engine.query(ctx, ["z"], work_budget=20).value("z"))
    assert len(terms) == 1                                     # one template, two bindings
    world.flags["inline"] = True
    inline = []
    for target in (3.0, 7.0):
        world.target = target                                  # type: ignore[attr-defined]
        inline.append(engine.query(ctx, ["z"], work_budget=20).value("z"))
        assert build_problem(ctx, ["z"]).problem.parameter_names == ("half",)
    assert answers == pytest.approx(inline, abs=1e-6) and answers[1] == pytest.approx(7.5, abs=1e-2)


def test_a_parameter_means_one_value_in_a_query() -> None:
    hub = MemoryHub()
    world = World()
    world.target = 1.0                                         # type: ignore[attr-defined]
    engine = Engine(_param_program(_twice), 1, "R", hub.port(1), world=world, solver=CNSMT(seed=3))
    run([engine], hub, 0.0, 0.3)
    with pytest.raises(ValueError, match="parameter 'target' given two values in one query: 1.0 and 2.0"):
        build_problem(Context(engine, engine.node("Top/Run/P"), 0.3), ["z"])
