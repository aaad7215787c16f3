"""Packets that poison a team, measured: ``python -m provide.attackbench [--attack A]
[--senders one|many] [--json]``.

Each attack runs on a fresh node or team (docs/provide.md, "Limits"; figures in
docs/benchmarks.md):

- ``lamport``: three agents negotiate 17 values one after another (monotonic updates, unanimous
  agreement); first, a packet from an unknown agent, carrying a proposal with Lamport time
  ``2**47 - 5`` (or ``2**63 - 1``), reaches every agent. Reports the rounds on which all three
  decided the new value, the packets dropped, and the error if one escaped. (With ``copies``
  the packet is sent that many times, ``spacing`` seconds apart, as a sender that insists would.)
- ``names``: 20,000 commands, each for a new variable name, with a 16-byte value;
- ``values``: 2,000 commands, each for a new name, with a 60,000-byte value;
- ``retransmissions``: 20,000 copies of one proposal under distinct message identifiers;
- ``expiries``: 20,000 successive proposals for one variable, each valid for ten years;

from one sender, or from as many senders as packets. Each flood reports the memory the node
holds afterwards (tracemalloc, after a garbage collection, less the idle node), its variables, the
packets dropped and the proposals not kept (``filtered``), by reason. Only the public interface is used, so the same module measures
any version of the node.
"""

from __future__ import annotations

import argparse
import gc
import json
import sys
import time
import tracemalloc
from collections.abc import Iterator, Sequence
from typing import Any

import msgpack

from .config import NodeConfig
from .methods import Acceptance, Decision, Distribution
from .node import Node
from .proposal import Proposal
from .sim import SimNetwork, UniformChannel
from .wire import VERSION, Codec, Command

ROUNDS_NAME = "/team/round"
#: (attack, packets, value bytes) of the floods, as in the issue.
FLOODS = {"names": (20_000, 16), "values": (2_000, 60_000), "retransmissions": (20_000, 16),
          "expiries": (20_000, 16)}


def _reasons(node: Node) -> dict[str, int]:
    return {getattr(k, "value", str(k)): v for k, v in sorted(node.stats.dropped.items(), key=str)}


def poison_packet(lamport: int, sender: int = 9) -> bytes:
    """A command for ``/poison`` whose proposal carries logical time ``lamport`` (built by hand,
    so that any time can be sent; the message id is that of a sender at logical time 1)."""
    return msgpack.packb([VERSION, 2, sender, 1, (1 << 16) | sender, "/poison",
                          [lamport, False, "poison", 0, None, int(Distribution.MONOTONIC_UPDATES),
                           0], [], False], use_bin_type=True)


def poison_rounds(lamport: int | None, rounds: int = 17, seed: int = 1,
                  config: NodeConfig | None = None, copies: int = 1,
                  spacing: float = 0.6) -> dict[str, Any]:
    """The ``lamport`` experiment: rounds that reach agreement after the poison packet."""
    config = config or NodeConfig(heartbeat_period=0.2)
    net = SimNetwork(seed=seed, channel=UniformChannel(0.0, 0.010, 0.001))
    nodes = [Node(i, config) for i in (1, 2, 3)]
    for node in nodes:
        net.add(node)
        node.declare(ROUNDS_NAME, Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER,
                     Decision.UNANIMOUS)
    net.run_until(1.0)
    if lamport is not None:
        data = poison_packet(lamport)
        for node in nodes:
            for copy in range(copies):
                net.at(1.05 + spacing * copy, lambda node=node: node.receive(data, net.local_time(node.id)))
    outcomes: list[bool] = []
    error = None
    try:
        for r in range(rounds):
            start = 1.1 + 0.5 * r
            net.run_until(start)
            proposer = nodes[r % len(nodes)]
            proposer.propose(ROUNDS_NAME, r, net.local_time(proposer.id))
            net.run_until(start + 0.5)
            outcomes.append(all(n.decide(ROUNDS_NAME, net.local_time(n.id)) == r for n in nodes))
    except Exception as escaped:  # noqa: BLE001 - the figure is what escaped, if anything
        error = f"{type(escaped).__name__}: {escaped}"
    return {"attack": "lamport", "lamport": lamport, "rounds": rounds, "agreed": sum(outcomes),
            "outcomes": outcomes,
            "lamport_after": max(n.lamport for n in nodes),
            "dropped": {str(n.id): _reasons(n) for n in nodes}, "error": error}


def flood_packets(attack: str, packets: int, size: int, senders: int) -> Iterator[bytes]:
    """The packets of one flood (see the module docstring), generated one at a time."""
    if attack not in FLOODS:
        raise ValueError(f"unknown flood {attack!r}; one of {', '.join(FLOODS)}")
    codec = Codec()
    value = "x" * size
    for i in range(packets):
        sender = 2 + i % senders
        lamport = 1 + i // senders
        name = f"/flood/{i}" if attack in ("names", "values") else "/flood/one"
        proposal_time = 1 if attack == "retransmissions" else lamport
        validity = 3.15e8 if attack == "expiries" else None
        proposal = Proposal(sender, value, proposal_time, 0.0, validity,
                            Distribution.MONOTONIC_UPDATES, Acceptance.HAPPENED_AFTER)
        yield codec.encode(Command(sender, codec.message_id(lamport, sender), name, proposal, (), False))


def flood(attack: str, senders: int = 1, packets: int | None = None, size: int | None = None,
          config: NodeConfig | None = None) -> dict[str, Any]:
    """Feed one flood to a fresh node and measure what it holds afterwards."""
    default_packets, default_size = FLOODS[attack] if attack in FLOODS else (0, 0)
    packets = default_packets if packets is None else packets
    size = default_size if size is None else size
    gc.collect()
    tracemalloc.start()
    try:
        node = Node(1, config or NodeConfig())
        gc.collect()
        idle = tracemalloc.get_traced_memory()[0]
        started = time.perf_counter()
        now = 0.0
        for data in flood_packets(attack, packets, size, senders):
            now += 1e-4
            node.receive(data, now)
            node.take_outgoing()
        seconds = time.perf_counter() - started
        gc.collect()
        held = tracemalloc.get_traced_memory()[0] - idle
    finally:
        tracemalloc.stop()
    return {"attack": attack, "senders": senders, "packets": packets, "value_bytes": size,
            "held_mb": round(held / 2**20, 2), "variables": len(node.variables()),
            "dropped": _reasons(node), "filtered": dict(sorted(node.stats.filtered.items())),
            "seconds": round(seconds, 2)}


def run(attacks: Sequence[str], variants: Sequence[str] = ("one", "many")) -> list[dict[str, Any]]:
    rows = [poison_rounds(lamport) for lamport in (None, 2**47 - 5, 2**63 - 1)] if "lamport" in attacks else []
    for attack, (packets, _) in FLOODS.items():
        if attack in attacks:
            many = ("many",) if attack in ("names", "values") else ()
            for variant in (v for v in ("one", *many) if v in variants):
                rows.append(flood(attack, 1 if variant == "one" else packets))
    return rows


def _line(row: dict[str, Any]) -> str:
    if row["attack"] == "lamport":
        return (f"lamport {row['lamport']}: {row['agreed']} of {row['rounds']} rounds agreed, clock "
                f"{row['lamport_after']}, dropped {row['dropped']['1']}"
                + (f", escaped {row['error']}" if row["error"] else ""))
    return (f"{row['attack']} ({row['packets']} packets of {row['value_bytes']} bytes from "
            f"{row['senders']} sender(s)): {row['held_mb']} MB held, {row['variables']} variables, "
            f"dropped {row['dropped']}, filtered {row['filtered']}, {row['seconds']} s")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m provide.attackbench", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    choices = ["lamport", *FLOODS]
    parser.add_argument("--attack", action="append", choices=choices,
                        help="run only this attack (repeatable; default all)")
    parser.add_argument("--senders", choices=("one", "many"),
                        help="floods from one sender or one packet from each of as many (default both)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args(argv)
    rows = run(args.attack or choices, (args.senders,) if args.senders else ("one", "many"))
    print(json.dumps(rows, indent=2) if args.json else "\n".join(map(_line, rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
