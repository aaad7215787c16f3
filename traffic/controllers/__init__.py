"""Junction controllers, by the name scenarios and the command line use.

A new controller subclasses :class:`traffic.controllers.base.Controller` and is added to
:data:`CONTROLLERS`.
"""

from __future__ import annotations

from traffic.controllers.base import Controller
from traffic.controllers.mutex import ProvideMutex
from traffic.controllers.reservation import Reservation
from traffic.controllers.slots import ProvideSlots
from traffic.controllers.sumo import SumoPriority, SumoTlsActuated, SumoTlsStatic
from traffic.controllers.uncoordinated import FreeFlow, Uncoordinated

__all__ = ["CONTROLLERS", "Controller"]

CONTROLLERS: dict[str, type[Controller]] = {
    cls.name: cls
    for cls in (SumoPriority, SumoTlsStatic, SumoTlsActuated, Reservation, Uncoordinated,
                FreeFlow, ProvideMutex, ProvideSlots)
}
