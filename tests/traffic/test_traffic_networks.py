"""The bundled networks: complete, loadable, with internal lanes and foe matrices, and up to date."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
import sumolib

from networks import NETWORKS, Variant, network
from networks.regenerate import canonical, netconvert_available, stale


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
