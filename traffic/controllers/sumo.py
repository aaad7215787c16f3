"""Baselines where SUMO itself controls the junction (speed mode 31: right of way, red lights)."""

from __future__ import annotations

from networks import Variant
from traffic.controllers.base import Controller


class SumoPriority(Controller):
    """SUMO's right of way by road priority on the priority variant of the net."""

    variant = Variant.PRIORITY


class SumoTlsStatic(Controller):
    """netconvert's fixed-time traffic-light program."""

    variant = Variant.TLS_STATIC


class SumoTlsActuated(Controller):
    """Vehicle-actuated traffic lights (phases extended while detectors see traffic)."""

    variant = Variant.TLS_ACTUATED
