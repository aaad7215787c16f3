"""On-board perception, and the right of way a vehicle owes the vehicles it sees but cannot hear.

Hearing nobody cannot be told apart from being deaf (docs/design.md, "Perception"): a vehicle whose radio hears
nothing sees a team of one, and weak agreement among a team of one is no evidence that the
junction is free. Real connected vehicles cross-check V2X with their own sensors, and so do ours:
every vehicle *sees* the vehicles of its junction within ``perception.range_m`` of it (position,
speed, link, read from SUMO; SUMO also gives their physical limits, which a real system would
bound by vehicle class). A seen vehicle that the negotiation does not cover (it is not in the
vehicle's PROViDE team, and was not when the vehicle took its right) must not be able to meet it
in a conflict area. For every such vehicle ``X`` and every area ``X`` may share with the vehicle's
link, one of two things must hold (:func:`objection` returns the first ``X`` for which neither
does):

1. ``X`` cannot reach the area before the vehicle has left it plus a safety gap: its earliest
   possible arrival (full acceleration from its state, :func:`earliest_arrival`) is later; or
2. the vehicle comes before ``X`` in the fixed right of way (:func:`queue_rank`: by
   :func:`traffic.geometry.precedence` — road priority, then straight before turning, then link
   index — of the link of the first vehicle of its lane) and ``X`` can still stop before its line
   (:func:`can_stop`), so ``X`` yields by the same rule.

A vehicle takes a right only when nothing objects, and gives a held right up while it can still
stop as soon as something does (the controllers check every step). Why this is safe, for two
vehicles ``A`` (first in the right of way) and ``B`` that see each other and do not hear each
other: both evaluate the same rule on the same state. If ``B`` can stop, ``A`` may go by (2) and
``B``, if (1) fails for it, yields; if ``B`` cannot stop, ``A`` holds or takes its right only by
(1), and otherwise stops. Earliest arrivals never move earlier as time passes, so a right taken by
(1) stays safe whatever the other vehicle does later. Vehicles that do not see each other yet
settle it when they come into range, which is early enough when at most one of them can no
longer stop by then: the range must exceed twice the stopping distance plus the junction's size
(:func:`required_range`). With no radio at all the rule alone decides, and since the right of way
orders the queue heads totally, the first of the waiting heads may always go: traffic is slow,
but it flows and nobody crosses blind. Both vehicles must rank alike; here they read the same
state from SUMO in the same step.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from traffic.geometry import JunctionGeometry, Link, NetworkGeometry, precedence
from traffic.occupancy import Kinematics, stopping_speed
from traffic.session import VehicleState
from traffic.zones import Approach

__all__ = ["Rank", "Seen", "Sensors", "View", "can_stop", "earliest_arrival", "objection", "queue_rank",
           "required_range"]

#: Speed factor and deceleration :func:`required_range` assumes of the fastest, worst-braking
#: vehicle (SUMO's passenger cars: speed factor below 1.3 in all but 0.1 % of draws, comfortable
#: deceleration 4.5 m/s^2; 3.0 leaves room for heavier vehicles).
RANGE_SPEED_FACTOR = 1.3
RANGE_DECEL = 3.0


@dataclass(frozen=True, slots=True)
class Seen:
    """One vehicle a vehicle sees at its junction."""

    approach: Approach
    kinematics: Kinematics
    links: tuple[Link, ...]
    """The links it may take: its own, or, while it still has to change lanes, every link of its
    move through the junction."""
    lane_speed: float
    """The speed limit of the lane it is on."""
    rank: Rank
    """Its place in the fixed right of way (:func:`queue_rank`)."""

    @property
    def vehicle(self) -> str:
        return self.approach.vehicle


Rank = tuple[int, int, int]


def queue_rank(head_links: tuple[Link, ...]) -> Rank:
    """A vehicle's place in the fixed right of way: that of the link of the first vehicle of its
    lane still before the line (the vehicle itself, if it is first, or inside), the first of that
    vehicle's possible links while it still has to change lanes.

    A vehicle cannot pass the one ahead of it on its lane, so a queue waits for its head; ranking
    a queue by its head keeps the waits acyclic (precedence alone need not: a straight-on vehicle
    that precedes a left turner across the junction may be stuck behind a left turner that the
    first waits for), and the first of the waiting queue heads may always go. Vehicles of one
    lane share a rank but never contest an area, since conflict areas lie between lanes."""
    return min(precedence(link) for link in head_links)


def can_stop(approach: Approach, kin: Kinematics, step: float) -> bool:
    """Whether the vehicle can still stop before its stop line: one step of reaction, then its
    comfortable deceleration (the same test for a vehicle's view of itself and of others)."""
    return not approach.inside and approach.speed <= stopping_speed(approach.distance, kin, step, 0.0) + 1e-9


def earliest_arrival(seen: Seen, link: Link, enter: float, exit_: float) -> float | None:
    """Seconds until the front of ``seen`` can be at arc length ``enter`` of ``link`` at the
    earliest (0 while it is between ``enter`` and ``exit_``), or None once its rear is past
    ``exit_``: full acceleration from its speed up to the fastest it drives there."""
    a, kin = seen.approach, seen.kinematics
    if a.position - kin.length > exit_:
        return None
    d = a.distance + enter
    if d <= 0.0:
        return 0.0
    v0 = max(a.speed, 0.0)
    cap = max(v0, kin.limit(max(seen.lane_speed, link.speed_limit)))
    if cap <= 0.0:
        return math.inf
    ramp = (cap * cap - v0 * v0) / (2.0 * kin.accel)
    if d <= ramp:
        return (math.sqrt(v0 * v0 + 2.0 * kin.accel * d) - v0) / kin.accel
    return (cap - v0) / kin.accel + (d - ramp) / cap


def objection(link: Link, rank: Rank, clear: Mapping[str, float], seen: Iterable[Seen],
              geometry: NetworkGeometry, step: float) -> Seen | None:
    """The first of ``seen`` (vehicles the negotiation does not cover) that forbids a right on
    ``link``, or None; ``clear`` maps each conflict area of the link to the seconds from now
    before which no other vehicle may arrive there: when the vehicle will have left it, plus its
    safety gap (see the module docstring for the rule). An area missing from ``clear`` is one
    the vehicle has no occupancy estimate for, and objects to every arrival. ``rank`` is the
    vehicle's own :func:`queue_rank`."""
    spans = geometry.spans(link.id)
    for other in seen:
        stops = None
        for their in other.links:
            for span in spans:
                if span.other_link != their.id:
                    continue
                theirs = geometry.areas[span.area].span_on(their.id)
                arrival = earliest_arrival(other, their, theirs.enter, theirs.exit)
                if arrival is None or arrival >= clear.get(span.area, math.inf):
                    continue
                if rank < other.rank:
                    if stops is None:
                        stops = can_stop(other.approach, other.kinematics, step)
                    if stops:
                        continue
                return other
    return None


def required_range(junction: JunctionGeometry, lane_speeds: Mapping[str, float], step: float) -> float:
    """The least perception range with which two vehicles of the junction see each other while at
    least one of them can still stop: twice (the stopping distance from the fastest approach plus
    one step of reaction, plus the farthest point of a link path from the junction centre)."""
    v = RANGE_SPEED_FACTOR * max(lane_speeds[lane] for lane in junction.incoming_lanes)
    stop = v * step + v * v / (2.0 * RANGE_DECEL)
    cx, cy = junction.position
    radius = max(math.hypot(x - cx, y - cy) for link in junction.links for x, y in link.shape)
    return 2.0 * (stop + radius)


@dataclass(frozen=True, slots=True)
class View:
    """What one vehicle's sensors give it in one step: its own rank and the vehicles it sees."""

    rank: Rank
    seen: tuple[Seen, ...]


class Sensors:
    """What every vehicle's sensors see at one junction in one step: the other vehicles of the
    junction's zone within the range, by straight-line distance (positions from SUMO), and the
    rank of each in the fixed right of way."""

    def __init__(self, range_m: float, geometry: NetworkGeometry, kinematics: Callable[[str], Kinematics],
                 moves: Callable[[str, str], tuple[Link, ...]]) -> None:
        self.range_sq = range_m * range_m
        self.geometry = geometry
        self._kinematics = kinematics
        self._moves = moves
        """(vehicle, junction) -> every link of its move there, for vehicles without a link yet."""

    def scan(self, states: Mapping[str, VehicleState], zone: Iterable[Approach], junction: str,
             viewers: Iterable[str]) -> dict[str, View]:
        """For each of ``viewers``, its rank and the vehicles of the junction's ``zone`` it sees."""
        geo = self.geometry
        present = [a for a in zone if a.vehicle in states]
        links = {a.vehicle: (a.link,) if a.link is not None else self._moves(a.vehicle, junction)
                 for a in present}
        heads: dict[str, Approach] = {}
        for a in present:
            if not a.inside and (a.lane not in heads or a.distance < heads[a.lane].distance):
                heads[a.lane] = a
        ranks = {a.vehicle: queue_rank(links[(a if a.inside else heads[a.lane]).vehicle]) for a in present
                 if links[(a if a.inside else heads[a.lane]).vehicle]}
        everyone = []
        for a in present:
            own = links[a.vehicle]
            if a.vehicle not in ranks or not own:
                continue
            speed = geo.lane_speeds.get(a.lane, max(link.speed_limit for link in own))
            state = states[a.vehicle]
            everyone.append((state.x, state.y, Seen(a, self._kinematics(a.vehicle), own, speed, ranks[a.vehicle])))
        out: dict[str, View] = {}
        for viewer in viewers:
            here = states.get(viewer)
            if here is None or viewer not in ranks:
                continue
            x, y, r2 = here.x, here.y, self.range_sq
            out[viewer] = View(ranks[viewer], tuple(
                s for px, py, s in everyone if s.vehicle != viewer and (px - x) ** 2 + (py - y) ** 2 <= r2))
        return out
