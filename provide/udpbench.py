"""Real-network benchmarks of chapter 11 (``python -m provide.bench ... --transport udp``).

- ``latency`` (figure 11.1): from a distribution command to the remote change notification, on
  loopback between two processes, beside a raw asyncio UDP echo of the same payload in the same
  run. Consistency and the raw figure are half a round trip (A proposes fire-and-forget, B's
  subscription proposes it back, A's subscription sees it; the raw client sends, the echo server
  answers); agreement is the full monotonic-updates distribution, command out and acknowledgement
  back, as the dissertation defines it. The three are interleaved trial by trial, so the
  machine's load affects them alike.
- ``replication`` and ``bandwidth`` (figures 11.3, 11.5): three agent processes, the master
  distributing trial after trial, over a link with 10 ms delay and the given loss.
- ``message-times`` (figure 11.4): one message after another from agent 1 to agent 2, by
  monotonic updates and by TCP over the same impaired link; time from sending to appearing at
  the receiver (both processes read the host's one monotonic clock).

Links: in network namespaces behind the TUN impairer (:mod:`provide.netns`) where root allows,
else on loopback behind the UDP relay (:mod:`provide.relay`), where TCP cannot be impaired and
the TCP figures are omitted with the reason. ``--network`` chooses explicitly.

The module also holds the benchmark's helper processes: ``python -m provide.udpbench echo
--bind ADDR:PORT``, ``tcp-recv --bind ADDR:PORT`` and ``tcp-send --to ADDR:PORT``.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import socket
import statistics
import struct
import sys
import time
from collections.abc import Sequence
from typing import Any

from .config import NodeConfig
from .events import ChangeCause, Distributed
from .fleet import AgentError, ChildProcess, Fleet
from .methods import Acceptance, Decision, Distribution
from .netns import StarNetwork, unavailable
from .node import Node
from .relay import Impairment
from .udp import Address, UdpConfig, parse_address, start

PORT = 47000
TCP_PORT = 47001


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def _median_us(samples: list[float]) -> float:
    return 1e6 * statistics.median(samples)


# ---------------------------------------------------------------------------------- latency

class _EchoClient(asyncio.DatagramProtocol):
    def __init__(self) -> None:
        self.waiting: asyncio.Future[float] | None = None

    def datagram_received(self, data: bytes, addr: tuple[str, int]) -> None:
        if self.waiting is not None and not self.waiting.done():
            self.waiting.set_result(time.monotonic())


async def _latency(size: int, trials: int, warm_up: int, heartbeat: float) -> dict[str, Any]:
    loop = asyncio.get_running_loop()
    echo_port, a_port, b_port = _free_port(), _free_port(), _free_port()
    echo = ChildProcess("provide.udpbench", ["echo", "--bind", f"127.0.0.1:{echo_port}"], name="echo server")
    names = ("/bench/ping", "/bench/pong", "/bench/agree")
    declares = [f"{names[0]}=fire-and-forget", f"{names[1]}=fire-and-forget", f"{names[2]}=monotonic-updates"]
    with Fleet() as fleet:
        try:
            far = fleet.start(2, ["--silent", "--bind", f"127.0.0.1:{b_port}", "--peer", f"127.0.0.1:{a_port}",
                                  "--heartbeat-ms", str(1000 * heartbeat), "--echo", f"{names[0]}={names[1]}",
                                  *[a for d in declares for a in ("--declare", d)]])
            echo.expect(lambda e: e.get("event") == "ready", 10.0, "the echo server")
            far.expect(lambda e: e.get("event") == "ready", 10.0, "agent 2")
            node = Node(1, NodeConfig(heartbeat_period=heartbeat), now=time.monotonic())
            for name, distribution in zip(names, (Distribution.FIRE_AND_FORGET, Distribution.FIRE_AND_FORGET,
                                                   Distribution.MONOTONIC_UPDATES)):
                node.declare(name, distribution, Acceptance.HAPPENED_AFTER, Decision.OWN_PROPOSAL)
            transport = await start(node, UdpConfig(peers=(("127.0.0.1", b_port),), bind=("127.0.0.1", a_port)))
            client = _EchoClient()
            raw, _ = await loop.create_datagram_endpoint(lambda: client, remote_addr=("127.0.0.1", echo_port))
            pong: dict[int, asyncio.Future[float]] = {}
            agreed: dict[int, asyncio.Future[Distributed]] = {}

            def on_pong(change: Any) -> None:
                if change.agent == 2 and change.cause is ChangeCause.REMOTE and change.new is not None:
                    future = pong.get(change.new.value[0])
                    if future is not None and not future.done():
                        future.set_result(time.monotonic())

            def on_event(event: Any) -> None:
                if isinstance(event, Distributed) and event.name == names[2]:
                    future = agreed.get(event.lamport)
                    if future is not None and not future.done():
                        future.set_result(event)

            node.subscribe(names[1], on_pong)
            node.add_listener(on_event)
            deadline = time.monotonic() + 10.0
            while 2 not in node.team(transport.now()):
                if time.monotonic() > deadline:
                    raise RuntimeError("agent 2 was not heard within 10 s")
                await asyncio.sleep(0.01)
            payload = bytes(size)
            samples: dict[str, list[float]] = {"raw": [], "consistency": [], "agreement": []}
            for k in range(warm_up + trials):
                client.waiting = loop.create_future()
                sent = time.monotonic()
                raw.sendto(payload)
                raw_time = (await asyncio.wait_for(client.waiting, 2.0) - sent) / 2

                pong[k] = loop.create_future()
                sent = time.monotonic()
                node.propose(names[0], [k, payload], sent)
                consistency = (await asyncio.wait_for(pong[k], 2.0) - sent) / 2
                del pong[k]

                node.propose(names[2], [k, payload], time.monotonic())
                lamport = node.proposals(names[2], transport.now())[1].lamport
                agreed[lamport] = loop.create_future()
                done = await asyncio.wait_for(agreed[lamport], 2.0)
                del agreed[lamport]
                if k >= warm_up:
                    samples["raw"].append(raw_time)
                    samples["consistency"].append(consistency)
                    samples["agreement"].append(done.finished - done.started)
            raw.close()
            await transport.close()
        finally:
            echo.stop()
    raw_us, consistency_us, agreement_us = (_median_us(samples[k]) for k in ("raw", "consistency", "agreement"))
    return {"size": size, "raw_udp_us": raw_us, "consistency_us": consistency_us, "agreement_us": agreement_us,
            "ratio_consistency": consistency_us / raw_us, "ratio_agreement": agreement_us / raw_us,
            "trials": trials}


def latency(args: argparse.Namespace, size: int) -> dict[str, Any]:
    """Figure 11.1: PROViDE consistency and agreement latency against raw UDP, same payload."""
    return asyncio.run(_latency(size, args.trials, max(args.trials // 20, 20), args.heartbeat_ms / 1000.0))


# ---------------------------------------------------------------------------------- testbeds

class Testbed:
    """``agents`` agents on an impaired link: namespaces behind the TUN impairer, or loopback
    behind the UDP relay. A ``with`` block; everything it started is stopped at its end."""

    def __init__(self, agents: int, model: Impairment, seed: int, network: str) -> None:
        reason = unavailable()
        if network == "namespaces" and reason is not None:
            raise SystemExit(f"--network namespaces: {reason}")
        self.kind = "loopback" if network == "loopback" or reason is not None else "namespaces"
        self.tcp_unavailable = (None if self.kind == "namespaces" else
                                f"TCP cannot be impaired on loopback ({reason or 'loopback chosen'})")
        self.agents = agents
        self.model = model
        self.seed = seed
        self._star: StarNetwork | None = None
        self._relay: ChildProcess | None = None
        self._ports: dict[int, str] = {}

    def __enter__(self) -> Testbed:
        m = self.model
        if self.kind == "namespaces":
            self._star = StarNetwork(self.agents, m, self.seed).__enter__()
        else:
            self._relay = ChildProcess("provide.relay", [
                "udp", "--agents", ",".join(str(i) for i in range(1, self.agents + 1)), *m.arguments(),
                "--seed", str(self.seed)], name="relay")
            ready = self._relay.expect(lambda e: e.get("event") == "ready", 10.0, "the relay")
            self._ports = ready["ports"]
        return self

    def __exit__(self, *exc: object) -> None:
        if self._star is not None:
            self._star.__exit__(*exc)
        if self._relay is not None:
            self._relay.stop()

    def agent_args(self, agent: int) -> tuple[list[str], list[str]]:
        """(arguments, command prefix) for agent ``agent``'s process."""
        others = [k for k in range(1, self.agents + 1) if k != agent]
        if self._star is not None:
            peers = [a for k in others for a in ("--peer", f"{self._star.address(k)}:{PORT}")]
            return ["--bind", f"{self._star.address(agent)}:{PORT}", *peers], self._star.prefix(agent)
        peers = [a for k in others for a in ("--peer", self._ports[str(k)])]
        return ["--bind", "127.0.0.1:0", *peers], []

    def address(self, agent: int) -> str:
        assert self._star is not None
        return self._star.address(agent)

    def prefix(self, agent: int) -> list[str]:
        return [] if self._star is None else self._star.prefix(agent)


def _start_team(fleet: Fleet, bed: Testbed, args: argparse.Namespace, *extra: str) -> None:
    for i in range(1, bed.agents + 1):
        argv, prefix = bed.agent_args(i)
        fleet.start(i, [*argv, "--heartbeat-ms", str(args.heartbeat_ms), "--retries", str(args.retries),
                        "--p-resend", str(args.p_resend), "--scope", "/live", "--seed", str(args.seed), *extra],
                    prefix)
    for i in range(1, bed.agents + 1):
        for j in range(1, bed.agents + 1):
            if j != i:
                fleet[i].expect(lambda e, j=j: e.get("event") == "joined" and e["agent"] == j, 15.0,
                                f"agent {j} joining", since=0)


def _model(args: argparse.Namespace, loss: float) -> Impairment:
    return Impairment(loss, args.delay_ms / 1000.0, args.diversity_ms / 1000.0)


_PROTOCOL = ("command", "ack", "short-ack")


def _protocol_bytes(fleet: Fleet) -> tuple[dict[str, int], dict[str, int]]:
    """Bytes and messages of the distribution protocol sent by all agents (heartbeats excluded)."""
    sent_bytes: dict[str, int] = dict.fromkeys(_PROTOCOL, 0)
    sent: dict[str, int] = dict.fromkeys(_PROTOCOL, 0)
    for agent in fleet.agents.values():
        stats = agent.request("stats", "stats", timeout=10.0)
        for kind in _PROTOCOL:
            sent_bytes[kind] += stats["sent_bytes"].get(kind, 0)
            sent[kind] += stats["sent"].get(kind, 0)
    return sent_bytes, sent


def _distribute_trials(args: argparse.Namespace, loss: float, distribution: str) -> dict[str, Any]:
    """Run the master's trials on a fresh testbed; the raw material of replication and bandwidth."""
    with Testbed(args.agents, _model(args, loss), args.seed, args.network) as bed, Fleet() as fleet:
        _start_team(fleet, bed, args)
        master = fleet[1]
        before = _protocol_bytes(fleet)
        started = time.monotonic()
        for i in range(args.trials):
            name = f"/bench/x{i}"
            master.send("declare", name=name, distribution=distribution)
            if args.bench == "bandwidth":
                master.send("propose", name=name, empty=True)           # an empty proposal (11.5)
            else:
                master.send("propose", name=name, value=i)
            time.sleep(max(started + (i + 1) * args.interval - time.monotonic(), 0.0))
        quiet_until = time.monotonic() + 30.0
        while time.monotonic() < quiet_until:
            busy = [a.request("stats", "stats", timeout=10.0)["busy"] for a in fleet.agents.values()]
            if not any(busy):
                break
            time.sleep(0.2)
        after = _protocol_bytes(fleet)            # (its replies also flush the event streams)
        outcomes = [e for e in master.events if e.get("event") == "distributed" and e["name"].startswith("/bench/x")]
        kind = bed.kind
    return {"outcomes": outcomes, "bytes": {k: after[0][k] - before[0][k] for k in _PROTOCOL},
            "messages": {k: after[1][k] - before[1][k] for k in _PROTOCOL}, "network": kind}


def replication(args: argparse.Namespace, loss: float) -> dict[str, Any]:
    """Figure 11.3 on real sockets: success and agreement time of the master's distributions."""
    run = _distribute_trials(args, loss, args.distribution)
    others = list(range(2, args.agents + 1))
    first: dict[str, dict[str, Any]] = {}
    for event in run["outcomes"]:
        if not event["superseded"]:
            first.setdefault(event["name"], event)
    times = [1000.0 * (e["finished"] - e["started"]) for e in first.values() if e["acknowledged"] == others]
    from .bench import replication_row          # bench imports this module: resolve at call time
    return {**replication_row(loss, times, args.trials), "network": run["network"]}


def bandwidth(args: argparse.Namespace, loss: float) -> dict[str, Any]:
    """Figures 11.5-11.8 on real sockets: protocol bytes per distribution of an empty proposal."""
    run = _distribute_trials(args, loss, args.distribution)
    n = args.agents
    sizes = {k: run["bytes"][k] // run["messages"][k] for k in _PROTOCOL if run["messages"][k]}
    formula = None
    if loss == 0.0:
        c_cmd, c_ack, c_sack = (sizes.get(k, 0) for k in _PROTOCOL)
        formula = {"monotonic-accepts": c_cmd + (n - 1) * c_ack + (n - 1) ** 2 * c_sack,       # eq. 11.1
                   "monotonic-updates": c_cmd + (n - 1) * c_ack}.get(args.distribution, c_cmd)  # eq. 11.2
    others = list(range(2, n + 1))
    succeeded = {e["name"] for e in run["outcomes"] if e["acknowledged"] == others}
    return {
        "loss": loss,
        "agents": n,
        "distribution": args.distribution,
        "bytes_measured": sum(run["bytes"].values()) / args.trials,
        "bytes_formula": formula,
        "message_sizes": {k.replace("-", "_"): v for k, v in sizes.items()},
        "success_rate": None if args.distribution == "fire-and-forget" else len(succeeded) / args.trials,
        "trials": args.trials,
        "network": run["network"],
    }


# ---------------------------------------------------------------------------------- message times

def _times(sent: dict[int, float], arrived: dict[int, float], count: int) -> tuple[float | None, float | None, float]:
    """Median and mean transmission time in ms of the delivered messages, and the delivered share."""
    delays = [1000.0 * (arrived[k] - t) for k, t in sent.items() if k in arrived]
    if not delays:
        return None, None, 0.0
    return statistics.median(delays), statistics.fmean(delays), len(delays) / count


def message_times(args: argparse.Namespace, loss: float) -> dict[str, Any]:
    """Figure 11.4: transmission times of PROViDE monotonic updates and of TCP under loss."""
    count, grace = args.trials, args.horizon_ms / 1000.0
    names = [f"/bench/m{k}" for k in range(count)]      # one variable per message: none supersedes another
    with Testbed(2, _model(args, loss), args.seed, args.network) as bed:
        with Fleet() as fleet:
            _start_team(fleet, bed, args, "--events")
            sender, receiver = fleet[1], fleet[2]
            for name in names:
                receiver.send("declare", name=name, distribution="monotonic-updates")
                sender.send("declare", name=name, distribution="monotonic-updates")
            receiver.request("team", "team")
            sender.request("team", "team")
            mark = len(receiver.events)
            sent: dict[int, float] = {}
            start = time.monotonic()
            for k, name in enumerate(names):
                sent[k] = sender.request("propose", "proposed", name=name, value=[k, "x" * args.size])["t"]
                time.sleep(max(start + (k + 1) * args.interval - time.monotonic(), 0.0))
            time.sleep(grace)
            receiver.request("team", "team")
            arrived: dict[int, float] = {}
            for event in receiver.events[mark:]:
                if event.get("event") == "change" and event["agent"] == 1 and event["value"]:
                    arrived.setdefault(event["value"][0], event["t"])
        provide = _times(sent, arrived, count)
        tcp: tuple[float | None, float | None, float | None] = (None, None, None)
        if bed.tcp_unavailable is None:
            tcp = _tcp_times(bed, count, args.interval, args.size, grace)
        network, note = bed.kind, bed.tcp_unavailable
    return {
        "loss": loss,
        "provide_median_ms": provide[0],
        "provide_mean_ms": provide[1],
        "provide_delivered": provide[2],
        "tcp_median_ms": tcp[0],
        "tcp_mean_ms": tcp[1],
        "tcp_delivered": tcp[2],
        "tcp_note": note,
        "messages": count,
        "network": network,
    }


def _tcp_times(bed: Testbed, count: int, interval: float, size: int,
               grace: float) -> tuple[float | None, float | None, float]:
    """The same messages over one TCP connection across the same impaired link; a connection
    that cannot be made within 30 s delivers nothing."""
    receiver = ChildProcess("provide.udpbench", ["tcp-recv", "--bind", f"{bed.address(2)}:{TCP_PORT}"],
                            prefix=bed.prefix(2), name="tcp receiver")
    sender = None
    try:
        receiver.expect(lambda e: e.get("event") == "ready", 10.0, "the TCP receiver")
        sender = ChildProcess("provide.udpbench", ["tcp-send", "--to", f"{bed.address(2)}:{TCP_PORT}",
                                                   "--count", str(count), "--interval", str(interval),
                                                   "--size", str(size)], prefix=bed.prefix(1), name="tcp sender")
        try:
            sender.expect(lambda e: e.get("event") == "done", count * interval + 35.0, "the TCP sender")
        except AgentError:
            pass                                      # no connection, or it stalled: count what came
        time.sleep(grace)
    finally:
        if sender is not None:
            sender.stop()
        receiver.stop()
    sent = {e["k"]: e["t"] for e in (sender.events if sender else []) if e.get("event") == "sent"}
    arrived = {e["k"]: e["t"] for e in receiver.events if e.get("event") == "received"}
    return _times(sent, arrived, count)


# ---------------------------------------------------------------------------------- helper processes

def _print(event: str, **fields: Any) -> None:
    sys.stdout.write(json.dumps({"event": event, **fields}) + "\n")
    sys.stdout.flush()


class _Echo(asyncio.DatagramProtocol):
    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        self.transport: asyncio.DatagramTransport = transport  # type: ignore[assignment]

    def datagram_received(self, data: bytes, addr: tuple[str, int]) -> None:
        self.transport.sendto(data, addr)


async def _echo(bind: Address) -> None:
    loop = asyncio.get_running_loop()
    await loop.create_datagram_endpoint(_Echo, local_addr=bind)
    _print("ready")
    await loop.run_in_executor(None, sys.stdin.read)      # until the controller closes stdin


def _tcp_recv(bind: Address) -> None:
    server = socket.create_server(bind)
    _print("ready")
    connection, _ = server.accept()
    buffer = b""
    while True:
        chunk = connection.recv(65536)
        if not chunk:
            break
        buffer += chunk
        while len(buffer) >= 8:
            k, length = struct.unpack_from("!II", buffer)
            if len(buffer) < 8 + length:
                break
            _print("received", k=k, t=time.monotonic())
            buffer = buffer[8 + length:]


def _tcp_send(to: Address, count: int, interval: float, size: int) -> None:
    connection = socket.create_connection(to, timeout=30.0)
    connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    start = time.monotonic()
    for k in range(count):
        _print("sent", k=k, t=time.monotonic())
        connection.sendall(struct.pack("!II", k, size) + bytes(size))
        time.sleep(max(start + (k + 1) * interval - time.monotonic(), 0.0))
    _print("done")
    connection.settimeout(None)
    sys.stdin.read()                                       # keep the connection until told to stop
    connection.close()


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m provide.udpbench", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="role", required=True)
    sub.add_parser("echo").add_argument("--bind", required=True)
    sub.add_parser("tcp-recv").add_argument("--bind", required=True)
    send = sub.add_parser("tcp-send")
    send.add_argument("--to", required=True)
    send.add_argument("--count", type=int, default=100)
    send.add_argument("--interval", type=float, default=0.1)
    send.add_argument("--size", type=int, default=10)
    args = parser.parse_args(argv)
    if args.role == "echo":
        asyncio.run(_echo(parse_address(args.bind, "--bind")))
    elif args.role == "tcp-recv":
        _tcp_recv(parse_address(args.bind, "--bind"))
    else:
        _tcp_send(parse_address(args.to, "--to"), args.count, args.interval, args.size)
    return 0


if __name__ == "__main__":
    sys.exit(main())
