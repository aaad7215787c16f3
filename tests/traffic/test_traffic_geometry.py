"""Junction geometry derived from nets: links, paths, conflict areas, against SUMO and analysis."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sumolib
from scipy.spatial import cKDTree

from networks import NETWORKS, network
from traffic.geometry import ConflictKind, NetworkGeometry, _distances, _near


def skewed_crossing(
    path: Path, angle_deg: float, radius: float = 6.0, arm: float = 100.0, shift: float = 0.0
) -> Path:
    """Write a net of two straight roads crossing at ``angle_deg`` in a junction of ``radius``.

    Written by hand (no netconvert), so the conflict area is known in closed form: along each
    link's centre line, within ``w / sin(angle)`` of the junction centre. ``shift`` moves the
    internal lane of road b sideways by that many metres (a net whose foes never meet).
    """
    th = math.radians(angle_deg)
    ux, uy = math.cos(th), math.sin(th)

    def pt(x: float, y: float) -> str:
        return f"{x:.3f},{y:.3f}"

    r, L = radius, arm
    lanes = {
        "a_in": ((-L, 0.0), (-r, 0.0)),
        "a_out": ((r, 0.0), (L, 0.0)),
        "b_in": ((-L * ux, -L * uy), (-r * ux, -r * uy)),
        "b_out": ((r * ux, r * uy), (L * ux, L * uy)),
    }
    ends = {"a_in": ("A0", "C"), "a_out": ("C", "A1"), "b_in": ("B0", "C"), "b_out": ("C", "B1")}
    xml = ['<?xml version="1.0" encoding="UTF-8"?>', '<net version="1.20">']
    xml.append(f'  <location netOffset="0.00,0.00" convBoundary="{-L},{-L},{L},{L}" '
               f'origBoundary="{-L},{-L},{L},{L}" projParameter="!"/>')
    internal = {":C_0": ("a_in", "a_out"), ":C_1": ("b_in", "b_out")}
    for edge, (src, dst) in internal.items():
        start, end = lanes[src][1], lanes[dst][0]
        if edge == ":C_1":
            start, end = (start[0] + shift, start[1]), (end[0] + shift, end[1])
        xml.append(f'  <edge id="{edge}" function="internal"><lane id="{edge}_0" index="0" '
                   f'speed="13.89" length="{2 * r:.2f}" shape="{pt(*start)} {pt(*end)}"/></edge>')
    for edge, (p, q) in lanes.items():
        a, b = ends[edge]
        length = math.dist(p, q)
        xml.append(f'  <edge id="{edge}" from="{a}" to="{b}" priority="1"><lane id="{edge}_0" '
                   f'index="0" speed="13.89" length="{length:.2f}" shape="{pt(*p)} {pt(*q)}"/></edge>')
    xml.append('  <junction id="C" type="priority" x="0.00" y="0.00" incLanes="a_in_0 b_in_0" '
               f'intLanes=":C_0_0 :C_1_0" shape="{pt(-r, -r)} {pt(r, -r)} {pt(r, r)} {pt(-r, r)}">')
    xml.append('    <request index="0" response="00" foes="10" cont="0"/>')
    xml.append('    <request index="1" response="01" foes="01" cont="0"/>')
    xml.append("  </junction>")
    for node, (x, y) in {"A0": (-L, 0), "A1": (L, 0), "B0": (-L * ux, -L * uy),
                         "B1": (L * ux, L * uy)}.items():
        inc = {"A1": "a_out_0", "B1": "b_out_0"}.get(node, "")
        xml.append(f'  <junction id="{node}" type="dead_end" x="{x:.3f}" y="{y:.3f}" '
                   f'incLanes="{inc}" intLanes="" shape="{pt(x, y)}"/>')
    for edge, (src, dst) in internal.items():
        xml.append(f'  <connection from="{src}" to="{dst}" fromLane="0" toLane="0" '
                   f'via="{edge}_0" dir="s" state="M"/>')
        xml.append(f'  <connection from="{edge}" to="{dst}" fromLane="0" toLane="0" dir="s" state="M"/>')
    xml.append("</net>")
    path.write_text("\n".join(xml) + "\n")
    return path


@pytest.mark.parametrize("angle", [90.0, 60.0, 35.0])
def test_crossing_area_matches_closed_form(tmp_path: Path, angle: float) -> None:
    width, radius, resolution = 2.0, 6.0, 0.05
    net = skewed_crossing(tmp_path / "x.net.xml", angle, radius)
    geo = NetworkGeometry.from_net_file(net, conflict_width=width, resolution=resolution)
    junction = geo.junctions["C"]
    assert [link.via for link in junction.links] == [(":C_0_0",), (":C_1_0",)]
    (area,) = junction.areas
    assert area.kind is ConflictKind.CROSSING and area.sumo_foes
    half = width / math.sin(math.radians(angle))
    for span in area.spans:
        assert span.enter == pytest.approx(radius - half, abs=2 * resolution)
        assert span.exit == pytest.approx(radius + half, abs=2 * resolution)
    assert area.centre == pytest.approx((0.0, 0.0), abs=0.1)


def test_near_is_the_distance_to_every_segment_below_the_width() -> None:
    """The sample tree only decides what the segments would: random polylines with segments
    longer than the width put many points in the band where the nearest sample is not enough."""
    rng = np.random.default_rng(3)
    unsure = 0
    for _ in range(60):
        polyline = np.cumsum(rng.normal(scale=2.0, size=(int(rng.integers(2, 30)), 2)), axis=0)
        points = rng.uniform(polyline.min(axis=0) - 3.0, polyline.max(axis=0) + 3.0, size=(300, 2))
        exact = _distances(points, polyline) < 1.5
        assert (_near(points, polyline, 1.5) == exact).all()
        unsure += int((exact & (cKDTree(polyline).query(points)[0] >= 1.5)).sum())
    assert unsure > 100          # near the polyline but not near any sample: the band was tested


def test_parallel_roads_do_not_conflict(tmp_path: Path) -> None:
    near = skewed_crossing(tmp_path / "near.net.xml", 90.0, shift=5.0)
    assert NetworkGeometry.from_net_file(near).junctions["C"].areas
    # road b's path 7 m beside the end of road a's: no conflict, whatever SUMO's foe matrix says
    far = skewed_crossing(tmp_path / "far.net.xml", 90.0, shift=13.0)
    assert NetworkGeometry.from_net_file(far).junctions["C"].areas == ()


def test_cross_links_paths_and_areas() -> None:
    geo = NetworkGeometry.from_net_file(network("cross").net_file())
    assert list(geo.junctions) == ["C"]
    junction = geo.junctions["C"]
    assert len(junction.links) == 12  # 4 approaches x (right, straight, left); no U-turns
    left = next(l for l in junction.links if l.from_lane == "N2C_0" and l.to_lane == "C2E_0")
    assert left.direction == "l" and len(left.via) == 2  # waits at an internal junction
    assert left.via_offsets[0] == 0.0 and left.via_offsets[1] > 0.0
    lane_lengths = sum(sumolib.net.readNet(str(geo.path), withInternal=True).getLane(v).getLength()
                       for v in left.via)
    assert left.length == pytest.approx(lane_lengths)
    # the two straight movements N-S and E-W cross once, in the middle of both
    ns = geo.connections[("N2C_0", "C2S")][0]
    ew = geo.connections[("E2C_0", "C2W")][0]
    (crossing,) = [a for a in junction.areas if set(a.links) == {ns, ew}]
    for span in crossing.spans:
        link = geo.link(span.link)
        assert 0.0 < span.enter < link.length / 2 < span.exit < link.length
    # a right turn merges with the straight movement that ends on the same lane
    right = geo.connections[("N2C_0", "C2W")][0]
    (merge,) = [a for a in junction.areas if set(a.links) == {right, ew}]
    assert merge.kind is ConflictKind.MERGING
    assert merge.span_on(right).exit == pytest.approx(geo.link(right).length)
    # every span lies on its link, sorted by entry
    for link in junction.links:
        spans = junction.spans(link.id)
        assert all(0.0 <= s.enter < s.exit <= link.length + 1e-9 for s in spans)
        assert [s.enter for s in spans] == sorted(s.enter for s in spans)


@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_geometric_conflicts_agree_with_sumo_foes(name: str) -> None:
    """Every geometric conflict is a SUMO foe pair; SUMO's extra foes never share a lane."""
    path = network(name).net_file()
    geo = NetworkGeometry.from_net_file(path)
    net = sumolib.net.readNet(str(path), withInternal=True)
    assert set(geo.junctions) == set(network(name).signalised)
    for junction in geo.junctions.values():
        node = net.getNode(junction.id)
        assert junction.areas
        assert all(area.sumo_foes for area in junction.areas)
        found = {frozenset(area.links) for area in junction.areas}
        for a in junction.links:
            for b in junction.links:
                if a.index < b.index and node.areFoes(a.index, b.index) and frozenset((a.id, b.id)) not in found:
                    assert a.to_lane != b.to_lane and a.from_lane != b.from_lane
                    assert a.to_edge == b.to_edge  # e.g. two turns into different lanes of one road


def test_lookups_for_a_running_simulation() -> None:
    geo = NetworkGeometry.from_net_file(network("grid").net_file())
    assert set(geo.junctions) == {"A", "B", "C", "D"}
    # the street A->B leaves A and approaches B
    assert geo.exits["A2B_0"] == ("A",)
    assert geo.approaches["A2B_0"][0] == "B"
    link_id, offset = geo.internal_lanes[geo.link(geo.connections[("A2B_0", "B2Be")][0]).via[0]]
    assert offset == 0.0 and geo.link(link_id).junction == "B"


def test_missing_net_file_is_named(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="nothing.net.xml"):
        NetworkGeometry.from_net_file(tmp_path / "nothing.net.xml")


def test_net_without_internal_lanes_is_refused(tmp_path: Path) -> None:
    text = skewed_crossing(tmp_path / "x.net.xml", 90.0).read_text()
    lines = [line for line in text.splitlines()
             if 'function="internal"' not in line and "via=" not in line and 'from=":C' not in line]
    bare = tmp_path / "bare.net.xml"
    bare.write_text("\n".join(lines).replace(' intLanes=":C_0_0 :C_1_0"', ' intLanes=""'))
    with pytest.raises(ValueError, match="no internal lanes"):
        NetworkGeometry.from_net_file(bare)


def test_unreadable_net_is_named(tmp_path: Path) -> None:
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge")
    with pytest.raises(ValueError, match="broken.net.xml"):
        NetworkGeometry.from_net_file(broken)
