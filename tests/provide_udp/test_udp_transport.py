"""The asyncio UDP transport on loopback, several agents in one event loop: replication over a
multicast group and over peer lists, remote access, authentication against forging and
replaying senders, crash detection, and the blocking mutex P."""

from __future__ import annotations

import asyncio
import socket
import struct
import time
from collections.abc import Callable

import msgpack
import pytest

from provide import (EMPTY, Acceptance, AgentLeft, Decision, Distribution, DropReason,
                     LeaveReason, Node, NodeConfig, Proposal, RequestDone)
from provide import auth
from provide.auth import TeamKey
from provide.prototypes import Mutex
from provide.udp import UdpConfig, UdpTransport, parse_address, peek_sender, start
from provide.wire import VERSION, Codec, Command

from .conftest import free_port

KEY = bytes(range(100, 132))
CONFIG = NodeConfig(heartbeat_period=0.1, retries=4)
NAME = "/team/x"


async def wait_until(predicate: Callable[[], bool], timeout: float = 3.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError("condition not reached in time")
        await asyncio.sleep(0.01)


async def team(group, n: int, key: bytes | None = None, first: int = 1) -> list[UdpTransport]:
    transports = []
    for i in range(first, first + n):
        node = Node(i, CONFIG, now=time.monotonic())
        node.declare(NAME, Distribution.MONOTONIC_ACCEPTS, Acceptance.HAPPENED_AFTER, Decision.UNANIMOUS)
        transports.append(await start(node, UdpConfig(group=group, interface="127.0.0.1",
                                                      bind=("127.0.0.1", 0), key=key)))
    return transports


def members(t: UdpTransport) -> frozenset[int]:
    return t.node.team(t.now())


def test_multicast_team_negotiates_with_authentication(group):
    async def main() -> None:
        ts = await team(group, 3, KEY)
        try:
            await wait_until(lambda: all(members(t) == {1, 2, 3} for t in ts))
            ts[1].node.propose(NAME, [4, "x"], ts[1].now())
            await wait_until(lambda: all(t.node.decide(NAME, t.now()) == [4, "x"] for t in ts))
            for t in ts:
                assert set(t.stats.dropped) <= {"own", "auth-unverified"}   # own echoes, handshakes
                assert t.stats.handshakes["verified"] == 2
                assert not t.node.stats.dropped
                assert t.now() == pytest.approx(time.monotonic(), abs=0.05)
            assert ts[0].routes[2] == ts[1].address                # learned from its datagrams
        finally:
            for t in ts:
                await t.close()
        assert all(t.node.closed for t in ts)

    asyncio.run(main())


def test_peer_lists_and_remote_read_write_without_a_key():
    async def main() -> None:
        ports = [free_port(), free_port()]
        ts = []
        for i, port in enumerate(ports, start=1):
            other = ports[2 - i]
            node = Node(i, CONFIG, now=time.monotonic())
            ts.append(await start(node, UdpConfig(peers=(("127.0.0.1", other),), bind=("127.0.0.1", port))))
        done: list[RequestDone] = []
        ts[0].node.add_listener(lambda e: done.append(e) if isinstance(e, RequestDone) else None)
        try:
            ts[1].node.declare("/robot/goal", Distribution.LOCAL)
            ts[1].node.propose("/robot/goal", [10, 20], ts[1].now())
            await wait_until(lambda: members(ts[0]) == {1, 2})
            ts[0].node.read(2, "/robot/goal", ts[0].now())
            await wait_until(lambda: len(done) == 1)
            assert done[0].ok and done[0].proposal.value == [10, 20]
            ts[0].node.write(2, "/robot/goal", [5, 5], ts[0].now())
            await wait_until(lambda: len(done) == 2)
            assert ts[1].node.own("/robot/goal", ts[1].now()) == [5, 5]
            ts[0].node.read(9, "/robot/goal", ts[0].now())          # nobody has heard agent 9
            await wait_until(lambda: len(done) == 3, timeout=5.0)
            assert done[2].ok is False and ts[0].stats.dropped["no-route"] == 1 + CONFIG.retries
        finally:
            for t in ts:
                await t.close()

    asyncio.run(main())


def _sniffer(group) -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
    sock.bind(group)
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                    struct.pack("4s4s", socket.inet_aton(group[0]), socket.inet_aton("127.0.0.1")))
    sock.setblocking(False)
    return sock


def _is_command_of(packet: bytes, sender: int, value: object) -> bool:
    """Whether a recorded datagram is ``sender``'s command for ``value`` (the recorder knows the
    layout of the envelope, not its key: the payload is not encrypted)."""
    if packet[:2] != auth.MAGIC or packet[3] != auth.Kind.DATA:
        return False
    message = Codec().decode(packet[auth.HEADER_SIZE:-auth.TAG_SIZE])
    return isinstance(message, Command) and message.sender == sender and message.proposal.value == value


def test_forged_and_replayed_packets_are_dropped_and_counted(group):
    """An attacker on the group records agent 1's sealed command, then sends an unsealed
    command, one sealed with a wrong key, one sealed by a team member in another's name, and
    the recorded one again after agent 1 moved on: agent 2 drops all four, by reason."""
    async def main() -> None:
        ts = await team(group, 2, KEY)
        sniffer = _sniffer(group)
        attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        attacker.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton("127.0.0.1"))
        codec = Codec()
        try:
            await wait_until(lambda: all(members(t) == {1, 2} for t in ts))
            while True:                                         # flush heartbeats heard so far
                try:
                    sniffer.recv(65535)
                except BlockingIOError:
                    break
            ts[0].node.propose(NAME, "v1", ts[0].now())
            await wait_until(lambda: ts[1].node.own(NAME, ts[1].now()) == "v1")
            recorded = []
            while True:
                try:
                    recorded.append(sniffer.recv(65535))
                except BlockingIOError:
                    break
            command = next(p for p in recorded if _is_command_of(p, 1, "v1"))
            ts[0].node.propose(NAME, "v2", ts[0].now())
            await wait_until(lambda: all(t.node.decide(NAME, t.now()) == "v2" for t in ts))

            forged = Proposal(1, "forged", 10**6, 0.0, None, Distribution.MONOTONIC_ACCEPTS,
                              Acceptance.HAPPENED_AFTER)
            plain = codec.encode(Command(1, codec.message_id(10**6, 1), NAME, forged, (), False))
            for packet in (plain, TeamKey(b"k" * 32, 1).seal(plain), TeamKey(KEY, 3).seal(plain), command):
                attacker.sendto(packet, group)
            await wait_until(lambda: sum(ts[1].stats.dropped[k] for k in
                                         ("auth-missing", "auth-bad-tag", "auth-sender-mismatch",
                                          "auth-replayed")) >= 4)
            await asyncio.sleep(0.2)
            drops = ts[1].stats.dropped
            assert (drops["auth-missing"], drops["auth-bad-tag"], drops["auth-sender-mismatch"],
                    drops["auth-replayed"]) == (1, 1, 1, 1)
            assert all(t.node.decide(NAME, t.now()) == "v2" for t in ts)
            assert "forged" not in [p.value for p in ts[1].node.proposals(NAME, ts[1].now()).values()]
        finally:
            sniffer.close()
            attacker.close()
            for t in ts:
                await t.close()

    asyncio.run(main())


def test_without_a_key_sealed_and_malformed_packets_are_the_nodes_to_drop(group):
    async def main() -> None:
        (t,) = await team(group, 1)
        sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            for packet in (TeamKey(KEY, 5).seal(b"\x90"), b"\xc1garbage", msgpack.packb([VERSION, 99, 5, 1])):
                sender.sendto(packet, t.address)
            await wait_until(lambda: sum(t.node.stats.dropped.values()) == 3)
            assert t.node.stats.dropped[DropReason.MALFORMED] == 2
            assert t.node.stats.dropped[DropReason.UNKNOWN_TYPE] == 1
        finally:
            sender.close()
            await t.close()

    asyncio.run(main())


def test_a_crashed_agent_leaves_the_team_by_timeout(group):
    async def main() -> None:
        ts = await team(group, 3)
        left: list[AgentLeft] = []
        ts[0].node.add_listener(lambda e: left.append(e) if isinstance(e, AgentLeft) else None)
        try:
            await wait_until(lambda: all(members(t) == {1, 2, 3} for t in ts))
            crashed = time.monotonic()
            await ts[2].close(announce=False)
            await wait_until(lambda: members(ts[0]) == {1, 2}, timeout=3.0)
            assert [(e.agent, e.reason) for e in left] == [(3, LeaveReason.TIMEOUT)]
            assert left[0].time - crashed < 1.0                 # a few missed 0.1 s heartbeats
        finally:
            for t in ts[:2]:
                await t.close()

    asyncio.run(main())


def test_blocking_p_serialises_three_agents_on_real_sockets(group):
    async def main() -> None:
        ts = await team(group, 3)
        locks = [Mutex(t.node, "/junction/J1/a0", lease=2.0, now=t.now()) for t in ts]
        inside: list[int] = []
        overlaps = 0
        order: list[int] = []

        async def cross(k: int) -> None:
            nonlocal overlaps
            await locks[k].p(timeout=5.0)
            inside.append(k)
            overlaps += len(inside) > 1
            order.append(k)
            await asyncio.sleep(0.05)
            inside.remove(k)
            locks[k].v(ts[k].now())

        try:
            await wait_until(lambda: all(members(t) == {1, 2, 3} for t in ts))
            await asyncio.gather(*(cross(k) for k in range(3)))
            assert sorted(order) == [0, 1, 2] and overlaps == 0
            await wait_until(lambda: all(lock.holder(t.now()) is None for lock, t in zip(locks, ts)))
            with pytest.raises(TimeoutError):
                locks[0].request(ts[0].now())
                await asyncio.sleep(0.3)
                await locks[1].p(timeout=0.3)                   # 0 holds it and does not release
        finally:
            for t in ts:
                await t.close()

    asyncio.run(main())


def test_configuration_errors_name_the_problem():
    with pytest.raises(ValueError, match="needs a multicast group or at least one peer"):
        UdpConfig()
    with pytest.raises(ValueError, match="not a multicast address"):
        UdpConfig(group=("10.0.0.1", 5000))
    with pytest.raises(ValueError, match="--group '239.1.1.1' is not ADDR:PORT"):
        parse_address("239.1.1.1", "--group")
    with pytest.raises(ValueError, match="port '99999'"):
        parse_address("127.0.0.1:99999", "--peer")
    with pytest.raises(ValueError, match="not an IPv4 address"):
        parse_address("localhost:5", "--peer")
    assert peek_sender(Codec().encode(Command(300, Codec().message_id(1, 300), NAME,
                       Proposal(300, EMPTY, 1, 0.0, None, Distribution.LOCAL, Acceptance.COLLECTION),
                       (), False))) == 300
    assert peek_sender(b"\x01") is None

    async def taken() -> None:
        port = free_port()
        holder = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        holder.bind(("127.0.0.1", port))
        try:
            with pytest.raises(OSError, match=f"cannot bind the bind address 127.0.0.1:{port}"):
                await start(Node(1, CONFIG), UdpConfig(peers=(("127.0.0.1", 1),), bind=("127.0.0.1", port)))
        finally:
            holder.close()

    asyncio.run(taken())
