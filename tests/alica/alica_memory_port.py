"""Test double of the engine's port: an in-process medium with seeded loss.

It models what the PROViDE binding provides, so the engine can be tested in isolation: each
agent's current value per message kind is offered to every other agent when published and, for
every kind except plan trees (which the engine republishes itself), again at every
:meth:`MemoryHub.resend` until that receiver has it, as PROViDE's monotonic distribution resends
until acknowledged. Links can be cut to model agents out of range.
"""

from __future__ import annotations

import random
from collections.abc import Iterable

from alica import Engine
from alica.messages import MessageKind, Payload, Received


class MemoryPort:
    def __init__(self, hub: MemoryHub, agent_id: int) -> None:
        self.hub = hub
        self.agent_id = agent_id
        self.inbox: list[Received] = []
        self.versions: dict[tuple[int, MessageKind], int] = {}
        self.published: list[tuple[MessageKind, Payload]] = []

    def publish(self, kind: MessageKind, payload: Payload, now: float) -> None:
        self.published.append((kind, payload))
        self.hub.publish(self.agent_id, kind, payload)

    def poll(self, now: float) -> list[Received]:
        out, self.inbox = self.inbox, []
        return out


class MemoryHub:
    def __init__(self, seed: int = 0, loss: float = 0.0) -> None:
        self.rng = random.Random(seed)
        self.loss = loss
        self.ports: dict[int, MemoryPort] = {}
        self.latest: dict[tuple[int, MessageKind], tuple[int, Payload]] = {}
        self.cut: set[frozenset[int]] = set()
        self.offered = 0
        self.lost = 0

    def port(self, agent_id: int) -> MemoryPort:
        port = self.ports[agent_id] = MemoryPort(self, agent_id)
        return port

    def publish(self, sender: int, kind: MessageKind, payload: Payload) -> None:
        version = self.latest.get((sender, kind), (0, None))[0] + 1
        self.latest[(sender, kind)] = (version, payload)
        for receiver in sorted(self.ports):
            if receiver != sender:
                self._offer(sender, kind, version, payload, self.ports[receiver])

    def resend(self) -> None:
        for (sender, kind), (version, payload) in sorted(self.latest.items(), key=lambda kv: (kv[0][0], kv[0][1].value)):
            if kind is MessageKind.PLAN_TREE:
                continue
            for receiver in sorted(self.ports):
                port = self.ports[receiver]
                if receiver != sender and port.versions.get((sender, kind), 0) < version:
                    self._offer(sender, kind, version, payload, port)

    def _offer(self, sender: int, kind: MessageKind, version: int, payload: Payload,
               port: MemoryPort) -> None:
        if frozenset((sender, port.agent_id)) in self.cut:
            return
        self.offered += 1
        if self.loss and self.rng.random() < self.loss:
            self.lost += 1
            return
        port.versions[(sender, kind)] = version
        port.inbox.append(Received(sender, kind, payload))


def run(engines: Iterable[Engine], hub: MemoryHub, start: float, stop: float, dt: float = 0.1) -> float:
    """Tick every engine (ascending id) every ``dt`` from ``start`` to ``stop``; returns the end time."""
    ordered = sorted(engines, key=lambda e: e.agent_id)
    steps = round((stop - start) / dt)
    t = start
    for k in range(steps + 1):
        t = start + k * dt
        for engine in ordered:
            engine.tick(t)
        hub.resend()
    return t
