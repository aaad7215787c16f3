"""One headless SUMO simulation on libsumo, with the per-step state read by subscriptions.

libsumo runs one simulation per process (docs/design.md, "SUMO facts"), so a session is the only one of its
process; parallel runs are separate processes (``traffic compare``). Junction collisions are
checked (``--collision.check-junctions``) and only reported (``--collision.action warn``), so the
vehicles stay and every collision can be counted; the tripinfo file is written for every vehicle,
unfinished ones included. The free-flow bound alone runs with ``--collision.action none``
(:class:`CollisionAction`).

Per step the session makes a fixed, small number of libsumo calls: one simulation step, one
read of the departed/arrived lists (a subscription), one read of every vehicle's subscribed
variables, and one collision query. Everything else (vehicle types, routes) is read once per
vehicle at departure.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

import libsumo

from traffic.occupancy import Kinematics

__all__ = ["CollisionAction", "LANE_CHANGE_MODE_LOCKED", "LANE_CHANGE_MODE_STRATEGIC", "LANE_CHANGE_MODE_SUMO",
           "SUMO_VEHICLE_VARIABLES", "SessionConfig", "SumoSession", "VehicleInfo", "VehicleState"]

SPEED_MODE_SUMO = 31
"""SUMO's default: safe speed, accel/decel limits, right of way at junctions, red lights."""
SPEED_MODE_OWN_RIGHT_OF_WAY = 55
"""Safe following and accel/decel limits kept, junction right of way ignored (docs/design.md, "SUMO facts")."""

LANE_CHANGE_MODE_SUMO = 1621
"""SUMO's default lane-change mode: strategic, cooperative, speed-gain and keep-right changes."""
LANE_CHANGE_MODE_STRATEGIC = 513
"""Only the changes the route needs (strategic), none for speed or to keep right; requested
changes respect the gaps of others."""
LANE_CHANGE_MODE_LOCKED = 512
"""No lane change of the vehicle's own (a right to cross is for one link)."""



class CollisionAction(StrEnum):
    """SUMO's ``--collision.action``: what SUMO does when it detects a collision."""

    WARN = "warn"
    """Report it (``libsumo.simulation.getCollisions``) and leave both vehicles driving: every
    controller's runs, so each collision is counted."""
    NONE = "none"
    """No collision detection at all, so nothing about a collision can ever stop a vehicle: the
    free-flow bound (``traffic.controllers.uncoordinated.FreeFlow``), whose overlaps only the
    occupancy check sees."""


SUMO_VEHICLE_VARIABLES = (
    libsumo.VAR_LANE_ID,
    libsumo.VAR_LANEPOSITION,
    libsumo.VAR_SPEED,
    libsumo.VAR_POSITION,
    libsumo.VAR_ROUTE_INDEX,
    libsumo.VAR_ANGLE,
)


@dataclass(frozen=True, slots=True)
class VehicleState:
    """What is known of a vehicle after a step, from its subscription."""

    id: str
    lane: str
    lane_pos: float
    speed: float
    x: float
    y: float
    route_index: int
    angle: float
    """Heading in degrees, clockwise from north (SUMO's convention)."""

    @property
    def on_internal_lane(self) -> bool:
        return self.lane.startswith(":")


@dataclass(frozen=True)
class VehicleInfo:
    """What stays fixed for a vehicle's trip: its route and its kinematics."""

    id: str
    route: tuple[str, ...]
    vtype: str
    depart: float
    kinematics: Kinematics


@dataclass(frozen=True)
class SessionConfig:
    net_file: Path
    routes_file: Path
    step_length: float
    seed: int
    tripinfo_file: Path
    log_file: Path
    time_to_teleport: float = -1.0
    scale: float = 1.0
    collision_action: CollisionAction = CollisionAction.WARN


class SumoSession:
    """Owns the process's libsumo simulation from :meth:`start` to :meth:`close`."""

    def __init__(self, config: SessionConfig) -> None:
        self.config = config
        self.time = 0.0
        self.states: dict[str, VehicleState] = {}
        self.infos: dict[str, VehicleInfo] = {}
        self.departed: tuple[str, ...] = ()
        self.arrived: tuple[str, ...] = ()
        self.teleports = 0
        self._open = False

    def command_line(self) -> list[str]:
        c = self.config
        return [
            "sumo",
            "--net-file", str(c.net_file),
            "--route-files", str(c.routes_file),
            "--step-length", repr(c.step_length),
            "--seed", str(c.seed),
            "--scale", repr(c.scale),
            "--collision.check-junctions", "true",
            "--collision.action", c.collision_action.value,
            "--time-to-teleport", repr(c.time_to_teleport),
            "--tripinfo-output", str(c.tripinfo_file),
            "--tripinfo-output.write-unfinished", "true",
            "--log", str(c.log_file),
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--duration-log.disable", "true",
            "--xml-validation", "never",
        ]

    def start(self) -> None:
        if self._open:
            raise RuntimeError("session already started")
        self._open = True  # before the start: a signal right after it must still close SUMO
        libsumo.start(self.command_line())
        libsumo.simulation.subscribe(
            [
                libsumo.VAR_DEPARTED_VEHICLES_IDS,
                libsumo.VAR_ARRIVED_VEHICLES_IDS,
                libsumo.VAR_TELEPORT_STARTING_VEHICLES_NUMBER,
            ]
        )
        self.time = libsumo.simulation.getTime()

    def step(self) -> float:
        """Advance one step; refresh departures, arrivals and every vehicle's state."""
        libsumo.simulationStep()
        self.time = libsumo.simulation.getTime()
        sim = libsumo.simulation.getSubscriptionResults()
        self.departed = tuple(sim[libsumo.VAR_DEPARTED_VEHICLES_IDS])
        self.arrived = tuple(sim[libsumo.VAR_ARRIVED_VEHICLES_IDS])
        self.teleports += int(sim[libsumo.VAR_TELEPORT_STARTING_VEHICLES_NUMBER])
        for vid in self.departed:
            libsumo.vehicle.subscribe(vid, SUMO_VEHICLE_VARIABLES)
            self.infos[vid] = self._info(vid)
        states: dict[str, VehicleState] = {}
        for vid, r in libsumo.vehicle.getAllSubscriptionResults().items():
            x, y = r[libsumo.VAR_POSITION]
            states[vid] = VehicleState(
                vid,
                r[libsumo.VAR_LANE_ID],
                r[libsumo.VAR_LANEPOSITION],
                r[libsumo.VAR_SPEED],
                x,
                y,
                r[libsumo.VAR_ROUTE_INDEX],
                r[libsumo.VAR_ANGLE],
            )
        self.states = states
        return self.time

    def collisions(self) -> Sequence[tuple[str, str]]:
        """This step's collisions as (collider, victim); the same one recurs on later steps."""
        return tuple((c.collider, c.victim) for c in libsumo.simulation.getCollisions())

    def expected_vehicles(self) -> int:
        """Vehicles in the network or still to be inserted."""
        return libsumo.simulation.getMinExpectedNumber()

    def pending_vehicles(self) -> int:
        """Vehicles whose departure time passed but that could not be inserted yet."""
        return len(libsumo.simulation.getPendingVehicles())

    def close(self) -> None:
        """End the simulation: SUMO completes its output files (tripinfo) and closes them."""
        if self._open:
            self._open = False
            libsumo.close()  # harmless when the start itself failed

    # commands -----------------------------------------------------------------------------

    def set_speed_mode(self, vehicle: str, mode: int) -> None:
        libsumo.vehicle.setSpeedMode(vehicle, mode)

    def set_lane_change_mode(self, vehicle: str, mode: int) -> None:
        libsumo.vehicle.setLaneChangeMode(vehicle, mode)

    def set_speed(self, vehicle: str, speed: float) -> None:
        """Hold ``speed`` (reached within the vehicle's accel/decel limits); -1 hands back."""
        libsumo.vehicle.setSpeed(vehicle, speed)

    def slow_down(self, vehicle: str, speed: float, duration: float) -> None:
        """Change linearly to ``speed`` over ``duration`` seconds."""
        libsumo.vehicle.slowDown(vehicle, speed, duration)

    def next_via_lanes(self, vehicle: str) -> tuple[str, ...]:
        """The internal lanes of the vehicle's next links, as SUMO plans to take them."""
        return tuple(link[4] for link in libsumo.vehicle.getNextLinks(vehicle) if link[4])

    @staticmethod
    def _info(vid: str) -> VehicleInfo:
        v = libsumo.vehicle
        kin = Kinematics(
            accel=v.getAccel(vid),
            decel=v.getDecel(vid),
            emergency_decel=v.getEmergencyDecel(vid),
            max_speed=v.getMaxSpeed(vid),
            length=v.getLength(vid),
            min_gap=v.getMinGap(vid),
            width=v.getWidth(vid),
            speed_factor=v.getSpeedFactor(vid),
            tau=v.getTau(vid),
        )
        return VehicleInfo(
            vid, tuple(v.getRoute(vid)), v.getTypeID(vid), libsumo.simulation.getTime(), kin
        )
