"""Variable prototypes (8.9, chapter 12): decision patterns built on PROViDE variables.

Each prototype wraps one or two shared variables of a :class:`~provide.node.Node`, declares them
with the methods its pattern needs, and offers an application interface that takes the local
time as an argument, so it runs on the simulated medium and on UDP alike.
"""

from .causal import causally_after, decision_lamport, dependent_decision
from .election import ELECTION_ORDER, Election
from .mutex import FREE, MUTEX_METHODS, MUTEX_ORDER, LockView, Mutex, MutexState, MutexVariant
from .paxos import (AcceptorRecord, AcceptorStore, FileAcceptorStore, MemoryAcceptorStore, Paxos,
                    PaxosState)
from .tasklist import Task, TaskId, TaskList
from .whiteboard import Whiteboard

__all__ = [
    "AcceptorRecord", "AcceptorStore", "ELECTION_ORDER", "Election", "FREE", "FileAcceptorStore", "LockView",
    "MUTEX_METHODS", "MUTEX_ORDER", "MemoryAcceptorStore", "Mutex", "MutexState", "MutexVariant", "Paxos",
    "PaxosState", "Task", "TaskId", "TaskList", "Whiteboard", "causally_after", "decision_lamport",
    "dependent_decision",
]
