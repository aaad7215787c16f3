"""The checks that keep `provide-slots` vehicles apart, each on hand-built inputs: the conflict
between two slots, the commit rule (weak agreement), and the exact occupancy re-check that stands
between the solver's answer and a proposal. Each would let two vehicles share a conflict area if
it were wrong, whatever the solver does."""

from __future__ import annotations

import dataclasses

import pytest

from provide import EMPTY, Acceptance, DecisionView, Distribution
from provide import Proposal as Replica
from slot_scene import CROSS, NS, NW, WE, Node, beliefs, on, slot, strategy
from traffic.controllers.slots import Slot
from traffic.occupancy import Window

STRATEGY = strategy([])
GAP = STRATEGY.params.gap_s
SHARED = "C:1x10"                       # where north-south and west-east cross


def at(s: Slot, area: str, enter: float, exit: float) -> Slot:
    """``s`` with its window on ``area`` moved to [enter, exit] (others unchanged)."""
    return dataclasses.replace(s, windows=tuple(Window(w.area, enter, exit) if w.area == area else w
                                                for w in s.windows))


def agreement(own: Slot, others: dict[int, Slot], acknowledged: set[int], team: set[int] | None = None):
    replicas = {1: own, **others}
    view = DecisionView(1, {a: Replica(a, s.value(), 5, 0.0, None, Distribution.MONOTONIC_UPDATES,
                                       Acceptance.COLLECTION) for a, s in replicas.items()},
                        frozenset(team if team is not None else replicas), frozenset(acknowledged))
    return STRATEGY.decision(view)


MINE = at(slot("ns.1", NS, 10.0), SHARED, 11.0, 12.0)


@pytest.mark.parametrize("enter, conflict", [(13.25, False), (13.249, True), (9.75, True), (8.75, False)])
def test_two_links_conflict_exactly_when_their_windows_come_closer_than_the_gap(enter, conflict):
    other = at(slot("we.1", WE, 10.0), SHARED, enter, enter + 1.0)
    assert MINE.conflicts(other, GAP) is conflict and other.conflicts(MINE, GAP) is conflict


def test_slots_of_one_link_never_conflict_and_a_tail_counts_as_the_slot():
    same = at(slot("ns.2", NS, 10.0), SHARED, 11.0, 12.0)           # the vehicle behind, same link
    assert not MINE.conflicts(same, GAP)
    clear = at(slot("we.1", WE, 10.0), SHARED, 20.0, 21.0)
    assert not MINE.conflicts(clear, GAP)
    platoon = dataclasses.replace(MINE, members=2, tail=(Window(SHARED, 12.0, 20.5),))
    assert platoon.conflicts(clear, GAP) and clear.conflicts(platoon, GAP)


def test_the_commit_rule_needs_every_acknowledgement_and_no_conflicting_slot():
    clear = at(slot("we.1", WE, 10.0), SHARED, 13.25, 14.0)
    clash = at(slot("we.2", WE, 10.0), SHARED, 12.5, 13.5)
    behind = at(slot("ns.2", NS, 12.0), SHARED, 12.0, 13.0)
    assert agreement(MINE, {2: clear, 3: behind}, {2, 3}) == MINE.value()
    assert agreement(MINE, {2: clear, 3: behind}, {2}) is EMPTY              # 3 has not answered
    assert agreement(MINE, {2: clear}, {2}, team={1, 2, 4}) is EMPTY          # nor has 4, unheard
    assert agreement(MINE, {2: clear, 3: clash}, {2, 3}) is EMPTY            # a conflicting slot
    committed = dataclasses.replace(clash, committed=True)
    assert agreement(MINE, {3: committed}, {3}) is EMPTY                     # committed or not


def test_a_solver_answer_that_clashes_is_not_proposed():
    """The exact occupancy re-check: an entry time the solver returns is checked against every
    window to respect with the exact plan, whatever the solver's own constraint said."""
    s = strategy(["ns.1"])
    me = on(NS, "ns.1", 40.0, 10.0)
    b = beliefs(s, me, Node(1, {}))
    spans = {span.area: span for span in CROSS.spans(NS.id)}
    free = s._checked(b, 6.0, 8.0, NS, spans, [], 0.0, 0.0, None)
    assert free is not None
    shared = next(w for w in free.windows if w.area == SHARED)
    touching = Window(SHARED, shared.exit + s._planning_gap, shared.exit + 5.0)   # at the gap: fine
    assert s._checked(b, 6.0, 8.0, NS, spans, [touching], 0.0, 0.0, None) == free
    inside = Window(SHARED, shared.exit + s._planning_gap - 0.01, shared.exit + 5.0)
    assert s._checked(b, 6.0, 8.0, NS, spans, [inside], 0.0, 0.0, None) is None
    elsewhere = Window("C:1x4", 0.0, 100.0)                 # an area the link passes first
    assert s._checked(b, 6.0, 8.0, NS, spans, [elsewhere], 0.0, 0.0, None) is None
    turning = {span.area: span for span in CROSS.spans(NW.id)}
    assert not any(w.area == SHARED for w in s._checked(b, 6.0, 8.0, NW, turning, [inside], 0.0, 0.0, None).windows)
