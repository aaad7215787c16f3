"""No coordination: vehicles ignore right of way at junctions and drive on at full speed.

Speed mode 55 keeps safe following and the acceleration limits but drops SUMO's junction right
of way, and nothing takes its place, so crossing traffic collides. This controller exists to show
that collisions are real and that both collision counters see them.
"""

from __future__ import annotations

from traffic.controllers.base import Controller
from traffic.session import SPEED_MODE_OWN_RIGHT_OF_WAY


class Uncoordinated(Controller):
    """No coordination at all: right of way ignored, full speed (collisions are real)."""

    name = "none"
    speed_mode = SPEED_MODE_OWN_RIGHT_OF_WAY
