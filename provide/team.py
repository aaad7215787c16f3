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
    """An agent that ran out of retries (7.3.2) without answering anything since: its last hold,
    until when it is held out of the team, and until when its heartbeats show it in range."""

    hold: float
    until: float
    heard_until: float = float("-inf")


class Team:
    """Agents heard from recently enough; each leaves after improbably many missed heartbeats.

    The allowed number of consecutive misses adapts to the link's estimated loss (see
    :attr:`provide.link.Link.missed_limit`), so a lossy link does not make the team flicker.
    Deadlines are computed when an agent is heard, so asking who is in range is a scan.

    An agent that left because a transmission ran out of retries is held out of the team for a
    while: until the hold ends its packets do not make it join again (and be engaged, 7.5.4),
    and the node ignores all but its heartbeats, as if they were lost, so that every guarantee
    that holds under loss holds with holds. A heartbeat of it that echoes one of this node's
    ends the hold at once: the agent hears this node again, and two agents holding each other
    out meet again as soon as their heartbeats get through both ways. The first such departure
    holds nothing; the hold is one heartbeat period at the second in a row and doubles with every
    further one, up to ``rejoin_hold_max``; it is forgotten once the agent answers a transmission. Without it a link that loses most packets
    makes the peer join on a stray packet, be engaged with an update per variable, run out of
    retries and leave, over and over (docs/provide.md, "Team, engagement, disengagement").
    """

    def __init__(self, config: NodeConfig) -> None:
        self._config = config
        self.members: dict[int, Member] = {}
        self._silent: dict[int, Silence] = {}

    def __contains__(self, agent: int) -> bool:
        return agent in self.members

    def heard(self, agent: int, now: float, period: float | None, missed_limit: int,
              echoed: bool = False) -> bool:
        """Record a message from ``agent``; True if it was not in the team before, False also
        when it is held out (then the node ignores the message unless it is a heartbeat).

        ``missed_limit`` is the link's current limit of consecutive missed heartbeats; ``echoed``
        says that the message is a heartbeat echoing one of this node's.
        """
        member = self.members.get(agent)
        new = member is None
        if member is None:
            silence = self._silent.get(agent)
            if silence is not None and now < silence.until:
                if not echoed:
                    if period is not None:
                        silence.heard_until = max(silence.heard_until, now + (missed_limit + 0.5) * period)
                    return False
                silence.until = now              # it hears this node again: back (the next hold doubles)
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
        """``agent`` left for want of answers: hold it out, twice as long as the last time (the
        first time not at all)."""
        c = self._config
        silence = self._silent.get(agent)
        if silence is None:
            hold = 0.0                   # once may be bad luck (at 60 % loss one task in seven)
        else:
            hold = min(c.rejoin_hold_max, 2.0 * silence.hold or c.heartbeat_period)
        self._silent[agent] = Silence(hold, now + hold)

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
