"""ALICA over PROViDE: every message a PROViDE variable; teams over the simulated lossy medium."""

from __future__ import annotations

import random

import pytest

from provide import Acceptance, Node, NodeConfig, SimNetwork, UniformChannel

from alica import Engine, Library
from alica.messages import MessageKind
from alica.provide_port import MESSAGE_METHODS, ProvidePort
from alica_programs import World, lift_program, soccer_program


class Team:
    """Engines with PROViDE nodes on a SimNetwork, ticked at 10 Hz in virtual time."""

    def __init__(self, program, roles: dict[int, str], loss: float, seed: int, world=None) -> None:
        self.net = SimNetwork(seed=seed, channel=UniformChannel(loss=loss, delay=0.005, diversity=0.001))
        self.engines: dict[int, Engine] = {}
        self.world = world or World()
        for agent, role in sorted(roles.items()):
            node = Node(agent, NodeConfig(heartbeat_period=0.2, seed=seed))
            self.net.add(node)
            engine = Engine(program, agent, role, ProvidePort(node), world=self.world)
            self.engines[agent] = engine
            self.net.every(0.1, lambda e=engine: self._tick(e), start=0.0)

    def _tick(self, engine: Engine) -> None:
        if engine.agent_id in self.net.nodes:      # removed agents stop ticking
            engine.tick(self.net.local_time(engine.agent_id))

    def run_until(self, t: float) -> None:
        self.net.run_until(t)


def test_every_message_kind_is_a_variable_with_its_stated_methods() -> None:
    program, _ = soccer_program()
    team = Team(program, {1: "Striker", 2: "Defender"}, loss=0.0, seed=1)
    team.run_until(1.0)
    node1 = team.engines[1].port.node
    assert sorted(node1.variables("/alica")) == sorted(f"/alica/{k.value}" for k in MessageKind)
    seen = set()
    for kind, methods in MESSAGE_METHODS.items():
        proposal = node1.proposals(f"/alica/{kind.value}", team.net.local_time(1)).get(2)
        if proposal is None:
            continue      # nothing of that kind was said yet (authority, solutions)
        seen.add(kind)
        assert proposal.distribution is methods.distribution
        assert proposal.acceptance is methods.acceptance
    assert {MessageKind.PLAN_TREE, MessageKind.ROLE} <= seen
    assert team.engines[1].node("Match/Playing/Play").entry_of == {1: "attack", 2: "defend"}


def test_malformed_proposals_are_dropped_and_counted() -> None:
    program, _ = soccer_program()
    team = Team(program, {1: "Striker", 2: "Defender"}, loss=0.0, seed=2)
    rogue = Node(9, NodeConfig(heartbeat_period=0.2))
    team.net.add(rogue)
    # collection: the rogue sends only its malformed proposals (with happened-after it would
    # adopt a teammate's plan tree and republish it, a valid one, and rightly count as a member)
    for kind in MessageKind:                 # every kind, each malformed its own way
        rogue.declare(f"/alica/{kind.value}", acceptance=Acceptance.COLLECTION)
    bad = {MessageKind.PLAN_TREE: {"not": "a plan tree"}, MessageKind.ROLE: [42],
           MessageKind.SYNC_TALK: "talk", MessageKind.SYNC_READY: [None, None],
           MessageKind.AUTHORITY: {"a": 1}, MessageKind.SOLUTION: [[1.5]]}
    for kind, value in bad.items():
        team.net.at(0.5, lambda k=kind, v=value: rogue.propose(f"/alica/{k.value}", v, team.net.local_time(9)))
    team.run_until(1.5)
    for engine in team.engines.values():
        assert dict(engine.port.dropped) == {kind: 1 for kind in MessageKind}
        assert 9 not in engine.team.team
        assert engine.node("Match/Playing/Play").entry_of == {1: "attack", 2: "defend"}


@pytest.mark.parametrize("loss", [0.2, 0.5])
def test_team_allocation_is_coherent_over_the_lossy_medium(loss: float) -> None:
    program, _ = soccer_program()
    roles = {i: ("Striker" if i == 3 else "Defender") for i in range(1, 7)}
    team = Team(program, roles, loss=loss, seed=3)
    team.run_until(3.0)
    views = [e.node("Match/Playing/Play").entry_of for e in team.engines.values()]
    assert all(v == views[0] for v in views)
    assert views[0][3] == "attack" and sorted(views[0]) == [1, 2, 3, 4, 5, 6]
    actual = {a: e.states()["Match/Playing/Play"] for a, e in team.engines.items()}
    assert [a for a, s in actual.items() if s == "Attack"] == [3]


@pytest.mark.parametrize("loss", [0.3, 0.6])
@pytest.mark.parametrize("seed", range(6))
def test_synchronised_transition_all_or_none_over_provide(loss: float, seed: int) -> None:
    """Lifters whose readiness flickers, over PROViDE with loss: both lift, and together."""
    rng = random.Random(seed)
    program = lift_program(Library())
    team = Team(program, {1: "Lifter", 2: "Lifter"}, loss=loss, seed=seed)
    lifted_at: dict[int, float] = {}
    for k in range(100):
        t = k * 0.1
        for agent in (1, 2):
            if 10 <= k < 50:
                key = f"ready{agent}"
                team.world.flags[key] = rng.random() < (0.8 if team.world.flag(key) else 0.3)
            elif k >= 50:
                team.world.flags[f"ready{agent}"] = True
        team.run_until(t + 0.05)
        for agent, e in team.engines.items():
            if agent not in lifted_at and e.states().get("Rescue/Carry/Lift", "").startswith("Lift"):
                lifted_at[agent] = t
    assert sorted(lifted_at) == [1, 2], lifted_at
    assert abs(lifted_at[1] - lifted_at[2]) <= 0.5


def test_an_agent_that_vanishes_is_replaced() -> None:
    program, _ = soccer_program()
    team = Team(program, {1: "Defender", 2: "Striker", 3: "Defender"}, loss=0.1, seed=4)
    team.run_until(1.0)
    assert team.engines[1].node("Match/Playing/Play").entry_of[2] == "attack"
    team.net.remove(2)
    del team.engines[2]
    team.run_until(4.5)
    views = [e.node("Match/Playing/Play").entry_of for e in team.engines.values()]
    assert views[0] == views[1] and 2 not in views[0]
    assert sorted(views[0].values()) == ["attack", "defend"]
