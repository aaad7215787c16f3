"""Command-line options shared by the agent, the monitor and the real-network benchmarks.

Method names are the enums' names in lower case with dashes (``monotonic-accepts``,
``happened-after``, ``weak-agreement``); network options become a :class:`~provide.udp.UdpConfig`.
Every error names the option and the offending value.
"""

from __future__ import annotations

import argparse
import asyncio
import math
import sys
from collections.abc import Callable, Coroutine, Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Any, NoReturn, TypeVar

from .auth import load_key
from .config import NodeConfig
from .incarnation import at_start
from .methods import Acceptance, Decision, Distribution
from .proposal import EMPTY
from .udp import UdpConfig, parse_address

E = TypeVar("E", bound=Enum)

#: Acceptance methods a command line can name: the others need an ordering object.
CLI_ACCEPTANCES = (Acceptance.HAPPENED_AFTER, Acceptance.MOST_RECENT, Acceptance.COLLECTION)


def method_name(member: Enum) -> str:
    return member.name.lower().replace("_", "-")


def parse_method(enum: type[E], text: str, what: str, allowed: tuple[E, ...] | None = None) -> E:
    choices = allowed if allowed is not None else tuple(enum)
    for member in choices:
        if method_name(member) == text.strip().lower():
            return member
    raise ValueError(f"{what} {text!r} is not one of {', '.join(method_name(m) for m in choices)}")


def parse_declaration(text: str) -> tuple[str, Distribution, Acceptance, Decision]:
    """``NAME=DIST[,ACC[,DEC]]`` (defaults: monotonic-updates, happened-after, own-proposal)."""
    name, sep, methods = text.partition("=")
    if not sep or not name:
        raise ValueError(f"--declare {text!r} is not NAME=DISTRIBUTION[,ACCEPTANCE[,DECISION]]")
    parts = [p for p in methods.split(",")]
    if len(parts) > 3:
        raise ValueError(f"--declare {text!r} names more than three methods")
    distribution = parse_method(Distribution, parts[0], "distribution") if parts[0] else Distribution.MONOTONIC_UPDATES
    acceptance = (parse_method(Acceptance, parts[1], "acceptance", CLI_ACCEPTANCES)
                  if len(parts) > 1 and parts[1] else Acceptance.HAPPENED_AFTER)
    decision = parse_method(Decision, parts[2], "decision") if len(parts) > 2 and parts[2] else Decision.OWN_PROPOSAL
    return name, distribution, acceptance, decision


class OneLineParser(argparse.ArgumentParser):
    """An argument parser whose errors are one line, ``PROG: --option: problem``, exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: {message.removeprefix('argument ')}\n")


@dataclass(frozen=True)
class Number:
    """The argparse type of a numeric option with its range: NaN, the infinities, a fraction
    for an integer and a value out of range are refused with the rule in the message."""

    kind: type
    low: float
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def describe(self) -> str:
        if self.kind is int:
            return f"an integer in {self.low}..{self.high}" if self.high is not None else \
                f"an integer >= {self.low}"
        if self.high is not None:
            return (f"a number in {'(' if self.low_open else '['}{self.low:g}, "
                    f"{self.high:g}{')' if self.high_open else ']'}")
        return f"a finite number {'>' if self.low_open else '>='} {self.low:g}"

    def __call__(self, text: str) -> Any:
        try:
            value = self.kind(text)
        except ValueError:
            value = None
        ok = value is not None and math.isfinite(value)
        ok = ok and (value > self.low if self.low_open else value >= self.low)
        ok = ok and (self.high is None or (value < self.high if self.high_open else value <= self.high))
        if not ok:
            raise argparse.ArgumentTypeError(f"must be {self.describe()}, got {text!r}")
        return value


@dataclass(frozen=True)
class NumberList:
    """A comma-separated list of at least one :class:`Number` (a sweep)."""

    item: Number

    def __call__(self, text: str) -> list[Any]:
        parts = [part.strip() for part in text.split(",")]
        if "" in parts:
            raise argparse.ArgumentTypeError(f"must be one value or a comma-separated list, each "
                                             f"{self.item.describe()}, got {text!r}")
        return [self.item(part) for part in parts]


def add_network_arguments(parser: argparse.ArgumentParser) -> None:
    g = parser.add_argument_group("network")
    g.add_argument("--group", metavar="ADDR:PORT", help="multicast group of the team, e.g. 239.255.0.1:47000")
    g.add_argument("--interface", metavar="ADDR",
                   help="local address of the interface for multicast (127.0.0.1 for loopback)")
    g.add_argument("--peer", metavar="ADDR:PORT", action="append", default=[],
                   help="unicast every broadcast to this address too (repeatable)")
    g.add_argument("--bind", metavar="ADDR:PORT", default="0.0.0.0:0", help="own unicast socket")
    g.add_argument("--ttl", type=int, default=1, help="multicast time to live")
    k = parser.add_argument_group("authentication (a shared team key; all agents need the same)")
    k.add_argument("--key-file", metavar="PATH", help="file with the key (raw bytes or hex)")
    k.add_argument("--key-hex", metavar="HEX", help="the key in hexadecimal")
    k.add_argument("--key-env", metavar="VAR", help="environment variable holding the key in hex")


def add_node_arguments(parser: argparse.ArgumentParser) -> None:
    g = parser.add_argument_group("protocol")
    g.add_argument("--heartbeat-ms", type=float, default=500.0)
    g.add_argument("--retries", type=int, default=10)
    g.add_argument("--p-resend", type=float, default=0.75, help="P(D_e <= t_r) of eq. 7.22")
    g.add_argument("--scope", action="append", default=[], help="scope of interest (repeatable; default /)")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--state-dir", metavar="DIR",
                   help="keep the agent's last incarnation here, so that a restart gets a larger one "
                        "even if the clock went back (default: the wall clock at start only)")


def udp_config(args: argparse.Namespace) -> UdpConfig:
    group = parse_address(args.group, "--group") if args.group else None
    peers = tuple(parse_address(p, "--peer") for p in args.peer)
    key = load_key(args.key_file, args.key_hex, args.key_env)
    return UdpConfig(group=group, peers=peers, bind=parse_address(args.bind, "--bind"),
                     interface=args.interface, ttl=args.ttl, key=key)


def incarnation(args: argparse.Namespace) -> int:
    """This run's incarnation: the wall clock at start, above the one in ``--state-dir``."""
    return at_start(args.id, args.state_dir)


def node_config(args: argparse.Namespace) -> NodeConfig:
    return NodeConfig(heartbeat_period=args.heartbeat_ms / 1000.0, retries=args.retries,
                      p_resend=args.p_resend, scopes=tuple(args.scope) or ("/",), seed=args.seed)


def jsonable(value: Any) -> Any:
    """A proposal value as JSON: EMPTY -> None, bytes -> their length, containers recursively."""
    if value is EMPTY:
        return None
    if isinstance(value, bytes):
        return {"bytes": len(value)}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    return value


def run_command_line(prog: str, parser: argparse.ArgumentParser,
                     run: Callable[[argparse.Namespace], Coroutine[Any, Any, int]],
                     argv: Sequence[str] | None) -> int:
    """Parse, run the asyncio program, and turn bad input or an unusable socket into a message
    on stderr and exit status 2 instead of a traceback."""
    args = parser.parse_args(argv)
    try:
        return asyncio.run(run(args))
    except (ValueError, OSError) as error:
        print(f"{prog}: {error}", file=sys.stderr)
        return 2
