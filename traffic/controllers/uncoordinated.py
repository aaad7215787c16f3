"""No coordination: vehicles ignore right of way at junctions and drive on at full speed.

Speed mode 55 keeps safe following and the acceleration limits but drops SUMO's junction right
of way, and nothing takes its place, so crossing traffic collides. ``none`` exists to show that
collisions are real and that both collision counters see them.

``free-flow`` is the same driving as a reference, not a controller: the time loss a demand has
when junction conflicts cost nothing (docs/traffic.md, "The free-flow bound"). SUMO runs it with
``--collision.action none``, so no collision handling of SUMO's can stop or remove a vehicle
(with ``warn`` and the default ``--collision.stoptime 0`` none does either, so its vehicles drive
exactly as ``none``'s); its overlaps are only seen by the occupancy check, and benchmarks keep
them out of every safety figure.
"""

from __future__ import annotations

from traffic.controllers.base import Controller
from traffic.session import SPEED_MODE_OWN_RIGHT_OF_WAY, CollisionAction


class Uncoordinated(Controller):
    """No coordination at all: right of way ignored, full speed (collisions are real)."""

    speed_mode = SPEED_MODE_OWN_RIGHT_OF_WAY


class FreeFlow(Uncoordinated):
    """The free-flow bound: as ``none``, with SUMO's collision handling off (a reference)."""

    collision_action = CollisionAction.NONE
