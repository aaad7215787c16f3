"""Central first-come-first-served reservations over conflict areas, after Dresner and Stone's AIM.

A manager per network holds, for every conflict area, the occupancy windows it has granted. A
vehicle in a junction's zone whose leader on its lane already holds a reservation (or that has no
leader) asks for the earliest entry it can drive (:func:`traffic.occupancy.earliest_entry`),
never earlier than its leader's rear clears the line plus its own time headway and never faster
than its leader will then be. The manager grants the request if every window of the request's
plan is at least ``safety_gap_s`` apart from every window granted to a vehicle of the other link
of that area (:meth:`traffic.occupancy.Window.separated`); otherwise it refuses, the vehicle keeps
its stopping distance to the line (:func:`traffic.occupancy.stopping_speed`) and asks again
``retry_s`` later from its new, slower state. Granted vehicles are driven to meet their entry time
and speed (:func:`traffic.occupancy.speed_to_meet`); one that falls behind its plan by more than
``late_tolerance_s`` while it can still stop gives its reservation back and asks again.

Communication is perfect (no loss, no delay). Requests and replies are still counted as
messages, with the size of their msgpack encoding, so the reference has a communication cost.
"""

from __future__ import annotations

import enum
from collections import defaultdict
from dataclasses import dataclass, field

import msgpack

from traffic.controllers.base import ControlContext, Controller, Traffic
from traffic.geometry import Link
from traffic.controllers.speeds import SpeedCommander
from traffic.occupancy import EntryPlan, Window, behind_plan, commanded_speed, earliest_entry
from traffic.scenario import non_negative_problems, positive_problems
from traffic.session import SPEED_MODE_OWN_RIGHT_OF_WAY
from traffic.zones import Approach

__all__ = ["Reservation", "ReservationBook"]

MANAGER = "manager"
STOPPED_SPEED = 0.1


class Status(enum.Enum):
    WAITING = "waiting"
    GRANTED = "granted"


@dataclass
class Booking:
    vehicle: str
    junction: str
    status: Status = Status.WAITING
    plan: EntryPlan | None = None
    first_request: float | None = None
    next_request: float = 0.0


@dataclass
class ReservationBook:
    """Granted occupancy windows per conflict area: the manager's whole state."""

    gap: float
    windows: dict[str, dict[str, tuple[str, Window]]] = field(
        default_factory=lambda: defaultdict(dict)
    )
    """area id -> vehicle -> (link id, window)."""

    def admissible(self, vehicle: str, link: str, windows: tuple[Window, ...]) -> bool:
        for window in windows:
            for other, (other_link, granted) in self.windows.get(window.area, {}).items():
                if other != vehicle and other_link != link and not window.separated(granted, self.gap):
                    return False
        return True

    def grant(self, vehicle: str, link: str, windows: tuple[Window, ...]) -> None:
        for window in windows:
            self.windows[window.area][vehicle] = (link, window)

    def release(self, vehicle: str, areas: tuple[str, ...]) -> None:
        for area in areas:
            self.windows.get(area, {}).pop(vehicle, None)


class Reservation(Controller):
    """Central first-come-first-served reservations over conflict areas (AIM), perfect radio."""

    speed_mode = SPEED_MODE_OWN_RIGHT_OF_WAY

    @dataclass(frozen=True)
    class Params:
        safety_gap_s: float = 1.0
        """Minimum time between two conflicting vehicles' occupancies of one conflict area."""
        retry_s: float = 0.3
        """How long a refused vehicle waits before it asks again."""
        late_tolerance_s: float = 0.4
        """How far a vehicle may fall behind its plan before it gives the reservation back."""
        stop_margin_m: float = 1.0
        """How far before the stop line a vehicle without a reservation stops."""

        def problems(self) -> dict[str, str]:
            return positive_problems(self, "retry_s", "late_tolerance_s") | non_negative_problems(
                self, "safety_gap_s", "stop_margin_m"
            )

    def __init__(self, params: Params, context: ControlContext) -> None:
        super().__init__(params, context)
        self.book = ReservationBook(params.safety_gap_s)
        self.bookings: dict[tuple[str, str], Booking] = {}
        self.speeds = SpeedCommander(context.commands)

    # events ---------------------------------------------------------------------------------

    def on_zone_enter(self, time: float, approach: Approach) -> None:
        key = (approach.vehicle, approach.junction)
        self.bookings[key] = Booking(approach.vehicle, approach.junction, next_request=time)

    def on_link_change(self, time: float, approach: Approach) -> None:
        booking = self.bookings.get((approach.vehicle, approach.junction))
        if booking is not None and booking.status is Status.GRANTED and not approach.inside:
            self._cancel(booking)

    def on_zone_leave(self, time: float, vehicle: str, junction: str) -> None:
        booking = self.bookings.pop((vehicle, junction), None)
        if booking is not None:
            self._cancel(booking)

    # per step -------------------------------------------------------------------------------

    def step(self, traffic: Traffic) -> None:
        ctx, now = self.context, traffic.time
        order = sorted(
            (a for key, a in traffic.approaches.items() if key in self.bookings),
            key=lambda a: (a.junction, a.distance, a.vehicle),
        )
        for approach in order:
            booking = self.bookings[(approach.vehicle, approach.junction)]
            if booking.status is Status.WAITING and not approach.inside:
                self._maybe_request(now, approach, booking, traffic)
        for approach in order:
            booking = self.bookings[(approach.vehicle, approach.junction)]
            vid = approach.vehicle
            self.speeds.want(vid, self._speed_for(now, approach, booking))
            if booking.status is Status.WAITING:
                if approach.inside:
                    ctx.recorder.entered_without_right(vid, approach.junction)
                elif approach.speed < STOPPED_SPEED:
                    ctx.recorder.stopped_for_agreement(vid, approach.junction)
        self.speeds.apply(traffic.states)

    def _maybe_request(
        self, now: float, approach: Approach, booking: Booking, traffic: Traffic
    ) -> None:
        if approach.link is None or now < booking.next_request:
            return
        leader = traffic.leader(approach)
        leader_plan = None
        if leader is not None:
            leader_booking = self.bookings.get((leader.vehicle, leader.junction))
            if leader_booking is None or leader_booking.plan is None:
                return  # first come, first served along a lane: wait for the one ahead
            leader_plan = (leader_booking.plan, self.context.kinematics(leader.vehicle).length)
        plan = self._proposal(now, approach, approach.link, leader_plan)
        kin = self.context.kinematics(approach.vehicle)
        windows = plan.windows(self.context.geometry.spans(approach.link.id), kin.length)
        if booking.first_request is None:
            booking.first_request = now
        request = {"v": approach.vehicle, "l": approach.link.id, "t": plan.time, "s": plan.speed}
        self.context.recorder.message(approach.vehicle, len(msgpack.packb(request)))
        granted = self.book.admissible(approach.vehicle, approach.link.id, windows)
        reply = {"v": approach.vehicle, "ok": granted}
        self.context.recorder.message(MANAGER, len(msgpack.packb(reply)))
        if granted:
            self.book.grant(approach.vehicle, approach.link.id, windows)
            booking.status, booking.plan = Status.GRANTED, plan
            self.context.recorder.decision(approach.vehicle, now - booking.first_request)
        else:
            booking.next_request = now + self.params.retry_s

    def _proposal(
        self,
        now: float,
        approach: Approach,
        link: Link,
        leader: tuple[EntryPlan, float] | None,
    ) -> EntryPlan:
        kin = self.context.kinematics(approach.vehicle)
        lane_speed = kin.limit(self.context.geometry.lane_speeds[approach.lane])
        link_speed = kin.limit(link.speed_limit)
        dt, v_e = earliest_entry(approach.distance, approach.speed, kin, lane_speed, link_speed)
        t_e = now + dt
        if leader is not None:
            plan, length = leader
            follow = plan.time_at(length + kin.min_gap + v_e * kin.tau)
            if follow > t_e:
                t_e = follow
                v_e = min(v_e, plan.speed_at(t_e))
        return EntryPlan(link.id, t_e, v_e, max(link_speed, v_e), kin.accel)

    def _speed_for(self, now: float, approach: Approach, booking: Booking) -> float | None:
        """The speed this booking asks of its vehicle now (None: no constraint)."""
        ctx, p = self.context, self.params
        kin = ctx.kinematics(approach.vehicle)
        lane = approach.link.from_lane if approach.inside and approach.link else approach.lane
        lane_speed = kin.limit(ctx.geometry.lane_speeds[lane])
        if booking.plan is not None and not approach.inside and approach.link is not None:
            link_speed = kin.limit(approach.link.speed_limit)
            if behind_plan(now, approach.distance, approach.speed, booking.plan, kin, lane_speed,
                           link_speed, p.late_tolerance_s, p.stop_margin_m,
                           approach.link.length + kin.length):
                self._cancel(booking)
        return commanded_speed(now, approach.distance, booking.plan, kin, lane_speed,
                               ctx.step_length, p.stop_margin_m)

    def _cancel(self, booking: Booking) -> None:
        if booking.plan is not None:
            spans = self.context.geometry.spans(booking.plan.link)
            self.book.release(booking.vehicle, tuple(s.area for s in spans))
        booking.status, booking.plan = Status.WAITING, None
