"""Protocol tasks (8.3): state machines that transmit until every destination has answered.

A task owns the message identifiers of all its transmissions, so an answer to any copy, however
late, counts; it is resent to the destinations still pending after the resend time ``t_r``, and
gives up on them after the retry limit.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .proposal import Proposal


@dataclass(slots=True)
class Transmission:
    """Bookkeeping shared by every task: copies sent, who is still awaited, when to resend."""

    started: float
    pending: set[int]
    answered: set[int] = field(default_factory=set)
    lost: set[int] = field(default_factory=set)
    ids: dict[int, float] = field(default_factory=dict)
    resends: int = 0
    due: float = 0.0

    def answer(self, agent: int) -> bool:
        """Record an answer from ``agent``; True when nobody is pending any more."""
        if agent in self.pending:
            self.pending.discard(agent)
            self.answered.add(agent)
        return not self.pending

    def drop(self, agent: int) -> bool:
        """``agent`` left the team; True when nobody is pending any more."""
        if agent in self.pending:
            self.pending.discard(agent)
            self.lost.add(agent)
        return not self.pending


@dataclass(slots=True)
class CommandTask:
    """Distributes one own proposal: broadcast (``dest`` None) or a unicast engagement update."""

    name: str
    proposal: Proposal
    dest: int | None
    tx: Transmission


@dataclass(slots=True)
class AckTask:
    """A level-3 acknowledgement, resent until every receiver confirmed it with a short ack."""

    name: str
    origin: int
    lamport: int
    acked_id: int
    dest: int | None
    tx: Transmission


@dataclass(slots=True)
class RequestTask:
    """A remote read or write (7.3.5), resent until the target responds."""

    request: int
    target: int
    name: str
    write: bool
    value: Any
    validity: float | None
    tx: Transmission
