"""The ``traffic`` command line: run one scenario, or compare controllers over a grid.

    traffic run                                  # the bundled short demonstration
    traffic run cross --controller sumo-tls-static --seed 3 --out runs/tls
    traffic run --net my.net.xml --routes my.rou.xml --controller reservation
    traffic compare cross --controllers reservation,sumo-priority --seeds 5 --loss 0,0.3
    traffic list
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import networks
from traffic.controllers import CONTROLLERS
from traffic.scenario import (
    ScenarioError,
    bundled_scenarios,
    load_scenario,
    scenario_for_files,
)

__all__ = ["main"]

SHOWN = (
    "collisions", "near_misses", "mean_time_loss_s", "p95_time_loss_s", "mean_waiting_s",
    "throughput_veh_h", "vehicles", "unfinished", "messages_per_vehicle", "bytes_per_vehicle",
    "stopped_for_agreement", "real_time_factor",
)  # fmt: skip


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="traffic", description="Cooperative intersection scenarios on SUMO (headless)."
    )
    sub = parser.add_subparsers(dest="command")
    run = sub.add_parser("run", help="run one scenario and write its results")
    run.add_argument("scenario", nargs="?", help="a scenario TOML file or a bundled name")
    run.add_argument("--net", type=Path, help="your own .net.xml (with --routes)")
    run.add_argument("--routes", type=Path, help="your own .rou.xml (with --net)")
    _common(run)
    run.add_argument("--controller", help=f"one of: {', '.join(CONTROLLERS)}")
    run.add_argument("--loss", type=float, help="base packet loss of the radio, 0..1")
    run.add_argument("--seed", type=int, help="seed of SUMO and of every controller")
    run.add_argument("--out", type=Path, help="output folder (default runs/NAME-CONTROLLER-sSEED)")
    run.add_argument("--quiet", action="store_true", help="no progress line")
    run.add_argument("--json", action="store_true", help="print the summary as JSON")

    cmp = sub.add_parser("compare", help="controllers x loss x seeds, in parallel processes")
    cmp.add_argument("scenario", help="a scenario TOML file or a bundled name")
    cmp.add_argument("--controllers", required=True, help="comma-separated controller names")
    cmp.add_argument("--seeds", type=int, default=3, help="number of seeds (from the scenario's)")
    cmp.add_argument("--loss", default="0", help="comma-separated base loss rates")
    _common(cmp)
    cmp.add_argument("--out", type=Path, help="output folder (default runs/compare-NAME)")
    cmp.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel processes")

    sub.add_parser("list", help="bundled scenarios, networks and controllers")
    return parser


def _common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--duration", type=float, help="seconds of demand (then vehicles drain)")


def main(argv: list[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        if args.command in (None, "run"):
            return _run(args if args.command else parser.parse_args(["run"]))
        if args.command == "compare":
            return _compare(args)
        return _list()
    except ScenarioError as err:
        print(f"traffic: {err}", file=sys.stderr)
        return 2


def _run(args: argparse.Namespace) -> int:
    from traffic.run import run_scenario

    if (args.net is None) != (args.routes is None):
        raise ScenarioError("command line", "--net/--routes", "give both or neither")
    if args.net is not None:
        if args.scenario:
            raise ScenarioError("command line", "scenario", "give a scenario or --net/--routes")
        for flag, path in (("--net", args.net), ("--routes", args.routes)):
            if not path.is_file():
                raise ScenarioError("command line", flag, f"no such file: {path}")
        scenario = scenario_for_files(args.net, args.routes, args.controller or "reservation")
    else:
        scenario = load_scenario(args.scenario)
    scenario = scenario.with_overrides(
        controller=args.controller, loss=args.loss, seed=args.seed, duration=args.duration
    )
    out = args.out or Path("runs") / f"{scenario.name}-{scenario.controller.name}-s{scenario.seed}"
    summary = run_scenario(scenario, out, progress=not args.quiet)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{scenario.name}: {scenario.controller.name}, seed {scenario.seed}, "
              f"loss {scenario.radio.base_loss:g} -> {out}")
        for key in SHOWN:
            print(f"  {key:24s} {summary[key]}")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from traffic.compare import compare, format_table, plot

    scenario = load_scenario(args.scenario)
    if args.duration is not None:
        scenario = scenario.with_overrides(duration=args.duration)
    controllers = [c.strip() for c in args.controllers.split(",") if c.strip()]
    for name in controllers:
        if name not in CONTROLLERS:
            raise ScenarioError("command line", "--controllers",
                                f"unknown controller {name!r}; known: {', '.join(CONTROLLERS)}")
    try:
        losses = [float(x) for x in args.loss.split(",") if x.strip()]
    except ValueError:
        raise ScenarioError("command line", "--loss", f"not a list of numbers: {args.loss!r}") from None
    for loss in losses:
        scenario.with_overrides(loss=loss)  # validates the range
    if args.seeds < 1:
        raise ScenarioError("command line", "--seeds", f"must be >= 1, got {args.seeds}")
    if args.jobs < 1:
        raise ScenarioError("command line", "--jobs", f"must be >= 1, got {args.jobs}")
    seeds = [scenario.seed + i for i in range(args.seeds)]
    out = args.out or Path("runs") / f"compare-{scenario.name}"
    results = compare(scenario, controllers, losses or [0.0], seeds, out, args.jobs)
    print(format_table(results))
    print(f"per run: {out / 'comparison.csv'}")
    if plot(results, out / "comparison.png"):
        print(f"plot:    {out / 'comparison.png'}")
    return 0


def _list() -> int:
    print("scenarios:")
    for name, path in bundled_scenarios().items():
        print(f"  {name:12s} {load_scenario(path).description}")
    print("networks:")
    for spec in networks.NETWORKS.values():
        print(f"  {spec.name:12s} {spec.description}")
    print("controllers:")
    for name, cls in CONTROLLERS.items():
        doc = (cls.__doc__ or "").strip().splitlines()[0] if cls.__doc__ else ""
        print(f"  {name:18s} {doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
