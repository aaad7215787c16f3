"""The election variable (12.2): the team picks exactly one of its members, and all learn whom.

It is the mutex's negotiation with every agent proposing at once, triggered by an outside event
(a team entering a plan). Each agent proposes itself as ``[round, candidate]`` with monotonic
accepts; within a round the proposal with the highest logical timestamp wins (happened-after,
ties to the lower agent id), so the conflicting proposals converge on one candidate (7.4), and
unanimous agreement makes an agent name the winner only once every known agent supports it. A
higher round outranks every older one: :meth:`Election.restart` elects anew, for example after the
winner left. Unanimity counts every agent known to the store, and proposals of agents that left
persist until their validity (7.5.3): give the election a ``lease`` if a vanished winner must not
block the next round forever (a standing result then also lapses after the lease, unless the
agents stand again).
"""

from __future__ import annotations

from typing import Any

from ..acceptance import Ordering
from ..methods import Decision, Distribution
from ..node import Node
from ..proposal import Proposal

#: The highest round a ballot may name: rounds count up by one, so an honest team never gets
#: near it, and a forged ballot cannot make the next round overflow the wire's integers.
MAX_ROUND = 2**48 - 1


def _ballot(value: Any) -> tuple[int, int] | None:
    if (isinstance(value, list) and len(value) == 2 and all(type(v) is int for v in value)
            and 1 <= value[0] <= MAX_ROUND and value[1] >= 1):
        return value[0], value[1]
    return None


def _rank(proposal: Proposal) -> tuple[int, int]:
    ballot = _ballot(proposal.value)
    return (0, 0) if ballot is None else (ballot[0], proposal.lamport)


#: Higher round first, then happened-after (12.2).
ELECTION_ORDER = Ordering.by(_rank, name="election")


class Election:
    def __init__(self, node: Node, name: str, lease: float | None = None) -> None:
        self.node = node
        self.name = name
        self.lease = lease
        node.declare(name, Distribution.MONOTONIC_ACCEPTS, ELECTION_ORDER, Decision.UNANIMOUS)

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
        validity = None if self.lease is None else self.node.sync_time(now) + self.lease
        self.node.propose(self.name, [round_, self.node.id], now, validity)

    def winner(self, now: float) -> int | None:
        """The elected agent once every known agent agrees, else None."""
        ballot = _ballot(self.node.decide(self.name, now))
        return None if ballot is None else ballot[1]
