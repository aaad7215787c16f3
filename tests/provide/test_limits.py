"""Packets that poison a team: every limit of docs/provide.md "Limits", and the attacks that
motivated them (the Lamport jump, deep nesting, floods of names and of large values)."""

from __future__ import annotations

import itertools

import msgpack
import pytest

from provide import (EMPTY, Acceptance, Decision, Distribution, DropReason, LocalClock, Node,
                     NodeConfig, Proposal, SimNetwork, UniformChannel)
from provide.attackbench import flood, poison_rounds
from provide.limits import PROPOSAL_COST
from provide.wire import MAX_INT, VERSION, Codec, Command, Dropped, Heartbeat, Read, Response, Write

CODEC = Codec()
CONFIG = NodeConfig(heartbeat_period=0.2)


def command(sender: int, name: str, value, lamport: int, validity: float | None = None,
            distribution: Distribution = Distribution.MONOTONIC_UPDATES) -> bytes:
    proposal = Proposal(sender, value, lamport, 0.0, validity, distribution, Acceptance.HAPPENED_AFTER)
    return CODEC.encode(Command(sender, CODEC.message_id(lamport, sender), name, proposal, (), False))


def nested(depth: int) -> bytes:
    """The msgpack bytes of ``[[...[0]...]]``, ``depth`` lists deep (msgpack itself refuses to
    pack values that deep)."""
    return b"\x91" * depth + b"\x00"


def with_value(packet: list, value_bytes: bytes) -> bytes:
    """``packet`` packed, its "@value@" field replaced by raw ``value_bytes``."""
    marker = msgpack.packb("@value@")
    data = msgpack.packb(packet, use_bin_type=True)
    assert data.count(marker) == 1
    return data.replace(marker, value_bytes)


_SEQ = itertools.count(1)


def heartbeat(sender: int, sync_time: float, period: float = 0.2, echo: tuple[int, int] | None = None,
              seq: int | None = None) -> bytes:
    """A heartbeat of ``sender``, newer than every one built before (unless ``seq`` is given),
    echoing heartbeat ``echo[1]`` of agent ``echo[0]``."""
    peers, seqs, hold = ((echo[0],), (echo[1],), (0.0,)) if echo else ((), (), ())
    return CODEC.encode(Heartbeat(sender, next(_SEQ) if seq is None else seq, period, sync_time,
                                  peers, seqs, hold))


def drive(node: Node, packets, start: float = 0.0, step: float = 1e-3) -> float:
    now = start
    for data in packets:
        now += step
        node.receive(data, now)
        node.wake(now)
        node.take_outgoing()
    return now


# ---------------------------------------------------------------------------------- Lamport


def test_without_poison_the_experiment_agrees_on_every_round():
    assert poison_rounds(None)["agreed"] == 17


@pytest.mark.parametrize("lamport, reason", [
    (2**47 - 5, DropReason.LAMPORT_RANGE),      # past half the id range: ids of the rounds would not fit
    (2**63 - 1, DropReason.INVALID_FIELD),      # past the range an id can carry at all
    (2**40, DropReason.LAMPORT_JUMP),           # a step far beyond max_lamport_step
])
def test_one_packet_with_an_absurd_lamport_time_leaves_every_round_agreed(lamport, reason):
    result = poison_rounds(lamport)
    assert result["error"] is None
    assert result["agreed"] == result["rounds"] == 17
    assert all(dropped == {reason.value: 1} for dropped in result["dropped"].values())
    assert result["lamport_after"] < 1000                 # no clock moved


def test_a_time_its_sender_repeats_is_taken_and_identifiers_still_fit():
    """A sender that insists (an honest peer far ahead) is believed up to a quarter of the id
    range; the team then still forms valid ids and agrees on every round."""
    ceiling = Codec().max_lamport >> 2
    result = poison_rounds(ceiling, copies=3)             # 0.6 s apart: the third, at 2.25 s, is taken
    assert result["error"] is None and result["lamport_after"] > ceiling
    # its sender then joins the team and may block unanimity for a round until it is dropped
    # again (it never answers); every round after that agrees at the new logical times
    assert all(result["outcomes"][4:]) and result["agreed"] >= 16
    assert all(dropped == {"lamport-jump": 2} for dropped in result["dropped"].values())
    beyond = poison_rounds(ceiling + 1, copies=3)
    assert beyond["agreed"] == 17 and beyond["lamport_after"] < 1000
    assert all(dropped == {"lamport-range": 3} for dropped in beyond["dropped"].values())


def test_no_received_time_is_taken_in_the_last_quarter_of_the_id_range():
    node = Node(1, NodeConfig(max_lamport_step=2**62))        # every step is a small one here
    top = node.codec.max_lamport - (node.codec.max_lamport >> 2)
    node.receive(command(9, "/x", 1, top), 0.1)                 # taken (then adopted and acked)
    after = node.lamport
    node.receive(command(9, "/x", 2, after + 1), 0.2)
    assert top <= after < top + 5 and node.stats.dropped == {DropReason.LAMPORT_RANGE: 1}
    node.propose("/x", 3, 0.3)                                  # own ticks go on past it
    assert node.lamport > after and node.own("/x", 0.3) == 3


def test_a_newcomer_far_behind_the_team_clock_catches_up():
    config = NodeConfig(heartbeat_period=0.2, max_lamport_step=16)
    net = SimNetwork(seed=3, channel=UniformChannel(0.1, 0.010, 0.001))
    nodes = {i: Node(i, config) for i in (1, 2)}
    for node in nodes.values():
        net.add(node)
        node.declare("/x", Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    net.run_until(1.0)
    for k in range(40):
        net.at(1.0 + 0.05 * k, lambda k=k: nodes[1 + k % 2].propose("/x", k, net.local_time(1 + k % 2)))
    net.run_until(4.0)
    assert min(n.lamport for n in nodes.values()) > 5 * config.max_lamport_step
    late = Node(3, config, now=net.now)
    late.declare("/x", Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    net.add(late)
    net.run_until(6.0)
    assert late.stats.dropped[DropReason.LAMPORT_JUMP] >= 1       # its first far packets
    assert late.lamport >= min(n.lamport for n in nodes.values()) - config.max_lamport_step
    assert [n.decide("/x", net.local_time(i)) for i, n in {**nodes, 3: late}.items()] == [39] * 3


def test_logical_clock_exhaustion_is_a_clear_error_not_an_invalid_identifier():
    node = Node(1, NodeConfig(id_bits=32))
    node.lamport = node.codec.max_lamport
    with pytest.raises(RuntimeError, match="logical clock exhausted"):
        node.propose("/x", 1, 0.0)
    assert node.codec.message_id(node.codec.max_lamport, node.codec.max_id) == MAX_INT


# ---------------------------------------------------------------------------------- clocks


def test_an_absurd_clock_is_ignored_until_its_sender_has_insisted_for_the_persistence_time(team_of):
    team = team_of(3, config=CONFIG)
    team.run(3.0)
    node = team[1]
    def next_seq(agent: int) -> int:                      # a forged heartbeat that is the newest
        last = node.link(agent).last_seq
        return 1 if last is None else last + 1

    for forged in (2, 3, 9):                              # members' ids and a stranger's
        node.receive(heartbeat(forged, node.sync_time(team.now(1)) + 1e6, seq=next_seq(forged)), team.now(1))
    assert node.stats.filtered["clock-jump"] == 3 and 9 in node.team(team.now(1))   # heard, not believed
    team.run(5.0)                                         # 2 and 3's own heartbeats end their spikes
    spread = [team[a].sync_time(team.now(a)) for a in team.nodes]
    assert max(spread) - min(spread) < 0.01 and spread[0] - team.net.now < 1.0
    node.receive(heartbeat(2, node.sync_time(team.now(1)) + 1e6, seq=next_seq(2)), team.now(1))
    team.run(6.5)                                         # 2 did not insist: dropped again
    assert node.stats.filtered["clock-jump"] == 4
    assert CONFIG.persistence == 0.8                      # four heartbeat periods
    for k in range(6):                                    # 9 insists, every 0.25 s, for 1.25 s
        team.net.at(6.5 + 0.25 * k, lambda: node.receive(
            heartbeat(9, node.sync_time(team.now(1)) + 1e3, seq=next_seq(9)), team.now(1)))
    team.run(7.4)                                         # its first spike at 3.0 s is long over
    assert node.stats.filtered["clock-jump"] == 4 + 4
    assert node.sync_time(team.now(1)) - team.net.now < 1.0
    team.run(7.8)                                         # believed, as a peer far ahead would be
    assert node.sync_time(team.now(1)) - team.net.now > 100.0    # (forged alike: authenticate)


def test_a_team_whose_clocks_start_a_minute_apart_still_synchronises(team_of):
    """Every first heartbeat is a clock step beyond the limit; the next one confirms it."""
    clocks = [LocalClock(0.0), LocalClock(30.0), LocalClock(60.0)]
    team = team_of(3, clocks=clocks, config=CONFIG)
    team.run(80.0)                       # slewing a clock 30 s back at half speed takes 60 s
    readings = [team[a].sync_time(team.now(a)) for a in team.nodes]
    assert max(readings) - min(readings) < 0.01
    assert all(team[a].stats.filtered["clock-jump"] >= 2 for a in team.nodes)
    assert all(len(team[a].team(team.now(a))) == 3 for a in team.nodes)


def test_an_echo_of_a_heartbeat_never_sent_gives_no_round_trip_sample():
    node = Node(1, CONFIG)
    node.wake(0.5)                                    # its first heartbeat goes out
    beat = CODEC.decode(node.take_outgoing()[0].data)
    node.receive(heartbeat(9, 0.5, echo=(1, beat.seq + 1)), 0.6)
    assert node.link(9).delay.samples == 0
    node.receive(heartbeat(9, 0.6, echo=(1, beat.seq)), 0.7)
    assert node.link(9).delay.samples == 1


def test_a_replayed_heartbeat_counts_as_presence_and_its_old_clock_is_ignored(team_of):
    team = team_of(3, config=CONFIG)
    team.run(3.0)
    old = CODEC.encode(Heartbeat(2, 3, 0.2, 0.6))    # agent 2's third heartbeat, again
    for k in range(10):
        team.net.at(3.0 + 0.1 * k, lambda: team[1].receive(old, team.now(1)))
    team.run(6.0)
    assert team[1].stats.filtered["stale-heartbeat"] >= 10
    clocks = [team[a].sync_time(team.now(a)) for a in team.nodes]
    assert max(abs(c - team.net.now) for c in clocks) < 0.01     # not pulled 2.4 s back


def test_a_sequence_number_leaping_ahead_does_not_stall_a_peers_heartbeats(team_of):
    team = team_of(2, config=CONFIG)
    team.run(2.0)
    team[1].receive(CODEC.encode(Heartbeat(2, 2**62, 0.2, 2.0)), team.now(1))
    seq = team[1].link(2).last_seq
    team.run(4.0)
    assert team[1].stats.filtered["stale-heartbeat"] == 1
    assert seq < team[1].link(2).last_seq < 100                 # the real ones still count


def test_a_peer_whose_sequence_numbers_start_again_is_believed_after_the_persistence_time(team_of):
    """A restarted peer counts its heartbeats from 1 again: presence only at first (a replay
    looks the same), its clock and loss count again once it has gone on for the persistence time."""
    team = team_of(2, config=CONFIG)
    team.run(3.0)
    node = team[1]
    assert node.link(2).last_seq > 10
    for k in range(8):                                    # "agent 2 restarted": 1, 2, 3, ...
        team.net.at(3.0 + 0.2 * k, lambda k=k: node.receive(
            CODEC.encode(Heartbeat(2, 1 + k, 0.2, node.sync_time(team.now(1)))), team.now(1)))
    team.net.remove(2)
    team.run(3.7)
    assert node.stats.filtered["stale-heartbeat"] == 4 and node.link(2).last_seq > 10
    team.run(4.5)
    assert node.link(2).last_seq == 8                     # counted afresh from the fifth on


def test_a_heartbeat_period_above_the_limit_is_dropped():
    node = Node(1, CONFIG)
    node.receive(heartbeat(9, 0.0, period=1e12), 0.1)
    node.receive(heartbeat(8, 0.0, period=CONFIG.max_peer_period), 0.1)
    assert node.stats.dropped[DropReason.PERIOD] == 1
    assert node.team(0.1) == {1, 8}


# ---------------------------------------------------------------------------------- nesting and size


@pytest.mark.parametrize("depth, reason", [(33, DropReason.TOO_DEEP), (1000, DropReason.TOO_DEEP),
                                           (100_000, DropReason.OVERSIZED)])
def test_values_nested_too_deep_are_dropped_never_raised(depth, reason):
    packet = with_value([VERSION, 2, 7, 1, CODEC.message_id(3, 7), "/x", [3, False, "@value@", 0, None, 2, 0],
                         [], False], nested(depth))
    result = CODEC.decode(packet)
    assert isinstance(result, Dropped) and result.reason is reason
    ok = with_value([VERSION, 2, 7, 1, CODEC.message_id(3, 7), "/x", [3, False, "@value@", 0, None, 2, 0],
                     [], False], nested(31))
    assert isinstance(CODEC.decode(ok), Command)           # 31 lists around an integer: depth 31


@pytest.mark.parametrize("packet", [
    [3, 2, 7, 1, CODEC.message_id(3, 7), "/x", ["@value@", False, 1, 0.0, None, 2, 0], [], False],  # lamport
    [3, 2, 7, 1, CODEC.message_id(3, 7), "@value@", [3, False, 1, 0.0, None, 2, 0], [], False],  # name
    ["@value@", 2, 7, 1], [3, "@value@", 7, 1], [3, 2, 7, "@value@"], [3, 1, 7, 1, "@value@", 0.5, 1.0, 1.0, [], [], []],
])
def test_deep_structures_in_any_field_are_dropped_with_a_short_detail(packet):
    result = CODEC.decode(with_value(packet, nested(1000)))
    assert isinstance(result, Dropped) and len(result.detail) < 200


@pytest.mark.parametrize("depth", [64, 1023])
def test_a_remote_write_nested_deep_is_dropped_and_writes_within_the_limit_are_answered(depth):
    node = Node(2, CONFIG)
    node.declare("/goal", Distribution.LOCAL)
    deep = with_value([VERSION, 6, 1, 1, CODEC.message_id(5, 1), 1, "/goal", False, "@value@", None], nested(depth))
    node.receive(deep, 0.1)
    assert node.stats.dropped[DropReason.TOO_DEEP] == 1 and node.own("/goal", 0.1) is EMPTY
    fits = with_value([VERSION, 6, 1, 1, CODEC.message_id(6, 1), 2, "/goal", False, "@value@", None], nested(31))
    node.receive(fits, 0.2)
    responses = [CODEC.decode(o.data) for o in node.take_outgoing() if o.dest == 1]
    assert len(responses) == 1 and isinstance(responses[0], Response)
    assert shape_depth(responses[0].proposal.value) == 31


def shape_depth(value) -> int:
    depth = 0
    while isinstance(value, list):
        value, depth = value[0], depth + 1
    return depth


def test_values_nested_deeper_than_the_limit_are_refused_on_propose_and_write():
    node = Node(1, CONFIG)
    value: list = []
    for _ in range(CONFIG.max_depth):
        value = [value]                                   # max_depth + 1 lists
    with pytest.raises(ValueError, match="max_depth=32"):
        node.propose("/x", value, 0.0)
    with pytest.raises(ValueError, match="max_depth=32"):
        node.write(2, "/x", value, 0.0)
    node.propose("/x", value[0], 0.0)                     # exactly max_depth lists
    assert node.own("/x", 0.0) == value[0]


def test_the_largest_value_a_packet_may_bring_can_be_sent_on_in_any_message():
    """A value of ``max_value`` bytes under the longest name, adopted at level 3 by a node with
    a large team: its acknowledgements and resends (which list the agents awaited) still fit."""
    node = Node(1, NodeConfig(heartbeat_period=0.2, resend_min=0.01, resend_max=0.01))
    for peer in range(200, 1200):
        node.receive(heartbeat(peer, 0.0), 0.01)
    name = "/" + "\U0001F600" * 254                     # 255 characters, 1017 bytes of UTF-8
    size = CODEC.max_value
    value = "v" * (size - 3)                              # a str of 256..65535 bytes has a 3-byte header
    assert len(msgpack.packb(value)) == size
    node.receive(command(7, name, value, 5, distribution=Distribution.MONOTONIC_ACCEPTS), 0.02)
    node.receive(command(8, name, value + "!", 6, distribution=Distribution.MONOTONIC_ACCEPTS), 0.03)
    assert node.stats.dropped == {DropReason.OVERSIZED: 1}
    sent = []
    for k in range(1, 12):                                # the ack task resends to those silent
        node.wake(0.02 + 0.011 * k)
        sent += node.take_outgoing()
    assert len(sent) > 10 and all(len(o.data) <= node.config.max_packet for o in sent)
    assert node.own(name, 0.2) == value


def test_an_awaiting_list_that_does_not_fit_is_left_out():
    value = "v" * (CODEC.max_value - 3)
    proposal = Proposal(7, value, 3, 0.0, None, Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER)
    data = CODEC.encode(Command(7, CODEC.message_id(3, 7), "/x", proposal, tuple(range(1, 1001)), False))
    assert len(data) <= CODEC.max_packet and CODEC.decode(data).awaiting == ()
    small = CODEC.encode(Command(7, CODEC.message_id(3, 7), "/x", proposal.__class__(
        7, 1, 3, 0.0, None, Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER), (2, 3), False))
    assert CODEC.decode(small).awaiting == (2, 3)


# ---------------------------------------------------------------------------------- held state


def test_one_sender_holds_at_most_max_sender_variables():
    node = Node(1, NodeConfig(max_sender_variables=5))
    drive(node, [command(9, f"/v/{i}", i, 1 + i) for i in range(8)])
    assert len(node.variables()) == 5 and node.stats.filtered["sender-variables"] == 3
    drive(node, [command(9, "/v/0", "newer", 20), command(8, "/v/7", 7, 21)], start=1.0)
    assert node.proposals("/v/0", 2.0)[9].value == "newer"            # replacing is not adding
    assert node.proposals("/v/7", 2.0)[8].value == 7                 # another sender has room
    assert node.holding().remote_proposals == 6


def test_one_sender_holds_at_most_max_sender_bytes_and_withdrawing_frees_them():
    value = "x" * 20_000
    cost = len(command(9, "/v/0", value, 1)) + PROPOSAL_COST   # the packet bounds the value
    node = Node(1, NodeConfig(max_sender_bytes=2 * cost + PROPOSAL_COST + 100))
    drive(node, [command(9, f"/v/{i}", value, 1 + i) for i in range(3)])
    assert node.stats.filtered["sender-bytes"] == 1 and node.holding().largest_sender == 2 * cost
    drive(node, [command(9, "/v/0", EMPTY, 10), command(9, "/v/2", value, 11)], start=1.0)
    assert node.proposals("/v/2", 2.0)[9].value == value and node.stats.filtered["sender-bytes"] == 1


def test_declared_variables_take_a_senders_proposals_before_undeclared_ones():
    """Forged packets in agent 9's name fill its share with undeclared junk; its proposals for
    what the application declared still get in, releasing the junk."""
    value = "x" * 2_000
    cost = len(command(9, "/junk/0", value, 1)) + PROPOSAL_COST   # as long as "/app/a"'s
    node = Node(1, NodeConfig(max_sender_variables=4, max_sender_bytes=4 * cost))
    node.declare("/app/a")
    node.declare("/app/b")
    drive(node, [command(9, f"/junk/{i}", value, 1 + i) for i in range(6)])
    assert node.stats.filtered["sender-variables"] == 2
    drive(node, [command(9, "/app/a", value, 10), command(9, "/app/b", value[:-1] + "y", 11)], start=1.0)
    assert node.proposals("/app/a", 2.0)[9].value == value and 9 in node.proposals("/app/b", 2.0)
    assert node.stats.filtered["released"] == 2 and node.holding().largest_sender <= 4 * cost
    assert sum(1 for i in range(6) if 9 in node.proposals(f"/junk/{i}", 2.0)) == 2
    drive(node, [command(9, f"/junk/{i}", value, 20 + i) for i in range(6, 8)], start=2.0)
    assert node.stats.filtered["sender-bytes"] == 2         # junk does not push them out


def test_the_store_holds_at_most_max_variables():
    node = Node(1, NodeConfig(max_variables=4))
    node.declare("/own")
    drive(node, [command(10 + i, f"/v/{i}", i, 1 + i) for i in range(4)])
    assert len(node.variables()) == 4 and node.stats.filtered["variables"] == 1
    node.declare("/more")                                   # the application always may
    assert len(node.variables()) == 5


def test_all_senders_together_hold_at_most_max_held_bytes():
    cost = len(command(20, "/own", "y" * 150, 10)) + PROPOSAL_COST
    node = Node(1, NodeConfig(max_held_bytes=2 * cost))
    drive(node, [command(20 + i, "/own", "y" * 150, 10 + i) for i in range(3)])
    assert node.stats.filtered["held-bytes"] == 1
    assert node.holding().remote_bytes == 2 * cost


def test_a_node_keeps_state_for_at_most_max_peers_and_makes_room_as_agents_leave():
    node = Node(1, NodeConfig(heartbeat_period=0.2, max_peers=3))
    drive(node, [heartbeat(10 + i, 0.0) for i in range(5)])
    assert node.stats.dropped == {DropReason.PEERS: 2} and node.team(0.01) == {1, 10, 11, 12}
    node.wake(5.0)                                        # they time out of the team
    node.receive(heartbeat(20, 5.0), 5.01)
    assert node.team(5.01) == {1, 20} and node.holding().peers == 3


def test_packets_start_at_most_max_tasks_tasks():
    node = Node(1, NodeConfig(max_tasks=3))
    node.receive(heartbeat(2, 0.0), 0.0)                  # agent 2 is in range and never answers
    for i in range(5):
        node.declare(f"/own/{i}", Distribution.MONOTONIC_UPDATES)
        node.propose(f"/own/{i}", i, 0.0)                 # the application always may
    assert len(node.tasks()) == 5
    drive(node, [heartbeat(9, 0.0)])                      # engaging 9 would start 5 more
    assert node.stats.filtered["task-limit"] == 1 and len(node.tasks()) == 5
    node.receive(command(9, "/l3", 1, 2, distribution=Distribution.MONOTONIC_ACCEPTS), 0.1)
    acks = [CODEC.decode(o.data) for o in node.take_outgoing() if o.kind.name == "ACK"]
    assert node.stats.filtered["task-limit"] == 2 and len(node.tasks()) == 5   # answered once,
    assert [a.name for a in acks] == ["/l3"] and not acks[0].confirm           # without a task


def test_remote_reads_and_writes_of_undeclared_variables_create_nothing():
    node = Node(2, CONFIG)
    read = CODEC.encode(Read(1, CODEC.message_id(3, 1), 1, "/x"))
    write = CODEC.encode(Write(1, CODEC.message_id(4, 1), 2, "/y", 5, None))
    node.receive(read, 0.1)
    node.receive(write, 0.2)
    answers = [CODEC.decode(o.data) for o in node.take_outgoing() if o.dest == 1]
    assert [(a.request, a.name, a.proposal) for a in answers] == [(1, "/x", None), (2, "/y", None)]
    assert node.variables() == [] and node.stats.filtered["undeclared"] == 2
    node.declare("/x", Distribution.MONOTONIC_ACCEPTS)     # a remote read declared nothing for it
    node.declare("/y", Distribution.LOCAL)
    node.receive(CODEC.encode(Write(1, CODEC.message_id(5, 1), 3, "/y", 5, None)), 0.3)
    assert node.own("/y", 0.3) == 5                        # once declared, writes are served


# ---------------------------------------------------------------------------------- memory


MB = 2**20


@pytest.mark.parametrize("attack, senders, variables, refused, bound_mb", [
    # one sender: at most max_sender_variables names, or max_sender_bytes of values
    ("names", 1, 1024, "sender-variables", 4.0),
    ("values", 1, 34, "sender-bytes", 2.0 + 1.0),
    # one packet from each of as many senders: at most max_peers senders and max_held_bytes
    ("names", 20_000, 1024, "peers", 16.0),
    ("values", 2_000, 278, "held-bytes", 16.0 + 8.0),
])
def test_memory_under_the_issues_floods_is_bounded(attack, senders, variables, refused, bound_mb):
    """The issue measured 42 MB after 20,000 names and 124 MB after 2,000 60 kB packets; the
    bounds here follow from the limits (footprint limits plus at most max_tasks engagement
    updates, about 1.5 kB each)."""
    result = flood(attack, senders)
    assert result["variables"] == variables
    assert refused in result["dropped"] or refused in result["filtered"]
    assert result["held_mb"] < bound_mb


@pytest.mark.parametrize("attack", ["retransmissions", "expiries"])
def test_repeated_and_far_expiring_proposals_hold_constant_state(attack):
    small, large = flood(attack, 1, packets=500), flood(attack, 1, packets=4000)
    assert small["dropped"] == large["dropped"] == {}
    assert large["held_mb"] - small["held_mb"] < 0.01 and large["held_mb"] < 0.1


def test_expiry_timers_of_replaced_proposals_do_not_pile_up():
    node = Node(1, CONFIG)
    drive(node, [command(9, "/x", k, 1 + k, validity=1e9) for k in range(5000)])
    assert node.holding().timers < 300
