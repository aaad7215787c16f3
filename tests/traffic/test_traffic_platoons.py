"""Platoons of ``provide-slots`` without SUMO: a slot's tail reserves for the followers its
sensors see, followers rank as their head does, and no platoon grows past its bound."""

from __future__ import annotations

import dataclasses

import msgpack
import pytest

from slot_scene import CAR, CROSS, NS, NW, WE, Node, Proposal, beliefs, on, queue, slot, strategy
from traffic.controllers.slots import ProvideSlots, Slot
from traffic.occupancy import Window


def test_a_slot_travels_compactly_to_the_millisecond_windows_rounded_outwards() -> None:
    s = strategy([])
    head = slot("ns.12", NS, 1234.5678912, speed=5.4321)
    mine = dataclasses.replace(head, members=3, tail=tuple(Window(w.area, w.enter + 2.0001, w.exit + 6.0004)
                                                            for w in head.windows))
    read = Slot.parse(mine.value(), s.areas)
    assert read is not None and read.value() == mine.value() and read.quantised() == read
    assert (read.vehicle, read.link, read.time, read.members) == ("ns.12", NS.id, mine.time, 3)
    assert read.speed == pytest.approx(5.4321, abs=5e-4)
    for before, after in zip(mine.occupied, read.occupied, strict=True):
        assert after.area == before.area
        assert before.enter - 1e-3 < after.enter <= before.enter + 1e-9
        assert before.exit - 1e-9 <= after.exit < before.exit + 1e-3
    assert len(msgpack.packb(mine.value())) < 140            # 396 bytes with area names and floats
    broken = mine.value()
    broken[-1] = broken[-1][:-2]                              # a window short
    assert Slot.parse(broken, s.areas) is None
    assert Slot.parse([*mine.value()[:1], "nowhere", *mine.value()[2:]], s.areas) is None
    assert Slot.parse({"id": "ns.12"}, s.areas) is None


def test_a_slot_conflicts_through_its_tail() -> None:
    tail = (Window("C:1x10", 20.0, 24.0),)
    mine = slot("n0", NS, 5.0, members=3, tail=tail)
    crossing = slot("w0", WE, 21.0)
    assert not _windows_clash(mine.windows, crossing.windows)  # clear of the head itself ...
    assert mine.conflicts(crossing, 1.25) and crossing.conflicts(mine, 1.25)  # ... not of its tail
    assert mine.clears == 24.0


def _windows_clash(a: tuple[Window, ...], b: tuple[Window, ...]) -> bool:
    return any(x.area == y.area and not x.separated(y, 1.25) for x in a for y in b)


def test_the_tail_covers_close_followers_on_the_same_link_up_to_the_bound() -> None:
    s = strategy([f"n{i}" for i in range(12)], platoon=4)
    followers = queue(NS, "n", 10)
    head = slot("n0", NS, 1.0)
    b = beliefs(s, on(NS, "n0", 0.5), Node(1, {}), followers=followers)
    spans = {sp.area: sp for sp in CROSS.spans(NS.id)}
    full = s._with_tail(b, head, spans, [], members=3)
    assert full.members == 3                                  # the bound, not the ten in the queue
    # per area, from the first follower's entry to the last one's exit, each follower at least a
    # car-following headway behind the one ahead
    headway = head.plan().time_at(CAR.length + CAR.min_gap + head.speed * CAR.tau) - head.time
    assert headway > 1.0
    own = {w.area: w for w in head.windows}
    assert {w.area for w in full.tail} == set(own)
    for w in full.tail:
        assert w.enter >= own[w.area].enter + headway - 1e-6
        assert w.exit >= own[w.area].exit + 3 * headway - 1e-6
    # a follower turning elsewhere ends the platoon there
    turning = (followers[0], on(NW, "x", followers[1].distance), *followers[2:])
    assert s._with_tail(beliefs(s, on(NS, "n0", 0.5), Node(1, {}), followers=turning), head, spans, [], 3).members == 1
    # so does one too far behind to follow closely
    far = (followers[0], on(NS, "n2", 80.0, 0.0))
    assert s._with_tail(beliefs(s, on(NS, "n0", 0.5), Node(1, {}), followers=far), head, spans, [], 3).members == 1
    # and a window it must respect stops the tail before the follower that would touch it
    last = max(s._with_tail(b, head, spans, [], members=2).tail, key=lambda w: w.exit)
    cut = s._with_tail(b, head, spans, [Window(last.area, last.exit - 0.5, last.exit + 0.5)], members=3)
    assert cut.members == 1


def test_followers_rank_as_their_head_and_the_platoon_stops_at_its_bound() -> None:
    """A chain of followers each behind the last: the head reserves ``platoon - 1``, each
    follower one fewer and with the head's order key; the first vehicle past the bound proposes
    with its own key, behind a vehicle of the crossing stream that came before it."""
    bound = 3
    s = strategy([f"n{i}" for i in range(8)] + ["w0"], platoon=bound)
    head_key = 10
    crossing = slot("w0", WE, 30.0, first=12)             # came after the head, before the others
    proposals = {100: Proposal(crossing.value(), 12)}
    spans = {sp.area: sp for sp in CROSS.spans(NS.id)}
    approaches = queue(NS, "n", 6, start=0.5)
    ahead = slot(approaches[0].vehicle, NS, 1.0, first=head_key)
    ahead = s._with_tail(beliefs(s, approaches[0], Node(1, proposals), followers=approaches[1:]),
                         ahead, spans, [], bound - 1)
    assert ahead.members == bound - 1
    proposals[1] = Proposal(ahead.value(), head_key)
    standings = []
    for i in range(1, 5):          # vehicle i's own first proposal has Lamport time 20 + i
        b = beliefs(s, approaches[i], Node(i + 1, proposals), leader=approaches[i - 1], followers=approaches[i + 1:])
        b.memory["first"] = 20 + i
        standing = s._standing(b, None)
        assert standing is not None and standing.leader == ahead.quantised()
        standings.append((standing.key, standing.members))
        # the crossing vehicle's slot is respected exactly by those that rank below it
        respected = {w for w in crossing.quantised().windows if w.area in spans} <= set(standing.blocking)
        assert respected == (standing.key > crossing.first)
        mine = slot(approaches[i].vehicle, NS, ahead.time + 2.0, first=standing.key)
        ahead = s._with_tail(b, mine, spans, standing.blocking, standing.members)
        proposals[i + 1] = Proposal(ahead.value(), 20 + i)
    # the head and two followers; then a new platoon, whose head took its own key
    assert standings == [(head_key, 1), (head_key, 0), (23, bound - 1), (23, bound - 2)]


@pytest.mark.parametrize("value", [0, -1])
def test_a_platoon_bound_below_one_is_refused(value: int) -> None:
    assert "platoon" in ProvideSlots.Params(platoon=value).problems()
