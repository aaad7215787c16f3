"""Configuration of one PROViDE node, with the dissertation's defaults where it gives them."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from .methods import Acceptance, Decision, Distribution
from .names import check_scope


class Mode(Enum):
    """Event mode sends at once; cyclic mode sends only in the agent's TDMA slot (8.3, eq. 8.1)."""

    EVENT = "event"
    CYCLIC = "cyclic"


@dataclass(frozen=True)
class NodeConfig:
    """Every tunable of a node. Times are seconds.

    ``p_resend`` is the a-priori P(D_e <= t_r) of eq. 7.22 (0.75 in the experiments of 11.2);
    ``retries`` the retry limit c_r (10 there); ``processing`` the offset c_p of eq. 7.16.
    Before a link has delay samples, ``prior_delay``/``prior_diversity`` stand in for them.

    The ``max_*`` fields bound what packets may do to the node (docs/provide.md, "Limits"):

    - ``max_lamport_step`` and ``max_clock_step`` (seconds) are the largest steps a packet may
      move the logical and the synchronised clock by, unless its sender has asked for such
      steps in every packet, without pause, for ``step_persistence`` seconds (by default four
      heartbeat periods; it must exceed the peers' heartbeat periods). A packet with a logical
      time further ahead is dropped; a heartbeat's clock reading is ignored.
    - ``max_peer_period`` is the longest heartbeat period a peer may announce, ``max_depth``
      the deepest nesting of lists and maps in a value, ``max_peers`` how many other agents the
      node keeps state for; packets beyond them are dropped.
    - ``max_sender_variables`` is how many variables the application has not declared one
      sender may have a proposal in, ``max_sender_bytes`` the footprint all its proposals may
      have (the bytes of the packets that brought them, plus 64 per list or map, 16 per element
      and 256 per proposal), ``max_variables`` and ``max_held_bytes`` the same for the whole
      store and all senders. A proposal beyond them is not kept (its message is answered);
      proposals for declared variables get room by releasing proposals in undeclared ones.
    - ``max_tasks`` is how many distribution and acknowledgement tasks may run before packets
      start no more (engagement updates, level-3 acknowledgements); the application's own
      proposals always start theirs.

    Drops are counted in ``NodeStats.dropped``, the rest in ``NodeStats.filtered``, by reason.
    """

    id_bits: int = 16
    max_packet: int = 65507
    heartbeat_period: float = 0.5
    p_resend: float = 0.75
    processing: float = 0.0005
    resend_min: float = 0.002
    resend_max: float = 2.0
    retries: int = 10
    prior_delay: float = 0.010
    prior_diversity: float = 0.002
    delay_samples: int = 300
    delay_window: float = 30.0
    loss_decay: float = 0.05
    prior_loss: float = 0.0
    leave_threshold: float = 1e-3
    min_missed: int = 3
    max_missed: int = 40
    clock_gain: float = 0.5
    clock_slew: float = 0.5
    max_echoes: int = 64
    mode: Mode = Mode.EVENT
    cycle: float = 0.030
    scopes: tuple[str, ...] = ("/",)
    default_distribution: Distribution = Distribution.MONOTONIC_UPDATES
    default_acceptance: Acceptance = Acceptance.HAPPENED_AFTER
    default_decision: Decision = Decision.OWN_PROPOSAL
    max_notifications: int = 1000
    max_lamport_step: int = 2**24
    max_clock_step: float = 10.0
    step_persistence: float | None = None
    max_peer_period: float = 60.0
    max_depth: int = 32
    max_peers: int = 1024
    max_sender_variables: int = 1024
    max_sender_bytes: int = 2 * 2**20
    max_variables: int = 4096
    max_held_bytes: int = 16 * 2**20
    max_tasks: int = 4096
    seed: int = 0

    def __post_init__(self) -> None:
        problems = []
        if not 1 <= self.id_bits <= 32:
            problems.append(f"id_bits={self.id_bits} (1..32)")
        if not 0.0 < self.p_resend < 1.0:
            problems.append(f"p_resend={self.p_resend} (strictly between 0 and 1)")
        if self.retries < 0:
            problems.append(f"retries={self.retries} (>= 0)")
        if self.heartbeat_period <= 0.0:
            problems.append(f"heartbeat_period={self.heartbeat_period} (> 0)")
        if not 0.0 < self.resend_min <= self.resend_max:
            problems.append(f"resend_min={self.resend_min}, resend_max={self.resend_max} (0 < min <= max)")
        if not 0.0 <= self.prior_loss < 1.0:
            problems.append(f"prior_loss={self.prior_loss} (0 <= p < 1)")
        if not 0.0 < self.leave_threshold < 1.0:
            problems.append(f"leave_threshold={self.leave_threshold} (strictly between 0 and 1)")
        if not 1 <= self.min_missed <= self.max_missed:
            problems.append(f"min_missed={self.min_missed}, max_missed={self.max_missed}")
        if not 0.0 < self.clock_gain <= 1.0:
            problems.append(f"clock_gain={self.clock_gain} (0 < g <= 1)")
        if self.cycle <= 0.0:
            problems.append(f"cycle={self.cycle} (> 0)")
        if self.max_packet < 2048:
            problems.append(f"max_packet={self.max_packet} (>= 2048)")
        if self.max_lamport_step < 1:
            problems.append(f"max_lamport_step={self.max_lamport_step} (>= 1)")
        if self.max_clock_step <= 0.0:
            problems.append(f"max_clock_step={self.max_clock_step} (> 0)")
        if self.step_persistence is not None and self.step_persistence < self.heartbeat_period:
            problems.append(f"step_persistence={self.step_persistence} (>= heartbeat_period)")
        if self.max_peer_period < self.heartbeat_period:
            problems.append(f"max_peer_period={self.max_peer_period} (>= heartbeat_period)")
        if not 1 <= self.max_depth <= 64:
            problems.append(f"max_depth={self.max_depth} (1..64)")
        for name in ("max_peers", "max_sender_variables", "max_sender_bytes", "max_variables",
                     "max_held_bytes", "max_tasks"):
            if getattr(self, name) < 1:
                problems.append(f"{name}={getattr(self, name)} (>= 1)")
        for scope in self.scopes:
            try:
                check_scope(scope)
            except ValueError as error:
                problems.append(f"scopes: {error}")
        if problems:
            raise ValueError("invalid NodeConfig: " + "; ".join(problems))

    @property
    def persistence(self) -> float:
        """``step_persistence``, or four heartbeat periods when not set."""
        return 4.0 * self.heartbeat_period if self.step_persistence is None else self.step_persistence
