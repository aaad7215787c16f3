"""``provide-slots``: trajectories negotiated through PROViDE, planned by CNSMT.

Every vehicle of a junction's zone proposes its own *slot* on the junction's variable
``/junction/<id>/slots`` (monotonic updates, collection acceptance: each agent proposes only its
own plan): its link, the synchronised time and speed at which its front reaches the stop line,
and the occupancy window that entry gives on every conflict area of its link (the model of
:mod:`traffic.occupancy`, the same physics the reservation baseline plans with).

**Planning.** A vehicle asks CNSMT, through an ALICA query over the crossing plan's variables
``dt`` (entry time from now) and ``v`` (entry speed), for the earliest entry whose windows keep
``gap_s`` from the windows of every plan it must respect — disjunctions
``exit_a + gap <= enter_b or exit_b + gap <= enter_a`` per shared conflict area — behind the plan
of the vehicle ahead on its lane, and reachable from its current state. The answer is checked
with the exact occupancy model before it is proposed.

**Order.** Conflicts between plans are resolved by one strict ordering every vehicle applies
alike: a committed slot before an uncommitted one, then the smaller order key, then the lower
agent id. A vehicle plans around every plan ranked above its own and re-plans when one of them
comes to conflict with its plan; it never displaces a committed one.

**Platoons.** A vehicle's order key is the Lamport time of its first proposal, unless it belongs
to a platoon: the vehicles close behind it on its lane that take the same link, which its
sensors see, get a *tail* in its slot, windows reserving the time they need to follow it
through, as far as the tail stays clear of every plan it must respect; and a follower for whom
the vehicle ahead reserved takes that vehicle's key and may reserve for one follower fewer. So
the crossing streams take turns by platoons instead of vehicle by vehicle (each turn costs the
clearing time and ``gap_s``), and a platoon has at most ``platoon`` vehicles: a vehicle at the
head of its lane waits, per conflicting lane, for at most the platoons whose heads proposed
before it. A tail is a reservation, not a right: every follower still plans, agrees and commits
its own slot.

**Commitment.** A vehicle drives its slot only after weak agreement in the sense of 7.2.4: every
vehicle in range has acknowledged its current plan, and no valid plan known to it conflicts
(a PROViDE decision method over the replicated proposals and the acknowledgements). It must also
be within ``commit_m`` of its stop line, where every vehicle that could conflict is within radio
range, and have listened to the zone for ``listen_s``. Then it re-proposes the slot marked
committed and drives it; until then it keeps its stopping distance to the line and re-plans. A
committed vehicle that falls behind its slot while it can still stop gives it up and asks again.

Safety argument (the one the tests and benchmarks check): if two conflicting slots were both
committed, the later committer had acknowledged the earlier one's plan before that commit, so its
store held that plan (committed slots never change) and its own decision saw the conflict. The
order, keys and tails included, decides only who plans around whom, never whether a vehicle may
drive: that is the agreement's, so the argument does not depend on it.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from alica.context import ConstraintContext, Context
from cnsmt import And, Or, max_, min_, sqrt
from provide import EMPTY, Acceptance, DecisionView, Distribution
from traffic.controllers.base import ControlContext
from traffic.controllers.negotiated import NegotiatedController
from traffic.crossing import MIN_ENTRY_SPEED, VehicleBeliefs
from traffic.geometry import ConflictSpan
from traffic.occupancy import (BRAKING_SHARE, EntryPlan, Window, achievable, behind_plan,
                               commanded_speed, earliest_entry)
from traffic.scenario import non_negative_problems, positive_problems

__all__ = ["ProvideSlots", "Slot", "slot_agreement"]



@dataclass(frozen=True)
class Slot:
    """One vehicle's plan at a junction, as it travels in its PROViDE proposal."""

    vehicle: str
    link: str
    time: float
    speed: float
    cross_speed: float
    accel: float
    length: float
    committed: bool
    first: int | None
    """The slot's place in the order: the Lamport time of the vehicle's first proposal here (None
    in that first proposal itself), or of its platoon head's."""
    windows: tuple[Window, ...]
    """The vehicle's own occupancy of each conflict area of its link."""
    members: int = 0
    """How many of the vehicles behind it on its lane and link it reserves for (its platoon's tail)."""
    tail: tuple[Window, ...] = ()
    """Per conflict area, from the first of those followers' entry to the last one's exit."""

    def value(self) -> list[Any]:
        """The slot as it travels: a list, not a map, its windows in the order of its link's
        conflict areas (which every vehicle knows from the map) as millisecond offsets from
        ``time``, each rounded outwards, and its speeds, acceleration and length in thousandths.
        A slot is in most of a vehicle's messages; with the area names and 64-bit floats it took
        244 bytes (396 with a tail) instead of about 90 (120)."""
        return [self.vehicle, self.link, self.time, _milli(self.speed), _milli(self.cross_speed),
                _milli(self.accel), _milli(self.length), self.committed, self.first, self.members,
                _offsets(self.windows, self.time), _offsets(self.tail, self.time)]

    @staticmethod
    def parse(value: Any, areas: Callable[[str], tuple[str, ...]]) -> Slot | None:
        """The slot a proposal value encodes, or None for anything else (empty, foreign, or with
        windows that do not match its link's ``areas``)."""
        if not isinstance(value, list) or len(value) != 12:
            return None
        vehicle, link, time, speed, cross, accel, length, committed, first, members, own, tail = value
        try:
            names = areas(str(link))
            time = float(time)
            return Slot(str(vehicle), str(link), time, int(speed) / 1000, int(cross) / 1000,
                        int(accel) / 1000, int(length) / 1000, bool(committed),
                        None if first is None else int(first), _windows(own, names, time, False),
                        int(members), _windows(tail, names, time, True))
        except (KeyError, TypeError, ValueError):
            return None

    def quantised(self) -> Slot:
        """The slot as the others will read it (to the millisecond, windows rounded outwards)."""
        return Slot.parse(self.value(), lambda _: tuple(w.area for w in self.windows))  # type: ignore[return-value]

    def plan(self) -> EntryPlan:
        return EntryPlan(self.link, self.time, self.speed, self.cross_speed, self.accel)

    @property
    def occupied(self) -> tuple[Window, ...]:
        """Every window the slot claims: the vehicle's own and its platoon tail's."""
        return self.windows + self.tail

    def conflicts(self, other: Slot, gap: float) -> bool:
        """Whether two slots of different links (tails included) come closer than ``gap`` on a
        shared area."""
        return other.link != self.link and _clash(self.occupied, other.occupied, gap)

    @property
    def clears(self) -> float:
        return max((w.exit for w in self.occupied), default=self.time)


#: The resolution of a slot's windows on the air. Each is rounded outwards by up to this, so
#: vehicles plan ``gap_s`` plus twice this apart: a plan at the gap's edge must still keep the
#: gap once both windows are read back (else it would conflict with what it was planned around).
MILLISECOND = 1e-3


def _milli(x: float) -> int:
    return round(x * 1000.0)


def _offsets(windows: tuple[Window, ...], origin: float) -> list[int]:
    """Enter and exit of each window in milliseconds after ``origin``: enters rounded down,
    exits up (so a window never shrinks), each within a nanosecond so that a slot read back
    encodes to the same numbers."""
    out = []
    for w in windows:
        out += [math.floor((w.enter - origin) * 1000.0 + 1e-6), math.ceil((w.exit - origin) * 1000.0 - 1e-6)]
    return out


def _windows(offsets: Any, areas: tuple[str, ...], origin: float, optional: bool) -> tuple[Window, ...]:
    if not isinstance(offsets, list) or (len(offsets) != 2 * len(areas) and not (optional and not offsets)):
        raise ValueError(f"{len(offsets) if isinstance(offsets, list) else offsets!r} offsets for {len(areas)} areas")
    return tuple(Window(area, origin + int(offsets[2 * i]) / 1000, origin + int(offsets[2 * i + 1]) / 1000)
                 for i, area in enumerate(areas) if offsets)


def _clash(windows: Iterable[Window], others: Iterable[Window], gap: float) -> bool:
    """Whether one of ``others`` comes closer than ``gap`` to one of ``windows`` on its area."""
    mine: dict[str, list[Window]] = {}
    for w in windows:
        mine.setdefault(w.area, []).append(w)
    return any(not m.separated(w, gap) for w in others for m in mine.get(w.area, ()))


def rank(slot: Slot, lamport: int, agent: int) -> tuple[bool, int, int]:
    """The strict order of slots (higher ranks first): committed, earlier first proposal, lower id."""
    first = lamport if slot.first is None else slot.first
    return (slot.committed, -first, -agent)


def slot_agreement(gap: float, areas: Callable[[str], tuple[str, ...]]):
    """Weak agreement for slots (7.2.4): the own slot, once every agent in range acknowledged it
    and no valid slot known conflicts with it; else EMPTY. ``areas`` names the conflict areas of
    a link, in the order its slots list their windows."""

    def decide(view: DecisionView) -> Any:
        own = view.own
        mine = None if own is None else Slot.parse(own.value, areas)
        if mine is None or not (view.team - {view.agent}) <= view.acknowledged:
            return EMPTY
        for agent, proposal in view.proposals.items():
            other = Slot.parse(proposal.value, areas) if agent != view.agent else None
            if other is not None and mine.conflicts(other, gap):
                return EMPTY
        return own.value  # type: ignore[union-attr]

    decide.__name__ = "slot_agreement"
    return decide


@dataclass
class _Query:
    """What one planning query is about, prepared by the behaviour for the constraint builder."""

    d: float
    dt_min: float
    brake_delay: tuple[float, float, float]
    """``(c0, k, cap)``: entering at speed ``v`` takes at least ``c0 + k (cap - v)^2`` seconds
    (cruise at the lane speed ``cap``, then brake to ``v``)."""
    v_max: float
    v_late: float
    accel: float
    cross_speed: float
    length: float
    spans: Mapping[str, ConflictSpan]
    blocking: tuple[Window, ...]
    """Windows of the plans to respect, relative to now, on areas of this vehicle's link; not
    those that end ``gap`` before the earliest entry (no entry can come near them: they would
    only make the problem bigger)."""
    follow: float
    """Earliest entry (relative to now) behind the vehicle ahead."""


@dataclass(frozen=True)
class _Standing:
    """What a vehicle plans around, and with which place in the order it proposes."""

    leader: Slot | None
    """The slot of the vehicle ahead on its lane."""
    blocking: list[Window]
    """Windows (tails included) on areas of its link of every slot of another link that is
    committed or ranked above its own."""
    key: int | None
    """The order key it proposes with: its platoon head's while the vehicle ahead reserved for
    it, else its own first proposal's (None before that one)."""
    members: int
    """How many of its followers it may still reserve for (the platoon bound)."""


class SlotStrategy:
    """The crossing strategy of ``provide-slots`` (see the module docstring)."""

    def __init__(self, params: ProvideSlots.Params, context: ControlContext) -> None:
        self.params = params
        self.context = context
        self.decision = slot_agreement(params.gap_s, self.areas)
        self._planning_gap = params.gap_s + 2 * MILLISECOND
        self._areas: dict[str, tuple[str, ...]] = {}

    def areas(self, link: str) -> tuple[str, ...]:
        """The conflict areas of a link, in the order of its spans (and of a slot's windows);
        read for every slot parsed, so kept per link."""
        names = self._areas.get(link)
        if names is None:
            names = self._areas[link] = tuple(span.area for span in self.context.geometry.spans(link))
        return names

    def _variable(self, b: VehicleBeliefs) -> str:
        return f"/junction/{b.junction}/slots"

    # ------------------------------------------------------------------ lifecycle

    def joined(self, b: VehicleBeliefs) -> None:
        b.memory["joined"] = b.local_now
        b.node.declare(self._variable(b), Distribution.MONOTONIC_UPDATES, Acceptance.COLLECTION,
                       self.decision)

    def left(self, b: VehicleBeliefs) -> None:
        """Nothing to release: the goodbye of the departing node withdraws the slot."""

    # ------------------------------------------------------------------ phases

    def approach(self, b: VehicleBeliefs) -> None:
        b.speed_wish = None

    def ready(self, b: VehicleBeliefs) -> bool:
        return b.approach.link is not None and b.local_now - b.memory["joined"] >= self.params.listen_s

    def negotiate(self, b: VehicleBeliefs, ctx: Context) -> None:
        slot = self._own(b)
        if slot is None or slot.link != b.approach.link.id or self._must_replan(b, slot):
            slot = self._replan(b, ctx, slot)
        if slot is None:
            b.speed_wish = None
            return
        b.speed_wish = self._speed(b, slot)
        if b.approach.distance <= self.params.commit_m and \
                Slot.parse(b.node.decide(self._variable(b), b.local_now), self.areas) == slot:
            if b.objection(b.approach.link, lambda: self._clearance(b, slot)) is not None:
                self.context.recorder.yielded_to_unheard(b.vehicle, b.junction)
                return
            if not slot.committed:
                slot = dataclasses.replace(slot, committed=True, first=self._first(b, slot))
                b.node.propose(self._variable(b), slot.value(), b.local_now, self._validity(slot))
            b.take_right()

    def cross(self, b: VehicleBeliefs, ctx: Context) -> None:
        slot = self._own(b)
        a = b.approach
        if slot is None or not slot.committed:
            b.has_right = False
            return
        if not a.inside and a.link is not None:
            kin = b.kinematics
            lane_speed = kin.limit(self.context.geometry.lane_speeds[a.lane])
            if behind_plan(b.sync_now, a.distance, a.speed, slot.plan(), kin, lane_speed,
                           kin.limit(a.link.speed_limit), self.params.late_tolerance_s,
                           self.params.stop_margin_m, a.link.length + kin.length):
                b.has_right = False                    # give the slot up while it can still stop
                self._replan(b, ctx, None)
                return
        b.speed_wish = self._speed(b, slot)

    def right_link(self, b: VehicleBeliefs) -> str | None:
        slot = self._own(b)
        return None if slot is None else slot.link

    def clearance(self, b: VehicleBeliefs) -> dict[str, float]:
        slot = self._own(b)
        return {} if slot is None else self._clearance(b, slot)

    def _clearance(self, b: VehicleBeliefs, slot: Slot) -> dict[str, float]:
        """Per area, seconds from now until the slot's window (or, if the vehicle can no longer
        make the slot, the best it can still do) ends, plus the tolerance and the gap."""
        a = b.approach
        now = b.sync_now
        exits = {w.area: w.exit for w in slot.windows}
        if not a.inside and a.link is not None:
            kin = b.kinematics
            best = achievable(now, a.distance, a.speed, slot.plan(), kin,
                              kin.limit(self.context.geometry.lane_speeds[a.lane]), kin.limit(a.link.speed_limit))
            for w in best.windows(self.context.geometry.spans(slot.link), kin.length):
                exits[w.area] = max(exits.get(w.area, w.exit), w.exit)
        margin = self.params.late_tolerance_s + self.params.gap_s - now
        return {area: exit_ + margin for area, exit_ in exits.items()}

    def give_up(self, b: VehicleBeliefs) -> None:
        """The committed slot stays proposed (others keep planning around it, which is safe) until
        the vehicle plans again, as it must once it falls behind the slot."""
        b.has_right = False

    def cleared(self, b: VehicleBeliefs) -> bool:
        a = b.approach
        spans = self.context.geometry.spans(a.link.id) if a.link is not None else ()
        rear = a.position - b.kinematics.length
        return a.inside and all(rear > span.exit for span in spans)

    def violates(self, b: VehicleBeliefs) -> bool:
        """The front is past the stop line without a committed slot."""
        return b.approach.inside and not b.has_right and not self.cleared(b)

    def envelope(self, b: VehicleBeliefs) -> float | None:
        if b.has_right or b.approach.inside:
            return None
        return self._stopping(b)

    # ------------------------------------------------------------------ planning

    def constraint(self, cctx: ConstraintContext) -> Any:
        """The slot problem of the prepared query, over ``dt`` and ``v`` (see the module doc).
        Its numbers are parameters (``cctx.param``): every query with as many windows to respect
        has the same terms, which CNSMT lowers and compiles once."""
        b: VehicleBeliefs = cctx.world
        q: _Query = b.memory["query"]
        dt, v = cctx.var("dt"), cctx.var("v")
        p = cctx.param
        acc, vc, length = p("acc", q.accel), p("vc", q.cross_speed), p("length", q.length)
        ramp = (vc * vc - v * v) / (2.0 * acc)

        def reach(s: Any) -> Any:                      # time from the line to arc length s
            return (sqrt(v * v + 2.0 * acc * min_(s, ramp)) - v) / acc + max_(0.0, s - ramp) / vc

        gap = p("gap", self._planning_gap)
        c0, k, cap = (p(name, x) for name, x in zip(("c0", "k", "cap"), q.brake_delay))
        parts = [dt >= p("dt_min", max(q.dt_min, q.follow)), v <= p("v_max", q.v_max),
                 dt >= c0 + k * (cap - v) * (cap - v),   # braking to a slow entry takes time
                 Or(v <= p("v_late", q.v_late), dt * v <= p("d", q.d))]   # late and fast needs room
        for i, w in enumerate(q.blocking):
            span = q.spans[w.area]
            parts.append(Or(dt + reach(p(f"out{i}", span.exit) + length) + gap <= p(f"enter{i}", w.enter),
                            p(f"exit{i}", w.exit) + gap <= dt + reach(p(f"in{i}", span.enter))))
        return And(*parts), -dt + 0.01 * v

    def _replan(self, b: VehicleBeliefs, ctx: Context, old: Slot | None) -> Slot | None:
        """Ask CNSMT for the earliest safe slot, check it exactly, and propose it."""
        a = b.approach
        if a.link is None or a.inside:
            return old
        link = a.link
        kin = b.kinematics
        lane_speed = kin.limit(self.context.geometry.lane_speeds[a.lane])
        link_speed = kin.limit(link.speed_limit)
        dt_min, v_max = earliest_entry(a.distance, a.speed, kin, lane_speed, link_speed)
        now = b.sync_now
        spans = {s.area: s for s in self.context.geometry.spans(link.id)}
        standing = self._standing(b, old)
        if standing is None:
            return old                                 # the vehicle ahead has no slot yet
        leader_slot, blocking = standing.leader, standing.blocking
        follow = 0.0
        if leader_slot is not None:
            follow = leader_slot.plan().time_at(leader_slot.length + kin.min_gap + v_max * kin.tau) - now
            v_max = min(v_max, max(leader_slot.plan().speed_at(now + follow), MIN_ENTRY_SPEED))
        v_max = max(v_max, MIN_ENTRY_SPEED)
        cap = max(lane_speed, a.speed, MIN_ENTRY_SPEED)
        b.memory["query"] = _Query(
            d=a.distance, dt_min=dt_min,
            brake_delay=(a.distance / cap + (cap - a.speed) ** 2 / (2.0 * kin.accel * cap),
                         1.0 / (2.0 * kin.decel * BRAKING_SHARE * cap), cap),
            v_max=v_max,
            v_late=max(math.sqrt(2.0 * kin.accel * max(a.distance - self.params.stop_margin_m, 0.0)),
                       MIN_ENTRY_SPEED),
            accel=kin.accel, cross_speed=max(link_speed, v_max), length=kin.length, spans=spans,
            blocking=tuple(Window(w.area, w.enter - now, w.exit - now) for w in blocking
                           if w.exit - now + self._planning_gap > max(dt_min, follow)),
            follow=follow)
        # the query is bound to this vehicle's own distance, speed and windows: no other vehicle
        # asks it, so its solution seeds only this vehicle's next query (docs/alica.md)
        result = ctx.query(["dt", "v"], work_budget=self.params.work_budget, share=False)
        if not result.sat:
            return old
        slot = self._checked(b, now + result.value("dt"), result.value("v"), link, spans, blocking,
                             dt_min, follow, standing.key)
        if slot is None:
            return old
        slot = self._with_tail(b, slot, spans, blocking, standing.members).quantised()
        b.node.propose(self._variable(b), slot.value(), b.local_now, self._validity(slot))
        b.memory.setdefault("first", b.node.proposals(self._variable(b), b.local_now)[b.node.id].lamport)
        return slot

    def _checked(self, b: VehicleBeliefs, time: float, speed: float, link: Any,
                 spans: Mapping[str, ConflictSpan], blocking: list[Window], dt_min: float,
                 follow: float, first: int | None) -> Slot | None:
        """The solver's answer as a slot, if the exact occupancy model agrees it is safe."""
        kin = b.kinematics
        now = b.sync_now
        a = b.approach
        if time < now + max(dt_min, follow) - 1e-6:
            return None
        lane_speed = kin.limit(self.context.geometry.lane_speeds[a.lane])
        if now + earliest_entry(a.distance, a.speed, kin, lane_speed, speed)[0] > time + 0.05:
            return None                                # not reachable: too fast for that entry
        plan = EntryPlan(link.id, time, speed, max(kin.limit(link.speed_limit), speed), kin.accel)
        windows = plan.windows(spans.values(), kin.length)
        if _clash(windows, blocking, self._planning_gap):
            return None
        return Slot(b.vehicle, link.id, plan.time, plan.speed, plan.cross_speed, plan.accel,
                    kin.length, False, first, windows)

    def _standing(self, b: VehicleBeliefs, mine: Slot | None) -> _Standing | None:
        """Where the vehicle stands among the slots it knows (see :class:`_Standing`); None while
        the vehicle ahead has no slot (first come, first served along a lane)."""
        me = b.node.id
        leader = b.leader.vehicle if b.leader is not None else None
        link = b.approach.link.id
        slots = [(agent, slot, proposal.lamport)
                 for agent, proposal in b.node.proposals(self._variable(b), b.local_now).items()
                 if agent != me and (slot := Slot.parse(proposal.value, self.areas)) is not None]
        ahead = next(((slot, lamport) for _, slot, lamport in slots if slot.vehicle == leader), None)
        if leader is not None and ahead is None:
            return None
        leader_slot = None if ahead is None else ahead[0]
        key, members = b.memory.get("first"), self.params.platoon - 1
        if leader_slot is not None and leader_slot.link == link and leader_slot.members > 0:
            key = ahead[1] if leader_slot.first is None else leader_slot.first   # type: ignore[index]
            members = leader_slot.members - 1
        committed = mine is not None and mine.committed
        my_rank = (committed, -math.inf if key is None else -key, -me)
        areas = {s.area for s in self.context.geometry.spans(link)}
        blocking = [w for agent, slot, lamport in slots
                    if slot.link != link and (slot.committed or rank(slot, lamport, agent) > my_rank)
                    for w in slot.occupied if w.area in areas]
        return _Standing(leader_slot, blocking, key, members)

    def _with_tail(self, b: VehicleBeliefs, slot: Slot, spans: Mapping[str, ConflictSpan],
                   blocking: list[Window], members: int) -> Slot:
        """The slot with its platoon tail: windows for up to ``members`` of the vehicles its
        sensors see behind it on its lane, in order, that take the same link and can follow it
        closely (each within ``platoon_gap_s`` of a car-following headway behind the one ahead),
        as long as their passages stay ``gap_s`` clear of every window it must respect. Those
        followers plan their own slots in that time and rank as this vehicle does, so the
        crossing streams do not interleave vehicle by vehicle."""
        kin = b.kinematics
        plan = slot.plan()
        headway = plan.time_at(kin.length + kin.min_gap + slot.speed * kin.tau) - plan.time
        now = b.sync_now
        lane_speeds = self.context.geometry.lane_speeds
        entry = slot.time
        enter: dict[str, float] = {}
        exit_: dict[str, float] = {}
        count = 0
        for follower in b.followers[:max(members, 0)]:
            if follower.link is None or follower.link.id != slot.link:
                break
            fkin = self.context.kinematics(follower.vehicle)
            earliest = now + earliest_entry(follower.distance, follower.speed, fkin,
                                            fkin.limit(lane_speeds[follower.lane]),
                                            fkin.limit(follower.link.speed_limit))[0]
            if earliest > entry + headway + self.params.platoon_gap_s:
                break
            entry = max(entry + headway, earliest)
            windows = EntryPlan(slot.link, entry, slot.speed, slot.cross_speed, slot.accel).windows(
                spans.values(), fkin.length)
            if _clash(windows, blocking, self._planning_gap):
                break
            for w in windows:
                enter.setdefault(w.area, w.enter)
                exit_[w.area] = max(exit_.get(w.area, w.exit), w.exit)
            count += 1
        tail = tuple(Window(area, enter[area], exit_[area]) for area in enter)
        return dataclasses.replace(slot, members=count, tail=tail)

    def _must_replan(self, b: VehicleBeliefs, slot: Slot) -> bool:
        """The own slot conflicts with one it must respect, or is no longer reachable."""
        if b.local_now < b.memory.get("next_replan", -math.inf):
            return False
        waiting = b.approach.speed < MIN_ENTRY_SPEED
        b.memory["next_replan"] = b.local_now + (self.params.waiting_replan_s if waiting else self.params.replan_s)
        standing = self._standing(b, slot)
        if standing is None:
            return False
        if _clash(slot.occupied, standing.blocking, self.params.gap_s):
            return True
        spans = {s.area: s for s in self.context.geometry.spans(slot.link)}
        if self._with_tail(b, slot, spans, standing.blocking, standing.members).members > slot.members:
            return True                                # more followers can join its platoon
        a = b.approach
        kin = b.kinematics
        dt_min, _ = earliest_entry(a.distance, a.speed, kin, kin.limit(self.context.geometry.lane_speeds[a.lane]),
                                   kin.limit(a.link.speed_limit))
        now = b.sync_now
        return now + dt_min > slot.time + self.params.late_tolerance_s or slot.time - (now + dt_min) > self.params.improve_s

    # ------------------------------------------------------------------ helpers

    def _own(self, b: VehicleBeliefs) -> Slot | None:
        proposal = b.node.proposals(self._variable(b), b.local_now).get(b.node.id)
        return None if proposal is None else Slot.parse(proposal.value, self.areas)

    def _first(self, b: VehicleBeliefs, slot: Slot) -> int:
        return b.memory["first"] if slot.first is None else slot.first

    def _validity(self, slot: Slot) -> float:
        return slot.clears + self.params.validity_margin_s

    def _speed(self, b: VehicleBeliefs, slot: Slot) -> float | None:
        a = b.approach
        lane = a.link.from_lane if a.inside and a.link else a.lane
        lane_speed = b.kinematics.limit(self.context.geometry.lane_speeds[lane])
        return commanded_speed(b.sync_now, a.distance, slot.plan(), b.kinematics, lane_speed,
                               self.context.step_length, self.params.stop_margin_m)

    def _stopping(self, b: VehicleBeliefs) -> float | None:
        a = b.approach
        lane_speed = b.kinematics.limit(self.context.geometry.lane_speeds[a.lane])
        return commanded_speed(b.sync_now, a.distance, None, b.kinematics, lane_speed,
                               self.context.step_length, self.params.stop_margin_m)


class ProvideSlots(NegotiatedController):
    """Trajectory slots planned by CNSMT and negotiated through PROViDE (weak agreement)."""

    @dataclass(frozen=True)
    class Params(NegotiatedController.Params):
        gap_s: float = 1.25
        """Minimum planned time between two conflicting vehicles' occupancies of one conflict
        area. Above the 1.0 s near-miss threshold by the 0.1-0.2 s that step-wise tracking of a
        plan can be off, so that planned passages are not measured as near misses."""
        commit_m: float = 100.0
        """A vehicle commits its slot only this close to its stop line (all conflicting vehicles
        are then within radio range of each other)."""
        listen_s: float = 1.0
        """Time in the zone before the first proposal, to hear the vehicles already there."""
        replan_s: float = 0.3
        """How often an uncommitted slot is checked against the plans it must respect."""
        waiting_replan_s: float = 1.0
        """The same for a vehicle standing at its line. It waits because its slot was not agreed
        or a vehicle it cannot hear objects, and each new plan is a new proposal that must be
        agreed afresh: at 90 % loss on ``cross2`` re-planning every 0.3 s cost a CNSMT query and
        a distribution per waiting vehicle each time, most of a run's time and 10,000 messages
        per vehicle, without crossing any sooner."""
        improve_s: float = 2.0
        """Re-plan an uncommitted slot that is this much later than the earliest reachable entry."""
        late_tolerance_s: float = 0.4
        """How far a committed vehicle may fall behind its slot before it gives it up."""
        stop_margin_m: float = 1.0
        platoon: int = 8
        """At most this many consecutive vehicles of one lane and link cross as a platoon: the
        first reserves for the others behind it (its tail) and they rank as it does. A vehicle
        at the head of its lane therefore waits, for each conflicting lane, for at most one
        platoon whose head proposed before it (docs/traffic.md, "Platoons")."""
        platoon_gap_s: float = 1.0
        """A follower joins the platoon if it can enter within this of a car-following headway
        behind the vehicle ahead; one further back starts its own."""
        validity_margin_s: float = 10.0
        """A slot stays valid this long after its planned clearing (against vanished vehicles)."""
        work_budget: int = 60
        """CNSMT's deterministic work budget per planning query (batched local-search steps and
        SAT conflicts). The two-variable slot problems that have a solution are solved well within
        it; more only makes the queries without one dearer (at 400 the 600 s design-demand run had
        the same metrics, and a real-time factor of 8.5 instead of 13)."""

        def problems(self) -> dict[str, str]:
            return super().problems() | positive_problems(
                self, "commit_m", "replan_s", "waiting_replan_s", "improve_s", "late_tolerance_s",
                "validity_margin_s"
            ) | non_negative_problems(self, "gap_s", "listen_s", "stop_margin_m", "platoon_gap_s") | (
                {} if self.work_budget > 0 else {"work_budget": f"must be > 0, got {self.work_budget}"}) | (
                {} if self.platoon >= 1 else {"platoon": f"must be >= 1, got {self.platoon}"})

    def make_strategy(self) -> SlotStrategy:
        return SlotStrategy(self.params, self.context)
