"""Team estimation from heartbeats (7.5.1): who is in communication range right now."""

from __future__ import annotations

from dataclasses import dataclass

from .config import NodeConfig


@dataclass(slots=True)
class Member:
    last_heard: float
    period: float
    deadline: float


@dataclass(slots=True)
class Silence:
    """An agent that ran out of retries (7.3.2) without answering anything since: how often in a
    row, until when it is held out of the team, and until when its last packet shows it in range."""

    strikes: int
    until: float
    heard_until: float = float("-inf")


class Team:
    """Agents heard from recently enough; each leaves after improbably many missed heartbeats.

    The allowed number of consecutive misses adapts to the link's estimated loss (see
    :attr:`provide.link.Link.missed_limit`), so a lossy link does not make the team flicker.
    Deadlines are computed when an agent is heard, so asking who is in range is a scan.

    An agent that left because a transmission ran out of retries is held out of the team for a
    while: its packets do not make it join again (and be engaged, 7.5.4) until the hold ends,
    and the node ignores all but its heartbeats, as if they were lost. The hold doubles with every such departure in a row, from one heartbeat
    period up to ``rejoin_hold_max``, and ends for good once the agent answers a transmission.
    Without it a link that loses most packets makes the peer join on a stray packet, be engaged
    with an update per variable, run out of retries and leave, over and over (docs/provide.md,
    "Team").
    """

    def __init__(self, config: NodeConfig) -> None:
        self._config = config
        self.members: dict[int, Member] = {}
        self._silent: dict[int, Silence] = {}

    def __contains__(self, agent: int) -> bool:
        return agent in self.members

    def heard(self, agent: int, now: float, period: float | None, missed_limit: int) -> bool:
        """Record a message from ``agent``; True if it was not in the team before.

        ``missed_limit`` is the link's current limit of consecutive missed heartbeats.
        """
        member = self.members.get(agent)
        new = member is None
        if member is None:
            silence = self._silent.get(agent)
            if silence is not None and now < silence.until:
                gap = (missed_limit + 0.5) * (period or self._config.heartbeat_period)
                silence.heard_until = max(silence.heard_until, now + gap)
                return False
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

    def silent(self, agent: int, now: float) -> None:
        """``agent`` left for want of answers: hold it out, twice as long as the last time."""
        c = self._config
        silence = self._silent.get(agent)
        strikes = 1 if silence is None else silence.strikes + 1
        hold = min(c.rejoin_hold_max, c.heartbeat_period * 2.0 ** (strikes - 1))
        self._silent[agent] = Silence(strikes, now + hold)

    def answered(self, agent: int) -> None:
        """``agent`` answered a transmission: the link works, no hold for it any more."""
        self._silent.pop(agent, None)

    def forget(self, agent: int) -> None:
        """Nothing of ``agent``'s past counts any more (it restarted, or room is needed)."""
        self.members.pop(agent, None)
        self._silent.pop(agent, None)

    def held(self, now: float) -> set[int]:
        """The agents held out of the team whose packets still show them in range."""
        return {a for a, s in self._silent.items() if s.until > now and s.heard_until > now}
