"""Conflict detection on task assignments and the authority that resolves them (3.6.2).

Every agent allocates tasks on its own, so inconsistent beliefs can make agents disagree. An agent
folds each received plan tree into its assignment (a *message* change) and its own allocation may
change it back (a *utility* change); when such reversals alternate more than a threshold number of
times within a time window, or teammates keep reporting a different plan in the same place, the
agent assumes a conflict. It then asserts authority: it broadcasts its assignment for a while,
and every agent that it outranks adopts that assignment and stops adapting it (the Bully election
of 3.6.2; an agent receiving an assertion from an agent it outranks asserts its own instead).

Which agent outranks which is :class:`AuthorityOrder`. The dissertation names the lowest id in 9.4
and 9.6 but the highest in 3.6.2; ``LOWEST_ID`` is the default, ``HIGHEST_ID`` the alternative.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable


class AuthorityOrder(enum.Enum):
    """Which agent wins an authority election."""

    LOWEST_ID = "lowest-id"
    HIGHEST_ID = "highest-id"

    def outranks(self, a: int, b: int) -> bool:
        """Whether agent ``a`` has authority over agent ``b``."""
        return a < b if self is AuthorityOrder.LOWEST_ID else a > b

    def leader(self, agents: Iterable[int]) -> int:
        return min(agents) if self is AuthorityOrder.LOWEST_ID else max(agents)


class ChangeReason(enum.Enum):
    """Why an agent's belief about a teammate's entry point changed."""

    MESSAGE = "message"   # the teammate's plan tree said so
    UTILITY = "utility"   # this agent's own allocation decided so


class CycleDetector:
    """Counts allocation cycles of one running plan within a sliding time window."""

    __slots__ = ("window", "threshold", "_last", "_events")

    def __init__(self, window: float, threshold: int) -> None:
        self.window = window
        self.threshold = threshold
        self._last: dict[int, tuple[str | None, str | None, ChangeReason]] = {}
        self._events: list[float] = []

    def record(self, agent: int, old: str | None, new: str | None, reason: ChangeReason,
               now: float) -> None:
        """A change of ``agent``'s entry point from ``old`` to ``new``; a change that reverts the
        previous change of the other reason is a cycle."""
        last = self._last.get(agent)
        if last is not None and last[2] is not reason and new == last[0] and old == last[1]:
            self._events.append(now)
        self._last[agent] = (old, new, reason)

    def mismatch(self, now: float) -> None:
        """A newly received plan tree shows a different plan in this running plan's context."""
        self._events.append(now)

    def conflict(self, now: float) -> bool:
        """More cycles than the threshold within the window."""
        horizon = now - self.window
        if self._events and self._events[0] < horizon:
            self._events = [t for t in self._events if t >= horizon]
        return len(self._events) > self.threshold

    def reset(self) -> None:
        self._last.clear()
        self._events.clear()
