"""Builders for small teams of nodes on the simulated medium."""

from __future__ import annotations

from collections.abc import Sequence

import pytest

from provide import LocalClock, Node, NodeConfig, SimNetwork, UniformChannel


class Team:
    """A SimNetwork with nodes 1..n and helpers that read each node at its own local time."""

    def __init__(self, n: int, loss: float = 0.0, delay: float = 0.010, diversity: float = 0.001,
                 seed: int = 1, config: NodeConfig | None = None,
                 clocks: Sequence[LocalClock] | None = None) -> None:
        self.net = SimNetwork(seed=seed, channel=UniformChannel(loss, delay, diversity))
        self.config = config or NodeConfig(heartbeat_period=0.2)
        self.nodes = {i: Node(i, self.config) for i in range(1, n + 1)}
        for k, node in enumerate(self.nodes.values()):
            self.net.add(node, clock=clocks[k] if clocks else None)

    def __getitem__(self, agent: int) -> Node:
        return self.nodes[agent]

    def now(self, agent: int) -> float:
        return self.net.local_time(agent)

    def run(self, until: float) -> None:
        self.net.run_until(until)

    def propose(self, agent: int, name: str, value, **kw) -> None:
        self.nodes[agent].propose(name, value, self.now(agent), **kw)

    def decide(self, agent: int, name: str):
        return self.nodes[agent].decide(name, self.now(agent))

    def values(self, agent: int, name: str) -> dict[int, object]:
        return {a: p.value for a, p in self.nodes[agent].proposals(name, self.now(agent)).items()}

    def declare_all(self, name: str, *args) -> None:
        for node in self.nodes.values():
            node.declare(name, *args)


@pytest.fixture
def team_of():
    return Team
