"""A deterministic discrete-event broadcast medium in virtual time (docs/design.md, "Time").

``SimNetwork`` drives sans-I/O nodes: it delivers every datagram and fires every protocol timer
and application callback at its exact virtual time, in time order, so a 12 ms resend timer is
honoured inside a 100 ms simulation step. Each agent reads its own local clock, which may start
offset and drift against virtual time. All randomness (loss, delay) comes from one seeded
generator, and ties are broken by insertion order, so a seed fixes the whole run.

A :class:`Channel` decides who receives a transmission, which copies are lost and when the others
arrive; :class:`UniformChannel` is the default, and the traffic radio is another.
"""

from __future__ import annotations

import heapq
import math
import random
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

from .node import Node, Outgoing
from .wire import MsgType

_DELIVER = 0
_WAKE = 1
_CALL = 2


@dataclass(frozen=True)
class LocalClock:
    """An agent's local clock: ``local = offset + (1 + drift) * virtual``."""

    offset: float = 0.0
    drift: float = 0.0

    def local(self, virtual: float) -> float:
        return self.offset + (1.0 + self.drift) * virtual

    def virtual(self, local: float) -> float:
        return (local - self.offset) / (1.0 + self.drift)


@dataclass(frozen=True)
class LinkModel:
    """Loss probability and Laplace delay (mean, diversity) of one link, in seconds."""

    loss: float = 0.0
    delay: float = 0.001
    diversity: float = 0.0

    def __post_init__(self) -> None:
        if not 0.0 <= self.loss <= 1.0:
            raise ValueError(f"link loss must lie in [0, 1], got {self.loss}")
        if self.delay < 0.0 or self.diversity < 0.0:
            raise ValueError(f"link delay and diversity must be >= 0, got {self.delay}, {self.diversity}")


def laplace_delay(rng: random.Random, mean: float, diversity: float) -> float:
    """A Laplace(mean, diversity) sample (eq. 7.11), truncated at zero."""
    if diversity <= 0.0:
        return mean
    u = rng.random() - 0.5
    sample = mean - diversity * math.copysign(1.0, u) * math.log(1.0 - 2.0 * abs(u))
    return max(sample, 0.0)


class Channel(Protocol):
    """Who receives a transmission, which copies arrive, and when."""

    def transmit(self, net: SimNetwork, sender: int, dest: int | None, size: int) -> list[tuple[int, float]]:
        """``(receiver, arrival virtual time)`` for every copy that is not lost."""
        ...


class UniformChannel:
    """Independent per-receiver loss and Laplace delay, optional bit rate and range.

    With a bit rate, a sender's radio sends one frame at a time, so frames queue behind each
    other and arrive after their serialisation time plus the propagation delay. With a range,
    only agents whose positions (``SimNetwork.set_position``) lie within it receive.
    """

    def __init__(self, loss: float = 0.0, delay: float = 0.001, diversity: float = 0.0,
                 bitrate: float | None = None, range_m: float | None = None) -> None:
        self.default = LinkModel(loss, delay, diversity)
        self.bitrate = bitrate
        self.range_m = range_m
        self._links: dict[tuple[int, int], LinkModel] = {}
        self._busy: dict[int, float] = {}

    def set_link(self, a: int, b: int, model: LinkModel) -> None:
        """Override the model of the (symmetric) link between ``a`` and ``b``."""
        self._links[(min(a, b), max(a, b))] = model

    def link(self, a: int, b: int) -> LinkModel:
        return self._links.get((min(a, b), max(a, b)), self.default)

    def receivers(self, net: SimNetwork, sender: int, dest: int | None) -> list[int]:
        candidates = [dest] if dest is not None else [a for a in net.agents if a != sender]
        if self.range_m is None:
            return [a for a in candidates if a in net.nodes]
        return [a for a in candidates if a in net.nodes and net.distance(sender, a) <= self.range_m]

    def departure(self, net: SimNetwork, sender: int, size: int) -> float:
        """When the frame has left the sender's radio."""
        if self.bitrate is None:
            return net.now
        start = max(net.now, self._busy.get(sender, 0.0))
        end = start + 8.0 * size / self.bitrate
        self._busy[sender] = end
        return end

    def transmit(self, net: SimNetwork, sender: int, dest: int | None, size: int) -> list[tuple[int, float]]:
        departure = self.departure(net, sender, size)
        rng = net.rng
        arrivals = []
        for receiver in self.receivers(net, sender, dest):
            model = self.link(sender, receiver)
            if model.loss > 0.0 and rng.random() < model.loss:
                continue
            arrivals.append((receiver, departure + laplace_delay(rng, model.delay, model.diversity)))
        return arrivals


@dataclass
class AgentCounters:
    """Per-agent traffic, by message type: sent (a broadcast counts once) and delivered."""

    sent: Counter[MsgType] = field(default_factory=Counter)
    sent_bytes: Counter[MsgType] = field(default_factory=Counter)
    delivered: Counter[MsgType] = field(default_factory=Counter)
    delivered_bytes: Counter[MsgType] = field(default_factory=Counter)

    @property
    def messages(self) -> int:
        return sum(self.sent.values())

    @property
    def bytes(self) -> int:
        return sum(self.sent_bytes.values())


class SimNetwork:
    """Discrete-event medium. ``run_until(t)`` processes every event up to virtual time ``t``."""

    def __init__(self, seed: int = 0, channel: Channel | None = None) -> None:
        self.rng = random.Random(seed)
        self.channel: Channel = channel if channel is not None else UniformChannel()
        self.now = 0.0
        self.nodes: dict[int, Node] = {}
        self.clocks: dict[int, LocalClock] = {}
        self.positions: dict[int, tuple[float, float]] = {}
        self.counters: dict[int, AgentCounters] = {}
        self.deliveries = 0
        self._queue: list[tuple[float, int, int, int, object]] = []
        self._seq = 0
        self._wake_at: dict[int, float] = {}
        self._dirty: dict[int, None] = {}
        self._decoded: dict[tuple[int, int, int, int], dict[bytes, object]] = {}
        self._in_flight: dict[bytes, int] = {}

    @property
    def agents(self) -> list[int]:
        return list(self.nodes)

    # ------------------------------------------------------------------ membership

    def add(self, node: Node, clock: LocalClock | None = None,
            position: tuple[float, float] | None = None) -> None:
        """Join ``node`` at the current virtual time (its local clock must already read
        ``clock.local(now)`` or earlier)."""
        if node.id in self.nodes:
            raise ValueError(f"agent {node.id} is already on the network")
        self.nodes[node.id] = node
        self.clocks[node.id] = clock or LocalClock()
        self.counters.setdefault(node.id, AgentCounters())
        if position is not None:
            self.positions[node.id] = position
        codec = node.codec
        layout = (codec.id_bits, codec.max_packet, codec.max_list, codec.max_depth)
        codec.share_decoded(self._decoded.setdefault(layout, {}))  # type: ignore[arg-type]
        node.set_driver(self._mark)
        self._mark(node)
        self._flush()

    def remove(self, agent: int) -> Node:
        """Take an agent off the medium at once (a crash, or leaving the simulation)."""
        node = self.nodes.pop(agent)
        node.set_driver(None)
        self.clocks.pop(agent, None)
        self.positions.pop(agent, None)
        self._wake_at.pop(agent, None)
        self._dirty.pop(agent, None)
        return node

    def set_position(self, agent: int, position: tuple[float, float]) -> None:
        self.positions[agent] = position

    def distance(self, a: int, b: int) -> float:
        pa = self.positions.get(a)
        pb = self.positions.get(b)
        if pa is None or pb is None:
            return math.inf
        return math.hypot(pa[0] - pb[0], pa[1] - pb[1])

    def local_time(self, agent: int) -> float:
        """``agent``'s local clock reading at the current virtual time."""
        return self.clocks[agent].local(self.now)

    # ------------------------------------------------------------------ scheduling

    def at(self, time: float, callback: Callable[[], None]) -> None:
        """Run application code at virtual ``time``; node output it causes is sent then."""
        self._push(max(time, self.now), _CALL, 0, callback)

    def every(self, period: float, callback: Callable[[], None], start: float | None = None) -> None:
        """Run ``callback`` every ``period`` seconds of virtual time from ``start``."""
        if period <= 0.0:
            raise ValueError(f"period must be positive, got {period}")

        def tick(when: float) -> Callable[[], None]:
            def run() -> None:
                callback()
                self._push(when + period, _CALL, 0, tick(when + period))
            return run

        first = self.now if start is None else start
        self._push(first, _CALL, 0, tick(first))

    def run_until(self, time: float) -> None:
        """Process every delivery, timer and callback due up to virtual ``time``."""
        self._flush()
        queue = self._queue
        nodes = self.nodes
        while queue and queue[0][0] <= time:
            when, _, kind, agent, payload = heapq.heappop(queue)
            self.now = when
            if kind == _DELIVER:
                node = nodes.get(agent)
                data, message_type = payload  # type: ignore[misc]
                if node is not None:
                    counters = self.counters[agent]
                    counters.delivered[message_type] += 1
                    counters.delivered_bytes[message_type] += len(data)
                    self.deliveries += 1
                    node.receive(data, self.clocks[agent].local(when))
                self._arrived(data)
            elif kind == _WAKE:
                if self._wake_at.get(agent) == when:
                    del self._wake_at[agent]
                    node = nodes[agent]
                    node.wake(self.clocks[agent].local(when))
                    self._dirty[agent] = None
            else:
                payload()  # type: ignore[operator]
            if self._dirty:
                self._flush()
        if time > self.now:
            self.now = time

    def run_for(self, duration: float) -> None:
        self.run_until(self.now + duration)

    # ------------------------------------------------------------------ internals

    def _push(self, when: float, kind: int, agent: int, payload: object) -> None:
        self._seq += 1
        heapq.heappush(self._queue, (when, self._seq, kind, agent, payload))

    def _mark(self, node: Node) -> None:
        if node.id in self.nodes:
            self._dirty[node.id] = None

    def _flush(self) -> None:
        while self._dirty:
            agent = next(iter(self._dirty))
            del self._dirty[agent]
            node = self.nodes.get(agent)
            if node is None:
                continue
            for out in node.take_outgoing():
                self._send(agent, out)
            local = node.next_wakeup()
            if local is not None:
                when = max(self.clocks[agent].virtual(local), self.now)
                scheduled = self._wake_at.get(agent)
                if scheduled is None or when < scheduled:
                    self._wake_at[agent] = when
                    self._push(when, _WAKE, agent, None)

    def _send(self, sender: int, out: Outgoing) -> None:
        counters = self.counters[sender]
        counters.sent[out.kind] += 1
        counters.sent_bytes[out.kind] += len(out.data)
        arrivals = self.channel.transmit(self, sender, out.dest, len(out.data))
        payload = (out.data, out.kind)
        for receiver, when in arrivals:
            self._push(when, _DELIVER, receiver, payload)
        if arrivals:
            self._in_flight[out.data] = self._in_flight.get(out.data, 0) + len(arrivals)
            for cache in self._decoded.values():
                cache.setdefault(out.data, None)

    def _arrived(self, data: bytes) -> None:
        """One copy of ``data`` arrived; after the last, its shared decoding is let go."""
        left = self._in_flight[data] - 1
        if left:
            self._in_flight[data] = left
            return
        del self._in_flight[data]
        for cache in self._decoded.values():
            cache.pop(data, None)
