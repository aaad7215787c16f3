"""Basic Paxos (12.5) built only on one PROViDE variable and its change subscription.

Every agent is proposer, acceptor and learner. Its own proposal for the variable *is* its Paxos
state, replicated to everyone by monotonic updates::

    [promised, accepted_ballot, accepted_value, ballot, phase, value]

``promised`` and ``accepted_*`` are the acceptor's record; ``ballot``, ``phase`` (0 idle, 1
prepare, 2 accept) and ``value`` are what the agent asks for as a proposer. Messages are implicit:
a proposer's prepare (phase 1) or accept request (phase 2) is its own proposal; an acceptor
answers in the change subscription, which runs before the acknowledgement is sent (7.3.7), by
updating its own proposal — so the acknowledgement already carries the promise. Each agent reads
the others' replicated states:

- acceptor: promise a prepare whose ballot exceeds ``promised``; accept an accept request whose
  ballot is at least ``promised``;
- proposer: with promises (``promised == ballot``) from a majority of the acceptors, move to
  phase 2 with the value of the highest ballot any of them accepted, or its own; a higher
  promise anywhere means it was pre-empted, and it stops until :meth:`Paxos.poll` retries with a
  higher ballot after a randomised back-off;
- learner: a value is chosen once a majority of acceptors show the same accepted ballot and value.

Ballots are unique: the counter in the high bits, the agent id in the low 16 bits (12.5). They
are at most :data:`MAX_BALLOT`; a state claiming a higher ballot is not a Paxos state and is
ignored, and a proposer that would have to exceed it (only a forged state can push it there; an
honest team needs 2**32 prepares) does not prepare.

Restarts. An acceptor must never forget what it promised or accepted: one that restarted empty
would promise and accept anew, and two majorities could choose different values. So an acceptor
given an :class:`AcceptorStore` writes its record there *before* the promise or accept leaves
(the subscription runs before the acknowledgement is sent, and the record is saved before the
new state is proposed), and a restarted agent reads it back. Its own ballots stay unique too,
because an agent always promises its own ballot, so the saved ``promised`` is at least the
highest ballot it ever used. :class:`FileAcceptorStore` keeps the record in a small file replaced
atomically (:func:`provide.durable.atomic_write`); :class:`MemoryAcceptorStore` is the same for
the simulated medium, where the store object outlives the simulated crash. Without a store an
acceptor's state is lost with its process: such an agent must not come back as an acceptor.
The peers drop a restarted agent's old replicated state (docs/provide.md, "Agents that
restart") and count it again once the restored state arrives.

Differences from the printed listings 12.1/12.2, which are sketches: the acceptance method is
collection, not the ordering of eq. 12.5, because adopting another agent's tuple as one's own
would overwrite the acceptor's record of what it promised and accepted, which Paxos must never
lose; and a value is learned by the classic rule (a majority accepted the same ballot) rather than
eq. 12.6. Safety does not depend on timing, loss, duplication or reordering; progress needs a
period in which one proposer's two phases complete without competition.
"""

from __future__ import annotations

import math
import random
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Protocol

import msgpack

from ..durable import atomic_write
from ..events import Change
from ..methods import Acceptance, Decision, Distribution
from ..node import Node

_ID_BITS = 16
#: The largest ballot (and promise) a state may carry: far inside the wire's integers, so that
#: ballots and the arithmetic on them never overflow.
MAX_BALLOT = 2**48 - 1


@dataclass(frozen=True, slots=True)
class PaxosState:
    """One agent's Paxos state, as carried in its proposal."""

    promised: int = 0
    accepted_ballot: int = 0
    accepted_value: Any = None
    ballot: int = 0
    phase: int = 0
    value: Any = None

    def encode(self) -> list[Any]:
        return [self.promised, self.accepted_ballot, self.accepted_value, self.ballot, self.phase, self.value]

    @staticmethod
    def decode(value: Any) -> PaxosState | None:
        if not isinstance(value, list) or len(value) != 6:
            return None
        promised, accepted_ballot, accepted_value, ballot, phase, proposed = value
        if (not all(type(v) is int and 0 <= v <= MAX_BALLOT for v in (promised, accepted_ballot, ballot))
                or phase not in (0, 1, 2)):
            return None
        return PaxosState(promised, accepted_ballot, accepted_value, ballot, phase, proposed)


@dataclass(frozen=True, slots=True)
class AcceptorRecord:
    """What an acceptor must keep across a restart: the highest ballot it promised and the
    ballot and value it accepted last."""

    promised: int = 0
    accepted_ballot: int = 0
    accepted_value: Any = None


class AcceptorStore(Protocol):
    """Durable storage of one acceptor's record; ``save`` returns once the record is durable."""

    def load(self) -> AcceptorRecord | None: ...

    def save(self, record: AcceptorRecord) -> None: ...


class MemoryAcceptorStore:
    """An :class:`AcceptorStore` in memory: on the simulated medium, hand the same object to the
    agent that replaces a crashed one."""

    def __init__(self) -> None:
        self.record: AcceptorRecord | None = None
        self.saves = 0

    def load(self) -> AcceptorRecord | None:
        return self.record

    def save(self, record: AcceptorRecord) -> None:
        self.record = record
        self.saves += 1


class FileAcceptorStore:
    """An :class:`AcceptorStore` in one small msgpack file, replaced atomically on every save."""

    _VERSION = 1

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    def load(self) -> AcceptorRecord | None:
        try:
            data = self.path.read_bytes()
        except FileNotFoundError:
            return None
        except OSError as error:
            raise ValueError(f"paxos acceptor file {self.path}: {error.strerror}") from None
        try:
            raw = msgpack.unpackb(data, raw=False, strict_map_key=False)
        except (ValueError, TypeError, msgpack.ExtraData):
            raw = None
        if (not isinstance(raw, list) or len(raw) != 4 or raw[0] != self._VERSION
                or not all(type(v) is int and v >= 0 for v in raw[1:3])):
            raise ValueError(f"paxos acceptor file {self.path} is not an acceptor record "
                             f"(version {self._VERSION}); refusing to start without the promises it held")
        return AcceptorRecord(raw[1], raw[2], raw[3])

    def save(self, record: AcceptorRecord) -> None:
        atomic_write(self.path, msgpack.packb([self._VERSION, record.promised, record.accepted_ballot,
                                               record.accepted_value], use_bin_type=True))


class Paxos:
    """Consensus on one value among the fixed set ``acceptors`` (majorities of it decide).

    ``propose(value, now)`` starts this agent as a proposer; ``learned`` is the chosen value once
    known (``chosen`` says whether it is). Call :meth:`poll` periodically (for example every
    100 ms) so that a pre-empted or stalled proposer retries after ``retry`` seconds. ``store``
    keeps the acceptor's record across restarts (see the module docstring).
    """

    def __init__(self, node: Node, name: str, acceptors: Iterable[int], retry: float = 0.5,
                 store: AcceptorStore | None = None) -> None:
        self.node = node
        self.name = name
        self.acceptors = frozenset(acceptors)
        if node.id not in self.acceptors:
            raise ValueError(f"paxos {name}: agent {node.id} is not among the acceptors {sorted(self.acceptors)}")
        self.retry = retry
        self.store = store
        record = None if store is None else store.load()
        self.state = PaxosState() if record is None else PaxosState(
            record.promised, record.accepted_ballot, record.accepted_value)
        self._published = record is None          # a restored record is proposed at the first step
        self.chosen = False
        self.learned: Any = None
        self._wanted: Any = None
        self._proposing = False
        self._next_retry = math.inf
        self._now = -math.inf
        self._rng = random.Random(node.config.seed * 7919 + node.id)
        self._listeners: list[Callable[[Any], None]] = []
        node.declare(name, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION, Decision.OWN_PROPOSAL)
        node.subscribe(name, self._on_change)

    @property
    def majority(self) -> int:
        return len(self.acceptors) // 2 + 1

    def on_learned(self, callback: Callable[[Any], None]) -> None:
        self._listeners.append(callback)

    def propose(self, value: Any, now: float) -> None:
        """Ask the team to choose ``value`` (another proposer's value may win instead)."""
        self._time(now)
        self._wanted = value
        self._proposing = True
        if not self.chosen:
            self._prepare()

    def poll(self, now: float) -> None:
        """Retry a proposal that has not been chosen ``retry`` seconds after its last move; an
        agent that sees accepted values but no majority on one ballot (a learner that missed
        the moment, for example after a restart) runs a round to learn the chosen value."""
        self._time(now)
        if not self.chosen and now >= self._next_retry and (self._proposing or self._accepted_seen()):
            self._prepare()
        elif not self._published:
            self._step(self.state)

    # ------------------------------------------------------------------ protocol

    def _time(self, now: float) -> None:
        if now > self._now:
            self._now = now

    def _states(self) -> dict[int, PaxosState]:
        states = {}
        for agent, proposal in self.node.proposals(self.name, self._now).items():
            if agent in self.acceptors and agent != self.node.id:
                state = PaxosState.decode(proposal.value)
                if state is not None:
                    states[agent] = state
        states[self.node.id] = self.state
        return states

    def _accepted_seen(self) -> bool:
        return any(s.accepted_ballot > 0 for s in self._states().values())

    def _prepare(self) -> None:
        highest = max((max(s.promised, s.ballot) for s in self._states().values()), default=0)
        ballot = ((highest >> _ID_BITS) + 1) << _ID_BITS | self.node.id
        self._next_retry = self._now + self.retry * self._rng.uniform(0.5, 1.5)
        if ballot > MAX_BALLOT:
            return
        self._step(replace(self.state, ballot=ballot, phase=1, value=None))

    def _on_change(self, change: Change) -> None:
        if change.agent != self.node.id:
            self._step(self.state)

    def _step(self, state: PaxosState) -> None:
        """Apply the acceptor, proposer and learner rules to the replicated states until nothing
        changes, then publish the own state if it changed."""
        before = self.state
        self.state = state
        others = self._states()
        changed = True
        while changed:
            changed = False
            for agent in sorted(others):
                request = others[agent] if agent != self.node.id else self.state
                updated = _acceptor(self.state, request)
                if updated != self.state:
                    self.state = updated
                    changed = True
            others[self.node.id] = self.state
            updated = self._proposer(others)
            if updated != self.state:
                self.state = updated
                others[self.node.id] = self.state
                changed = True
        self._learn(others)
        if self.state != before or not self._published:
            record = _record(self.state)
            if self.store is not None and record != _record(before):
                self.store.save(record)            # durable before the promise or accept leaves
            self._published = True
            self.node.propose(self.name, self.state.encode(), self._now)

    def _proposer(self, states: dict[int, PaxosState]) -> PaxosState:
        s = self.state
        if s.phase == 0 or self.chosen:
            return s if not self.chosen or s.phase == 0 else replace(s, phase=0)
        if any(t.promised > s.ballot for t in states.values()):
            self._next_retry = min(self._next_retry, self._now + self.retry * self._rng.uniform(0.5, 1.5))
            return replace(s, phase=0)                      # pre-empted: wait for poll()
        if s.phase == 1:
            promises = [t for t in states.values() if t.promised == s.ballot]
            if len(promises) >= self.majority:
                prior = max(promises, key=lambda t: t.accepted_ballot)
                if prior.accepted_ballot == 0 and not self._proposing:
                    return replace(s, phase=0)              # only learning: nothing accepted yet
                value = prior.accepted_value if prior.accepted_ballot > 0 else self._wanted
                self._next_retry = self._now + self.retry * self._rng.uniform(0.5, 1.5)
                return replace(s, phase=2, value=value)
        return s

    def _learn(self, states: dict[int, PaxosState]) -> None:
        if self.chosen:
            return
        votes: Counter[int] = Counter(t.accepted_ballot for t in states.values() if t.accepted_ballot > 0)
        for ballot, count in votes.items():
            if count >= self.majority:
                value = next(t.accepted_value for t in states.values() if t.accepted_ballot == ballot)
                self.chosen = True
                self.learned = value
                for listener in self._listeners:
                    listener(value)
                return
        if votes and self._next_retry == math.inf:        # accepted values, no majority yet
            self._next_retry = self._now + self.retry * self._rng.uniform(0.5, 1.5)


def _record(state: PaxosState) -> AcceptorRecord:
    return AcceptorRecord(state.promised, state.accepted_ballot, state.accepted_value)


def _acceptor(own: PaxosState, request: PaxosState) -> PaxosState:
    """The acceptor's answer to one proposer's state (its own included)."""
    if request.phase == 1 and request.ballot > own.promised:
        return replace(own, promised=request.ballot)
    if request.phase == 2 and request.ballot >= own.promised and own.accepted_ballot != request.ballot:
        return replace(own, promised=request.ballot, accepted_ballot=request.ballot,
                       accepted_value=request.value)
    return own
