"""The election variable (12.2): the team picks exactly one of its members, and all learn whom.

It is the mutex's negotiation with every agent proposing at once, triggered by an outside event
(a team entering a plan). Each agent proposes itself as ``[round, candidate, stood]`` with
monotonic accepts, ``stood`` being the Lamport time of the candidacy; within a round the newest
candidacy wins (happened-after, ties to the lower candidate id), so the conflicting proposals
converge on one candidate (7.4), and unanimous agreement makes an agent name the winner only
once every known agent supports it. The order ranks the candidacy, not the copy: 12.2 ranks each
proposal by its own Lamport time, but an adopted copy gets a new one, so under loss an agent
could move back and forth between two candidates while the team converged, and two agents could
name different winners for a moment (seen at 43 % loss). Ranked by the candidacy, an agent's
support only ever moves up, so two agents that know each other never name different winners. A
higher round outranks every older one: :meth:`Election.restart` elects anew, for example after the
winner left. Unanimity counts every agent known to the store, and proposals of agents that left
persist until their validity (7.5.3): give the election a ``lease`` if a vanished winner must not
block the next round forever (a standing result then also lapses after the lease, unless the
agents stand again).

A newly started agent (a restarted one included: its memory is gone) names nobody for ``settle``
seconds after the handle's creation: its store is still empty, and unanimity over an empty store
would make it name itself. Meanwhile the others engage it (7.5.4) and it adopts the round's
favourite. And an agent names a winner only when every agent it has had in range within
``memory`` (default ten heartbeat periods) supports it too (:mod:`.recent`): under heavy loss a
peer can drop out of the team estimate for a moment while it still names another candidate. An
agent that has heard nobody at all names a winner only once it has lived for ``memory``: until
then it cannot tell being alone from not having heard the team yet (a newcomer's memory is empty
because it did not exist, not because nobody was there). After that it decides alone, as any
agent cut off from its team for that long does.
"""

from __future__ import annotations

from typing import Any

from ..acceptance import Ordering
from ..methods import Decision, Distribution
from ..node import Node
from ..proposal import Proposal
from .recent import RecentAgents

#: The highest round a ballot may name: rounds count up by one, so an honest team never gets
#: near it, and a forged ballot cannot make the next round overflow the wire's integers.
MAX_ROUND = 2**48 - 1


def _ballot(value: Any) -> tuple[int, int, int] | None:
    """``(round, candidate, stood)`` of an election proposal, None for anything else."""
    if (isinstance(value, list) and len(value) == 3 and all(type(v) is int for v in value)
            and 1 <= value[0] <= MAX_ROUND and value[1] >= 1 and value[2] >= 0):
        return value[0], value[1], value[2]
    return None


def _rank(proposal: Proposal) -> tuple[int, int, int]:
    ballot = _ballot(proposal.value)
    return (0, 0, 0) if ballot is None else (ballot[0], ballot[2], -ballot[1])


#: Higher round first, then the newer candidacy (happened-after, 12.2), then the lower candidate.
ELECTION_ORDER = Ordering.by(_rank, name="election")


class Election:
    """One agent's handle on the election ``name``; ``settle`` defaults to three heartbeat
    periods from ``now`` (or from the first call, if ``now`` is not given), ``memory`` to ten."""

    def __init__(self, node: Node, name: str, lease: float | None = None, settle: float | None = None,
                 now: float | None = None, memory: float | None = None) -> None:
        self.node = node
        self.name = name
        self.lease = lease
        period = node.config.heartbeat_period
        self.settle = 3.0 * period if settle is None else settle
        self.memory = 10.0 * period if memory is None else memory
        self._created = now
        node.declare(name, Distribution.MONOTONIC_ACCEPTS, ELECTION_ORDER, Decision.UNANIMOUS)
        self._recent = RecentAgents(node, self.memory)
        node.subscribe(name, self._recent.on_change)

    def round(self, now: float) -> int:
        """The highest round among the valid proposals (0 before any)."""
        rounds = [b[0] for p in self.node.proposals(self.name, now).values() if (b := _ballot(p.value))]
        return max(rounds, default=0)

    def start(self, now: float) -> int:
        """Stand as a candidate in the current round (the first round if there is none)."""
        round_ = max(self.round(now), 1)
        self._stand(round_, now)
        return round_

    def restart(self, now: float) -> int:
        """Open a new round and stand in it (in the last one, once :data:`MAX_ROUND` is reached)."""
        round_ = min(self.round(now) + 1, MAX_ROUND)
        self._stand(round_, now)
        return round_

    def _stand(self, round_: int, now: float) -> None:
        self.settled(now)
        validity = None if self.lease is None else self.node.sync_time(now) + self.lease
        # the proposal's Lamport time is the node's next tick: the candidacy's time
        self.node.propose(self.name, [round_, self.node.id, self.node.lamport + 1], now, validity)

    def settled(self, now: float) -> bool:
        """True once the handle is older than ``settle`` (and than ``memory`` while it has heard
        nobody): before, :meth:`winner` names nobody."""
        if self._created is None:
            self._created = now
        self._recent.listen(now)
        age = now - self._created
        return age >= self.settle and (self._recent.anyone or age >= self.memory)

    def winner(self, now: float) -> int | None:
        """The elected agent once every known agent, and every agent in range within ``memory``,
        agrees (and the handle has settled), else None."""
        if not self.settled(now):
            return None
        decided = self.node.decide(self.name, now)
        proposals = self.node.proposals(self.name, now)
        sync = self.node.sync_time(now)
        if any(agent not in proposals or proposals[agent].value != decided
               for agent in self._recent.agents(sync)):
            return None
        ballot = _ballot(decided)
        return None if ballot is None else ballot[1]
