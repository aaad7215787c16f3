from provide import EMPTY, Acceptance, Distribution, Ordering, Proposal, priority
from provide.acceptance import COLLECTION, HAPPENED_AFTER, MOST_RECENT, accept, builtin


def p(agent, value, lamport=1, time=0.0):
    return Proposal(agent, value, lamport, time, None, Distribution.MONOTONIC_UPDATES,
                    Acceptance.HAPPENED_AFTER)


def test_happened_after_picks_highest_lamport_then_lowest_id():
    props = [p(1, "a", 3), p(2, "b", 5), p(3, "c", 5)]
    assert HAPPENED_AFTER.favourite(props).agent == 2
    assert HAPPENED_AFTER.favourite([p(4, "x", 1), p(9, "y", 1)]).agent == 4


def test_most_recent_uses_decision_time():
    props = [p(1, "a", 9, 1.0), p(2, "b", 1, 2.0)]
    assert MOST_RECENT.favourite(props).agent == 2


def test_priority_ignores_time_and_breaks_ties_by_id():
    order = priority({1: 1.0, 2: 5.0, 3: 5.0})
    props = [p(1, "a", 99), p(2, "b", 1), p(3, "c", 1)]
    assert order.favourite(props).agent == 2
    assert order.code is Acceptance.PRIORITY


def test_custom_ordering_by_value():
    largest = Ordering.by(lambda q: q.value)
    assert largest.favourite([p(1, 3), p(2, 7), p(3, 5)]).agent == 2
    assert largest.code is Acceptance.CUSTOM


def test_accept_adopts_only_a_higher_favourite_with_another_value():
    own = p(1, "mine", 2)
    assert accept(HAPPENED_AFTER, own, p(2, "theirs", 3)).agent == 2
    assert accept(HAPPENED_AFTER, own, p(2, "mine", 3)) is None      # same value: nothing to do
    assert accept(HAPPENED_AFTER, own, own) is None                    # already the favourite
    assert accept(HAPPENED_AFTER, None, p(2, "theirs", 1)).agent == 2  # no own proposal yet
    assert accept(HAPPENED_AFTER, own, None) is None


def test_collection_never_adopts():
    assert accept(COLLECTION, None, p(2, "theirs", 9)) is None
    assert accept(COLLECTION, p(1, "mine"), p(2, "theirs", 9)) is None


def test_empty_proposal_is_a_value_that_can_win():
    # A withdrawal (EMPTY) with the newest Lamport time is adopted under happened-after.
    assert accept(HAPPENED_AFTER, p(1, "mine", 2), p(2, EMPTY, 4)).value is EMPTY


def test_builtin_for_undeclared_variables():
    assert builtin(Acceptance.HAPPENED_AFTER) is HAPPENED_AFTER
    assert builtin(Acceptance.MOST_RECENT) is MOST_RECENT
    # Priority and custom orderings need local knowledge: collect until declared.
    assert builtin(Acceptance.PRIORITY) is COLLECTION
    assert builtin(Acceptance.CUSTOM) is COLLECTION
