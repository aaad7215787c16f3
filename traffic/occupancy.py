"""The occupancy-window model: when a vehicle occupies each conflict area, and how it is driven so.

A crossing is fixed by an :class:`EntryPlan`: the time the vehicle's front reaches the stop line
and its speed there. From the line on the plan is deterministic: the vehicle accelerates at its
maximum acceleration up to the link's speed limit and holds it. So the plan gives, for every
conflict area the link passes, the *occupancy window* from the front reaching the area's entry to
the rear leaving its exit (:meth:`EntryPlan.windows`); two vehicles of conflicting links are
separated when their windows on their common area are at least a safety gap apart
(:meth:`Window.separated`), the disjunction ``exit_a + gap <= enter_b or exit_b + gap <= enter_a``
of docs/design.md, "Vehicles and controllers".

Before the line, three rules drive the vehicle (they are what a controller calls each step):

* :func:`earliest_entry` — the earliest entry time and speed from the current state:
  accelerate to the approach speed, cruise, brake at the comfortable deceleration to the link's
  limit (a turn is slower than the road) exactly at the line;
* :func:`speed_to_meet` — the speed to command now so the vehicle reaches the line at a planned
  time with a planned speed (cruise, then one constant-rate change to the entry speed, re-solved
  every step from the measured state, so errors do not accumulate);
* :func:`stopping_speed` — without a right to cross, the highest speed from which the vehicle can
  still stop before the line after one step of reaction (the stopping-distance rule).

:func:`commanded_speed` combines them into the speed a controller commands each step, and
:func:`behind_plan` tells when a vehicle can no longer make its planned entry (and can still stop).

Used by the central ``reservation`` controller and meant to be reused unchanged by negotiated
controllers (``provide-slots``), so that both plan with the same physics.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from traffic.geometry import ConflictSpan

__all__ = [
    "BRAKING_SHARE",
    "EntryPlan",
    "achievable",
    "Kinematics",
    "Window",
    "behind_plan",
    "commanded_speed",
    "earliest_entry",
    "speed_to_meet",
    "stopping_speed",
]


BRAKING_SHARE = 0.8
"""Planned braking uses this share of the comfortable deceleration: the rest is the headroom the
step-by-step control needs to catch up with the planned curve (SUMO applies a commanded speed one
step later, within the deceleration limit), so that a vehicle is never early at the line."""


@dataclass(frozen=True)
class Kinematics:
    """What the model needs of a vehicle, read from its SUMO vehicle type at departure."""

    accel: float
    decel: float
    """Comfortable deceleration: planned braking never exceeds it."""
    emergency_decel: float
    max_speed: float
    length: float
    min_gap: float
    width: float = 1.8
    speed_factor: float = 1.0
    """The vehicle's factor on lane speed limits (SUMO's ``speedFactor``)."""
    tau: float = 1.0
    """Desired time headway of the car-following model."""

    def limit(self, lane_speed: float) -> float:
        """The speed the vehicle drives at on a lane with this speed limit."""
        return min(self.max_speed, lane_speed * self.speed_factor)

    def stopping_distance(self, speed: float) -> float:
        return speed * speed / (2.0 * self.decel)


@dataclass(frozen=True)
class Window:
    """The time a vehicle occupies one conflict area: front in at ``enter``, rear out at ``exit``."""

    area: str
    enter: float
    exit: float

    def separated(self, other: Window, gap: float) -> bool:
        """Whether the two occupancies are at least ``gap`` seconds apart, in either order."""
        return self.exit + gap <= other.enter or other.exit + gap <= self.enter


@dataclass(frozen=True)
class EntryPlan:
    """A planned crossing: front at the stop line at ``time`` with ``speed``, then accelerating
    at ``accel`` to ``cross_speed`` and holding it. Positions ``s`` are along the link, 0 at the
    stop line."""

    link: str
    time: float
    speed: float
    cross_speed: float
    accel: float

    def __post_init__(self) -> None:
        if self.speed < 0 or self.cross_speed <= 0 or self.accel <= 0:
            raise ValueError(f"invalid entry plan {self}")

    @property
    def _ramp(self) -> tuple[float, float]:
        """Duration and length of the acceleration phase after the line."""
        if self.speed >= self.cross_speed:
            return 0.0, 0.0
        dt = (self.cross_speed - self.speed) / self.accel
        return dt, (self.speed + self.cross_speed) * 0.5 * dt

    def time_at(self, s: float) -> float:
        """When the front reaches ``s >= 0``."""
        ramp_t, ramp_s = self._ramp
        v0, a = min(self.speed, self.cross_speed), self.accel
        if s <= ramp_s:
            return self.time + (math.sqrt(v0 * v0 + 2.0 * a * s) - v0) / a
        return self.time + ramp_t + (s - ramp_s) / self.cross_speed

    def position_at(self, t: float) -> float:
        """Where the front is at ``t >= time`` (before ``time`` the plan says nothing)."""
        ramp_t, ramp_s = self._ramp
        dt = max(0.0, t - self.time)
        if dt <= ramp_t:
            return min(self.speed, self.cross_speed) * dt + 0.5 * self.accel * dt * dt
        return ramp_s + (dt - ramp_t) * self.cross_speed

    def speed_at(self, t: float) -> float:
        dt = max(0.0, t - self.time)
        return min(self.cross_speed, min(self.speed, self.cross_speed) + self.accel * dt)

    def windows(self, spans: Iterable[ConflictSpan], length: float) -> tuple[Window, ...]:
        """The occupancy window of every span: front at ``enter`` to rear past ``exit``."""
        return tuple(
            Window(span.area, self.time_at(span.enter), self.time_at(span.exit + length))
            for span in spans
        )

    def clear_time(self, link_length: float, length: float) -> float:
        """When the rear leaves the junction."""
        return self.time_at(link_length + length)


def earliest_entry(
    distance: float, speed: float, kin: Kinematics, approach_speed: float, entry_speed: float
) -> tuple[float, float]:
    """The earliest (time from now, speed) at which the front can reach the stop line.

    ``distance`` to the line, current ``speed``; ``approach_speed`` the vehicle's speed on the
    approach lane and ``entry_speed`` the highest it should cross the line at (its speed on the
    link). Profile: accelerate at ``kin.accel`` up to a peak (at most ``approach_speed``), cruise,
    brake at ``BRAKING_SHARE * kin.decel`` to the entry speed at the line. If the line is too close to brake to
    ``entry_speed`` comfortably, the entry is faster; if too close to accelerate to it, slower.
    """
    a, b = kin.accel, kin.decel * BRAKING_SHARE
    d = max(0.0, distance)
    v0 = max(0.0, speed)
    v_e = min(entry_speed, math.sqrt(v0 * v0 + 2.0 * a * d))
    v_e = max(v_e, math.sqrt(max(0.0, v0 * v0 - 2.0 * b * d)))
    if d <= 1e-9:
        return 0.0, v0
    peak = math.sqrt((2.0 * a * b * d + b * v0 * v0 + a * v_e * v_e) / (a + b))
    peak = max(min(peak, max(approach_speed, v0)), v0, v_e)
    d_up = (peak * peak - v0 * v0) / (2.0 * a)
    d_down = (peak * peak - v_e * v_e) / (2.0 * b)
    cruise = max(0.0, d - d_up - d_down)
    t = (peak - v0) / a + (peak - v_e) / b + (cruise / peak if peak > 0 else 0.0)
    return t, v_e


def speed_to_meet(
    distance: float, time_left: float, entry_speed: float, kin: Kinematics, cap: float
) -> float:
    """The speed to command now to reach the line in ``time_left`` at ``entry_speed``.

    Profile: cruise at ``v``, then change at a constant rate (``kin.accel`` up,
    ``BRAKING_SHARE * kin.decel`` down) to ``entry_speed`` exactly at the line. With ``d`` the distance, ``T`` the time left
    and ``r`` the rate, ``v`` solves ``v^2 + 2 (r T - v_e) v + v_e^2 - 2 r d = 0``. The result is
    clipped to ``[0, cap]``: a vehicle that cannot be on time drives at ``cap``, one that would be
    early even stopped waits, and one too close to the line to reach ``entry_speed`` arrives on
    time but slower.
    """
    d, T, v_e = max(0.0, distance), time_left, entry_speed
    if T <= 1e-6 or d <= 1e-6:
        return min(cap, v_e)
    average = d / T
    if average <= v_e:  # slower now, accelerate to v_e at the end
        r = kin.accel
        disc = (r * T - v_e) ** 2 - (v_e * v_e - 2.0 * r * d)
        if disc >= 0:
            v = (v_e - r * T) + math.sqrt(disc)
        else:
            # Too close to the line to get up to v_e in time (v_e^2 > 2 r d): hurrying would
            # cross it early. Wait, then accelerate at r so as to reach the line at T, slower
            # than planned (which behind_plan detects while the vehicle can still stop).
            v = (d - 0.5 * r * T * T) / T
    else:  # faster now, brake to v_e at the end
        r = kin.decel * BRAKING_SHARE
        disc = (r * T + v_e) ** 2 - (v_e * v_e + 2.0 * r * d)
        if disc >= 0:
            v = (v_e + r * T) - math.sqrt(disc)
        elif d > cap * T:
            v = cap  # late even at the cap: drive at it
        else:
            # On time only by crossing the line faster than planned, which would reach the
            # conflict areas early: brake onto the curve that meets the entry speed instead and
            # be a little late (which behind_plan detects) rather than early.
            v = math.sqrt(v_e * v_e + 2.0 * r * d)
    return min(cap, max(0.0, v))


def stopping_speed(distance: float, kin: Kinematics, step: float, margin: float = 0.5) -> float:
    """The highest speed from which the vehicle still stops ``margin`` before the line.

    One step of driving at the commanded speed ``v`` before braking at ``kin.decel``:
    ``v * step + v^2 / (2 b) <= distance - margin``.
    """
    room = distance - margin
    if room <= 0.0:
        return 0.0
    b = kin.decel
    return b * (-step + math.sqrt(step * step + 2.0 * room / b))


def commanded_speed(
    now: float,
    distance: float,
    plan: EntryPlan | None,
    kin: Kinematics,
    lane_speed: float,
    step: float,
    margin: float,
) -> float | None:
    """The speed to command a vehicle ``distance`` before a junction's stop line (``<= 0``: past it).

    With a plan: meet its entry time and speed, then hold its crossing speed through the junction,
    never getting ahead of the planned trajectory (a late vehicle catches up, an early one waits
    at the line) and, once inside, never slower than the plan. Without one: keep the stopping
    distance to the line, ``margin`` before it. None means no constraint (the stopping distance
    does not bind yet, or the vehicle is inside without a plan).
    ``lane_speed`` is the vehicle's speed on its approach lane.
    """
    if plan is None:
        if distance <= 0.0:
            return None
        v = stopping_speed(distance, kin, step, margin)
        return v if v < lane_speed else None
    # Never ahead of the planned trajectory: being there early is what would bring the vehicle
    # into a conflict area before its window (before the entry time the plan is at the line).
    ahead = (plan.position_at(now + step) + distance) / step
    if distance <= 0.0:
        # Inside, but never below the plan's own speed either: a vehicle that got in early must
        # not stop to fall back onto its plan, which would trade its early entry into the areas
        # ahead for a late exit from those it is in, with every foe's window behind it.
        return max(plan.speed_at(now), min(plan.cross_speed, ahead))
    v = speed_to_meet(distance, plan.time - now, plan.speed, kin, lane_speed)
    return max(0.0, min(v, ahead))


def behind_plan(
    now: float,
    distance: float,
    speed: float,
    plan: EntryPlan,
    kin: Kinematics,
    lane_speed: float,
    link_speed: float,
    tolerance: float,
    margin: float,
    clear_s: float,
) -> bool:
    """Whether the vehicle can no longer clear the junction within ``tolerance`` of its plan but
    can still stop ``margin`` before the line (so giving the plan up is safe).

    The best the vehicle can still do is to enter at its earliest entry time, if that is later
    than planned, at the highest speed it can reach by the line, if that is below the planned one;
    ``clear_s`` is the arc length its front travels until the rear is out (link length plus
    vehicle length). A late entry and a slow one (a vehicle held up behind a slow leader, too
    close to the line to get up to speed) both delay every window behind it."""
    if kin.stopping_distance(speed) + margin >= distance:
        return False
    best = achievable(now, distance, speed, plan, kin, lane_speed, link_speed)
    return best.time_at(clear_s) > plan.time_at(clear_s) + tolerance


def achievable(
    now: float,
    distance: float,
    speed: float,
    plan: EntryPlan,
    kin: Kinematics,
    lane_speed: float,
    link_speed: float,
) -> EntryPlan:
    """The best the vehicle can still do of ``plan`` from its state ``distance`` before the line:
    enter at its earliest entry time, if that is later than planned, at the highest speed it can
    reach by the line, if that is below the planned one."""
    dt, _ = earliest_entry(distance, speed, kin, lane_speed, link_speed)
    reachable = min(plan.speed, link_speed, math.sqrt(speed * speed + 2.0 * kin.accel * max(distance, 0.0)))
    return EntryPlan(plan.link, max(plan.time, now + dt), reachable, plan.cross_speed, plan.accel)
