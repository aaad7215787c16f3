"""The whiteboard (12.1): one agent posts, the others read — the most elementary PROViDE use.

A pass destination in robot soccer changes at 30 Hz and is stale within a few seconds, so it is
posted fire-and-forget: waiting for acknowledgements of data that is outdated on arrival would
only add traffic, and the next post replaces a lost one. A "ball moved" flag is posted once and
every robot must get it, so it is posted with monotonic updates. Either way the readers adopt the
newest post (happened-after) and decide on their own proposal, which is then the whiteboard's
content.

A single-writer whiteboard (``writer`` given) is read from the writer's proposal alone: its
readers never adopt (collection) and decide on the writer's valid proposal (:class:`WriterPost`),
so a proposal another agent makes for the variable, through :meth:`Whiteboard.post`'s check or
around it with :meth:`Node.propose`, is held as that agent's proposal and never read.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ..acceptance import COLLECTION
from ..decision import DecisionView
from ..events import Change, ChangeCause
from ..methods import Acceptance, Decision, Distribution
from ..node import Node
from ..proposal import EMPTY


@dataclass(frozen=True)
class WriterPost:
    """The decision method of a single-writer whiteboard: the writer's valid proposal, or EMPTY."""

    writer: int

    def __call__(self, view: DecisionView) -> Any:
        proposal = view.proposals.get(self.writer)
        return EMPTY if proposal is None else proposal.value


class Whiteboard:
    """A shared value ``name``. ``reliable`` chooses monotonic updates over fire-and-forget;
    ``writer``, if given, is the only agent allowed to post (a single-writer whiteboard)."""

    def __init__(self, node: Node, name: str, reliable: bool = False, writer: int | None = None) -> None:
        self.node = node
        self.name = name
        self.writer = writer
        self.distribution = Distribution.MONOTONIC_UPDATES if reliable else Distribution.FIRE_AND_FORGET
        if writer is None:
            node.declare(name, self.distribution, Acceptance.HAPPENED_AFTER, Decision.OWN_PROPOSAL)
        else:
            node.declare(name, self.distribution, COLLECTION, WriterPost(writer))

    def post(self, value: Any, now: float, validity: float | None = None) -> None:
        """Write ``value`` (``validity``: seconds from now after which it reads as empty)."""
        if self.writer is not None and self.node.id != self.writer:
            raise PermissionError(f"whiteboard {self.name} is written by agent {self.writer} only, "
                                  f"not by agent {self.node.id}")
        until = None if validity is None else self.node.sync_time(now) + validity
        self.node.propose(self.name, value, now, until)

    def read(self, now: float) -> Any:
        """The newest post this agent has received (of the writer, if there is one), or EMPTY."""
        return self.node.decide(self.name, now)

    def on_post(self, callback: Callable[[Any, int], None]) -> None:
        """Call ``callback(value, author)`` for every post arriving from another agent."""

        def arrived(change: Change) -> None:
            if change.cause is ChangeCause.REMOTE and change.agent != self.node.id and change.new is not None:
                if self.writer is None or change.agent == self.writer:
                    callback(change.new.value, change.agent)

        self.node.subscribe(self.name, arrived)

