"""The agents a prototype must still count: those in range now and those heard within a memory.

Agreement among "the agents in range" is only as good as the team estimate (7.5.1), and under
heavy loss a peer's heartbeats can be missed often enough that it drops out of the estimate for a
moment while it is still there and still deciding. A strict mutex or an election that then
agreed with the agents left in the estimate could grant a lock, or name a winner, that the absent
agent contradicts. So they also count every agent they have had in range, or heard a proposal
from, within ``memory`` seconds of synchronised time (a restarted one too: its new run acts before
its peers believe it); an agent that said goodbye (or that the application reported gone) is
forgotten at once.
"""

from __future__ import annotations

from ..events import AgentLeft, Change, ChangeCause, Event, LeaveReason
from ..node import Node


class RecentAgents:
    """When each agent was last in range, as one handle saw it (see the module docstring).

    The handle calls :meth:`listen` with its current local time on every use, and
    :meth:`on_change` from its change subscription; departures arrive as node events.
    """

    def __init__(self, node: Node, memory: float) -> None:
        self.node = node
        self.memory = memory
        self._heard: dict[int, float] = {}          # agent -> sync time it was last in range
        self._now = float("-inf")
        node.add_listener(self._on_event)

    def listen(self, now: float) -> None:
        """Remember the agents in range at local time ``now``, those whose restart the node has
        heard but not believed yet included."""
        if now > self._now:
            self._now = now
        sync = self.node.sync_time(self._now)
        for agent in self.node.team(self._now) | self.node.restarting(self._now):
            if agent != self.node.id:
                self._heard[agent] = sync

    @property
    def anyone(self) -> bool:
        """Whether any agent has been heard since the handle was created."""
        return bool(self._heard)

    def on_change(self, change: Change) -> None:
        """A proposal arrived: its agent was in range."""
        self.listen(self._now)
        if change.agent != self.node.id and change.cause is ChangeCause.REMOTE:
            self._heard[change.agent] = self.node.sync_time(self._now)

    def agents(self, sync: float) -> list[int]:
        """The agents in range and those heard within ``memory`` before synchronised time
        ``sync``, this one excluded."""
        recent = [a for a, t in self._heard.items() if sync - t < self.memory]
        return sorted(set(recent) | (self.node.team(self._now) - {self.node.id}))

    def _on_event(self, event: Event) -> None:
        if isinstance(event, AgentLeft):
            if event.reason in (LeaveReason.TIMEOUT, LeaveReason.RETRIES, LeaveReason.RESTARTED):
                # still there (a restarted agent's new run is heard, but believed only once it
                # persists, and acts meanwhile on what it hears): it counts for the memory
                self._heard[event.agent] = self.node.sync_time(self._now)
            else:                                    # said goodbye, or the application knows
                self._heard.pop(event.agent, None)
