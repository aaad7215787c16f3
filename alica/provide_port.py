"""The engine's port bound to a PROViDE node: every ALICA message is a PROViDE variable (9.4).

Each message kind is one shared variable under the binding's scope (``/alica`` by default), with
one proposal per agent holding that agent's current message of the kind. Because ALICA's messages
are states (see :mod:`alica.messages`), collection acceptance (never adopt another agent's
proposal) and the own-proposal decision fit them all; what differs is how much effort their
replication is worth:

==================  ====================  ==========  ============  ==================================
kind                variable              distrib.    acceptance    why
==================  ====================  ==========  ============  ==================================
plan tree           ``/alica/plantree``   L1 f&f      collection    republished every plan-tree period;
                                                                    its loss is what eq. 3.2 models
sync talk           ``/alica/synctalk``   L2 mon.upd. collection    the handshake needs every talk and
sync ready          ``/alica/syncready``  L2 mon.upd. collection    ready delivered; the acknowledgement
                                                                    carries the receiver's own, which
                                                                    saves a round trip
allocation          ``/alica/authority``  L2 mon.upd. collection    a claim must reach every teammate
authority
role switch         ``/alica/role``       L3 mon.acc. collection    rare and must not be lost
solver results      ``/alica/solution``   L2 mon.upd. collection    seeds for teammates' solvers
==================  ====================  ==========  ============  ==================================

(All with the own-proposal decision: the engine reads every agent's proposal.) PROViDE queries
declare one more variable per negotiated name, ``/alica/negotiation/<plan context>/<name>``, with
the methods the query names (:class:`alica.queries.Negotiation`). Malformed proposals are dropped
and counted in :attr:`ProvidePort.dropped`, never raised into the engine.

The same binding runs over PROViDE's simulated medium and its UDP transport: the engine neither
knows nor cares which one drives the node.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from typing import Any

from provide import (EMPTY, Acceptance, Change, Decision, Distribution, Node)
from provide.names import check_scope

from alica.messages import MessageError, MessageKind, Payload, Received, decode, encode
from alica.queries import Negotiation

MESSAGE_METHODS: Mapping[MessageKind, Negotiation] = {
    MessageKind.PLAN_TREE: Negotiation(Distribution.FIRE_AND_FORGET, Acceptance.COLLECTION,
                                       Decision.OWN_PROPOSAL),
    MessageKind.SYNC_TALK: Negotiation(Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION,
                                       Decision.OWN_PROPOSAL),
    MessageKind.SYNC_READY: Negotiation(Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION,
                                        Decision.OWN_PROPOSAL),
    MessageKind.AUTHORITY: Negotiation(Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION,
                                       Decision.OWN_PROPOSAL),
    MessageKind.ROLE: Negotiation(Distribution.MONOTONIC_ACCEPTS, Acceptance.COLLECTION,
                                  Decision.OWN_PROPOSAL),
    MessageKind.SOLUTION: Negotiation(Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION,
                                      Decision.OWN_PROPOSAL),
}
"""The distribution, acceptance and decision method of each ALICA message variable."""


class ProvidePort:
    """An ALICA :class:`alica.port.Port` (and negotiation port) over a PROViDE :class:`Node`."""

    def __init__(self, node: Node, scope: str = "/alica") -> None:
        self.node = node
        self.scope = check_scope(scope).rstrip("/")
        self.variables = {kind: f"{self.scope}/{kind.value}" for kind in MessageKind}
        self._kind_of = {name: kind for kind, name in self.variables.items()}
        self._pending: dict[tuple[int, MessageKind], Any] = {}
        self._negotiations: dict[tuple[str, str], str] = {}
        self.dropped: Counter[MessageKind] = Counter()
        for kind, name in self.variables.items():
            m = MESSAGE_METHODS[kind]
            node.declare(name, m.distribution, m.acceptance, m.decision)
            node.subscribe(name, self._on_change)

    def _on_change(self, change: Change) -> None:
        if change.agent != self.node.id and change.new is not None:
            key = (change.agent, self._kind_of[change.name])
            self._pending.pop(key, None)        # re-insert: arrival order of the newest value
            self._pending[key] = change.new.value

    # -- Port ----------------------------------------------------------------------------------
    def publish(self, kind: MessageKind, payload: Payload, now: float) -> None:
        self.node.propose(self.variables[kind], encode(kind, payload), now)

    def poll(self, now: float) -> list[Received]:
        pending, self._pending = self._pending, {}
        out = []
        for (agent, kind), value in pending.items():
            if value is EMPTY:
                continue
            try:
                payload = decode(kind, value)
            except MessageError:
                self.dropped[kind] += 1
                continue
            out.append(Received(agent, kind, payload))
        return out

    # -- NegotiationPort -----------------------------------------------------------------------
    def negotiation(self, context: str, name: str, methods: Negotiation) -> str:
        key = self._negotiations.get((context, name))
        if key is None:
            key = f"{self.scope}/negotiation/{context}/{name}"
            self.node.declare(key, methods.distribution, methods.acceptance, methods.decision)
            self._negotiations[(context, name)] = key
        return key

    def propose(self, key: str, value: Any, now: float) -> None:
        self.node.propose(key, value, now)

    def proposals(self, key: str, now: float) -> dict[int, Any]:
        return {a: p.value for a, p in sorted(self.node.proposals(key, now).items())
                if p.value is not EMPTY}

    def decided(self, key: str, now: float) -> Any:
        value = self.node.decide(key, now)
        return None if value is EMPTY else value


AUCTION_METHODS = Negotiation(Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION,
                              Decision.OWN_PROPOSAL)
"""Bids are each agent's own row of the auction matrix: replicated reliably, never adopted."""


class AuctionBoard:
    """The auction matrix ``E`` of section 9.6, replicated through one PROViDE variable.

    Each agent proposes its own row (task name to its estimated utility); :meth:`matrix` is the
    rows of every agent with a valid proposal. The board is callable with a context, so it can be
    given directly as the ``bids`` of :class:`alica.utility.AuctionSummand`. Malformed rows are
    ignored and counted in :attr:`dropped`.
    """

    def __init__(self, node: Node, name: str, methods: Negotiation = AUCTION_METHODS) -> None:
        self.node = node
        self.name = name
        self.dropped = 0
        self._malformed: set[tuple[int, int]] = set()
        node.declare(name, methods.distribution, methods.acceptance, methods.decision)

    def bid(self, bids: Mapping[str, float], now: float) -> None:
        """Make ``bids`` this agent's row of ``E``."""
        self.node.propose(self.name, {str(t): float(v) for t, v in sorted(bids.items())}, now)

    def matrix(self, now: float) -> dict[int, dict[str, float]]:
        out: dict[int, dict[str, float]] = {}
        for agent, proposal in sorted(self.node.proposals(self.name, now).items()):
            row = proposal.value
            if row is EMPTY:
                continue
            if not isinstance(row, Mapping) or not all(
                    isinstance(t, str) and isinstance(v, (int, float)) and not isinstance(v, bool)
                    for t, v in row.items()):
                if (agent, proposal.lamport) not in self._malformed:
                    self._malformed.add((agent, proposal.lamport))
                    self.dropped += 1
                continue
            out[agent] = {t: float(v) for t, v in row.items()}
        return out

    def __call__(self, ctx: Any) -> dict[int, dict[str, float]]:
        return self.matrix(ctx.now)
