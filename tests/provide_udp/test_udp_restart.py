"""Authentication across restarts on real loopback sockets (docs/provide-udp.md, "Restarts and
replays"): a datagram captured from a live or a crashed agent and replayed to a restarted agent is
never accepted, and an agent that restarts with its clock behind is accepted again, not locked out."""

from __future__ import annotations

import asyncio
import socket
import struct
import time
from collections.abc import Callable

from provide import Acceptance, Decision, Distribution, Node, NodeConfig
from provide import auth
from provide.udp import UdpConfig, UdpTransport, start
from provide.wire import Codec, Command

KEY = bytes(range(50, 82))
CONFIG = NodeConfig(heartbeat_period=0.1, retries=4)
NAME = "/team/x"
#: Incarnations as a real agent takes them: the wall clock at start, in nanoseconds.
T0 = 1_700_000_000_000_000_000


async def wait_until(predicate: Callable[[], bool], timeout: float = 3.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError("condition not reached in time")
        await asyncio.sleep(0.005)


async def agent(group, agent_id: int, incarnation: int) -> UdpTransport:
    node = Node(agent_id, CONFIG, now=time.monotonic(), incarnation=incarnation)
    node.declare(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
    return await start(node, UdpConfig(group=group, interface="127.0.0.1", bind=("127.0.0.1", 0), key=KEY))


def sniffer(group) -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
    sock.bind(group)
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                    struct.pack("4s4s", socket.inet_aton(group[0]), socket.inet_aton("127.0.0.1")))
    sock.setblocking(False)
    return sock


def drain(sock: socket.socket) -> list[bytes]:
    packets = []
    while True:
        try:
            packets.append(sock.recv(65535))
        except BlockingIOError:
            return packets


def sent_by(packets: list[bytes], sender: int) -> list[bytes]:
    return [p for p in packets if p[:2] == auth.MAGIC and p[3] == auth.Kind.DATA
            and struct.unpack_from("!I", p, auth.SENDER_OFFSET)[0] == sender]


def command_for(packets: list[bytes], sender: int, value: object) -> bytes:
    for p in sent_by(packets, sender):
        message = Codec().decode(p[auth.HEADER_SIZE:-auth.TAG_SIZE])
        if isinstance(message, Command) and message.proposal.value == value:
            return p
    raise AssertionError(f"no command of agent {sender} for {value!r} recorded")


def value_of(t: UdpTransport, agent_id: int) -> object:
    proposal = t.node.proposals(NAME, t.now()).get(agent_id)
    return None if proposal is None else proposal.value


def test_a_replay_to_a_restarted_agent_is_refused_while_the_sender_lives_and_after_it_crashed(group):
    async def main() -> None:
        a, b = await agent(group, 1, T0), await agent(group, 2, T0 + 5)
        tap = sniffer(group)
        attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        attacker.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton("127.0.0.1"))
        try:
            await wait_until(lambda: a.node.team(a.now()) == {1, 2} == b.node.team(b.now()))
            b.node.propose(NAME, "v1", b.now())
            await wait_until(lambda: a.node.decide(NAME, a.now()) == "v1")
            recorded = drain(tap)
            stale = command_for(recorded, 2, "v1")
            b.node.propose(NAME, "v2", b.now())
            await wait_until(lambda: a.node.decide(NAME, a.now()) == "v2")

            # A crashes and restarts; the recorded command is replayed to it at once and after
            await a.close(announce=False)
            a = await agent(group, 1, T0 + 1)
            held: list[object] = []                         # every value A stores for B
            a.node.subscribe(NAME, lambda c: held.append(c.new.value) if c.new else None, agent=2)
            for _ in range(3):
                attacker.sendto(stale, group)
                attacker.sendto(stale, a.address)
            deadline = time.monotonic() + 1.5
            while time.monotonic() < deadline:              # B re-engages A meanwhile
                if value_of(a, 2) == "v2" and not a.stats.dropped["auth-replayed"]:
                    for _ in range(3):                      # A has verified B: replay again
                        attacker.sendto(stale, a.address)
                await asyncio.sleep(0.005)
            assert "v1" not in held                         # never took the stale value
            assert value_of(a, 2) == "v2" and a.node.decide(NAME, a.now()) == "v2"
            dropped = a.stats.dropped
            assert dropped["auth-unverified"] >= 1 and dropped["auth-replayed"] >= 3

            # B crashes; A restarts again and is fed everything B ever sent
            old_b = sent_by(recorded + drain(tap), 2)
            await b.close(announce=False)
            await a.close(announce=False)
            a = await agent(group, 1, T0 + 2)
            for packet in old_b:
                attacker.sendto(packet, a.address)
            deadline = time.monotonic() + 1.0
            while time.monotonic() < deadline:
                assert a.node.team(a.now()) == {1} and value_of(a, 2) is None
                await asyncio.sleep(0.01)
            assert a.stats.dropped["auth-unverified"] == len(old_b) and len(old_b) >= 10
            assert a.stats.received >= len(old_b) and not a.stats.handshakes["verified"]
        finally:
            tap.close()
            attacker.close()
            for t in (a, b):
                await t.close()

    asyncio.run(main())


def test_an_agent_restarting_with_its_clock_one_second_behind_is_accepted_again(group):
    async def main() -> None:
        a, b = await agent(group, 1, T0), await agent(group, 2, T0 + 5_000_000_000)
        try:
            await wait_until(lambda: a.node.team(a.now()) == {1, 2})
            b.node.propose(NAME, "before", b.now())
            await wait_until(lambda: value_of(a, 2) == "before")
            await b.close(announce=False)
            b = await agent(group, 2, T0 + 5_000_000_000 - 1_000_000_000)   # clock 1 s behind
            restarted = time.monotonic()
            # the protocol takes the new run for a restart once the old run has left the team;
            # engagement then brings the restarted agent the team's proposals (and Lamport time)
            await wait_until(lambda: value_of(b, 1) == "before" and value_of(a, 2) == "before")
            took = time.monotonic() - restarted
            b.node.propose(NAME, "after", b.now())
            await wait_until(lambda: value_of(a, 2) == "after")
            await asyncio.sleep(0.5)
            assert a.node.team(a.now()) == {1, 2} and a.node.decide(NAME, a.now()) == "after"
            # the transport verified the new run at once (no replay drops); the protocol took it
            # for late packets of the old run until that run had left the team (a few heartbeats)
            assert a.stats.dropped["auth-replayed"] <= 1 and a.stats.handshakes["verified"] == 2
            assert a.node.stats.filtered["old-incarnation"] >= 1
            assert took < 2.0
        finally:
            for t in (a, b):
                await t.close()

    asyncio.run(main())
