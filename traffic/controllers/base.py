"""The controller interface: what a junction controller is told each step and what it may do.

The run loop (:mod:`traffic.run`) owns the SUMO session and calls a controller's hooks in a fixed
order after every simulation step: :meth:`Controller.on_depart` for new vehicles (after their speed
mode is set to the controller's :attr:`Controller.speed_mode`), :meth:`Controller.on_arrive` for
vehicles that finished, :meth:`Controller.on_zone_leave`, :meth:`Controller.on_zone_enter`,
:meth:`Controller.on_link_change`, then :meth:`Controller.step` with the whole :class:`Traffic`
picture. Commands given in a hook act in the next simulation step.

A controller gets a :class:`ControlContext` when it is built: the junction geometry, the vehicles'
commands, their kinematics and routes, a seeded random generator, the radio parameters and a
recorder for the communication and decision metrics. It holds no global state; everything it
needs arrives through these two objects.
"""

from __future__ import annotations

import random
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import ClassVar, Protocol

from networks import Variant
from traffic.geometry import Link, NetworkGeometry
from traffic.metrics import ControlRecorder
from traffic.occupancy import Kinematics
from traffic.scenario import PerceptionConfig, RadioConfig
from traffic.session import SPEED_MODE_SUMO, CollisionAction, VehicleInfo, VehicleState
from traffic.zones import Approach

__all__ = ["ControlContext", "Controller", "RouteCrossing", "Traffic", "VehicleCommands"]


class VehicleCommands(Protocol):
    """The commands a controller may give (implemented by :class:`traffic.session.SumoSession`)."""

    def set_speed(self, vehicle: str, speed: float) -> None: ...
    def slow_down(self, vehicle: str, speed: float, duration: float) -> None: ...
    def set_speed_mode(self, vehicle: str, mode: int) -> None: ...
    def set_lane_change_mode(self, vehicle: str, mode: int) -> None: ...


@dataclass(frozen=True)
class RouteCrossing:
    """One coordinated junction on a vehicle's route, with the links that make its move there.

    Several links when the approach has several lanes that lead to the next edge; the one taken
    is known once the vehicle is on a lane with a connection (:attr:`Approach.link`).
    """

    junction: str
    from_edge: str
    to_edge: str
    links: tuple[Link, ...]


@dataclass
class ControlContext:
    geometry: NetworkGeometry
    commands: VehicleCommands
    recorder: ControlRecorder
    rng: random.Random
    """Seeded from the scenario seed: the only source of randomness a controller may use."""
    step_length: float
    zone_m: float
    radio: RadioConfig
    infos: Mapping[str, VehicleInfo]
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)

    def kinematics(self, vehicle: str) -> Kinematics:
        return self.infos[vehicle].kinematics

    def route_crossings(self, vehicle: str) -> tuple[RouteCrossing, ...]:
        """Every coordinated junction the vehicle's route passes, in driving order."""
        route = self.infos[vehicle].route
        out = []
        for a, b in zip(route, route[1:]):
            links = tuple(
                link for link in self.geometry.links.values()
                if link.from_edge == a and link.to_edge == b
            )
            if links:
                out.append(RouteCrossing(links[0].junction, a, b, links))
        return tuple(out)


@dataclass(frozen=True)
class Traffic:
    """The picture after one step: every vehicle's state, and who is in which zone."""

    time: float
    states: Mapping[str, VehicleState]
    approaches: Mapping[tuple[str, str], Approach]
    """(vehicle, junction) -> the vehicle in that junction's zone."""
    _lanes: dict[tuple[str, str], list[Approach]] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        for a in self.approaches.values():
            lane = a.link.from_lane if a.inside and a.link is not None else a.lane
            self._lanes.setdefault((a.junction, lane), []).append(a)
        for queue in self._lanes.values():
            queue.sort(key=lambda a: (a.distance, a.vehicle))

    def positions(self) -> dict[str, tuple[float, float]]:
        """Every vehicle's position, for a radio's range and distance-dependent loss."""
        return {vid: (st.x, st.y) for vid, st in self.states.items()}

    def zone(self, junction: str) -> list[Approach]:
        """Everyone in the junction's zone, nearest to (or furthest past) the stop line first."""
        return sorted(
            (a for (_, j), a in self.approaches.items() if j == junction),
            key=lambda a: (a.distance, a.vehicle),
        )

    def lane_order(self, junction: str, lane: str) -> list[Approach]:
        """Vehicles that came (or come) from one approach lane, front first."""
        return self._lanes.get((junction, lane), [])

    def followers(self, approach: Approach) -> list[Approach]:
        """The vehicles behind on the same approach lane of the same junction, nearest first."""
        queue = self._lanes.get((approach.junction, approach.lane), [])
        for i, other in enumerate(queue):
            if other.vehicle == approach.vehicle:
                return queue[i + 1:]
        return []

    def leader(self, approach: Approach) -> Approach | None:
        """The vehicle directly ahead on the same approach lane of the same junction, if any."""
        lane = approach.link.from_lane if approach.inside and approach.link else approach.lane
        queue = self._lanes.get((approach.junction, lane), [])
        ahead = None
        for other in queue:
            if other.vehicle == approach.vehicle:
                return ahead
            ahead = other
        return None


class Controller:
    """Base of every controller; the hooks do nothing unless a controller overrides them.

    A controller's name is the one it is registered under, or its ``module:Class``
    (:mod:`traffic.controllers.registry`); the class itself holds none."""

    speed_mode: ClassVar[int] = SPEED_MODE_SUMO
    """Set on every vehicle at departure (31: SUMO's right of way; 55: ours)."""
    variant: ClassVar[Variant] = Variant.PRIORITY
    """Which variant of a bundled network the controller runs on."""
    collision_action: ClassVar[CollisionAction] = CollisionAction.WARN
    """What SUMO does on a collision: report it and let the vehicles drive on, for every
    controller but the free-flow bound."""
    uses_radio: ClassVar[bool] = False
    """Whether results depend on the radio (``traffic compare`` runs others once per seed)."""
    uses_perception: ClassVar[bool] = False
    """Whether vehicles rely on their sensors (``perception.range_m`` is then checked against the
    net before the simulation starts)."""

    @dataclass(frozen=True)
    class Params:
        """The controller's parameters (``[controller.params]``); none by default."""

        def problems(self) -> dict[str, str]:
            return {}

    def __init__(self, params: Params, context: ControlContext) -> None:
        self.params = params
        self.context = context

    def on_depart(self, time: float, vehicle: str) -> None:
        """A vehicle entered the network."""

    def on_zone_enter(self, time: float, approach: Approach) -> None:
        """A vehicle entered a junction's communication zone."""

    def on_link_change(self, time: float, approach: Approach) -> None:
        """The link a vehicle in a zone will take changed (it changed lanes)."""

    def on_zone_leave(self, time: float, vehicle: str, junction: str) -> None:
        """A vehicle's rear left the junction (or the vehicle vanished from the zone)."""

    def step(self, traffic: Traffic) -> None:
        """Called once per simulation step after the events above."""

    def on_arrive(self, time: float, vehicle: str) -> None:
        """A vehicle reached the end of its route and left the network."""

    def close(self) -> None:
        """The simulation ended."""
