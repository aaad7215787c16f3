"""Auction-based task allocation (9.6): bids replicated through PROViDE, allocation follows them."""

from __future__ import annotations

import itertools

from provide import Node, NodeConfig, SimNetwork, UniformChannel

from alica import (AuctionHeuristic, AuctionSummand, Engine, EngineConfig, EntryPoint, Plan, Program,
                   Role, State, Task, Utility, WeightedSummand)
from alica.provide_port import AuctionBoard, ProvidePort

BIDS = {1: {"a": 0.2, "b": 0.9, "c": 0.4}, 2: {"a": 0.8, "b": 0.7, "c": 0.1}, 3: {"a": 0.7, "b": 0.1, "c": 0.6}}


def test_allocation_follows_replicated_bids() -> None:
    net = SimNetwork(seed=2, channel=UniformChannel(loss=0.3, delay=0.005, diversity=0.001))
    boards: dict[int, AuctionBoard] = {}
    engines: dict[int, Engine] = {}
    for agent in (1, 2, 3):
        node = Node(agent, NodeConfig(heartbeat_period=0.2, seed=2))
        net.add(node)
        boards[agent] = AuctionBoard(node, "/alica/auction/Tasks")
        summand = AuctionSummand(boards[agent], AuctionHeuristic.TASK_MAXIMA)
        tasks = Plan("Tasks", (State("S"),),
                     tuple(EntryPoint(t, Task(t), "S", 1, 1) for t in "abc"),
                     utility=Utility(0.0, (WeightedSummand(1.0, summand),), threshold=0.05))
        top = Plan("Top", (State("Run", (tasks,)),), (EntryPoint("top", Task("top"), "Run", 1, None),))
        program = Program(top, (Role("R"),))
        engines[agent] = Engine(program, agent, "R", ProvidePort(node),
                                config=EngineConfig(adaptation_period=0.5))
        net.every(0.1, lambda e=engines[agent]: e.tick(net.local_time(e.agent_id)), start=0.0)
    for agent in (1, 2):
        net.at(0.5, lambda a=agent: boards[a].bid(BIDS[a], net.local_time(a)))
    net.run_until(1.5)
    # agent 3 has not bid: every assignment is worth 0 and the team stands by with some assignment
    assert all(set(b.matrix(net.local_time(a))) == {1, 2} for a, b in boards.items())
    net.at(1.6, lambda: boards[3].bid(BIDS[3], net.local_time(3)))
    net.run_until(4.0)
    best = max(itertools.permutations("abc"),
               key=lambda p: sum(BIDS[a][t] for a, t in zip((1, 2, 3), p)))
    expected = dict(zip((1, 2, 3), best))
    for engine in engines.values():
        assert engine.node("Top/Run/Tasks").entry_of == expected
    assert all(b.dropped == 0 for b in boards.values())
