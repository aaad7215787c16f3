"""The behaviour lifecycle: what a behaviour implementation overrides (3.1.1).

In the manner of py_trees, a behaviour is a small class with three hooks. The engine creates one
instance per activation (when the agent enters a state hosting the behaviour and its precondition
holds), calls :meth:`BasicBehaviour.initialise` once, :meth:`BasicBehaviour.run` at the behaviour's
frequency, and :meth:`BasicBehaviour.terminate` when the activation ends for any reason (the state
was left, the behaviour succeeded or failed, a repair rule restarted it).
"""

from __future__ import annotations

import enum
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from alica.context import Context


class Status(enum.Enum):
    """What :meth:`BasicBehaviour.run` reports: still running, or its termination state."""

    RUNNING = "running"
    SUCCESS = "success"
    FAILURE = "failure"


class BasicBehaviour:
    """Base class of behaviour implementations; override the hooks you need."""

    def initialise(self, ctx: Context) -> None:
        """Called once when the activation starts, before the first :meth:`run`."""

    def run(self, ctx: Context) -> Status:
        """One iteration of the behaviour's control loop; report success or failure when done."""
        return Status.RUNNING

    def terminate(self, ctx: Context) -> None:
        """Called once when the activation ends (success, failure, or the state was left)."""
