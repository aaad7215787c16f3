"""The PROViDE mutex variable (12.2, 8.9): mutual exclusion negotiated over a lossy network.

Every agent's proposal for the variable is its view of the lock, a list ``[generation, holder,
requested, granted]``: ``holder`` is an agent id or ``-1`` (free), ``requested`` the synchronised
time of the holder's original request, ``granted`` 1 once the holder has been granted the lock,
``generation`` counts releases. A request proposes the agent's own claim; the acceptance method
(:data:`MUTEX_ORDER`) is one strict ordering that every agent applies alike:

1. a higher generation wins: a release (``[g + 1, -1, 0, 0]``) outranks the claim it ends;
2. within a generation a granted claim outranks every other claim, and a claim outranks "free";
3. among claims of the same kind the earlier request wins (first come, first served), then the
   lower holder id;
4. among copies of one lock state the longer lease wins, so a renewal replaces every copy.

So simultaneous requests are negotiated (7.4) and the oldest wins. The moment a holder learns it
is granted it marks its claim granted and re-distributes it; from then on no later request can
outrank it, however early its requester's clock: the holder is never overwritten unless its
proposal is free or invalid (12.2). An agent only claims when its view of the lock (the favourite
of the valid proposals) is free or empty, never over another agent's claim.

Every proposal carries a validity (the lease): when a holder vanishes, its claim and every copy of
it expire at the same synchronised time, and the waiting agents claim again.

Variants (12.2):

- ``STRICT``: monotonic accepts, unanimous agreement. An agent is granted the lock when every
  agent known to its store, and every agent it has heard within ``memory`` (one lease), supports
  its claim. It holds it until it releases, or its proposal is displaced, or the support the
  grant rests on lapses: the copies of its claim held by those supporters, as its store knows
  them, must stay valid (minus a ``guard`` for clock offsets). Renewals reach those copies and
  extend the hold; a holder cut off from the team loses the lock when the others' copies expire,
  which is when they may take over. Holding is latched otherwise: an agent that joins later does
  not revoke a granted lock. The memory stops an agent that has lost contact with everyone (their
  heartbeats lost, their proposals expired) from granting itself the lock while they may still
  hold it. An agent that left with a withdrawing goodbye (its copies voided before their
  validity ran out) neither ends a holding nor blocks a grant: it can take nothing over.
- ``WEAK``: monotonic updates, weak agreement (agents in range only): quicker and cheaper, but
  agents out of range are not asked and other agents may not learn the winner (their
  acknowledgements may be lost).

Assumptions (as for every agreement among the agents in range, without a fixed membership): an
agent requests only after it has been in range of the others long enough to be in their team
estimates, since an agent nobody knows cannot be asked; groups separated for longer than the
lease plus ``memory`` each go on alone and can each grant the lock (a partition), and when they
meet again the group with more releases outranks the other's holder. Agents that leave should
say so (``Node.leave``, or ``Node.forget`` by the others): an agent that vanished silently is
waited for until ``memory`` after it was last in range.
"""

from __future__ import annotations

import asyncio
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum
from typing import Any

from ..acceptance import Ordering
from ..events import AgentLeft, Change, Event, LeaveReason
from ..methods import Decision, Distribution
from ..node import Node
from ..proposal import Proposal
from .recent import RecentAgents

FREE = -1
#: The highest generation (and holder id) a lock state may carry: releases count generations up
#: by one, so an honest team never gets near it, and a forged state cannot make the next
#: release overflow the wire's integers (a forged state at the limit leaves that lock unusable).
MAX_GENERATION = 2**48 - 1


class MutexVariant(Enum):
    STRICT = "strict"   # monotonic accepts, FCFS ordering, unanimous agreement
    WEAK = "weak"       # monotonic updates, FCFS ordering, weak agreement


class MutexState(Enum):
    IDLE = "idle"         # not requested
    WAITING = "waiting"   # requested, not (yet) granted
    HELD = "held"         # granted and valid


@dataclass(frozen=True, slots=True)
class LockView:
    """One mutex proposal, parsed: ``holder`` is None for free."""

    generation: int
    holder: int | None
    requested: float = 0.0
    granted: bool = False

    @staticmethod
    def parse(value: Any) -> LockView | None:
        """The lock state a proposal value encodes, or None for anything else (an empty or
        foreign value ranks below every lock state and is never adopted as one)."""
        if not isinstance(value, list) or len(value) != 4:
            return None
        generation, holder, requested, granted = value
        if (type(generation) is not int or type(holder) is not int
                or not 0 <= generation <= MAX_GENERATION or holder > MAX_GENERATION):
            return None
        if type(requested) not in (int, float) or not math.isfinite(requested) or granted not in (0, 1):
            return None
        if holder == FREE:
            return LockView(generation, None)
        return LockView(generation, holder, float(requested), bool(granted)) if holder > 0 else None

    def value(self) -> list[Any]:
        if self.holder is None:
            return [self.generation, FREE, 0.0, 0]
        return [self.generation, self.holder, self.requested, int(self.granted)]


def _rank(proposal: Proposal) -> tuple[int, int, float, int, float]:
    """The key of :data:`MUTEX_ORDER`; the validity comes last, so that among copies of one
    lock state the one with the longest lease wins and a renewal replaces every copy."""
    view = LockView.parse(proposal.value)
    lease = math.inf if proposal.validity is None else proposal.validity
    if view is None:
        return (-1, 0, 0.0, 0, lease)
    if view.holder is None:
        return (view.generation, 0, 0.0, 0, lease)
    return (view.generation, 2 if view.granted else 1, -view.requested, -view.holder, lease)


#: The acceptance method of every mutex (see the module docstring).
MUTEX_ORDER = Ordering.by(_rank, name="mutex")

#: The distribution and decision method of each variant (12.2).
MUTEX_METHODS = {
    MutexVariant.STRICT: (Distribution.MONOTONIC_ACCEPTS, Decision.UNANIMOUS),
    MutexVariant.WEAK: (Distribution.MONOTONIC_UPDATES, Decision.WEAK_AGREEMENT),
}


class Mutex:
    """One agent's handle on a mutex variable ``name`` (all agents must use the same variant).

    ``lease`` is the default validity of proposals in seconds: how long a claim may block the
    lock if its holder vanishes; pick it above the expected time in the critical section and
    :meth:`renew` while holding longer (for example at half the lease). ``guard`` ends holding
    that much before a lease ends (the bound on the clock offset between agents). ``memory``
    (strict variant, default one lease) is how long an agent that went out of range still has to
    agree. ``settle`` (default three heartbeat periods) delays the first claim after the
    handle's creation at local time ``now`` (or its first use, if ``now`` is not given), so that
    an agent that has just arrived first hears the team and the claims it must respect
    (engagement, 7.5.4) instead of granting itself the lock alone. Pass ``restarted=True`` for
    an agent that ran before and lost its memory in a crash: as long as it has heard nobody
    since the handle's creation, it is granted the lock alone only after ``memory``, because
    the others may still count on its old run's support or hold a lock granted while it was
    down (a partition around the restart would otherwise let it take the lock at once).

    Non-blocking use (any transport, time as an argument)::

        mutex.request(now)          # ask; True if already held
        if mutex.held(now): ...     # poll (for example every control step)
        mutex.release(now)          # V(); also withdraws a request not yet granted

    Blocking use on the asyncio transport: ``await mutex.p()`` then ``mutex.v(now)``.
    """

    def __init__(self, node: Node, name: str, variant: MutexVariant = MutexVariant.STRICT,
                 lease: float = 2.0, guard: float = 0.02, settle: float | None = None,
                 now: float | None = None, memory: float | None = None, restarted: bool = False) -> None:
        if lease <= 0.0 or guard < 0.0 or guard >= lease:
            raise ValueError(f"mutex {name}: need lease > guard >= 0, got lease={lease}, guard={guard}")
        self.node = node
        self.name = name
        self.variant = variant
        self.lease = lease
        self.guard = guard
        self.settle = 3.0 * node.config.heartbeat_period if settle is None else settle
        self.memory = lease if memory is None else memory
        self._settled_at: float | None = None if now is None else now + self.settle
        self.restarted = restarted
        distribution, decision = MUTEX_METHODS[variant]
        node.declare(name, distribution, MUTEX_ORDER, decision)
        node.subscribe(name, self._on_change)
        self._recent = RecentAgents(node, self.memory)   # before our listener: it sees departures first
        node.add_listener(self._on_event)
        self._requested: float | None = None       # sync time of the pending request (FCFS key)
        self._request_lease = lease
        self._claim: list[Any] | None = None       # the own claim value while requesting/holding
        self._granted = False
        self._supporters: frozenset[int] = frozenset()   # whose support the grant rests on
        self._seized = False                        # the grant rests on the own claim alone
        self._generation = 0                        # highest generation seen
        self._now = -math.inf                       # latest local time given to this handle
        self._waiters: list[asyncio.Future[None]] = []
        self._grants = 0

    # ------------------------------------------------------------------ application interface

    def request(self, now: float, lease: float | None = None) -> bool:
        """Ask for the lock (non-blocking P). Returns :meth:`held`. Repeated calls keep the
        original request time, so the request keeps its place in the first-come order."""
        self._time(now)
        if self._requested is None:
            if lease is not None and lease <= self.guard:
                raise ValueError(f"mutex {self.name}: lease {lease} must exceed the guard {self.guard}")
            self._requested = self.node.sync_time(now)
            self._request_lease = lease if lease is not None else self.lease
        self._try_claim()
        return self.held(now)

    def held(self, now: float) -> bool:
        """True while this agent holds the lock (see the variants in the module docstring)."""
        self._time(now)
        if self._claim is None:
            self._try_claim()                        # a request deferred while settling
            if self._claim is None:
                return False
        if self._granted and not self._holding_valid(now):
            self._granted = False
        if not self._granted:
            self._check_grant()
        return self._granted

    def seize(self, now: float) -> bool:
        """Take the lock without the team's agreement, when the own claim stands: no claim this
        agent knows of outranks it. For an agent whose radio fails it when the agreement cannot
        form; the mutex alone then no longer excludes others, so the caller must have its own
        guarantee against the agents it cannot reach (a vehicle: what its sensors see).

        Against the agents it can reach the seized lock still excludes: the claim is marked
        granted, so no later claim outranks it and none of them is granted while this agent's
        copy backs its own claim instead of theirs; and one granted before would have needed
        that copy's support, which an agent whose own claim stands never gave. The holding
        rests on the own claim alone (its lease; renew it).

        An agent that hears nobody may seize at a generation the team has long left behind: a
        release of a later generation, from a holder it never heard, outranks its claim when it
        arrives. Nobody holds what a release or a claim not yet granted stands for, so the
        seized lock moves to that generation (the own claim, granted, at the displacing
        generation) instead of being lost and leaving its holder supporting another agent's
        claim; only another agent's granted claim ends it (:meth:`_keep_seized`). Returns
        :meth:`held`."""
        self._time(now)
        if self._claim is None:
            self._try_claim()
        if self._claim is not None and not self._granted and self.node.own(self.name, now) == self._claim:
            self._latch(frozenset(), seized=True)   # the own proposal is the claim: by the
        return self.held(now)                       # acceptance rule, nothing known outranks it

    def secure_until(self, now: float) -> float:
        """Until when (synchronised time) the current holding stands on the copies known now:
        the earliest validity, less the guard, of the own claim and of every supporter's copy
        (supporters gone with a goodbye excepted); ``-inf`` while not held. Renewals extend it
        as they reach the supporters; a supporter that vanished without its goodbye ends the
        holding when its copy expires, so a holder that needs the lock for a while (a vehicle
        crossing a junction) should start only with that while covered."""
        if not self.held(now):
            return -math.inf
        proposals = self.node.proposals(self.name, now)
        sync = self.node.sync_time(now)
        copies = [proposals[self.node.id]] + [p for p in map(proposals.get, self._supporters)
                                             if p is not None and not self._gone(p, sync)]
        return min(math.inf if p.validity is None else p.validity for p in copies) - self.guard

    def release(self, now: float) -> None:
        """Leave the critical section (V), or withdraw a request. Only the agent whose claim is
        its own proposal proposes anything; otherwise it just stops asking.

        A granted claim is released by the next generation's "free", which outranks every claim
        of its own. A claim never granted is withdrawn within its generation: its agent cannot
        know that no other claim of that generation was granted (one it never heard of, in a
        part of the team it cannot reach), and a release of the next generation would end that
        grant. Copies of the withdrawn claim elsewhere then block the lock until its lease ends,
        or until the agent claims again, when it takes up its old claim (:meth:`_try_claim`)."""
        self._time(now)
        claim, self._claim = self._claim, None
        self._requested = None
        self._granted = False
        if claim is not None and self.node.own(self.name, now) == claim:
            view = LockView.parse(claim)
            assert view is not None
            self._propose(LockView(view.generation + (1 if view.granted else 0), None).value(), self.lease)

    def v(self, now: float) -> None:
        """Dijkstra's V: :meth:`release`."""
        self.release(now)

    def renew(self, now: float, lease: float | None = None) -> None:
        """Extend the lease of a held lock from now (re-proposes the same claim)."""
        if not self.held(now):
            raise RuntimeError(f"mutex {self.name}: agent {self.node.id} does not hold it")
        self._propose(self._claim, lease if lease is not None else self.lease)  # type: ignore[arg-type]

    async def p(self, clock: Callable[[], float] = time.monotonic, lease: float | None = None,
                timeout: float | None = None) -> None:
        """Blocking P for the asyncio transport: request and wait until held. On timeout the
        request is withdrawn and :class:`TimeoutError` raised. ``clock`` must be the node's
        local clock (the UDP transport uses ``time.monotonic``)."""
        loop = asyncio.get_running_loop()
        deadline = None if timeout is None else loop.time() + timeout
        if self.request(clock(), lease):
            return
        while True:
            future: asyncio.Future[None] = loop.create_future()
            self._waiters.append(future)
            if self._claim is None and self._settled_at is not None:     # still settling
                loop.call_later(max(self._settled_at - clock(), 0.0), self._wake_waiters)
            remaining = None if deadline is None else max(deadline - loop.time(), 0.0)
            try:
                await asyncio.wait_for(future, remaining)
            except TimeoutError:
                self.release(clock())
                raise TimeoutError(f"mutex {self.name} not granted within {timeout} s") from None
            if self.held(clock()):
                return

    def state(self, now: float) -> MutexState:
        if self.held(now):
            return MutexState.HELD
        return MutexState.IDLE if self._requested is None else MutexState.WAITING

    def holder(self, now: float) -> int | None:
        """The holder in this agent's view: the highest-ranked valid claim, or None if free."""
        best = MUTEX_ORDER.favourite(self.node.proposals(self.name, now).values())
        view = None if best is None else LockView.parse(best.value)
        return None if view is None else view.holder

    @property
    def grants(self) -> int:
        """How many times this agent has been granted the lock."""
        return self._grants

    # ------------------------------------------------------------------ negotiation

    def _time(self, now: float) -> None:
        if now > self._now:
            self._now = now
        if self._settled_at is None:
            self._settled_at = now + self.settle
        self._recent.listen(self._now)

    def _propose(self, value: list[Any], lease: float) -> None:
        # Inside callbacks the node is at its own current time: calls with an earlier local
        # time use it (a node never goes back in time), so self._now is safe to pass.
        now = self._now
        self.node.propose(self.name, value, now, self.node.sync_time(now) + lease)

    def _supports(self, proposal: Proposal | None, sync: float) -> bool:
        """``proposal`` backs the own claim (marked granted or not) beyond the guard time."""
        if proposal is None or (proposal.validity is not None and sync + self.guard >= proposal.validity):
            return False
        view, claim = LockView.parse(proposal.value), LockView.parse(self._claim)
        return (view is not None and claim is not None and view.generation == claim.generation
                and view.holder == claim.holder and view.requested == claim.requested)

    def _gone(self, proposal: Proposal | None, sync: float) -> bool:
        """``proposal`` was voided by its agent's goodbye (7.5.1, withdraw): the empty proposal
        before its validity ran out, which expiry cannot produce. An agent that announced it
        left can take nothing over, so it neither ends a holding nor blocks a grant."""
        return proposal is not None and proposal.empty and (
            proposal.validity is None or sync + self.guard < proposal.validity)

    def _holding_valid(self, now: float) -> bool:
        """The own claim stands and so does the support the grant rests on: every agent that
        supported it at the grant still does, in this agent's store, beyond the guard time. A
        supporter's copy expiring (or changing) ends holding, since that agent may take over
        once its copy expires; renewals reach the supporters' copies and extend it."""
        proposals = self.node.proposals(self.name, now)
        own = proposals.get(self.node.id)
        if own is None or own.value != self._claim:
            return False
        sync = self.node.sync_time(now)
        return self._supports(own, sync) and all(
            self._supports(p, sync) or self._gone(p, sync) for p in map(proposals.get, self._supporters))

    def _check_grant(self) -> None:
        """Latch the grant the moment the decision supports the own claim, and mark the claim
        granted so that no later request can outrank it."""
        if self._claim is None or self._granted:
            return
        self._supporters = frozenset()
        if not self._holding_valid(self._now) or self.node.decide(self.name, self._now) != self._claim:
            return
        sync = self.node.sync_time(self._now)
        proposals = self.node.proposals(self.name, self._now)
        if self.variant is MutexVariant.STRICT and not all(
                self._supports(p, sync) or self._gone(p, sync) for p in map(proposals.get, self._recent.agents(sync))):
            return                                   # someone heard lately has not agreed yet
        if (self.variant is MutexVariant.STRICT and self.restarted and not self._recent.anyone
                and self._settled_at is not None and self._now < self._settled_at - self.settle + self.memory):
            return                                   # restarted and heard nobody: not alone yet
        self._latch(frozenset(a for a, p in proposals.items() if a != self.node.id and self._supports(p, sync)))

    def _latch(self, supporters: frozenset[int], seized: bool = False) -> None:
        """Hold the lock on ``supporters``' copies (on the own claim alone if ``seized``), and
        mark the own claim granted so that no later request can outrank it."""
        self._supporters = supporters
        self._seized = seized
        self._granted = True
        self._grants += 1
        view = LockView.parse(self._claim)
        assert view is not None
        if not view.granted:
            self._claim = LockView(view.generation, view.holder, view.requested, True).value()
            self._propose(self._claim, self._request_lease)

    def _try_claim(self) -> None:
        """Claim if a request is pending and the lock is free or empty in this agent's view."""
        if self._requested is None or self.node.closed:
            return
        if self._settled_at is not None and self._now < self._settled_at:
            return                                   # still learning the team
        proposals = self.node.proposals(self.name, self._now)
        own = proposals.get(self.node.id)
        if self._claim is not None and own is not None and own.value == self._claim:
            return                                   # our claim stands; wait for agreement
        best = MUTEX_ORDER.favourite(proposals.values())
        view = None if best is None else LockView.parse(best.value)
        if view is not None and view.holder == self.node.id and not view.granted:
            self._claim = best.value                 # an earlier claim of ours stands: take it
            self._requested = view.requested         # up again, with its place in the order
            self._granted = False
            self._propose(self._claim, self._request_lease)
            return
        if view is not None and view.holder is not None:
            return                                   # someone's claim stands: wait
        generation = self._generation if view is None else view.generation
        claim = LockView(generation, self.node.id, self._requested).value()
        self._claim = claim
        self._granted = False
        self._propose(claim, self._request_lease)

    def _on_change(self, change: Change) -> None:
        self._recent.on_change(change)
        for proposal in (change.old, change.new):
            view = None if proposal is None else LockView.parse(proposal.value)
            if view is not None and view.generation > self._generation:
                self._generation = view.generation
        if change.agent in self._supporters and self._gone(change.new, self.node.sync_time(self._now)):
            # Its goodbye voided its copy: it takes nothing over, so the holding no longer rests
            # on that copy, not even once the void's validity has passed. The node reports no
            # departure for an agent that had already timed out of its team; this change is
            # then the only news of the goodbye.
            self._supporters -= {change.agent}
        if (self._granted and change.agent == self.node.id and (change.new is None or change.new.value != self._claim)
                and not self._keep_seized(change.new)):
            self._granted = False                    # displaced (a partition healed) or expired
        self._try_claim()
        self._check_grant()
        self._wake_waiters()

    def _keep_seized(self, displacing: Proposal | None) -> bool:
        """Move a seized lock to the generation of the own proposal that displaced it, if that
        stands for nobody holding: a release, or a claim not granted (see :meth:`seize`). Called
        while the node is notifying the adoption, so the new claim replaces the adopted copy
        before any acknowledgement carries it: the holder never backs the displacing claim. The
        moved claim comes after a displacing claim in the first-come order, so that claim's
        grant, if one is still on its way here, outranks it."""
        if not self._seized or displacing is None:
            return False
        view, mine = LockView.parse(displacing.value), LockView.parse(self._claim)
        if view is None or mine is None or (view.granted and view.holder != self.node.id):
            return False                             # expired, or another agent holds it
        requested = mine.requested
        if view.holder not in (None, self.node.id):
            requested = max(requested, math.nextafter(view.requested, math.inf))
        self._claim = LockView(view.generation, self.node.id, requested, True).value()
        self._propose(self._claim, self._request_lease)
        return True

    def _on_event(self, event: Event) -> None:
        if isinstance(event, AgentLeft):
            if event.reason not in (LeaveReason.TIMEOUT, LeaveReason.RETRIES):
                # It said goodbye, the application knows it left, or it restarted: it takes
                # nothing over, so the holding no longer rests on its copy, not even once that
                # copy's validity has passed (the recent agents have seen the departure already).
                self._supporters -= {event.agent}
            self._check_grant()                      # a smaller team may complete agreement
            self._wake_waiters()

    def _wake_waiters(self) -> None:
        waiters, self._waiters = self._waiters, []
        for future in waiters:
            if not future.done():
                future.set_result(None)
