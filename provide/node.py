"""A PROViDE node: the negotiation protocol of one agent as a sans-I/O state machine (7.3, 8.3).

The node consumes events — a datagram arrived, the clock reached a time, the application
proposed — and produces effects: datagrams to send (:meth:`Node.take_outgoing`), the next time it
wants to be woken (:meth:`Node.next_wakeup`), change notifications to subscribers and protocol
events to listeners. It never reads a clock, sleeps or touches a socket; every time argument is
the agent's local clock reading. Transports (the simulated medium, UDP) drive it.
"""

from __future__ import annotations

import heapq
import random
from collections import Counter, deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from enum import IntEnum
from typing import Any

import msgpack

from . import tdma
from .acceptance import COLLECTION, HAPPENED_AFTER, MOST_RECENT, Ordering, accept, builtin
from .clock import SyncClock
from .config import Mode, NodeConfig
from .decision import DecisionMethod, DecisionView, decide
from .events import (AgentJoined, AgentLeft, Change, ChangeCause, Distributed, Event,
                     LeaveReason, RequestDone)
from .incarnation import MAX_INCARNATION, Incarnations, Seen
from .limits import PROPOSAL_COST, Holding, Ledger, StepFilter, footprint
from .link import Link
from .methods import Acceptance, Decision, Distribution
from .names import check_name, check_scope, scope_of, within
from .proposal import EMPTY, Proposal, normalise, shape
from .store import Arrival, Subscriber, Variable, VariableSpec
from .tasks import AckTask, CommandTask, RequestTask, Transmission
from .team import Team
from .wire import (Ack, Bye, Codec, Command, DropReason, Dropped, Heartbeat, Message, MsgType,
                   Read, Response, ShortAck, Write, quantised)

#: Timers due within this margin of the wake-up time fire in it (float round trips of drivers).
_EPSILON = 1e-9
#: Own heartbeats (number to local send time) remembered to check the echoes peers send back.
_ECHOED_BEATS = 16

_TYPES: dict[type, MsgType] = {Heartbeat: MsgType.HEARTBEAT, Command: MsgType.COMMAND,
                               Ack: MsgType.ACK, ShortAck: MsgType.SHORT_ACK, Read: MsgType.READ,
                               Write: MsgType.WRITE, Response: MsgType.RESPONSE, Bye: MsgType.BYE}

_ORDERINGS: dict[Acceptance, Ordering] = {Acceptance.HAPPENED_AFTER: HAPPENED_AFTER,
                                          Acceptance.MOST_RECENT: MOST_RECENT,
                                          Acceptance.COLLECTION: COLLECTION}


class _Timer(IntEnum):
    HEARTBEAT = 0
    TEAM = 1
    COMMAND = 2
    ACK = 3
    REQUEST = 4
    EXPIRY = 5
    SLOT = 6
    ADOPTION = 7


@dataclass(frozen=True, slots=True)
class Outgoing:
    """A datagram to send: ``dest`` None means broadcast to the team."""

    dest: int | None
    data: bytes
    kind: MsgType


@dataclass
class NodeStats:
    """Counters of one node. ``dropped`` counts invalid packets and packets beyond the node's
    limits by reason (:class:`~provide.wire.DropReason`); ``filtered`` counts what the protocol
    ignored on purpose in valid packets (duplicates, outpaced proposals, own echoes, stale
    heartbeats, clock readings and proposals beyond the limits, docs/provide.md "Limits")."""

    sent: Counter[MsgType] = field(default_factory=Counter)
    sent_bytes: Counter[MsgType] = field(default_factory=Counter)
    received: Counter[MsgType] = field(default_factory=Counter)
    received_bytes: Counter[MsgType] = field(default_factory=Counter)
    dropped: Counter[Any] = field(default_factory=Counter)
    filtered: Counter[str] = field(default_factory=Counter)


class Node:
    """One agent's PROViDE instance. See the module docstring and docs/provide.md."""

    def __init__(self, agent_id: int, config: NodeConfig | None = None, now: float = 0.0,
                 incarnation: int = 1) -> None:
        """``incarnation`` names this run of the agent and must exceed every earlier run's
        (:mod:`provide.incarnation`; a real agent takes :func:`provide.incarnation.at_start`)."""
        self.config = config or NodeConfig()
        self.codec = Codec(self.config.id_bits, self.config.max_packet, max_depth=self.config.max_depth)
        if not 1 <= agent_id <= self.codec.max_id:
            raise ValueError(f"agent id {agent_id} outside 1..{self.codec.max_id} "
                             f"(id_bits={self.config.id_bits})")
        if type(incarnation) is not int or not 1 <= incarnation <= MAX_INCARNATION:
            raise ValueError(f"incarnation {incarnation!r} outside 1..{MAX_INCARNATION}")
        self.id = agent_id
        self.incarnation = incarnation
        self._incarnations = Incarnations(self.config.persistence)
        self.stats = NodeStats()
        self.lamport = 0
        self.closed = False
        self._now = now
        self._clock = SyncClock(now, self.config.clock_slew)
        self._rng = random.Random(self.config.seed * 1_000_003 + agent_id)
        self._scopes = list(dict.fromkeys(check_scope(s) for s in self.config.scopes))
        self._vars: dict[str, Variable] = {}
        self._team = Team(self.config)
        self._links: dict[int, Link] = {}
        self._echoes: dict[int, tuple[int, float]] = {}
        """Per peer, the number of its last heartbeat and when it came, until echoed."""
        self._clock_diffs: dict[int, float] = {}
        self._hb_seq = 0
        self._commands: dict[tuple[str, int | None], CommandTask] = {}
        self._command_dests: dict[str, set[int | None]] = {}
        self._command_ids: dict[int, tuple[str, int | None]] = {}
        self._acks: dict[tuple[str, int], AckTask] = {}
        self._ack_ids: dict[int, tuple[str, int]] = {}
        self._requests: dict[int, RequestTask] = {}
        self._served: dict[int, int] = {}
        self._timers: list[tuple[float, int, _Timer, Any]] = []
        self._timer_seq = 0
        self._timers_compact = 256
        self._beats: dict[int, float] = {}
        self._lamport_steps = StepFilter(self.config.max_lamport_step, self.config.persistence)
        self._clock_steps = StepFilter(self.config.max_clock_step, self.config.persistence)
        self._seq_steps = StepFilter(self.config.max_missed, self.config.persistence)
        #: The logical clock takes no received time in the last quarter of the identifier range
        #: (left for its own ticks), and no jump beyond ``max_lamport_step`` past the first
        #: quarter (so a team pushed there keeps half the range for ordinary steps).
        quarter = self.codec.max_lamport >> 2
        self._lamport_ceiling = self.codec.max_lamport - quarter
        self._jump_ceiling = quarter
        self._ledger = Ledger()
        self._incoming: tuple[Proposal, int] | None = None
        self._refused: Proposal | None = None
        self._team_check: float | None = None
        self._slot_at: float | None = None
        self._outgoing: list[Outgoing] = []
        self._held: list[Outgoing] = []
        self._notifications: deque[tuple[list[Subscriber], Change]] = deque()
        self._notifying = False
        self._listeners: list[Callable[[Event], None]] = []
        self._driver: Callable[[Node], None] | None = None
        self._prior_resend = Link(self.config).resend_time
        self._handlers: dict[type, Callable[[Any, float], None]] = {
            Heartbeat: self._on_heartbeat, Command: self._on_command, Ack: self._on_ack,
            ShortAck: self._on_short_ack, Read: self._on_request, Write: self._on_request,
            Response: self._on_response}
        self._schedule(now + self._rng.uniform(0.0, self.config.heartbeat_period), _Timer.HEARTBEAT, None)

    # ------------------------------------------------------------------ application interface

    def declare(self, name: str, distribution: Distribution | None = None,
                acceptance: Acceptance | Ordering | None = None,
                decision: Decision | DecisionMethod | None = None) -> None:
        """Declare how variable ``name`` is negotiated (defaults from the config).

        Remote proposals for undeclared variables are kept under the methods they carry; a
        declaration later takes over. Declaring a variable twice with different methods is an
        error, because every agent must apply the same strict ordering (7.4.1).
        """
        check_name(name)
        c = self.config
        ordering = acceptance if isinstance(acceptance, Ordering) else _ordering(
            acceptance if acceptance is not None else c.default_acceptance, name)
        spec = VariableSpec(distribution if distribution is not None else c.default_distribution,
                            ordering, decision if decision is not None else c.default_decision)
        var = self._vars.get(name)
        if var is None:
            self._vars[name] = Variable(name, spec, declared=True)
        elif var.declared and var.spec != spec:
            raise ValueError(f"variable {name} is already declared with {var.spec}")
        else:
            if not var.declared:
                self._ledger.declare(name, [a for a in var.proposals if a != self.id])
            var.respecify(spec)
            var.declared = True

    def propose(self, name: str, value: Any, now: float, validity: float | None = None) -> None:
        """Make ``value`` the own proposal for ``name`` and distribute it (EMPTY withdraws).

        ``validity`` is an absolute synchronised time after which the proposal turns empty.
        """
        now = self._advance(now)
        self._require_open()
        var = self._declared(name)
        self._set_own(var, self._sendable(name, value), now, validity, ChangeCause.APPLICATION)

    def decide(self, name: str, now: float) -> Any:
        """The decided value of ``name``, or EMPTY when no value qualifies yet."""
        var = self._vars.get(check_name(name))
        if var is None:
            return EMPTY
        return decide(var.spec.decision, DecisionView(self.id, self._valid(var, now), self.team(now),
                                                      frozenset(var.acknowledged)))

    def proposals(self, name: str, now: float) -> dict[int, Proposal]:
        """The valid proposals of ``name`` by agent, the own one included."""
        var = self._vars.get(check_name(name))
        return {} if var is None else self._valid(var, now)

    def own(self, name: str, now: float) -> Any:
        proposal = self.proposals(name, now).get(self.id)
        return EMPTY if proposal is None else proposal.value

    def variables(self, scope: str = "/") -> list[str]:
        """Names of the known variables inside ``scope``."""
        scope = check_scope(scope)
        return [n for n in self._vars if within(scope_of(n), scope)]

    def subscribe(self, name: str, callback: Subscriber, agent: int | None = None) -> None:
        """Call ``callback(change)`` when a proposal of ``name`` (or only ``agent``'s) changes.

        Callbacks run before the acknowledgement for the triggering message is sent and may call
        :meth:`propose`; the acknowledgement then carries the new own proposal (7.3.7).
        """
        var = self._declared(name)
        if agent is None:
            var.subscribers.append(callback)
        else:
            var.agent_subscribers.setdefault(agent, []).append(callback)

    def unsubscribe(self, name: str, callback: Subscriber) -> None:
        var = self._vars.get(name)
        if var is None:
            return
        if callback in var.subscribers:
            var.subscribers.remove(callback)
        for callbacks in var.agent_subscribers.values():
            if callback in callbacks:
                callbacks.remove(callback)

    def add_listener(self, callback: Callable[[Event], None]) -> None:
        """Receive protocol events: agents joining and leaving, distributions ending, requests."""
        self._listeners.append(callback)

    def team(self, now: float) -> frozenset[int]:
        """The agents currently estimated within communication range, this one included."""
        alive = self._team.alive(max(now, self._now))
        alive.add(self.id)
        return frozenset(alive)

    def restarting(self, now: float) -> frozenset[int]:
        """The agents with another run heard within the persistence time but not believed yet
        (docs/provide.md, "Agents that restart"): in range, and their word unknown."""
        return self._incarnations.pending(max(now, self._now))

    def sync_time(self, now: float) -> float:
        """The synchronised clock (7.3.6) at local time ``now``; never runs backwards."""
        return self._clock.now(max(now, self._now))

    def enter_scope(self, scope: str) -> None:
        scope = check_scope(scope)
        if scope not in self._scopes:
            self._scopes.append(scope)

    def leave_scope(self, scope: str) -> None:
        scope = check_scope(scope)
        if scope in self._scopes:
            self._scopes.remove(scope)

    @property
    def busy(self) -> bool:
        """True while any distribution, acknowledgement or remote-access task is running."""
        return bool(self._commands or self._acks or self._requests)

    def tasks(self) -> list[str]:
        """One line per running task, for monitors and debugging (8.8 ``tasks``)."""
        lines = [f"command {t.name} lamport {t.proposal.lamport} to "
                 f"{'all' if t.dest is None else t.dest} pending {sorted(t.tx.pending)} "
                 f"resends {t.tx.resends}" for t in self._commands.values()]
        lines += [f"ack {t.name} of {t.origin} pending {sorted(t.tx.pending)} resends {t.tx.resends}"
                  for t in self._acks.values()]
        lines += [f"{'write' if t.write else 'read'} {t.name} at {t.target} resends {t.tx.resends}"
                  for t in self._requests.values()]
        return lines

    def holding(self) -> Holding:
        """What the node holds against its limits (docs/provide.md, "Limits")."""
        ledger = self._ledger
        return Holding(len(self._vars), len(self._links), len(ledger.costs), ledger.total,
                       max(ledger.held.values(), default=0), len(self._timers))

    @property
    def scopes(self) -> tuple[str, ...]:
        return tuple(self._scopes)

    def link(self, peer: int) -> Link:
        """The network model of the link to ``peer`` (delay, loss, resend time)."""
        return self._link(peer)

    def consistency_probability(self, peer: int, elapsed: float,
                                distribution: Distribution = Distribution.MONOTONIC_UPDATES) -> float:
        """Probability that a proposal sent ``elapsed`` seconds ago is replicated at ``peer``
        (eq. 7.25/7.26); fire-and-forget sends a single copy."""
        resends = self.config.retries if distribution.acknowledged else 0
        return self._link(peer).consistency(elapsed, resends)

    def read(self, agent: int, name: str, now: float) -> int:
        """Request ``agent``'s proposal for ``name`` (7.3.5); returns the request id, and a
        :class:`RequestDone` event follows. The answer is also stored as a replica."""
        return self._request(agent, name, now, write=False, value=None, validity=None)

    def write(self, agent: int, name: str, value: Any, now: float, validity: float | None = None) -> int:
        """Ask ``agent`` to set its own proposal for ``name`` to ``value`` (7.3.5)."""
        return self._request(agent, name, now, write=True, value=self._sendable(name, value),
                             validity=validity)

    def forget(self, agent: int, now: float) -> None:
        """The application observed that ``agent`` left (7.5.3): take it out of the team."""
        self._leave(agent, self._advance(now), LeaveReason.FORGOTTEN)

    def join(self, agent: int, now: float) -> None:
        """The application knows ``agent`` is here (7.5.4): add it and restore consistency."""
        now = self._advance(now)
        if self._team.heard(agent, now, None, self._link(agent).missed_limit):
            self._joined(agent, now, None)

    def leave(self, now: float, withdraw: bool = False, copies: int = 1) -> None:
        """Announce disengagement to the team and stop (7.5.3).

        Normally the agent's proposals persist at the others until their validity (the
        persistence rule). With ``withdraw`` the goodbye also voids them: the receivers replace
        them by the empty proposal, for an agent whose commitments end with its departure (a
        vehicle that has crossed). The goodbye is not acknowledged; ``copies`` sends it that
        many times, and proposals whose goodbye is lost still expire at their validity.
        """
        now = self._advance(now)
        if self.closed:
            return
        for _ in range(max(copies, 1)):
            self._emit(None, Bye(self.id, withdraw, self.incarnation), force=True)
        for task in list(self._commands.values()):
            self._finish_command(task, now, superseded=True)
        self._acks.clear()
        self._ack_ids.clear()
        self._requests.clear()
        self._timers.clear()
        self.closed = True

    # ------------------------------------------------------------------ transport interface

    def set_driver(self, callback: Callable[[Node], None] | None) -> None:
        """``callback(node)`` is called whenever output is queued or an earlier wake-up is
        scheduled, so a transport need not poll every node after every event."""
        self._driver = callback

    def take_outgoing(self) -> list[Outgoing]:
        out, self._outgoing = self._outgoing, []
        return out

    def next_wakeup(self) -> float | None:
        timers = self._timers
        while timers and not self._live(timers[0]):
            heapq.heappop(timers)
        return timers[0][0] if timers else None

    def wake(self, now: float) -> None:
        """Fire every timer that is due at local time ``now``."""
        now = self._advance(now)
        timers = self._timers
        while timers and timers[0][0] <= now + _EPSILON:
            entry = heapq.heappop(timers)
            if self._live(entry):
                self._fire(entry, now)

    def receive(self, data: bytes, now: float) -> None:
        """Process one datagram; invalid packets, and packets beyond the node's limits, are
        counted and dropped (or, over a quota, answered without their proposal being kept),
        never raised."""
        now = self._advance(now)
        if self.closed:
            self.stats.filtered["closed"] += 1
            return
        message = self.codec.decode(data)
        if isinstance(message, Dropped):
            self.stats.dropped[message.reason] += 1
            return
        if message.sender == self.id:
            self.stats.filtered["own"] += 1
            return
        sender = message.sender
        seen = self._incarnations.classify(sender, message.incarnation, self._team.present(sender, now), now)
        if seen is Seen.RESTARTED or seen is Seen.SUSPECT:
            self._restarted(sender, now)
        if seen is Seen.STALE:
            self.stats.filtered["old-incarnation"] += 1
            return
        if seen is Seen.SUSPECT or seen is Seen.PENDING:
            self.stats.filtered["new-incarnation"] += 1
            return
        refused = self._admit(message, len(data), now)
        if refused is not None:
            self.stats.dropped[refused] += 1
            return
        kind = _TYPES[type(message)]
        self.stats.received[kind] += 1
        self.stats.received_bytes[kind] += len(data)
        if isinstance(message, Bye):
            if message.withdraw:
                self._withdrawn(sender, now)
            self._leave(sender, now, LeaveReason.ANNOUNCED)
            return
        period = message.period if isinstance(message, Heartbeat) else None
        # 7.39 trusts an agent's proposals to tell whether it holds ours; not a restarted agent's,
        # except the one its first message brings as a command, since our answer carries ours
        trusted = (frozenset({message.name} if isinstance(message, Command) else ())
                   if seen is Seen.RESTARTED else None)
        try:
            joined = self._team.heard(sender, now, period, self._link(sender).missed_limit)
            self._handlers[type(message)](message, now)
        finally:
            self._incoming = self._refused = None
        if joined:
            self._joined(sender, now, trusted)

    # ------------------------------------------------------------------ limits

    def _admit(self, m: Message, size: int, now: float) -> DropReason | None:
        """The limits on what one packet (of ``size`` bytes) may do (docs/provide.md,
        "Limits"), checked before it changes anything. An admitted packet's logical times are
        taken into the Lamport clock here (Lamport's rule, 7.2.1), so the handlers see them."""
        c = self.config
        sender = m.sender
        kind = type(m)
        if kind is Bye:
            return None                  # creates nothing; only ends what is there
        if sender not in self._links and len(self._links) >= c.max_peers and not self._forget_a_peer():
            return DropReason.PEERS
        if kind is Heartbeat:
            return DropReason.PERIOD if m.period > c.max_peer_period else None  # type: ignore[union-attr]
        if kind is ShortAck:
            return None
        lamport = m.msg_id >> self.codec.id_bits  # type: ignore[union-attr]
        proposal = None if kind is Read or kind is Write else m.proposal  # type: ignore[union-attr]
        if proposal is not None and proposal.lamport > lamport:
            lamport = proposal.lamport
        step = lamport - self.lamport
        if step > c.max_lamport_step or lamport > self._lamport_ceiling:
            if lamport > self._jump_ceiling:      # (the ceiling for any step lies above it)
                return DropReason.LAMPORT_RANGE
            if not self._lamport_steps.admit(sender, step, now):
                return DropReason.LAMPORT_JUMP
        elif self._lamport_steps.spikes:         # within the limit: ends a spike of the sender
            self._lamport_steps.forget(sender)
        if proposal is not None:
            refused = self._quota(m.name, proposal, size)  # type: ignore[union-attr]
            if refused is not None:
                # not kept, but the message is answered as usual: refusing the answer would
                # make the sender resend and then count this node as silent (team flapping)
                self.stats.filtered[refused] += 1
                self._refused = proposal
        if lamport > self.lamport:
            self.lamport = lamport
        return None

    def _quota(self, name: str, proposal: Proposal, size: int) -> str | None:
        """Why storing a remote proposal would exceed the limits on variables and held bytes
        of its sender or of all senders, None if it would not; remembers its footprint for
        :meth:`_put`. ``size``, the packet's, bounds the encoded size of the value in it. A
        proposal for a declared variable makes room by releasing proposals in undeclared ones
        (the sender's own first, see provide/limits.py)."""
        c = self.config
        var = self._vars.get(name)
        if var is None:
            if len(self._vars) >= c.max_variables:
                return "variables"
        elif not var.is_new(proposal):
            return None                  # a copy of what is held: it will not be stored
        declared = var is not None and var.declared
        ledger = self._ledger
        agent = proposal.agent
        old = ledger.costs.get((name, agent))
        if old is None:
            if not declared and ledger.undeclared[agent] >= c.max_sender_variables:
                return "sender-variables"
            old = 0
        value = proposal.value
        if type(value) is list or type(value) is dict:
            cost = self._footprint(proposal, size)
        else:
            cost = PROPOSAL_COST if value is EMPTY else size + PROPOSAL_COST
        if ledger.held[agent] - old + cost > c.max_sender_bytes:
            if declared:
                self._release(agent, ledger.held[agent] - old + cost - c.max_sender_bytes)
            if ledger.held[agent] - old + cost > c.max_sender_bytes:
                return "sender-bytes"
        if ledger.total - old + cost > c.max_held_bytes:
            if declared:
                self._release(None, ledger.total - old + cost - c.max_held_bytes)
            if ledger.total - old + cost > c.max_held_bytes:
                return "held-bytes"
        self._incoming = (proposal, cost)
        return None

    def _release(self, agent: int | None, need: int) -> None:
        """Forget proposals in undeclared variables (``agent``'s, or anyone's), oldest first,
        until ``need`` bytes are free; counted in ``filtered`` as ``released``."""
        freed = 0
        for name, holder in self._ledger.loose(agent):
            if freed >= need:
                break
            self._vars[name].forget(holder)
            freed += self._ledger.release(name, holder)
            self.stats.filtered["released"] += 1

    def _footprint(self, proposal: Proposal, encoded: int) -> int:
        """What holding ``proposal`` is charged (provide/limits.py), its value encoding in at
        most ``encoded`` bytes."""
        value = proposal.value
        if type(value) is not list and type(value) is not dict:
            return PROPOSAL_COST if value is EMPTY else encoded + PROPOSAL_COST
        value_shape = shape(value, self.config.max_depth)
        assert value_shape is not None, "decoding bounds the nesting of values"
        return footprint(encoded, value_shape)

    def _tasks_full(self) -> bool:
        return len(self._commands) + len(self._acks) >= self.config.max_tasks

    def _forget_a_peer(self) -> bool:
        """Make room for a new peer: drop what is kept about the earliest-met agent that is no
        longer in the team (its link estimate, its last served request, its incarnation, its
        clock spikes)."""
        if len(self._links) <= len(self._team.members):
            return False                 # every known agent is in the team (members have links)
        for agent in self._links:
            if agent not in self._team:
                del self._links[agent]
                self._served.pop(agent, None)
                self._incarnations.forget(agent)
                for steps in (self._lamport_steps, self._clock_steps, self._seq_steps):
                    steps.forget(agent)
                return True
        return False

    # ------------------------------------------------------------------ store and acceptance

    def _declared(self, name: str) -> Variable:
        var = self._vars.get(check_name(name))
        if var is None or not var.declared:
            self.declare(name)
            var = self._vars[name]
        return var

    def _variable_for(self, name: str, proposal: Proposal | None) -> Variable:
        var = self._vars.get(name)
        if var is None:
            c = self.config
            if proposal is None:
                spec = VariableSpec(c.default_distribution, _ordering(c.default_acceptance, name),
                                    c.default_decision)
            else:
                spec = VariableSpec(proposal.distribution, builtin(proposal.acceptance), c.default_decision)
            var = self._vars[name] = Variable(name, spec, declared=False)
        return var

    def _valid(self, var: Variable, now: float) -> dict[int, Proposal]:
        sync = self.sync_time(now)
        return {a: p for a, p in var.proposals.items() if p.valid_at(sync)}

    def _set_own(self, var: Variable, value: Any, now: float, validity: float | None,
                 cause: ChangeCause) -> None:
        spec = var.spec
        # the times as they travel, so that this copy and the peers' copies order alike
        proposal = Proposal(self.id, value, self._tick(), quantised(self.sync_time(now)),
                            None if validity is None else quantised(validity),
                            spec.distribution, spec.ordering.code)
        self._put(var, proposal, cause, now)
        self._accept(var, now, sending=True)
        if spec.distribution is not Distribution.LOCAL:
            self._distribute(var, var.proposals[self.id], now)

    def _put(self, var: Variable, proposal: Proposal, cause: ChangeCause, now: float) -> None:
        old = var.put(proposal, self.sync_time(now))
        if proposal.agent == self.id:
            var.acknowledged.clear()
            self._supersede(var.name, proposal.lamport, now)
        else:
            incoming = self._incoming
            if incoming is not None and incoming[0] is proposal:
                cost = incoming[1]
            else:
                cost = self._footprint(proposal, 0 if proposal.empty else
                                       len(msgpack.packb(proposal.value, use_bin_type=True)))
            self._ledger.hold(var.name, proposal.agent, cost, var.declared)
        if proposal.validity is not None:
            local = self._clock.local_at(proposal.validity)
            self._schedule(max(local, self._now), _Timer.EXPIRY, (var.name, proposal.agent, proposal.lamport))
        self._notify(var, Change(var.name, proposal.agent, old, proposal, cause))

    def _store_remote(self, var: Variable, proposal: Proposal, now: float, sending: bool) -> None:
        self._put(var, proposal, ChangeCause.REMOTE, now)
        self._accept(var, now, sending)

    def _accept(self, var: Variable, now: float, sending: bool) -> None:
        """The acceptance rule: after every store change, adopt the favourite if it outranks
        the own proposal (7.2.3). ``sending`` says the caller is about to send the own proposal
        (in an acknowledgement or a command); otherwise level 3 distributes an adopted proposal,
        because monotonic accepts keeps accepted proposals consistent too (7.2.2), in variables
        the application declared (elsewhere the adopted copy travels in acknowledgements only)."""
        if var.spec.distribution is Distribution.LOCAL:
            return                       # local management: no acceptance (7.2.5)
        sync = self.sync_time(now)
        own = var.proposals.get(self.id)
        best = accept(var.spec.ordering, own if own is not None and own.valid_at(sync) else None,
                      var.favourite(sync))
        if best is None:
            return
        spec = var.spec
        adopted = Proposal(self.id, best.value, self._tick(), best.decision_time, best.validity,
                           spec.distribution, spec.ordering.code)
        self._put(var, adopted, ChangeCause.ACCEPTED, now)
        if spec.distribution is Distribution.MONOTONIC_ACCEPTS and not sending and var.declared:
            # Usually the command that carried the favourite is still on its way here and the
            # acknowledgement of it will carry the adopted proposal; distribute only if that
            # has not happened within a resend time (7.2.2 still holds, at far less cost).
            var.undistributed = adopted.lamport
            self._schedule(now + self._resend_time(self._team.members), _Timer.ADOPTION, var.name)

    def _notify(self, var: Variable, change: Change) -> None:
        subscribers = var.subscribers_for(change.agent)
        if not subscribers:
            return
        self._notifications.append((subscribers, change))
        if self._notifying:
            return
        self._notifying = True
        try:
            count = 0
            while self._notifications:
                callbacks, pending = self._notifications.popleft()
                for callback in callbacks:
                    callback(pending)
                count += 1
                if count > self.config.max_notifications:
                    self._notifications.clear()
                    raise RuntimeError(f"change subscriptions of {var.name} keep changing proposals "
                                       f"(more than {self.config.max_notifications} notifications)")
        finally:
            self._notifying = False

    # ------------------------------------------------------------------ distribution

    def _supersede(self, name: str, lamport: int, now: float) -> None:
        """A newer own proposal ends the tasks still distributing older ones: their copies would
        only be filtered as outpaced and count as silence."""
        for dest in list(self._command_dests.get(name, ())):
            task = self._commands[(name, dest)]
            if task.proposal.lamport < lamport:
                self._finish_command(task, now, superseded=True)

    def _distribute(self, var: Variable, proposal: Proposal, now: float) -> None:
        name = var.name
        var.undistributed = None
        if proposal.distribution is Distribution.FIRE_AND_FORGET:
            self._emit(None, Command(self.id, self._new_id(), name, proposal, (), False, self.incarnation))
            self._event(Distributed(name, proposal.lamport, frozenset(), frozenset(), now, now))
            return
        pending = self._team.alive(now)
        self._start_command(CommandTask(name, proposal, None, Transmission(now, pending)), now)

    def _start_command(self, task: CommandTask, now: float) -> None:
        self._commands[(task.name, task.dest)] = task
        self._command_dests.setdefault(task.name, set()).add(task.dest)
        self._transmit_command(task, now, awaiting=())
        if not task.tx.pending:
            self._finish_command(task, now)

    def _transmit_command(self, task: CommandTask, now: float, awaiting: tuple[int, ...]) -> None:
        msg_id = self._new_id()
        task.tx.ids[msg_id] = now
        self._command_ids[msg_id] = (task.name, task.dest)
        update = task.dest is not None
        self._emit(task.dest, Command(self.id, msg_id, task.name, task.proposal, awaiting, update,
                                      self.incarnation))
        task.tx.due = now + self._resend_time(task.tx.pending)
        self._schedule(task.tx.due, _Timer.COMMAND, (task.name, task.dest))

    def _finish_command(self, task: CommandTask, now: float, superseded: bool = False) -> None:
        key = (task.name, task.dest)
        if self._commands.get(key) is not task:
            return
        del self._commands[key]
        dests = self._command_dests[task.name]
        dests.discard(task.dest)
        if not dests:
            del self._command_dests[task.name]
        for msg_id in task.tx.ids:
            self._command_ids.pop(msg_id, None)
        failed = task.tx.lost | (task.tx.pending if not superseded else set())
        self._event(Distributed(task.name, task.proposal.lamport, frozenset(task.tx.answered),
                                frozenset(failed), task.tx.started, now, superseded))

    def _acknowledge(self, var: Variable, origin: int, acked_id: int, lamport: int,
                     distribution: Distribution, update: bool, now: float) -> None:
        """Answer a command with the own proposal (L2 notification rule); at level 3 the answer is
        itself a task awaiting short acknowledgements (L3 notification rule)."""
        dest = origin if update else None
        if distribution is not Distribution.MONOTONIC_ACCEPTS:
            self._send_ack(var, origin, acked_id, dest, (), confirm=False, now=now)
            return
        key = (var.name, origin)
        task = self._acks.get(key)
        if task is not None and task.lamport == lamport:
            task.acked_id = acked_id
            task.tx.pending.add(origin)
            task.tx.answered.discard(origin)
        else:
            if task is not None:
                self._drop_ack_task(task)
            if self._tasks_full():                   # beyond max_tasks: answered once, no task
                self.stats.filtered["task-limit"] += 1
                self._send_ack(var, origin, acked_id, dest, (), confirm=False, now=now)
                return
            pending = {origin} if update else self._team.alive(now)
            task = AckTask(var.name, origin, lamport, acked_id, dest, Transmission(now, pending))
            self._acks[key] = task
        first = not task.tx.ids
        self._transmit_ack(task, now, awaiting=() if first else tuple(sorted(task.tx.pending)))

    def _transmit_ack(self, task: AckTask, now: float, awaiting: tuple[int, ...]) -> None:
        var = self._vars[task.name]
        msg_id = self._send_ack(var, task.origin, task.acked_id, task.dest, awaiting, True, now)
        task.tx.ids[msg_id] = now
        self._ack_ids[msg_id] = (task.name, task.origin)
        task.tx.due = now + self._resend_time(task.tx.pending)
        self._schedule(task.tx.due, _Timer.ACK, (task.name, task.origin))

    def _send_ack(self, var: Variable, origin: int, acked_id: int, dest: int | None,
                  awaiting: tuple[int, ...], confirm: bool, now: float) -> int:
        msg_id = self._new_id()
        own = var.proposals.get(self.id)
        if own is not None and not own.valid_at(self.sync_time(now)):
            own = None
        if own is not None and not confirm and origin in var.acknowledged:
            # a level-2 answer need not repeat the proposal to an origin that acknowledged this
            # very one; every other member has it from the own distribution, which waits for
            # each, or gets it by engagement (an answer to every command carried it to every
            # receiver: a vehicle's largest share of traffic after its heartbeats)
            own = None
        if own is not None and own.lamport == var.undistributed and dest is None and confirm and not awaiting:
            var.undistributed = None             # this level-3 acknowledgement, awaited from all, carries it
        self._emit(dest, Ack(self.id, msg_id, var.name, origin, acked_id, own, awaiting, confirm,
                             self.incarnation))
        return msg_id

    def _drop_ack_task(self, task: AckTask) -> None:
        if self._acks.get((task.name, task.origin)) is task:
            del self._acks[(task.name, task.origin)]
        for msg_id in task.tx.ids:
            self._ack_ids.pop(msg_id, None)

    def _resend_time(self, agents: Iterable[int]) -> float:
        times = [self._link(a).resend_time for a in agents]
        return max(times) if times else self._prior_resend

    # ------------------------------------------------------------------ message handlers

    def _on_heartbeat(self, m: Heartbeat, now: float) -> None:
        """Presence (counted in :meth:`receive`), loss, round trips and clock data (7.5.1,
        7.3.6). Only a heartbeat that follows the peer's last one (at most ``max_missed`` ahead)
        carries current clock data; a replayed, duplicated or overtaken one, or one leaping
        further ahead, counts as presence alone, until the peer's heartbeats have gone on from
        there for the persistence time (it restarted, or was away): then its count starts
        afresh (docs/provide.md "Limits")."""
        link = self._link(m.sender)
        last = link.last_seq
        if last is not None:
            gap = m.seq - last
            # gaps of 1..max_missed are the step filter's window; behind maps below it
            if not self._seq_steps.admit(m.sender, gap if gap > 0 else gap - self.config.max_missed - 1, now):
                self.stats.filtered["stale-heartbeat"] += 1
                return
            if not 0 < gap <= self.config.max_missed:
                link.resequence()
        link.heartbeat(now, m.seq)
        echo = m.echo_for(self.id)
        sent = None if echo is None else self._beats.get(echo[0])
        if sent is not None:                                  # it echoes a heartbeat of ours
            rtt = now - sent - echo[1]                        # type: ignore[index]
            if rtt >= 0.0:
                link.round_trip(now, rtt)
        self._echoes[m.sender] = (m.seq, now)
        diff = m.sync_time + link.mean_delay - self._clock.target(now)
        if self._clock_steps.admit(m.sender, diff, now):
            self._clock_diffs[m.sender] = diff
        else:
            # its presence counts, its clock does not (a spike, docs/provide.md "Limits"):
            # hiding an agent from the team would be worse than a clock reading it ignores
            self.stats.filtered["clock-jump"] += 1

    def _on_command(self, m: Command, now: float) -> None:
        p = m.proposal
        must_answer = p.distribution.acknowledged and (m.update or not m.awaiting or self.id in m.awaiting)
        if p is self._refused:                       # beyond the limits: answered, not kept
            var = self._vars.get(m.name)
            if must_answer and var is None:
                self._emit(m.sender if m.update else None,
                           Ack(self.id, self._new_id(), m.name, m.sender, m.msg_id, None, (), False))
            elif must_answer:
                self._acknowledge(var, m.sender, m.msg_id, p.lamport, p.distribution, m.update, now)
            return
        var = self._variable_for(m.name, p)
        arrival = var.arrival(p, m.msg_id)
        if arrival is Arrival.OUTPACED or arrival is Arrival.DUPLICATE:
            self.stats.filtered[arrival.value] += 1
            if arrival is Arrival.OUTPACED and must_answer:
                # answered once all the same: normally its sender's task has moved on, but a
                # replica newer than the sender's own proposal (forged in its name, 8.3) would
                # otherwise make it resend, count this node as silent and engage it again, forever
                self._send_ack(var, m.sender, m.msg_id, m.sender if m.update else None, (), False, now)
            return
        if arrival is Arrival.NEW:
            # the answer to a unicast engagement update reaches its sender only, so a level-3
            # adoption it causes is distributed to all as one no answer carried (7.2.2): else the
            # agents in range keep the adopter's older proposal, and a unanimous decision waits
            # (3 of 300 election fault runs with four crashes never converged)
            self._store_remote(var, p, now, sending=must_answer and not m.update)
        if must_answer:
            self._acknowledge(var, m.sender, m.msg_id, p.lamport, p.distribution, m.update, now)

    def _on_ack(self, m: Ack, now: float) -> None:
        p = m.proposal
        if p is not None and p is not self._refused:  # (one beyond the limits is not kept)
            var = self._variable_for(m.name, p)
            arrival = var.arrival(p, m.msg_id)
            if arrival is Arrival.NEW:
                self._store_remote(var, p, now, sending=False)
            elif arrival is Arrival.OUTPACED:
                self.stats.filtered[arrival.value] += 1
        if m.origin == self.id:
            key = self._command_ids.get(m.acked_id)
            task = self._commands.get(key) if key is not None else None
            if task is not None and task.name == m.name and (task.dest is None or task.dest == m.sender):
                var = self._vars[task.name]
                own = var.proposals.get(self.id)
                if own is not None and own.lamport == task.proposal.lamport:
                    var.acknowledged.add(m.sender)
                if task.tx.answer(m.sender):
                    self._finish_command(task, now)
        if m.confirm and (not m.awaiting or self.id in m.awaiting):
            self._emit(m.sender, ShortAck(self.id, m.sender, m.msg_id, self.incarnation))

    def _on_short_ack(self, m: ShortAck, now: float) -> None:
        if m.acker != self.id:
            return
        key = self._ack_ids.get(m.acked_id)
        task = self._acks.get(key) if key is not None else None
        if task is not None and task.tx.answer(m.sender):
            self._drop_ack_task(task)

    def _on_request(self, m: Read | Write, now: float) -> None:
        """Serve a remote read or write (7.3.5) of a variable the application has declared; a
        request for another name is answered without a proposal and creates nothing. A repeated
        request (its response was lost) is answered again with the proposal as it is now."""
        served = self._served.get(m.sender)
        if served is not None and m.request < served:
            self.stats.filtered["outpaced"] += 1
            return
        var = self._vars.get(m.name)
        if var is None or not var.declared:
            self.stats.filtered["undeclared"] += 1
            answer = None
        else:
            if isinstance(m, Write) and (served is None or m.request > served):
                self._set_own(var, m.value, now, m.validity, ChangeCause.WRITTEN)
            answer = self._valid(var, now).get(self.id)
        self._served[m.sender] = m.request
        self._emit(m.sender, Response(self.id, self._new_id(), m.request, m.name, answer,
                                      self.incarnation))

    def _on_response(self, m: Response, now: float) -> None:
        task = self._requests.get(m.request)
        if task is None or task.target != m.sender or task.name != m.name:
            self.stats.filtered["duplicate"] += 1
            return
        del self._requests[m.request]
        if m.proposal is not None and m.proposal is not self._refused:
            var = self._variable_for(m.name, m.proposal)
            if var.arrival(m.proposal, m.msg_id) is Arrival.NEW:
                self._store_remote(var, m.proposal, now, sending=False)
        self._event(RequestDone(m.request, m.sender, m.name, True, m.proposal))

    def _request(self, agent: int, name: str, now: float, write: bool, value: Any,
                 validity: float | None) -> int:
        now = self._advance(now)
        self._require_open()
        check_name(name)
        if agent == self.id:
            raise ValueError("remote access to the own proposal; use propose() and proposals()")
        request = self._tick()
        task = RequestTask(request, agent, name, write, value, validity, Transmission(now, {agent}))
        self._requests[request] = task
        self._transmit_request(task, now)
        return request

    def _transmit_request(self, task: RequestTask, now: float) -> None:
        msg_id = self._new_id()
        task.tx.ids[msg_id] = now
        if task.write:
            message: Read | Write = Write(self.id, msg_id, task.request, task.name, task.value,
                                           task.validity, self.incarnation)
        else:
            message = Read(self.id, msg_id, task.request, task.name, self.incarnation)
        self._emit(task.target, message)
        task.tx.due = now + self._resend_time([task.target])
        self._schedule(task.tx.due, _Timer.REQUEST, task.request)

    # ------------------------------------------------------------------ team

    def _link(self, peer: int) -> Link:
        link = self._links.get(peer)
        if link is None:
            link = self._links[peer] = Link(self.config)
        return link

    def _joined(self, agent: int, now: float, trusted: frozenset[str] | None) -> None:
        self._event(AgentJoined(agent, now))
        self._engage(agent, now, trusted)
        self._schedule_team_check(now)

    def _engage(self, agent: int, now: float, trusted: frozenset[str] | None) -> None:
        """Restore consistency with a newly seen agent (7.5.4): unicast updates for every own
        proposal of level >= 2 (7.37) in a variable the application declared, inside the node's
        scopes (7.40), whose value differs from the agent's (7.39; not under collection, where
        an agent holding the same value as ours still lacks our proposal). An own proposal in an
        undeclared variable is only a copy adopted from packets; spreading it in this agent's
        name would spread whatever packets brought. Condition 7.38 (skip an agent whose proposal
        is the newer) is not applied: a newer Lamport time does not mean the agent has seen ours,
        and after restarts (a restarted agent counts from zero) two agents each holding a stale
        replica of the other both skipped the update, so a unanimous decision waited forever.
        The agent's acknowledgement carries its own proposal, so one exchange renews both
        replicas. For an agent whose restart was just believed, ``trusted`` names the variables
        in which 7.39 may judge it (None: all, it did not restart): only the one its first
        believed message brings as a command, since our answer carries ours; its other
        proposals are new, and one that arrived in its acknowledgement of someone else's command
        says nothing about whether it holds ours. Beyond ``max_tasks`` running tasks the
        engagement stops there (counted as ``task-limit``); the updates left out go with the
        next change of those proposals."""
        sync = self.sync_time(now)
        for var in list(self._vars.values()):
            if self._tasks_full():
                self.stats.filtered["task-limit"] += 1
                return
            self._update(var, agent, now, sync, trusted is None or var.name in trusted)

    def _update(self, var: Variable, agent: int, now: float, sync: float, trust: bool) -> None:
        """The engagement update of ``var``'s own proposal for ``agent``, if it needs one."""
        own = var.proposals.get(self.id)
        if own is None or not var.declared or not own.valid_at(sync) or not own.distribution.acknowledged:
            return
        if not any(within(scope_of(var.name), s) for s in self._scopes):
            return
        replica = var.proposals.get(agent)
        if trust and var.spec.ordering.adopts and replica is not None and replica.value == own.value:
            return                               # 7.39
        if (var.name, agent) in self._commands:
            return
        broadcast = self._commands.get((var.name, None))
        if broadcast is not None and agent in broadcast.tx.pending:
            return
        self._start_command(CommandTask(var.name, own, agent, Transmission(now, {agent})), now)

    def _withdrawn(self, agent: int, now: float) -> None:
        """Replace every proposal of a departed agent by the empty proposal."""
        for var in list(self._vars.values()):
            proposal = var.proposals.get(agent)
            if proposal is None or proposal.empty:
                continue
            void = Proposal(agent, EMPTY, proposal.lamport, proposal.decision_time, proposal.validity,
                            proposal.distribution, proposal.acceptance)
            self._store_remote(var, void, now, sending=False)

    def _restarted(self, agent: int, now: float) -> None:
        """``agent`` restarted and lost its memory: void everything its old run said and did here,
        so that it counts as newly joined and is engaged (7.5.4) — its proposals (and with them
        their support and acknowledgements), the tasks towards it, its team entry, its remote
        requests, its heartbeat sequence and the spikes its old run showed."""
        self._leave(agent, now, LeaveReason.RESTARTED)
        self._served.pop(agent, None)
        link = self._links.get(agent)
        if link is not None:
            link.resequence()
        for steps in (self._lamport_steps, self._clock_steps, self._seq_steps):
            steps.forget(agent)
        for var in list(self._vars.values()):
            old = var.forget(agent, restarted=True)
            if (var.name, agent) in self._ledger.costs:
                self._ledger.release(var.name, agent)
            if old is not None:
                self._notify(var, Change(var.name, agent, old, None, ChangeCause.RESTARTED))

    def _leave(self, agent: int, now: float, reason: LeaveReason) -> None:
        if not self._team.remove(agent):
            return
        self._echoes.pop(agent, None)
        self._clock_diffs.pop(agent, None)
        for task in list(self._commands.values()):
            if task.tx.drop(agent):
                self._finish_command(task, now)
        for ack in list(self._acks.values()):
            if ack.tx.drop(agent):
                self._drop_ack_task(ack)
        self._event(AgentLeft(agent, now, reason))

    def _schedule_team_check(self, now: float) -> None:
        deadline = self._team.next_deadline()
        if deadline is None:
            self._team_check = None
            return
        when = max(deadline, now)
        if self._team_check is None or when < self._team_check or self._team_check <= now:
            self._team_check = when
            self._schedule(when, _Timer.TEAM, None)

    # ------------------------------------------------------------------ timers

    def _schedule(self, when: float, kind: _Timer, key: Any) -> None:
        self._timer_seq += 1
        first = not self._timers or when < self._timers[0][0]
        heapq.heappush(self._timers, (when, self._timer_seq, kind, key))
        if len(self._timers) > self._timers_compact:
            self._compact_timers()
        if first and self._driver is not None:
            self._driver(self)

    def _compact_timers(self) -> None:
        """Drop timers that will not fire. Superseded timers stay in the heap until they come
        due (lazy deletion), and a stream of proposals with far validity times would make them
        pile up; compacting when the heap has doubled keeps it within twice the live timers."""
        self._timers = [entry for entry in self._timers if self._live(entry)]
        heapq.heapify(self._timers)
        self._timers_compact = max(2 * len(self._timers), 256)

    def _live(self, entry: tuple[float, int, _Timer, Any]) -> bool:
        when, _, kind, key = entry
        if kind is _Timer.COMMAND:
            task = self._commands.get(key)
            return task is not None and task.tx.due == when
        if kind is _Timer.ACK:
            ack = self._acks.get(key)
            return ack is not None and ack.tx.due == when
        if kind is _Timer.REQUEST:
            request = self._requests.get(key)
            return request is not None and request.tx.due == when
        if kind is _Timer.TEAM:
            return self._team_check == when
        if kind is _Timer.SLOT:
            return self._slot_at == when
        if kind is _Timer.ADOPTION:
            var = self._vars.get(key)
            return var is not None and var.undistributed is not None
        if kind is _Timer.EXPIRY:
            var = self._vars.get(key[0])
            proposal = var.proposals.get(key[1]) if var is not None else None
            return proposal is not None and proposal.lamport == key[2] and proposal.validity is not None
        return True

    def _fire(self, entry: tuple[float, int, _Timer, Any], now: float) -> None:
        _, _, kind, key = entry
        if kind is _Timer.HEARTBEAT:
            self._send_heartbeat(now)
        elif kind is _Timer.TEAM:
            self._team_check = None
            for agent in self._team.overdue(now + _EPSILON):
                self._leave(agent, now, LeaveReason.TIMEOUT)
            self._schedule_team_check(now)
        elif kind is _Timer.COMMAND:
            self._resend_command(self._commands[key], now)
        elif kind is _Timer.ACK:
            self._resend_ack(self._acks[key], now)
        elif kind is _Timer.REQUEST:
            self._resend_request(self._requests[key], now)
        elif kind is _Timer.EXPIRY:
            self._expire(key, now)
        elif kind is _Timer.ADOPTION:
            var = self._vars[key]
            own = var.proposals.get(self.id)
            if own is not None and own.lamport == var.undistributed:
                self._distribute(var, own, now)
            var.undistributed = None
        else:
            self._slot_at = None
            self._flush_held(now)

    def _send_heartbeat(self, now: float) -> None:
        """Heartbeat (7.5.1) with clock data (7.3.6) and echoes of the peers' last heartbeats,
        from which each peer measures its round-trip time on its own clock."""
        if self._clock_diffs:
            diffs = list(self._clock_diffs.values())
            self._clock.adjust(now, self.config.clock_gain * sum(diffs) / (len(diffs) + 1))
            self._clock_diffs.clear()
        peers = list(self._echoes)[: self.config.max_echoes]
        seqs = tuple(self._echoes[p][0] for p in peers)
        hold = tuple(max(now - self._echoes[p][1], 0.0) for p in peers)
        for peer in peers:
            del self._echoes[peer]
        self._hb_seq += 1
        self._beats[self._hb_seq] = now
        if len(self._beats) > _ECHOED_BEATS:
            del self._beats[next(iter(self._beats))]
        self._emit(None, Heartbeat(self.id, self._hb_seq, self.config.heartbeat_period,
                                   self._clock.target(now), tuple(peers), seqs, hold, self.incarnation))
        self._schedule(now + self.config.heartbeat_period, _Timer.HEARTBEAT, None)

    def _resend_command(self, task: CommandTask, now: float) -> None:
        if task.tx.resends >= self.config.retries:
            silent = sorted(task.tx.pending)
            task.tx.lost |= task.tx.pending
            task.tx.pending.clear()
            self._finish_command(task, now)
            for agent in silent:
                self._leave(agent, now, LeaveReason.RETRIES)
            return
        task.tx.resends += 1
        self._transmit_command(task, now, awaiting=tuple(sorted(task.tx.pending)))

    def _resend_ack(self, task: AckTask, now: float) -> None:
        if task.tx.resends >= self.config.retries:
            silent = sorted(task.tx.pending)
            self._drop_ack_task(task)
            for agent in silent:
                self._leave(agent, now, LeaveReason.RETRIES)
            return
        task.tx.resends += 1
        self._transmit_ack(task, now, awaiting=tuple(sorted(task.tx.pending)))

    def _resend_request(self, task: RequestTask, now: float) -> None:
        if task.tx.resends >= self.config.retries:
            del self._requests[task.request]
            self._event(RequestDone(task.request, task.target, task.name, False, None))
            return
        task.tx.resends += 1
        self._transmit_request(task, now)

    def _expire(self, key: tuple[str, int, int], now: float) -> None:
        name, agent, lamport = key
        var = self._vars.get(name)
        proposal = var.proposals.get(agent) if var is not None else None
        if proposal is None or proposal.lamport != lamport or proposal.validity is None:
            return
        sync = self.sync_time(now)
        if proposal.valid_at(sync):
            self._schedule(max(self._clock.local_at(proposal.validity), now + _EPSILON * 1e3),
                           _Timer.EXPIRY, key)
            return
        self._notify(var, Change(name, agent, proposal, None, ChangeCause.EXPIRED))
        self._accept(var, now, sending=False)

    # ------------------------------------------------------------------ output

    def _emit(self, dest: int | None, message: Message, force: bool = False) -> None:
        data = self.codec.encode(message)
        kind = _TYPES[type(message)]
        self.stats.sent[kind] += 1
        self.stats.sent_bytes[kind] += len(data)
        out = Outgoing(dest, data, kind)
        if self.config.mode is Mode.CYCLIC and not force and not self._in_slot(self._now):
            self._held.append(out)
            self._schedule_slot(self._now)
            return
        self._outgoing.append(out)
        if len(self._outgoing) == 1 and self._driver is not None:
            self._driver(self)

    def _in_slot(self, now: float) -> bool:
        return tdma.in_slot(self.id, self._team.members, self.config.cycle, self.sync_time(now))

    def _schedule_slot(self, now: float) -> None:
        if self._slot_at is not None:
            return
        sync = self.sync_time(now)
        start = tdma.next_slot_start(self.id, self._team.members, self.config.cycle, sync)
        # at least a microsecond ahead: float round-off or slewing may wake us just before it
        self._slot_at = max(self._clock.local_at(start), now + 1e-6)
        self._schedule(self._slot_at, _Timer.SLOT, None)

    def _flush_held(self, now: float) -> None:
        if not self._held:
            return
        if not self._in_slot(now):
            self._schedule_slot(now)
            return
        self._outgoing.extend(self._held)
        self._held.clear()
        if self._driver is not None:
            self._driver(self)

    def _event(self, event: Event) -> None:
        for listener in self._listeners:
            listener(event)

    # ------------------------------------------------------------------ helpers

    def _advance(self, now: float) -> float:
        if now > self._now:
            self._now = now
        return self._now

    def _sendable(self, name: str, value: Any) -> Any:
        """``value`` as it arrives elsewhere (:func:`normalise`); ``ValueError`` if it nests
        deeper than ``max_depth`` or is too large for a packet (the limits every receiver
        applies, docs/provide.md "Limits")."""
        value = normalise(value)
        if value is EMPTY:
            return value
        if shape(value, self.config.max_depth) is None:
            raise ValueError(f"value for {name} nests lists and maps deeper than "
                             f"max_depth={self.config.max_depth}")
        size = len(msgpack.packb(value, use_bin_type=True))
        if size > self.codec.max_value:
            raise ValueError(f"value for {name} is {size} bytes, too large for the packet limit of "
                             f"{self.config.max_packet} ({self.codec.max_value} for the value)")
        return value

    def _require_open(self) -> None:
        if self.closed:
            raise RuntimeError(f"node {self.id} has left the team")

    def _tick(self) -> int:
        """The next logical time. Received times are taken only up to three quarters of the
        identifier range (:meth:`_admit`), so this fails only after a quarter of the range in
        own ticks (2**45 with 16-bit ids), never by what packets say."""
        if self.lamport >= self.codec.max_lamport:
            raise RuntimeError(f"node {self.id}: logical clock exhausted at {self.lamport} "
                               f"(id_bits={self.config.id_bits})")
        self.lamport += 1
        return self.lamport

    def _new_id(self) -> int:
        return self.codec.message_id(self._tick(), self.id)


def _ordering(acceptance: Acceptance, name: str) -> Ordering:
    ordering = _ORDERINGS.get(acceptance)
    if ordering is None:
        raise ValueError(f"variable {name}: acceptance {acceptance.name} needs an Ordering object "
                         f"(acceptance.priority(...) or Ordering.by(...))")
    return ordering
