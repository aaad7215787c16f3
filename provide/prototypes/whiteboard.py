"""The whiteboard (12.1): one agent posts, the others read — the most elementary PROViDE use.

A pass destination in robot soccer changes at 30 Hz and is stale within a few seconds, so it is
posted fire-and-forget: waiting for acknowledgements of data that is outdated on arrival would
only add traffic, and the next post replaces a lost one. A "ball moved" flag is posted once and
every robot must get it, so it is posted with monotonic updates. Either way the readers adopt the
newest post (happened-after) and decide on their own proposal, which is then the whiteboard's
content.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..events import Change, ChangeCause
from ..methods import Acceptance, Decision, Distribution
from ..node import Node


class Whiteboard:
    """A shared value ``name``. ``reliable`` chooses monotonic updates over fire-and-forget;
    ``writer``, if given, is the only agent allowed to post (a single-writer whiteboard)."""

    def __init__(self, node: Node, name: str, reliable: bool = False, writer: int | None = None) -> None:
        self.node = node
        self.name = name
        self.writer = writer
        self.distribution = Distribution.MONOTONIC_UPDATES if reliable else Distribution.FIRE_AND_FORGET
        node.declare(name, self.distribution, Acceptance.HAPPENED_AFTER, Decision.OWN_PROPOSAL)

    def post(self, value: Any, now: float, validity: float | None = None) -> None:
        """Write ``value`` (``validity``: seconds from now after which it reads as empty)."""
        if self.writer is not None and self.node.id != self.writer:
            raise PermissionError(f"whiteboard {self.name} is written by agent {self.writer} only, "
                                  f"not by agent {self.node.id}")
        until = None if validity is None else self.node.sync_time(now) + validity
        self.node.propose(self.name, value, now, until)

    def read(self, now: float) -> Any:
        """The newest post this agent has received, or EMPTY."""
        return self.node.decide(self.name, now)

    def on_post(self, callback: Callable[[Any, int], None]) -> None:
        """Call ``callback(value, author)`` for every post arriving from another agent."""

        def arrived(change: Change) -> None:
            if change.cause is ChangeCause.REMOTE and change.agent != self.node.id and change.new is not None:
                if self.writer is None or change.agent == self.writer:
                    callback(change.new.value, change.agent)

        self.node.subscribe(self.name, arrived)

