"""Paxos on PROViDE variables (12.5): agreement under loss, duplication and reordering."""

from __future__ import annotations

import os
import random

import pytest

from provide import LinkModel, Node, NodeConfig, SimNetwork, UniformChannel
from provide.prototypes import Paxos, PaxosState
from provide.prototypes.paxos import MAX_BALLOT
from tests.provide.conftest import Team

NAME = "/team/plan"


class DuplicatingChannel(UniformChannel):
    """Uniform loss and Laplace delay, plus a delayed duplicate of some copies: with a wide
    delay the copies of one transmission, and of consecutive ones, arrive out of order."""

    def __init__(self, loss: float, delay: float, diversity: float, duplicate: float) -> None:
        super().__init__(loss, delay, diversity)
        self.duplicate = duplicate
        self.duplicates = 0

    def transmit(self, net, sender, dest, size):
        arrivals = super().transmit(net, sender, dest, size)
        extra = []
        for receiver, when in arrivals:
            if net.rng.random() < self.duplicate:
                extra.append((receiver, when + net.rng.uniform(0.0, 4 * self.default.delay)))
        self.duplicates += len(extra)
        return arrivals + extra


def test_two_proposers_and_one_value_learned_by_all():
    team = Team(5, seed=1, config=NodeConfig(heartbeat_period=0.2))
    paxos = {a: Paxos(team[a], NAME, acceptors=team.nodes) for a in team.nodes}
    team.run(1.0)
    paxos[2].propose("north", team.now(2))
    paxos[4].propose("south", team.now(4))
    team.run(2.0)
    learned = {paxos[a].learned for a in team.nodes}
    assert len(learned) == 1 and learned <= {"north", "south"}
    assert all(paxos[a].chosen for a in team.nodes)
    late = paxos[1]
    late.propose("east", team.now(1))                      # after the choice: nothing changes
    team.run(3.0)
    assert {paxos[a].learned for a in team.nodes} == learned


def test_a_promise_travels_in_the_acknowledgement_of_the_prepare():
    team = Team(3, seed=2, diversity=0.0, config=NodeConfig(heartbeat_period=0.2))
    paxos = {a: Paxos(team[a], NAME, acceptors=team.nodes) for a in team.nodes}
    team.run(1.0)
    paxos[1].propose(7, team.now(1))
    start = team.net.now
    while not paxos[1].chosen:
        team.run(team.net.now + 0.001)
    # prepare + promises (in the acks) + accept request + accepts: two round trips of 20 ms
    assert team.net.now - start == pytest.approx(0.040, abs=0.004)
    state = PaxosState.decode(team[2].own(NAME, team.now(2)))
    assert state is not None and state.accepted_value == 7 and state.accepted_ballot == paxos[1].state.ballot
    with pytest.raises(ValueError, match="not among the acceptors"):
        Paxos(Node(9, NodeConfig()), NAME, acceptors=[1, 2, 3])


def test_states_with_ballots_beyond_the_limit_are_ignored_and_a_proposer_at_it_stands_still():
    assert PaxosState.decode([MAX_BALLOT + 1, 0, None, 0, 0, None]) is None
    assert PaxosState.decode([0, 2**64 - 1, "v", 0, 0, None]) is None
    at_limit = PaxosState.decode([MAX_BALLOT, 0, None, 0, 0, None])
    assert at_limit is not None
    team = Team(3, seed=3, config=NodeConfig(heartbeat_period=0.2))
    paxos = {a: Paxos(team[a], NAME, acceptors=team.nodes) for a in team.nodes}
    team.run(1.0)
    team.propose(3, NAME, at_limit.encode())             # acceptor 3 claims the highest promise
    team.run(1.5)
    paxos[1].propose("v", team.now(1))                   # no ballot exceeds it: no prepare
    paxos[1].poll(team.now(1) + 1.0)
    team.run(2.5)
    assert paxos[1].state.ballot == 0 and not paxos[1].chosen


SEEDS = 3 * int(os.environ.get("PROVIDE_PROPERTY_SEEDS", "20"))


def _run_paxos_scenario(seed: int) -> tuple[dict[int, list[object]], list[int], int]:
    rng = random.Random(seed)
    loss, delay = rng.uniform(0.0, 0.35), rng.uniform(0.002, 0.02)
    channel = DuplicatingChannel(loss, delay, delay * rng.uniform(0.5, 2.0), duplicate=rng.uniform(0.0, 0.3))
    net = SimNetwork(seed=seed, channel=channel)
    config = NodeConfig(heartbeat_period=0.2, seed=seed)
    agents = range(1, 6)
    paxos: dict[int, Paxos] = {}
    learned: dict[int, list[object]] = {a: [] for a in agents}
    for a in agents:
        node = Node(a, config)
        net.add(node)
        paxos[a] = Paxos(node, NAME, acceptors=agents, retry=0.3)
        paxos[a].on_learned(lambda value, a=a: learned[a].append(value))
        net.every(0.05, lambda a=a: a in net.nodes and paxos[a].poll(net.local_time(a)), start=0.5)
    for a in rng.sample(list(agents), rng.randint(2, 4)):  # competing proposers, random times
        net.at(rng.uniform(1.0, 1.2), lambda a=a: a in net.nodes and paxos[a].propose(f"v{a}", net.local_time(a)))
    if rng.random() < 0.5:                                  # a minority may crash
        victim = rng.choice(list(agents))
        net.at(rng.uniform(1.0, 2.0), lambda: net.remove(victim))
    net.run_until(4.0)
    channel.default = LinkModel(0.0, delay, delay)          # loss stops
    while net.now < 12.0 and not all(learned[a] for a in net.nodes):
        net.run_until(net.now + 0.5)
    return learned, [a for a in net.nodes if not learned[a]], channel.duplicates


def test_paxos_property_no_two_agents_learn_different_values():
    """Under random loss (0-35 %), duplication (0-30 %), reordering (Laplace delay with a
    diversity up to twice the mean) and a crash, no two agents ever learn different values,
    each learns at most once, and once loss stops every live agent learns."""
    duplicates = 0
    for seed in range(SEEDS):
        learned, never, dup = _run_paxos_scenario(seed)
        values = [v for history in learned.values() for v in history]
        assert len(set(values)) == 1, f"seed {seed}: learned {learned}"
        assert all(len(h) <= 1 for h in learned.values())
        assert not never, f"seed {seed}: agents {never} never learned"
        duplicates += dup
    assert duplicates > 20 * SEEDS
