"""Agents that crash and restart: incarnations on the wire, a new run believed once it persists,
the old run's support then dropped at once, the newcomer re-synchronised by engagement (7.5.4),
packets of older runs and single packets of other runs dropped and counted."""

from __future__ import annotations

import pytest

from provide import (Acceptance, AgentJoined, AgentLeft, Change, ChangeCause, Decision, Distribution,
                     LeaveReason, MsgType, Node, NodeConfig, Proposal)
from provide.incarnation import Incarnations, Seen, at_start
from provide.wire import Ack, Codec, Command, Heartbeat, Read

from .conftest import Team

NAME = "/team/x"
CONFIG = NodeConfig(heartbeat_period=0.2)
#: How long a new run must keep sending before it is believed (four heartbeat periods).
PERSISTENCE = CONFIG.persistence
codec = Codec()


def command_of_5(incarnation: int, lamport: int, value: str) -> bytes:
    """A command of agent 5's run ``incarnation``."""
    p = Proposal(5, value, lamport, 0.0, None, Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER)
    return codec.encode(Command(5, codec.message_id(lamport + 1, 5), NAME, p, (), False, incarnation))


def restart(team: Team, agent: int, incarnation: int) -> Node:
    """Replace ``agent`` by a fresh node (same id, nothing remembered) with ``incarnation``."""
    clock = team.net.clocks[agent]
    team.net.remove(agent)
    node = Node(agent, team.config, now=clock.local(team.net.now), incarnation=incarnation)
    node.declare(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    team.net.add(node, clock=clock)
    team.nodes[agent] = node
    return node


def test_a_restart_is_believed_once_it_persists_its_old_support_dropped_and_the_newcomer_resynchronised():
    team = Team(3, config=CONFIG, seed=3)
    team.declare_all(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    team.run(1.0)
    team.propose(1, NAME, "a")
    team.run(2.0)
    assert [team.decide(a, NAME) for a in (1, 2, 3)] == ["a"] * 3
    events, changes = [], []
    team[1].add_listener(events.append)
    team[1].subscribe(NAME, changes.append, agent=3)
    restart(team, 3, incarnation=2)
    restarted = team.net.now
    while not changes and team.net.now < 3.0:            # the new run's first packet at node 1
        team.run(team.net.now + 0.0005)
    voided = team.net.now
    assert voided - restarted < 2 * CONFIG.heartbeat_period
    # agent 3's old support is void at once, and 3 out of the team until its new run persists
    assert [(type(e), e.agent, e.reason) for e in events] == [(AgentLeft, 3, LeaveReason.RESTARTED)]
    assert changes[0].cause is ChangeCause.RESTARTED and changes[0].new is None
    assert changes[0].old.value == "a"
    assert 3 not in team[1].team(team.now(1)) and 3 not in team.values(1, NAME)
    while len(events) < 2 and team.net.now < 4.0:        # until node 1 believes the new run
        team.run(team.net.now + 0.0005)
    assert PERSISTENCE <= team.net.now - voided < PERSISTENCE + 2 * CONFIG.heartbeat_period
    assert (type(events[1]), events[1].agent) == (AgentJoined, 3)
    assert team[1].stats.filtered["new-incarnation"] >= 4          # its first packets, held off
    team.run(team.net.now + 0.1)                          # engagement: 1 and 2 re-send to 3
    assert [team.decide(a, NAME) for a in (1, 2, 3)] == ["a"] * 3
    assert team.values(3, NAME) == {1: "a", 2: "a", 3: "a"}


def test_without_incarnations_a_restarted_agent_would_stay_empty():
    """The same restart with the incarnation unchanged (what a peer saw before incarnations):
    nobody drops anything, nobody re-sends, and the newcomer's store stays empty."""
    team = Team(3, config=CONFIG, seed=3)
    team.declare_all(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    team.run(1.0)
    team.propose(1, NAME, "a")
    team.run(2.0)
    restart(team, 3, incarnation=1)
    team.run(4.0)
    assert team.values(3, NAME) == {}
    assert team.decide(1, NAME) == "a"                    # still counting 3's old support


def test_packets_of_an_older_run_are_dropped_and_counted():
    node = Node(1, CONFIG)
    node.declare(NAME, Distribution.MONOTONIC_UPDATES)

    node.receive(command_of_5(7, 40, "old run"), 1.0)
    for t in (1.1, 1.5):                                  # restarted: its Lamport clock is low again
        node.receive(command_of_5(8, 2, "new run"), t)
        assert 5 not in node.proposals(NAME, t)           # the old run void, the new not believed
    node.receive(command_of_5(8, 2, "new run"), 1.15 + PERSISTENCE)
    assert node.proposals(NAME, 2.0)[5].value == "new run"
    node.receive(command_of_5(7, 41, "late packet of the old run"), 2.0)
    assert node.proposals(NAME, 2.0)[5].value == "new run"
    assert node.stats.filtered["old-incarnation"] == 1 and node.stats.filtered["new-incarnation"] == 2
    acks = [o for o in node.take_outgoing() if o.kind is MsgType.ACK]
    assert len(acks) == 2                                 # only packets of believed runs are answered


def test_one_packet_of_another_run_never_locks_the_real_run_out():
    """A corrupted or forged incarnation is a spike: it voids the sender's word here until the
    real run's next packet, which is taken as before and engaged like a newcomer's, and the
    other run must persist afresh to be believed."""
    node = Node(1, CONFIG)
    node.declare(NAME, Distribution.MONOTONIC_UPDATES)

    node.receive(command_of_5(7, 40, "real"), 1.0)
    for t, incarnation in ((1.1, 2**62), (1.3, 9), (1.7, 8)):
        node.receive(command_of_5(incarnation, 1, "forged"), t)
        node.receive(command_of_5(7, int(t * 100), "real"), t + 0.05)   # the real run goes on
    assert node.proposals(NAME, 1.8)[5].value == "real"
    assert node.team(1.8) == {1, 5} and node.stats.filtered["new-incarnation"] == 3
    for t in (2.0, 2.5, 3.0):                              # one run, interrupted by the real one:
        node.receive(command_of_5(9, 1, "forged"), t)           # every spike starts afresh
        node.receive(command_of_5(7, int(t * 100), "real"), t + 0.05)
    assert node.proposals(NAME, 3.1)[5].value == "real"
    assert not [c for c in node.stats.filtered if c == "old-incarnation"]


def test_a_restarted_requester_is_served_again_from_request_number_one():
    node = Node(1, CONFIG)
    node.declare("/robot/goal", Distribution.LOCAL)
    node.propose("/robot/goal", 42, 0.5)
    node.receive(codec.encode(Read(5, codec.message_id(90, 5), 30, "/robot/goal", 1)), 1.0)
    for lamport, t in enumerate((1.1, 1.5, 1.15 + PERSISTENCE), start=3):   # resent until believed
        node.receive(codec.encode(Read(5, codec.message_id(lamport, 5), 1, "/robot/goal", 2)), t)
    responses = [o for o in node.take_outgoing() if o.kind is MsgType.RESPONSE]
    assert len(responses) == 2 and node.stats.filtered["outpaced"] == 0


def test_a_lower_incarnation_is_a_restart_only_once_the_old_run_has_left_the_team():
    """A restarted agent whose clock went back (no state directory) gets a lower incarnation:
    while its old run is still in the team estimate its packets are taken for late ones; once
    the old run has timed out it is a restart like any other, believed once it persists, and a
    late packet of the old run is then a spike."""
    node = Node(1, CONFIG)
    joined: list[int] = []
    node.add_listener(lambda e: joined.append(e.agent) if isinstance(e, AgentJoined) else None)

    def heartbeat(seq: int, incarnation: int, t: float) -> bytes:
        return codec.encode(Heartbeat(5, seq, 0.2, t, incarnation=incarnation))

    node.receive(heartbeat(1, 1000, 0.0), 0.0)
    node.receive(heartbeat(1, 999, 0.1), 0.1)
    assert node.stats.filtered["old-incarnation"] == 1 and node.team(0.1) == {1, 5}
    node.wake(2.0)                                        # the old run missed its heartbeats
    assert node.team(2.0) == {1}
    for seq, t in enumerate((2.0, 2.4, 2.05 + PERSISTENCE), start=2):
        node.receive(heartbeat(seq, 999, t), t)
    assert node.team(2.8) == {1, 5} and joined == [5, 5]
    node.receive(heartbeat(9, 1000, 2.9), 2.9)            # a very late packet of the old run:
    assert node.stats.filtered["new-incarnation"] == 3 and node.team(2.9) == {1}      # a suspect
    node.receive(heartbeat(5, 999, 3.0), 3.0)             # that locks nobody out
    assert node.team(3.0) == {1, 5} and joined == [5, 5, 5]


def test_incarnations_classify_by_order_presence_and_persistence():
    seen = Incarnations(persistence=1.0)
    assert seen.classify(3, 10, present=False, now=0.0) is Seen.CURRENT and seen.of(3) == 10
    assert seen.classify(3, 10, present=True, now=0.1) is Seen.CURRENT
    assert seen.classify(3, 9, present=True, now=0.2) is Seen.STALE
    assert seen.classify(3, 11, present=True, now=0.3) is Seen.SUSPECT
    assert seen.classify(3, 11, present=True, now=1.2) is Seen.PENDING
    assert seen.classify(3, 11, present=True, now=1.3) is Seen.RESTARTED and seen.of(3) == 11
    assert seen.classify(3, 5, present=True, now=1.4) is Seen.STALE
    assert seen.classify(3, 5, present=False, now=1.5) is Seen.SUSPECT     # clock went back
    assert seen.classify(3, 5, present=False, now=2.6) is Seen.SUSPECT     # a pause: afresh
    assert seen.classify(3, 11, present=False, now=2.7) is Seen.CURRENT    # the known run ends it
    assert seen.classify(3, 5, present=False, now=2.8) is Seen.SUSPECT
    assert seen.classify(3, 6, present=False, now=3.5) is Seen.SUSPECT     # another run: afresh
    assert seen.classify(3, 6, present=False, now=4.5) is Seen.RESTARTED and seen.of(3) == 6
    assert seen.of(4) is None


def test_incarnations_at_start_grow_with_a_state_directory_even_if_the_clock_goes_back(tmp_path):
    clock = iter([5_000, 4_000, 9_000]).__next__
    assert at_start(2, clock=lambda: 77) == 77                       # no directory: the clock
    first = at_start(2, tmp_path, clock)
    second = at_start(2, tmp_path, clock)                           # the clock went back
    third = at_start(2, tmp_path, clock)
    assert (first, second, third) == (5_000, 5_001, 9_000)
    assert (tmp_path / "agent-2.incarnation").read_text() == "9000\n"
    assert [p.name for p in tmp_path.iterdir()] == ["agent-2.incarnation"]      # no temp files left
    (tmp_path / "agent-3.incarnation").write_text("garbage")
    with pytest.raises(ValueError, match="agent-3.incarnation.*not an incarnation"):
        at_start(3, tmp_path)


def test_bad_incarnations_are_refused():
    with pytest.raises(ValueError, match="incarnation 0 outside"):
        Node(1, CONFIG, incarnation=0)
    with pytest.raises(ValueError, match="incarnation 2.5 outside"):
        Node(1, CONFIG, incarnation=2.5)                             # type: ignore[arg-type]


def test_engagement_updates_an_agent_whose_proposal_differs_whatever_the_lamport_times():
    """Condition 7.38 skipped an agent whose proposal was not older than ours. After restarts
    Lamport times tie or cross (a restarted agent counts from zero), and two agents each holding
    a stale replica of the other both skipped: a unanimous decision waited forever (11 of 300
    election fault runs never converged). Only 7.39 decides now; the agent's acknowledgement
    carries its own proposal, so the exchange renews both replicas."""
    node = Node(1, CONFIG)
    node.declare(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION, Decision.UNANIMOUS)
    node.propose(NAME, "a", 0.0)                                   # Lamport time 1
    node.take_outgoing()
    p = Proposal(5, "b", 1, 0.0, None, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION)
    node.receive(codec.encode(Command(5, codec.message_id(1, 5), NAME, p, (), False)), 0.1)
    updates = [codec.decode(o.data) for o in node.take_outgoing() if o.kind is MsgType.COMMAND]
    assert [(u.update, u.proposal.value) for u in updates] == [(True, "a")]
    same = Proposal(6, "a", 9, 0.0, None, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION)
    node.receive(codec.encode(Command(6, codec.message_id(9, 6), NAME, same, (), False)), 0.2)
    # the same value, but under collection 6 holds its own "a", not ours: 7.39 does not skip it
    # (test_protocol.py's collection test; 7.39 itself: test_no_update_when_the_replica_...)
    updates = [codec.decode(o.data) for o in node.take_outgoing() if o.kind is MsgType.COMMAND]
    assert [(u.update, u.proposal.agent, u.proposal.value) for u in updates] == [(True, 1, "a")]


def test_an_election_with_restarts_converges_where_7_38_left_it_stuck():
    from provide.faults import Faults, run
    assert run("election", 2, Faults(max_loss=0.8)).live_after is not None


def test_restart_changes_reach_subscribers_with_their_cause(team_of):
    team = team_of(2, config=CONFIG)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES)
    team.run(1.0)
    team.propose(2, NAME, 5)
    team.run(1.5)
    seen: list[Change] = []
    team[1].subscribe(NAME, seen.append)
    restart(team, 2, incarnation=9)
    team.run(2.0 + PERSISTENCE)
    assert [c.cause for c in seen][:1] == [ChangeCause.RESTARTED]
    assert all(c.agent == 2 for c in seen)



def test_an_adoption_caused_by_an_engagement_update_reaches_the_agents_its_answer_did_not():
    """The acknowledgement of an engagement update goes to its sender only. When the update makes
    the receiver adopt at level 3, the other agents in range must learn the adopted proposal too
    (else one holding an older replica of it waits for it forever: 3 of 300 election fault runs
    with four crashes never converged): the adoption is distributed to all, as one no answer
    carried. (Unicast updates to each agent instead stormed: every agent they made adopt sent
    its own to all the others, 286,000 messages per vehicle on cross2 with provide-mutex.)"""
    node = Node(1, CONFIG)
    node.declare(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    node.receive(codec.encode(Heartbeat(6, 1, 0.2, 0.0)), 0.0)      # a third agent in range
    p = Proposal(5, "a", 50, 0.0, None, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER)
    node.receive(codec.encode(Command(5, codec.message_id(51, 5), NAME, p, (), True)), 0.1)
    assert node.own(NAME, 0.1) == "a"
    first = node.take_outgoing()
    assert [(o.kind, o.dest) for o in first if o.kind is not MsgType.HEARTBEAT] == [(MsgType.ACK, 5)]
    node.wake(0.5)
    commands = [(o.dest, codec.decode(o.data)) for o in node.take_outgoing() if o.kind is MsgType.COMMAND]
    assert [(dest, m.update, m.proposal.value) for dest, m in commands] == [(None, False, "a")]


def test_a_restarted_agent_first_heard_answering_another_is_engaged_even_if_its_value_agrees():
    """A restarted agent first heard through its acknowledgement of someone else's command,
    carrying our value, has not got our proposal: 7.39 must not skip it. Without the update its
    unanimous decision waited for our replica forever (fault seed 527 with four crashes). An
    agent heard for the first time is still judged by 7.39, as in the dissertation (vehicles
    are first heard through their answers all the time)."""
    node = Node(1, CONFIG)
    node.declare(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    node.propose(NAME, "a", 0.0)
    node.take_outgoing()

    def ack_from_5(incarnation: int, lamport: int) -> bytes:
        p = Proposal(5, "a", lamport, 0.0, None, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER)
        return codec.encode(Ack(5, codec.message_id(lamport + 1, 5), NAME, 7, codec.message_id(20, 7),
                                p, (), True, incarnation))

    node.receive(ack_from_5(1, 30), 0.1)                    # first heard: 7.39 skips it
    assert not [o for o in node.take_outgoing() if o.kind is MsgType.COMMAND]
    for t in (0.2, 0.6, 0.25 + PERSISTENCE):                 # restarted: it is engaged once
        node.receive(ack_from_5(2, 3), t)                    # its new run is believed
    updates = [(o.dest, codec.decode(o.data)) for o in node.take_outgoing() if o.kind is MsgType.COMMAND]
    assert [(dest, m.update, m.proposal.value) for dest, m in updates] == [(5, True, "a")]


def test_the_restarted_election_of_fault_seed_527_converges():
    from provide.faults import Faults, run
    assert run("election", 527, Faults(max_loss=0.8, restarts=4)).live_after is not None


@pytest.mark.parametrize(("prototype", "seed"), [("mutex", 324), ("election", 386), ("election", 471)])
def test_no_old_run_counts_while_its_restart_is_not_believed_yet(prototype, seed):
    """Fault runs with four crashes that had two holders or two winners: peers counted a
    restarted agent's old vote or lock support until its new run was believed (324, 386), or,
    once they had voided it, stopped waiting for it when it dropped out of their memory while
    its new run was still not believed (471). The first packet of a new run voids the old one,
    and an agent whose new run is heard counts as recent."""
    from provide.faults import Faults, run
    assert not run(prototype, seed, Faults(max_loss=0.8, restarts=4)).violations
