"""The implicit idle entry point: surplus agents idle, do nothing, and fill places that free up."""

from __future__ import annotations

import pytest

from alica import (Behaviour, Engine, EngineConfig, EntryPoint, Plan, Program, Role,
                   Rule, State, Task, Utility, WeightedSummand)
from alica_memory_port import MemoryHub, run
from alica_programs import BelievedBest, BeliefWorld, Scripted, World

DUO = "Team/Together/Duo"


def duo_program(allow_idling: bool = True) -> Program:
    """A lead (exactly one) and a follower (at most one) under a master plan for any team."""
    duo = Plan("Duo",
               states=(State("Lead", (Behaviour("Guide", Scripted),)),
                       State("Follow", (Behaviour("Trail", Scripted),))),
               entry_points=(EntryPoint("lead", Task("lead"), "Lead", 1, 1),
                             EntryPoint("follow", Task("follow"), "Follow", 0, 1)))
    master = Plan("Team", (State("Together", (duo,)),),
                  (EntryPoint("team", Task("team"), "Together", 1, None),))
    return Program(master, (Role("Walker", {"lead": 0.5, "follow": 0.5}),), allow_idling=allow_idling)


def trio(allow_idling: bool = True) -> tuple[MemoryHub, list[Engine], World]:
    hub = MemoryHub()
    world = World()
    config = EngineConfig(agent_timeout=0.5)
    engines = [Engine(duo_program(allow_idling), i, "Walker", hub.port(i), world=world, config=config)
               for i in (1, 2, 3)]
    return hub, engines, world


def test_three_agents_for_two_places_two_work_and_one_idles() -> None:
    hub, engines, world = trio()
    run(engines, hub, 0.0, 1.0)
    for e in engines:
        node = e.node(DUO)
        assert node.entry_of == {1: "lead", 2: "follow"} and node.idle == {3}
    idle = engines[2]
    node = idle.node(DUO)
    assert node.entry_point is None and node.state is None and node.children == []
    assert DUO not in idle.states() and idle.active_behaviours() == []
    assert all(entry.context != DUO for entry in idle.plan_tree(1.0))     # it claims no place
    assert engines[0].active_behaviours() == ["Guide"] and engines[1].active_behaviours() == ["Trail"]
    assert world.log.count(("init", "Guide")) == 1 and world.log.count(("init", "Trail")) == 1


@pytest.mark.parametrize("allow_idling", [True, False])
def test_without_idling_the_surplus_agent_finds_no_allocation(allow_idling: bool) -> None:
    hub, engines, _ = trio(allow_idling)
    run(engines, hub, 0.0, 1.0)
    surplus = engines[2]
    if allow_idling:
        assert surplus.node(DUO) is not None and surplus.stats.rules[Rule.TOP_FAIL] == 0
        assert surplus.stats.allocations <= 5
    else:
        # no allocation of Duo admits it: its program fails and restarts, and its teammates,
        # seeing an agent they cannot place, allocate again on every tick
        assert surplus.node(DUO) is None and surplus.stats.rules[Rule.TOP_FAIL] >= 1
        assert min(e.stats.allocations for e in engines) > 10


@pytest.mark.parametrize("leaver, place", [(1, "lead"), (2, "follow")])
def test_the_idle_agent_takes_the_place_an_agent_leaves(leaver: int, place: str) -> None:
    hub, engines, world = trio()
    run(engines, hub, 0.0, 1.0)
    staying = [e for e in engines if e.agent_id != leaver]
    run(staying, hub, 1.1, 2.5)         # the leaver stops reporting and times out of the team
    expected = {a: e for a, e in {1: "lead", 2: "follow"}.items() if a != leaver} | {3: place}
    for e in staying:
        node = e.node(DUO)
        assert node.entry_of == expected and node.idle == set()
    newcomer = engines[2]
    assert newcomer.states()[DUO] == place.capitalize()
    assert newcomer.active_behaviours() == [{"lead": "Guide", "follow": "Trail"}[place]]


def test_an_agent_joining_a_full_plan_idles_and_nobody_moves() -> None:
    hub, engines, _ = trio()
    run(engines[:2], hub, 0.0, 1.0)
    for e in engines[:2]:
        assert e.node(DUO).entry_of == {1: "lead", 2: "follow"}
    before = [e.stats.allocations for e in engines[:2]]
    run(engines, hub, 1.1, 2.0)
    for e in engines:
        node = e.node(DUO)
        assert node.entry_of == {1: "lead", 2: "follow"} and node.idle == {3}
    assert engines[2].active_behaviours() == []
    # once the newcomer is known to idle, nobody allocates again on every tick
    during = [e.stats.allocations for e in engines[:2]]
    run(engines, hub, 2.1, 3.0)
    assert [e.stats.allocations for e in engines[:2]] == during and during != before


def test_a_better_newcomer_takes_a_place_and_the_agent_it_displaces_idles() -> None:
    duo = duo_program().master.states[0].children[0]
    master = Plan("Team", (State("Together", (duo,)),),
                  (EntryPoint("team", Task("team"), "Together", 1, None),))
    program = Program(master, (Role("Walker", {"lead": 0.5, "follow": 0.5}),
                               Role("Leader", {"lead": 1.0, "follow": 0.1})))
    hub = MemoryHub()
    world = World()
    engines = [Engine(program, i, "Leader" if i == 3 else "Walker", hub.port(i), world=world)
               for i in (1, 2, 3)]
    run(engines[:2], hub, 0.0, 0.5)
    run(engines, hub, 0.6, 3.0)
    # (1.0 + 0.5) / 3 beats (0.5 + 0.5) / 3 by more than the threshold: 3 leads, 2 steps aside
    for e in engines:
        node = e.node(DUO)
        assert node.entry_of == {1: "follow", 3: "lead"} and node.idle == {2}
    displaced = engines[1]
    assert displaced.node(DUO).state is None and DUO not in displaced.states()
    assert displaced.active_behaviours() == [] and ("terminate", "Trail") in world.log


@pytest.mark.parametrize("loss, seed", [(0.0, 0)] + [(0.3, seed) for seed in range(6)])
def test_an_authority_that_idles_an_agent_is_obeyed(loss: float, seed: int) -> None:
    """Each agent believes itself the best lead; the authority (agent 1) resolves the conflict
    with an assignment that leaves agent 3 out: agent 3 idles, by obeying the claim, and its
    teammates do not take its stale claims to a place for an over-full assignment."""
    duo = duo_program().master.states[0].children[0]
    duo = Plan(duo.name, duo.states, duo.entry_points,
               utility=Utility(0.4, (WeightedSummand(0.6, BelievedBest("lead")),)))
    master = Plan("Team", (State("Together", (duo,)),),
                  (EntryPoint("team", Task("team"), "Together", 1, None),))
    program = Program(master, (Role("Walker", {"lead": 0.5, "follow": 0.5}),))
    hub = MemoryHub(seed=seed, loss=loss)
    config = EngineConfig(adaptation_period=0.3)
    engines = [Engine(program, i, "Walker", hub.port(i), world=BeliefWorld(best=i), config=config)
               for i in (1, 2, 3)]
    run(engines, hub, 0.0, 2.0)
    assert sum(e.stats.conflicts for e in engines) >= 1
    for e in engines:
        node = e.node(DUO)
        assert node.entry_of == {1: "lead", 2: "follow"} and node.idle == {3}
    assert [e.states().get(DUO) for e in engines] == ["Lead", "Follow", None]
    assert engines[0].stats.authority_overrides == 0
    assert all(e.stats.authority_overrides >= 1 for e in engines[1:])
    assert all(e.stats.rules[Rule.PLAN_ABORT] == 0 for e in engines)


def test_agents_idle_in_the_master_plan_too() -> None:
    master = Plan("Pair", (State("Walk", (Behaviour("Stroll", Scripted),)),),
                  (EntryPoint("walker", Task("walker"), "Walk", 1, 2),))
    program = Program(master, (Role("Walker"),))
    hub = MemoryHub()
    config = EngineConfig(agent_timeout=0.5)
    engines = [Engine(program, i, "Walker", hub.port(i), world=World(), config=config)
               for i in (1, 2, 3, 4)]
    run(engines[:3], hub, 0.0, 1.0)
    idle = engines[2]
    root = idle.root
    assert root.entry_point is None and root.idle == {3} and idle.states() == {}
    run(engines, hub, 1.1, 2.0)         # a fourth joins: the idle root stays as it is
    assert idle.root is root and root.idle == {3, 4}
    run(engines[1:], hub, 2.1, 3.5)     # the first leaves: the lowest idle id takes its place
    assert root.entry_of == {2: "walker", 3: "walker"} and root.idle == {4}
    assert idle.states() == {"Pair": "Walk"} and idle.active_behaviours() == ["Stroll"]
