"""Task lists (12.3): producers add tasks, consumers remove them, agents merge lists when they meet.

Two variables under one scope, both with monotonic updates and collection acceptance (nobody
adopts another agent's proposal, so no explicit decision is needed): ``<scope>/items`` holds, per
agent, the tasks it holds — those it added, and those it took over — and ``<scope>/removed`` the
ids of the tasks it consumed or took over as consumed. The list is the union of all held tasks
minus the union of all removed ids. Agents out of range keep working on their own copies; when
they meet, engagement (7.5.4) sends each the other's proposals and the views merge. Both lists
only grow, so the bandwidth of production and consumption grows over time — the drawback the
dissertation names. Two agents out of range of each other may both consume the same task; guard a
task with a :class:`~provide.prototypes.mutex.Mutex` if it must be done once.

Restarts. A task id is ``(agent, incarnation, seq)``: a restarted producer numbers its tasks
from one again, and the incarnation keeps them apart from the old run's. When an agent restarts,
the others drop its old proposals (docs/provide.md, "Agents that restart"); the tasks and
removals those proposals held are facts, not intentions, so every agent that drops them takes
them over into its own proposals first. A task the old run had distributed is therefore neither
lost nor revived by the restart, and the restarted agent gets it back by engagement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from ..events import Change, ChangeCause
from ..methods import Acceptance, Decision, Distribution
from ..names import check_scope
from ..node import Node

TaskId = tuple[int, int, int]


@dataclass(frozen=True, slots=True)
class Task:
    """A task: ``agent``'s run ``incarnation`` added it as its ``seq``-th; ``payload`` says what
    to do."""

    agent: int
    incarnation: int
    seq: int
    payload: Any

    @property
    def id(self) -> TaskId:
        return self.agent, self.incarnation, self.seq


class TaskList:
    def __init__(self, node: Node, scope: str) -> None:
        scope = check_scope(scope)
        self.node = node
        self.items_name = f"{scope.rstrip('/')}/items"
        self.removed_name = f"{scope.rstrip('/')}/removed"
        self._held: dict[str, dict[TaskId, list[Any]]] = {self.items_name: {}, self.removed_name: {}}
        self._seq = 0
        self._now = -math.inf
        for name in (self.items_name, self.removed_name):
            node.declare(name, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION, Decision.OWN_PROPOSAL)
            node.subscribe(name, self._on_change)

    def add(self, payload: Any, now: float) -> TaskId:
        """Produce a task; returns its id."""
        self._seq += 1
        task: TaskId = (self.node.id, self.node.incarnation, self._seq)
        self._hold(self.items_name, [[*task, payload]], now)
        return task

    def consume(self, task: TaskId, now: float) -> bool:
        """Remove a task from the list; False if this agent does not see it (unknown or gone)."""
        if task not in {t.id for t in self.items(now)}:
            return False
        self._hold(self.removed_name, [list(task)], now)
        return True

    def items(self, now: float) -> list[Task]:
        """The merged list as this agent sees it, ordered by producer, run and sequence number."""
        self._time(now)
        gone = self.removed(now)
        tasks: dict[TaskId, Task] = {}
        for proposal in self.node.proposals(self.items_name, now).values():
            for entry in _entries(proposal.value, 4):
                task = _id(entry)
                if task is not None and task not in gone:
                    tasks[task] = Task(*task, entry[3])
        return [tasks[k] for k in sorted(tasks)]

    def removed(self, now: float) -> set[TaskId]:
        """Ids of every consumed task this agent knows of."""
        self._time(now)
        gone: set[TaskId] = set()
        for proposal in self.node.proposals(self.removed_name, now).values():
            for entry in _entries(proposal.value, 3):
                task = _id(entry)
                if task is not None:
                    gone.add(task)
        return gone

    def _time(self, now: float) -> None:
        if now > self._now:
            self._now = now

    def _hold(self, name: str, entries: list[list[Any]], now: float) -> None:
        """Add entries to the own proposal of ``name`` (each id once) and distribute it."""
        held = self._held[name]
        fresh = [e for e in entries if (task := _id(e)) is not None and task not in held]
        if not fresh:
            return
        for entry in fresh:
            held[_id(entry)] = entry                # type: ignore[index]
        self._time(now)
        self.node.propose(name, list(held.values()), self._now)

    def _on_change(self, change: Change) -> None:
        """A restarted agent's old proposal was dropped: take over what it held."""
        if change.cause is ChangeCause.RESTARTED and change.old is not None:
            width = 4 if change.name == self.items_name else 3
            # inside a callback the node is at its own current time, which self._now may trail
            self._hold(change.name, _entries(change.old.value, width), self._now)


def _id(entry: list[Any]) -> TaskId | None:
    agent, incarnation, seq = entry[0], entry[1], entry[2]
    if type(agent) is int and type(incarnation) is int and type(seq) is int:
        return agent, incarnation, seq
    return None


def _entries(value: Any, width: int) -> list[list[Any]]:
    """The well-formed entries of a list proposal; anything else is ignored."""
    if not isinstance(value, list):
        return []
    return [e for e in value if isinstance(e, list) and len(e) == width]
