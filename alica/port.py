"""The engine's communication port: everything an ALICA engine sends and receives (9.4).

The engine talks to its team only through a :class:`Port`, so that the whole transport is one
module: :mod:`alica.provide_port` binds it to a PROViDE node (simulated medium or UDP alike).

Semantics a port must provide: ``publish(kind, payload, now)`` sets the agent's *current* value of
that message kind, replacing the previous one; the port carries it to the other agents of the team
(plan trees best effort, since they are republished periodically; the other kinds until they
arrive or the receiver has left). ``poll(now)`` returns, in arrival order, the payloads that
arrived from other agents since the previous poll; a newer payload of a kind supersedes an older
one from the same sender. Malformed data never reaches the engine: the port drops and counts it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Protocol, runtime_checkable

from alica.messages import MessageKind, Payload, Received


class Port(Protocol):
    """What an engine sends and receives."""

    def publish(self, kind: MessageKind, payload: Payload, now: float) -> None:
        """Make ``payload`` this agent's current message of ``kind``."""
        ...

    def poll(self, now: float) -> Sequence[Received]:
        """Payloads from other agents that arrived since the last poll, oldest first."""
        ...


@runtime_checkable
class NegotiationPort(Port, Protocol):
    """A port that also negotiates values through shared variables (PROViDE queries, 9.4)."""

    def negotiation(self, context: str, name: str, methods: Any) -> str:
        """Declare (once) the variable negotiating ``name`` in plan ``context`` with ``methods``
        (an :class:`alica.queries.Negotiation`) and return its key."""
        ...

    def propose(self, key: str, value: Any, now: float) -> None:
        """Make ``value`` this agent's proposal for the negotiated variable ``key``."""
        ...

    def proposals(self, key: str, now: float) -> dict[int, Any]:
        """Every agent's current proposal value for ``key``, this agent's included."""
        ...

    def decided(self, key: str, now: float) -> Any:
        """The value the decision method yields for ``key``, or ``None`` while there is none."""
        ...
