"""Junction geometry read from a SUMO net: links, their paths, and the conflict areas between them.

Nothing here is tabulated by hand. For every junction whose ``<request>`` foe matrix has a foe,
each link (one connection from an incoming lane to an outgoing lane) gets its path through the
junction: the chain of internal lanes SUMO drives it on (a left turn that waits at an internal
junction has two), concatenated into one polyline whose arc length ``s`` starts at the stop line.
Two links of different incoming lanes *conflict* where their paths come closer than one vehicle
width: the paths cross (a crossing area) or run into the same outgoing lane (a merging area). The
area is described on each link by the arc-length interval ``[enter, exit]`` its centre line spends
within that distance of the other link's centre line: a vehicle occupies the area from the moment
its front reaches ``enter`` until its rear leaves ``exit``.

Links from the same incoming lane are not in conflict (their vehicles are ordered by car
following before they diverge), and SUMO's own foe matrix is kept beside each area so the two can
be compared.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path

import numpy as np
import sumolib
from scipy.spatial import cKDTree

__all__ = [
    "ConflictArea",
    "ConflictKind",
    "ConflictSpan",
    "JunctionGeometry",
    "Link",
    "NetworkGeometry",
    "precedence",
]

Point = tuple[float, float]


class ConflictKind(StrEnum):
    CROSSING = "crossing"
    MERGING = "merging"


@dataclass(frozen=True)
class Link:
    """One movement through a junction, from the stop line of ``from_lane`` to ``to_lane``.

    ``index`` is the link's row in the junction's ``<request>`` foe matrix; ``via`` the internal
    lanes in driving order and ``via_offsets`` the arc length at which each starts, so a vehicle on
    ``via[k]`` at lane position ``p`` is at ``s = via_offsets[k] + p`` along the link.
    """

    id: str
    junction: str
    index: int
    from_lane: str
    to_lane: str
    via: tuple[str, ...]
    via_offsets: tuple[float, ...]
    length: float
    speed_limit: float
    direction: str
    shape: tuple[Point, ...]
    priority: int = 0
    """The road priority of the approach edge (netconvert's ``priority``): the first key of the
    right of way that vehicles fall back on without communication (:func:`precedence`)."""

    @property
    def from_edge(self) -> str:
        return self.from_lane.rsplit("_", 1)[0]

    @property
    def to_edge(self) -> str:
        return self.to_lane.rsplit("_", 1)[0]


@dataclass(frozen=True)
class ConflictSpan:
    """Where one link passes through one conflict area: arc lengths from the link's stop line."""

    area: str
    link: str
    other_link: str
    kind: ConflictKind
    enter: float
    exit: float


@dataclass(frozen=True)
class ConflictArea:
    """A place two links of a junction share; ``spans`` gives it on each of the two links."""

    id: str
    junction: str
    kind: ConflictKind
    links: tuple[str, str]
    spans: tuple[ConflictSpan, ConflictSpan]
    sumo_foes: bool
    """Whether SUMO's foe matrix also marks the two links as foes."""
    centre: Point

    def span_on(self, link_id: str) -> ConflictSpan:
        return self.spans[0] if self.spans[0].link == link_id else self.spans[1]


@dataclass(frozen=True)
class JunctionGeometry:
    """A junction with foes: its links and the conflict areas between them."""

    id: str
    position: Point
    links: tuple[Link, ...]
    areas: tuple[ConflictArea, ...]
    spans_by_link: Mapping[str, tuple[ConflictSpan, ...]] = field(repr=False)
    """Every link's spans, sorted by where the link enters them."""
    incoming_lanes: tuple[str, ...]

    def spans(self, link_id: str) -> tuple[ConflictSpan, ...]:
        return self.spans_by_link.get(link_id, ())

    def links_between(self, from_lane: str, to_edge: str) -> tuple[Link, ...]:
        return tuple(
            link for link in self.links if link.from_lane == from_lane and link.to_edge == to_edge
        )


@dataclass(frozen=True)
class NetworkGeometry:
    """All coordinated junctions of one net, with the look-ups a running simulation needs."""

    path: Path
    junctions: Mapping[str, JunctionGeometry]
    links: Mapping[str, Link] = field(repr=False)
    internal_lanes: Mapping[str, tuple[str, float]] = field(repr=False)
    """Internal lane id -> (link id, arc length at which the lane starts on the link)."""
    approaches: Mapping[str, tuple[str, float]] = field(repr=False)
    """Incoming normal lane of a coordinated junction -> (junction id, lane length)."""
    exits: Mapping[str, tuple[str, ...]] = field(repr=False)
    """Outgoing normal lane -> the coordinated junctions it leaves."""
    lane_speeds: Mapping[str, float] = field(repr=False)
    connections: Mapping[tuple[str, str], tuple[str, ...]] = field(repr=False)
    """(incoming lane, next edge) -> ids of the links that make that move."""
    areas: Mapping[str, ConflictArea] = field(default_factory=dict, repr=False)
    """Conflict area id -> the area, over every junction."""

    @classmethod
    def from_net_file(
        cls, path: str | Path, *, conflict_width: float = 2.0, resolution: float = 0.1
    ) -> NetworkGeometry:
        """Read ``path`` and derive every junction's links and conflict areas.

        ``conflict_width``: two centre lines closer than this are in conflict; 2.0 m is a 1.8 m
        passenger car plus a margin, small enough that parallel lanes (3.2 m apart) do not
        conflict. ``resolution``: sampling step along the paths, in metres.
        """
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such net file")
        try:
            net = sumolib.net.readNet(str(path), withInternal=True)
        except Exception as err:  # sumolib raises whatever its XML parser raises
            raise ValueError(f"{path}: not a readable SUMO net ({err})") from None
        lane_speeds = {
            lane.getID(): lane.getSpeed() for edge in net.getEdges() for lane in edge.getLanes()
        }
        junctions: dict[str, JunctionGeometry] = {}
        for node in sorted(net.getNodes(), key=lambda n: n.getID()):
            if node.getType() in ("internal", "dead_end") or not node.hasFoes():
                continue
            junction = _junction(net, node, conflict_width, resolution)
            if not junction.links:
                raise ValueError(
                    f"{path}: junction {node.getID()!r} has foes but no internal lanes; "
                    "build the net with internal links (netconvert's default, not "
                    "--no-internal-links): without them there are no paths through junctions "
                    "and SUMO cannot detect junction collisions"
                )
            junctions[node.getID()] = junction
        links = {link.id: link for j in junctions.values() for link in j.links}
        internal = {
            lane: (link.id, offset)
            for link in links.values()
            for lane, offset in zip(link.via, link.via_offsets, strict=True)
        }
        approaches = {
            lane: (j.id, net.getLane(lane).getLength())
            for j in junctions.values()
            for lane in j.incoming_lanes
        }
        exit_map: dict[str, list[str]] = {}
        for link in links.values():
            if link.junction not in exit_map.get(link.to_lane, []):
                exit_map.setdefault(link.to_lane, []).append(link.junction)
        connections: dict[tuple[str, str], list[str]] = {}
        for link in links.values():
            connections.setdefault((link.from_lane, link.to_edge), []).append(link.id)
        return cls(
            path=path,
            junctions=junctions,
            links=links,
            internal_lanes=internal,
            approaches=approaches,
            exits={lane: tuple(js) for lane, js in exit_map.items()},
            lane_speeds=lane_speeds,
            connections={key: tuple(ids) for key, ids in connections.items()},
            areas={area.id: area for j in junctions.values() for area in j.areas},
        )

    def link(self, link_id: str) -> Link:
        return self.links[link_id]

    def spans(self, link_id: str) -> tuple[ConflictSpan, ...]:
        return self.junctions[self.links[link_id].junction].spans(link_id)


#: Straight before right before left turns before U-turns (SUMO's direction codes; ``R`` and
#: ``L`` are partial turns), as the rules of the road order movements of one priority.
_TURN_ORDER = {"s": 0, "r": 1, "R": 1, "l": 2, "L": 2, "t": 3}


def precedence(link: Link) -> tuple[int, int, int]:
    """The fixed right of way between links, lower first: higher road priority, then straight
    before turning, then SUMO's link index.

    A total order, so it has no cycles: among vehicles that wait for each other by it, the first
    may always go, which is what lets traffic flow when vehicles cannot negotiate (the fallback of
    :mod:`traffic.perception`). On a priority junction it agrees with the road priority of the
    net; it is used only between vehicles that cannot hear each other."""
    return (-link.priority, _TURN_ORDER.get(link.direction, 4), link.index)


def _junction(
    net: sumolib.net.Net, node: sumolib.net.node.Node, width: float, resolution: float
) -> JunctionGeometry:
    links: list[Link] = []
    for edge in node.getIncoming():
        if edge.getFunction() == "internal":
            continue
        for lane in edge.getLanes():
            for conn in lane.getOutgoing():
                if conn.getViaLaneID() == "" or conn.getViaLaneID() is None:
                    continue  # no internal lane: nothing to drive on inside the junction
                links.append(_link(net, node, conn))
    links.sort(key=lambda link: link.index)
    areas: list[ConflictArea] = []
    samples = {link.id: _sample(link.shape, resolution) for link in links}
    for i, a in enumerate(links):
        for b in links[i + 1 :]:
            if a.from_lane == b.from_lane:
                continue
            area = _conflict(node, a, b, samples[a.id], samples[b.id], width, resolution)
            if area is not None:
                areas.append(area)
    spans: dict[str, list[ConflictSpan]] = {link.id: [] for link in links}
    for area in areas:
        for span in area.spans:
            spans[span.link].append(span)
    incoming = tuple(
        sorted({link.from_lane for link in links})
    )
    return JunctionGeometry(
        id=node.getID(),
        position=tuple(float(c) for c in node.getCoord()),  # type: ignore[arg-type]
        links=tuple(links),
        areas=tuple(areas),
        spans_by_link={
            k: tuple(sorted(v, key=lambda s: (s.enter, s.area))) for k, v in spans.items()
        },
        incoming_lanes=incoming,
    )


def _link(net: sumolib.net.Net, node: sumolib.net.node.Node, conn) -> Link:
    via: list[str] = []
    offsets: list[float] = []
    shape: list[Point] = []
    length = 0.0
    speed = float("inf")
    current = conn
    while current is not None and current.getViaLaneID():
        lane = net.getLane(current.getViaLaneID())
        via.append(lane.getID())
        offsets.append(length)
        points = [(float(x), float(y)) for x, y in lane.getShape()]
        shape.extend(points if not shape else points[1:])
        length += lane.getLength()
        speed = min(speed, lane.getSpeed())
        current = next(
            (c for c in lane.getOutgoing() if c.getToLane() is conn.getToLane()), None
        )
    index = node.getLinkIndex(conn)
    return Link(
        id=f"{node.getID()}:{index}",
        junction=node.getID(),
        index=index,
        from_lane=conn.getFromLane().getID(),
        to_lane=conn.getToLane().getID(),
        via=tuple(via),
        via_offsets=tuple(offsets),
        length=length,
        speed_limit=speed,
        direction=conn.getDirection(),
        shape=tuple(shape),
        priority=int(conn.getFrom().getPriority()),
    )


def _sample(shape: Iterable[Point], step: float) -> tuple[np.ndarray, np.ndarray]:
    """Points every ``step`` metres along a polyline, and their arc length.

    The arc length is scaled to the lengths SUMO reports for the lanes (which may differ a little
    from the drawn shape), so sample ``s`` values are the positions vehicles report.
    """
    pts = np.asarray(list(shape), dtype=float)
    seg = np.diff(pts, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    s = np.linspace(0.0, cum[-1], max(2, int(np.ceil(cum[-1] / step)) + 1))
    xy = np.column_stack([np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])])
    return xy, s


def _distances(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Distance from every point to the polyline through ``polyline``'s sample points."""
    a = polyline[:-1]
    d = polyline[1:] - a
    dd = np.einsum("ij,ij->i", d, d)
    dd[dd == 0.0] = 1e-12
    rel = points[:, None, :] - a[None, :, :]
    t = np.clip(np.einsum("kij,ij->ki", rel, d) / dd, 0.0, 1.0)
    nearest = a[None, :, :] + t[:, :, None] * d[None, :, :]
    return np.sqrt(((points[:, None, :] - nearest) ** 2).sum(axis=2)).min(axis=1)


def _near(points: np.ndarray, polyline: np.ndarray, width: float) -> np.ndarray:
    """Which points are closer than ``width`` to the polyline through ``polyline``'s samples.

    The same as ``_distances(points, polyline) < width``, measured against every segment only
    where the nearest sample leaves it open: a point's distance to the polyline is at most its
    distance to the nearest sample and at least that less half the longest segment. (Measuring
    every point against every segment made the 16 junctions of ``city`` take 11 s to read.)
    """
    to_sample, _ = cKDTree(polyline).query(points)
    half = 0.5 * float(np.hypot(*np.diff(polyline, axis=0).T).max())
    near = to_sample < width
    unsure = ~near & (to_sample - half < width)
    if unsure.any():
        near[unsure] = _distances(points[unsure], polyline) < width
    return near


def _conflict(
    node: sumolib.net.node.Node,
    a: Link,
    b: Link,
    sa: tuple[np.ndarray, np.ndarray],
    sb: tuple[np.ndarray, np.ndarray],
    width: float,
    resolution: float,
) -> ConflictArea | None:
    (xy_a, s_a), (xy_b, s_b) = sa, sb
    near_a = _near(xy_a, xy_b, width)
    near_b = _near(xy_b, xy_a, width)
    if not near_a.any() or not near_b.any():
        return None
    kind = ConflictKind.MERGING if a.to_lane == b.to_lane else ConflictKind.CROSSING
    area_id = f"{node.getID()}:{a.index}x{b.index}"

    def span(link: Link, other: Link, s: np.ndarray, near: np.ndarray) -> ConflictSpan:
        idx = np.flatnonzero(near)
        scale = link.length / s[-1] if s[-1] > 0 else 1.0
        enter = max(0.0, (s[idx[0]] - resolution) * scale)
        leave = min(link.length, (s[idx[-1]] + resolution) * scale)
        return ConflictSpan(area_id, link.id, other.id, kind, float(enter), float(leave))

    centre = xy_a[np.flatnonzero(near_a)].mean(axis=0)
    return ConflictArea(
        id=area_id,
        junction=node.getID(),
        kind=kind,
        links=(a.id, b.id),
        spans=(span(a, b, s_a, near_a), span(b, a, s_b, near_b)),
        sumo_foes=node.areFoes(a.index, b.index) or node.areFoes(b.index, a.index),
        centre=(float(centre[0]), float(centre[1])),
    )
