"""Paxos on PROViDE variables (12.5): agreement under loss, duplication and reordering."""

from __future__ import annotations

import os
import random

import pytest

from provide import Acceptance, Distribution, LinkModel, Node, NodeConfig, Proposal, SimNetwork
from provide.faults import FaultChannel
from provide.prototypes import AcceptorRecord, FileAcceptorStore, MemoryAcceptorStore, Paxos, PaxosState
from provide.prototypes.paxos import MAX_BALLOT
from provide.wire import Ack, Codec, Command
from tests.provide.conftest import Team

NAME = "/team/plan"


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
    channel = FaultChannel(loss, delay, delay * rng.uniform(0.5, 2.0), duplicate=rng.uniform(0.0, 0.3))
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


# ---------------------------------------------------------------------------------- restarts

def _acceptor_crash_scenario(durable: bool) -> dict[int, object]:
    """Acceptors 1-3. Proposer 1 gets "x" accepted by itself and 3 while 2 hears neither; 3
    crashes and restarts; then 1 is cut off and proposer 2 asks for "y" with 2 and 3 as its
    majority. Returns what each agent learned."""
    team = Team(3, seed=7, config=NodeConfig(heartbeat_period=0.2))
    channel = team.net.channel
    stores = {a: MemoryAcceptorStore() for a in team.nodes}
    paxos = {a: Paxos(team[a], NAME, acceptors=team.nodes, store=stores[a] if durable else None)
             for a in team.nodes}
    learned: dict[int, object] = {}
    for a in team.nodes:
        paxos[a].on_learned(lambda v, a=a: learned.setdefault(a, v))
    team.run(1.0)
    for b in (1, 3):
        channel.set_link(2, b, LinkModel(1.0))           # 2 hears nothing of the first round
    paxos[1].propose("x", team.now(1))
    team.run(1.5)
    assert learned == {1: "x", 3: "x"}
    clock = team.net.clocks[3]
    team.net.remove(3)                                   # 3 crashes ...
    node = Node(3, team.config, now=clock.local(team.net.now), incarnation=2)
    team.net.add(node, clock=clock)                      # ... and restarts with its memory gone
    team.nodes[3] = node
    paxos[3] = Paxos(node, NAME, acceptors=[1, 2, 3], store=stores[3] if durable else None)
    paxos[3].on_learned(lambda v: learned.setdefault(30, v))
    channel.set_link(2, 3, channel.default)
    channel.set_link(1, 3, LinkModel(1.0))               # now 1 is the one cut off
    team.run(2.5)
    paxos[2].propose("y", team.now(2))
    for t in (3.0, 3.5, 4.0, 4.5, 5.0):
        team.run(t)
        for a in team.net.nodes:
            paxos[a].poll(team.now(a))
    return learned


def test_a_restarted_acceptor_without_its_record_lets_two_values_be_chosen():
    learned = _acceptor_crash_scenario(durable=False)
    assert learned[1] == "x" and learned[2] == "y"       # the violation the store prevents


def test_a_restarted_acceptor_keeps_its_promises_and_acceptances_from_its_store():
    learned = _acceptor_crash_scenario(durable=True)
    assert set(learned.values()) == {"x"} and {2, 30} <= set(learned)


def test_the_record_is_durable_before_the_promise_leaves():
    node = Node(1, NodeConfig())

    class Checking(MemoryAcceptorStore):
        def save(self, record):
            # nothing carrying the new record may have been queued yet
            queued = [Codec().decode(o.data) for o in node.take_outgoing()]
            carried = [PaxosState.decode(m.proposal.value) for m in queued
                       if getattr(m, "proposal", None) is not None]
            assert all(s is None or s.promised < record.promised for s in carried)
            super().save(record)

    store = Checking()
    Paxos(node, NAME, acceptors=[1, 5, 6], store=store)
    prepare = PaxosState(ballot=(3 << 16) | 5, phase=1).encode()
    p = Proposal(5, prepare, 9, 0.0, None, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION)
    codec = Codec()
    node.receive(codec.encode(Command(5, codec.message_id(10, 5), NAME, p, (), False)), 1.0)
    assert store.record is not None and store.record.promised == (3 << 16) | 5 and store.saves == 1
    answers = [codec.decode(o.data) for o in node.take_outgoing()]
    acks = [m for m in answers if isinstance(m, Ack) and m.origin == 5]
    assert acks and PaxosState.decode(acks[0].proposal.value).promised == (3 << 16) | 5


def test_file_store_round_trips_atomically_and_refuses_a_corrupt_record(tmp_path):
    path = tmp_path / "paxos" / "acceptor-3.state"
    store = FileAcceptorStore(path)
    assert store.load() is None
    store.save(AcceptorRecord(70, 65, {"plan": [1, "b"]}))
    assert FileAcceptorStore(path).load() == AcceptorRecord(70, 65, {"plan": [1, "b"]})
    assert sorted(p.name for p in path.parent.iterdir()) == ["acceptor-3.state"]
    restored = Paxos(Node(3, NodeConfig()), NAME, acceptors=[1, 2, 3], store=FileAcceptorStore(path))
    assert (restored.state.promised, restored.state.accepted_value) == (70, {"plan": [1, "b"]})
    path.write_bytes(b"\x93garbage")
    with pytest.raises(ValueError, match="acceptor-3.state is not an acceptor record"):
        FileAcceptorStore(path).load()


def test_a_learner_that_missed_the_majority_runs_a_round_to_learn():
    """A restarted agent sees only the acceptors' current states; after later rounds re-accepted
    the chosen value under different ballots, no ballot may have a majority any more, and it
    never learned (fault seed 505 with four crashes). Polling, it now runs a round itself: the
    promises carry the accepted value, which it re-proposes and learns."""
    from provide.faults import Faults, run
    outcome = run("paxos", 505, Faults(max_loss=0.8, restarts=4))
    assert not outcome.violations and outcome.live_after is not None
    node = Node(1, NodeConfig())
    learner = Paxos(node, NAME, acceptors=[1, 2, 3])
    learner.poll(1.0)
    assert learner.state.phase == 0 and not learner.chosen    # nothing accepted: no round
