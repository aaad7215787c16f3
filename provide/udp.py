"""PROViDE over real UDP sockets: an asyncio transport for the unchanged sans-I/O :class:`Node`.

The transport feeds every datagram to ``node.receive(data, now)``, fires the node's timers with
``node.wake(now)`` at ``node.next_wakeup()``, and sends what ``node.take_outgoing()`` returns. The
node's local clock is ``time.monotonic()``; the protocol never sees anything else (docs/design.md,
"Protocol code without I/O").

Addressing (8.4). Team broadcasts go to a UDP multicast group, or to a static list of peer
addresses (one unicast copy each, which also works where multicast does not, and through the
impairment relay), or both. Unicast messages — acknowledgements of engagement updates, short
acknowledgements, remote reads and writes and their responses — go to the address the destination
agent was last heard from: every agent sends everything from one unicast socket, so the source
address of its datagrams (multicast ones included) is where it can be reached. A unicast message
to an agent not heard yet is dropped and counted (``no-route``); the protocol resends it.

With a team key (:mod:`provide.auth`) every datagram is sealed and checked, and each run of a
peer is accepted only after it answered this run's challenge (the handshake datagrams go back to
the address the triggering datagram came from); rejects are counted in :attr:`UdpTransport.stats`
by reason. The envelope's epoch is the node's incarnation. Malformed payloads are the node's
business and land in ``node.stats.dropped`` as before.
"""

from __future__ import annotations

import asyncio
import ipaddress
import socket
import struct
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

from . import auth
from .auth import Handshake, Opened, TeamKey
from .node import Node, Outgoing

Address = tuple[str, int]


def parse_address(text: str, what: str = "address") -> Address:
    """``"ADDR:PORT"`` -> ``(ADDR, PORT)``, with an error naming ``what`` and the text."""
    host, sep, port = text.rpartition(":")
    if not sep or not host:
        raise ValueError(f"{what} {text!r} is not ADDR:PORT")
    try:
        ipaddress.IPv4Address(host)
    except ValueError:
        raise ValueError(f"{what} {text!r}: {host!r} is not an IPv4 address") from None
    if not port.isdigit() or not 0 <= int(port) <= 65535:
        raise ValueError(f"{what} {text!r}: port {port!r} is not in 0..65535")
    return host, int(port)


@dataclass(frozen=True)
class UdpConfig:
    """Where an agent listens and how it reaches its team.

    ``group``: a multicast group ``(ADDR, PORT)`` every agent joins; ``peers``: addresses every
    broadcast is also unicast to; ``bind``: the agent's own unicast socket; ``interface``: the
    local address whose interface carries the multicast traffic (``127.0.0.1`` for loopback);
    ``key``: the shared team key, None for no authentication.
    """

    group: Address | None = None
    peers: tuple[Address, ...] = ()
    bind: Address = ("0.0.0.0", 0)
    interface: str | None = None
    ttl: int = 1
    key: bytes | None = None

    def __post_init__(self) -> None:
        if self.group is None and not self.peers:
            raise ValueError("UdpConfig needs a multicast group or at least one peer address")
        if self.group is not None:
            if not ipaddress.IPv4Address(self.group[0]).is_multicast:
                raise ValueError(f"group address {self.group[0]} is not a multicast address "
                                 f"(224.0.0.0/4, for example 239.255.0.1)")
            if self.group[1] == 0:
                raise ValueError("the multicast group needs a port")
        for peer in self.peers:
            if peer[1] == 0:
                raise ValueError(f"peer address {peer[0]}:0 has no port")
        if not 0 <= self.ttl <= 255:
            raise ValueError(f"multicast ttl {self.ttl} is not in 0..255")


@dataclass
class TransportStats:
    """Datagrams through the sockets; ``dropped`` counts rejects by reason (``auth-*``,
    ``no-route``, ``own``: own multicast echoes, ``send-error``, ``filtered``), ``handshakes``
    the handshake datagrams consumed (``answered``, ``verified``)."""

    sent: int = 0
    sent_bytes: int = 0
    received: int = 0
    received_bytes: int = 0
    dropped: Counter[str] = field(default_factory=Counter)
    handshakes: Counter[str] = field(default_factory=Counter)


def peek_sender(data: bytes) -> int | None:
    """The sender id of a PROViDE packet ``[version, type, sender, ...]`` without decoding it
    (the transport needs it for routing before the node validates the packet)."""
    if len(data) < 4:
        return None
    head = data[0]
    if 0x90 <= head <= 0x9F:
        i = 1
    elif head == 0xDC:
        i = 3
    elif head == 0xDD:
        i = 5
    else:
        return None
    if len(data) < i + 3 or data[i] > 0x7F or data[i + 1] > 0x7F:
        return None
    i += 2
    tag = data[i]
    if tag <= 0x7F:
        return tag
    sizes = {0xCC: (1, "!B"), 0xCD: (2, "!H"), 0xCE: (4, "!I")}
    if tag not in sizes or len(data) < i + 1 + sizes[tag][0]:
        return None
    width, fmt = sizes[tag]
    return int(struct.unpack_from(fmt, data, i + 1)[0])


def datagram_sender(data: bytes) -> int | None:
    """The sender of a datagram as it travels: from the team-key envelope if sealed (its
    header is not secret), else from the packet itself. Used by relays, which hold no key."""
    if data[:2] == auth.MAGIC and len(data) >= auth.HEADER_SIZE:
        return int(struct.unpack_from("!I", data, auth.SENDER_OFFSET)[0])
    return peek_sender(data)


class _Endpoint(asyncio.DatagramProtocol):
    def __init__(self, owner: UdpTransport) -> None:
        self._owner = owner

    def datagram_received(self, data: bytes, addr: tuple[str, int]) -> None:
        self._owner._received(data, addr)

    def error_received(self, exc: Exception) -> None:
        self._owner.stats.dropped["send-error"] += 1


class UdpTransport:
    """Drives one :class:`Node` on real sockets. Create it with :func:`start`.

    ``outgoing_filter(out) -> bool`` and ``incoming_hook(payload)`` let a tool such as the
    monitor's quiet mode withhold datagrams; both default to None.
    """

    def __init__(self, node: Node, config: UdpConfig,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.node = node
        self.config = config
        self.clock = clock
        self.stats = TransportStats()
        self.routes: dict[int, Address] = {}
        self.outgoing_filter: Callable[[Outgoing], bool] | None = None
        self.incoming_hook: Callable[[bytes], None] | None = None
        self._auth = (TeamKey(config.key, node.id, node.incarnation, payload_sender=peek_sender)
                      if config.key is not None else None)
        self._loop: asyncio.AbstractEventLoop | None = None
        self._unicast: asyncio.DatagramTransport | None = None
        self._multicast: asyncio.DatagramTransport | None = None
        self._timer: asyncio.TimerHandle | None = None
        self._timer_at: float | None = None
        self._flush_pending = False
        self._busy = False
        self._closed = asyncio.Event()
        self._static = set(config.peers)

    # ------------------------------------------------------------------ lifecycle

    async def open(self) -> None:
        loop = asyncio.get_running_loop()
        self._loop = loop
        config = self.config
        sock = _socket(config.bind, "bind address")
        if config.group is not None:
            if config.interface is not None:
                sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton(config.interface))
            sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, config.ttl)
            sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
        self._unicast, _ = await loop.create_datagram_endpoint(lambda: _Endpoint(self), sock=sock)
        if config.group is not None:
            self._multicast, _ = await loop.create_datagram_endpoint(
                lambda: _Endpoint(self), sock=_group_socket(config.group, config.interface))
        self.node.set_driver(self._kick)
        self._flush()

    @property
    def address(self) -> Address:
        """The unicast address this agent sends from and is reached at."""
        assert self._unicast is not None, "transport not open"
        host, port = self._unicast.get_extra_info("sockname")[:2]
        return host, port

    def now(self) -> float:
        """The node's local clock."""
        return self.clock()

    async def close(self, announce: bool = True) -> None:
        """Stop; with ``announce`` the node says goodbye (7.5.3) first."""
        if self._closed.is_set():
            return
        if announce and not self.node.closed:
            self.node.leave(self.clock())
            self._flush()
        self.node.set_driver(None)
        if self._timer is not None:
            self._timer.cancel()
        for endpoint in (self._unicast, self._multicast):
            if endpoint is not None:
                endpoint.close()
        self._closed.set()

    # ------------------------------------------------------------------ receiving

    def _received(self, data: bytes, addr: tuple[str, int]) -> None:
        stats = self.stats
        stats.received += 1
        stats.received_bytes += len(data)
        payload = data
        if datagram_sender(data) == self.node.id:     # an own multicast echo (or a forgery)
            stats.dropped["own"] += 1
            return
        if self._auth is not None:
            opened = self._auth.open(data, self.clock())
            for reply in self._auth.take_replies():
                self._sendto(reply, (addr[0], addr[1]))
            if isinstance(opened, Handshake):
                stats.handshakes[opened.value] += 1
                return
            if not isinstance(opened, Opened):
                stats.dropped[opened.value] += 1
                return
            payload, sender = opened.payload, opened.sender
        else:
            sender = peek_sender(payload)
        if sender is not None:
            self.routes[sender] = addr[0], addr[1]
        if self.incoming_hook is not None:
            self.incoming_hook(payload)
        self._busy = True
        try:
            self.node.receive(payload, self.clock())
        finally:
            self._busy = False
        self._flush()

    # ------------------------------------------------------------------ sending and timers

    def _kick(self, node: Node) -> None:
        """The node queued output or an earlier wake-up. Datagrams are final when queued, so
        they go out at once, even in the middle of the node's processing (a subscriber's
        answer leaves before the rest of the step is done); the timer is re-armed once the
        node's call has returned."""
        if self._loop is None or self._unicast is None or self._closed.is_set():
            return
        self._send_all()
        if not self._busy and not self._flush_pending:
            self._flush_pending = True
            self._loop.call_soon(self._flush)

    def _send_all(self) -> None:
        for out in self.node.take_outgoing():
            self._send(out)

    def _flush(self) -> None:
        self._flush_pending = False
        if self._unicast is None or self._closed.is_set():
            return
        self._send_all()
        wake = self.node.next_wakeup()
        if wake is None or (self._timer_at is not None and self._timer_at <= wake):
            return
        if self._timer is not None:
            self._timer.cancel()
        assert self._loop is not None
        self._timer_at = wake
        self._timer = self._loop.call_later(max(wake - self.clock(), 0.0), self._on_timer)

    def _on_timer(self) -> None:
        self._timer = None
        self._timer_at = None
        self._busy = True
        try:
            self.node.wake(self.clock())
        finally:
            self._busy = False
        self._flush()

    def _send(self, out: Outgoing) -> None:
        if self.outgoing_filter is not None and not self.outgoing_filter(out):
            self.stats.dropped["filtered"] += 1
            return
        data = out.data if self._auth is None else self._auth.seal(out.data)
        if out.dest is None:
            targets = list(self.config.peers)
            if self.config.group is not None:
                targets.append(self.config.group)
            else:       # agents that found us without being listed (a monitor, a newcomer)
                targets += [a for a in dict.fromkeys(self.routes.values()) if a not in self._static]
        else:
            route = self.routes.get(out.dest)
            if route is None:
                self.stats.dropped["no-route"] += 1
                return
            targets = [route]
        for target in targets:
            self._sendto(data, target)

    def _sendto(self, data: bytes, target: Address) -> None:
        assert self._unicast is not None
        self._unicast.sendto(data, target)
        self.stats.sent += 1
        self.stats.sent_bytes += len(data)


async def start(node: Node, config: UdpConfig, clock: Callable[[], float] = time.monotonic) -> UdpTransport:
    """Open sockets for ``node`` in the running event loop and start driving it."""
    transport = UdpTransport(node, config, clock)
    await transport.open()
    return transport


def _socket(address: Address, what: str) -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        sock.bind(address)
    except OSError as error:
        sock.close()
        raise OSError(error.errno, f"cannot bind the {what} {address[0]}:{address[1]}: {error.strerror}") from None
    sock.setblocking(False)
    return sock


def _group_socket(group: Address, interface: str | None) -> socket.socket:
    """A socket receiving the group's datagrams; several agents on one host share the port."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
    try:
        sock.bind(group)
        membership = struct.pack("4s4s", socket.inet_aton(group[0]), socket.inet_aton(interface or "0.0.0.0"))
        sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, membership)
    except OSError as error:
        sock.close()
        raise OSError(error.errno, f"cannot join multicast group {group[0]}:{group[1]}"
                      f"{'' if interface is None else ' on ' + interface}: {error.strerror}") from None
    sock.setblocking(False)
    return sock
