"""The ``traffic`` command line: run one scenario, or compare controllers over a grid.

    traffic run                                  # the bundled short demonstration
    traffic run cross --controller sumo-tls-static --seed 3 --out runs/tls
    traffic run --net my.net.xml --routes my.rou.xml --controller reservation
    traffic compare cross --controllers reservation,sumo-priority --seeds 5 --loss 0,0.3
    traffic check demo cross --seeds 3 --junit-xml report.xml
    traffic list
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
from pathlib import Path

import networks
from traffic.controllers.registry import UnknownController, folder_name, registry
from traffic.interrupt import interruptible, signal_of
from traffic.options import (
    CONTROLLER,
    CONTROLLER_LIST,
    COUNT,
    DURATION_OPTION,
    LOSS,
    LOSS_LIST,
    SEED_OPTION,
    Parser,
)
from traffic.scenario import (
    SEED_MAX,
    Scenario,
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
    parser = Parser(prog="traffic", description="Cooperative intersection scenarios on SUMO (headless).")
    sub = parser.add_subparsers(dest="command")
    run = sub.add_parser("run", help="run one scenario and write its results")
    run.add_argument("scenario", nargs="?", help="a scenario TOML file or a bundled name")
    run.add_argument("--net", type=Path, help="your own .net.xml (with --routes)")
    run.add_argument("--routes", type=Path, help="your own .rou.xml (with --net)")
    _common(run)
    run.add_argument("--controller", type=CONTROLLER,
                     help=f"one of {', '.join(registry().names())}, or module:Class")
    run.add_argument("--loss", type=LOSS, help="base packet loss of the radio, 0..1")
    run.add_argument("--seed", type=SEED_OPTION, help=f"seed of SUMO and of every controller, 0..{SEED_MAX}")
    run.add_argument("--out", type=Path, help="output folder (default runs/NAME-CONTROLLER-sSEED)")
    run.add_argument("--quiet", action="store_true", help="no progress line")
    run.add_argument("--json", action="store_true", help="print the summary as JSON")

    cmp = sub.add_parser("compare", help="controllers x loss x seeds, in parallel processes")
    cmp.add_argument("scenario", help="a scenario TOML file or a bundled name")
    cmp.add_argument("--controllers", type=CONTROLLER_LIST, required=True,
                     help="comma-separated controller names (registered, or module:Class)")
    cmp.add_argument("--seeds", type=COUNT, default=3, help="number of seeds (from the scenario's)")
    cmp.add_argument("--loss", type=LOSS_LIST, default="0", help="comma-separated base loss rates")
    _common(cmp)
    cmp.add_argument("--out", type=Path, help="output folder (default runs/compare-NAME)")
    cmp.add_argument("--jobs", type=COUNT, default=os.cpu_count() or 1, help="parallel processes")

    chk = sub.add_parser("check", help="run scenarios and judge their [expect] tables; exit 1 if any fails")
    chk.add_argument("scenarios", nargs="+", metavar="scenario", help="scenario TOML files or bundled names")
    chk.add_argument("--controller", type=CONTROLLER, help="check this controller instead of each scenario's")
    chk.add_argument("--seeds", type=COUNT, default=1, help="number of seeds (from the scenario's)")
    chk.add_argument("--loss", type=LOSS_LIST, help="comma-separated base loss rates (default: the scenario's)")
    _common(chk)
    chk.add_argument("--out", type=Path, default=Path("runs") / "check",
                     help="output folder, one grid per scenario in it (default runs/check)")
    chk.add_argument("--jobs", type=COUNT, default=os.cpu_count() or 1, help="parallel processes")
    chk.add_argument("--junit-xml", type=Path, help="also write a JUnit XML report here")

    sub.add_parser("list", help="bundled scenarios, networks and controllers")
    return parser


def _common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--duration", type=DURATION_OPTION,
                        help="seconds of demand (then vehicles drain), finite and > 0")


def main(argv: list[str] | None = None) -> int:
    """The command line; SIGINT and SIGTERM end a command cleanly with status 130 or 143."""
    parser = _parser()
    args = parser.parse_args(argv)
    with interruptible():
        try:
            if args.command in (None, "run"):
                return _run(args if args.command else parser.parse_args(["run"]))
            if args.command == "compare":
                return _compare(args)
            if args.command == "check":
                return _check(args)
            return _list()
        except ScenarioError as err:
            print(f"traffic: {err}", file=sys.stderr)
            return 2
        except KeyboardInterrupt as err:  # before or after a run: nothing of it to clean up
            signum = signal_of(err)
            print(f"traffic: interrupted by {signal.Signals(signum).name}", file=sys.stderr)
            return 128 + signum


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
    out = args.out or Path("runs") / f"{scenario.name}-{folder_name(scenario.controller.name)}-s{scenario.seed}"
    try:
        summary = run_scenario(scenario, out, progress=not args.quiet)
    except KeyboardInterrupt as err:
        signum = signal_of(err)
        print(f"traffic: interrupted by {signal.Signals(signum).name}; {out} was not written "
              "(what it held before is unchanged)", file=sys.stderr)
        return 128 + signum
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{scenario.name}: {scenario.controller.name}, seed {scenario.seed}, "
              f"loss {scenario.radio.base_loss:g} -> {out}")
        for key in SHOWN:
            print(f"  {key:24s} {summary[key]}")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from traffic.compare import GridFailed, GridInterrupted, compare, format_table, plot

    scenario = load_scenario(args.scenario)
    if args.duration is not None:
        scenario = scenario.with_overrides(duration=args.duration)
    seeds = _seeds(scenario, args.seeds)
    out = args.out or Path("runs") / f"compare-{scenario.name}"
    try:
        results = compare(scenario, args.controllers, args.loss, seeds, out, args.jobs)
    except GridInterrupted as err:
        if err.results:
            print(format_table(err.results))
        print(f"traffic: interrupted by {err.name} with {len(err.results)} of {err.total} runs done; "
              f"{out / 'comparison.csv'} has those, the same command runs the rest", file=sys.stderr)
        return err.exit_status
    except GridFailed as err:
        if err.results:
            print(format_table(err.results))
        print(f"traffic: {err}", file=sys.stderr)
        return 1
    print(format_table(results))
    print(f"per run: {out / 'comparison.csv'}")
    if plot(results, out / "comparison.png"):
        print(f"plot:    {out / 'comparison.png'}")
    return 0


def _seeds(scenario: Scenario, count: int) -> list[int]:
    """The scenario's seed and the next ``count - 1`` (``--seeds``), all within SUMO's range."""
    if scenario.seed + count - 1 > SEED_MAX:
        raise ScenarioError("command line", "--seeds", f"{count} seeds from the scenario's seed "
                            f"{scenario.seed} go past {SEED_MAX}, the largest seed SUMO takes")
    return [scenario.seed + i for i in range(count)]


def _check(args: argparse.Namespace) -> int:
    """Every scenario (all loaded and checked before anything runs), one grid each; one line per
    expectation and run; status 1 when any failed."""
    from traffic.check import check, write_junit
    from traffic.compare import GridInterrupted

    scenarios = []
    for name in args.scenarios:
        scenario = load_scenario(name).with_overrides(controller=args.controller, duration=args.duration)
        if not scenario.expect:
            raise ScenarioError(scenario.source, "expect", "missing: the scenario states nothing to check")
        if scenario.name in [s.name for s, _ in scenarios]:
            raise ScenarioError(scenario.source, "name", f"{scenario.name!r} is checked twice (one folder "
                                                         "per scenario name)")
        scenarios.append((scenario, _seeds(scenario, args.seeds)))
    verdicts = []
    for scenario, seeds in scenarios:
        losses = args.loss or [scenario.radio.base_loss]
        try:
            checked = check(scenario, losses, seeds, args.out / scenario.name, args.jobs)
        except GridInterrupted as err:
            print(f"traffic: interrupted by {err.name} with {len(err.results)} of {err.total} runs of "
                  f"{scenario.name} done; the same command runs the rest", file=sys.stderr)
            return err.exit_status
        for run, status in checked.failed_runs:
            print(f"traffic: {scenario.name}: the run {run.folder(args.out / scenario.name)} failed "
                  f"(exit status {status})", file=sys.stderr)
        for verdict in checked.verdicts:
            print(verdict.line())
        verdicts.extend(checked.verdicts)
    failed = [v for v in verdicts if not v.passed]
    if args.junit_xml is not None:
        write_junit(args.junit_xml, verdicts)
    print(f"check: {len(verdicts) - len(failed)} of {len(verdicts)} expectations passed"
          + (f", {len(failed)} failed" if failed else "")
          + (f"; report: {args.junit_xml}" if args.junit_xml is not None else ""))
    return 1 if failed else 0


def _list() -> int:
    print("scenarios:")
    for name, path in bundled_scenarios().items():
        print(f"  {name:12s} {load_scenario(path).description}")
    print("networks:")
    for spec in networks.NETWORKS.values():
        print(f"  {spec.name:12s} {spec.description}")
    print("controllers (registered, or give module:Class):")
    names = registry()
    for name in names.names():
        try:
            reg = names.registration(name)
            cls = names.resolve(name)
        except UnknownController as err:  # listed, not fatal: the listing is where to see it
            print(f"  {name:18s} (unusable) {err}")
            continue
        doc = (cls.__doc__ or "").strip().splitlines()[0] if cls.__doc__ else ""
        print(f"  {name:18s} {doc} [{reg.origin}: {reg.value}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
