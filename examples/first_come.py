"""A controller of one's own: first come, first served, one vehicle in a junction at a time.

The example of docs/controllers.md. It is as simple as a safe rule gets: a vehicle asks for its
junction when its front comes within ``request_m`` of the stop line; the junction is given to
the vehicle that asked first among those at the front of their lane, and only when nobody is in
it; the holder keeps it until its rear has left the junction. Everyone else keeps the speed from
which it can still stop before the line, so no two vehicles are ever inside one junction
together, whatever their links: no collision in the junction is possible, at the price of the
capacity of crossing streams that do not conflict.

Run it from the repository root, with this folder on ``PYTHONPATH``::

    PYTHONPATH=examples traffic run demo --controller first_come:FirstComeFirstServed
    PYTHONPATH=examples traffic compare demo --controllers first_come:FirstComeFirstServed,reservation

or register it under a name of its own in a package's ``pyproject.toml``::

    [project.entry-points."witsch.controllers"]
    first-come = "first_come:FirstComeFirstServed"
"""

from __future__ import annotations

from dataclasses import dataclass

from traffic.controllers.base import ControlContext, Controller, Traffic
from traffic.controllers.speeds import SpeedCommander
from traffic.occupancy import stopping_speed
from traffic.scenario import non_negative_problems, positive_problems
from traffic.session import SPEED_MODE_OWN_RIGHT_OF_WAY

__all__ = ["FirstComeFirstServed"]

STOPPED_SPEED = 0.1
"""Below this a vehicle counts as stopped (SUMO's waiting threshold)."""


class FirstComeFirstServed(Controller):
    """First come, first served: one vehicle in a junction at a time (the docs' example)."""

    speed_mode = SPEED_MODE_OWN_RIGHT_OF_WAY
    """SUMO's junction right of way off: this controller alone decides who enters."""

    @dataclass(frozen=True)
    class Params:
        request_m: float = 30.0
        """How close to the stop line a vehicle asks for the junction."""
        stop_margin_m: float = 1.0
        """How far before the stop line a vehicle without the junction stops."""

        def problems(self) -> dict[str, str]:
            return positive_problems(self, "request_m") | non_negative_problems(self, "stop_margin_m")

    def __init__(self, params: Params, context: ControlContext) -> None:
        super().__init__(params, context)
        self.asked: dict[tuple[str, str], float] = {}
        """(vehicle, junction) -> when the vehicle asked for the junction."""
        self.holder: dict[str, str] = {}
        """junction -> the one vehicle that may be inside it."""
        self.speeds = SpeedCommander(context.commands)

    def on_zone_leave(self, time: float, vehicle: str, junction: str) -> None:
        self.asked.pop((vehicle, junction), None)
        if self.holder.get(junction) == vehicle:
            del self.holder[junction]

    def step(self, traffic: Traffic) -> None:
        ctx, p = self.context, self.params
        for key, a in traffic.approaches.items():
            if key not in self.asked and not a.inside and a.distance <= p.request_m:
                self.asked[key] = traffic.time
        for junction in ctx.geometry.junctions:
            if junction in self.holder:
                continue
            fronts = [(self.asked[key], a.vehicle) for key, a in traffic.approaches.items()
                      if key in self.asked and a.junction == junction and traffic.leader(a) is None]
            if fronts:
                asked, vehicle = min(fronts)
                self.holder[junction] = vehicle
                ctx.recorder.decision(vehicle, traffic.time - asked)
        for (vehicle, junction), a in traffic.approaches.items():
            if self.holder.get(junction) == vehicle:
                self.speeds.want(vehicle, None)  # SUMO drives it: the junction is its own
            elif a.inside:  # past the line without the junction: the rule above was broken
                ctx.recorder.entered_without_right(vehicle, junction)
                self.speeds.want(vehicle, None)
            else:
                kin = ctx.kinematics(vehicle)
                v = stopping_speed(a.distance, kin, ctx.step_length, p.stop_margin_m)
                self.speeds.want(vehicle, v if v < kin.limit(ctx.geometry.lane_speeds[a.lane]) else None)
                if a.speed < STOPPED_SPEED:
                    ctx.recorder.stopped_for_agreement(vehicle, junction)
        self.speeds.apply(traffic.states)
