"""The team observer: who is in the team, in which plans, with which role (3.3, 9.5).

Agents broadcast their plan trees periodically. An agent is excluded from the team once more
consecutive plan trees are missing than packet loss explains: with bursts of lost messages
modelled as Poisson with mean ``lambda``, equation 3.2 gives ``p(k >= n)``, and the agent is
excluded after the smallest ``n`` with ``p(k >= n) < p_down`` missing messages (22 for
``lambda = 10``, ``p_down = 1e-3``: 2.2 s at 10 Hz, as in the dissertation).

Persistent agent states (9.5): a plan tree also carries, for each task, the remaining estimated
execution time (the entry point's validity). A silent agent stays in the team, frozen in the
plans and tasks of its last plan tree, until the latest of these validities has elapsed, so that
teammates neither re-allocate its task nor pull it into new ones while it is out of range.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from alica.messages import PlanTree, PlanTreeEntry


def exclusion_count(burst_mean: float, p_down: float) -> int:
    """Equation 3.2: the smallest ``n`` with ``p(k >= n) = 1 - e^-l sum_{i<n} l^i/i! < p_down``."""
    if burst_mean <= 0 or not 0 < p_down < 1:
        raise ValueError(f"need burst_mean > 0 and 0 < p_down < 1, got {burst_mean}, {p_down}")
    term = math.exp(-burst_mean)
    cumulative = 0.0
    n = 0
    while 1.0 - cumulative >= p_down:
        cumulative += term
        n += 1
        term *= burst_mean / n
    return n


@dataclass
class _Member:
    role: str | None = None
    last_heard: float = -math.inf
    tree: PlanTree | None = None
    by_context: dict[str, PlanTreeEntry] | None = None
    persist_until: float = -math.inf
    forgotten_seq: int = -1


class TeamObserver:
    """The engine's view of its teammates, built from the plan trees and role messages it gets."""

    def __init__(self, own_id: int, own_role: str, timeout: float) -> None:
        self.own_id = own_id
        self.own_role = own_role
        self.timeout = timeout
        self._members: dict[int, _Member] = {}
        self._team: tuple[int, ...] = (own_id,)
        self._silent: frozenset[int] = frozenset()

    # -- input ---------------------------------------------------------------------------------
    def on_plan_tree(self, sender: int, tree: PlanTree, now: float) -> bool | None:
        """Record a plan tree: ``True`` if its content differs from the sender's previous one,
        ``False`` for a fresh copy of the same, ``None`` for an outpaced (older) one, ignored."""
        m = self._members.setdefault(sender, _Member())
        if m.tree is not None and tree.seq <= m.tree.seq and now - m.last_heard <= self.timeout:
            return None
        if m.tree is None and tree.seq <= m.forgotten_seq:
            return None         # a late copy from before the application said it left
        changed = m.tree is None or m.tree.revision != tree.revision
        m.tree = tree
        m.last_heard = now
        if changed:
            m.by_context = {e.context: e for e in tree.entries}
        validities = [e.validity for e in tree.entries if e.validity is not None]
        m.persist_until = now + max(validities) if validities else -math.inf
        return changed

    def on_role(self, sender: int, role: str) -> None:
        self._members.setdefault(sender, _Member()).role = role

    def forget(self, agent: int) -> None:
        """The application saw ``agent`` leave (for example it announced it): drop its plans now
        (its role is kept, should it come back)."""
        m = self._members.get(agent)
        if m is not None:
            if m.tree is not None:
                m.forgotten_seq = m.tree.seq
            m.tree = None
            m.by_context = None
            m.persist_until = -math.inf

    # -- maintenance ---------------------------------------------------------------------------
    def update(self, now: float) -> bool:
        """Recompute the team at ``now``; ``True`` if its membership changed."""
        team = [self.own_id]
        silent = []
        for agent in sorted(self._members):
            m = self._members[agent]
            if m.role is None or m.tree is None:
                continue
            if now - m.last_heard <= self.timeout:
                team.append(agent)
            elif now < m.persist_until:
                team.append(agent)
                silent.append(agent)
            else:
                m.tree = None       # gone: its plans no longer count (its role is kept)
                m.by_context = None
        new = tuple(sorted(team))
        changed = new != self._team
        self._team = new
        self._silent = frozenset(silent)
        return changed

    # -- queries -------------------------------------------------------------------------------
    @property
    def team(self) -> tuple[int, ...]:
        """Members in ascending id, this agent included (as of the last :meth:`update`)."""
        return self._team

    def is_silent(self, agent: int) -> bool:
        """Whether ``agent`` stays only by the validity of its tasks (persistent state, 9.5)."""
        return agent in self._silent

    def role_of(self, agent: int) -> str | None:
        if agent == self.own_id:
            return self.own_role
        m = self._members.get(agent)
        return None if m is None else m.role

    def entry(self, agent: int, context: str) -> PlanTreeEntry | None:
        """What ``agent``'s latest plan tree says it runs in ``context``, if anything."""
        m = self._members.get(agent)
        if m is None or m.by_context is None:
            return None
        return m.by_context.get(context)
