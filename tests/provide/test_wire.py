import random

import msgpack
import pytest

from provide import EMPTY, Acceptance, Distribution, DropReason, Node, NodeConfig, Proposal
from provide.wire import (Ack, Bye, Codec, Command, Dropped, Heartbeat, Read, Response, ShortAck,
                          Write, microseconds, quantised)

codec = Codec()
P = Proposal(7, {"a": [1, 2.5, "x"]}, 12, 3.25, 9.0, Distribution.MONOTONIC_ACCEPTS, Acceptance.MOST_RECENT)
E = Proposal(7, EMPTY, 13, 3.5, None, Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER)
MID = codec.message_id(40, 7)

MESSAGES = [
    Heartbeat(7, 3, 0.5, 12.5, (2, 9), (41, 2**40), (0.1, 0.0)),
    Heartbeat(7, 1, 0.5, -0.000125),
    Command(7, MID, "/a/b", P, (), False),
    Command(7, MID, "/a/b", E, (2, 3), True),
    Ack(7, MID, "/a/b", 2, codec.message_id(5, 2), P, (1, 3), True),
    Ack(7, MID, "/a/b", 2, codec.message_id(5, 2), None, (), False),
    ShortAck(7, 2, codec.message_id(9, 2)),
    Read(7, MID, 40, "/x"),
    Write(7, MID, 40, "/x", [1, "two"], 5.0),
    Write(7, MID, 40, "/x", EMPTY, None),
    Response(7, MID, 40, "/x", P),
    Response(7, MID, 40, "/x", None),
    Bye(7),
    Bye(7, withdraw=True),
    Bye(7, incarnation=2**63 - 1),
    Command(7, MID, "/a/b", P, (), False, incarnation=1_700_000_000_123_456_789),
]


@pytest.mark.parametrize("message", MESSAGES, ids=lambda m: type(m).__name__)
def test_round_trip(message):
    assert codec.decode(codec.encode(message)) == message


def raw(*fields):
    return msgpack.packb(list(fields), use_bin_type=True)


@pytest.mark.parametrize("data, reason", [
    (b"\xc1", DropReason.MALFORMED),
    (b"\x93\x02", DropReason.TRUNCATED),
    (raw(4, 8, 7, 1, False) + b"\x00", DropReason.MALFORMED),
    (raw(1, 8, 7, False), DropReason.VERSION),                  # version 1: no incarnation
    (raw(2, 8, 7, 1, False), DropReason.VERSION),              # version 2: echoes by send time
    (raw(3, 8, 7, 1, False), DropReason.VERSION),              # version 3: times as floats
    (raw(5, 8, 7, 1, False), DropReason.VERSION),
    (raw(True, 8, 7, 1, False), DropReason.VERSION),
    (raw(4, 99, 7, 1, False), DropReason.UNKNOWN_TYPE),
    (raw(4, 8, 0, 1, False), DropReason.INVALID_FIELD),        # agent id 0
    (raw(4, 8, 7, 0, False), DropReason.INVALID_FIELD),        # incarnation 0
    (raw(4, 8, 7, "1", False), DropReason.INVALID_FIELD),
    (raw(4, 8, 7), DropReason.INVALID_FIELD),                  # no incarnation
    (raw(4, 8, 7, 1, False, "extra"), DropReason.INVALID_FIELD),
    (raw(4, 5, 7, 1, codec.message_id(3, 8), 3, "/x"), DropReason.INVALID_FIELD),   # id of another sender
    (raw(4, 5, 7, 1, MID, 3, "no-slash"), DropReason.INVALID_FIELD),
    (raw(4, 1, 7, 1, 1, 500_000, 10**6, [2], [1], [-1]), DropReason.INVALID_FIELD),    # negative hold
    (raw(4, 1, 7, 1, 1, 500_000, 10**6, [2], [1.0], [1]), DropReason.INVALID_FIELD),   # a float as a number
    (raw(4, 1, 7, 1, 1, 500_000, 10**6, [2, 3], [1], [1]), DropReason.INVALID_FIELD),  # an echo short
    (raw(4, 1, 7, 1, 1, 500_000, 1.0, [], [], []), DropReason.INVALID_FIELD),          # seconds, not µs
    (raw(4, 1, 7, 1, 1, 500_000, float("nan"), [], [], []), DropReason.INVALID_FIELD),
    (raw(4, 1, 7, 1, 1, 500_000, 2**64 - 1, [], [], []), DropReason.INVALID_FIELD),     # past the range
    (raw(4, 1, 7, 1, 1, 0, 10**6, [], [], []), DropReason.INVALID_FIELD),               # period zero
    (raw(4, 1, 7, 1, 1, 0.5, 1.0, 1.0, [], [], []), DropReason.INVALID_FIELD),          # version 3's layout
    (raw(4, 2, 7, 1, MID, "/x", [1, False, 0, 0, None, 9, 0], [], False), DropReason.INVALID_FIELD),
    (raw(4, 2, 7, 1, MID, "/x", [1, False, 0, 0.0, None, 2, 0], [], False), DropReason.INVALID_FIELD),
    (b"\x00" * 70000, DropReason.OVERSIZED),
    (raw(4, 2, 7, 1, MID, "/x", [1, False, 0, 0, None, 2, 0], [[1]], False), DropReason.INVALID_FIELD),
    (raw(4, 8, [1], 1), DropReason.INVALID_FIELD),
])
def test_invalid_packets_are_dropped_with_a_reason(data, reason):
    result = codec.decode(data)
    assert isinstance(result, Dropped) and result.reason is reason, result


def test_times_travel_in_whole_microseconds_and_read_back_exactly():
    assert codec.decode(codec.encode(Heartbeat(7, 1, 0.1, 12.3456784))).sync_time == 12.345678
    assert quantised(quantised(1 / 3)) == quantised(1 / 3) == 0.333333
    # a heartbeat with two echoes: 33 bytes (version 3's floats and local time made it 50)
    assert len(codec.encode(Heartbeat(7, 13, 0.1, 3.913, (3, 4), (9, 8), (0.088, 0.0879)))) == 33
    for bad in (float("nan"), float("inf"), 1e14):
        with pytest.raises(ValueError, match="beyond the wire's range"):
            microseconds(bad)


def test_a_nodes_own_proposal_is_the_copy_its_peers_read():
    node = Node(1, NodeConfig())
    node.declare("/x", Distribution.MONOTONIC_ACCEPTS)
    node.propose("/x", 1, 1 / 3, validity=2 / 3)
    own = node.proposals("/x", 1 / 3)[1]
    assert (own.decision_time, own.validity) == (0.333333, 0.666667)
    sent = [codec.decode(o.data) for o in node.take_outgoing()]
    assert [m.proposal for m in sent if isinstance(m, Command)] == [own]
    with pytest.raises(ValueError, match="beyond the wire's range"):
        node.propose("/x", 2, 0.5, validity=1e300)


def test_oversized_messages_are_refused_on_encode():
    small = Codec(max_packet=600)
    with pytest.raises(ValueError, match="packet limit"):
        small.encode(Command(7, MID, "/x", Proposal(7, "y" * 700, 1, 0.0, None,
                                                     Distribution.FIRE_AND_FORGET,
                                                     Acceptance.HAPPENED_AFTER), (), False))


def _consistent(node: Node) -> None:
    for name, var in node._vars.items():
        for agent, proposal in var.proposals.items():
            assert proposal.agent == agent
            assert proposal.lamport <= node.lamport
        own = var.proposals.get(node.id)
        assert own is None or own.agent == node.id


def test_fuzzed_packets_never_raise_and_leave_the_store_consistent():
    """>= 10,000 random and mutated packets into a node: all counted, none raised."""
    rng = random.Random(2024)
    node = Node(1, NodeConfig())
    node.declare("/x", Distribution.MONOTONIC_ACCEPTS)
    node.propose("/x", 1, 0.0)
    valid = [codec.encode(m) for m in MESSAGES]
    total = 12000
    now = 0.0
    for i in range(total):
        now += 0.001
        choice = i % 4
        if choice == 0:
            data = bytes(rng.randrange(256) for _ in range(rng.randrange(0, 80)))
        elif choice == 1:
            base = bytearray(rng.choice(valid))
            for _ in range(rng.randrange(1, 4)):
                base[rng.randrange(len(base))] = rng.randrange(256)
            data = bytes(base)
        elif choice == 2:
            base = rng.choice(valid)
            data = base[: rng.randrange(len(base))]
        else:
            data = raw(*[rng.choice([1, 2, 7, -1, 2**64 - 1, "x", "/x", None, [], [1.0], {}, 0.5, True])
                         for _ in range(rng.randrange(1, 10))])
        node.receive(data, now)
        node.wake(now)
        node.take_outgoing()
    accounted = (sum(node.stats.dropped.values()) + sum(node.stats.received.values())
                 + sum(node.stats.filtered[k] for k in ("own", "old-incarnation", "new-incarnation")))
    assert accounted == total
    assert sum(node.stats.dropped.values()) > total // 2
    assert {DropReason.MALFORMED, DropReason.TRUNCATED, DropReason.INVALID_FIELD} <= set(node.stats.dropped)
    _consistent(node)
    # the node still works: a fresh, valid command is stored and adopted
    fresh = Proposal(9, "after", 10**6, 0.0, None, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER)
    node.receive(codec.encode(Command(9, codec.message_id(10**6 + 1, 9), "/x", fresh, (), False)), now)
    assert node.own("/x", now) == "after"
