"""One PROViDE agent per process on UDP: ``python -m provide.agent --id N --group ADDR:PORT ...``

The agent declares and proposes what its options say, optionally echoes one variable into
another (``--echo FROM=TO``, the far end of the latency benchmark), and reports on stdout as JSON
lines. With ``--control`` it also reads JSON-line commands on stdin, which is how tests and
benchmarks drive agents in other processes or network namespaces::

    {"op": "declare", "name": "/x", "distribution": "monotonic-accepts",
     "acceptance": "happened-after", "decision": "unanimous"}
    {"op": "propose", "name": "/x", "value": [1, 2], "validity": 5.0}   # validity: seconds from now
    {"op": "propose", "name": "/x", "empty": true}                      # the empty proposal
    {"op": "read", "agent": 2, "name": "/goal"}       {"op": "write", "agent": 2, "name": "/goal", "value": 3}
    {"op": "state", "name": "/x"}   {"op": "team"}   {"op": "stats"}   {"op": "leave"}

Every line printed is an object with ``"event"`` (``ready``, ``joined``, ``left``, ``change``,
``distributed``, ``request``, ``state``, ``team``, ``stats``, ``error``, ``bye``) and ``"t"``, the
agent's local ``time.monotonic()`` clock (shared by all processes of one host, so benchmarks can
subtract times of different agents). End of stdin under ``--control``, SIGTERM and SIGINT make the
agent announce its departure and exit.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import signal
import sys
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

from .events import AgentJoined, AgentLeft, Change, Distributed, Event, RequestDone
from .methods import Acceptance, Decision, Distribution
from .node import Node
from .proposal import EMPTY
from .options import (CLI_ACCEPTANCES, add_network_arguments, add_node_arguments, incarnation, jsonable,
                      method_name, node_config, parse_declaration, parse_method, run_command_line,
                      udp_config)
from .udp import UdpTransport, start


class AgentProcess:
    """The agent behind the command line: a node, its transport, and the JSON-line reports."""

    def __init__(self, transport: UdpTransport, report_changes: bool, out: Any = None,
                 silent: bool = False) -> None:
        self.transport = transport
        self.node = transport.node
        self.report_changes = report_changes
        self.silent = silent
        self._out = out or sys.stdout
        self.stopped = asyncio.Event()
        self.node.add_listener(self._on_event)

    def emit(self, event: str, **fields: Any) -> None:
        self._write({"event": event, "t": self.transport.now(), **fields})

    def report(self, event: str, **fields: Any) -> None:
        """Like :meth:`emit` for what the protocol reports from inside its processing: stamped
        now, written once the datagrams of the current step are out (a pipe write costs as
        much as a datagram)."""
        if self.silent:
            return
        line = {"event": event, "t": self.transport.now(), **fields}
        asyncio.get_running_loop().call_soon(self._write, line)

    def _write(self, line: dict[str, Any]) -> None:
        self._out.write(json.dumps(line) + "\n")
        self._out.flush()

    def declare(self, name: str, distribution: Distribution, acceptance: Acceptance,
                decision: Decision) -> None:
        self.node.declare(name, distribution, acceptance, decision)
        if self.report_changes:
            self.node.subscribe(name, self._on_change)

    def echo(self, source: str, target: str) -> None:
        """Propose every value another agent brings for ``source`` as the own ``target``."""
        node = self.node

        def forward(change: Change) -> None:
            if change.agent != node.id and change.new is not None:
                node.propose(target, change.new.value, self.transport.now())

        node.subscribe(source, forward)

    # ------------------------------------------------------------------ reports

    def _on_change(self, change: Change) -> None:
        new = change.new
        self.report("change", name=change.name, agent=change.agent, cause=change.cause.value,
                  value=None if new is None else jsonable(new.value),
                  lamport=None if new is None else new.lamport)

    def _on_event(self, event: Event) -> None:
        if isinstance(event, AgentJoined):
            self.report("joined", agent=event.agent)
        elif isinstance(event, AgentLeft):
            self.report("left", agent=event.agent, reason=event.reason.value)
        elif isinstance(event, Distributed):
            self.report("distributed", name=event.name, lamport=event.lamport,
                      acknowledged=sorted(event.acknowledged), failed=sorted(event.failed),
                      started=event.started, finished=event.finished, superseded=event.superseded)
        elif isinstance(event, RequestDone):
            self.report("request", request=event.request, agent=event.agent, name=event.name, ok=event.ok,
                      value=None if event.proposal is None else jsonable(event.proposal.value))

    # ------------------------------------------------------------------ control

    def command(self, line: str) -> None:
        """Execute one JSON control line; errors are reported, never raised."""
        line = line.strip()
        if not line:
            return
        try:
            request = json.loads(line)
            if not isinstance(request, dict) or "op" not in request:
                raise ValueError("a control line is a JSON object with an \"op\"")
            self._execute(request)
        except (ValueError, TypeError, KeyError, RuntimeError) as error:
            self.emit("error", message=f"{type(error).__name__}: {error}", line=line[:200])

    def _execute(self, r: dict[str, Any]) -> None:
        node, now = self.node, self.transport.now()
        op = r["op"]
        if op == "declare":
            self.declare(r["name"],
                         parse_method(Distribution, r.get("distribution", "monotonic-updates"), "distribution"),
                         parse_method(Acceptance, r.get("acceptance", "happened-after"), "acceptance",
                                      CLI_ACCEPTANCES),
                         parse_method(Decision, r.get("decision", "own-proposal"), "decision"))
        elif op == "propose":
            validity = r.get("validity")
            node.propose(r["name"], EMPTY if r.get("empty") else r["value"], now,
                         None if validity is None else node.sync_time(now) + float(validity))
            self.emit("proposed", name=r["name"], tag=r.get("tag"), lamport=node.lamport)
        elif op == "read":
            self.emit("requested", request=node.read(int(r["agent"]), r["name"], now))
        elif op == "write":
            self.emit("requested", request=node.write(int(r["agent"]), r["name"], r["value"], now))
        elif op == "state":
            name = r["name"]
            self.emit("state", name=name, decision=jsonable(node.decide(name, now)),
                      proposals={str(a): jsonable(p.value) for a, p in sorted(node.proposals(name, now).items())})
        elif op == "team":
            links = {}
            for peer in sorted(node.team(now) - {node.id}):
                link = node.link(peer)
                links[str(peer)] = {"delay_ms": 1000 * link.delay.mu, "diversity_ms": 1000 * link.delay.b,
                                    "loss": link.loss, "resend_ms": 1000 * link.resend_time}
            self.emit("team", team=sorted(node.team(now)), sync_time=node.sync_time(now), links=links)
        elif op == "stats":
            s, ts = node.stats, self.transport.stats
            self.emit("stats", sent={method_name(k): v for k, v in sorted(s.sent.items())},
                      sent_bytes={method_name(k): v for k, v in sorted(s.sent_bytes.items())},
                      received={method_name(k): v for k, v in sorted(s.received.items())},
                      dropped={_key(k): v for k, v in s.dropped.items()}, filtered=dict(s.filtered),
                      transport={"sent": ts.sent, "sent_bytes": ts.sent_bytes, "received": ts.received,
                                 "received_bytes": ts.received_bytes, "dropped": dict(ts.dropped),
                                 "handshakes": dict(ts.handshakes)},
                      busy=node.busy)
        elif op in ("leave", "quit"):
            self.stopped.set()
        else:
            raise ValueError(f"unknown op {op!r} (declare, propose, read, write, state, team, stats, leave)")


def _key(reason: Any) -> str:
    return getattr(reason, "value", str(reason))


def read_lines(loop: asyncio.AbstractEventLoop, on_line: Callable[[str], None],
               on_end: Callable[[], None]) -> None:
    """Feed stdin lines to the event loop from a thread (works for pipes, files and terminals)."""

    def pump() -> None:
        for line in sys.stdin:
            loop.call_soon_threadsafe(on_line, line)
        loop.call_soon_threadsafe(on_end)

    threading.Thread(target=pump, daemon=True).start()


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m provide.agent", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--id", type=int, required=True, help="agent id (1..65535)")
    add_network_arguments(parser)
    add_node_arguments(parser)
    a = parser.add_argument_group("application")
    a.add_argument("--declare", action="append", default=[], metavar="NAME=DIST[,ACC[,DEC]]")
    a.add_argument("--propose", action="append", default=[], metavar="NAME=JSON",
                   help="propose a value (JSON; a bare word is a string) after --after seconds")
    a.add_argument("--after", type=float, default=0.0, help="seconds before the --propose values")
    a.add_argument("--echo", action="append", default=[], metavar="FROM=TO",
                   help="propose every remote value of FROM as the own value of TO")
    a.add_argument("--events", action="store_true", help="report changes of declared variables")
    a.add_argument("--silent", action="store_true",
                   help="report nothing on its own, only answer control lines (benchmarks)")
    a.add_argument("--control", action="store_true", help="read JSON-line commands on stdin")
    a.add_argument("--duration", type=float, help="leave after this many seconds")
    return parser


def _value(text: str) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


async def run(args: argparse.Namespace) -> int:
    node = Node(args.id, node_config(args), now=time.monotonic(), incarnation=incarnation(args))
    transport = await start(node, udp_config(args))
    agent = AgentProcess(transport, report_changes=args.events, silent=args.silent)
    for text in args.declare:
        agent.declare(*parse_declaration(text))
    for text in args.echo:
        source, sep, target = text.partition("=")
        if not sep:
            raise ValueError(f"--echo {text!r} is not FROM=TO")
        agent.echo(source, target)
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGTERM, signal.SIGINT):
        loop.add_signal_handler(sig, agent.stopped.set)
    host, port = transport.address
    agent.emit("ready", id=node.id, address=f"{host}:{port}", incarnation=node.incarnation)
    proposals = []
    for text in args.propose:
        name, sep, value = text.partition("=")
        if not sep:
            raise ValueError(f"--propose {text!r} is not NAME=VALUE")
        proposals.append((name, _value(value)))
    if proposals:
        loop.call_later(args.after, lambda: [node.propose(n, v, transport.now()) for n, v in proposals])
    if args.control:
        read_lines(loop, agent.command, agent.stopped.set)
    if args.duration is not None:
        loop.call_later(args.duration, agent.stopped.set)
    await agent.stopped.wait()
    await transport.close(announce=True)
    agent.emit("bye", stats={"sent": transport.stats.sent, "received": transport.stats.received,
                             "dropped": dict(transport.stats.dropped)})
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    return run_command_line("provide.agent", _parser(), run, argv)


if __name__ == "__main__":
    sys.exit(main())
