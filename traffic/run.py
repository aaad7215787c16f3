"""Run one scenario: build the controller, step SUMO, feed the monitors, write the results.

The loop per simulation step (one per ``step_length``):

1. SUMO steps; departures, arrivals and every vehicle's state are read (:mod:`traffic.session`);
2. new vehicles get the controller's speed mode; the zone tracker computes who entered, left or
   changed link in each junction's zone (:mod:`traffic.zones`);
3. the controller's hooks run, then its :meth:`~traffic.controllers.base.Controller.step`;
4. the conflict-area monitor and SUMO's collision list are read (:mod:`traffic.metrics`).

It stops when the demand period is over and every vehicle has left, or ``drain`` seconds later.

A run writes into a fresh folder beside its output folder and moves it into place only when it is
complete, so an output folder always holds one whole run: the new one, or, after a failure or an
interruption, the previous one as it was (or nothing). libsumo is closed on every way out, so SUMO
finishes its files before the folder is moved or removed.
"""

from __future__ import annotations

import json
import math
import random
import secrets
import shutil
import sys
import time as wallclock
from collections.abc import Callable
from pathlib import Path
from typing import Any

from traffic.controllers.registry import resolve
from traffic.controllers.base import ControlContext, Traffic
from traffic.demand import write_routes
from traffic.geometry import NetworkGeometry
from traffic.perception import required_range
from traffic.metrics import (
    Body,
    ControlRecorder,
    OccupancyMonitor,
    RunRecord,
    distinct_pairs,
    read_tripinfo,
    write_outputs,
)
from traffic.provenance import provenance
from traffic.scenario import Scenario, ScenarioError
from traffic.session import SPEED_MODE_SUMO, SessionConfig, SumoSession
from traffic.zones import ZoneTracker

__all__ = ["PARTIAL_SUFFIX", "run_scenario"]

PROGRESS_AFTER_S = 3.0
"""Wall seconds after which a run starts printing its progress line."""
PARTIAL_SUFFIX = ".partial"
"""The suffix of the folder a run writes into before it is moved into place."""


def run_scenario(
    scenario: Scenario, out_dir: str | Path, *, progress: bool = False
) -> dict[str, Any]:
    """Run ``scenario`` headless, put its outputs in ``out_dir`` and return the summary.

    Outputs: ``summary.json`` (stable keys), ``details.json``, ``vehicles.csv``,
    ``tripinfo.xml`` (SUMO's), ``routes.rou.xml`` (the demand as run), ``run.json`` (the inputs
    and their key, :mod:`traffic.provenance`), ``sumo.log``. They are written into a fresh
    ``.NAME.*.partial`` folder beside ``out_dir`` that replaces ``out_dir`` once the run is
    complete; on any exception (``KeyboardInterrupt`` included) it is removed and ``out_dir`` is
    left as it was.
    """
    out = Path(out_dir)
    out.parent.mkdir(parents=True, exist_ok=True)
    work = _fresh_folder(out, PARTIAL_SUFFIX)
    try:
        summary = _run(scenario, work, progress)
        _replace(out, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)  # gone already when it was moved into place
    return summary


def _replace(out: Path, new: Path) -> None:
    """Move the folder ``new`` to ``out``, replacing what is there; ``out`` is never a mix of
    the two (at worst, for the instant between the two renames, absent)."""
    if not out.exists():
        new.rename(out)
        return
    if not out.is_dir():
        raise ScenarioError(str(out), "output folder", "exists and is not a folder")
    old = _fresh_folder(out, ".old")
    out.rename(old)  # onto the empty folder just made
    new.rename(out)
    shutil.rmtree(old)


def _fresh_folder(out: Path, suffix: str) -> Path:
    """A new empty folder beside ``out`` (same file system, so renames are atomic), made with the
    user's umask like ``out`` itself would be (``tempfile.mkdtemp`` would make it private)."""
    while True:
        path = out.with_name(f".{out.name}.{secrets.token_hex(4)}{suffix}")
        try:
            path.mkdir()
            return path
        except FileExistsError:
            continue


def _run(scenario: Scenario, out: Path, progress: bool) -> dict[str, Any]:
    """The run itself, writing every output into the folder ``out``."""
    cls = resolve(scenario.controller.name)
    net_file = scenario.net_path(cls.variant)
    try:
        geometry = NetworkGeometry.from_net_file(net_file)
    except ValueError as err:
        raise ScenarioError(scenario.source, "network", str(err)) from None
    if cls.uses_perception:
        for junction in geometry.junctions.values():
            needed = required_range(junction, geometry.lane_speeds, scenario.step_length)
            if scenario.perception.range_m < needed:
                raise ScenarioError(scenario.source, "perception.range_m",
                                    f"must be at least {math.ceil(needed)} m for junction {junction.id!r} "
                                    f"of {net_file.name}, got {scenario.perception.range_m:g}")
    routes = write_routes(scenario, net_file, out / "routes.rou.xml")
    session = SumoSession(
        SessionConfig(
            net_file=net_file,
            routes_file=routes,
            step_length=scenario.step_length,
            seed=scenario.seed,
            tripinfo_file=out / "tripinfo.xml",
            log_file=out / "sumo.log",
            time_to_teleport=scenario.time_to_teleport,
            scale=scenario.demand.scale,
            collision_action=cls.collision_action,
        )
    )
    recorder = ControlRecorder()
    context = ControlContext(
        geometry=geometry,
        commands=session,
        recorder=recorder,
        rng=random.Random(scenario.seed),
        step_length=scenario.step_length,
        zone_m=scenario.zone_m,
        radio=scenario.radio,
        infos=session.infos,
        perception=scenario.perception,
    )
    controller = cls(scenario.controller.params, context)
    zones = ZoneTracker(geometry, scenario.zone_m, session.next_via_lanes)
    monitor = OccupancyMonitor(geometry, scenario.step_length, scenario.metrics.near_miss_s)
    collisions: set[tuple[str, str]] = set()
    end = scenario.duration + scenario.drain
    report = _Progress(scenario, end) if progress else None
    clock = wallclock.perf_counter
    phases = dict.fromkeys(("sumo", "zones", "controller", "monitor"), 0.0)
    try:
        session.start()
        wall_start = clock()
        while True:
            t0 = clock()
            now = session.step()
            t1 = clock()
            events = zones.update(session.states, session.infos)
            t2 = clock()
            for vid in session.departed:
                if cls.speed_mode != SPEED_MODE_SUMO:
                    session.set_speed_mode(vid, cls.speed_mode)
                controller.on_depart(now, vid)
            for vid in session.arrived:
                controller.on_arrive(now, vid)
            for vid, junction in events.left:
                controller.on_zone_leave(now, vid, junction)
            for approach in events.entered:
                controller.on_zone_enter(now, approach)
            for approach in events.relinked:
                controller.on_link_change(now, approach)
            controller.step(Traffic(now, session.states, zones.current))
            t3 = clock()
            monitor.update(now, _bodies(zones, session))
            collisions.update(session.collisions())
            t4 = clock()
            phases["sumo"] += t1 - t0
            phases["zones"] += t2 - t1
            phases["controller"] += t3 - t2
            phases["monitor"] += t4 - t3
            if report is not None:
                report.update(now, len(session.states), t4 - wall_start)
            if now >= end - 1e-9:
                break
            if now >= scenario.duration and session.expected_vehicles() == 0:
                break
        wall = clock() - wall_start
        not_inserted = session.pending_vehicles()
        controller.close()
    finally:
        session.close()
        if report is not None:
            report.done()
    record = RunRecord(
        scenario=scenario.name,
        controller=scenario.controller.name,
        loss=scenario.radio.base_loss,
        seed=scenario.seed,
        duration=scenario.duration,
        sim_time=session.time,
        wall_time=wall,
        trips=tuple(read_tripinfo(out / "tripinfo.xml")),
        sumo_collisions=distinct_pairs(collisions),
        area_overlaps=dict(monitor.overlaps),
        near_misses=frozenset(monitor.near_misses()),
        recorder=recorder,
        teleports=session.teleports,
        not_inserted=not_inserted,
        wall_phases={k: round(v, 3) for k, v in phases.items()},
    )
    summary = write_outputs(out, record)
    (out / "run.json").write_text(json.dumps(provenance(scenario), indent=2) + "\n")
    return summary


def _bodies(zones: ZoneTracker, session: SumoSession) -> list[Body]:
    """Everyone whose front or rear is inside a coordinated junction."""
    out = []
    for a in zones.current.values():
        if a.inside and a.link is not None:
            st, kin = session.states[a.vehicle], session.infos[a.vehicle].kinematics
            out.append(Body(a.vehicle, a.link.id, a.position, kin.length, kin.width,
                            st.x, st.y, st.angle))
    return out


class _Progress:
    """A one-line progress report on stderr, for runs that take more than a few seconds."""

    def __init__(self, scenario: Scenario, end: float, write: Callable[[str], Any] | None = None):
        self.label = f"{scenario.name} / {scenario.controller.name} / seed {scenario.seed}"
        self.end = end
        self.write = write or sys.stderr.write
        self.last = 0.0
        self.shown = False

    def update(self, sim: float, vehicles: int, wall: float) -> None:
        if wall < PROGRESS_AFTER_S or wall - self.last < 1.0:
            return
        self.last = wall
        self.shown = True
        self.write(
            f"\r{self.label}: t = {sim:6.0f} / {self.end:.0f} s, {vehicles:4d} vehicles, "
            f"{sim / wall:6.1f}x real time "
        )

    def done(self) -> None:
        if self.shown:
            self.write("\n")
