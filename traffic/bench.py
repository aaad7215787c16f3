"""Benchmarks of the traffic side (long runs; the tests only run tens of seconds).

    python -m traffic.bench baseline [--seeds 5] [--duration 600] [--jobs 1] [--json]
    python -m traffic.bench negotiated [--controllers provide-slots,provide-mutex]
        [--scales 0.5,1,2] [--loss 0,0.1,0.3,0.5] [--seeds 5] [--duration 600] [--jobs 2] [--json]
    python -m traffic.bench safety [--networks cross,cross2,tee,grid]
        [--controllers provide-slots,provide-mutex] [--loss 0.9,0.95,1] [--seeds 3] [--duration 60]
        [--jobs 2] [--json]
    python -m traffic.bench saturation [--networks ...] [--scales 1,1.5,2] [--losses 0,0.1,0.3,0.5]
        [--seeds 5] [--controllers ...] [--duration T] [--jobs 2] [--out DIR] [--quick] [--json]

``baseline`` reproduces the design demand's figures (docs/design.md) on the single 4-arm
junction (the bundled ``cross`` scenario: 600 veh/h per direction N-S, 400 veh/h per direction E-W, 600 s): SUMO's static and
actuated traffic lights and its priority rule against the central ``reservation`` manager and no
coordination, over several seeds. It reports means and spreads over the seeds, the reference
figures beside them, and the real-time factor of each controller, with ``reservation``'s as a
ratio to that of ``none`` measured in the same command (same vehicles, no control: the ratio is
the cost of the controller), plus where ``reservation``'s wall time goes. Runs are sequential by default so the timings are not disturbed by each other.
"""

from __future__ import annotations

import argparse
import dataclasses
import inspect
import json
import signal
import statistics
import sys
import tempfile
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from networks import NETWORKS
from traffic.compare import GridRun, Results, compare
from traffic.interrupt import interruptible, signal_of
from traffic.options import COUNT, CONTROLLER_LIST, DURATION_OPTION, LOSS_LIST, NETWORK_LIST, SCALE_LIST, Parser
from traffic.scenario import bundled_scenarios, load_scenario

REFERENCE = {"sumo-tls-static": 17.7, "sumo-priority": 68.7}
"""Mean time loss (s) measured with SUMO 1.28 on the design demand (docs/design.md)."""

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


FREE_FLOW = "free-flow"
"""The free-flow bound (docs/traffic.md): run beside the controllers, reported apart from them."""


def free_flow_bound(results: Results) -> dict[int, float | None]:
    """The free-flow bound's mean time loss per seed in one grid (one network and demand)."""
    return {run.seed: summary["mean_time_loss_s"] for run, summary in results if run.controller == FREE_FLOW}


def free_flow_excess(time_loss: Mapping[int, float | None],
                     bound: Mapping[int, float | None]) -> tuple[float | None, float | None]:
    """The free-flow bound over the seeds of ``time_loss`` (seed -> a controller's mean time loss)
    and the controller's excess over it: (mean bound, mean time loss - mean bound), both over the
    same seeds so that the excess is the delay the controller adds to what the demand costs
    anyway. Both None when a seed lacks either figure (no vehicle finished, no bound run)."""
    seeds = sorted(time_loss)
    if not seeds or any(time_loss[s] is None or bound.get(s) is None for s in seeds):
        return None, None
    free = statistics.fmean(float(bound[s]) for s in seeds)  # type: ignore[arg-type]
    mean = statistics.fmean(float(time_loss[s]) for s in seeds)  # type: ignore[arg-type]
    return round(free, 3), round(mean - free, 3)


NEGOTIATED_BASELINES = ("sumo-tls-static", "sumo-priority", "reservation")
"""Run beside the PROViDE controllers at every demand, in the same command."""


def negotiated(controllers: list[str], scales: list[float], losses: list[float], seeds: int,
               duration: float, jobs: int, out: Path) -> dict[str, Any]:
    """The issue's benchmark: the PROViDE controllers on the single junction at several demands
    (``scale`` times the design demand) and base losses, over seeds, beside SUMO's control and the
    central reservation manager at the same demand. Figures per (controller, demand, loss): sums
    of collisions over the seeds, means over the seeds of the rest, and bytes per crossing; the
    free-flow bound at each demand and every row's excess time loss over it."""
    base = load_scenario("cross").with_overrides(duration=duration)
    rows: list[dict[str, Any]] = []
    for scale in scales:
        scenario = dataclasses.replace(base, demand=dataclasses.replace(base.demand, scale=scale))
        results = compare(scenario, _with_bound([*controllers, *NEGOTIATED_BASELINES]), losses,
                          [base.seed + i for i in range(seeds)], out / f"scale{scale:g}", jobs)
        bound = free_flow_bound(results)
        groups: dict[tuple[str, float | None], list[tuple[GridRun, dict[str, Any]]]] = {}
        for run, summary in results:
            if run.controller != FREE_FLOW:
                groups.setdefault((run.controller, run.loss), []).append((run, summary))
        for (name, loss), runs in groups.items():
            summaries = [s for _, s in runs]
            mean = {key: round(statistics.fmean(float(s[key]) for s in summaries), 3)
                    for key in ("mean_time_loss_s", "p95_time_loss_s", "mean_waiting_s",
                                "near_misses", "throughput_veh_h", "messages_per_vehicle",
                                "bytes_per_vehicle", "stopped_for_agreement", "real_time_factor")}
            free, excess = free_flow_excess({r.seed: s["mean_time_loss_s"] for r, s in runs}, bound)
            rows.append({"controller": name, "scale": scale, "loss": loss, "seeds": len(summaries),
                         "vehicles": sum(s["vehicles"] for s in summaries),
                         "collisions": sum(s["collisions"] for s in summaries),
                         "unfinished": sum(s["unfinished"] for s in summaries), **mean,
                         "free_flow_time_loss_s": free, "excess_time_loss_s": excess})
    return {"scenario": "cross", "duration_s": duration, "seeds": seeds, "rows": rows}


def _with_bound(controllers: Sequence[str]) -> list[str]:
    """The controllers, then the free-flow bound (once, whether named or not)."""
    return [*(c for c in controllers if c != FREE_FLOW), FREE_FLOW]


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
                "fell_back": sum(d["fell_back"] for _, d in runs),
                "mean_time_loss_s": round(statistics.fmean(float(s["mean_time_loss_s"] or 0.0)
                                                           for s, _ in runs), 3),
                "max_time_loss_s": max(float(d["max_time_loss_s"] or 0.0) for _, d in runs),
                "wall_s": round(statistics.fmean(d["wall_s"] for _, d in runs), 1),
            })
    return {"duration_s": duration, "seeds": seeds, "rows": rows}


SATURATION_CONTROLLERS = ("provide-slots", "provide-mutex", "sumo-tls-static", "sumo-tls-actuated",
                          "sumo-priority", "reservation")
"""The negotiating controllers and every baseline; the free-flow bound is run beside them."""
SATURATION_SCALES = (1.0, 1.5, 2.0)
SATURATION_LOSSES = (0.0, 0.1, 0.3, 0.5)


@dataclass(frozen=True)
class SaturationGrid:
    """What the saturation benchmark runs: networks x demand scales x base losses x seeds."""

    networks: tuple[str, ...]
    scales: tuple[float, ...]
    losses: tuple[float, ...]
    seeds: int
    duration: float | None
    """Seconds of demand; None: each network's bundled scenario's own (600 s)."""

    def describe(self) -> str:
        length = "each scenario's duration" if self.duration is None else f"{self.duration:g} s"
        return (f"networks {','.join(self.networks)}, demand {','.join(f'{x:g}' for x in self.scales)}, "
                f"loss {','.join(f'{x:g}' for x in self.losses)}, {self.seeds} seed(s), {length}")


QUICK = SaturationGrid(("cross",), (1.0, 2.0), (0.0, 0.3), 1, 120.0)
"""``saturation --quick``: a smoke check of the whole pipeline in a few minutes."""


def saturation_networks() -> list[str]:
    """Every bundled network that has a bundled scenario of its name (its default demand)."""
    scenarios = bundled_scenarios()
    return [name for name in NETWORKS if name in scenarios]


@dataclass(frozen=True)
class GridResult:
    """One grid of the saturation benchmark: every controller on one network at one demand,
    each run with its summary and ``details.json``."""

    network: str
    scale: float
    runs: list[tuple[GridRun, dict[str, Any], dict[str, Any]]]


def _mean(values: Sequence[float | None]) -> float | None:
    """The mean over the seeds, or None when a seed has no figure (no vehicle finished)."""
    if not values or any(v is None for v in values):
        return None
    return round(statistics.fmean(float(v) for v in values), 3)  # type: ignore[arg-type]


def _per_crossing(total: int, crossed: int) -> float | None:
    return round(total / crossed, 1) if crossed else None


def saturation_report(grids: Sequence[GridResult]) -> dict[str, Any]:
    """The saturation benchmark's figures (docs/traffic.md, "The free-flow bound").

    One row per (network, demand, controller, loss): counts summed over the seeds (vehicles,
    collisions, entries without a right, unfinished), the rest means over them; bytes and
    messages per crossing are the seeds' totals divided by the vehicles that finished (that
    crossed every junction of their route); each row's free-flow bound and excess are over the
    row's own seeds (:func:`free_flow_excess`). The bound's own figures are listed apart under
    ``free_flow``, and its overlaps (the conflicts it ignores) are in no safety sum.
    """
    rows: list[dict[str, Any]] = []
    bounds: list[dict[str, Any]] = []
    for grid in grids:
        results = [(run, summary) for run, summary, _ in grid.runs]
        bound = free_flow_bound(results)
        groups: dict[tuple[str, float | None], list[tuple[GridRun, dict[str, Any], dict[str, Any]]]] = {}
        for run, summary, details in grid.runs:
            groups.setdefault((run.controller, run.loss), []).append((run, summary, details))
        for (controller, loss), runs in groups.items():
            summaries = [s for _, s, _ in runs]
            figures = {
                "seeds": len(runs),
                "vehicles": sum(s["vehicles"] for s in summaries),
                "served_veh_h": _mean([s["throughput_veh_h"] for s in summaries]),
                "mean_time_loss_s": _mean([s["mean_time_loss_s"] for s in summaries]),
                "p95_time_loss_s": _mean([s["p95_time_loss_s"] for s in summaries]),
                "mean_waiting_s": _mean([s["mean_waiting_s"] for s in summaries]),
                "unfinished": sum(s["unfinished"] for s in summaries),
                "real_time_factor": _mean([s["real_time_factor"] for s in summaries]),
                "wall_s": _mean([d["wall_s"] for _, _, d in runs]),
            }
            if controller == FREE_FLOW:
                bounds.append({"network": grid.network, "scale": grid.scale, **figures,
                               "overlaps": sum(s["collisions"] for s in summaries)})
                continue
            crossed = sum(d["finished"] for _, _, d in runs)
            free, excess = free_flow_excess({r.seed: s["mean_time_loss_s"] for r, s, _ in runs}, bound)
            rows.append({
                "network": grid.network, "scale": grid.scale, "controller": controller, "loss": loss,
                **figures,
                "collisions": sum(s["collisions"] for s in summaries),
                "entered_without_right": sum(len(d["entered_without_right"]) for _, _, d in runs),
                "bytes_per_crossing": _per_crossing(sum(d["bytes"] for _, _, d in runs), crossed),
                "messages_per_crossing": _per_crossing(sum(d["messages"] for _, _, d in runs), crossed),
                "free_flow_time_loss_s": free,
                "excess_time_loss_s": excess,
            })
    safety = {
        "collisions": sum(r["collisions"] for r in rows),
        "entered_without_right": sum(r["entered_without_right"] for r in rows),
        "unsafe_cells": sum(1 for r in rows if r["collisions"] or r["entered_without_right"]),
    }
    return {"rows": rows, "free_flow": bounds, "safety": safety}


def saturation(grid: SaturationGrid, controllers: list[str], jobs: int, out: Path) -> dict[str, Any]:
    """Every controller on every network at every demand (``scale`` times the network's default)
    and base loss, with the free-flow bound at the same demand in the same grid; each network's
    bundled scenario, its seed and the next ones, its own duration unless the grid gives one.

    How long: the default grid is 65 runs per network and demand (two negotiating controllers x
    4 losses x 5 seeds, four baselines and the bound x 5 seeds). On ``cross`` at --jobs 2 on the
    shared 2-core machine (docs/benchmarks.md, "Saturation"): provide-slots, every baseline and
    the bound at demand 1, 1.5 and 2, losses 0 and 0.3, three seeds (63 runs) took 15.5 minutes;
    a provide-mutex run takes 5-6 minutes (322 s at demand 1, 371 s at 2, seed 1), so the mutex
    runs dominate: about 4 hours per network of cross's size, most of a day for the default
    networks (the multi-junction ones cost more). Use --out: an interrupted grid resumes.
    """
    start = time.perf_counter()
    grids = []
    for network in grid.networks:
        scenario = load_scenario(network)
        if grid.duration is not None:
            scenario = scenario.with_overrides(duration=grid.duration)
        for scale in grid.scales:
            scaled = dataclasses.replace(scenario, demand=dataclasses.replace(scenario.demand, scale=scale))
            folder = out / network / f"scale{scale:g}"
            results = compare(scaled, _with_bound(controllers), grid.losses,
                              [scenario.seed + i for i in range(grid.seeds)], folder, jobs)
            grids.append(GridResult(network, scale, [
                (run, summary, json.loads((run.folder(folder) / "details.json").read_text()))
                for run, summary in results
            ]))
    report = saturation_report(grids)
    return {"grid": grid.describe(), "duration_s": grid.duration, "seeds": grid.seeds, "jobs": jobs,
            "wall_s": round(time.perf_counter() - start, 1), **report}


def _print_saturation(report: dict[str, Any]) -> None:
    print(f"{report['grid']}: counts summed over the seeds, the rest averaged; per crossing = per "
          "vehicle that finished; excess = time loss - free-flow bound")
    print(f"{'network':8s} {'demand':>6s} {'controller':17s} {'loss':>4s} {'veh':>5s} {'veh/h':>6s} "
          f"{'loss s':>7s} {'p95':>6s} {'wait':>6s} {'coll':>4s} {'no rt':>5s} {'unfin':>5s} "
          f"{'B/cross':>8s} {'msg/cr':>7s} {'rtf':>6s} {'excess':>7s}")

    def num(value: float | None, fmt: str) -> str:
        return "-" if value is None else format(value, fmt)

    bounds = {(b["network"], b["scale"]): b for b in report["free_flow"]}
    shown: set[tuple[str, float]] = set()
    for r in report["rows"]:
        key = (r["network"], r["scale"])
        if key in bounds and key not in shown:
            shown.add(key)
            b = bounds[key]
            print(f"{b['network']:8s} {b['scale']:6g} {'free-flow bound':17s} {'-':>4s} {b['vehicles']:5d} "
                  f"{num(b['served_veh_h'], '.0f'):>6s} {num(b['mean_time_loss_s'], '.2f'):>7s} "
                  f"{num(b['p95_time_loss_s'], '.1f'):>6s} {num(b['mean_waiting_s'], '.2f'):>6s} "
                  f"{'-':>4s} {'-':>5s} {b['unfinished']:5d} {'-':>8s} {'-':>7s} "
                  f"{num(b['real_time_factor'], '.1f'):>6s} {'-':>7s}")
        loss = "-" if r["loss"] is None else f"{r['loss']:g}"
        print(f"{r['network']:8s} {r['scale']:6g} {r['controller']:17s} {loss:>4s} {r['vehicles']:5d} "
              f"{num(r['served_veh_h'], '.0f'):>6s} {num(r['mean_time_loss_s'], '.2f'):>7s} "
              f"{num(r['p95_time_loss_s'], '.1f'):>6s} {num(r['mean_waiting_s'], '.2f'):>6s} "
              f"{r['collisions']:4d} {r['entered_without_right']:5d} {r['unfinished']:5d} "
              f"{num(r['bytes_per_crossing'], '.0f'):>8s} {num(r['messages_per_crossing'], '.1f'):>7s} "
              f"{num(r['real_time_factor'], '.1f'):>6s} {num(r['excess_time_loss_s'], '.2f'):>7s}")
    safety = report["safety"]
    overlaps = sum(b["overlaps"] for b in report["free_flow"])
    print(f"safety, every controller cell: {safety['collisions']} collisions, "
          f"{safety['entered_without_right']} entries without a right, {safety['unsafe_cells']} cells "
          f"with either (the free-flow bound's {overlaps} overlaps are conflicts it ignores, not counted)")
    print(f"wall time {report['wall_s']:.0f} s with --jobs {report['jobs']}")


def _print_safety(report: dict[str, Any]) -> None:
    print(f"{report['duration_s']:g} s of demand, {report['seeds']} seeds: counts summed over the "
          "seeds, time loss averaged")
    print(f"{'network':8s} {'controller':14s} {'loss':>5s} {'veh':>5s} {'coll':>5s} {'no right':>8s} "
          f"{'unfin':>5s} {'near':>5s} {'yields':>6s} {'fell back':>9s} {'time loss':>9s} {'max':>6s} "
          f"{'wall':>6s}")
    for r in report["rows"]:
        loss = "-" if r["loss"] is None else f"{r['loss']:g}"
        print(f"{r['network']:8s} {r['controller']:14s} {loss:>5s} {r['vehicles']:5d} {r['collisions']:5d} "
              f"{r['entered_without_right']:8d} {r['unfinished']:5d} {r['near_misses']:5d} "
              f"{r['yielded_to_unheard']:6d} {r['fell_back']:9d} {r['mean_time_loss_s']:9.2f} "
              f"{r['max_time_loss_s']:6.1f} {r['wall_s']:6.1f}")


def _print_negotiated(report: dict[str, Any]) -> None:
    print(f"cross, {report['duration_s']:g} s of demand, {report['seeds']} seeds: collisions and "
          "unfinished summed, the rest averaged over the seeds")
    print(f"{'controller':18s} {'demand':>6s} {'loss':>5s} {'coll':>5s} {'unfin':>5s} {'time loss':>9s} "
          f"{'p95':>6s} {'near':>5s} {'msg/veh':>8s} {'B/veh':>8s} {'stops':>6s} {'rtf':>6s} "
          f"{'free':>6s} {'excess':>7s}")
    for r in report["rows"]:
        loss = "-" if r["loss"] is None else f"{r['loss']:g}"
        free, excess = (("-" if v is None else f"{v:.2f}") for v in (r["free_flow_time_loss_s"],
                                                                     r["excess_time_loss_s"]))
        print(f"{r['controller']:18s} {r['scale']:6g} {loss:>5s} {r['collisions']:5d} {r['unfinished']:5d} "
              f"{r['mean_time_loss_s']:9.2f} {r['p95_time_loss_s']:6.1f} {r['near_misses']:5.1f} "
              f"{r['messages_per_vehicle']:8.1f} {r['bytes_per_vehicle']:8.0f} "
              f"{r['stopped_for_agreement']:6.1f} {r['real_time_factor']:6.1f} {free:>6s} {excess:>7s}")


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
    base = sub.add_parser("baseline", help="the design demand's figures on the single junction")
    base.add_argument("--seeds", type=COUNT, default=5)
    base.add_argument("--duration", type=DURATION_OPTION, default=600.0)
    base.add_argument("--jobs", type=COUNT, default=1)
    base.add_argument("--out", type=Path, help="keep the runs here (default: a temporary folder)")
    base.add_argument("--json", action="store_true", help="print the report as JSON")
    neg = sub.add_parser("negotiated", help="the PROViDE controllers across demand and loss")
    neg.add_argument("--controllers", type=CONTROLLER_LIST, default="provide-slots,provide-mutex")
    neg.add_argument("--scales", type=SCALE_LIST, default="0.5,1,2", help="demand, times the design demand")
    neg.add_argument("--loss", type=LOSS_LIST, default="0,0.1,0.3,0.5", help="base loss rates of the radio")
    neg.add_argument("--seeds", type=COUNT, default=5)
    neg.add_argument("--duration", type=DURATION_OPTION, default=600.0)
    neg.add_argument("--jobs", type=COUNT, default=2)
    neg.add_argument("--out", type=Path, help="keep the runs here (default: a temporary folder)")
    neg.add_argument("--json", action="store_true", help="print the report as JSON")
    sat = sub.add_parser("saturation", help="every network and controller up to twice the demand, "
                                            "with the free-flow bound",
                         description=inspect.cleandoc(saturation.__doc__ or ""), formatter_class=argparse.RawDescriptionHelpFormatter)
    sat.add_argument("--networks", type=NETWORK_LIST, default=",".join(saturation_networks()))
    sat.add_argument("--scales", type=SCALE_LIST, default=",".join(map(str, SATURATION_SCALES)),
                     help="demand, times each network's default")
    sat.add_argument("--losses", type=LOSS_LIST, default=",".join(map(str, SATURATION_LOSSES)),
                     help="base loss rates of the radio (controllers without one run once per seed)")
    sat.add_argument("--seeds", type=COUNT, default=5)
    sat.add_argument("--controllers", type=CONTROLLER_LIST, default=",".join(SATURATION_CONTROLLERS),
                     help="the free-flow bound is run beside them in any case")
    sat.add_argument("--duration", type=DURATION_OPTION, help="seconds of demand (default: each scenario's, 600)")
    sat.add_argument("--jobs", type=COUNT, default=2)
    sat.add_argument("--quick", action="store_true",
                     help=f"a smoke check: {QUICK.describe()} (instead of the grid options)")
    sat.add_argument("--out", type=Path, help="keep the runs here (default: a temporary folder)")
    sat.add_argument("--json", action="store_true", help="print the report as JSON")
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
            elif args.bench == "saturation":
                grid = QUICK if args.quick else SaturationGrid(
                    tuple(args.networks), tuple(args.scales), tuple(args.losses), args.seeds, args.duration)
                report = saturation(grid, args.controllers, args.jobs, out)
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
        {"baseline": _print, "safety": _print_safety, "negotiated": _print_negotiated,
         "saturation": _print_saturation}[args.bench](report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
