"""Incarnations: which run of an agent a packet comes from (docs/provide.md, "Agents that restart").

An agent that crashes and restarts keeps its id but loses its memory. Every packet carries the
sender's *incarnation*, a number naming its current run, so that a peer sees a restart in the
new run's packets (believed once they persist, see :class:`Incarnations`), drops everything it
counted from the old run and engages the newcomer (7.5.4) instead of counting support that no
longer exists.

Where the number comes from is the transport's business (the protocol never reads a clock,
docs/design.md, "Protocol code without I/O"): on the simulated medium it is a constructor
argument of the node; a real agent takes :func:`at_start`, the wall clock at start in
nanoseconds, raised above the last incarnation recorded in a state directory when one is given. The clock alone makes every run larger than the
previous one as long as the clock does not go back by more than the previous run lasted; the
durable counter alone would repeat a number if its file were lost. Together they fail only when
both do, and even then nobody is locked out (see :class:`Incarnations`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from enum import Enum
from pathlib import Path

from .durable import atomic_write

#: The largest incarnation the wire format carries (a msgpack int64).
MAX_INCARNATION = 2**63 - 1


def at_start(agent: int, state_dir: str | Path | None = None,
             clock: Callable[[], int] = time.time_ns) -> int:
    """The incarnation of an agent starting now: the wall clock in nanoseconds, and with
    ``state_dir`` at least one more than the incarnation recorded there by the previous run, which
    is then replaced (durably, before the agent sends anything) by the new one."""
    incarnation = max(clock(), 1)
    if state_dir is not None:
        path = Path(state_dir) / f"agent-{agent}.incarnation"
        try:
            text = path.read_text(encoding="ascii").strip()
        except FileNotFoundError:
            text = ""
        except OSError as error:
            raise ValueError(f"incarnation file {path}: {error.strerror}") from None
        if text:
            if not text.isdigit() or not 1 <= int(text) < MAX_INCARNATION:
                raise ValueError(f"incarnation file {path}: {text[:40]!r} is not an incarnation")
            incarnation = max(incarnation, int(text) + 1)
        atomic_write(path, f"{incarnation}\n".encode("ascii"))
    return min(incarnation, MAX_INCARNATION)


class Seen(Enum):
    """How a packet's incarnation relates to what the receiver knows of its sender."""

    CURRENT = "current"      # the run the receiver knows (or the first it hears of)
    RESTARTED = "restarted"  # a new run, believed: whatever the old one said is void
    SUSPECT = "suspect"      # the first packet of another run: the known run's word is void,
                             # the packet is dropped
    PENDING = "pending"      # another run, not believed yet: the packet is dropped
    STALE = "stale"          # an older run: the packet is dropped


class Incarnations:
    """The incarnation of every peer this node has heard, and the rule that classifies packets.

    Another incarnation than the known one is believed only once packets carrying it have kept
    coming, with no pause longer than ``persistence`` seconds and none of the known run's in
    between, for ``persistence`` seconds; until then they are dropped. One corrupted or forged
    packet is a spike, like a Lamport time far ahead (provide/limits.py), and must not lock the
    agent's real run out; a restarted agent sends on, its old run is silent, and it is believed
    after that time. But from the first packet of another run on, the known run's word must not
    count any more (the agent may have restarted and forgotten it: an old vote or lock support
    still counted while its new run acts is two winners, or two holders), so that packet is
    :attr:`Seen.SUSPECT` and the node voids what the known run said; if the known run speaks
    again, it is current again and is engaged like a newcomer. A lower incarnation while the
    known run is in the team estimate is a late packet of an older run and is dropped at once;
    once the known run has left the estimate (nothing heard from it for the team timeout), a
    lower one is a candidate like a higher one, so a restarted agent whose clock went back is
    not locked out for good.
    """

    def __init__(self, persistence: float) -> None:
        self.persistence = persistence
        self._current: dict[int, int] = {}
        self._candidates: dict[int, tuple[int, float, float]] = {}   # agent -> (incarnation, since, last)

    def of(self, agent: int) -> int | None:
        """The incarnation of ``agent`` this node believes, None before the first packet."""
        return self._current.get(agent)

    def forget(self, agent: int) -> None:
        """Drop what is known of ``agent`` (the node forgets the peer): its next packet is a
        first one."""
        self._current.pop(agent, None)
        self._candidates.pop(agent, None)

    def pending(self, now: float) -> frozenset[int]:
        """The agents whose other run was heard within ``persistence`` before ``now`` and is not
        believed yet."""
        if not self._candidates:
            return frozenset()
        for agent in [a for a, c in self._candidates.items() if now - c[2] > self.persistence]:
            del self._candidates[agent]         # paused: a next packet starts afresh anyway
        return frozenset(self._candidates)

    def classify(self, agent: int, incarnation: int, present: bool, now: float) -> Seen:
        """Classify a packet of ``agent``'s run ``incarnation`` received at local time ``now``,
        and record a restart once believed; ``present`` says whether the known run is still in
        the team estimate."""
        current = self._current.get(agent)
        if current is None:
            self._current[agent] = incarnation
            return Seen.CURRENT
        if incarnation == current:
            self._candidates.pop(agent, None)       # the known run speaks: a spike ends
            return Seen.CURRENT
        if incarnation < current and present:
            return Seen.STALE
        candidate = self._candidates.get(agent)
        fresh = candidate is None or candidate[0] != incarnation or now - candidate[2] > self.persistence
        candidate = (incarnation, now, now) if fresh else (incarnation, candidate[1], now)
        if now - candidate[1] < self.persistence:
            self._candidates[agent] = candidate
            return Seen.SUSPECT if fresh else Seen.PENDING
        self._current[agent] = incarnation
        self._candidates.pop(agent, None)
        return Seen.RESTARTED
