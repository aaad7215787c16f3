"""Benchmarks of the dissertation's chapter 11 on the simulated medium and on real sockets.

``python -m provide.bench replication|bandwidth|consistency|throughput [options] [--json]``
``python -m provide.bench replication|bandwidth|latency|message-times --transport udp [options] [--json]``
``python -m provide.bench faults [--prototype mutex|election|paxos|tasklist|all] [options] [--json]``

Every simulated run is seeded and uses virtual time, so its figures (except the wall-clock
throughput) are exactly reproducible. ``--transport udp`` runs agent processes on real sockets
(:mod:`provide.udpbench`); ``latency`` and ``message-times`` exist only there. See
docs/benchmarks.md for the measured figures.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from . import faults as fault_runs
from .config import NodeConfig
from .events import ChangeCause, Distributed
from .methods import Decision, Distribution
from .node import Node
from .options import Number, NumberList, OneLineParser
from .proposal import EMPTY
from .sim import SimNetwork, UniformChannel
from .wire import MsgType
from . import udpbench

DISTRIBUTIONS = {
    "fire-and-forget": Distribution.FIRE_AND_FORGET,
    "monotonic-updates": Distribution.MONOTONIC_UPDATES,
    "monotonic-accepts": Distribution.MONOTONIC_ACCEPTS,
}
#: Figure 11.3's loss rates.
FIGURE_11_3_LOSS = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.67, 0.7, 0.8)
#: Outside every bench variable's scope, so engagement never re-sends old trials.
_BENCH_SCOPE = ("/live",)


@dataclass(frozen=True)
class Link:
    loss: float
    delay: float
    diversity: float


def _team(n: int, link: Link, seed: int, config: NodeConfig) -> tuple[SimNetwork, list[Node]]:
    net = SimNetwork(seed=seed, channel=UniformChannel(link.loss, link.delay, link.diversity))
    nodes = [Node(i, config) for i in range(1, n + 1)]
    for node in nodes:
        net.add(node)
    return net, nodes


def _config(args: argparse.Namespace, **extra: Any) -> NodeConfig:
    return NodeConfig(heartbeat_period=args.heartbeat_ms / 1000.0, retries=args.retries,
                      p_resend=args.p_resend, prior_delay=args.delay_ms / 1000.0,
                      prior_diversity=args.diversity_ms / 1000.0, scopes=_BENCH_SCOPE, **extra)


def _link(args: argparse.Namespace, loss: float) -> Link:
    return Link(loss, args.delay_ms / 1000.0, args.diversity_ms / 1000.0)


# ---------------------------------------------------------------------------------- replication

def replication(args: argparse.Namespace, loss: float) -> dict[str, Any]:
    """Figure 11.3: one master distributes a new value to the others, trial after trial, and
    succeeds when every other agent acknowledged it within the retry limit."""
    distribution = DISTRIBUTIONS[args.distribution]
    net, nodes = _team(args.agents, _link(args, loss), args.seed, _config(args))
    master = nodes[0]
    others = frozenset(n.id for n in nodes[1:])
    outcomes: list[Distributed] = []
    master.add_listener(lambda e: outcomes.append(e) if isinstance(e, Distributed) else None)
    warm_up = 5.0
    for i in range(args.trials):
        name = f"/bench/x{i}"
        for node in nodes:
            node.declare(name, distribution)
        net.at(warm_up + i * args.interval,
               lambda name=name, i=i: master.propose(name, i, net.local_time(master.id)))
    net.run_until(warm_up + args.trials * args.interval + 30.0)
    times = [1000.0 * (e.finished - e.started) for e in outcomes if e.acknowledged == others]
    return replication_row(loss, times, args.trials)


def replication_row(loss: float, times: Sequence[float], trials: int) -> dict[str, Any]:
    """The figures of one replication sweep point from the agreement times (ms) of the
    successful trials; shared by the simulated and the real-network benchmark."""
    return {
        "loss": loss,
        "success_rate": len(times) / trials,
        "median_agreement_ms": statistics.median(times) if times else None,
        "mean_agreement_ms": statistics.fmean(times) if times else None,
        "trials": trials,
    }


# ---------------------------------------------------------------------------------- bandwidth

_PROTOCOL = (MsgType.COMMAND, MsgType.ACK, MsgType.SHORT_ACK)


def bandwidth(args: argparse.Namespace, loss: float) -> dict[str, Any]:
    """Figures 11.5-11.8 and eq. 11.1/11.2: bytes sent per distribution of an empty proposal,
    heartbeats excluded. Each trial runs on a fresh team, so message sizes are identical across
    trials and the zero-loss figure can be compared with the formulas exactly."""
    distribution = DISTRIBUTIONS[args.distribution]
    n = args.agents
    totals: list[int] = []
    sizes: dict[MsgType, int] = {}
    succeeded = 0
    for trial in range(args.trials):
        net, nodes = _team(n, _link(args, loss), args.seed * 100_003 + trial, _config(args))
        for node in nodes:
            node.declare("/bench/x", distribution)
        outcomes: list[Distributed] = []
        nodes[0].add_listener(lambda e: outcomes.append(e) if isinstance(e, Distributed) else None)
        warm_up = 3.0
        net.run_until(warm_up)
        before = {k: sum(c.sent_bytes[k] for c in net.counters.values()) for k in _PROTOCOL}
        nodes[0].propose("/bench/x", EMPTY, net.local_time(1))
        net.run_for(0.25)
        while any(node.busy for node in nodes) and net.now < warm_up + 60.0:
            net.run_for(0.25)
        totals.append(sum(sum(c.sent_bytes[k] for c in net.counters.values()) - before[k]
                          for k in _PROTOCOL))
        succeeded += any(e.acknowledged == frozenset(range(2, n + 1)) for e in outcomes)
        if trial == 0:
            for k in _PROTOCOL:
                count = sum(c.sent[k] for c in net.counters.values())
                if count:
                    sizes[k] = sum(c.sent_bytes[k] for c in net.counters.values()) // count
    measured = statistics.fmean(totals)
    formula = None
    if loss == 0.0:
        c_cmd, c_ack, c_sack = (sizes.get(k, 0) for k in _PROTOCOL)
        if distribution is Distribution.MONOTONIC_ACCEPTS:
            formula = c_cmd + (n - 1) * c_ack + (n - 1) ** 2 * c_sack          # eq. 11.1
        elif distribution is Distribution.MONOTONIC_UPDATES:
            formula = c_cmd + (n - 1) * c_ack                                    # eq. 11.2
        else:
            formula = c_cmd
    return {
        "loss": loss,
        "agents": n,
        "distribution": args.distribution,
        "bytes_measured": measured,
        "bytes_formula": formula,
        "message_sizes": {k.name.lower(): v for k, v in sizes.items()},
        "success_rate": None if distribution is Distribution.FIRE_AND_FORGET else succeeded / args.trials,
        "trials": args.trials,
    }


# ---------------------------------------------------------------------------------- consistency

def consistency(args: argparse.Namespace, loss: float) -> dict[str, Any]:
    """Figure 11.9: the master's estimated probability of consistency (eq. 7.26) against the
    measured distribution of how long a proposal stays unreplicated at the slave."""
    distribution = DISTRIBUTIONS[args.distribution]
    net, (master, slave) = _team(2, _link(args, loss), args.seed, _config(args))
    for node in (master, slave):
        node.declare("/bench/x", distribution, decision=Decision.OWN_PROPOSAL)
    sent_at: dict[int, float] = {}
    durations: dict[int, float] = {}

    def arrived(change: Any) -> None:
        if change.agent == master.id and change.cause is ChangeCause.REMOTE and change.new is not None:
            k = change.new.value
            if k not in durations:
                durations[k] = net.now - sent_at[k]

    slave.subscribe("/bench/x", arrived)
    period = 1.0 / args.rate_hz
    warm_up = 30.0

    def send(k: int) -> Callable[[], None]:
        def run() -> None:
            sent_at[k] = net.now
            master.propose("/bench/x", k, net.local_time(master.id))
        return run

    for k in range(args.samples):
        net.at(warm_up + k * period, send(k))
    net.run_until(warm_up + args.samples * period + 5.0)
    measured = sorted(durations.get(k, math.inf) for k in range(args.samples))
    grid = [i * 0.0005 for i in range(1 + int(args.horizon_ms / 0.5))]
    worst = 0.0
    curve = []
    position = 0
    for t in grid:
        while position < len(measured) and measured[position] <= t:
            position += 1
        real = position / len(measured)
        estimate = master.consistency_probability(slave.id, t, distribution)
        worst = max(worst, abs(real - estimate))
        curve.append((round(1000 * t, 3), real, estimate))
    link = master.link(slave.id)
    return {
        "loss": loss,
        "max_abs_error": worst,
        "estimated_loss": link.loss,
        "estimated_delay_ms": 1000 * link.delay.mu,
        "estimated_diversity_ms": 1000 * link.delay.b,
        "resend_time_ms": 1000 * link.resend_time,
        "samples": args.samples,
        "curve": curve[:: max(1, len(curve) // 40)] if args.curve else None,
    }


# ---------------------------------------------------------------------------------- throughput

def throughput(args: argparse.Namespace, loss: float) -> dict[str, Any]:
    """Deliveries processed per wall second by the medium plus the nodes: ``agents`` agents in
    range, heartbeats, and each agent re-proposing its own variable at ``rate_hz`` (as vehicles
    re-plan their slots), distributed with the chosen method."""
    distribution = DISTRIBUTIONS[args.distribution]
    net, nodes = _team(args.agents, _link(args, loss), args.seed, _config(args))
    for node in nodes:
        node.declare(f"/bench/a{node.id}", distribution)
    period = 1.0 / args.rate_hz
    for k, node in enumerate(nodes):
        counter = iter(range(10**9))
        net.every(period, lambda node=node, counter=counter: node.propose(
            f"/bench/a{node.id}", next(counter), net.local_time(node.id)),
            start=1.0 + k * period / len(nodes))
    net.run_until(1.0)
    start_deliveries = net.deliveries
    started = time.perf_counter()
    if args.profile:
        import cProfile
        import pstats
        profiler = cProfile.Profile()
        profiler.runcall(net.run_until, 1.0 + args.duration)
        pstats.Stats(profiler, stream=sys.stderr).sort_stats("tottime").print_stats(20)
    else:
        net.run_until(1.0 + args.duration)
    wall = time.perf_counter() - started
    deliveries = net.deliveries - start_deliveries
    return {
        "loss": loss,
        "agents": args.agents,
        "deliveries": deliveries,
        "wall_s": wall,
        "deliveries_per_s": deliveries / wall,
        "simulated_s": args.duration,
        "real_time_factor": args.duration / wall,
    }


# ---------------------------------------------------------------------------------- faults

def faults(args: argparse.Namespace, point: tuple[str, float]) -> dict[str, Any]:
    """Reliability: ``trials`` seeded fault runs of one prototype (provide.faults) with loss up to
    the point's rate, duplication, reordering, partitions and crash/restart; safety violations
    found, and how long after the faults end the prototype was live again."""
    prototype, loss = point
    spec = fault_runs.Faults(max_loss=loss, max_duplicate=args.duplicate, restarts=args.restarts,
                             partitions=args.partitions, delay=args.delay_ms / 1000.0)
    outcomes = [fault_runs.run(prototype, seed, spec, NodeConfig(heartbeat_period=args.heartbeat_ms / 1000.0,
                                                                  seed=seed))
                for seed in range(args.seed, args.seed + args.trials)]
    unsafe = [o for o in outcomes if o.violations]
    live = sorted(o.live_after for o in outcomes if o.live_after is not None)
    return {
        "prototype": prototype,
        "agents": fault_runs.RUNS[prototype].agents,
        "max_loss": loss,
        "max_duplicate": args.duplicate,
        "seeds": args.trials,
        "first_seed": args.seed,
        "restarts": sum(o.restarts for o in outcomes),
        "partitions": sum(o.partitions for o in outcomes),
        "unsafe_seeds": len(unsafe),
        "violations": [{"seed": o.seed, "loss": round(o.loss, 3), "first": o.violations[0]} for o in unsafe[:5]],
        "live_seeds": len(live),
        "bound_s": spec.bound,
        "median_live_after_s": statistics.median(live) if live else None,
        "max_live_after_s": live[-1] if live else None,
        "not_live": [o.seed for o in outcomes if o.live_after is None][:20],
    }


# ---------------------------------------------------------------------------------- command line

BENCHES: dict[str, tuple[Callable[[argparse.Namespace, float], dict[str, Any]], dict[str, Any]]] = {
    "replication": (replication, dict(agents=3, loss=",".join(map(str, FIGURE_11_3_LOSS)),
                                      distribution="monotonic-accepts", trials=1000)),
    "bandwidth": (bandwidth, dict(agents=3, loss="0,0.1,0.2,0.3,0.4,0.5,0.6,0.7",
                                  distribution="monotonic-updates", trials=200, diversity_ms=0.0)),
    "consistency": (consistency, dict(agents=2, loss="0.4", distribution="monotonic-updates",
                                      trials=1, p_resend=0.9)),
    "throughput": (throughput, dict(agents=50, loss="0.1", distribution="monotonic-updates",
                                    trials=1, heartbeat_ms=500.0, rate_hz=0.2)),
    "latency": (udpbench.latency, dict(agents=2, loss="0", distribution="fire-and-forget", trials=1000,
                                       heartbeat_ms=500.0, size="16,256,1024,4096")),
    "message-times": (udpbench.message_times, dict(agents=2, loss="0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8",
                                                   distribution="monotonic-updates", trials=100,
                                                   interval=0.1, horizon_ms=5000.0)),
    "faults": (faults, dict(agents=4, loss="0.8", distribution="monotonic-accepts", trials=200,
                            heartbeat_ms=200.0)),
}
#: The real-network variants and their trial counts where the simulated default would take hours.
UDP_BENCHES: dict[str, tuple[Callable[[argparse.Namespace, Any], dict[str, Any]], int | None]] = {
    "replication": (udpbench.replication, 100),
    "bandwidth": (udpbench.bandwidth, 50),
    "latency": (udpbench.latency, None),
    "message-times": (udpbench.message_times, None),
}


#: Agent ids are 1..2**id_bits - 1 on the wire (8.3), so a team has at most that many agents.
MAX_AGENTS = (1 << NodeConfig().id_bits) - 1
COUNT = Number(int, 1)
MILLISECONDS = Number(float, 0.0)
POSITIVE = Number(float, 0.0, low_open=True)


def _parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="python -m provide.bench", description=__doc__,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="bench", required=True)
    for name, (function, defaults) in BENCHES.items():
        p = sub.add_parser(name, help=(function.__doc__ or "").split("\n")[0])
        p.add_argument("--agents", type=Number(int, 2, MAX_AGENTS), help=f"team size, 2..{MAX_AGENTS}")
        p.add_argument("--loss", type=NumberList(Number(float, 0.0, 1.0, high_open=True)),
                       help="a loss rate in [0, 1) or a comma-separated list (a sweep)")
        p.add_argument("--delay-ms", type=MILLISECONDS, default=10.0)
        p.add_argument("--diversity-ms", type=MILLISECONDS, default=1.0, help="Laplace diversity b")
        p.add_argument("--distribution", choices=sorted(DISTRIBUTIONS))
        p.add_argument("--retries", type=Number(int, 0), default=10)
        p.add_argument("--p-resend", type=Number(float, 0.0, 1.0, low_open=True, high_open=True), default=0.75,
                       help="P(D_e <= t_r) of eq. 7.22")
        p.add_argument("--heartbeat-ms", type=POSITIVE, default=100.0)
        p.add_argument("--trials", type=COUNT)
        p.add_argument("--interval", type=POSITIVE, default=1.0, help="seconds between replication trials")
        p.add_argument("--rate-hz", type=POSITIVE, default=2.0)
        p.add_argument("--samples", type=COUNT, default=10000)
        p.add_argument("--horizon-ms", type=POSITIVE, default=250.0)
        p.add_argument("--duration", type=POSITIVE, default=10.0, help="simulated seconds (throughput)")
        p.add_argument("--curve", action="store_true", help="include the CDF curves (consistency)")
        p.add_argument("--profile", action="store_true", help="profile to stderr (throughput)")
        p.add_argument("--seed", type=Number(int, 0), default=1)
        p.add_argument("--transport", choices=("sim", "udp"),
                       help="the simulated medium (default) or agent processes on real UDP sockets "
                            "(default and only choice for latency and message-times)")
        p.add_argument("--network", choices=("auto", "namespaces", "loopback"), default="auto",
                       help="udp: agents in network namespaces behind the TUN impairer (needs root), or "
                            "on loopback behind the UDP relay; auto picks namespaces where possible")
        p.add_argument("--size", type=NumberList(Number(int, 0, 60000)), default="10",
                       help="payload bytes, 0..60000, or a comma-separated list (latency)")
        p.add_argument("--prototype", default="all", choices=(*fault_runs.PROTOTYPES, "all"),
                       help="faults: the prototype to run (--trials seeds from --seed; --loss is the maximum; "
                            "team sizes are the prototype's: 4 for mutex and task list, 5 for election and Paxos)")
        p.add_argument("--duplicate", type=Number(float, 0.0, 1.0), default=0.3,
                       help="faults: maximum duplication rate, 0..1")
        p.add_argument("--restarts", type=Number(int, 0), default=2, help="faults: crashes (each with a restart) per run")
        p.add_argument("--partitions", type=Number(int, 0), default=2, help="faults: partitions per run")
        p.add_argument("--json", action="store_true", help="print JSON")
        p.set_defaults(**{k: v for k, v in defaults.items() if k != "trials"})
    return parser


def _transport(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """Resolve --transport and the real-network trial defaults."""
    udp_only = args.bench in ("latency", "message-times")
    if args.transport is None:
        args.transport = "udp" if udp_only else "sim"
    if udp_only and args.transport == "sim":
        parser.error(f"--transport: {args.bench} measures real sockets; use --transport udp")
    if args.transport == "udp" and args.bench not in UDP_BENCHES:
        parser.error(f"--transport: {args.bench} runs on the simulated medium only (no --transport udp)")
    if args.trials is None:
        udp_trials = UDP_BENCHES[args.bench][1] if args.transport == "udp" else None
        args.trials = udp_trials if udp_trials is not None else BENCHES[args.bench][1]["trials"]


def _table(rows: Sequence[dict[str, Any]]) -> str:
    keys = [k for k, v in rows[0].items() if not isinstance(v, (list, dict))]
    lines = ["  ".join(f"{k:>20}" for k in keys)]
    for row in rows:
        cells = []
        for k in keys:
            value = row.get(k)
            text = "-" if value is None else f"{value:.4g}" if isinstance(value, float) else str(value)
            cells.append(f"{text:>20}")
        lines.append("  ".join(cells))
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    _transport(parser, args)
    function = BENCHES[args.bench][0] if args.transport == "sim" else UDP_BENCHES[args.bench][0]
    points: Sequence[Any] = args.size if args.bench == "latency" else args.loss
    if args.bench == "faults":
        chosen = fault_runs.PROTOTYPES if args.prototype == "all" else (args.prototype,)
        points = [(prototype, loss) for prototype in chosen for loss in points]
    if args.bench == "message-times":
        if len(args.size) > 1:
            parser.error(f"--size: message-times takes one payload size, got {len(args.size)}")
        args.size = args.size[0]
    if not args.json and args.bench == "faults":
        print(f"faults: {args.trials} seeds from {args.seed}, duplication up to {args.duplicate}, "
              f"{args.restarts} crash/restarts and {args.partitions} partitions per run, "
              f"heartbeats every {args.heartbeat_ms} ms")
    elif not args.json:
        print(f"{args.bench}: {args.agents} agents, {args.distribution}, delay {args.delay_ms} ms "
              f"(diversity {args.diversity_ms} ms), retries {args.retries}, P(De<=tr) {args.p_resend}"
              f"{'' if args.transport == 'sim' else ', real UDP sockets'}")
    rows = []
    for point in points:
        rows.append(function(args, point))
        if not args.json:
            lines = _table(rows).splitlines()
            print("\n".join(lines if len(rows) == 1 else lines[-1:]), flush=True)
    if args.json:
        print(json.dumps(rows[0] if len(rows) == 1 else rows, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
