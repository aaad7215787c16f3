"""Team estimation from heartbeats (7.5.1): who is in communication range right now."""

from __future__ import annotations

from dataclasses import dataclass

from .config import NodeConfig


@dataclass(slots=True)
class Member:
    last_heard: float
    period: float
    deadline: float


class Team:
    """Agents heard from recently enough; each leaves after improbably many missed heartbeats.

    The allowed number of consecutive misses adapts to the link's estimated loss (see
    :attr:`provide.link.Link.missed_limit`), so a lossy link does not make the team flicker.
    Deadlines are computed when an agent is heard, so asking who is in range is a scan.
    """

    def __init__(self, config: NodeConfig) -> None:
        self._config = config
        self.members: dict[int, Member] = {}

    def __contains__(self, agent: int) -> bool:
        return agent in self.members

    def heard(self, agent: int, now: float, period: float | None, missed_limit: int) -> bool:
        """Record a message from ``agent``; True if it was not in the team before.

        ``missed_limit`` is the link's current limit of consecutive missed heartbeats.
        """
        member = self.members.get(agent)
        new = member is None
        if member is None:
            member = self.members[agent] = Member(now, period or self._config.heartbeat_period, now)
        else:
            if now > member.last_heard:
                member.last_heard = now
            if period is not None:
                member.period = period
        member.deadline = member.last_heard + (missed_limit + 0.5) * member.period
        return new

    def present(self, agent: int, now: float) -> bool:
        member = self.members.get(agent)
        return member is not None and member.deadline > now

    def alive(self, now: float) -> set[int]:
        return {a for a, m in self.members.items() if m.deadline > now}

    def overdue(self, now: float) -> list[int]:
        return [a for a, m in self.members.items() if m.deadline <= now]

    def next_deadline(self) -> float | None:
        return min((m.deadline for m in self.members.values()), default=None)

    def remove(self, agent: int) -> bool:
        return self.members.pop(agent, None) is not None
