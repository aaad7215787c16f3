"""Task lists (12.3): producers add tasks, consumers remove them, agents merge lists when they meet.

Two variables under one scope, both with monotonic updates and collection acceptance (nobody
adopts another agent's proposal, so no explicit decision is needed): ``<scope>/items`` holds, per
agent, the tasks it added, and ``<scope>/removed`` the ids of the tasks it consumed. The list is
the union of all added tasks minus the union of all removed ids. Agents out of range keep working
on their own copies; when they meet, engagement (7.5.4) sends each the other's proposals and the
views merge. Both lists only grow, so the bandwidth of production and consumption grows over
time — the drawback the dissertation names. Two agents out of range of each other may both
consume the same task; guard a task with a :class:`~provide.prototypes.mutex.Mutex` if it must be
done once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..methods import Acceptance, Decision, Distribution
from ..names import check_scope
from ..node import Node

TaskId = tuple[int, int]


@dataclass(frozen=True, slots=True)
class Task:
    """A task: ``agent`` added it as its ``seq``-th, ``payload`` says what to do."""

    agent: int
    seq: int
    payload: Any

    @property
    def id(self) -> TaskId:
        return self.agent, self.seq


class TaskList:
    def __init__(self, node: Node, scope: str) -> None:
        scope = check_scope(scope)
        self.node = node
        self.items_name = f"{scope.rstrip('/')}/items"
        self.removed_name = f"{scope.rstrip('/')}/removed"
        for name in (self.items_name, self.removed_name):
            node.declare(name, Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION, Decision.OWN_PROPOSAL)
        self._added: list[list[Any]] = []
        self._removed: list[list[int]] = []

    def add(self, payload: Any, now: float) -> TaskId:
        """Produce a task; returns its id."""
        seq = len(self._added) + 1
        self._added.append([self.node.id, seq, payload])
        self.node.propose(self.items_name, self._added, now)
        return self.node.id, seq

    def consume(self, task: TaskId, now: float) -> bool:
        """Remove a task from the list; False if this agent does not see it (unknown or gone)."""
        if task not in {t.id for t in self.items(now)}:
            return False
        self._removed.append([task[0], task[1]])
        self.node.propose(self.removed_name, self._removed, now)
        return True

    def items(self, now: float) -> list[Task]:
        """The merged list as this agent sees it, ordered by producer and sequence number."""
        gone = self.removed(now)
        tasks: dict[TaskId, Task] = {}
        for proposal in self.node.proposals(self.items_name, now).values():
            for entry in _entries(proposal.value, 3):
                if type(entry[0]) is int and type(entry[1]) is int and (entry[0], entry[1]) not in gone:
                    tasks[(entry[0], entry[1])] = Task(entry[0], entry[1], entry[2])
        return [tasks[k] for k in sorted(tasks)]

    def removed(self, now: float) -> set[TaskId]:
        """Ids of every consumed task this agent knows of."""
        gone: set[TaskId] = set()
        for proposal in self.node.proposals(self.removed_name, now).values():
            for entry in _entries(proposal.value, 2):
                if type(entry[0]) is int and type(entry[1]) is int:
                    gone.add((entry[0], entry[1]))
        return gone


def _entries(value: Any, width: int) -> list[list[Any]]:
    """The well-formed entries of a list proposal; anything else is ignored."""
    if not isinstance(value, list):
        return []
    return [e for e in value if isinstance(e, list) and len(e) == width]
