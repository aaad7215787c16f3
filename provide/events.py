"""What a node reports to its application besides variable changes."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from .proposal import Proposal


class ChangeCause(Enum):
    APPLICATION = "application"   # the local application proposed
    REMOTE = "remote"             # a command, acknowledgement or response brought it
    ACCEPTED = "accepted"         # the acceptance method adopted another proposal as own
    EXPIRED = "expired"           # its validity time passed
    WRITTEN = "written"           # a remote write request set the own proposal
    RESTARTED = "restarted"       # its agent restarted: the old run's proposal is void


@dataclass(frozen=True, slots=True)
class Change:
    """One proposal of a variable changed; ``new`` is None when it expired or its agent
    restarted (cause ``RESTARTED``)."""

    name: str
    agent: int
    old: Proposal | None
    new: Proposal | None
    cause: ChangeCause


class LeaveReason(Enum):
    TIMEOUT = "timeout"       # too many consecutive heartbeats missed (7.5.1)
    RETRIES = "retries"       # the retry limit of a transmission was exceeded (7.3.2)
    ANNOUNCED = "announced"   # the agent said goodbye
    FORGOTTEN = "forgotten"   # the local application said the agent left
    RESTARTED = "restarted"   # a packet of a new incarnation arrived: the old run is gone


@dataclass(frozen=True, slots=True)
class AgentJoined:
    agent: int
    time: float


@dataclass(frozen=True, slots=True)
class AgentLeft:
    agent: int
    time: float
    reason: LeaveReason


@dataclass(frozen=True, slots=True)
class Distributed:
    """A distribution task ended: every awaited agent acknowledged, or some did not.

    ``superseded`` is True when a newer own proposal replaced it before it finished.
    """

    name: str
    lamport: int
    acknowledged: frozenset[int]
    failed: frozenset[int]
    started: float
    finished: float
    superseded: bool = False

    @property
    def success(self) -> bool:
        return not self.failed and not self.superseded


@dataclass(frozen=True, slots=True)
class RequestDone:
    """A remote read or write (7.3.5) ended; ``proposal`` is the remote agent's answer."""

    request: int
    agent: int
    name: str
    ok: bool
    proposal: Proposal | None


Event = AgentJoined | AgentLeft | Distributed | RequestDone
