"""The bundled networks: complete, loadable, with internal lanes and foe matrices, and up to date."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
import sumolib

from networks import NETWORKS, Variant, network
from networks.regenerate import canonical, netconvert_available, stale
from traffic.geometry import NetworkGeometry
from traffic.scenario import load_scenario


@pytest.mark.parametrize("name", sorted(NETWORKS))
@pytest.mark.parametrize("variant", list(Variant))
def test_net_has_internal_lanes_and_foe_matrix(name: str, variant: Variant) -> None:
    spec = network(name)
    root = ET.parse(spec.net_file(variant)).getroot()
    internal = [e for e in root.iter("edge") if e.get("function") == "internal"]
    assert internal, "no internal lanes: junction collisions could not be detected"
    for node_id in spec.signalised:
        junction = root.find(f"junction[@id='{node_id}']")
        assert junction is not None
        requests = junction.findall("request")
        assert len(requests) == len(junction.get("intLanes").split())
        assert any("1" in r.get("foes") for r in requests)
        expected = "priority" if variant is Variant.PRIORITY else "traffic_light"
        assert junction.get("type") == expected
    tls = {t.get("type") for t in root.iter("tlLogic")}
    assert tls == {
        Variant.PRIORITY: set(),
        Variant.TLS_STATIC: {"static"},
        Variant.TLS_ACTUATED: {"actuated"},
    }[variant]


@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_default_demand_uses_routes_of_the_net(name: str) -> None:
    spec = network(name)
    net = sumolib.net.readNet(str(spec.net_file()))
    routes = {r.get("id"): r.get("edges").split() for r in ET.parse(spec.routes_file).iter("route")}
    flows = list(ET.parse(spec.routes_file).iter("flow"))
    assert flows and {f.get("route") for f in flows} == set(routes)
    for edges in routes.values():
        for a, b in zip(edges, edges[1:]):
            assert net.getEdge(b) in net.getEdge(a).getOutgoing(), (name, a, b)


def test_unknown_network_names_the_bundled_ones() -> None:
    with pytest.raises(KeyError, match="cross2"):
        network("nope")


def test_canonical_form_ignores_the_generated_header(tmp_path) -> None:
    source = network("tee").net_file()
    copy = tmp_path / "copy.net.xml"
    copy.write_text(source.read_text().replace("generated on", "made at"))
    assert canonical(copy) == canonical(source)
    copy.write_text(source.read_text().replace('speed="13.89"', 'speed="13.88"', 1))
    assert canonical(copy) != canonical(source)


@pytest.mark.skipif(
    not netconvert_available(),
    reason="netconvert is not installed (pip install '.[dev]' brings it with eclipse-sumo)",
)
@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_committed_nets_match_their_sources(name: str, tmp_path) -> None:
    spec = network(name)
    out_of_date = [v.value for v in Variant if stale(spec, v, tmp_path)]
    assert not out_of_date, f"{name}: run python -m networks.regenerate ({out_of_date})"


@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_vehicles_enter_every_zone_on_the_road(name: str) -> None:
    """Every approach lane is longer than the bundled scenario's zone, so a vehicle is inserted
    outside the zone of the junction it approaches and enters it driving, feeder arms included."""
    geometry = NetworkGeometry.from_net_file(network(name).net_file())
    zone_m = load_scenario(name).zone_m
    assert geometry.approaches
    for lane, (_junction, length) in geometry.approaches.items():
        assert length > zone_m, (name, lane, length)


CITY_ARTERIALS = {"2", "3", "B", "C"}
"""Rows 2 and 3 (W-E) and columns B and C (S-N) of the city grid."""


def _city_street(edge: str) -> str:
    """The row (W-E) or column (S-N) an edge of the city net lies on, e.g. ``A2-B2`` -> ``2``,
    ``C4-C4n`` -> ``C`` (a dead end is named for its junction and side: ``n e s w``)."""
    a, b = edge.split("-")
    side = (a[2:] + b[2:])
    if side:
        return a[1] if side in "we" else a[0]
    return a[1] if a[1] == b[1] else a[0]


def test_city_is_a_4x4_grid_of_two_lane_arterials_and_one_lane_side_streets() -> None:
    spec = network("city")
    geometry = NetworkGeometry.from_net_file(spec.net_file())
    assert set(geometry.junctions) == set(spec.signalised) and len(spec.signalised) == 16
    for junction in geometry.junctions.values():
        moves: dict[str, set[str]] = {}
        for link in junction.links:
            moves.setdefault(link.from_lane, set()).add(link.direction)
        edges = {lane.rsplit("_", 1)[0] for lane in moves}
        assert len(edges) == 4, junction.id                   # four arms, each with turns
        for edge in edges:
            if _city_street(edge) in CITY_ARTERIALS:          # right lane right/straight, left lane straight/left
                assert (moves[f"{edge}_0"], moves[f"{edge}_1"]) == ({"r", "s"}, {"s", "l"}), edge
            else:
                assert f"{edge}_1" not in moves and moves[f"{edge}_0"] == {"r", "s", "l"}, edge


def test_city_demand_crosses_several_junctions_in_a_row() -> None:
    spec = network("city")
    net = sumolib.net.readNet(str(spec.net_file()))
    root = ET.parse(spec.routes_file).getroot()
    routes = {r.get("id"): r.get("edges").split() for r in root.iter("route")}
    flows = list(root.iter("flow"))
    assert sum(float(f.get("vehsPerHour")) for f in flows) >= 3000.0

    def turns(edges: list[str]) -> list[str]:
        return [net.getEdge(a).getConnections(net.getEdge(b))[0].getDirection()
                for a, b in zip(edges, edges[1:])]

    through = {_city_street(edges[0]) for edges in routes.values()
               if len(edges) == 5 and set(turns(edges)) == {"s"}}
    assert through == {"1", "2", "3", "4", "A", "B", "C", "D"}   # every street end to end
    for street in CITY_ARTERIALS:                                 # in both directions
        assert sum(1 for edges in routes.values() if len(edges) == 5 and set(turns(edges)) == {"s"}
                   and _city_street(edges[0]) == street) == 2
    turning = [turns(edges) for edges in routes.values() if set(turns(edges)) != {"s"}]
    assert any("l" in t for t in turning) and any("r" in t for t in turning)
    assert all(len(t) >= 4 for t in turning)                     # one turn per junction crossed: 4 or more
