"""The data store: shared variables and the proposals replicated into them (8.6)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum

from .acceptance import Ordering
from .decision import DecisionMethod
from .events import Change
from .methods import Decision, Distribution
from .proposal import Proposal

Subscriber = Callable[[Change], None]


@dataclass(frozen=True)
class VariableSpec:
    """How one variable is negotiated: its distribution, acceptance and decision methods."""

    distribution: Distribution
    ordering: Ordering
    decision: Decision | DecisionMethod


class Arrival(Enum):
    """How a received proposal relates to the replica already held (8.3 duplicate filtering)."""

    NEW = "new"                    # newer logical time: store it
    RETRANSMISSION = "retransmit"  # same logical time, new message id: the ack was lost
    DUPLICATE = "duplicate"        # the very same message again
    OUTPACED = "outpaced"          # older than the replica: a newer message overtook it


@dataclass(slots=True)
class _Seen:
    lamport: int
    ids: set[int]


@dataclass
class Variable:
    name: str
    spec: VariableSpec
    declared: bool
    proposals: dict[int, Proposal] = field(default_factory=dict)
    subscribers: list[Subscriber] = field(default_factory=list)
    agent_subscribers: dict[int, list[Subscriber]] = field(default_factory=dict)
    acknowledged: set[int] = field(default_factory=set)
    """Agents that acknowledged the current own proposal; emptied when it changes."""
    undistributed: int | None = None
    """Lamport time of an own proposal adopted at level 3 that no message has carried yet."""
    carried: set[int] = field(default_factory=set)
    """Agents a level-3 acknowledgement of an engagement update carried the current own proposal
    to; emptied when it changes."""
    _seen: dict[int, _Seen] = field(default_factory=dict)
    _favourite: Proposal | None = None

    def put(self, proposal: Proposal, sync_now: float) -> Proposal | None:
        """Store ``proposal`` (replacing that agent's), keep the cached favourite; return the old.

        Only the changed proposal can overtake the favourite, so the cache is updated in O(1);
        it is rebuilt lazily when the favourite itself was lowered or replaced.
        """
        old = self.proposals.get(proposal.agent)
        self.proposals[proposal.agent] = proposal
        best = self._favourite
        if best is not None:
            rank = self.spec.ordering.rank
            if not best.valid_at(sync_now):
                best = None
            elif best.agent == proposal.agent:
                best = proposal if proposal.valid_at(sync_now) and rank(proposal) >= rank(best) else None
            elif proposal.valid_at(sync_now) and rank(proposal) > rank(best):
                best = proposal
        self._favourite = best
        return old

    def favourite(self, sync_now: float) -> Proposal | None:
        """The highest-ranked valid proposal (Definition 7.1)."""
        best = self._favourite
        if best is not None and best.valid_at(sync_now) and self.proposals.get(best.agent) is best:
            return best
        best = self.spec.ordering.favourite(p for p in self.proposals.values() if p.valid_at(sync_now))
        self._favourite = best
        return best

    def respecify(self, spec: VariableSpec) -> None:
        self.spec = spec
        self._favourite = None

    def arrival(self, proposal: Proposal, msg_id: int | None) -> Arrival:
        """Classify a proposal from a message (``msg_id`` None for messages without one)."""
        seen = self._seen.get(proposal.agent)
        if seen is None or proposal.lamport > seen.lamport:
            self._seen[proposal.agent] = _Seen(proposal.lamport, set() if msg_id is None else {msg_id})
            return Arrival.NEW
        if proposal.lamport < seen.lamport:
            return Arrival.OUTPACED
        if msg_id is None or msg_id in seen.ids:
            return Arrival.DUPLICATE
        seen.ids.add(msg_id)
        return Arrival.RETRANSMISSION

    def forget(self, agent: int) -> Proposal | None:
        """Drop ``agent``'s proposal with its duplicate-filter state and acknowledgement (its
        agent restarted); return the dropped proposal."""
        old = self.proposals.pop(agent, None)
        self._seen.pop(agent, None)
        self.acknowledged.discard(agent)
        self.carried.discard(agent)
        if self._favourite is not None and self._favourite.agent == agent:
            self._favourite = None
        return old

    def lamport_of(self, agent: int) -> int:
        proposal = self.proposals.get(agent)
        return 0 if proposal is None else proposal.lamport

    def subscribers_for(self, agent: int) -> list[Subscriber]:
        specific = self.agent_subscribers.get(agent)
        return self.subscribers + specific if specific else self.subscribers
