"""On-board perception and the fallback right of way (traffic.perception), without SUMO: the
rule's parts against closed forms, and the whole rule in a small kinematic simulation of deaf
vehicles on a bundled junction, judged by an occupancy check of its own."""

from __future__ import annotations

import math
from dataclasses import dataclass

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from networks import network
from traffic.geometry import Link, NetworkGeometry, precedence
from traffic.occupancy import Kinematics, stopping_speed
from traffic.perception import (Seen, Sensors, View, can_stop, earliest_arrival, objection, queue_rank,
                                required_range)
from traffic.session import VehicleState
from traffic.zones import Approach

CAR = Kinematics(accel=2.6, decel=4.5, emergency_decel=9.0, max_speed=50.0, length=5.0, min_gap=2.5)
STEP = 0.1
CROSS = NetworkGeometry.from_net_file(network("cross").net_file())


def seen(link: Link, distance: float, speed: float, lane_speed: float = 13.89) -> Seen:
    return Seen(Approach("x", link.junction, link.from_lane, link, distance, speed), CAR, (link,), lane_speed,
                queue_rank((link,)))


def test_earliest_arrival_accelerates_to_the_cap_then_cruises() -> None:
    link = CROSS.links["C:0"]
    cap = min(CAR.max_speed, max(13.89, link.speed_limit))
    # from 5 m/s, 80 m before the line, to an area 10 m past it
    t = earliest_arrival(seen(link, 80.0, 5.0), link, 10.0, 14.0)
    ramp_t, ramp_d = (cap - 5.0) / 2.6, (cap**2 - 25.0) / (2 * 2.6)
    assert t == pytest.approx(ramp_t + (90.0 - ramp_d) / cap)
    # close enough that it is still accelerating when it gets there
    assert earliest_arrival(seen(link, 2.0, 0.0), link, 3.0, 6.0) == pytest.approx(math.sqrt(2 * 5.0 / 2.6))
    assert earliest_arrival(seen(link, -11.0, 8.0), link, 10.0, 14.0) == 0.0     # in the area
    assert earliest_arrival(seen(link, -19.5, 8.0), link, 10.0, 14.0) is None    # rear out of it


@pytest.mark.parametrize("speed", [3.0, 8.0, 13.89])
def test_can_stop_is_what_braking_after_one_step_achieves(speed: float) -> None:
    """Bisect the distance from which a vehicle that reacts one step late and brakes at its
    comfortable deceleration stops exactly at the line; can_stop must flip there."""
    def overshoot(distance: float) -> float:
        x, v = STEP * speed, speed
        while v > 0:
            v = max(v - CAR.decel * STEP, 0.0)
            x += v * STEP
        return x - distance

    exact = speed * STEP + speed * speed / (2 * CAR.decel)
    assert overshoot(exact + 1.0) < 0 < overshoot(exact - 1.0)
    assert can_stop(Approach("v", "C", "l", None, exact + 0.05, speed), CAR, STEP)
    assert not can_stop(Approach("v", "C", "l", None, exact - 0.05, speed), CAR, STEP)
    assert not can_stop(Approach("v", "C", "l", None, -0.1, 0.0), CAR, STEP)  # past the line


@pytest.mark.parametrize("name", ["cross", "cross2", "tee", "grid", "city"])
def test_precedence_is_a_total_order_with_the_major_road_first(name: str) -> None:
    geometry = NetworkGeometry.from_net_file(network(name).net_file())
    for junction in geometry.junctions.values():
        keys = [precedence(link) for link in junction.links]
        assert len(set(keys)) == len(keys)                      # no ties: a total order
        for area in junction.areas:
            a, b = (geometry.links[i] for i in area.links)
            if a.priority != b.priority:                        # the major road goes first
                major, minor = (a, b) if a.priority > b.priority else (b, a)
                assert precedence(major) < precedence(minor)
            elif a.from_edge == b.from_edge and {a.direction, b.direction} == {"s", "l"}:
                straight, left = (a, b) if a.direction == "s" else (b, a)
                assert precedence(straight) < precedence(left)


def test_objection_by_earliest_arrival_and_by_right_of_way() -> None:
    ns, ew = CROSS.links["C:1"], CROSS.links["C:4"]  # N->S (major) and E->W (minor)
    assert precedence(ns) < precedence(ew)
    area = next(a for a in CROSS.junctions["C"].areas if set(a.links) == {ns.id, ew.id})
    clear = {span.area: 5.0 for span in CROSS.spans(ns.id)}
    rank_ns, rank_ew = queue_rank((ns,)), queue_rank((ew,))
    far = seen(ew, 120.0, 13.89)          # cannot be there within 5 s
    near_fast = seen(ew, 20.0, 13.89)     # can be there soon and can no longer stop
    near_slow = seen(ew, 20.0, 4.0)       # can be there soon but can still stop
    assert earliest_arrival(far, ew, *_span(area, ew)) > 5.0
    assert objection(ns, rank_ns, clear, [far], CROSS, STEP) is None
    assert objection(ns, rank_ns, clear, [near_slow], CROSS, STEP) is None        # it yields to the major road
    assert objection(ns, rank_ns, clear, [near_fast], CROSS, STEP) is near_fast   # it could not yield
    # the minor road yields to a major-road vehicle that can reach the area, stoppable or not
    clear_ew = {span.area: 5.0 for span in CROSS.spans(ew.id)}
    slow_major = seen(ns, 20.0, 4.0)
    assert objection(ew, rank_ew, clear_ew, [slow_major], CROSS, STEP) is slow_major
    assert objection(ew, rank_ew, {}, [seen(ns, 120.0, 13.89)], CROSS, STEP) is not None  # no estimate: no right


def _span(area, link: Link) -> tuple[float, float]:
    span = area.span_on(link.id)
    return span.enter, span.exit


def test_the_bundled_range_suffices_and_the_requirement_grows_with_speed() -> None:
    junction = CROSS.junctions["C"]
    base = required_range(junction, CROSS.lane_speeds, STEP)
    assert base < 150.0
    fast = required_range(junction, {lane: 2 * v for lane, v in CROSS.lane_speeds.items()}, STEP)
    assert fast > 2 * base - 60.0     # stopping distance grows with the square of the speed


# ---------------------------------------------------------------------- deaf vehicles, simulated


MARGIN = 0.5
"""How far before the line a car without a right stops."""
SPACING = CAR.length + CAR.min_gap
"""Front to front of two cars queued on one lane."""


@dataclass
class Car:
    """A point-mass vehicle of the small simulation: ``distance`` to its line, negative past it."""

    name: str
    link: Link
    distance: float
    speed: float
    pace: float = 1.0
    """The share of its acceleration it actually uses once it holds a right: below 1 it is
    slower than its clearance claims, as a vehicle held up inside the junction is."""
    right: bool = False
    done: bool = False

    def approach(self) -> Approach:
        lane = self.link.from_lane if self.distance > 0 else self.link.via[0]
        return Approach(self.name, self.link.junction, lane, self.link, self.distance, self.speed)

    def state(self) -> VehicleState:
        x, y = _position(self)
        return VehicleState(self.name, self.approach().lane, 0.0, self.speed, x, y, 0, 0.0)

    def clearance(self, gap: float) -> dict[str, float]:
        """Seconds until the rear leaves each area of the link at full acceleration, plus the gap
        (the claim of a car with a right, which it meets when its pace is 1)."""
        me = Seen(self.approach(), CAR, (self.link,), 13.89, queue_rank((self.link,)))
        return {span.area: earliest_arrival(me, self.link, span.exit + CAR.length, math.inf) + gap
                for span in CROSS.spans(self.link.id)}


def _simulate(cars: list[Car], range_m: float, gap: float = 1.0, horizon: float = 240.0) -> float:
    """Every car deaf; each step every car applies the rule to what the sensors give it, then the
    cars move, followers never closer than ``SPACING`` behind their leader on the lane.
    Returns when the last car cleared the junction; fails on an overlap in a conflict area, an
    entry without a right, or a car that never gets through."""
    sensors = Sensors(range_m, CROSS, lambda _: CAR, lambda vehicle, junction: ())
    t = 0.0
    while not all(c.done for c in cars):
        assert t < horizon, f"cars never cleared the junction: {[c.name for c in cars if not c.done]}"
        present = [c for c in cars if not c.done]
        states = {c.name: c.state() for c in present}
        views = sensors.scan(states, [c.approach() for c in present], "C", states)
        for car in present:
            view = views[car.name]
            blocker = objection(car.link, view.rank, car.clearance(gap), view.seen, CROSS, STEP)
            if not car.right and car.distance > 0 and blocker is None:
                car.right = True
            elif car.right and blocker is not None and can_stop(car.approach(), CAR, STEP):
                car.right = False
        for car in sorted(present, key=lambda c: c.distance):
            cap = 13.89 if car.right else min(13.89, stopping_speed(car.distance, CAR, STEP, MARGIN))
            accel = CAR.accel * (car.pace if car.right else 1.0)
            car.speed = min(max(cap, car.speed - CAR.decel * STEP, 0.0), car.speed + accel * STEP)
            leader = _leader(car, present)
            if leader is not None and car.distance - car.speed * STEP < leader.distance + SPACING:
                car.speed = max(0.0, (car.distance - leader.distance - SPACING) / STEP)
            car.distance -= car.speed * STEP
            assert car.right or car.distance > 0, f"{car.name} crossed its line without a right"
            if -car.distance > car.link.length + CAR.length:
                car.done = True
        _check_occupancy(present)
        t += STEP
    return t


def _leader(car: Car, cars: list[Car]) -> Car | None:
    """The nearest car ahead on the same approach lane that has not yet left the junction."""
    ahead = [c for c in cars if c.link.from_lane == car.link.from_lane and c.distance < car.distance]
    return max(ahead, key=lambda c: c.distance, default=None)


def _position(car: Car) -> tuple[float, float]:
    """The front on the link's path, or back along its first segment before the line."""
    shape = car.link.shape
    (x0, y0), (x1, y1) = shape[0], shape[1]
    seg = math.hypot(x1 - x0, y1 - y0)
    ux, uy = (x1 - x0) / seg, (y1 - y0) / seg
    return x0 - ux * car.distance, y0 - uy * car.distance


def _check_occupancy(cars: list[Car]) -> None:
    inside: dict[str, list[Car]] = {}
    for car in cars:
        front = -car.distance
        for span in CROSS.spans(car.link.id):
            if front >= span.enter and front - CAR.length <= span.exit:
                inside.setdefault(span.area, []).append(car)
    for area, here in inside.items():
        links = {c.link.id for c in here}
        assert len(links) <= 1, f"{[c.name for c in here]} in {area} at once"


INCOMING = sorted({link.from_lane for link in CROSS.links.values()})


def _queue(lane: str, first: float, turns: list[int], pace: float) -> list[Car]:
    """Cars queued on ``lane`` from ``first`` metres before the line, at rest, each turning its way."""
    links = [link for link in CROSS.links.values() if link.from_lane == lane]
    return [Car(f"{lane}.{k}", links[turn % len(links)], first + k * SPACING, 0.0, pace)
            for k, turn in enumerate(turns)]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(range(len(INCOMING))), st.floats(3.0, 140.0), st.floats(0.0, 1.0),
                          st.sampled_from(range(3)), st.floats(0.3, 1.0)),
                min_size=2, max_size=4, unique_by=lambda c: c[0]))
def test_deaf_vehicles_never_meet_in_a_conflict_area_and_all_cross(specs) -> None:
    """Two to four deaf vehicles on different approaches of ``cross``, each starting within its
    stopping envelope, some slower than their clearance claims; they see each other within the
    bundled range and use nothing else."""
    cars = []
    for lane_index, distance, speed_share, turn, pace in specs:
        lane = INCOMING[lane_index]
        links = [link for link in CROSS.links.values() if link.from_lane == lane]
        link = links[turn % len(links)]
        speed = speed_share * min(13.89, stopping_speed(distance, CAR, STEP, MARGIN))
        cars.append(Car(f"{lane}-{link.id}", link, distance, speed, pace))
    _simulate(cars, range_m=150.0)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.lists(st.sampled_from(range(3)), min_size=1, max_size=3), min_size=4, max_size=4),
       st.floats(0.5, 1.0))
def test_deaf_queues_on_every_approach_all_get_through(turns, pace) -> None:
    """A queue at rest on every approach, each car turning its own way: the fixed right of way
    waits only for queue heads, so its waits have no cycle and every car crosses."""
    cars = [car for lane, lane_turns in zip(INCOMING, turns) for car in _queue(lane, 1.0, lane_turns, pace)]
    _simulate(cars, range_m=150.0)


def test_ranking_by_own_link_deadlocks_the_queues_the_head_rank_frees() -> None:
    """A straight-on car queued behind a left turner across from another such queue: with every
    car ranked by its own link each left turner waits for the straight-on car behind the other,
    which waits for its own leader; ranked by their queue heads, they all get through."""
    cars = [*_queue("E2C_0", 1.0, [2, 1], 1.0), *_queue("W2C_0", 1.0, [2, 1], 1.0)]
    assert [c.link.direction for c in cars] == ["l", "s", "l", "s"]
    _simulate(cars, range_m=150.0)
    own_rank = Sensors.scan
    cars = [*_queue("E2C_0", 1.0, [2, 1], 1.0), *_queue("W2C_0", 1.0, [2, 1], 1.0)]

    def by_own_link(self, states, zone, junction, viewers):
        views = own_rank(self, states, zone, junction, viewers)
        def own(s: Seen) -> Seen:
            return Seen(s.approach, s.kinematics, s.links, s.lane_speed, queue_rank(s.links))
        return {v: View(queue_rank((next(c.link for c in cars if c.name == v),)), tuple(map(own, view.seen)))
                for v, view in views.items()}

    Sensors.scan = by_own_link
    try:
        with pytest.raises(AssertionError, match="never cleared"):
            _simulate(cars, range_m=150.0, horizon=60.0)
    finally:
        Sensors.scan = own_rank


def test_the_simulation_catches_a_rule_that_ignores_the_right_of_way() -> None:
    """The same occupancy check with every car claiming the right at once must see an overlap
    (the property tests above are not vacuous)."""
    ns, ew = CROSS.links["C:1"], CROSS.links["C:4"]
    cars = [Car("a", ns, 30.0, 10.0, right=True), Car("b", ew, 30.0, 10.0, right=True)]
    with pytest.raises(AssertionError, match="at once"):
        for _ in range(200):
            for car in cars:
                car.speed = min(car.speed + CAR.accel * STEP, 13.89)
                car.distance -= car.speed * STEP
            _check_occupancy(cars)


def test_a_vehicle_slower_than_its_clearance_claims_is_waited_for() -> None:
    """A minor-road car takes its right by its earliest-arrival margin, then crawls through the
    junction; the major-road car that took its right while the other could still stop must wait
    for it once it can no longer stop, not count on it yielding."""
    minor = Car("minor", CROSS.links["C:4"], 4.0, 2.0, pace=0.2)
    major = Car("major", CROSS.links["C:1"], 70.0, 13.89)
    _simulate([minor, major], range_m=150.0)
