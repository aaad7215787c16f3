"""The same ALICA engines over PROViDE on real UDP sockets (loopback multicast), in wall time."""

from __future__ import annotations

import asyncio
import random
import socket
import time

from provide import Node, NodeConfig
from provide.udp import UdpConfig, UdpTransport, start

from alica import Engine, Library, ProvidePort
from alica_programs import World, lift_program, soccer_program


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def fresh_group() -> tuple[str, int]:
    rng = random.Random()        # not seeded: keeps concurrent test runs apart, not a result
    return f"239.255.{rng.randint(1, 254)}.{rng.randint(1, 254)}", free_port()


async def run_team(program, roles: dict[int, str], world: World, seconds: float,
                   during=None) -> dict[int, Engine]:
    group = fresh_group()
    transports: list[UdpTransport] = []
    engines: dict[int, Engine] = {}
    try:
        for agent, role in sorted(roles.items()):
            node = Node(agent, NodeConfig(heartbeat_period=0.1), now=time.monotonic())
            t = await start(node, UdpConfig(group=group, interface="127.0.0.1", bind=("127.0.0.1", 0)))
            transports.append(t)
            engines[agent] = Engine(program, agent, role, ProvidePort(node), world=world)
        start_at = time.monotonic()
        while time.monotonic() - start_at < seconds:
            for t, engine in zip(transports, engines.values()):
                engine.tick(t.now())          # the engine only ever sees the transport's clock
            if during is not None:
                during(time.monotonic() - start_at)
            await asyncio.sleep(0.05)
    finally:
        for t in transports:
            await t.close()
    return engines


def test_team_allocates_coherently_over_udp() -> None:
    program, _ = soccer_program()
    roles = {1: "Defender", 2: "Striker", 3: "Defender"}
    engines = asyncio.run(run_team(program, roles, World(), 1.5))
    for engine in engines.values():
        assert engine.node("Match/Playing/Play").entry_of == {1: "defend", 2: "attack", 3: "defend"}
        assert engine.port.dropped == {}
    assert engines[2].states()["Match/Playing/Play"] == "Attack"


def test_synchronised_transition_over_udp() -> None:
    world = World()
    program = lift_program(Library())

    def ready(elapsed: float) -> None:
        world.flags["ready1"] = elapsed > 0.6
        world.flags["ready2"] = elapsed > 0.9

    engines = asyncio.run(run_team(program, {1: "Lifter", 2: "Lifter"}, world, 2.0, ready))
    assert [e.states()["Rescue/Carry/Lift"] for e in engines.values()] == ["LiftL", "LiftR"]
    assert all(e.sync.completed == 1 for e in engines.values())
