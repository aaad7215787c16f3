"""Whiteboard (12.1), election (12.2), task list (12.3) and causally dependent decisions (12.4)
on the simulated medium under loss."""

from __future__ import annotations

import pytest

from provide import (EMPTY, Acceptance, AgentLeft, Distribution, LinkModel, Node, NodeConfig, Proposal,
                     SimNetwork, UniformChannel)
from provide.prototypes import (ELECTION_ORDER, Election, TaskList, Whiteboard, causally_after, decision_lamport,
                                dependent_decision)
from provide.prototypes.election import MAX_ROUND
from provide.wire import Codec, Command
from tests.provide.conftest import Team

CONFIG = NodeConfig(heartbeat_period=0.2)


# ---------------------------------------------------------------------------------- whiteboard

def test_fire_and_forget_whiteboard_streams_the_newest_pass_point_at_30_hz():
    team = Team(3, loss=0.3, seed=2, config=CONFIG)
    boards = {a: Whiteboard(team[a], "/pass/destination", writer=1) for a in team.nodes}
    heard: list[tuple[int, list[float]]] = []
    boards[2].on_post(lambda value, author: heard.append((author, value)))
    team.run(1.0)
    for k in range(90):                                   # 3 s at 30 Hz
        team.net.at(1.0 + k / 30, lambda k=k: boards[1].post([float(k), 2.0], team.now(1)))
    team.run(4.5)
    assert 0.55 * 90 < len(heard) < 0.85 * 90              # about 70 % arrive, none are resent
    assert all(author == 1 for author, _ in heard)
    values = [boards[a].read(team.now(a)) for a in (2, 3)]
    assert all(v[0] >= 85.0 for v in values)               # the newest (or nearly) has arrived
    with pytest.raises(PermissionError, match="agent 1 only"):
        boards[2].post([0.0, 0.0], team.now(2))


@pytest.mark.parametrize("reliable", [False, True])
def test_a_single_writer_whiteboard_reads_only_the_writer_even_when_another_agent_proposes(reliable):
    team = Team(3, seed=7, config=CONFIG)
    boards = {a: Whiteboard(team[a], "/pass/destination", reliable=reliable, writer=1) for a in team.nodes}
    team.run(1.0)
    team.propose(2, "/pass/destination", "forged")        # around post()'s check
    team.run(1.5)
    assert [boards[a].read(team.now(a)) for a in team.nodes] == [EMPTY] * 3
    boards[1].post("posted", team.now(1))
    team.run(2.0)
    team.propose(2, "/pass/destination", "forged again")  # newer than the post
    team.run(2.5)
    assert [boards[a].read(team.now(a)) for a in team.nodes] == ["posted"] * 3
    assert team.values(3, "/pass/destination") == {1: "posted", 2: "forged again"}


def test_reliable_whiteboard_delivers_a_single_post_to_everyone_under_heavy_loss():
    team = Team(4, loss=0.5, seed=3, config=CONFIG)
    boards = {a: Whiteboard(team[a], "/setpiece/ball-moved", reliable=True) for a in team.nodes}
    team.run(2.0)
    boards[3].post(True, team.now(3), validity=10.0)
    team.run(4.0)
    assert [boards[a].read(team.now(a)) for a in team.nodes] == [True] * 4
    team.run(13.0)
    assert boards[1].read(team.now(1)) is EMPTY           # the set piece is over


# ---------------------------------------------------------------------------------- election

@pytest.mark.parametrize("seed", range(8))
def test_an_election_among_simultaneous_candidates_has_exactly_one_winner_everyone_learns(seed):
    team = Team(5, loss=0.25, seed=seed, config=CONFIG)
    elections = {a: Election(team[a], "/rescue/victim7/rescuer") for a in team.nodes}
    team.run(2.0)
    for a in team.nodes:                                  # all at once, as an ALICA plan starts
        elections[a].start(team.now(a))
    team.run(6.0)
    winners = {elections[a].winner(team.now(a)) for a in team.nodes}
    assert len(winners) == 1 and winners != {None}


def test_a_new_round_replaces_a_winner_that_left():
    team = Team(3, seed=4, config=CONFIG)
    elections = {a: Election(team[a], "/task/leader", lease=1.5) for a in team.nodes}
    team.run(1.0)
    for a in team.nodes:
        elections[a].start(team.now(a))
    team.run(2.0)
    first = elections[1].winner(team.now(1))
    assert first is not None
    team[first].leave(team.now(first))
    remaining = [a for a in team.nodes if a != first]
    team.run(2.2)
    for a in remaining:
        assert elections[a].restart(team.now(a)) == 2
    team.run(2.4)
    assert {elections[a].winner(team.now(a)) for a in remaining} == {None}   # the leaver's
    team.run(3.2)                                          # proposal persists until its lease
    winners = {elections[a].winner(team.now(a)) for a in remaining}
    assert len(winners) == 1 and winners <= set(remaining)


def test_forged_ballots_at_any_size_neither_win_nor_overflow_the_next_round():
    team = Team(2, seed=8, config=CONFIG)
    elections = {a: Election(team[a], "/task/leader") for a in team.nodes}
    team.run(1.0)
    codec = Codec()
    for lamport, ballot in ((10, [2**64 - 1, 9, 1]), (11, [MAX_ROUND, 9, 1])):
        forged = Proposal(9, ballot, lamport, 0.0, None, Distribution.MONOTONIC_ACCEPTS, Acceptance.CUSTOM)
        team[1].receive(codec.encode(Command(9, codec.message_id(lamport, 9), "/task/leader", forged, (), False)),
                        team.now(1))
        if lamport == 10:
            assert elections[1].round(team.now(1)) == 0          # not a ballot: ignored
    assert elections[1].round(team.now(1)) == MAX_ROUND
    assert elections[1].restart(team.now(1)) == MAX_ROUND       # cannot open another, does not overflow


def test_the_election_ranks_candidacies_so_support_only_moves_up():
    """A copy gets a new Lamport time when adopted; ranked by it (12.2 as printed), a late copy of
    an older candidacy outranked a newer one and agents moved back and forth; ranked by the
    candidacy it does not. Seed 197 of the fault runs named two winners at once that way (43 %
    loss, no crash)."""
    from provide.faults import Faults, run
    older_copy = Proposal(4, [1, 2, 5], 20, 0.0, None, Distribution.MONOTONIC_ACCEPTS, Acceptance.CUSTOM)
    newer = Proposal(3, [1, 3, 10], 10, 0.0, None, Distribution.MONOTONIC_ACCEPTS, Acceptance.CUSTOM)
    next_round = Proposal(5, [2, 5, 1], 1, 0.0, None, Distribution.MONOTONIC_ACCEPTS, Acceptance.CUSTOM)
    assert ELECTION_ORDER.favourite([older_copy, newer]) is newer
    assert ELECTION_ORDER.favourite([older_copy, newer, next_round]) is next_round
    assert not run("election", 197, Faults(max_loss=0.8, restarts=0, partitions=0)).violations


def _restart(team: Team, agent: int, incarnation: int) -> Node:
    clock = team.net.clocks[agent]
    team.net.remove(agent)
    node = Node(agent, team.config, now=clock.local(team.net.now), incarnation=incarnation)
    team.net.add(node, clock=clock)
    team.nodes[agent] = node
    return node


@pytest.mark.parametrize("who", ["another agent", "the winner"])
def test_a_restarted_agent_that_stands_again_names_nobody_until_it_has_the_teams_winner(who):
    team = Team(5, loss=0.2, seed=11, config=CONFIG)
    elections = {a: Election(team[a], "/task/leader", now=0.0) for a in team.nodes}
    team.run(1.0)
    for a in team.nodes:
        elections[a].start(team.now(a))
    team.run(3.0)
    (winner,) = {elections[a].winner(team.now(a)) for a in team.nodes}
    assert winner is not None
    victim = winner if who == "the winner" else 1 + winner % 5
    node = _restart(team, victim, incarnation=2)
    elections[victim] = Election(node, "/task/leader", now=team.now(victim))
    elections[victim].start(team.now(victim))              # its application re-enters the plan
    named: set[int | None] = set()
    while team.net.now < 5.0:
        team.run(team.net.now + 0.01)
        named |= {elections[a].winner(team.now(a)) for a in team.nodes}
    assert named <= {winner, None}                         # never itself, nor anyone else
    assert {elections[a].winner(team.now(a)) for a in team.nodes} == {winner}


def test_an_agent_that_hears_nobody_names_itself_only_after_its_memory():
    team = Team(1, config=CONFIG)
    election = Election(team[1], "/task/leader", now=0.0)
    election.start(0.0)
    team.run(1.9)                                          # settled (0.6 s), but heard nobody
    assert election.winner(team.now(1)) is None
    team.run(2.0)                                          # memory: ten heartbeat periods
    assert election.winner(team.now(1)) == 1


def test_an_agent_that_dropped_out_of_range_still_counts_for_its_memory():
    """Agent 3 was heard, then nothing more of it: unanimity among the agents in range (1 and 2)
    is not enough until 3 has been out of range for the memory (it may name someone else)."""
    team = Team(3, seed=12, config=CONFIG)
    elections = {a: Election(team[a], "/task/leader", now=0.0) for a in team.nodes}
    left: list[float] = []
    team[1].add_listener(lambda e: left.append(team.net.now) if isinstance(e, AgentLeft) else None)
    team.run(1.0)
    for b in (1, 2):
        team.net.channel.set_link(3, b, LinkModel(1.0))
    team.run(1.1)
    for a in (1, 2):
        elections[a].start(team.now(a))
    team.run(2.5)
    assert len(left) == 1 and 3 not in team[1].team(team.now(1))
    decided = team[1].decide("/task/leader", team.now(1))
    assert decided[:2] in ([1, 1], [1, 2])                # unanimous among 1 and 2 ...
    memory = elections[1].memory
    team.run(left[0] + memory - 0.05)
    assert elections[1].winner(team.now(1)) is None       # ... but 3 counts for its memory
    team.run(left[0] + memory + 0.05)
    assert {elections[a].winner(team.now(a)) for a in (1, 2)} == {decided[1]}


# ---------------------------------------------------------------------------------- task list

def test_task_lists_of_separated_groups_merge_when_they_meet():
    channel = UniformChannel(loss=0.2, delay=0.01, diversity=0.002, range_m=100.0)
    net = SimNetwork(seed=5, channel=channel)
    nodes = {a: Node(a, CONFIG) for a in (1, 2, 3, 4)}
    for a, node in nodes.items():
        net.add(node, position=(0.0 if a <= 2 else 1000.0, 0.0))
    lists = {a: TaskList(nodes[a], "/search/victims") for a in nodes}
    t = lambda a: net.local_time(a)                              # noqa: E731
    net.run_until(1.0)
    v1 = lists[1].add({"at": [3, 4]}, t(1))                       # searchers of group A
    v2 = lists[2].add({"at": [5, 1]}, t(2))
    w1 = lists[3].add({"at": [90, 9]}, t(3))                      # searchers of group B
    net.run_until(3.0)
    assert {x.id for x in lists[2].items(t(2))} == {v1, v2}       # each group sees its own
    assert lists[4].consume(w1, t(4))                             # B rescues its victim
    assert not lists[4].consume(v1, t(4))                         # A's are unknown to B yet
    net.run_until(5.0)
    for a in nodes:                                               # the groups meet
        net.set_position(a, (float(a), 0.0))
    net.run_until(8.0)
    views = [[(x.id, x.payload) for x in lists[a].items(t(a))] for a in nodes]
    assert views == [[(v1, {"at": [3, 4]}), (v2, {"at": [5, 1]})]] * 4
    assert all(lists[a].removed(t(a)) == {w1} for a in nodes)
    assert lists[3].consume(v2, t(3))
    net.run_until(9.0)
    assert all([x.id for x in lists[a].items(t(a))] == [v1] for a in nodes)


@pytest.mark.parametrize("victim", [1, 2])                 # the producer, then the consumer
def test_a_restart_neither_loses_nor_revives_tasks_and_new_ids_stay_distinct(victim):
    """Agent 1 adds two tasks, agent 2 consumes the first; then ``victim`` crashes and restarts
    with nothing. The others drop its old proposals and take over what they held, so at agent 3
    the second task never disappears and the first never comes back; the restarted producer's
    new tasks (numbered from one again) get ids of their own."""
    team = Team(3, loss=0.2, seed=13, config=CONFIG)
    lists = {a: TaskList(team[a], "/search/victims") for a in team.nodes}
    team.run(1.0)
    t1 = lists[1].add("north", team.now(1))
    t2 = lists[1].add("south", team.now(1))
    team.run(2.0)
    assert lists[2].consume(t1, team.now(2))
    team.run(3.0)
    assert [x.id for x in lists[3].items(team.now(3))] == [t2]
    node = _restart(team, victim, incarnation=2)
    lists[victim] = TaskList(node, "/search/victims")
    t3 = lists[victim].add("east", team.now(victim))
    assert t3 == (victim, 2, 1) and t3 not in (t1, t2)
    while team.net.now < 5.0:
        team.run(team.net.now + 0.01)
        seen = {x.id for x in lists[3].items(team.now(3))}
        assert t2 in seen and t1 not in seen and t1 in lists[3].removed(team.now(3))
    views = [[(x.id, x.payload) for x in lists[a].items(team.now(a))] for a in team.nodes]
    assert views == [sorted([(t2, "south"), (t3, "east")])] * 3
    assert all(lists[a].removed(team.now(a)) == {t1} for a in team.nodes)


# ---------------------------------------------------------------------------------- causality

def test_a_decision_is_causally_valid_only_after_the_decision_it_depends_on():
    from provide import Acceptance, Decision, Distribution
    team = Team(3, loss=0.2, seed=6, config=CONFIG)
    x, y = "/play/formation", "/play/positions"
    for name in (x, y):
        team.declare_all(name, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    team.run(1.0)
    team.propose(2, y, "early")                                   # y before x was decided
    team.run(2.0)
    assert team.decide(1, y) == "early" and not causally_after(team[1], x, y, team.now(1))
    team.propose(1, x, "diamond")
    team.run(3.0)
    x_time = decision_lamport(team[1], x, team.now(1))
    assert x_time is not None
    assert not causally_after(team[1], x, y, team.now(1))         # y's proposals are older
    team.propose(3, y, "after")
    team.run(4.0)
    assert all(dependent_decision(team[a], x, y, team.now(a)) == "after" for a in team.nodes)
    team.propose(2, x, "box")                                     # a new x invalidates D(y)
    team.run(5.0)
    assert all(team.decide(a, x) == "box" for a in team.nodes)
    assert all(dependent_decision(team[a], x, y, team.now(a)) is EMPTY for a in team.nodes)
    assert decision_lamport(team[1], "/play/unknown", team.now(1)) is None
