import pytest

from provide import EMPTY, Acceptance, DecisionView, Distribution, Proposal
from provide.decision import decide, majority, own_proposal, unanimous, weak_agreement
from provide.methods import Decision


def view(values: dict, team: set, agent: int = 1) -> DecisionView:
    props = {a: Proposal(a, v, 1, 0.0, None, Distribution.MONOTONIC_UPDATES,
                         Acceptance.HAPPENED_AFTER) for a, v in values.items()}
    return DecisionView(agent, props, frozenset(team))


def test_majority_needs_more_than_half_of_the_team():
    assert majority(view({1: "a", 2: "a", 3: "b"}, {1, 2, 3})) == "a"
    assert majority(view({1: "a", 2: "b"}, {1, 2})) is EMPTY
    # agents in range without a proposal count as supporting nothing
    assert majority(view({1: "a", 2: "a"}, {1, 2, 3, 4})) is EMPTY
    assert majority(view({1: [1, 2], 2: [1, 2], 3: [3]}, {1, 2, 3})) == [1, 2]


def test_unanimous_counts_agents_out_of_range_too():
    assert unanimous(view({1: "a", 2: "a", 3: "a"}, {1, 2, 3})) == "a"
    # agent 3 left the range but its persistent proposal still disagrees
    assert unanimous(view({1: "a", 2: "a", 3: "b"}, {1, 2})) is EMPTY
    # an agent in range without a proposal blocks it
    assert unanimous(view({1: "a", 2: "a"}, {1, 2, 3})) is EMPTY


def test_weak_agreement_only_counts_agents_in_range():
    assert weak_agreement(view({1: "a", 2: "a", 3: "b"}, {1, 2})) == "a"
    assert weak_agreement(view({1: "a", 2: "b"}, {1, 2})) is EMPTY


def test_own_proposal_and_empty_own():
    assert own_proposal(view({1: "a", 2: "b"}, {1, 2})) == "a"
    assert own_proposal(view({2: "b"}, {1, 2})) is EMPTY
    assert unanimous(view({2: "b"}, {1, 2})) is EMPTY
    assert unanimous(view({1: EMPTY, 2: EMPTY}, {1, 2})) is EMPTY


def test_unanimous_is_not_blocked_by_an_absent_agent_that_supports_nothing():
    assert unanimous(view({1: "a", 2: "a", 3: EMPTY}, {1, 2})) == "a"      # 3 withdrew and left
    assert unanimous(view({1: "a", 2: "a", 3: EMPTY}, {1, 2, 3})) is EMPTY  # 3 is here, not agreeing


def test_user_defined_decision_and_non_triviality():
    def largest(v: DecisionView):
        return max((p.value for p in v.proposals.values()), default=EMPTY)

    assert decide(largest, view({1: 3, 2: 9}, {1, 2})) == 9
    assert decide(largest, view({}, {1})) is EMPTY
    with pytest.raises(ValueError, match="no proposal supports"):
        decide(lambda v: 42, view({1: 3}, {1}))
    assert decide(Decision.MAJORITY, view({1: 3, 2: 3}, {1, 2})) == 3
