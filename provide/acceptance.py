"""Acceptance methods: strict orderings over the proposals of one variable (7.2.3, eq. 7.4-7.10).

Every agent runs the same ordering on its own store; because the ordering is strict (ties are
broken by agent id, the lower id ranking higher), the same set of proposals yields the same
favourite everywhere, which is what the convergence argument of 7.4 needs.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from .methods import Acceptance
from .proposal import Proposal

#: A key over one proposal; larger keys rank higher. Ties are broken by agent id afterwards.
OrderingKey = Callable[[Proposal], Any]


@dataclass(frozen=True)
class Ordering:
    """A strict ordering relation <_o; ``key`` ranks proposals, agent id breaks ties.

    ``adopts`` is False only for collection (7.10), which never replaces its own proposal.
    """

    code: Acceptance
    key: OrderingKey
    adopts: bool = True
    name: str = field(default="custom", compare=False)

    def rank(self, proposal: Proposal) -> tuple[Any, int]:
        return (self.key(proposal), -proposal.agent)

    def favourite(self, proposals: Iterable[Proposal]) -> Proposal | None:
        """The highest-ranked proposal (the favourite of Definition 7.1), or None."""
        return max(proposals, key=self.rank, default=None)

    @staticmethod
    def by(key: OrderingKey, name: str = "custom") -> Ordering:
        """A user-defined strict ordering from a key function (higher keys win)."""
        return Ordering(Acceptance.CUSTOM, key, name=name)


HAPPENED_AFTER = Ordering(Acceptance.HAPPENED_AFTER, lambda p: p.lamport, name="happened-after")
MOST_RECENT = Ordering(Acceptance.MOST_RECENT, lambda p: p.decision_time, name="most-recent")
COLLECTION = Ordering(Acceptance.COLLECTION, lambda p: 0, adopts=False, name="collection")


def priority(priorities: Mapping[int, float], default: float = float("-inf")) -> Ordering:
    """Priority acceptance (7.9): the proposal of the agent with the highest priority wins."""
    table = dict(priorities)
    return Ordering(Acceptance.PRIORITY, lambda p: table.get(p.agent, default), name="priority")


def builtin(code: Acceptance) -> Ordering:
    """The ordering a remote proposal's acceptance code names, for variables not declared here.

    Priority and custom orderings need knowledge only the application has; until the variable
    is declared locally they collect (never adopt), which cannot create a conflict.
    """
    if code is Acceptance.HAPPENED_AFTER:
        return HAPPENED_AFTER
    if code is Acceptance.MOST_RECENT:
        return MOST_RECENT
    return COLLECTION


def accept(ordering: Ordering, own: Proposal | None, best: Proposal | None) -> Proposal | None:
    """The acceptance function P (eq. 7.5-7.6), given the favourite of the valid proposals.

    Returns the proposal whose value the local agent should adopt, or None when its own proposal
    stays (it is already the favourite, or the favourite carries the same value and expires no
    later, or the ordering never adopts).
    """
    if not ordering.adopts:
        return None
    if best is None or (own is not None and (best.agent == own.agent or
                                             (best.value == own.value and not _outlives(best, own)))):
        return None
    if own is not None and ordering.rank(best) <= ordering.rank(own):
        return None
    return best


def _outlives(a: Proposal, b: Proposal) -> bool:
    """``a`` stays valid longer than ``b``: adopting it renews a copy of the same value (a
    renewed lease), so that the copies do not all expire while the original stands."""
    if a.validity is None:
        return b.validity is not None
    return b.validity is not None and a.validity > b.validity
