"""The metrics: outline intersection, the occupancy monitor, near misses, tripinfo, summaries."""

from __future__ import annotations

import json

import pytest

from networks import network
from traffic.geometry import NetworkGeometry
from traffic.metrics import (
    SUMMARY_KEYS,
    Body,
    ControlRecorder,
    OccupancyMonitor,
    RunRecord,
    Trip,
    bodies_intersect,
    distinct_pairs,
    read_tripinfo,
    summarise,
    write_outputs,
)


def body(vehicle: str, x: float, y: float, angle: float, link: str = "L", s: float = 0.0) -> Body:
    return Body(vehicle, link, s, 5.0, 1.8, x, y, angle)


def test_outlines_intersect_only_when_they_touch() -> None:
    north = body("a", 0.0, 0.0, 0.0)  # front at the origin, body from y=-5 to 0
    assert bodies_intersect(north, body("b", 1.0, -1.0, 0.0))  # side by side, 1 m apart
    assert not bodies_intersect(north, body("b", 2.0, -1.0, 0.0))  # 0.2 m clear
    east = body("c", 2.0, -2.0, 90.0)  # heading east, body from x=-3 to 2 at y=-2
    assert bodies_intersect(north, east)
    assert not bodies_intersect(north, body("d", 2.0, 2.0, 90.0))  # crosses 2 m ahead
    assert not bodies_intersect(north, body("e", 0.0, -8.0, 0.0))  # 3 m behind


def test_monitor_counts_crossing_vehicles_that_touch_and_near_misses() -> None:
    geo = NetworkGeometry.from_net_file(network("cross").net_file())
    ns = geo.connections[("N2C_0", "C2S")][0]
    ew = geo.connections[("E2C_0", "C2W")][0]
    (area,) = [a for a in geo.junctions["C"].areas if set(a.links) == {ns, ew}]
    span_ns, span_ew = area.span_on(ns), area.span_on(ew)
    monitor = OccupancyMonitor(geo, step_length=0.1, near_miss_s=1.0)
    # step 1: both inside the area, outlines crossing at the junction centre -> collision
    monitor.update(1.0, [
        Body("v1", ns, span_ns.enter + 1.0, 5.0, 1.8, -1.6, -1.0, 180.0),
        Body("v2", ew, span_ew.enter + 1.0, 5.0, 1.8, -3.0, 1.6, 270.0),
    ])
    assert monitor.overlaps == {("v1", "v2"): (area.id, 1.0)}
    # later: v3 enters the area 0.5 s after v4's rear left it -> near miss, no collision
    monitor.update(10.0, [Body("v4", ns, span_ns.exit + 4.0, 5.0, 1.8, -1.6, -3.0, 180.0)])
    monitor.update(10.6, [Body("v3", ew, span_ew.enter + 0.1, 5.0, 1.8, 1.0, 1.6, 270.0)])
    monitor.update(20.0, [Body("v5", ns, span_ns.enter + 0.1, 5.0, 1.8, -1.6, 1.0, 180.0)])
    assert monitor.near_misses() == {("v3", "v4")}


def test_distinct_pairs_ignore_order_and_repeats() -> None:
    pairs = [("a", "b"), ("b", "a"), ("a", "b"), ("c", "a"), ("d", "d")]
    assert distinct_pairs(pairs) == {("a", "b"), ("a", "c")}


def test_tripinfo_with_unfinished_vehicles(tmp_path) -> None:
    path = tmp_path / "tripinfo.xml"
    path.write_text("""<tripinfos>
  <tripinfo id="b" depart="2.00" arrival="40.00" duration="38.00" routeLength="385.6"
            waitingTime="3.00" timeLoss="10.00" departDelay="0.50" vType="car"/>
  <tripinfo id="a" depart="1.00" arrival="-1" duration="50.00" routeLength="100.0"
            waitingTime="20.00" timeLoss="30.00" departDelay="0" vType="car" vaporized="end"/>
</tripinfos>""")
    trips = read_tripinfo(path)
    assert [t.id for t in trips] == ["a", "b"]
    assert not trips[0].finished and trips[1].finished and trips[1].time_loss == 10.0


def record(trips, recorder=None, **kw) -> RunRecord:
    values = dict(
        scenario="s", controller="c", loss=0.1, seed=3, duration=100.0, sim_time=120.0,
        wall_time=2.0, trips=tuple(trips), sumo_collisions=frozenset({("a", "b")}),
        area_overlaps={("a", "b"): ("J:1x2", 5.0), ("c", "d"): ("J:1x3", 6.0)},
        near_misses=frozenset({("e", "f")}), recorder=recorder or ControlRecorder(),
        teleports=0, not_inserted=1,
    )
    values.update(kw)
    return RunRecord(**values)


def test_summary_has_exactly_the_stable_keys_and_right_numbers(tmp_path) -> None:
    trips = [Trip(f"v{i}", "car", float(i), 50.0 + i, 50.0, 400.0, float(i), 2.0 * i, 0.0)
             for i in range(20)]
    trips.append(Trip("late", "car", 90.0, None, 30.0, 200.0, 99.0, 99.0, 0.0))
    rec = ControlRecorder()
    rec.message("v1", 40)
    rec.message("manager", 20)
    rec.decision("v1", 0.5)
    rec.stopped_for_agreement("v1", "J")
    rec.stopped_for_agreement("v1", "K")
    summary, details = summarise(record(trips, rec))
    assert tuple(summary) == SUMMARY_KEYS
    assert summary["collisions"] == 2  # {a,b} seen by both sources counts once
    assert summary["near_misses"] == 1
    assert summary["mean_time_loss_s"] == pytest.approx(9.5)  # finished vehicles only
    assert summary["p95_time_loss_s"] == pytest.approx(18.05)
    assert summary["mean_waiting_s"] == pytest.approx(19.0)
    assert summary["vehicles"] == 21 and summary["unfinished"] == 2  # one unfinished, one never inserted
    assert summary["throughput_veh_h"] == pytest.approx(20 * 36.0)  # all 20 arrived by t=100
    assert summary["messages_per_vehicle"] == pytest.approx(2 / 21, abs=1e-3)
    assert summary["bytes_per_vehicle"] == pytest.approx(60 / 21, abs=0.1)
    assert summary["stopped_for_agreement"] == 1
    assert summary["real_time_factor"] == 60.0
    assert details["max_time_loss_s"] == 19.0 and details["mean_decision_latency_s"] == 0.5
    out = write_outputs(tmp_path, record(trips, rec))
    assert json.loads((tmp_path / "summary.json").read_text()) == out
    rows = (tmp_path / "vehicles.csv").read_text().splitlines()
    assert len(rows) == 22 and rows[0].startswith("id,")
