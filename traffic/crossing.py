"""The crossing plan every vehicle agent runs in ALICA: approach, negotiate, cross, leave.

One plan, one task (every vehicle of the zone crosses; the entry point takes any number), four
states:

- **Approach** — the vehicle drives on and listens: it has just joined the junction's medium and
  must hear the vehicles already there (their heartbeats, plans and claims) before it asks for
  anything. It keeps its stopping distance to the stop line.
- **Negotiate** — the strategy negotiates a right to cross (a trajectory slot, or mutexes over the
  conflict areas); still no right, so the stopping distance is kept.
- **Cross** — the right is decided: the vehicle drives it. It falls back to Negotiate if it has
  to give the right up while it can still stop.
- **Left** (success) — the rear has cleared every conflict area; the agent withdraws.

The behaviours do the per-step work through a :class:`CrossingStrategy`, so one plan serves both
PROViDE controllers; the slot strategy's trajectory query runs through the plan's variables ``dt``
(entry time from now) and ``v`` (entry speed) and the constraint the strategy attaches to the plan's
runtime condition, as an ALICA query (3.4) answered by CNSMT.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

from alica import (BasicBehaviour, Behaviour, Condition, EntryPoint, Plan, Program, Role, State,
                   StateKind, Status, Task, Transition, Variable)
from alica.context import ConstraintContext, Context
from provide import Node
from traffic.geometry import Link, NetworkGeometry
from traffic.occupancy import Kinematics
from traffic.perception import View, objection
from traffic.zones import Approach

__all__ = ["CrossingStrategy", "VehicleBeliefs", "crossing_program"]

#: What a vehicle without a sensor view of its junction objects to every right with.
BLIND = "(no view)"
#: Domains of the plan variables: entry time from now (s) and entry speed (m/s).
PLAN_HORIZON_S = 120.0
MIN_ENTRY_SPEED = 0.5
MAX_ENTRY_SPEED = 40.0


class CrossingStrategy(Protocol):
    """How a controller negotiates and drives a crossing; called by the plan's behaviours (and,
    for :meth:`right_link`, :meth:`clearance` and :meth:`give_up`, by the controller's checks
    every step)."""

    def joined(self, beliefs: VehicleBeliefs) -> None: ...
    def left(self, beliefs: VehicleBeliefs) -> None: ...
    def approach(self, beliefs: VehicleBeliefs) -> None: ...
    def ready(self, beliefs: VehicleBeliefs) -> bool: ...
    def negotiate(self, beliefs: VehicleBeliefs, ctx: Context) -> None: ...
    def cross(self, beliefs: VehicleBeliefs, ctx: Context) -> None: ...
    def cleared(self, beliefs: VehicleBeliefs) -> bool: ...
    def violates(self, beliefs: VehicleBeliefs) -> bool: ...
    def envelope(self, beliefs: VehicleBeliefs) -> float | None: ...
    def constraint(self, cctx: ConstraintContext) -> Any: ...
    def right_link(self, beliefs: VehicleBeliefs) -> str | None:
        """The link the vehicle's right (or the right it is about to take) is for."""
    def clearance(self, beliefs: VehicleBeliefs) -> dict[str, float]:
        """Per conflict area of that link, the seconds from now before which no other vehicle
        may arrive there: when this one will have left it, plus its safety gap."""
    def give_up(self, beliefs: VehicleBeliefs) -> None:
        """Drop the right while the vehicle can still stop (it keeps its stopping distance and
        negotiates again)."""


@dataclass
class VehicleBeliefs:
    """What one vehicle agent knows at a junction: its own state (from its sensors, here SUMO),
    its node, and the strategy's working state. It is the ALICA engine's world."""

    vehicle: str
    junction: str
    node: Node
    kinematics: Kinematics
    geometry: NetworkGeometry
    step: float
    strategy: CrossingStrategy
    approach: Approach
    leader: Approach | None = None
    followers: tuple[Approach, ...] = ()
    """The vehicles behind it on its approach lane that its sensors see, nearest first."""
    sim_now: float = 0.0
    local_now: float = 0.0
    speed_wish: float | None = None
    has_right: bool = False
    asked_at: float | None = None
    """Simulation time the vehicle first asked for a right (entered Negotiate): decision latency
    runs from here to the right."""
    memory: dict[str, Any] = field(default_factory=dict)
    """The strategy's per-vehicle state."""
    view: View | None = None
    """Its rank in the fixed right of way and the other vehicles of the junction its sensors see
    (:mod:`traffic.perception`); None before the first step, or with no move at the junction."""
    heard: frozenset[str] = frozenset()
    """The vehicles in its PROViDE team: the ones the negotiation reaches."""
    covered: frozenset[str] = frozenset()
    """The vehicles in its team when it took its current right: they agreed to it."""
    agreed: bool = True
    """Whether its current right was agreed by the negotiation; one taken without (its radio
    failing) rests on its sensors alone, which must then clear every vehicle it sees."""
    left_zone: bool = False
    """Whether it has left the junction's zone: its crossing is over, whatever its state says."""

    def observe(self, sim_now: float, local_now: float, approach: Approach, leader: Approach | None,
                followers: tuple[Approach, ...], view: View | None, heard: frozenset[str]) -> None:
        """Take in this step's sensing; the behaviours' last speed wish stands until they run."""
        self.sim_now = sim_now
        self.local_now = local_now
        self.approach = approach
        self.leader = leader
        self.followers = followers
        self.view = view
        self.heard = heard

    def objection(self, link: Link, clear: Callable[[], Mapping[str, float]], everyone: bool = False) -> str | None:
        """The vehicle outside the negotiation (with ``everyone``, any vehicle: for a right the
        negotiation did not agree to) that forbids a right on ``link`` with the occupancy
        ``clear()`` (:func:`traffic.perception.objection`; asked for only when there is such a
        vehicle), or None; without a view of its own, the vehicle's sensors object."""
        if self.view is None:
            return BLIND
        exempt = frozenset() if everyone else self.heard | self.covered
        unheard = [s for s in self.view.seen if s.vehicle not in exempt]
        if not unheard:
            return None
        other = objection(link, self.view.rank, clear(), unheard, self.geometry, self.step)
        return None if other is None else other.vehicle

    def take_right(self, agreed: bool = True) -> None:
        """The right is decided: the vehicles heard now are the ones that agreed to it (none, for
        a right taken without the negotiation's agreement)."""
        self.has_right = True
        self.agreed = agreed
        self.covered = self.heard if agreed else frozenset()

    @property
    def sync_now(self) -> float:
        return self.node.sync_time(self.local_now)


def _beliefs(ctx: Context) -> VehicleBeliefs:
    return ctx.world  # type: ignore[no-any-return]


class Approaching(BasicBehaviour):
    def run(self, ctx: Context) -> Status:
        b = _beliefs(ctx)
        b.strategy.approach(b)
        return Status.RUNNING


class Negotiating(BasicBehaviour):
    def initialise(self, ctx: Context) -> None:
        b = _beliefs(ctx)
        if b.asked_at is None:
            b.asked_at = b.sim_now

    def run(self, ctx: Context) -> Status:
        b = _beliefs(ctx)
        b.strategy.negotiate(b, ctx)
        return Status.RUNNING


class Crossing(BasicBehaviour):
    def run(self, ctx: Context) -> Status:
        b = _beliefs(ctx)
        b.strategy.cross(b, ctx)
        return Status.RUNNING


def _ready(ctx: Context) -> bool:
    b = _beliefs(ctx)
    return b.strategy.ready(b)


def _has_right(ctx: Context) -> bool:
    return _beliefs(ctx).has_right


def _gave_up(ctx: Context) -> bool:
    b = _beliefs(ctx)
    return not b.has_right and not b.approach.inside


def _cleared(ctx: Context) -> bool:
    b = _beliefs(ctx)
    return b.left_zone or b.strategy.cleared(b)


def _always(ctx: Context) -> bool:
    return True


def _constraint(cctx: ConstraintContext) -> Any:
    b: VehicleBeliefs = cctx.world
    return b.strategy.constraint(cctx)


def crossing_program() -> Program:
    """The ALICA program of a vehicle agent (see the module docstring)."""
    cross = Task("cross")
    frequency = 10.0
    plan = Plan(
        "Crossing",
        states=(
            State("Approach", (Behaviour("Listen", Approaching, frequency=frequency),)),
            State("Negotiate", (Behaviour("Ask", Negotiating, frequency=frequency),)),
            State("Cross", (Behaviour("Drive", Crossing, frequency=frequency),)),
            State("Left", kind=StateKind.SUCCESS),
        ),
        entry_points=(EntryPoint("cross", cross, "Approach", 1, None),),
        transitions=(
            Transition("Approach", "Negotiate", Condition(_ready), name="ready"),
            Transition("Negotiate", "Cross", Condition(_has_right), name="right decided"),
            Transition("Cross", "Negotiate", Condition(_gave_up), name="right given up"),
            Transition("Cross", "Left", Condition(_cleared), name="cleared"),
        ),
        runtime_condition=Condition(_always, constraint=_constraint, variables=("dt", "v")),
        variables=(Variable("dt", 0.0, PLAN_HORIZON_S), Variable("v", MIN_ENTRY_SPEED, MAX_ENTRY_SPEED)),
    )
    return Program(plan, (Role("vehicle", {"cross": 1.0}),))
