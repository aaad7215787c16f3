"""The PROViDE monitor (8.8): a console agent to inspect and steer a team over UDP.

``python -m provide.monitor --group 239.255.0.1:47000 --interface 127.0.0.1 [--quiet]``

The monitor hosts a node that joins the team like any agent: it answers, acknowledges, adopts and
takes part in time synchronisation. In quiet mode it only listens — its store follows every
datagram it receives, but it sends nothing on its own (no heartbeats, acknowledgements, answers or
adopted proposals), so it is not counted in anyone's decisions; what the user explicitly does
(``cmd``, ``req``, ``write``) is still sent. Commands (``help`` lists them)::

    cd [SCOPE]             change the current scope (``..`` and relative scopes work)
    ls [SCOPE]             variables inside the scope: proposals by agent and the decision
    cmd [-l LEVEL] [-a ACCEPTANCE] NAME VALUE
                           propose and distribute (default: monotonic accepts, happened-after,
                           or the methods the variable's proposals already carry)
    set NAME VALUE         set the own proposal of a local (level 0) variable
    req AGENT NAME         read an agent's proposal remotely (7.3.5)
    write AGENT NAME VALUE set an agent's proposal remotely (7.3.5)
    add AGENT / rem AGENT  announce that an agent engaged / disengaged (7.5)
    tasks                  running protocol tasks
    robots                 the team with each link's delay, loss and resend time
    time                   local and synchronised clock
    quiet [on|off]         switch quiet mode
    sleep SECONDS          let the protocol run (for scripts)
    wait [SECONDS]         until no protocol task runs (at most SECONDS, default 5)
    help [COMMAND] / quit

Values are JSON (``3``, ``2.5``, ``"two words"``, ``[1, "a", [2]]``, ``{"k": 1}``, ``true``,
``null``); a single bare word is a string. Names without a leading ``/`` are relative to the
current scope. Commands come from a terminal or, one per line, from a pipe or ``--script``.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import shlex
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any, TextIO

from .agent import read_lines
from .events import AgentJoined, AgentLeft, Event, RequestDone
from .methods import Acceptance, Decision, Distribution
from .names import check_name, check_scope, scope_of, within
from .node import Node, Outgoing
from .options import (CLI_ACCEPTANCES, add_network_arguments, add_node_arguments, incarnation, jsonable,
                      run_command_line,
                      method_name, node_config, parse_method, udp_config)
from .udp import UdpTransport, start
from .wire import Ack, Command, MsgType, ShortAck

DEFAULT_ID = 65534


class CommandError(ValueError):
    """A command line the monitor cannot execute; the message says what to type instead."""


def parse_value(text: str) -> Any:
    """A value typed by the user: JSON, or a single bare word as a string."""
    text = text.strip()
    if not text:
        raise CommandError("a value is missing")
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        if len(text.split()) == 1 and not any(c in text for c in "[]{}\",:"):
            return text
        raise CommandError(f"cannot read the value {text!r}: {error.msg} at character {error.pos + 1} "
                           f"(values are JSON; quote strings with spaces)") from None


class QuietFilter:
    """Withholds every datagram except what the user explicitly sent: commands distributing
    the proposals of ``cmd`` (and their resends), remote reads and writes, and the short
    acknowledgements that complete the user's own level-3 distributions."""

    def __init__(self, node: Node) -> None:
        self.node = node
        self.enabled = False
        self.commanded: set[tuple[str, int]] = set()
        self._acks_for_us: set[int] = set()

    def incoming(self, payload: bytes) -> None:
        if not self.enabled:
            return
        message = self.node.codec.decode(payload)
        if isinstance(message, Ack) and message.origin == self.node.id and message.confirm:
            self._acks_for_us.add(message.msg_id)

    def allow(self, out: Outgoing) -> bool:
        if not self.enabled or out.kind in (MsgType.READ, MsgType.WRITE):
            return True
        if out.kind is MsgType.COMMAND:
            message = self.node.codec.decode(out.data)
            return (isinstance(message, Command) and not message.update
                    and (message.name, message.proposal.lamport) in self.commanded)
        if out.kind is MsgType.SHORT_ACK:
            message = self.node.codec.decode(out.data)
            return isinstance(message, ShortAck) and message.acked_id in self._acks_for_us
        return False


class Monitor:
    def __init__(self, transport: UdpTransport, out: TextIO | None = None) -> None:
        self.transport = transport
        self.node = transport.node
        self.out = out or sys.stdout
        self.cwd = "/"
        self.quiet = QuietFilter(self.node)
        self.stopped = asyncio.Event()
        transport.outgoing_filter = self.quiet.allow
        transport.incoming_hook = self.quiet.incoming
        self.node.add_listener(self._on_event)
        self._commands: dict[str, Callable[[list[str], str], Any]] = {
            "cd": self.cd, "ls": self.ls, "cmd": self.cmd, "set": self.set, "req": self.req,
            "write": self.write, "add": self.add, "rem": self.rem, "tasks": self.tasks,
            "robots": self.robots, "time": self.time, "quiet": self.set_quiet, "sleep": self.sleep,
            "wait": self.wait, "help": self.help, "quit": self.quit, "exit": self.quit,
        }

    def say(self, text: str) -> None:
        self.out.write(text + "\n")
        self.out.flush()

    @property
    def prompt(self) -> str:
        return f"provide {self.node.id}{' (quiet)' if self.quiet.enabled else ''} {self.cwd}> "

    async def execute(self, line: str) -> None:
        """Run one command line; mistakes are explained, never raised."""
        line = line.strip()
        if not line or line.startswith("#"):
            return
        word, _, rest = line.partition(" ")
        handler = self._commands.get(word.lower())
        if handler is None:
            self.say(f"unknown command {word!r}; type help for the list")
            return
        try:
            args = shlex.split(rest)
        except ValueError as error:
            self.say(f"{word}: {error}")
            return
        try:
            result = handler(args, rest)
            if asyncio.iscoroutine(result):
                await result
        except (CommandError, ValueError, TypeError, RuntimeError) as error:
            self.say(f"{word}: {error}")

    # ------------------------------------------------------------------ helpers

    def _now(self) -> float:
        return self.transport.now()

    def _name(self, text: str) -> str:
        if not text.startswith("/"):
            text = ("" if self.cwd == "/" else self.cwd) + "/" + text
        return check_name(_normalise(text))

    @staticmethod
    def _agent(text: str) -> int:
        if not text.isdigit() or int(text) < 1:
            raise CommandError(f"{text!r} is not an agent id (a positive integer)")
        return int(text)

    @staticmethod
    def _need(args: list[str], count: int, usage: str) -> None:
        if len(args) < count:
            raise CommandError(f"usage: {usage}")

    @staticmethod
    def _rest_after(rest: str, words: int) -> str:
        """The raw text after the first ``words`` words (a JSON value may contain spaces)."""
        parts = rest.split(None, words)
        return parts[words] if len(parts) > words else ""

    def _methods_of(self, name: str) -> tuple[Distribution, Acceptance] | None:
        proposals = self.node.proposals(name, self._now())
        for proposal in proposals.values():
            return proposal.distribution, proposal.acceptance
        return None

    # ------------------------------------------------------------------ commands

    def cd(self, args: list[str], rest: str) -> None:
        target = args[0] if args else "/"
        path = target if target.startswith("/") else ("" if self.cwd == "/" else self.cwd) + "/" + target
        self.cwd = check_scope(_normalise(path))
        self.say(self.cwd)

    def ls(self, args: list[str], rest: str) -> None:
        scope = self.cwd if not args else check_scope(_normalise(
            args[0] if args[0].startswith("/") else ("" if self.cwd == "/" else self.cwd) + "/" + args[0]))
        now = self._now()
        names = sorted(n for n in self.node.variables(scope) if within(scope_of(n), scope))
        if not names:
            self.say(f"no variables in {scope}")
        for name in names:
            proposals = self.node.proposals(name, now)
            decision = self.node.decide(name, now)
            methods = next(iter(proposals.values()), None)
            kind = "" if methods is None else f" ({method_name(methods.distribution)}, {method_name(methods.acceptance)})"
            self.say(f"{name}{kind}  decision: {_show(decision)}")
            for agent, proposal in sorted(proposals.items()):
                until = "" if proposal.validity is None else f"  valid {proposal.validity - self.node.sync_time(now):.2f} s"
                self.say(f"  {agent:>5}: {_show(proposal.value)}  lamport {proposal.lamport}{until}")

    def cmd(self, args: list[str], rest: str) -> None:
        usage = "cmd [-l LEVEL] [-a ACCEPTANCE] NAME VALUE"
        distribution = acceptance = None
        words = 0
        while len(args) > words + 1 and args[words] in ("-l", "-a"):
            flag, value = args[words], args[words + 1]
            if flag == "-l":
                distribution = _level(value)
            else:
                acceptance = parse_method(Acceptance, value, "acceptance", CLI_ACCEPTANCES)
            words += 2
        self._need(args, words + 2, usage)
        name = self._name(args[words])
        value = parse_value(self._rest_after(rest, words + 1))
        known = self._methods_of(name)
        if distribution is None:
            distribution = known[0] if known else Distribution.MONOTONIC_ACCEPTS
        if acceptance is None:
            acceptance = known[1] if known and known[1] in CLI_ACCEPTANCES else Acceptance.HAPPENED_AFTER
        self.node.declare(name, distribution, acceptance, Decision.OWN_PROPOSAL)
        now = self._now()
        self.node.propose(name, value, now)
        own = self.node.proposals(name, now)[self.node.id]
        self.quiet.commanded.add((name, own.lamport))
        self.say(f"{name} := {_show(value)} ({method_name(distribution)}, {method_name(acceptance)})")

    def set(self, args: list[str], rest: str) -> None:
        self._need(args, 2, "set NAME VALUE")
        name = self._name(args[0])
        value = parse_value(self._rest_after(rest, 1))
        self.node.declare(name, Distribution.LOCAL, Acceptance.HAPPENED_AFTER, Decision.OWN_PROPOSAL)
        self.node.propose(name, value, self._now())
        self.say(f"{name} := {_show(value)} (local: readable and writable with req/write)")

    def req(self, args: list[str], rest: str) -> None:
        self._need(args, 2, "req AGENT NAME")
        agent, name = self._agent(args[0]), self._name(args[1])
        request = self.node.read(agent, name, self._now())
        self.say(f"request {request}: read {name} at {agent}")

    def write(self, args: list[str], rest: str) -> None:
        self._need(args, 3, "write AGENT NAME VALUE")
        agent, name = self._agent(args[0]), self._name(args[1])
        value = parse_value(self._rest_after(rest, 2))
        request = self.node.write(agent, name, value, self._now())
        self.say(f"request {request}: write {name} at {agent} := {_show(value)}")

    def add(self, args: list[str], rest: str) -> None:
        self._need(args, 1, "add AGENT")
        agent = self._agent(args[0])
        self.node.join(agent, self._now())
        self.say(f"agent {agent} engaged")

    def rem(self, args: list[str], rest: str) -> None:
        self._need(args, 1, "rem AGENT")
        agent = self._agent(args[0])
        self.node.forget(agent, self._now())
        self.say(f"agent {agent} disengaged")

    def tasks(self, args: list[str], rest: str) -> None:
        lines = self.node.tasks()
        self.say("\n".join(lines) if lines else "no running tasks")

    def robots(self, args: list[str], rest: str) -> None:
        now = self._now()
        for agent in sorted(self.node.team(now)):
            if agent == self.node.id:
                self.say(f"{agent:>5}  (this monitor)")
                continue
            link = self.node.link(agent)
            host = self.transport.routes.get(agent)
            where = "?" if host is None else f"{host[0]}:{host[1]}"
            self.say(f"{agent:>5}  {where:<21}  delay {1000 * link.delay.mu:.2f} ms (b {1000 * link.delay.b:.2f})"
                     f"  loss {100 * link.loss:.1f} %  resend {1000 * link.resend_time:.1f} ms")

    def time(self, args: list[str], rest: str) -> None:
        now = self._now()
        sync = self.node.sync_time(now)
        self.say(f"local {now:.6f}  synchronised {sync:.6f}  offset {1000 * (sync - now):+.3f} ms")

    def set_quiet(self, args: list[str], rest: str) -> None:
        if args:
            if args[0] not in ("on", "off"):
                raise CommandError("usage: quiet [on|off]")
            self.quiet.enabled = args[0] == "on"
        self.say(f"quiet mode {'on' if self.quiet.enabled else 'off'}")

    async def sleep(self, args: list[str], rest: str) -> None:
        self._need(args, 1, "sleep SECONDS")
        await asyncio.sleep(_seconds(args[0]))

    async def wait(self, args: list[str], rest: str) -> None:
        limit = _seconds(args[0]) if args else 5.0
        deadline = time.monotonic() + limit
        while self.node.busy and time.monotonic() < deadline:
            await asyncio.sleep(0.01)
        self.say("tasks done" if not self.node.busy else f"tasks still running after {limit} s")

    def help(self, args: list[str], rest: str) -> None:
        block = (__doc__ or "").split("::", 1)[1].strip("\n").split("\n\n")[0]
        lines = [line[4:] for line in block.splitlines()]
        if args:
            lines = [line for line in lines if args[0] in _commands_of(line)]
            if not lines:
                raise CommandError(f"no command {args[0]!r}; type help for the list")
        self.say("\n".join(lines))

    def quit(self, args: list[str], rest: str) -> None:
        self.stopped.set()

    def _on_event(self, event: Event) -> None:
        if isinstance(event, RequestDone):
            if event.ok:
                value = "nothing" if event.proposal is None else _show(event.proposal.value)
                self.say(f"[request {event.request}] {event.name} at {event.agent}: {value}")
            else:
                self.say(f"[request {event.request}] {event.name} at {event.agent}: no answer")
        elif isinstance(event, AgentJoined):
            self.say(f"[agent {event.agent} joined]")
        elif isinstance(event, AgentLeft):
            self.say(f"[agent {event.agent} left: {event.reason.value}]")


def _commands_of(help_line: str) -> set[str]:
    """The command names a help line describes (``add AGENT / rem AGENT`` describes two)."""
    words = help_line.split()
    names = {words[0]} if words else set()
    if len(words) > 3 and words[2] == "/":
        names.add(words[3])
    return names


def _normalise(path: str) -> str:
    parts: list[str] = []
    for part in path.split("/"):
        if part in ("", "."):
            continue
        if part == "..":
            if parts:
                parts.pop()
        else:
            parts.append(part)
    return "/" + "/".join(parts)


def _level(text: str) -> Distribution:
    if text.isdigit():
        level = int(text)
        if level > 3:
            raise CommandError(f"level {level} is not 0..3")
        return Distribution(level)
    return parse_method(Distribution, text, "distribution")


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise CommandError(f"{text!r} is not a number of seconds") from None
    if not 0.0 <= value <= 3600.0:
        raise CommandError(f"{value} s is not in 0..3600")
    return value


def _show(value: Any) -> str:
    return json.dumps(jsonable(value))


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m provide.monitor", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--id", type=int, default=DEFAULT_ID, help=f"agent id of the monitor (default {DEFAULT_ID})")
    parser.add_argument("--quiet", action="store_true", help="start in quiet mode")
    parser.add_argument("--script", metavar="FILE", help="read commands from FILE instead of stdin")
    add_network_arguments(parser)
    add_node_arguments(parser)
    return parser


async def run(args: argparse.Namespace) -> int:
    node = Node(args.id, node_config(args), now=time.monotonic(), incarnation=incarnation(args))
    transport = await start(node, udp_config(args))
    monitor = Monitor(transport)
    monitor.quiet.enabled = args.quiet
    loop = asyncio.get_running_loop()
    lines: asyncio.Queue[str | None] = asyncio.Queue()
    interactive = args.script is None and sys.stdin.isatty()
    if args.script is not None:
        try:
            with open(args.script, encoding="utf-8") as handle:
                for line in handle:
                    lines.put_nowait(line)
        except OSError as error:
            raise ValueError(f"--script {args.script}: {error.strerror}") from None
        lines.put_nowait(None)
    else:
        read_lines(loop, lines.put_nowait, lambda: lines.put_nowait(None))
    host, port = transport.address
    monitor.say(f"PROViDE monitor, agent {node.id} at {host}:{port}; type help")
    while not monitor.stopped.is_set():
        if interactive:
            sys.stdout.write(monitor.prompt)
            sys.stdout.flush()
        line = await lines.get()
        if line is None:
            break
        await monitor.execute(line)
    await transport.close(announce=not monitor.quiet.enabled)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    return run_command_line("provide.monitor", _parser(), run, argv)


if __name__ == "__main__":
    sys.exit(main())
