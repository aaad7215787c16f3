"""Decision methods: choosing a variable's value from the replicated proposals (7.2.4).

A decision returns ``EMPTY`` when no value qualifies, which tells the application the decision
process is incomplete. Every decided value is supported by at least one proposal (7.1: only
non-trivial decisions), for user-defined methods too.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from .methods import Decision
from .proposal import EMPTY, Proposal


@dataclass(frozen=True, slots=True)
class DecisionView:
    """What a decision method may look at: valid proposals by agent, the team, who asks, and
    which agents acknowledged the asking agent's current own proposal (levels 2 and 3)."""

    agent: int
    proposals: Mapping[int, Proposal]
    team: frozenset[int]
    acknowledged: frozenset[int] = frozenset()

    @property
    def own(self) -> Proposal | None:
        return self.proposals.get(self.agent)


DecisionMethod = Callable[[DecisionView], Any]


def _agreed(view: DecisionView, voters: frozenset[int]) -> Any:
    """The value every voter proposes, or EMPTY if any voter proposes another or nothing."""
    own = view.own
    if own is None or own.empty:
        return EMPTY
    for agent in voters:
        proposal = view.proposals.get(agent)
        if proposal is None or proposal.value != own.value:
            return EMPTY
    return own.value


def unanimous(view: DecisionView) -> Any:
    """All agents in range, and every agent out of range whose proposal still stands, support
    the same value. An agent out of range that supports nothing (its proposal is empty) does not
    block the decision; one in range does, because it has not agreed."""
    standing = frozenset(a for a, p in view.proposals.items() if not p.empty)
    return _agreed(view, view.team | standing)


def weak_agreement(view: DecisionView) -> Any:
    """All agents currently in communication range support the same value."""
    return _agreed(view, view.team)


def majority(view: DecisionView) -> Any:
    """The value supported by more than half of the agents in range (agents without a proposal
    count as supporting nothing)."""
    groups: list[tuple[Any, int]] = []
    for agent in sorted(view.team):
        proposal = view.proposals.get(agent)
        if proposal is None or proposal.empty:
            continue
        for index, (value, count) in enumerate(groups):
            if value == proposal.value:
                groups[index] = (value, count + 1)
                break
        else:
            groups.append((proposal.value, 1))
    for value, count in groups:
        if 2 * count > len(view.team):
            return value
    return EMPTY


def own_proposal(view: DecisionView) -> Any:
    own = view.own
    return EMPTY if own is None else own.value


BUILTIN: dict[Decision, DecisionMethod] = {
    Decision.MAJORITY: majority,
    Decision.UNANIMOUS: unanimous,
    Decision.WEAK_AGREEMENT: weak_agreement,
    Decision.OWN_PROPOSAL: own_proposal,
}


def decide(method: Decision | DecisionMethod, view: DecisionView) -> Any:
    """Apply a built-in or user-defined decision method and enforce non-triviality."""
    function = BUILTIN[method] if isinstance(method, Decision) else method
    value = function(view)
    if value is EMPTY or any(p.value == value for p in view.proposals.values()):
        return value
    raise ValueError(f"decision method {getattr(function, '__name__', function)!r} returned "
                     f"{value!r}, which no proposal supports")
