"""Benchmarks of the traffic side (long runs; the tests only run tens of seconds).

    python -m traffic.bench baseline [--seeds 5] [--duration 600] [--jobs 1] [--json]
    python -m traffic.bench negotiated [--controllers provide-slots,provide-mutex]
        [--scales 0.5,1,2] [--loss 0,0.1,0.3,0.5] [--seeds 5] [--duration 600] [--jobs 2] [--json]
    python -m traffic.bench safety [--networks cross,cross2,tee,grid]
        [--controllers provide-slots,provide-mutex] [--loss 0.9,0.95,1] [--seeds 3] [--duration 60]
        [--jobs 2] [--json]

``baseline`` reproduces DESIGN.md 6.1 on the single 4-arm junction (the bundled ``cross``
scenario: 600 veh/h per direction N-S, 400 veh/h per direction E-W, 600 s): SUMO's static and
actuated traffic lights and its priority rule against the central ``reservation`` manager and no
coordination, over several seeds. It reports means and spreads over the seeds, the reference
figures beside them, and the real-time factor of each controller, with ``reservation``'s as a
ratio to that of ``none`` measured in the same command (same vehicles, no control: the ratio is
the cost of the controller), plus where ``reservation``'s wall time goes. Runs are sequential by default so the timings are not disturbed by each other.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import signal
import statistics
import sys
import tempfile
from pathlib import Path
from typing import Any

from traffic.compare import GridRun, compare
from traffic.interrupt import interruptible, signal_of
from traffic.options import COUNT, CONTROLLER_LIST, DURATION_OPTION, LOSS_LIST, NETWORK_LIST, SCALE_LIST, Parser
from traffic.scenario import load_scenario

REFERENCE = {"sumo-tls-static": 17.7, "sumo-priority": 68.7}
"""DESIGN.md 6.1: mean time loss (s) measured with SUMO 1.28 on this demand."""

BASELINE_CONTROLLERS = ("sumo-tls-static", "sumo-tls-actuated", "sumo-priority", "reservation", "none")


def _spread(values: list[float]) -> dict[str, float]:
    return {
        "mean": round(statistics.fmean(values), 3),
        "min": round(min(values), 3),
        "max": round(max(values), 3),
        "stdev": round(statistics.stdev(values), 3) if len(values) > 1 else 0.0,
    }


def baseline(seeds: int, duration: float, jobs: int, out: Path) -> dict[str, Any]:
    scenario = load_scenario("cross").with_overrides(duration=duration)
    results = compare(
        scenario, BASELINE_CONTROLLERS, [0.0], [scenario.seed + i for i in range(seeds)],
        out, jobs, progress=True,
    )
    by_controller: dict[str, list[tuple[GridRun, dict[str, Any]]]] = {}
    for run, summary in results:
        by_controller.setdefault(run.controller, []).append((run, summary))
    report: dict[str, Any] = {"scenario": "cross", "duration_s": duration, "seeds": seeds, "controllers": {}}
    for name, runs in by_controller.items():
        summaries = [s for _, s in runs]
        entry: dict[str, Any] = {
            key: _spread([float(s[key]) for s in summaries])
            for key in ("mean_time_loss_s", "p95_time_loss_s", "mean_waiting_s", "collisions",
                        "near_misses", "throughput_veh_h", "unfinished", "stopped_for_agreement",
                        "messages_per_vehicle", "bytes_per_vehicle", "real_time_factor")
        }  # fmt: skip
        entry["vehicles"] = sum(s["vehicles"] for s in summaries)
        if name in REFERENCE:
            entry["reference_mean_time_loss_s"] = REFERENCE[name]
        details = [json.loads((run.folder(out) / "details.json").read_text()) for run, _ in runs]
        phases = {k: sum(d["wall_phases_s"][k] for d in details) for k in details[0]["wall_phases_s"]}
        total = sum(phases.values())
        entry["wall_share"] = {k: round(v / total, 3) for k, v in phases.items()} if total else {}
        report["controllers"][name] = entry
    rtf = {n: e["real_time_factor"]["mean"] for n, e in report["controllers"].items()}
    report["rtf_ratio_reservation_to_none"] = round(rtf["reservation"] / rtf["none"], 3)
    return report


NEGOTIATED_BASELINES = ("sumo-tls-static", "sumo-priority", "reservation")
"""Run beside the PROViDE controllers at every demand, in the same command."""


def negotiated(controllers: list[str], scales: list[float], losses: list[float], seeds: int,
               duration: float, jobs: int, out: Path) -> dict[str, Any]:
    """The issue's benchmark: the PROViDE controllers on the single junction at several demands
    (``scale`` times DESIGN.md 6.1's) and base losses, over seeds, beside SUMO's control and the
    central reservation manager at the same demand. Figures per (controller, demand, loss): sums
    of collisions over the seeds, means over the seeds of the rest, and bytes per crossing."""
    base = load_scenario("cross").with_overrides(duration=duration)
    rows: list[dict[str, Any]] = []
    for scale in scales:
        scenario = dataclasses.replace(base, demand=dataclasses.replace(base.demand, scale=scale))
        results = compare(scenario, [*controllers, *NEGOTIATED_BASELINES], losses,
                          [base.seed + i for i in range(seeds)], out / f"scale{scale:g}", jobs)
        groups: dict[tuple[str, float | None], list[dict[str, Any]]] = {}
        for run, summary in results:
            groups.setdefault((run.controller, run.loss), []).append(summary)
        for (name, loss), summaries in groups.items():
            mean = {key: round(statistics.fmean(float(s[key]) for s in summaries), 3)
                    for key in ("mean_time_loss_s", "p95_time_loss_s", "mean_waiting_s",
                                "near_misses", "throughput_veh_h", "messages_per_vehicle",
                                "bytes_per_vehicle", "stopped_for_agreement", "real_time_factor")}
            rows.append({"controller": name, "scale": scale, "loss": loss, "seeds": len(summaries),
                         "vehicles": sum(s["vehicles"] for s in summaries),
                         "collisions": sum(s["collisions"] for s in summaries),
                         "unfinished": sum(s["unfinished"] for s in summaries), **mean})
    return {"scenario": "cross", "duration_s": duration, "seeds": seeds, "rows": rows}


SAFETY_NETWORKS = ("cross", "cross2", "tee", "grid")


def safety(networks: list[str], controllers: list[str], losses: list[float], seeds: int,
           duration: float, jobs: int, out: Path) -> dict[str, Any]:
    """Every bundled network's scenario under each controller and base loss up to a radio that
    hears nothing: collisions (SUMO's and the occupancy check's), entries without a right and
    unfinished vehicles summed over the seeds (each must be 0), the cost of safety averaged."""
    rows: list[dict[str, Any]] = []
    for name in networks:
        scenario = load_scenario(name).with_overrides(duration=duration)
        results = compare(scenario, controllers, losses, [scenario.seed + i for i in range(seeds)],
                          out / name, jobs, progress=False)
        groups: dict[tuple[str, float | None], list[tuple[dict[str, Any], dict[str, Any]]]] = {}
        for run, summary in results:
            details = json.loads((run.folder(out / name) / "details.json").read_text())
            groups.setdefault((run.controller, run.loss), []).append((summary, details))
        for (controller, loss), runs in groups.items():
            rows.append({
                "network": name, "controller": controller, "loss": loss, "seeds": len(runs),
                "vehicles": sum(s["vehicles"] for s, _ in runs),
                "collisions": sum(s["collisions"] for s, _ in runs),
                "entered_without_right": sum(len(d["entered_without_right"]) for _, d in runs),
                "unfinished": sum(s["unfinished"] for s, _ in runs),
                "near_misses": sum(s["near_misses"] for s, _ in runs),
                "yielded_to_unheard": sum(d["yielded_to_unheard"] for _, d in runs),
                "mean_time_loss_s": round(statistics.fmean(float(s["mean_time_loss_s"] or 0.0)
                                                           for s, _ in runs), 3),
                "max_time_loss_s": max(float(d["max_time_loss_s"] or 0.0) for _, d in runs),
            })
    return {"duration_s": duration, "seeds": seeds, "rows": rows}


def _print_safety(report: dict[str, Any]) -> None:
    print(f"{report['duration_s']:g} s of demand, {report['seeds']} seeds: counts summed over the "
          "seeds, time loss averaged")
    print(f"{'network':8s} {'controller':14s} {'loss':>5s} {'veh':>5s} {'coll':>5s} {'no right':>8s} "
          f"{'unfin':>5s} {'near':>5s} {'yields':>6s} {'time loss':>9s} {'max':>6s}")
    for r in report["rows"]:
        loss = "-" if r["loss"] is None else f"{r['loss']:g}"
        print(f"{r['network']:8s} {r['controller']:14s} {loss:>5s} {r['vehicles']:5d} {r['collisions']:5d} "
              f"{r['entered_without_right']:8d} {r['unfinished']:5d} {r['near_misses']:5d} "
              f"{r['yielded_to_unheard']:6d} {r['mean_time_loss_s']:9.2f} {r['max_time_loss_s']:6.1f}")


def _print_negotiated(report: dict[str, Any]) -> None:
    print(f"cross, {report['duration_s']:g} s of demand, {report['seeds']} seeds: collisions and "
          "unfinished summed, the rest averaged over the seeds")
    print(f"{'controller':18s} {'demand':>6s} {'loss':>5s} {'coll':>5s} {'unfin':>5s} {'time loss':>9s} "
          f"{'p95':>6s} {'near':>5s} {'msg/veh':>8s} {'B/veh':>8s} {'stops':>6s} {'rtf':>6s}")
    for r in report["rows"]:
        loss = "-" if r["loss"] is None else f"{r['loss']:g}"
        print(f"{r['controller']:18s} {r['scale']:6g} {loss:>5s} {r['collisions']:5d} {r['unfinished']:5d} "
              f"{r['mean_time_loss_s']:9.2f} {r['p95_time_loss_s']:6.1f} {r['near_misses']:5.1f} "
              f"{r['messages_per_vehicle']:8.1f} {r['bytes_per_vehicle']:8.0f} "
              f"{r['stopped_for_agreement']:6.1f} {r['real_time_factor']:6.1f}")


def _print(report: dict[str, Any]) -> None:
    print(f"cross, {report['duration_s']:g} s of demand, {report['seeds']} seeds "
          "(mean [min..max] over seeds)")
    head = f"{'controller':18s} {'time loss s':>22s} {'ref':>5s} {'wait s':>7s} {'coll':>6s} " \
           f"{'near':>6s} {'veh/h':>6s} {'stopped':>8s} {'msg/veh':>8s} {'rtf':>6s}"
    print(head)
    for name, e in report["controllers"].items():
        tl = e["mean_time_loss_s"]
        ref = e.get("reference_mean_time_loss_s")
        print(f"{name:18s} {tl['mean']:7.2f} [{tl['min']:6.2f}..{tl['max']:6.2f}] "
              f"{'' if ref is None else f'{ref:5.1f}':>5s} {e['mean_waiting_s']['mean']:7.2f} "
              f"{e['collisions']['mean']:6.1f} {e['near_misses']['mean']:6.1f} "
              f"{e['throughput_veh_h']['mean']:6.0f} {e['stopped_for_agreement']['mean']:8.1f} "
              f"{e['messages_per_vehicle']['mean']:8.1f} {e['real_time_factor']['mean']:6.0f}")
    print(f"real-time factor, reservation / none: {report['rtf_ratio_reservation_to_none']}")
    print(f"reservation wall time: {report['controllers']['reservation']['wall_share']}")


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="python -m traffic.bench", description=__doc__,
                    formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="bench", required=True)
    base = sub.add_parser("baseline", help="DESIGN.md 6.1 on the single junction")
    base.add_argument("--seeds", type=COUNT, default=5)
    base.add_argument("--duration", type=DURATION_OPTION, default=600.0)
    base.add_argument("--jobs", type=COUNT, default=1)
    base.add_argument("--out", type=Path, help="keep the runs here (default: a temporary folder)")
    base.add_argument("--json", action="store_true", help="print the report as JSON")
    neg = sub.add_parser("negotiated", help="the PROViDE controllers across demand and loss")
    neg.add_argument("--controllers", type=CONTROLLER_LIST, default="provide-slots,provide-mutex")
    neg.add_argument("--scales", type=SCALE_LIST, default="0.5,1,2", help="demand, times DESIGN.md 6.1's")
    neg.add_argument("--loss", type=LOSS_LIST, default="0,0.1,0.3,0.5", help="base loss rates of the radio")
    neg.add_argument("--seeds", type=COUNT, default=5)
    neg.add_argument("--duration", type=DURATION_OPTION, default=600.0)
    neg.add_argument("--jobs", type=COUNT, default=2)
    neg.add_argument("--out", type=Path, help="keep the runs here (default: a temporary folder)")
    neg.add_argument("--json", action="store_true", help="print the report as JSON")
    safe = sub.add_parser("safety", help="every network, up to a radio that hears nothing")
    safe.add_argument("--networks", type=NETWORK_LIST, default=",".join(SAFETY_NETWORKS))
    safe.add_argument("--controllers", type=CONTROLLER_LIST, default="provide-slots,provide-mutex")
    safe.add_argument("--loss", type=LOSS_LIST, default="0.9,0.95,1", help="base loss rates of the radio")
    safe.add_argument("--seeds", type=COUNT, default=3)
    safe.add_argument("--duration", type=DURATION_OPTION, default=60.0)
    safe.add_argument("--jobs", type=COUNT, default=2)
    safe.add_argument("--out", type=Path, help="keep the runs here (default: a temporary folder)")
    safe.add_argument("--json", action="store_true", help="print the report as JSON")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    with interruptible(), tempfile.TemporaryDirectory() as tmp:
        out = args.out or Path(tmp)
        try:
            if args.bench == "baseline":
                report = baseline(args.seeds, args.duration, args.jobs, out)
            elif args.bench == "safety":
                report = safety(args.networks, args.controllers, args.loss, args.seeds,
                                args.duration, args.jobs, out)
            else:
                report = negotiated(args.controllers, args.scales, args.loss, args.seeds,
                                    args.duration, args.jobs, out)
        except KeyboardInterrupt as err:
            signum = signal_of(err)
            kept = f"; the finished runs are in {args.out}, the same command resumes" if args.out else ""
            print(f"python -m traffic.bench: interrupted by {signal.Signals(signum).name}{kept}",
                  file=sys.stderr)
            return 128 + signum
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        {"baseline": _print, "safety": _print_safety, "negotiated": _print_negotiated}[args.bench](report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
