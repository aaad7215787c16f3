"""The distribution protocol end to end on the simulated medium (7.3.2, 8.3)."""

from __future__ import annotations

import pytest

from provide import (EMPTY, Acceptance, AgentLeft, ChangeCause, Decision, Distributed,
                     Distribution, LeaveReason, MsgType, NodeConfig, Ordering, Proposal, priority)
from provide.sim import LinkModel
from provide.wire import Ack, Codec, Command

NAME = "/team/x"
EXACT = dict(diversity=0.0)          # constant delay: no spurious resends at zero loss


def sent(team, kind: MsgType) -> tuple[int, int]:
    """(messages, bytes) of one type sent by the whole team."""
    return (sum(c.sent[kind] for c in team.net.counters.values()),
            sum(c.sent_bytes[kind] for c in team.net.counters.values()))


def distributions(node) -> list[Distributed]:
    events: list[Distributed] = []
    node.add_listener(lambda e: events.append(e) if isinstance(e, Distributed) else None)
    return events


@pytest.mark.parametrize("n", [2, 3, 5])
def test_monotonic_updates_costs_eq_11_2_at_zero_loss(team_of, n):
    team = team_of(n, **EXACT)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES)
    team.run(2.0)
    team.propose(1, NAME, EMPTY)
    team.run(3.0)
    commands, _ = sent(team, MsgType.COMMAND)
    acks, _ = sent(team, MsgType.ACK)
    assert (commands, acks, sent(team, MsgType.SHORT_ACK)[0]) == (1, n - 1, 0)
    for a in team.nodes:
        assert team.values(a, NAME) == {b: EMPTY for b in team.nodes}


@pytest.mark.parametrize("n", [2, 3, 5])
def test_monotonic_accepts_costs_eq_11_1_at_zero_loss(team_of, n):
    team = team_of(n, **EXACT)
    team.declare_all(NAME, Distribution.MONOTONIC_ACCEPTS)
    team.run(2.0)
    team.propose(1, NAME, EMPTY)
    team.run(3.0)
    counts = tuple(sent(team, k)[0] for k in (MsgType.COMMAND, MsgType.ACK, MsgType.SHORT_ACK))
    assert counts == (1, n - 1, (n - 1) ** 2)


def test_fire_and_forget_sends_one_command_whatever_the_loss(team_of):
    team = team_of(4, loss=0.5)
    team.declare_all(NAME, Distribution.FIRE_AND_FORGET)
    team.run(2.0)
    team.propose(1, NAME, 5)
    team.run(4.0)
    assert sent(team, MsgType.COMMAND)[0] == 1
    assert sent(team, MsgType.ACK)[0] == 0


@pytest.mark.parametrize("distribution", [Distribution.MONOTONIC_UPDATES, Distribution.MONOTONIC_ACCEPTS])
def test_acknowledged_levels_replicate_to_everyone_under_loss(team_of, distribution):
    team = team_of(4, loss=0.3, seed=5)
    team.declare_all(NAME, distribution, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    done = distributions(team[1])
    team.run(3.0)
    team.propose(1, NAME, "go")
    team.run(6.0)
    assert len(done) == 1 and done[0].success and done[0].acknowledged == {2, 3, 4}
    for a in team.nodes:
        assert team[a].own(NAME, team.now(a)) == "go"
    assert team.decide(1, NAME) == "go"
    assert sent(team, MsgType.COMMAND)[0] > 1          # loss made it resend


def test_retry_limit_takes_a_silent_agent_out_of_the_team(team_of):
    config = NodeConfig(heartbeat_period=5.0, retries=4)
    team = team_of(3, config=config)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES)
    done = distributions(team[1])
    left: list[AgentLeft] = []
    team[1].add_listener(lambda e: left.append(e) if isinstance(e, AgentLeft) else None)
    team.run(12.0)
    assert team[1].team(team.now(1)) == {1, 2, 3}
    team.net.remove(3)                                 # crashes silently
    team.propose(1, NAME, 1)
    team.run(13.0)
    assert done[0].failed == {3} and done[0].acknowledged == {2} and not done[0].success
    assert [(e.agent, e.reason) for e in left] == [(3, LeaveReason.RETRIES)]
    assert 3 not in team[1].team(team.now(1))
    assert sent(team, MsgType.COMMAND)[0] == 1 + config.retries


def test_duplicates_outpaced_and_retransmissions(team_of):
    team = team_of(1)
    node = team[1]
    node.declare(NAME, Distribution.MONOTONIC_UPDATES)
    codec = Codec()

    def command(lamport: int, msg_lamport: int, value) -> bytes:
        p = Proposal(5, value, lamport, 0.0, None, Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER)
        return codec.encode(Command(5, codec.message_id(msg_lamport, 5), NAME, p, (), False))

    def acks() -> int:
        return sum(1 for o in node.take_outgoing() if o.kind is MsgType.ACK)

    node.receive(command(10, 11, "new"), 1.0)
    assert acks() == 1 and team.values(1, NAME)[5] == "new"
    node.receive(command(10, 11, "new"), 1.1)          # network duplicate: same id
    assert acks() == 0 and node.stats.filtered["duplicate"] == 1
    node.receive(command(10, 12, "new"), 1.2)          # resend: same proposal, new id
    assert acks() == 1
    node.receive(command(8, 9, "old"), 1.3)            # overtaken by the newer one: answered
    assert acks() == 1 and node.stats.filtered["outpaced"] == 1   # once, never stored
    assert team.values(1, NAME)[5] == "new"
    assert node.lamport >= 12


def test_conflicting_proposals_converge_to_one_favourite(team_of):
    """Everyone proposes at once, under loss; happened-after resolves it (7.4)."""
    team = team_of(4, loss=0.2, seed=9)
    team.declare_all(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    team.run(3.0)
    for a in team.nodes:
        team.propose(a, NAME, f"from {a}")
    team.run(10.0)
    decided = {team.decide(a, NAME) for a in team.nodes}
    assert len(decided) == 1 and EMPTY not in decided


def test_priority_acceptance_converges_to_the_highest_priority(team_of):
    team = team_of(3, seed=2)
    order = priority({1: 1.0, 2: 3.0, 3: 2.0})
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, order, Decision.OWN_PROPOSAL)
    team.run(2.0)
    team.propose(3, NAME, "three")
    team.run(2.5)
    team.propose(2, NAME, "two")
    team.run(3.0)
    team.propose(1, NAME, "one")                       # lowest priority: replaced at once
    team.run(4.0)
    assert [team.decide(a, NAME) for a in team.nodes] == ["two", "two", "two"]


def test_subscription_runs_before_the_ack_and_its_proposal_travels_in_it(team_of):
    team = team_of(2, **EXACT)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION)
    seen_by_1: list = []
    team[1].subscribe(NAME, lambda c: seen_by_1.append(c.new.value), agent=2)

    def answer(change):
        if change.agent == 1 and change.cause is ChangeCause.REMOTE:
            team[2].propose(NAME, change.new.value + 1, team.now(2))

    team[2].subscribe(NAME, answer)
    team.run(2.0)
    team.propose(1, NAME, 41)
    team.run(3.0)
    assert seen_by_1[0] == 42                          # the very first ack already carried it
    assert team.values(1, NAME) == {1: 41, 2: 42}


def test_acceptance_runs_on_every_store_change(team_of):
    team = team_of(3)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES)
    changes = []
    team[3].subscribe(NAME, lambda c: changes.append((c.agent, c.cause)))
    team.run(2.0)
    team.propose(1, NAME, "a")
    team.run(2.5)
    team.propose(2, NAME, "b")
    team.run(3.0)
    assert (3, ChangeCause.ACCEPTED) in changes
    assert [team[a].own(NAME, team.now(a)) for a in team.nodes] == ["b", "b", "b"]


def test_vanished_agents_keep_their_proposals_until_validity(team_of):
    team = team_of(2)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION)
    team.run(2.0)
    until = team[2].sync_time(team.now(2)) + 4.0
    team.propose(2, NAME, "mine", validity=until)
    team.run(2.5)
    team.net.remove(2)
    team.run(4.5)
    assert 2 not in team[1].team(team.now(1))          # gone from the team ...
    assert team.values(1, NAME) == {2: "mine"}         # ... but its proposal persists (7.5.3)
    team.run(6.6)
    assert team.values(1, NAME) == {}                  # expired to the empty proposal


def test_own_proposal_expires_to_empty_and_notifies(team_of):
    team = team_of(1)
    causes = []
    team[1].subscribe(NAME, lambda c: causes.append(c.cause))
    team.propose(1, NAME, "x", validity=team[1].sync_time(team.now(1)) + 1.0)
    team.run(0.5)
    assert team[1].own(NAME, team.now(1)) == "x"
    team.run(1.5)
    assert team[1].own(NAME, team.now(1)) is EMPTY
    assert causes == [ChangeCause.APPLICATION, ChangeCause.EXPIRED]


def test_remote_read_and_write_of_a_local_variable_under_loss(team_of):
    from provide import RequestDone
    team = team_of(2, loss=0.3, seed=4)
    team[2].declare("/robot/goal", Distribution.LOCAL)
    results: list[RequestDone] = []
    team[1].add_listener(lambda e: results.append(e) if isinstance(e, RequestDone) else None)
    team.run(2.0)
    team.propose(2, "/robot/goal", [10, 20])
    assert sent(team, MsgType.COMMAND)[0] == 0         # level 0 never replicates on its own
    request = team[1].read(2, "/robot/goal", team.now(1))
    team.run(3.0)
    assert results[0].request == request and results[0].ok and results[0].proposal.value == [10, 20]
    assert team.values(1, "/robot/goal") == {2: [10, 20]}   # the answer is stored as a replica
    team[1].write(2, "/robot/goal", [5, 5], team.now(1))
    team.run(4.0)
    assert results[1].ok and team[2].own("/robot/goal", team.now(2)) == [5, 5]
    team.net.remove(2)
    team[1].read(2, "/robot/goal", team.now(1))
    team.run(20.0)
    assert results[2].ok is False and results[2].proposal is None


def test_engagement_updates_a_late_joiner_only_where_conditions_7_37_to_7_40_hold(team_of):
    from provide import Node
    config = NodeConfig(heartbeat_period=0.2, scopes=("/team",))
    team = team_of(2, config=config)
    team.declare_all("/team/mu", Distribution.MONOTONIC_UPDATES)
    team.declare_all("/team/ff", Distribution.FIRE_AND_FORGET)
    team.declare_all("/other/mu", Distribution.MONOTONIC_UPDATES)
    team.run(1.0)
    for name in ("/team/mu", "/team/ff", "/other/mu"):
        team.propose(1, name, name)
    team.run(2.0)
    late = Node(3, config)
    team.net.add(late)
    team.run(3.0)
    known = {n for n in ("/team/mu", "/team/ff", "/other/mu") if late.proposals(n, team.now(3))}
    assert known == {"/team/mu"}                       # level >= 2 and inside the scope only
    assert set(late.proposals("/team/mu", team.now(3))) == {1, 2, 3}   # and adopted it
    assert team.net.counters[3].delivered[MsgType.COMMAND] == 2    # one unicast update from each


def test_no_update_when_the_replica_already_has_the_value(team_of):
    team = team_of(2)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES)
    team.run(1.0)
    team.propose(1, NAME, "v")
    team.run(2.0)
    before = sent(team, MsgType.COMMAND)[0]
    team[1].forget(2, team.now(1))                     # the application says 2 left ...
    assert 2 not in team[1].team(team.now(1))
    team.run(3.0)                                      # ... its next heartbeat re-engages it
    assert 2 in team[1].team(team.now(1))
    assert sent(team, MsgType.COMMAND)[0] == before    # 2 already holds "v": nothing to resend


def test_under_collection_an_agent_holding_our_value_is_still_engaged(team_of):
    """7.39 skips an update when the agent's value equals ours; under collection, where every
    agent keeps its own proposal, the same value does not mean it holds ours. Agent 2 changes its
    proposal to agent 1's value while their link is cut, runs out of retries, drops 1 from its
    team and engages it when it is heard again; 1 never lost 2, so only 2's update can replace
    the stale replica that 1 holds."""
    team = team_of(2)
    left: list[tuple[int, int]] = []
    for i in (1, 2):
        team[i].add_listener(lambda e, i=i: left.append((i, e.agent)) if isinstance(e, AgentLeft) else None)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION)
    team.run(1.0)
    team.propose(1, NAME, "a")
    team.propose(2, NAME, "b")
    team.run(2.0)
    team.net.channel.set_link(1, 2, LinkModel(loss=1.0))
    team.propose(2, NAME, "a")
    team.run(2.4)
    team.net.channel.set_link(1, 2, LinkModel(delay=0.010, diversity=0.001))
    team.run(6.0)
    assert left == [(2, 1)]                            # only 2 lost the other, and took it back
    assert team[2].team(team.now(2)) == {1, 2}
    assert team.values(1, NAME) == team.values(2, NAME) == {1: "a", 2: "a"}


def test_a_level_2_answer_repeats_the_own_proposal_only_to_an_origin_without_it():
    """An answer carries the answering agent's proposal to an origin that has not acknowledged
    that very proposal, and nothing to one that has: the answer to every command carried it to
    every receiver, the largest share of a vehicle's traffic after its heartbeats."""
    from provide import Node
    nodes = {i: Node(i, NodeConfig(heartbeat_period=0.2)) for i in (1, 2)}
    answers: list[tuple[int, int, int | None]] = []
    codec = Codec()

    def pump(now: float) -> None:
        busy = True
        while busy:
            busy = False
            for node in nodes.values():
                for out in node.take_outgoing():
                    busy = True
                    message = codec.decode(out.data)
                    if isinstance(message, Ack):
                        answers.append((message.sender, message.origin,
                                        None if message.proposal is None else message.proposal.lamport))
                    for other in nodes.values():
                        if other is not node and out.dest in (None, other.id):
                            other.receive(out.data, now)

    for node in nodes.values():
        node.declare(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION)
    for k in range(3):                                 # heartbeats: each in the other's team
        for node in nodes.values():
            node.wake(0.2 * k)
        pump(0.2 * k)
    nodes[2].propose(NAME, "b", 0.5)
    pump(0.5)
    nodes[1].propose(NAME, "a", 0.6)
    pump(0.6)
    # 1 had no proposal to carry; 1 acknowledged 2's "b", so 2's answer repeats nothing
    assert answers == [(1, 2, None), (2, 1, None)]
    nodes[1].propose(NAME, "a2", 0.7)
    nodes[2].propose(NAME, "b2", 0.7)                  # crossing: neither acknowledged the other's
    pump(0.7)
    assert answers[2:] == [(2, 1, nodes[2].proposals(NAME, 0.7)[2].lamport),
                           (1, 2, nodes[1].proposals(NAME, 0.7)[1].lamport)]
    assert {a: p.value for a, p in nodes[1].proposals(NAME, 0.7).items()} == {1: "a2", 2: "b2"}


def test_announced_disengagement(team_of):
    team = team_of(3)
    left = []
    team[1].add_listener(lambda e: left.append((e.agent, e.reason)) if isinstance(e, AgentLeft) else None)
    team.run(1.0)
    team[3].leave(team.now(3))
    team.run(1.1)
    assert left == [(3, LeaveReason.ANNOUNCED)]
    assert team[1].team(team.now(1)) == {1, 2}
    with pytest.raises(RuntimeError, match="left"):
        team.propose(3, NAME, 1)


def test_a_goodbye_that_withdraws_voids_the_leavers_proposals(team_of):
    team = team_of(3)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION, Decision.UNANIMOUS)
    team.run(1.0)
    for a in (1, 2, 3):
        team.propose(a, NAME, "go" if a < 3 else "other")
    team.run(1.5)
    assert team.decide(1, NAME) is EMPTY
    team[3].leave(team.now(3), withdraw=True, copies=2)
    team.run(1.6)
    assert team.values(1, NAME)[3] is EMPTY
    assert team.decide(1, NAME) == "go"                # an absent agent supporting nothing


def test_team_timeout_adapts_to_estimated_loss(team_of):
    def time_to_leave(loss: float) -> float:
        team = team_of(2, loss=loss, seed=3, config=NodeConfig(heartbeat_period=0.1))
        gone = []
        team[1].add_listener(lambda e: gone.append(e.time) if isinstance(e, AgentLeft) else None)
        team.run(30.0)
        crash = team.net.now
        assert not gone                                # no flicker while both are alive
        team.net.remove(2)
        team.run(60.0)
        return gone[0] - crash

    clean, lossy = time_to_leave(0.0), time_to_leave(0.5)
    assert clean == pytest.approx(0.35, abs=0.1)       # (3 + 0.5) periods at no loss
    assert lossy > 2.5 * clean                         # 0.5**k < 1e-3 needs k = 10


def test_weak_agreement_ignores_agents_out_of_range(team_of):
    team = team_of(3, loss=0.0)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION, Decision.WEAK_AGREEMENT)
    team.run(1.0)
    team.propose(3, NAME, "other")
    team.run(1.5)
    team.net.remove(3)
    team.run(3.0)
    team.propose(1, NAME, "go")
    team.propose(2, NAME, "go")
    team.run(3.5)
    assert team.decide(1, NAME) == "go"                # 3 disagrees but is out of range


def test_unanimous_needs_every_known_agent(team_of):
    team = team_of(3)
    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION, Decision.UNANIMOUS)
    team.run(1.0)
    team.propose(3, NAME, "other")
    team.run(1.5)
    team.net.remove(3)
    team.run(3.0)
    team.propose(1, NAME, "go")
    team.propose(2, NAME, "go")
    team.run(3.5)
    assert team.decide(1, NAME) is EMPTY               # 3's persistent proposal still disagrees


def test_consistency_probability_uses_the_estimated_link(team_of):
    team = team_of(2, loss=0.4, seed=8, config=NodeConfig(heartbeat_period=0.05, loss_decay=0.01))
    team.run(120.0)
    link = team[1].link(2)
    assert link.loss == pytest.approx(0.4, abs=0.06)
    assert link.delay.mu == pytest.approx(0.010, abs=0.001)
    p_ff = team[1].consistency_probability(2, 1.0, Distribution.FIRE_AND_FORGET)
    p_mu = team[1].consistency_probability(2, 1.0, Distribution.MONOTONIC_UPDATES)
    assert p_ff == pytest.approx(1 - link.loss) and p_mu > 0.99


def test_custom_ordering_and_decision_over_the_network(team_of):
    team = team_of(3, seed=6)
    largest = Ordering.by(lambda p: -1 if p.empty else p.value)

    def at_least_two(view):
        values = [p.value for p in view.proposals.values()]
        return max(values) if values.count(max(values)) >= 2 else EMPTY

    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, largest, at_least_two)
    team.run(1.0)
    team.propose(1, NAME, 3)
    team.propose(2, NAME, 9)
    team.propose(3, NAME, 5)
    team.run(2.0)
    assert [team.decide(a, NAME) for a in team.nodes] == [9, 9, 9]


def test_declaring_twice_with_other_methods_is_an_error(team_of):
    team = team_of(1)
    team[1].declare(NAME, Distribution.MONOTONIC_UPDATES)
    team[1].declare(NAME, Distribution.MONOTONIC_UPDATES)
    with pytest.raises(ValueError, match="already declared"):
        team[1].declare(NAME, Distribution.FIRE_AND_FORGET)
    with pytest.raises(ValueError, match="Ordering"):
        team[1].declare("/p", Distribution.MONOTONIC_UPDATES, Acceptance.PRIORITY)
    with pytest.raises(TypeError, match="serialisable"):
        team.propose(1, NAME, object())
    with pytest.raises(ValueError, match="too large"):
        team.propose(1, NAME, "x" * 70000)
    assert team[1].variables("/team") == [NAME]


def test_a_timer_woken_a_hair_before_its_deadline_does_not_spin(team_of):
    """Regression: drivers convert times back and forth; a wake-up 1e-10 s early must still
    fire the team timeout instead of rescheduling it at the same instant forever."""
    team = team_of(2, config=NodeConfig(heartbeat_period=0.1))
    team.run(1.0)
    team.net.remove(2)
    node = team[1]
    node.take_outgoing()
    deadline = node._team.members[2].deadline
    while (wake := node.next_wakeup()) is not None and wake < deadline - 1e-6:
        node.wake(wake)
    node.wake(deadline - 1e-10)
    assert 2 not in node.team(deadline)


def test_decisions_see_who_acknowledged_the_current_own_proposal(team_of):
    """Weak agreement in the sense of 7.2.4: act only once every agent in range confirmed."""
    team = team_of(3, loss=0.3, seed=12)

    def confirmed(view):
        others = view.team - {view.agent}
        own = view.own
        return own.value if own is not None and others <= view.acknowledged else EMPTY

    team.declare_all(NAME, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION, confirmed)
    team.run(2.0)
    team.propose(1, NAME, "plan A")
    assert team.decide(1, NAME) is EMPTY               # nobody has confirmed yet
    team.run(4.0)
    assert team.decide(1, NAME) == "plan A"
    team.propose(1, NAME, "plan B")                    # a new own proposal needs new confirmations
    assert team.decide(1, NAME) is EMPTY
    team.run(6.0)
    assert team.decide(1, NAME) == "plan B"


@pytest.mark.parametrize("seed", range(6))
def test_monotonic_accepts_makes_accepted_proposals_consistent_everywhere(team_of, seed):
    """Level 3's promise (7.2.2): once the conflict is resolved, every agent holds every other
    agent's current proposal, including proposals adopted by acceptance."""
    team = team_of(5, loss=0.25, seed=seed)
    team.declare_all(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    team.run(2.0)
    for a in team.nodes:
        team.propose(a, NAME, [1, a])
    team.run(8.0)
    own = {a: team[a].proposals(NAME, team.now(a))[a] for a in team.nodes}
    for a in team.nodes:
        replicas = team[a].proposals(NAME, team.now(a))
        assert {b: (p.value, p.lamport) for b, p in replicas.items()} == \
            {b: (p.value, p.lamport) for b, p in own.items()}
    assert len({team.decide(a, NAME)[1] for a in team.nodes}) == 1
