"""Loss and delay on real sockets without netem: two userspace impairment relays.

The kernels this runs on may lack the netem qdisc (docs/provide-udp.md), so impairment is done in
userspace, with the simulated medium's model: every datagram is lost with probability ``loss``,
otherwise delayed by a Laplace(``delay``, ``diversity``) sample truncated at zero (eq. 7.11), and
optionally duplicated. One seeded generator draws every fate in arrival order; the arrival order itself
depends on real timing, so a seed fixes the model, not the exact pattern.

- :class:`UdpRelay` (``python -m provide.relay udp``) stands between agents on one host: it
  opens one port per agent, ``R_i``, that represents agent ``i`` to the others. Agent ``j``
  sends to ``R_i`` to reach ``i``; the relay forwards from ``R_j``, so ``i`` sees ``j`` at
  ``R_j`` and its unicast answers come back through the relay too. Each copy of a broadcast (one
  per peer) is impaired independently, as on the simulated medium.
- :class:`TunImpairer` (``python -m provide.relay tun``) impairs every IPv4 packet routed through
  a TUN device — UDP and TCP alike — in the hub of a namespace network (:mod:`provide.netns`).

Both read JSON control lines on stdin (``{"op": "set", "loss": 0.3, "delay_ms": 10,
"diversity_ms": 1}``, ``{"op": "stats"}``) and report JSON lines on stdout.
"""

from __future__ import annotations

import argparse
import asyncio
import fcntl
import json
import os
import random
import signal
import struct
import sys
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from .agent import read_lines
from .options import run_command_line
from .sim import LinkModel, laplace_delay
from .udp import Address, datagram_sender

_TUNSETIFF = 0x400454CA
_IFF_TUN = 0x0001
_IFF_NO_PI = 0x1000


@dataclass(frozen=True)
class Impairment(LinkModel):
    """The simulated medium's link model (loss, Laplace delay and diversity in seconds) plus a
    duplication probability."""

    delay: float = 0.0
    duplicate: float = 0.0

    def __post_init__(self) -> None:
        super().__post_init__()
        if not 0.0 <= self.duplicate <= 1.0:
            raise ValueError(f"duplicate {self.duplicate} must lie in [0, 1]")

    def fields(self) -> dict[str, float]:
        """The model as the relays' control fields (milliseconds, as on their command lines)."""
        return {"loss": self.loss, "delay_ms": 1000.0 * self.delay, "diversity_ms": 1000.0 * self.diversity,
                "duplicate": self.duplicate}

    def arguments(self) -> list[str]:
        """The model as relay command-line options."""
        return [arg for key, value in self.fields().items() for arg in (f"--{key.replace('_', '-')}", str(value))]


class Fates:
    """What happens to each datagram: the delays of the copies that get through (none: lost)."""

    def __init__(self, model: Impairment, seed: int) -> None:
        self.model = model
        self._rng = random.Random(seed)
        self.counts: Counter[str] = Counter()

    def draw(self) -> list[float]:
        m, rng = self.model, self._rng
        self.counts["in"] += 1
        if m.loss > 0.0 and rng.random() < m.loss:
            self.counts["lost"] += 1
            return []
        delays = [laplace_delay(rng, m.delay, m.diversity)]
        if m.duplicate > 0.0 and rng.random() < m.duplicate:
            delays.append(laplace_delay(rng, m.delay, m.diversity))
            self.counts["duplicated"] += 1
        self.counts["out"] += len(delays)
        return delays


class _Port(asyncio.DatagramProtocol):
    def __init__(self, relay: UdpRelay, agent: int) -> None:
        self.relay = relay
        self.agent = agent
        self.transport: asyncio.DatagramTransport | None = None

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        self.transport = transport  # type: ignore[assignment]

    def datagram_received(self, data: bytes, addr: tuple[str, int]) -> None:
        self.relay._arrived(self.agent, data, (addr[0], addr[1]))

    def error_received(self, exc: Exception) -> None:
        self.relay.fates.counts["send-error"] += 1


class UdpRelay:
    """A UDP forwarder impairing the traffic between ``agents`` on one host."""

    def __init__(self, agents: Sequence[int], model: Impairment, seed: int = 1, host: str = "127.0.0.1") -> None:
        if len(set(agents)) < 2:
            raise ValueError(f"a relay needs at least two distinct agents, got {list(agents)}")
        self.agents = sorted(set(agents))
        self.host = host
        self.fates = Fates(model, seed)
        self.ports: dict[int, _Port] = {}
        self.addresses: dict[int, Address] = {}      # where each agent really is (learned)
        self._loop: asyncio.AbstractEventLoop | None = None

    async def open(self) -> None:
        loop = asyncio.get_running_loop()
        self._loop = loop
        for agent in self.agents:
            port = _Port(self, agent)
            await loop.create_datagram_endpoint(lambda port=port: port, local_addr=(self.host, 0))
            self.ports[agent] = port

    def port_of(self, agent: int) -> Address:
        """``R_agent``: where the others send to reach ``agent``."""
        transport = self.ports[agent].transport
        assert transport is not None, "relay not open"
        host, port = transport.get_extra_info("sockname")[:2]
        return host, port

    def peers_for(self, agent: int) -> list[Address]:
        """The peer list agent ``agent`` should be started with."""
        return [self.port_of(other) for other in self.agents if other != agent]

    def set_model(self, model: Impairment) -> None:
        self.fates.model = model

    def close(self) -> None:
        for port in self.ports.values():
            if port.transport is not None:
                port.transport.close()

    def _arrived(self, target: int, data: bytes, source: Address) -> None:
        sender = datagram_sender(data)
        if sender is None or sender not in self.ports or sender == target:
            self.fates.counts["unknown-sender"] += 1
            return
        self.addresses[sender] = source
        destination = self.addresses.get(target)
        if destination is None:
            self.fates.counts["unreachable"] += 1   # the target has not sent anything yet
            return
        out = self.ports[sender].transport
        assert out is not None and self._loop is not None
        for delay in self.fates.draw():
            self._loop.call_later(delay, out.sendto, data, destination)


class TunImpairer:
    """Impairs every IPv4 packet read from the TUN device ``device`` and writes it back."""

    def __init__(self, device: str, model: Impairment, seed: int = 1) -> None:
        if len(device.encode()) > 15:
            raise ValueError(f"interface name {device!r} is longer than 15 bytes")
        self.device = device
        self.fates = Fates(model, seed)
        self._fd: int | None = None
        self._loop: asyncio.AbstractEventLoop | None = None

    def open(self) -> None:
        fd = os.open("/dev/net/tun", os.O_RDWR | os.O_NONBLOCK)
        try:
            fcntl.ioctl(fd, _TUNSETIFF, struct.pack("16sH", self.device.encode(), _IFF_TUN | _IFF_NO_PI))
        except OSError:
            os.close(fd)
            raise
        self._fd = fd
        self._loop = asyncio.get_running_loop()
        self._loop.add_reader(fd, self._readable)

    def set_model(self, model: Impairment) -> None:
        self.fates.model = model

    def close(self) -> None:
        if self._fd is not None and self._loop is not None:
            self._loop.remove_reader(self._fd)
            os.close(self._fd)
            self._fd = None

    def _readable(self) -> None:
        assert self._fd is not None and self._loop is not None
        while True:
            try:
                packet = os.read(self._fd, 65535)
            except BlockingIOError:
                return
            if not packet or packet[0] >> 4 != 4:
                self.fates.counts["not-ipv4"] += 1
                continue
            for delay in self.fates.draw():
                self._loop.call_later(delay, self._write, packet)

    def _write(self, packet: bytes) -> None:
        if self._fd is not None:
            try:
                os.write(self._fd, packet)
            except OSError:
                self.fates.counts["write-error"] += 1


# ---------------------------------------------------------------------------------- command line

def _impairment(loss: float, delay_ms: float, diversity_ms: float, duplicate: float) -> Impairment:
    return Impairment(loss, delay_ms / 1000.0, diversity_ms / 1000.0, duplicate)


def _updated(model: Impairment, request: dict[str, Any]) -> Impairment:
    """The model with the fields of a ``set`` control line replaced."""
    fields = model.fields()
    unknown = set(request) - set(fields) - {"op"}
    if unknown:
        raise ValueError(f"unknown impairment fields {sorted(unknown)} (loss, delay_ms, diversity_ms, duplicate)")
    fields.update({k: float(v) for k, v in request.items() if k != "op"})
    return _impairment(**fields)


def _emit(event: str, **fields: Any) -> None:
    sys.stdout.write(json.dumps({"event": event, **fields}) + "\n")
    sys.stdout.flush()


async def _serve(args: argparse.Namespace) -> int:
    model = _impairment(args.loss, args.delay_ms, args.diversity_ms, args.duplicate)
    impairer: UdpRelay | TunImpairer
    if args.kind == "udp":
        try:
            agents = [int(a) for a in args.agents.split(",")]
        except ValueError:
            raise ValueError(f"--agents {args.agents!r} is not a comma-separated list of ids") from None
        impairer = UdpRelay(agents, model, args.seed, args.host)
        await impairer.open()
        _emit("ready", ports={str(a): "%s:%d" % impairer.port_of(a) for a in impairer.agents})
    else:
        impairer = TunImpairer(args.device, model, args.seed)
        impairer.open()
        _emit("ready", device=args.device)
    loop = asyncio.get_running_loop()
    stopped = asyncio.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        loop.add_signal_handler(sig, stopped.set)

    def command(line: str) -> None:
        try:
            request = json.loads(line)
            if request.get("op") == "set":
                impairer.set_model(_updated(impairer.fates.model, request))
                _emit("set", loss=impairer.fates.model.loss)
            elif request.get("op") == "stats":
                _emit("stats", **impairer.fates.counts)
            else:
                raise ValueError(f"unknown op {request.get('op')!r} (set, stats)")
        except (ValueError, TypeError, AttributeError) as error:
            _emit("error", message=str(error))

    read_lines(loop, command, stopped.set)
    await stopped.wait()
    impairer.close()
    _emit("bye", **impairer.fates.counts)
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m provide.relay", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="kind", required=True)
    udp = sub.add_parser("udp", help="a UDP forwarder between agents on one host")
    udp.add_argument("--agents", required=True, help="agent ids, e.g. 1,2,3")
    udp.add_argument("--host", default="127.0.0.1")
    tun = sub.add_parser("tun", help="impair packets routed through a TUN device (needs root)")
    tun.add_argument("--device", default="pvimp")
    for p in (udp, tun):
        p.add_argument("--loss", type=float, default=0.0)
        p.add_argument("--delay-ms", type=float, default=0.0)
        p.add_argument("--diversity-ms", type=float, default=0.0)
        p.add_argument("--duplicate", type=float, default=0.0)
        p.add_argument("--seed", type=int, default=1)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    return run_command_line("provide.relay", _parser(), _serve, argv)


if __name__ == "__main__":
    sys.exit(main())
