"""Zone tracking and the per-step traffic picture, on synthetic vehicle states."""

from __future__ import annotations

from networks import network
from traffic.controllers.base import Traffic
from traffic.geometry import NetworkGeometry
from traffic.occupancy import Kinematics
from traffic.session import VehicleInfo, VehicleState
from traffic.zones import ZoneTracker

KIN = Kinematics(2.6, 4.5, 9.0, 33.3, 5.0, 2.5)


def info(vid: str, route: tuple[str, ...]) -> VehicleInfo:
    return VehicleInfo(vid, route, "car", 0.0, KIN)


def state(vid: str, lane: str, pos: float, speed: float = 10.0, route_index: int = 0) -> VehicleState:
    return VehicleState(vid, lane, pos, speed, 0.0, 0.0, route_index, 180.0)


def test_a_vehicle_enters_crosses_and_leaves_the_zone() -> None:
    geo = NetworkGeometry.from_net_file(network("cross").net_file())
    lane_length = geo.approaches["N2C_0"][1]
    infos = {"v": info("v", ("N2C", "C2S"))}
    zones = ZoneTracker(geo, zone_m=150.0, resolve_via=lambda vid: ())
    link = geo.link(geo.connections[("N2C_0", "C2S")][0])

    ev = zones.update({"v": state("v", "N2C_0", lane_length - 160.0)}, infos)
    assert ev.entered == () and zones.current == {}
    ev = zones.update({"v": state("v", "N2C_0", lane_length - 100.0)}, infos)
    (a,) = ev.entered
    assert (a.junction, a.link, a.inside) == ("C", link, False)
    assert abs(a.distance - 100.0) < 1e-9
    span = geo.spans(link.id)[0]
    assert abs(a.distance_to(span) - (100.0 + span.enter)) < 1e-9
    ev = zones.update({"v": state("v", link.via[0], 3.0, route_index=0)}, infos)
    (a,) = zones.current.values()
    assert ev.entered == () and a.inside and abs(a.position - 3.0) < 1e-9
    ev = zones.update({"v": state("v", "C2S_0", 2.0, route_index=1)}, infos)
    (a,) = zones.current.values()  # its rear is still in the junction
    assert a.inside and abs(a.position - (link.length + 2.0)) < 1e-9
    ev = zones.update({"v": state("v", "C2S_0", 6.0, route_index=1)}, infos)
    assert ev.left == (("v", "C"),) and zones.current == {}


def test_a_lane_change_changes_the_link() -> None:
    geo = NetworkGeometry.from_net_file(network("cross2").net_file())
    infos = {"v": info("v", ("N2C", "C2S"))}
    zones = ZoneTracker(geo, zone_m=150.0, resolve_via=lambda vid: ())
    zones.update({"v": state("v", "N2C_0", 100.0)}, infos)
    ev = zones.update({"v": state("v", "N2C_1", 101.0)}, infos)
    (a,) = ev.relinked
    assert a.link is not None and a.link.from_lane == "N2C_1" and a.link.to_edge == "C2S"
    # a left turn is not possible from the right lane: no link until the vehicle changes lanes
    infos["w"] = info("w", ("N2C", "C2E"))
    zones.update({"v": state("v", "N2C_1", 102.0), "w": state("w", "N2C_0", 90.0)}, infos)
    assert zones.current[("w", "C")].link is None


def test_leader_and_lane_order() -> None:
    geo = NetworkGeometry.from_net_file(network("cross").net_file())
    infos = {v: info(v, ("N2C", "C2S")) for v in "abc"}
    zones = ZoneTracker(geo, zone_m=150.0, resolve_via=lambda vid: ())
    link = geo.link(geo.connections[("N2C_0", "C2S")][0])
    states = {"a": state("a", link.via[0], 1.0), "b": state("b", "N2C_0", 150.0),
              "c": state("c", "N2C_0", 120.0)}
    zones.update(states, infos)
    traffic = Traffic(0.0, states, zones.current)
    order = [a.vehicle for a in traffic.lane_order("C", "N2C_0")]
    assert order == ["a", "b", "c"]  # front first; a is already inside
    assert traffic.leader(zones.current[("c", "C")]).vehicle == "b"
    assert traffic.leader(zones.current[("b", "C")]).vehicle == "a"
    assert traffic.leader(zones.current[("a", "C")]) is None
    # behind a vehicle still approaching: those on its lane further back, nearest first
    assert [f.vehicle for f in traffic.followers(zones.current[("b", "C")])] == ["c"]
    assert traffic.followers(zones.current[("c", "C")]) == []
    assert [a.vehicle for a in traffic.zone("C")] == ["a", "b", "c"]
    assert set(traffic.positions()) == {"a", "b", "c"}
