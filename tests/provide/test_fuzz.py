"""Fuzzing: mutated real packets into nodes that run every prototype (docs/provide.md "Limits").

A team of three runs all the prototypes of provide/prototypes (a reliable whiteboard, a
single-writer whiteboard, a strict mutex, an election, a task list, Paxos, and a causally
dependent pair) while every datagram is captured. Structure-aware mutations of those captured
packets (values nested deep, huge and boundary integers, values of the wrong type, message types
and fields swapped, names and senders changed, values transplanted between prototypes, bytes cut
or flipped) are then injected among the real traffic. Nothing may escape from the nodes or the
simulated medium, every packet must be counted, the stores must stay within the limits, the
clocks synchronised, and afterwards fresh instances of every prototype must reach agreement.
Hypothesis drives the same mutations into a single node, so that a failure shrinks to the
smallest mutation of the smallest packet.
"""

from __future__ import annotations

import copy
import gc
import math
import random
import tracemalloc
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

import msgpack
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from provide import (Acceptance, Decision, Distribution, DropReason, Node, NodeConfig, SimNetwork,
                     UniformChannel)
from provide.prototypes import (Election, Mutex, Paxos, TaskList, Whiteboard, dependent_decision)
from provide.proposal import shape
from provide.wire import MAX_INT

AGENTS = (1, 2, 3)
#: Small limits, so that the fuzz reaches every one of them within the run.
CONFIG = NodeConfig(heartbeat_period=0.2, max_peer_period=1.0, max_missed=10, max_peers=12,
                    max_variables=150, max_sender_variables=40, max_sender_bytes=100_000,
                    max_held_bytes=250_000, max_tasks=256)
#: A stranger's forged heartbeats keep it in the team for at most this long (its link's loss
#: estimate, pushed up by forged sequence numbers, allows max_missed missed heartbeats).
PHANTOM_TIME = (CONFIG.max_missed + 0.5) * CONFIG.max_peer_period

# ---------------------------------------------------------------------------------- the team


class RecordingNode(Node):
    """A node whose outgoing datagrams are also kept in ``capture`` (the packets to mutate)."""

    def __init__(self, agent: int, capture: list[bytes]) -> None:
        super().__init__(agent, CONFIG)
        self.capture: list[bytes] | None = capture

    def take_outgoing(self):  # type: ignore[no-untyped-def]
        out = super().take_outgoing()
        if self.capture is not None:
            self.capture.extend(o.data for o in out)
        return out


class Apps:
    """One agent's handles on every prototype, under names tagged ``tag``."""

    def __init__(self, node: Node, tag: str, now: float) -> None:
        self.node = node
        self.board = Whiteboard(node, f"/{tag}/board", reliable=True)
        self.passes = Whiteboard(node, f"/{tag}/pass", writer=1)
        self.mutex = Mutex(node, f"/{tag}/lock", lease=1.0, now=now)
        self.election = Election(node, f"/{tag}/leader")
        self.tasks = TaskList(node, f"/{tag}/tasks")
        self.paxos = Paxos(node, f"/{tag}/plan", acceptors=AGENTS, retry=0.3)
        self.x, self.y = f"/{tag}/x", f"/{tag}/y"
        for name in (self.x, self.y):
            node.declare(name, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)


@dataclass
class Run:
    net: SimNetwork
    nodes: dict[int, RecordingNode]
    captured: list[bytes]
    apps: dict[str, dict[int, Apps]] = field(default_factory=dict)
    injected: dict[int, int] = field(default_factory=lambda: {a: 0 for a in AGENTS})
    violations: list[tuple[float, list[int]]] = field(default_factory=list)

    def now(self, agent: int) -> float:
        return self.net.local_time(agent)

    def stop_capture(self) -> None:
        for node in self.nodes.values():
            node.capture = None


def team(seed: int) -> Run:
    net = SimNetwork(seed=seed, channel=UniformChannel(loss=0.05, delay=0.010, diversity=0.002))
    captured: list[bytes] = []
    nodes = {a: RecordingNode(a, captured) for a in AGENTS}
    for node in nodes.values():
        net.add(node)
    return Run(net, nodes, captured)


def install(run: Run, tag: str) -> dict[int, Apps]:
    apps = {a: Apps(run.nodes[a], tag, run.now(a)) for a in AGENTS}
    run.apps[tag] = apps
    return apps


def exercise(run: Run, tag: str, start: float) -> None:
    """Use every prototype of ``tag`` once, the way its pattern is meant to be used."""
    apps, net, now = run.apps[tag], run.net, run.now
    net.at(start, lambda: apps[2].board.post(f"board-{tag}", now(2)))
    for k in range(5):                     # a stream at 10 Hz: fire-and-forget, copies get lost
        net.at(start + 0.1 * k, lambda: apps[1].passes.post(f"pass-{tag}", now(1)))
    for a in AGENTS:
        net.at(start + 0.1, lambda a=a: apps[a].election.start(now(a)))
    net.at(start + 0.2, lambda: apps[1].tasks.add({"do": "search"}, now(1)))
    net.at(start + 0.2, lambda: apps[3].tasks.add({"do": "rescue"}, now(3)))
    for a in (2, 3):
        net.at(start + 0.3, lambda a=a: apps[a].paxos.propose(f"plan-{a}", now(a)))
    net.at(start + 0.4, lambda: run.nodes[1].propose(apps[1].x, "formation", now(1)))
    net.at(start + 1.2, lambda: run.nodes[3].propose(apps[3].y, "positions", now(3)))
    net.at(start + 0.5, lambda: apps[1].mutex.request(now(1)))
    net.at(start + 1.0, lambda: apps[2].mutex.request(now(2)))
    net.at(start + 1.8, lambda: apps[1].mutex.release(now(1)))

    def poll() -> None:
        for a in AGENTS:
            apps[a].paxos.poll(now(a))
        holding = [a for a in AGENTS if apps[a].mutex.held(now(a))]
        if len(holding) > 1:
            run.violations.append((net.now, holding))

    net.every(0.02, poll, start=start)


def agreement(run: Run, tag: str) -> dict[str, bool]:
    """Which prototypes of ``tag`` reached the agreement :func:`exercise` asks for."""
    apps, now = run.apps[tag], run.now
    tasks = [sorted((t.id, str(t.payload)) for t in apps[a].tasks.items(now(a))) for a in AGENTS]
    winners = {apps[a].election.winner(now(a)) for a in AGENTS}
    learned = {apps[a].paxos.learned for a in AGENTS if apps[a].paxos.chosen}
    return {
        "whiteboard": all(apps[a].board.read(now(a)) == f"board-{tag}" for a in AGENTS),
        "single-writer": all(apps[a].passes.read(now(a)) == f"pass-{tag}" for a in AGENTS),
        "election": len(winners) == 1 and None not in winners,
        "tasks": tasks[0] == tasks[1] == tasks[2] and len(tasks[0]) == 2,
        "paxos": all(apps[a].paxos.chosen for a in AGENTS) and len(learned) == 1,
        "causal": all(dependent_decision(run.nodes[a], apps[a].x, apps[a].y, now(a)) == "positions"
                      for a in AGENTS),
        "mutex": apps[2].mutex.held(now(2)) and not any(apps[a].mutex.held(now(a)) for a in (1, 3)),
    }


# ---------------------------------------------------------------------------------- mutations

HUGE = [0, 1, -1, 2**16, 2**31, 2**32, 2**40, 2**45, 2**45 + 1, 2**46, 2**47 - 5, 2**47, 2**48,
        2**62, MAX_INT, 2**64 - 1, -2**63]
FLOATS = [math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, -0.0, 3.15e8, 1e18]
OTHER = ["", "/", "/x", "no-slash", "/a" * 200, "\U0001F600", b"", b"\x00" * 8,
         msgpack.ExtType(5, b"x"), None, True, False, [], {}, {1: 2}, {"k": [1, 2]}, [1] * 3000,
         "x" * 30_000]
DEPTHS = [1, 31, 32, 33, 64, 900, 1500]        # msgpack itself refuses beyond about 1000
TYPES = list(range(0, 10)) + [255]
SENDERS = [0, 1, 2, 3, 4, 9, 65534, 65535, 65536]
MARKER = "@deep@"


def _containers(raw: Any) -> list[tuple[Any, Any]]:
    """(container, key) of every slot in ``raw``, breadth first and bounded."""
    slots: list[tuple[Any, Any]] = []
    level = [raw]
    while level and len(slots) < 400:
        below = []
        for node in level:
            keys = range(len(node)) if isinstance(node, list) else list(node)
            for key in keys:
                slots.append((node, key))
                if isinstance(node[key], (list, dict)):
                    below.append(node[key])
        level = below
    return slots


def mutate(raw: list[Any], ops: list[tuple[int, int, int]], donors: list[bytes]) -> bytes:
    """Apply ``ops`` (kind, where, what) to the decoded packet ``raw`` and encode the result;
    values are transplanted from a fresh decoding of one of the ``donors`` packets."""
    deep: bytes | None = None
    for kind, where, what in ops:
        slots = _containers(raw)
        container, key = slots[where % len(slots)]
        if kind == 0:                                         # a boundary or huge integer
            container[key] = HUGE[what % len(HUGE)]
        elif kind == 1:                                       # a float where anything was
            container[key] = FLOATS[what % len(FLOATS)]
        elif kind == 2:                                       # a value of another type
            container[key] = copy.deepcopy(OTHER[what % len(OTHER)])
        elif kind == 3:                                       # nesting, deep or not
            depth = DEPTHS[what % len(DEPTHS)]
            if depth > 100:
                deep = b"\x91" * depth + msgpack.packb(container[key], use_bin_type=True)
                container[key] = MARKER
            else:
                for _ in range(depth):
                    container[key] = [container[key]]
        elif kind == 4:                                       # the message type swapped
            raw[1] = TYPES[what % len(TYPES)]
        elif kind == 5:                                       # another sender, id and all (or version)
            sender = SENDERS[what % len(SENDERS)] if what % 3 else 1 + what * 7919 % 65535
            raw[2 if what % 5 else 0] = sender
            if len(raw) > 4 and raw[1] in (2, 3, 5, 6, 7) and type(raw[4]) is int and 0 < sender < 2**16:
                raw[4] = (raw[4] >> 16 << 16) | sender
        elif kind == 6 and isinstance(container, list) and len(container) > 1:   # fields swapped
            other = what % len(container)
            container[key], container[other] = container[other], container[key]
        elif kind == 7 and isinstance(container, list):       # a field dropped or added
            if what % 2 and container:
                del container[key]
            else:
                container.insert(key, copy.deepcopy(OTHER[what % len(OTHER)]))
        elif kind == 8:                                       # a name, maybe a new one
            names = [x for x in raw if isinstance(x, str) and x.startswith("/")]
            if names:
                index = raw.index(names[0])
                raw[index] = f"/fuzz/{what % 500}" if what % 3 else names[0] + "/sub"
        elif kind == 9:                                       # a value from another packet
            donor = msgpack.unpackb(donors[what % len(donors)], raw=False, strict_map_key=False)
            container[key] = donor[where % len(donor)]
        elif kind == 10:                                      # a lamport time pushed ahead
            if len(raw) > 4 and type(raw[4]) is int:
                raw[4] = (raw[4] + (HUGE[what % len(HUGE)] << 16)) & (2**64 - 1)
        elif kind == 11:                                      # another run of the sender
            if len(raw) > 3:
                raw[3] = what + 2 if what % 2 else HUGE[what % len(HUGE)]
    try:
        data = msgpack.packb(raw, use_bin_type=True)
    except (OverflowError, ValueError, TypeError):
        return msgpack.packb(["unpackable"], use_bin_type=True)
    if deep is not None:
        data = data.replace(msgpack.packb(MARKER), deep, 1)
    return data


def corrupt(data: bytes, rng: random.Random) -> bytes:
    """Byte-level damage on top: cut, flipped or padded."""
    choice = rng.randrange(4)
    if choice == 0 and len(data) > 1:
        return data[: rng.randrange(1, len(data))]
    if choice == 1:
        buffer = bytearray(data)
        for _ in range(rng.randrange(1, 4)):
            buffer[rng.randrange(len(buffer))] = rng.randrange(256)
        return bytes(buffer)
    if choice == 2:
        return data + bytes(rng.randrange(256) for _ in range(rng.randrange(1, 8)))
    return data


#: Mutations that keep a packet valid but hostile (a stranger, a new name, a transplanted
#: value, a time far ahead), drawn alone for a share of the packets so that the limits behind
#: decoding are reached too.
HOSTILE = (2, 5, 8, 9, 10)


def random_ops(rng: random.Random) -> list[tuple[int, int, int]]:
    if rng.random() < 0.4:
        return [(rng.choice(HOSTILE), rng.randrange(1000), rng.randrange(1000)) for _ in range(rng.randrange(1, 3))]
    return [(rng.randrange(12), rng.randrange(1000), rng.randrange(1000)) for _ in range(rng.randrange(1, 4))]


def decoded(captured: list[bytes]) -> list[list[Any]]:
    return [msgpack.unpackb(d, raw=False, strict_map_key=False) for d in captured]


# ---------------------------------------------------------------------------------- checks


def spread(run: Run) -> float:
    clocks = [run.nodes[a].sync_time(run.now(a)) for a in AGENTS]
    return max(clocks) - min(clocks)


def accounted(node: Node) -> int:
    s = node.stats
    return (sum(s.dropped.values()) + sum(s.received.values())
            + sum(s.filtered[k] for k in ("own", "closed", "old-incarnation", "new-incarnation")))


def check_node(node: Node, now: float) -> None:
    """The store is consistent and within the limits, whatever arrived."""
    c = node.config
    held = node.holding()
    assert held.peers <= c.max_peers
    assert held.remote_bytes <= c.max_held_bytes and held.largest_sender <= c.max_sender_bytes
    assert held.variables <= c.max_variables + 32               # the applications' own count too
    assert held.timers < 4 * c.max_tasks + 256
    assert node.lamport < node.codec.max_lamport
    for name in node.variables():
        for agent, proposal in node.proposals(name, now).items():
            assert proposal.agent == agent and proposal.lamport <= node.lamport
            if not proposal.empty:
                assert shape(proposal.value, c.max_depth) is not None
                assert len(msgpack.packb(proposal.value, use_bin_type=True)) <= node.codec.max_value


# ---------------------------------------------------------------------------------- tests

PACKETS = 20_000


def test_mutated_packets_among_real_traffic_leave_every_prototype_working():
    """20,000 mutated packets over 10 s into a team running every prototype: nothing escapes,
    every packet is counted, the stores stay within their limits and the clocks together, and
    fresh instances of every prototype then reach agreement as in a clean run."""
    rng = random.Random(7)
    run = team(seed=7)
    install(run, "g1")
    run.net.run_until(1.0)
    exercise(run, "g1", 1.0)
    run.net.run_until(4.0)
    run.stop_capture()
    captured = run.captured
    assert len(captured) > 200
    assert agreement(run, "g1") == dict.fromkeys(agreement(run, "g1"), True)   # the clean run agrees

    memory: list[int] = []
    for k in range(PACKETS):
        when = 4.0 + 10.0 * k / PACKETS
        agent = rng.choice(AGENTS)
        source = rng.randrange(len(captured))
        data = mutate(decoded([captured[source]])[0], random_ops(rng), captured)
        if rng.random() < 0.2:
            data = corrupt(data, rng)
        run.injected[agent] += 1
        run.net.at(when, lambda agent=agent, data=data: run.nodes[agent].receive(data, run.now(agent)))
        if k % 5000 == 4999:
            run.net.at(when, lambda: (gc.collect(), memory.append(tracemalloc.get_traced_memory()[0])))
    for start in (5.0, 8.0, 11.0):                          # real traffic goes on meanwhile
        run.net.at(start, lambda start=start: run.apps["g1"][2].board.post(f"again-{start}", run.now(2)))
        run.net.at(start + 0.5, lambda: run.apps["g1"][3].mutex.request(run.now(3)))
        run.net.at(start + 1.5, lambda: run.apps["g1"][3].mutex.release(run.now(3)))
    tracemalloc.start()
    try:
        run.net.run_until(14.0)
    finally:
        tracemalloc.stop()

    for a, node in run.nodes.items():
        delivered = run.net.counters[a].delivered
        assert accounted(node) == sum(delivered.values()) + run.injected[a]
        check_node(node, run.now(a))
    dropped = sum((run.nodes[a].stats.dropped for a in AGENTS), start=Counter())
    for reason in (DropReason.MALFORMED, DropReason.TRUNCATED, DropReason.INVALID_FIELD,
                   DropReason.UNKNOWN_TYPE, DropReason.VERSION, DropReason.TOO_DEEP,
                   DropReason.LAMPORT_JUMP, DropReason.LAMPORT_RANGE):
        assert dropped[reason] > 0, reason                    # the fuzz reached every check
    assert all(run.nodes[a].stats.filtered["new-incarnation"] > 0 for a in AGENTS)   # forged restarts
    # memory: the nodes' state reached its limits early; the second half adds nothing per packet
    assert len(memory) == 4 and memory[3] - memory[1] < 256 * 1024
    assert not run.violations                                 # mutual exclusion held throughout

    run.net.run_until(14.0 + PHANTOM_TIME)                    # forged members time out
    assert all(run.nodes[a].team(run.now(a)) == set(AGENTS) for a in AGENTS)
    # Strangers' heartbeats with plausible clocks (within max_clock_step) are averaged in like a
    # newcomer's and drag the team's time; backward corrections are slewed at half speed, so
    # the clocks meet again within twice the drag, which a step bounds per heartbeat.
    while spread(run) > 0.005:
        assert run.net.now < 14.0 + PHANTOM_TIME + 4 * CONFIG.max_clock_step
        run.net.run_until(run.net.now + 0.5)
    install(run, "g2")
    start = run.net.now + 1.0
    run.net.run_until(start)
    exercise(run, "g2", start)
    run.net.run_until(start + 4.0)
    assert agreement(run, "g2") == dict.fromkeys(agreement(run, "g2"), True)
    assert not run.violations


# -- Hypothesis: the same mutations into one node, shrinking to the smallest failing packet

_CAPTURE: list[bytes] = []


def capture() -> list[bytes]:
    """The packets of a short clean run (computed once)."""
    if not _CAPTURE:
        run = team(seed=3)
        install(run, "h")
        run.net.run_until(1.0)
        exercise(run, "h", 1.0)
        run.net.run_until(3.0)
        _CAPTURE.extend(run.captured)
    return _CAPTURE


def lone_node() -> Node:
    """Agent 1 with every prototype declared and the capture replayed into it."""
    node = Node(1, CONFIG)
    Apps(node, "h", 0.0)
    now = 0.0
    for data in capture()[:400]:
        now += 0.005
        node.receive(data, now)
        node.wake(now)
    return node


mutation = st.tuples(st.integers(0, 11), st.integers(0, 999), st.integers(0, 999))
packet = st.tuples(st.integers(0, 10**6), st.lists(mutation, min_size=1, max_size=3), st.booleans(),
                   st.integers(0, 2**32))


@settings(max_examples=150, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(packet, min_size=10, max_size=40))
def test_hypothesis_mutations_into_one_node_never_escape(packets):
    captured = capture()
    node = lone_node()
    before = accounted(node)
    now = 3.0
    for source, ops, cut, seed in packets:
        data = mutate(decoded([captured[source % len(captured)]])[0], ops, captured)
        if cut:
            data = corrupt(data, random.Random(seed))
        now += 0.003
        node.receive(data, now)
        node.wake(now)
        node.take_outgoing()
    assert accounted(node) - before == len(packets)
    check_node(node, now)
