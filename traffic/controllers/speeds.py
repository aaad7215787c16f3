"""One speed command per vehicle and step, from the constraints of every junction it is at.

A vehicle can be at two junctions at once (leaving one, approaching the next on a grid); each
junction's rule gives a speed or no constraint, the vehicle is commanded the lowest, and SUMO gets
a call only when the command changes. A vehicle no junction constrains any more is handed back
to SUMO (``setSpeed(-1)``), still in the controller's speed mode.
"""

from __future__ import annotations

from collections.abc import Container
from dataclasses import dataclass, field

from traffic.controllers.base import VehicleCommands

__all__ = ["SpeedCommander"]


@dataclass
class SpeedCommander:
    commands: VehicleCommands
    commanded: dict[str, float] = field(default_factory=dict)
    _wanted: dict[str, float | None] = field(default_factory=dict)

    def want(self, vehicle: str, speed: float | None) -> None:
        """One junction's wish for this step (None: no constraint)."""
        if speed is None:
            self._wanted.setdefault(vehicle, None)
            return
        previous = self._wanted.get(vehicle)
        self._wanted[vehicle] = speed if previous is None else min(previous, speed)

    def apply(self, present: Container[str]) -> None:
        """Send this step's commands; ``present``: the vehicles still in the network."""
        wanted, self._wanted = self._wanted, {}
        for vehicle in [v for v in self.commanded if wanted.get(v) is None]:
            del self.commanded[vehicle]
            if vehicle in present:
                self.commands.set_speed(vehicle, -1.0)
        for vehicle, speed in wanted.items():
            if speed is None:
                continue
            previous = self.commanded.get(vehicle)
            if previous is None or abs(previous - speed) > 1e-3:
                self.commands.set_speed(vehicle, speed)
                self.commanded[vehicle] = speed
