"""The three method families of a shared variable (7.2.2-7.2.4).

Their integer values are what travels on the wire, so they never change.
"""

from __future__ import annotations

from enum import IntEnum


class Distribution(IntEnum):
    """Consistency level L(x) of a variable: how much effort replication takes (7.2.2)."""

    LOCAL = 0
    FIRE_AND_FORGET = 1
    MONOTONIC_UPDATES = 2
    MONOTONIC_ACCEPTS = 3

    @property
    def acknowledged(self) -> bool:
        """Levels 2 and 3 answer every command with an acknowledgement."""
        return self >= Distribution.MONOTONIC_UPDATES


class Acceptance(IntEnum):
    """Which proposal an agent adopts as its own when others propose (7.2.3)."""

    HAPPENED_AFTER = 0
    MOST_RECENT = 1
    PRIORITY = 2
    COLLECTION = 3
    CUSTOM = 4


class Decision(IntEnum):
    """How a value is chosen from the replicated proposals (7.2.4)."""

    MAJORITY = 0
    UNANIMOUS = 1
    WEAK_AGREEMENT = 2
    OWN_PROPOSAL = 3
