"""The simulated medium: delivery order, serialisation, range, per-link models, counters."""

import pytest

from provide import (Distribution, LinkModel, LocalClock, MsgType, Node, NodeConfig, SimNetwork,
                     UniformChannel)


class Probe(UniformChannel):
    """Records every (sender, receiver, arrival) the channel produces."""

    def __init__(self, **kw):
        super().__init__(**kw)
        self.log = []

    def transmit(self, net, sender, dest, size):
        arrivals = super().transmit(net, sender, dest, size)
        self.log += [(sender, r, t, size, net.now) for r, t in arrivals]
        return arrivals


def test_serialisation_at_a_bit_rate_queues_frames():
    channel = Probe(delay=0.002, bitrate=1_000_000)
    net = SimNetwork(seed=1, channel=channel)
    a, b = Node(1), Node(2)
    net.add(a)
    net.add(b)
    net.at(1.0, lambda: (a.propose("/x", "p" * 1000, net.local_time(1)),
                         a.propose("/y", "q" * 1000, net.local_time(1))))
    net.run_until(1.5)
    frames = [entry for entry in channel.log if entry[0] == 1 and entry[4] == 1.0]
    assert len(frames) == 2
    first, second = frames
    assert first[2] == pytest.approx(1.0 + 8 * first[3] / 1e6 + 0.002)
    assert second[2] == pytest.approx(first[2] + 8 * second[3] / 1e6)      # waited for the first


def test_range_limits_who_hears_a_broadcast():
    net = SimNetwork(seed=1, channel=UniformChannel(delay=0.001, range_m=100.0))
    nodes = [Node(i, NodeConfig(heartbeat_period=0.1)) for i in (1, 2, 3)]
    for node, x in zip(nodes, (0.0, 80.0, 250.0)):
        net.add(node, position=(x, 0.0))
    net.run_until(2.0)
    assert nodes[0].team(net.local_time(1)) == {1, 2}
    assert nodes[2].team(net.local_time(3)) == {3}
    net.set_position(3, (150.0, 0.0))                  # now within range of agent 2 only
    net.run_until(4.0)
    assert nodes[1].team(net.local_time(2)) == {1, 2, 3}
    assert nodes[0].team(net.local_time(1)) == {1, 2}


def test_per_link_models_override_the_default():
    channel = UniformChannel(delay=0.001)
    channel.set_link(1, 3, LinkModel(loss=1.0))
    net = SimNetwork(seed=2, channel=channel)
    nodes = [Node(i, NodeConfig(heartbeat_period=0.1)) for i in (1, 2, 3)]
    for node in nodes:
        net.add(node)
    net.run_until(2.0)
    assert nodes[0].team(net.local_time(1)) == {1, 2}          # the 1-3 link is dead
    assert nodes[1].team(net.local_time(2)) == {1, 2, 3}
    with pytest.raises(ValueError, match="loss"):
        LinkModel(loss=1.5)


def test_counters_by_type_and_local_clocks():
    net = SimNetwork(seed=3, channel=UniformChannel(delay=0.001))
    a = Node(1, NodeConfig(heartbeat_period=0.5), now=100.0)
    b = Node(2, NodeConfig(heartbeat_period=0.5))
    net.add(a, clock=LocalClock(offset=100.0, drift=1e-4))
    net.add(b)
    a.declare("/x", Distribution.MONOTONIC_UPDATES)
    net.run_until(3.0)
    assert net.local_time(1) == pytest.approx(100.0 + 3.0 * (1 + 1e-4))
    net.at(3.0, lambda: a.propose("/x", 1, net.local_time(1)))
    net.run_until(4.0)
    assert net.counters[1].sent[MsgType.COMMAND] == 1 and net.counters[2].sent[MsgType.ACK] == 1
    assert net.counters[2].delivered[MsgType.COMMAND] == 1
    heartbeats = net.counters[1].sent[MsgType.HEARTBEAT]
    assert 7 <= heartbeats <= 9                        # every 0.5 s of a's own clock
    assert net.counters[1].bytes == sum(net.counters[1].sent_bytes.values())


def test_a_removed_agent_gets_nothing_more():
    net = SimNetwork(seed=4, channel=UniformChannel(delay=0.05))
    a, b = Node(1), Node(2)
    net.add(a)
    net.add(b)
    net.run_until(1.0)
    net.at(1.0, lambda: a.propose("/x", 1, net.local_time(1)))
    net.run_until(1.01)
    net.remove(2)                                      # the command is still in flight
    delivered = net.counters[2].delivered[MsgType.COMMAND]
    net.run_until(2.0)
    assert net.counters[2].delivered[MsgType.COMMAND] == delivered == 0
    with pytest.raises(ValueError, match="already"):
        net.add(a)
