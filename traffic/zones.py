"""Junction communication zones: which vehicles approach, cross or leave which junction, on which link.

A vehicle is in a junction's zone from the moment its front is within ``zone_m`` of the stop line
of an incoming lane, through the junction, until its rear has left the junction's outgoing lane
start. Each step the tracker reports who entered, who left, and whose link changed (a lane change
on a multi-lane approach); controllers react to those events. On a grid a vehicle can be in two
zones at once (leaving one junction while approaching the next).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from traffic.geometry import ConflictSpan, Link, NetworkGeometry
from traffic.session import VehicleInfo, VehicleState

__all__ = ["Approach", "ZoneEvents", "ZoneTracker"]


@dataclass(frozen=True, slots=True)
class Approach:
    """A vehicle in one junction's zone.

    ``distance`` is from the vehicle's front to the stop line: positive while approaching,
    ``-s`` once the front is ``s`` metres along the link. ``link`` is None while the vehicle's
    lane has no connection to its next edge (it still has to change lanes).
    """

    vehicle: str
    junction: str
    lane: str
    link: Link | None
    distance: float
    speed: float

    @property
    def inside(self) -> bool:
        """Whether the front has passed the stop line."""
        return self.distance <= 0.0

    @property
    def position(self) -> float:
        """Arc length of the front along the link (negative before the stop line)."""
        return -self.distance

    def distance_to(self, span: ConflictSpan) -> float:
        """From the front to where the link enters a conflict area (negative once inside it)."""
        return self.distance + span.enter


@dataclass(frozen=True)
class ZoneEvents:
    entered: tuple[Approach, ...] = ()
    left: tuple[tuple[str, str], ...] = ()
    """(vehicle, junction) pairs."""
    relinked: tuple[Approach, ...] = ()


LinkResolver = Callable[[str], tuple[str, ...]]
"""Vehicle id -> the internal (via) lanes SUMO plans it to take next; used only when ambiguous."""


@dataclass
class ZoneTracker:
    geometry: NetworkGeometry
    zone_m: float
    resolve_via: LinkResolver
    current: dict[tuple[str, str], Approach] = field(default_factory=dict)
    _lane_link: dict[str, tuple[str, Link | None]] = field(default_factory=dict)
    _last_link: dict[tuple[str, str], Link] = field(default_factory=dict)

    def update(
        self, states: Mapping[str, VehicleState], infos: Mapping[str, VehicleInfo]
    ) -> ZoneEvents:
        geo = self.geometry
        now: dict[tuple[str, str], Approach] = {}
        for vid, st in states.items():
            lane = st.lane
            if st.on_internal_lane:
                hit = geo.internal_lanes.get(lane)
                if hit is not None:
                    link = geo.links[hit[0]]
                    self._last_link[(vid, link.junction)] = link
                    now[(vid, link.junction)] = Approach(
                        vid, link.junction, lane, link, -(hit[1] + st.lane_pos), st.speed
                    )
                continue
            for junction in geo.exits.get(lane, ()):
                link = self._last_link.get((vid, junction))
                length = infos[vid].kinematics.length
                if link is not None and link.to_lane == lane and st.lane_pos < length:
                    now[(vid, junction)] = Approach(
                        vid, junction, lane, link, -(link.length + st.lane_pos), st.speed
                    )
            approach = geo.approaches.get(lane)
            if approach is not None:
                junction, lane_length = approach
                distance = lane_length - st.lane_pos
                if distance <= self.zone_m:
                    link = self._link_of(vid, lane, st, infos[vid])
                    now[(vid, junction)] = Approach(vid, junction, lane, link, distance, st.speed)
        previous = self.current
        entered = tuple(a for key, a in now.items() if key not in previous)
        left = tuple(key for key in previous if key not in now)
        relinked = tuple(
            a for key, a in now.items()
            if key in previous and previous[key].link is not a.link
        )
        for key in left:
            self._last_link.pop(key, None)
        for vid in [v for v in self._lane_link if v not in states]:
            del self._lane_link[vid]
        self.current = now
        return ZoneEvents(entered, left, relinked)

    def _link_of(self, vid: str, lane: str, st: VehicleState, info: VehicleInfo) -> Link | None:
        cached = self._lane_link.get(vid)
        if cached is not None and cached[0] == lane:
            return cached[1]
        route = info.route
        index = st.route_index
        link: Link | None = None
        if index + 1 < len(route):
            ids = self.geometry.connections.get((lane, route[index + 1]), ())
            if len(ids) == 1:
                link = self.geometry.links[ids[0]]
            elif ids:
                via = set(self.resolve_via(vid))
                link = next(
                    (self.geometry.links[i] for i in ids if self.geometry.links[i].via[0] in via),
                    self.geometry.links[ids[0]],
                )
        self._lane_link[vid] = (lane, link)
        return link
