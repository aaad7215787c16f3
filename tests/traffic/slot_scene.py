"""A hand-built `cross` junction for the slot strategy's unit tests: a few vehicles, their
approaches and beliefs, and a node that holds exactly the slots a test gives it (no SUMO, no
radio)."""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Any

from networks import network
from traffic.controllers.base import ControlContext
from traffic.controllers.slots import ProvideSlots, Slot, SlotStrategy
from traffic.crossing import VehicleBeliefs
from traffic.geometry import NetworkGeometry
from traffic.occupancy import EntryPlan, Kinematics, Window
from traffic.scenario import RadioConfig
from traffic.session import VehicleInfo
from traffic.zones import Approach

CAR = Kinematics(accel=2.6, decel=4.5, emergency_decel=9.0, max_speed=50.0, length=5.0, min_gap=2.5)
CROSS = NetworkGeometry.from_net_file(network("cross").net_file())
NS, WE = CROSS.links["C:1"], CROSS.links["C:10"]        # north to south, west to east: they cross
NW = CROSS.links["C:0"]                                  # north, turning right
VAR = "/junction/C/slots"


@dataclass
class Proposal:
    value: Any
    lamport: int


class Node:
    """The part of a PROViDE node the strategy reads: its id, the clock, the replicated slots."""

    def __init__(self, agent: int, proposals: dict[int, Proposal]) -> None:
        self.id = agent
        self._proposals = proposals

    def proposals(self, name: str, now: float) -> dict[int, Proposal]:
        assert name == VAR
        return self._proposals

    def sync_time(self, now: float) -> float:
        return now


def strategy(vehicles: list[str], **params: Any) -> SlotStrategy:
    infos = {v: VehicleInfo(v, ("N2C", "C2S"), "car", 0.0, CAR) for v in vehicles}
    context = ControlContext(CROSS, None, None, random.Random(0), 0.1, 150.0, RadioConfig(), infos)  # type: ignore[arg-type]
    return SlotStrategy(ProvideSlots.Params(**params), context)


def on(link: Any, vehicle: str, distance: float, speed: float = 0.0) -> Approach:
    return Approach(vehicle, "C", link.from_lane, link, distance, speed)


def beliefs(s: SlotStrategy, me: Approach, node: Node, leader: Approach | None = None,
            followers: tuple[Approach, ...] = ()) -> VehicleBeliefs:
    b = VehicleBeliefs(vehicle=me.vehicle, junction="C", node=node, kinematics=CAR, geometry=CROSS,  # type: ignore[arg-type]
                       step=0.1, strategy=s, approach=me, leader=leader, followers=followers)
    b.local_now = 0.0
    return b


def slot(vehicle: str, link: Any, time: float, speed: float = 2.0, *, first: int | None = None,
         committed: bool = False, members: int = 0, tail: tuple[Window, ...] = ()) -> Slot:
    plan = EntryPlan(link.id, time, speed, 13.89, CAR.accel)
    return Slot(vehicle, link.id, time, speed, 13.89, CAR.accel, CAR.length, committed, first,
                plan.windows(CROSS.spans(link.id), CAR.length), members, tail)


def queue(link: Any, prefix: str, n: int, start: float = 7.5) -> tuple[Approach, ...]:
    """``n`` vehicles standing bumper to bumper behind a vehicle at the line."""
    return tuple(on(link, f"{prefix}{i}", start + 7.5 * (i - 1)) for i in range(1, n + 1))
