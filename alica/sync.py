"""Synchronised transitions by a three-way handshake (3.1.3, 3.6.1, 9.4).

All agents of a synchronisation's tasks transition together, or none does (without timeouts; see
below for what timeouts cost). Each agent runs one process per synchronisation instance (plan
context and synchronisation name):

1. *talk*: while its transition condition holds in a source state, the agent publishes
   ``SyncTalk(epoch, holds=True)``; ``epoch`` counts its attempts and only grows. If the condition
   stops holding before it commits, it publishes the retraction ``holds=False`` for that epoch.
2. *ready*: once it has seen every participant talk ``holds=True``, it commits to the vector ``V``
   of those epochs (its own included) and publishes ``SyncReady(V)``. A committed agent no longer
   retracts, and it sends at most one ready per epoch.
3. *transition*: once it has a ready for the same ``V`` from every participant, it transitions.

A committed agent gives up ``V`` only on evidence that ``V`` can never complete: a participant of
``V`` retracted its epoch in ``V``, moved on to a later epoch, or sent its one ready for that epoch
with a different vector. By induction none of these can happen once every participant has sent
ready for ``V`` (the first give-up would need earlier evidence), so if one agent transitions, all
do, provided the port keeps delivering the readies (PROViDE resends until acknowledged, see
:mod:`alica.provide_port`). A finished agent keeps publishing its talk and ready until every
participant has left the source states. The one escape hatch: a committed agent also gives up when
a participant is excluded from the team (presumed dead), which can break all-or-none only if that
agent was in fact alive and had received every ready.

Timeouts (:class:`alica.model.Synchronisation`, after rapyuta-robotics/alica's talk and sync
timeouts) bound an attempt on the agent's own clock, from the attempt's first talk: past
``talk_timeout`` still talking, or past ``sync_timeout`` without the transition, the agent gives
the attempt up like any other (a new epoch, which tells the others that its old one cannot
complete) and starts a new one at once if its condition holds. Past ``sync_timeout`` it never
takes the transition for that attempt, whatever arrives later.

With a timeout, all-or-none holds only as long as the readies arrive in time. That is the bound of
the two generals problem: over a channel that can lose messages no protocol bounded in time makes
every agent decide alike, since the last message of any exchange may be lost. What holds under
any loss: an agent takes the transition only once it holds a ready for the same vector from every
participant (each of whom had seen every participant's condition hold at those epochs), and never
after its own deadline. A split (some took the transition, the others abandoned it) needs a
participant to time out committed, its ready already sent, while another receives every ready of
the vector, that one's included, before its own deadline. Those that abandoned are then left in
the source state with teammates that have moved on (their new attempts cannot complete): choose
``sync_timeout`` well above the time the readies take to arrive, and give the source state another
way out (a transition that is not synchronised, which an agent may take once it is no longer
committed).
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from alica.messages import SyncReady, SyncTalk

SyncKey = tuple[str, str]
"""A synchronisation instance: (plan context, synchronisation name)."""


class Phase(enum.Enum):
    TALKING = "talking"
    RETRACTED = "retracted"
    COMMITTED = "committed"
    DONE = "done"


@dataclass
class _Process:
    epoch: int
    phase: Phase
    vector: tuple[tuple[int, int], ...] = ()
    since: float = 0.0
    started: float = 0.0
    left: bool = False


class SyncModule:
    """One agent's side of every synchronisation it takes part in."""

    def __init__(self, own_id: int, linger: float) -> None:
        self.own_id = own_id
        self.linger = linger
        self._epochs: dict[SyncKey, int] = {}
        self._processes: dict[SyncKey, _Process] = {}
        self._talk: dict[SyncKey, dict[int, tuple[int, bool]]] = {}
        self._ready: dict[SyncKey, dict[int, tuple[int, tuple[tuple[int, int], ...]]]] = {}
        self.changed = False
        self.completed = 0
        self.aborted = 0
        self.timed_out = 0

    # -- input ---------------------------------------------------------------------------------
    def on_talks(self, sender: int, talks: Iterable[SyncTalk]) -> None:
        for t in talks:
            known = self._talk.setdefault((t.context, t.sync), {})
            old = known.get(sender)
            if old is None or t.epoch > old[0] or (t.epoch == old[0] and old[1] and not t.holds):
                known[sender] = (t.epoch, t.holds)

    def on_readies(self, sender: int, readies: Iterable[SyncReady]) -> None:
        for r in readies:
            known = self._ready.setdefault((r.context, r.sync), {})
            old = known.get(sender)
            if old is None or r.epoch > old[0]:
                known[sender] = (r.epoch, r.vector)

    def forget(self, agent: int) -> None:
        for known in self._talk.values():
            known.pop(agent, None)
        for ready in self._ready.values():
            ready.pop(agent, None)

    # -- the handshake -------------------------------------------------------------------------
    def step(self, key: SyncKey, participants: Iterable[int], holds: bool, team: Iterable[int],
             now: float, *, talk_timeout: float | None = None,
             sync_timeout: float | None = None) -> bool:
        """Advance the handshake for ``key``; ``True`` when this agent must take the transition.

        ``participants`` are the agents of the synchronisation's tasks (this agent included),
        ``holds`` whether this agent's transition condition holds now, ``team`` the current team;
        the timeouts are the synchronisation's (``None``: none).
        """
        p = self._processes.get(key)
        if p is None:
            if not holds:
                return False
            p = self._processes[key] = _Process(self._next_epoch(key), Phase.TALKING, since=now,
                                                started=now)
            self.changed = True
        if p.phase is Phase.DONE:
            return False
        limit = _limit(p.phase, talk_timeout, sync_timeout)
        if limit is not None and now - p.started > limit:
            self.timed_out += 1
            self._give_up(key, p, holds, now)
            return False
        if p.phase in (Phase.TALKING, Phase.RETRACTED):
            if holds and p.phase is Phase.RETRACTED:
                p.epoch, p.phase, p.since = self._next_epoch(key), Phase.TALKING, now
                p.started = now
                self.changed = True
            elif not holds and p.phase is Phase.TALKING:
                p.phase, p.since = Phase.RETRACTED, now
                self.changed = True
            if p.phase is Phase.TALKING:
                vector = self._complete_talk(key, p, participants)
                if vector is not None:
                    p.phase, p.vector, p.since = Phase.COMMITTED, vector, now
                    self.changed = True
        if p.phase is Phase.COMMITTED:
            if self._all_ready(key, p.vector):
                p.phase, p.since = Phase.DONE, now
                self.completed += 1
                self.changed = True
                return True
            if self._cannot_complete(key, p.vector, frozenset(team)):
                self.aborted += 1
                self._give_up(key, p, holds, now)
        return False

    def _give_up(self, key: SyncKey, p: _Process, holds: bool, now: float) -> None:
        """End the attempt without the transition; a new one starts if the condition holds."""
        p.vector = ()
        p.epoch, p.since, p.started = self._next_epoch(key), now, now
        p.phase = Phase.TALKING if holds else Phase.RETRACTED
        self.changed = True

    def leave(self, key: SyncKey, now: float) -> None:
        """This agent left the source state without the synchronised transition."""
        p = self._processes.get(key)
        if p is None or p.left:
            return
        p.left = True
        if p.phase is Phase.TALKING:
            p.phase = Phase.RETRACTED
            self.changed = True
        p.since = now

    def sweep(self, now: float, moved_on: Callable[[SyncKey, int], bool]) -> None:
        """Stop publishing for finished processes once every participant has ``moved_on`` (left
        the source states or the team), and for abandoned ones after the linger time."""
        for key in sorted(self._processes):
            p = self._processes[key]
            if p.phase is Phase.DONE:
                finished = all(a == self.own_id or moved_on(key, a) for a, _ in p.vector)
                drop = finished or now - p.since > self.linger
            else:
                drop = p.left and now - p.since > self.linger
            if drop:
                del self._processes[key]
                self.changed = True

    def active(self, key: SyncKey) -> bool:
        """Whether this agent is committed in ``key`` (it must not leave the state by another way)."""
        p = self._processes.get(key)
        return p is not None and p.phase is Phase.COMMITTED and not p.left

    # -- output --------------------------------------------------------------------------------
    def talks(self) -> tuple[SyncTalk, ...]:
        return tuple(SyncTalk(k[0], k[1], p.epoch, p.phase is not Phase.RETRACTED)
                     for k, p in sorted(self._processes.items()))

    def readies(self) -> tuple[SyncReady, ...]:
        return tuple(SyncReady(k[0], k[1], p.epoch, p.vector)
                     for k, p in sorted(self._processes.items())
                     if p.phase in (Phase.COMMITTED, Phase.DONE))

    # -- internals -----------------------------------------------------------------------------
    def _next_epoch(self, key: SyncKey) -> int:
        epoch = self._epochs.get(key, 0) + 1
        self._epochs[key] = epoch
        return epoch

    def _complete_talk(self, key: SyncKey, p: _Process,
                       participants: Iterable[int]) -> tuple[tuple[int, int], ...] | None:
        """The vector to commit to, once every participant talks ``holds=True``; ``None`` while
        one does not, or while one has already committed its epoch to a different vector (that
        vector would be the only one it can complete, so committing to ours is pointless)."""
        talk = self._talk.get(key, {})
        vector = []
        for agent in sorted(set(participants) | {self.own_id}):
            if agent == self.own_id:
                vector.append((agent, p.epoch))
                continue
            t = talk.get(agent)
            if t is None or not t[1]:
                return None
            vector.append((agent, t[0]))
        result = tuple(vector)
        ready = self._ready.get(key, {})
        for agent, epoch in result:
            r = ready.get(agent)
            if r is not None and r[0] == epoch and r[1] != result:
                return None
        return result

    def _all_ready(self, key: SyncKey, vector: tuple[tuple[int, int], ...]) -> bool:
        ready = self._ready.get(key, {})
        return all(a == self.own_id or ready.get(a) == (e, vector) for a, e in vector)

    def _cannot_complete(self, key: SyncKey, vector: tuple[tuple[int, int], ...],
                         team: frozenset[int]) -> bool:
        talk = self._talk.get(key, {})
        ready = self._ready.get(key, {})
        for agent, epoch in vector:
            if agent == self.own_id:
                continue
            if agent not in team:
                return True
            t = talk.get(agent)
            if t is not None and (t[0] > epoch or (t[0] == epoch and not t[1])):
                return True
            r = ready.get(agent)
            if r is not None and (r[0] > epoch or (r[0] == epoch and r[1] != vector)):
                return True
        return False


def _limit(phase: Phase, talk_timeout: float | None, sync_timeout: float | None) -> float | None:
    """How long an attempt may last in ``phase``: the talk phase is bounded by both timeouts, the
    committed one by the sync timeout; a retracted attempt waits for its condition unbounded."""
    if phase is Phase.TALKING:
        bounds = [t for t in (talk_timeout, sync_timeout) if t is not None]
        return min(bounds) if bounds else None
    return sync_timeout if phase is Phase.COMMITTED else None
