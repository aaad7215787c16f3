"""Causally dependent decisions (12.4): is the decision on ``y`` made after the one on ``x``?

``y`` depends causally on ``x`` when the decided value of ``x`` happened before the value of
``y`` (Lamport): nobody may infer ``y`` before ``x`` is negotiated. With Lamport times this is
checkable from the store alone. The decision of ``x`` entered the team with its winner's proposal
VP_w(x), the earliest proposal supporting D(x); every agent that processed it had its logical
clock pushed past Lt(VP_w(x)) (Lamport's rule, 7.2.1), so each of its later proposals carries a
larger time. Eq. 12.4 then reads: D(y) is causally valid after D(x) when

    Lt(D(x)) < Lt(VP_a(y))   for every agent a proposing for y,

and both are decided. The test is necessary, not sufficient, for causality, as Lamport times are;
a new proposal for ``x`` that changes its decision invalidates D(y) at once, because its winner is
then newer than the proposals for ``y``. For the own-proposal decision method eq. 12.1 is the
special case of comparing the highest-ranked proposals.
"""

from __future__ import annotations

from typing import Any

from ..node import Node
from ..proposal import EMPTY


def decision_lamport(node: Node, name: str, now: float) -> int | None:
    """Lt(D(x)): the logical time of the earliest valid proposal supporting the decision of
    ``name`` (the winner's proposal VP_w), or None while nothing is decided."""
    decided = node.decide(name, now)
    if decided is EMPTY:
        return None
    times = [p.lamport for p in node.proposals(name, now).values() if p.value == decided]
    return min(times) if times else None


def causally_after(node: Node, x: str, y: str, now: float) -> bool:
    """True when ``y``'s decision is valid as a decision made after ``x``'s (eq. 12.4)."""
    x_time = decision_lamport(node, x, now)
    if x_time is None or node.decide(y, now) is EMPTY:
        return False
    proposals = node.proposals(y, now)
    return bool(proposals) and all(p.lamport > x_time for p in proposals.values())


def dependent_decision(node: Node, x: str, y: str, now: float) -> Any:
    """``y``'s decided value if it is causally after ``x``'s, else EMPTY."""
    return node.decide(y, now) if causally_after(node, x, y, now) else EMPTY
