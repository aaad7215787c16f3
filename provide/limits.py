"""Limits on what a packet may do to a node: clock steps, value shapes, held state.

A packet is one sender's word, and a wrong or forged one must not poison the node that reads it.
Three guards, configured in :class:`~provide.config.NodeConfig` and described in docs/provide.md
("Limits"):

- :class:`StepFilter`: a clock (the Lamport clock of 7.2.1, the synchronised clock of 7.3.6)
  is moved by a large step only once the same sender has asked for such a step, in the same
  direction, in every packet and without pause for a persistence time. A corrupted or forged
  packet is a spike and is not believed (a packet with a logical time that far ahead is
  dropped, a heartbeat's clock reading ignored), and the sender's own next packet within the
  limit ends the spike; an honest peer far ahead (a node joining a team that has run for a long time, two
  groups meeting, clocks started hours apart) keeps asking and is believed after that time.
  This is the spike suppression and step-out interval of NTP's clock discipline, per sender.
- a depth limit on values (:func:`provide.proposal.shape`), enforced on decode and on propose,
  so that no value nested deeper than it ever reaches code that recurses (``repr``, ``==``,
  msgpack);
- :class:`Ledger`: the proposals held for remote senders, with their footprint, so that one
  sender, and all senders together, can make a node hold only a bounded number of variables and
  bytes. Variables the application declared are its own choice and always take proposals: when
  one needs room, proposals in variables that packets created are released first. So forged
  packets in a member's name can fill the member's share with junk, but never keep out the
  member's proposals for what the application uses.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from .proposal import Shape

#: Charged per list or map and per element on top of a value's encoded size, so that a
#: footprint bounds the memory a value takes in CPython (an empty list is 56 bytes plus the
#: 8-byte reference to it, an encoded empty list one byte), not only its bytes on the wire.
CONTAINER_COST = 64
ELEMENT_COST = 16
#: Charged per held proposal: the Proposal object, its store entry and its duplicate record.
PROPOSAL_COST = 256


def footprint(encoded_size: int, value_shape: Shape) -> int:
    """The bytes a held proposal is charged: the encoded size of its value (the node charges
    the size of the packet that brought it, a bound that needs no second encoding), its
    containers and elements, and the per-proposal overhead (see the constants above)."""
    return (encoded_size + CONTAINER_COST * value_shape.containers
            + ELEMENT_COST * value_shape.elements + PROPOSAL_COST)


class StepFilter:
    """Admits a clock step beyond ``limit`` only once the same sender has asked for steps
    beyond it, in the same direction, for ``persistence`` seconds, in every packet and with no
    pause longer than that (see the module docstring). From then on its steps in that
    direction are admitted until one of its packets is within the limit again, points the other
    way, or comes after a pause.

    ``spikes`` holds one entry per sender whose last packet was a spike (ahead, since, last).
    """

    def __init__(self, limit: float, persistence: float) -> None:
        self.limit = limit
        self.persistence = persistence
        self.spikes: dict[int, tuple[bool, float, float]] = {}

    def admit(self, sender: int, step: float, now: float) -> bool:
        if -self.limit <= step <= self.limit:
            if self.spikes:
                self.spikes.pop(sender, None)
            return True
        ahead = step > 0
        spike = self.spikes.get(sender)
        if spike is None or spike[0] is not ahead or now - spike[2] > self.persistence:
            self.spikes[sender] = (ahead, now, now)
            return False
        self.spikes[sender] = (ahead, spike[1], now)
        return now - spike[1] >= self.persistence

    def forget(self, sender: int) -> None:
        self.spikes.pop(sender, None)


@dataclass(frozen=True, slots=True)
class Holding:
    """What a node holds, against its limits: ``variables`` in its store, ``peers`` it keeps
    state for, ``remote_proposals`` and their footprint ``remote_bytes`` (every sender's),
    ``largest_sender`` the footprint of the sender holding most, ``timers`` in its heap."""

    variables: int
    peers: int
    remote_proposals: int
    remote_bytes: int
    largest_sender: int
    timers: int


@dataclass
class Ledger:
    """Footprints of the proposals held for remote senders, per sender and in total, and how
    many of each sender's are in variables the application has not declared (``undeclared``)."""

    costs: dict[tuple[str, int], int] = field(default_factory=dict)
    undeclared: Counter[int] = field(default_factory=Counter)
    held: Counter[int] = field(default_factory=Counter)
    total: int = 0
    _loose: dict[tuple[str, int], None] = field(default_factory=dict)   # undeclared, oldest first

    def hold(self, name: str, agent: int, cost: int, declared: bool) -> None:
        """Charge ``agent``'s proposal of ``name`` at ``cost``, replacing its previous one."""
        key = (name, agent)
        old = self.costs.get(key)
        if old == cost:
            return                       # the common case: a new proposal of the same size
        if old is None:
            old = 0
            if not declared:
                self.undeclared[agent] += 1
                self._loose[key] = None
        self.costs[key] = cost
        self.held[agent] += cost - old
        self.total += cost - old

    def release(self, name: str, agent: int) -> int:
        """Stop charging ``agent``'s proposal of ``name``; returns its footprint."""
        key = (name, agent)
        cost = self.costs.pop(key)
        if self._loose.pop(key, 0) is None:
            self.undeclared[agent] -= 1
        self.held[agent] -= cost
        self.total -= cost
        return cost

    def declare(self, name: str, agents: list[int]) -> None:
        """``name`` has been declared: its proposals are no longer the packets' doing."""
        for agent in agents:
            if self._loose.pop((name, agent), 0) is None:
                self.undeclared[agent] -= 1

    def loose(self, agent: int | None) -> list[tuple[str, int]]:
        """Held proposals in undeclared variables, of ``agent`` (or of anyone), oldest first."""
        return [key for key in self._loose if agent is None or key[1] == agent]
