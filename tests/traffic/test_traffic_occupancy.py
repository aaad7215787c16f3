"""The occupancy-window model: entry profiles, windows, and the closed-loop speed rules."""

from __future__ import annotations

import math

import pytest

from traffic.geometry import ConflictKind, ConflictSpan
from traffic.occupancy import (
    BRAKING_SHARE,
    EntryPlan,
    Kinematics,
    Window,
    behind_plan,
    commanded_speed,
    earliest_entry,
    speed_to_meet,
    stopping_speed,
)

CAR = Kinematics(accel=2.6, decel=4.5, emergency_decel=9.0, max_speed=33.3, length=5.0, min_gap=2.5)


def drive(distance: float, speed: float, command, step: float = 0.1, kin: Kinematics = CAR):
    """Integrate like SUMO's Euler update: the commanded speed is reached within accel/decel."""
    t, x, v = 0.0, 0.0, speed
    while x < distance:
        target = command(distance - x, v, t)
        v = min(max(target, v - kin.decel * step, 0.0), v + kin.accel * step)
        x += v * step
        t += step
        if t > 300:
            raise AssertionError("never arrived")
    return t, v


def test_earliest_entry_at_constant_speed() -> None:
    t, v = earliest_entry(100.0, 13.89, CAR, 13.89, 13.89)
    assert t == pytest.approx(100.0 / 13.89)
    assert v == pytest.approx(13.89)


def test_earliest_entry_from_standstill_accelerates_then_cruises() -> None:
    t, v = earliest_entry(100.0, 0.0, CAR, 13.89, 13.89)
    ramp_t, ramp_d = 13.89 / 2.6, 13.89**2 / (2 * 2.6)
    assert v == pytest.approx(13.89)
    assert t == pytest.approx(ramp_t + (100.0 - ramp_d) / 13.89)


def test_earliest_entry_brakes_for_a_slow_turn() -> None:
    t, v = earliest_entry(100.0, 13.89, CAR, 13.89, 6.5)
    b = 4.5 * BRAKING_SHARE                     # planned braking keeps headroom
    brake_t = (13.89 - 6.5) / b
    brake_d = (13.89**2 - 6.5**2) / (2 * b)
    assert v == pytest.approx(6.5)
    assert t == pytest.approx((100.0 - brake_d) / 13.89 + brake_t)


def test_earliest_entry_too_close_to_reach_entry_speed() -> None:
    t, v = earliest_entry(2.0, 0.0, CAR, 13.89, 13.89)
    assert v == pytest.approx(math.sqrt(2 * 2.6 * 2.0))
    assert t == pytest.approx(v / 2.6)


def test_entry_plan_times_and_windows() -> None:
    plan = EntryPlan("J:1", time=10.0, speed=4.0, cross_speed=12.0, accel=2.0)
    # ramp 4 -> 12 m/s takes 4 s and 32 m
    assert plan.time_at(0.0) == 10.0
    assert plan.time_at(32.0) == pytest.approx(14.0)
    assert plan.time_at(44.0) == pytest.approx(15.0)
    assert plan.position_at(14.0) == pytest.approx(32.0)
    assert plan.speed_at(12.0) == pytest.approx(8.0)
    for s in (0.0, 5.0, 31.0, 40.0):
        assert plan.position_at(plan.time_at(s)) == pytest.approx(s)
    span = ConflictSpan("J:1x2", "J:1", "J:2", ConflictKind.CROSSING, enter=3.0, exit=7.0)
    (window,) = plan.windows([span], length=5.0)
    assert window.enter == pytest.approx(plan.time_at(3.0))
    assert window.exit == pytest.approx(plan.time_at(12.0))
    assert plan.clear_time(14.0, 5.0) == pytest.approx(plan.time_at(19.0))
    with pytest.raises(ValueError):
        EntryPlan("J:1", 0.0, -1.0, 10.0, 2.0)


def test_window_separation_is_symmetric_and_respects_the_gap() -> None:
    a, b = Window("x", 10.0, 11.0), Window("x", 12.0, 13.0)
    assert a.separated(b, 1.0) and b.separated(a, 1.0)
    assert not a.separated(b, 1.01) and not b.separated(a, 1.01)
    assert not a.separated(Window("x", 10.5, 12.0), 0.0)


@pytest.mark.parametrize(
    ("distance", "speed", "delay", "entry"),
    [(120.0, 13.89, 0.0, 13.89), (120.0, 13.89, 4.0, 13.89), (120.0, 13.89, 9.0, 8.0),
     (80.0, 6.0, 2.0, 12.0), (60.0, 0.0, 3.0, 10.0), (120.0, 13.89, 20.0, 10.0)],
)
def test_speed_to_meet_arrives_on_time_with_the_planned_speed(
    distance: float, speed: float, delay: float, entry: float
) -> None:
    earliest, _ = earliest_entry(distance, speed, CAR, 13.89, entry)
    target = earliest + delay
    t, v = drive(distance, speed, lambda d, v, t: speed_to_meet(d, target - t, entry, CAR, 13.89))
    assert t == pytest.approx(target, abs=0.25)
    assert v == pytest.approx(entry, abs=1.0)


def test_speed_to_meet_drives_at_the_cap_when_late() -> None:
    assert speed_to_meet(100.0, 1.0, 10.0, CAR, 13.89) == 13.89


@pytest.mark.parametrize("distance, entry, delay", [(130.0, 1.79, 0.0), (130.0, 1.79, 3.0),
                                                    (60.0, 4.0, 0.5), (80.0, 13.0, 0.0),
                                                    (40.0, 0.5, 2.0)])
def test_a_planned_vehicle_is_never_ahead_of_its_trajectory(
    distance: float, entry: float, delay: float
) -> None:
    """Regression: a vehicle that was too fast for its planned entry speed used to be told to
    drive at the cap, and crossed the line up to a second early at full speed, into a conflict
    area before its window. Driven by commanded_speed towards a reachable plan, a vehicle at the
    lane speed reaches no point of the line or the link before the plan does."""
    earliest, _ = earliest_entry(distance, 13.89, CAR, 13.89, entry)
    plan = EntryPlan("J:1", time=earliest + delay, speed=entry, cross_speed=13.89, accel=2.6)
    step, t, x, v = 0.1, 0.0, -distance, 13.89
    while x < 30.0:
        cmd = commanded_speed(t, -x, plan, CAR, 13.89, step, 1.0)
        v = min(max(cmd, v - CAR.decel * step, 0.0), v + CAR.accel * step)
        x += v * step
        t += step
        assert x <= max(plan.position_at(t), 0.0) + 0.05, (t, x, plan.position_at(t))
        assert t < 60.0
    assert t - step <= plan.time_at(30.0) + 0.5                   # and not much later either


def test_stopping_speed_keeps_the_vehicle_before_the_line() -> None:
    for start in (13.89, 8.0):
        step, x, v, line = 0.1, 0.0, start, 60.0
        for _ in range(600):
            cmd = min(13.89, stopping_speed(line - x, CAR, step, margin=1.0))
            v = min(max(cmd, v - CAR.decel * step, 0.0), v + CAR.accel * step)
            x += v * step
        assert line - 3.0 < x <= line - 0.95  # stopped close to, never past, the margin
        assert v < 0.5
    assert stopping_speed(0.5, CAR, 0.1, margin=1.0) == 0.0


def test_commanded_speed_follows_the_rules() -> None:
    plan = EntryPlan("J:1", time=10.0, speed=8.0, cross_speed=12.0, accel=2.6)
    # inside the junction: the plan's crossing speed, or nothing without a plan
    assert commanded_speed(10.5, -2.0, plan, CAR, 13.89, 0.1, 1.0) == 12.0
    # ... held back to the planned trajectory, but inside never below the plan's speed: one that
    # got in early goes on at its entry speed rather than stopping in the areas it occupies
    assert commanded_speed(9.0, -2.0, plan, CAR, 13.89, 0.1, 1.0) == 8.0
    assert commanded_speed(9.0, -2.0, None, CAR, 13.89, 0.1, 1.0) is None
    # far away without a plan: no constraint; close: the stopping speed
    assert commanded_speed(0.0, 140.0, None, CAR, 13.89, 0.1, 1.0) is None
    assert commanded_speed(0.0, 10.0, None, CAR, 13.89, 0.1, 1.0) == stopping_speed(10.0, CAR, 0.1, 1.0)
    # with a plan: the speed that meets it
    assert commanded_speed(0.0, 100.0, plan, CAR, 13.89, 0.1, 1.0) == speed_to_meet(100.0, 10.0, 8.0, CAR, 13.89)


def test_behind_plan_only_while_the_vehicle_can_still_stop() -> None:
    clear = 25.0
    plan = EntryPlan("J:1", time=5.0, speed=13.89, cross_speed=13.89, accel=2.6)
    # 100 m at 13.89 m/s needs 7.2 s: late by 2.2 s, and it can still stop
    assert behind_plan(0.0, 100.0, 13.89, plan, CAR, 13.89, 13.89, 0.4, 1.0, clear)
    # on time
    assert not behind_plan(0.0, 60.0, 13.89, plan, CAR, 13.89, 13.89, 0.4, 1.0, clear)
    # late, but too close to stop: it must go on with its plan
    late = EntryPlan("J:1", time=0.5, speed=13.89, cross_speed=13.89, accel=2.6)
    assert not behind_plan(0.0, 15.0, 13.89, late, CAR, 13.89, 13.89, 0.4, 1.0, clear)


def test_behind_plan_when_the_entry_speed_is_out_of_reach() -> None:
    """Regression (50 % loss, seed 2 of the design demand): a committed vehicle held up behind a
    slow leader crept to 5 m before the line at 4 m/s, two seconds before a slot planned at
    10 m/s. It was on time but could no longer get up to speed; it hurried, crossed the line a
    second early, stopped inside and collided with the next foe. Such a plan is now given up
    while the vehicle can still stop, and the commanded speed never hurries it over the line."""
    plan = EntryPlan("J:1", time=2.0, speed=10.0, cross_speed=13.89, accel=2.6)
    assert behind_plan(0.0, 5.3, 4.4, plan, CAR, 13.89, 13.89, 0.4, 1.0, 25.0)
    # from 40 m it can still wait and then accelerate to 10 m/s
    far = EntryPlan("J:1", time=6.0, speed=10.0, cross_speed=13.89, accel=2.6)
    assert not behind_plan(0.0, 40.0, 4.4, far, CAR, 13.89, 13.89, 0.4, 1.0, 25.0)
    # and the speed it is told keeps it from the line until the entry time
    step, t, x, v = 0.1, 0.0, -5.3, 4.4
    while x < 0.0:
        cmd = commanded_speed(t, -x, plan, CAR, 13.89, step, 1.0)
        v = min(max(cmd, v - CAR.decel * step, 0.0), v + CAR.accel * step)
        x += v * step
        t += step
    assert t >= plan.time - step


def test_speed_commander_sends_only_changes_and_hands_back() -> None:
    from traffic.controllers.speeds import SpeedCommander

    class Fake:
        def __init__(self) -> None:
            self.calls: list[tuple[str, float]] = []

        def set_speed(self, vehicle: str, speed: float) -> None:
            self.calls.append((vehicle, speed))

        def slow_down(self, vehicle: str, speed: float, duration: float) -> None:
            raise AssertionError

        def set_speed_mode(self, vehicle: str, mode: int) -> None:
            raise AssertionError

    fake = Fake()
    speeds = SpeedCommander(fake)
    speeds.want("a", 5.0)
    speeds.want("a", 3.0)  # two junctions: the lower wins
    speeds.want("b", None)
    speeds.apply({"a", "b"})
    speeds.want("a", 3.0)
    speeds.apply({"a", "b"})  # unchanged: no call
    speeds.want("a", None)
    speeds.apply({"a", "b"})  # no constraint any more: back to SUMO
    speeds.want("b", 4.0)
    speeds.apply({"b"})
    speeds.apply(set())  # b vanished: nothing to hand back
    assert fake.calls == [("a", 3.0), ("a", -1.0), ("b", 4.0)]
