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

#: Message ids remembered per proposal to tell duplicates from retransmissions. A sender sends
#: one proposal in many messages (its resends, and an acknowledgement to every command it
#: answers while the proposal stands); forgetting an old id only makes a late duplicate of it
#: count as a retransmission, which is answered once more.
SEEN_IDS = 32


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
    ids: dict[int, None]          # insertion-ordered: the oldest is forgotten first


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

    def is_new(self, proposal: Proposal) -> bool:
        """Whether :meth:`arrival` would classify ``proposal`` as new (without recording it)."""
        seen = self._seen.get(proposal.agent)
        return seen is None or proposal.lamport > seen.lamport

    def arrival(self, proposal: Proposal, msg_id: int | None) -> Arrival:
        """Classify a proposal from a message (``msg_id`` None for messages without one)."""
        seen = self._seen.get(proposal.agent)
        if seen is None or proposal.lamport > seen.lamport:
            self._seen[proposal.agent] = _Seen(proposal.lamport, {} if msg_id is None else {msg_id: None})
            return Arrival.NEW
        if proposal.lamport < seen.lamport:
            return Arrival.OUTPACED
        if msg_id is None or msg_id in seen.ids:
            return Arrival.DUPLICATE
        seen.ids[msg_id] = None
        if len(seen.ids) > SEEN_IDS:
            del seen.ids[next(iter(seen.ids))]
        return Arrival.RETRANSMISSION

    def forget(self, agent: int, *, restarted: bool = False) -> Proposal | None:
        """Drop ``agent``'s proposal and return it. Its duplicate record stays, so copies of it
        stay filtered, unless ``restarted``: its agent restarted and counts its messages afresh,
        so its duplicate-filter state and acknowledgement go too."""
        old = self.proposals.pop(agent, None)
        if restarted:
            self._seen.pop(agent, None)
            self.acknowledged.discard(agent)
        if self._favourite is not None and self._favourite.agent == agent:
            self._favourite = None
        return old

    def lamport_of(self, agent: int) -> int:
        proposal = self.proposals.get(agent)
        return 0 if proposal is None else proposal.lamport

    def subscribers_for(self, agent: int) -> list[Subscriber]:
        specific = self.agent_subscribers.get(agent)
        return self.subscribers + specific if specific else self.subscribers
