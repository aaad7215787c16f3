"""What a run measures: collisions two ways, near misses, delay, throughput, communication.

Collisions are counted as distinct vehicle pairs, from two independent sources:

* SUMO's own collision detection (``--collision.check-junctions``), which reports one collision on
  several consecutive steps, so pairs are de-duplicated;
* our conflict-area occupancy check (:class:`OccupancyMonitor`): a vehicle occupies a conflict
  area from its front reaching the area's entry until its rear leaves its exit; when vehicles of
  the two links of an area occupy it in the same step, their outlines (rectangles from position,
  heading, length and width) are intersected, and overlapping outlines are a collision.

A near miss is a pair of vehicles of the two links of a crossing area whose post-encroachment
time there (first one's rear out to the second one's front in) was below ``near_miss_s`` and
that did not collide. Delay (time loss, waiting) comes from SUMO's tripinfo output.

``summary.json`` holds exactly the stable keys other tools read (:data:`SUMMARY_KEYS`);
``details.json`` holds everything else (maxima, percentiles, decision latency, the two collision
sources apart, teleports).
"""

from __future__ import annotations

import csv
import json
import math
import xml.etree.ElementTree as ET
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from traffic.geometry import ConflictKind, NetworkGeometry

__all__ = [
    "SUMMARY_KEYS",
    "ControlRecorder",
    "OccupancyMonitor",
    "RunRecord",
    "Trip",
    "read_tripinfo",
    "summarise",
]

SUMMARY_KEYS = (
    "scenario", "controller", "loss", "seed",
    "collisions", "near_misses",
    "mean_time_loss_s", "p95_time_loss_s", "mean_waiting_s",
    "throughput_veh_h", "vehicles", "unfinished",
    "messages_per_vehicle", "bytes_per_vehicle",
    "stopped_for_agreement", "real_time_factor",
)  # fmt: skip


@dataclass
class ControlRecorder:
    """Where controllers report communication and decisions, per vehicle."""

    messages: dict[str, int] = field(default_factory=lambda: defaultdict(int))
    bytes: dict[str, int] = field(default_factory=lambda: defaultdict(int))
    decisions: dict[str, list[float]] = field(default_factory=lambda: defaultdict(list))
    stopped: set[tuple[str, str]] = field(default_factory=set)
    """(vehicle, junction) pairs where the vehicle stopped without a right to cross."""
    unauthorised: set[tuple[str, str]] = field(default_factory=set)
    """(vehicle, junction) pairs where the vehicle passed the stop line without a right to cross:
    the safety invariant of the coordinated controllers says this never happens."""
    yielded: set[tuple[str, str]] = field(default_factory=set)
    """(vehicle, junction) pairs where the vehicle withheld or gave up a right because it saw a
    vehicle it could not hear that could contest it (:mod:`traffic.perception`)."""
    fallbacks: set[tuple[str, str]] = field(default_factory=set)
    """(vehicle, junction) pairs where the vehicle took its right without the negotiation's
    agreement, its radio failing, on what its sensors saw."""
    plan_rules: Counter[str] = field(default_factory=Counter)
    """How often each ALICA rule fired, summed over the agents of ``plan_agents`` crossings."""
    plan_agents: int = 0
    plan_succeeded: int = 0
    """Crossings whose plan ended in its success state (Left)."""
    plan_forgotten: int = 0
    """Departed vehicles the engines of those crossings forgot on their goodbye."""
    team_changes: Counter[str] = field(default_factory=Counter)
    """How often the vehicles' PROViDE nodes saw a peer join (``joined``) or leave (``left_`` and
    the reason, :class:`provide.LeaveReason`): the churn of the team estimates."""

    def message(self, sender: str, nbytes: int) -> None:
        """One message put on the medium by ``sender`` (a vehicle id, or infrastructure)."""
        self.messages[sender] += 1
        self.bytes[sender] += nbytes

    def decision(self, vehicle: str, latency: float) -> None:
        """A vehicle obtained its right to cross ``latency`` seconds after it first asked."""
        self.decisions[vehicle].append(latency)

    def stopped_for_agreement(self, vehicle: str, junction: str) -> None:
        self.stopped.add((vehicle, junction))

    def entered_without_right(self, vehicle: str, junction: str) -> None:
        self.unauthorised.add((vehicle, junction))

    def yielded_to_unheard(self, vehicle: str, junction: str) -> None:
        self.yielded.add((vehicle, junction))

    def fell_back(self, vehicle: str, junction: str) -> None:
        self.fallbacks.add((vehicle, junction))

    def plan_ran(self, rules: Mapping[str, int], succeeded: bool, forgotten: int) -> None:
        """One vehicle's ALICA agent at one junction is done: what its rules did there, whether
        its plan succeeded, how many departed agents it forgot."""
        self.plan_rules.update(rules)
        self.plan_agents += 1
        self.plan_succeeded += succeeded
        self.plan_forgotten += forgotten

    def team_changed(self, change: str) -> None:
        """A vehicle's node saw a peer join or leave (see ``team_changes``)."""
        self.team_changes[change] += 1


@dataclass(frozen=True, slots=True)
class Body:
    """A vehicle inside a junction, for the occupancy check: where along its link, and its outline.

    ``x``, ``y`` is the middle of the front bumper and ``angle`` SUMO's heading (degrees,
    clockwise from north), as SUMO reports them.
    """

    vehicle: str
    link: str
    s: float
    length: float
    width: float
    x: float
    y: float
    angle: float

    def corners(self) -> np.ndarray:
        th = math.radians(self.angle)
        ahead = np.array([math.sin(th), math.cos(th)])
        side = np.array([ahead[1], -ahead[0]]) * (self.width / 2.0)
        front = np.array([self.x, self.y])
        rear = front - ahead * self.length
        return np.array([front + side, front - side, rear - side, rear + side])


def bodies_intersect(a: Body, b: Body) -> bool:
    """Whether two vehicle outlines (rectangles) overlap, by the separating-axis test."""
    ca, cb = a.corners(), b.corners()
    for poly in (ca, cb):
        for i in range(2):
            edge = poly[i + 1] - poly[i]
            axis = np.array([-edge[1], edge[0]])
            pa, pb = ca @ axis, cb @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return False
    return True


@dataclass
class OccupancyMonitor:
    """Independent conflict-area occupancy check, fed every step with who is inside junctions.

    Occupancy of the areas is recorded per vehicle; when vehicles of the two links of an area
    occupy it in the same step, their outlines are intersected, and a pair whose outlines overlap
    has collided, whatever SUMO reports.
    """

    geometry: NetworkGeometry
    step_length: float
    near_miss_s: float
    intervals: dict[tuple[str, str], list[float]] = field(default_factory=dict)
    """(vehicle, area) -> [first step occupied, last step occupied]."""
    links: dict[tuple[str, str], str] = field(default_factory=dict)
    overlaps: dict[tuple[str, str], tuple[str, float]] = field(default_factory=dict)
    """Colliding pair -> (area, time) where the check first saw their outlines overlap."""
    _merging: frozenset[str] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._merging = frozenset(
            area.id
            for junction in self.geometry.junctions.values()
            for area in junction.areas
            if area.kind is ConflictKind.MERGING
        )

    def update(self, time: float, inside: Iterable[Body]) -> None:
        occupants: dict[str, list[Body]] = defaultdict(list)
        for body in inside:
            for span in self.geometry.spans(body.link):
                if body.s >= span.enter and body.s - body.length <= span.exit:
                    key = (body.vehicle, span.area)
                    interval = self.intervals.get(key)
                    if interval is None:
                        self.intervals[key] = [time, time]
                        self.links[key] = body.link
                    else:
                        interval[1] = time
                    occupants[span.area].append(body)
        for area_id, here in occupants.items():
            for i, a in enumerate(here):
                for b in here[i + 1 :]:
                    if a.link == b.link or a.vehicle == b.vehicle:
                        continue
                    pair = (a.vehicle, b.vehicle) if a.vehicle < b.vehicle else (b.vehicle, a.vehicle)
                    if pair not in self.overlaps and bodies_intersect(a, b):
                        self.overlaps[pair] = (area_id, time)

    def near_misses(self) -> set[tuple[str, str]]:
        """Pairs that passed one crossing area less than the threshold apart without colliding.

        The gap is the post-encroachment time: from the first vehicle's rear leaving the area to
        the second's front entering it (negative when both were inside at once).
        """
        by_area: dict[str, list[tuple[float, float, str, str]]] = defaultdict(list)
        for (vehicle, area), (t0, t1) in self.intervals.items():
            if area not in self._merging:
                link = self.links[(vehicle, area)]
                by_area[area].append((t0, t1 + self.step_length, vehicle, link))
        pairs: set[tuple[str, str]] = set()
        for entries in by_area.values():
            entries.sort()
            for i, (_t0a, t1a, va, la) in enumerate(entries):
                for t0b, _t1b, vb, lb in entries[i + 1 :]:
                    if t0b - t1a >= self.near_miss_s:
                        continue
                    if la != lb:
                        pairs.add((va, vb) if va < vb else (vb, va))
        return pairs - set(self.overlaps)


@dataclass(frozen=True)
class Trip:
    """One vehicle's line of SUMO's tripinfo output."""

    id: str
    vtype: str
    depart: float
    arrival: float | None
    duration: float
    route_length: float
    time_loss: float
    waiting: float
    depart_delay: float

    @property
    def finished(self) -> bool:
        return self.arrival is not None


def read_tripinfo(path: Path) -> list[Trip]:
    """Parse a tripinfo file written with ``--tripinfo-output.write-unfinished``."""
    trips = []
    for _, elem in ET.iterparse(path):
        if elem.tag != "tripinfo":
            continue
        arrival = float(elem.get("arrival", "-1"))
        unfinished = arrival < 0 or elem.get("vaporized", "") == "end"
        trips.append(
            Trip(
                id=elem.get("id", ""),
                vtype=elem.get("vType", ""),
                depart=float(elem.get("depart", "0")),
                arrival=None if unfinished else arrival,
                duration=float(elem.get("duration", "0")),
                route_length=float(elem.get("routeLength", "0")),
                time_loss=float(elem.get("timeLoss", "0")),
                waiting=float(elem.get("waitingTime", "0")),
                depart_delay=float(elem.get("departDelay", "0")),
            )
        )
        elem.clear()
    trips.sort(key=lambda t: (t.depart, t.id))
    return trips


@dataclass(frozen=True)
class RunRecord:
    """Everything a finished run produced, before it is written out."""

    scenario: str
    controller: str
    loss: float
    seed: int
    duration: float
    sim_time: float
    wall_time: float
    trips: tuple[Trip, ...]
    sumo_collisions: frozenset[tuple[str, str]]
    area_overlaps: dict[tuple[str, str], tuple[str, float]]
    near_misses: frozenset[tuple[str, str]]
    recorder: ControlRecorder
    teleports: int
    not_inserted: int
    wall_phases: dict[str, float] = field(default_factory=dict)
    """Wall seconds spent in each part of the step loop (sumo, zones, controller, monitor)."""


def _stats(values: list[float]) -> tuple[float | None, float | None, float | None]:
    if not values:
        return None, None, None
    arr = np.asarray(values, dtype=float)
    return float(arr.mean()), float(np.percentile(arr, 95)), float(arr.max())


def _round(value: float | None, digits: int = 3) -> float | None:
    return None if value is None else round(value, digits)


def summarise(run: RunRecord) -> tuple[dict[str, Any], dict[str, Any]]:
    """The stable summary and the detailed figures of one run.

    Delay statistics are over vehicles that finished; unfinished ones are counted apart.
    Throughput counts the vehicles that finished within the demand period, per hour.
    Messages and bytes per vehicle are everything put on the medium (vehicles and
    infrastructure) divided by the number of vehicles that drove.
    """
    finished = [t for t in run.trips if t.finished]
    vehicles = len(run.trips)
    loss_mean, loss_p95, loss_max = _stats([t.time_loss for t in finished])
    wait_mean, wait_p95, wait_max = _stats([t.waiting for t in finished])
    latencies = [x for xs in run.recorder.decisions.values() for x in xs]
    lat_mean, lat_p95, lat_max = _stats(latencies)
    collisions = run.sumo_collisions | set(run.area_overlaps)
    messages = sum(run.recorder.messages.values())
    nbytes = sum(run.recorder.bytes.values())
    in_period = sum(1 for t in finished if t.arrival is not None and t.arrival <= run.duration)
    rtf = run.sim_time / run.wall_time if run.wall_time > 0 else None
    summary = {
        "scenario": run.scenario,
        "controller": run.controller,
        "loss": run.loss,
        "seed": run.seed,
        "collisions": len(collisions),
        "near_misses": len(run.near_misses),
        "mean_time_loss_s": _round(loss_mean),
        "p95_time_loss_s": _round(loss_p95),
        "mean_waiting_s": _round(wait_mean),
        "throughput_veh_h": round(in_period * 3600.0 / run.duration, 1),
        "vehicles": vehicles,
        "unfinished": vehicles - len(finished) + run.not_inserted,
        "messages_per_vehicle": round(messages / vehicles, 3) if vehicles else 0.0,
        "bytes_per_vehicle": round(nbytes / vehicles, 1) if vehicles else 0.0,
        "stopped_for_agreement": len({v for v, _ in run.recorder.stopped}),
        "real_time_factor": _round(rtf, 1),
    }
    assert tuple(summary) == SUMMARY_KEYS
    details = {
        "sumo_collisions": sorted(map(list, run.sumo_collisions)),
        "area_overlaps": [
            [a, b, area, round(t, 3)] for (a, b), (area, t) in sorted(run.area_overlaps.items())
        ],
        "near_miss_pairs": sorted(map(list, run.near_misses)),
        "max_time_loss_s": _round(loss_max),
        "p95_waiting_s": _round(wait_p95),
        "max_waiting_s": _round(wait_max),
        "mean_decision_latency_s": _round(lat_mean),
        "p95_decision_latency_s": _round(lat_p95),
        "max_decision_latency_s": _round(lat_max),
        "decisions": len(latencies),
        "entered_without_right": sorted(map(list, run.recorder.unauthorised)),
        "yielded_to_unheard": len(run.recorder.yielded),
        "fell_back": len(run.recorder.fallbacks),
        "alica_rules": {"agents": run.recorder.plan_agents, "succeeded": run.recorder.plan_succeeded,
                        "forgotten": run.recorder.plan_forgotten,
                        "fired": dict(sorted(run.recorder.plan_rules.items()))},
        "team_changes": dict(sorted(run.recorder.team_changes.items())),
        "messages": messages,
        "bytes": nbytes,
        "finished": len(finished),
        "finished_in_demand_period": in_period,
        "not_inserted": run.not_inserted,
        "teleports": run.teleports,
        "duration_s": run.duration,
        "simulated_s": round(run.sim_time, 3),
        "wall_s": round(run.wall_time, 3),
        "wall_phases_s": run.wall_phases,
    }
    return summary, details


CSV_COLUMNS = (
    "id", "vtype", "depart", "arrival", "finished", "duration_s", "route_length_m",
    "time_loss_s", "waiting_s", "depart_delay_s", "stopped_for_agreement",
    "decisions", "mean_decision_latency_s", "messages", "bytes",
)  # fmt: skip


def write_outputs(out_dir: Path, run: RunRecord) -> dict[str, Any]:
    """Write ``summary.json``, ``details.json`` and ``vehicles.csv``; return the summary."""
    summary, details = summarise(run)
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    (out_dir / "details.json").write_text(json.dumps(details, indent=2) + "\n")
    stopped = {v for v, _ in run.recorder.stopped}
    with (out_dir / "vehicles.csv").open("w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(CSV_COLUMNS)
        for t in run.trips:
            lat = run.recorder.decisions.get(t.id, [])
            writer.writerow([
                t.id, t.vtype, t.depart, "" if t.arrival is None else t.arrival, int(t.finished),
                t.duration, t.route_length, t.time_loss, t.waiting, t.depart_delay,
                int(t.id in stopped), len(lat),
                round(sum(lat) / len(lat), 3) if lat else "",
                run.recorder.messages.get(t.id, 0), run.recorder.bytes.get(t.id, 0),
            ])  # fmt: skip
    return summary


def distinct_pairs(pairs: Iterable[tuple[str, str]]) -> frozenset[tuple[str, str]]:
    """Unordered, de-duplicated vehicle pairs."""
    return frozenset(tuple(sorted(p)) for p in pairs if p[0] != p[1])  # type: ignore[misc]
