"""Team observer: exclusion by equation 3.2, persistent agent states with validity times (9.5)."""

from __future__ import annotations

import math

import pytest

from alica import Engine, exclusion_count
from alica.messages import PlanTree, PlanTreeEntry
from alica.team import TeamObserver
from alica_memory_port import MemoryHub, run
from alica_programs import World, soccer_program


def poisson_tail(lam: float, n: int) -> float:
    return 1.0 - sum(math.exp(-lam) * lam ** i / math.factorial(i) for i in range(n))


def test_exclusion_count_matches_the_dissertation_and_the_tail() -> None:
    assert exclusion_count(10.0, 1e-3) == 22            # 3.3: 22 messages, 2.2 s at 10 Hz
    for lam, p in ((1.0, 0.01), (4.0, 1e-4), (10.0, 0.05)):
        n = exclusion_count(lam, p)
        assert poisson_tail(lam, n) < p <= poisson_tail(lam, n - 1)
    with pytest.raises(ValueError):
        exclusion_count(10.0, 1.5)


def test_observer_excludes_silent_agents_and_ignores_outpaced_trees() -> None:
    team = TeamObserver(1, "R", timeout=1.0)
    tree = PlanTree(5, 1, (PlanTreeEntry("M", "M", "e", "S"),))
    assert team.on_plan_tree(2, tree, 0.0)
    assert team.update(0.0) is False                    # no role known yet: not a member
    team.on_role(2, "R")
    assert team.update(0.1) and team.team == (1, 2)
    assert team.on_plan_tree(2, PlanTree(4, 2, ()), 0.2) is None   # older sequence number: outpaced
    assert team.entry(2, "M") is not None
    assert team.update(1.0) is False and team.team == (1, 2)
    assert team.update(1.01) and team.team == (1,)
    assert team.entry(2, "M") is None


def test_persistent_states_keep_a_silent_agent_in_its_task_until_its_validity() -> None:
    program, _ = soccer_program(validity=6.0)
    hub = MemoryHub()
    engines = [Engine(program, i, "Striker" if i == 2 else "Defender", hub.port(i), world=World())
               for i in (1, 2, 3)]
    run(engines, hub, 0.0, 1.0)
    striker_task_started = 0.0
    others = [engines[0], engines[2]]
    t = run(others, hub, 1.1, 5.5)        # 4.5 s without news of agent 2: beyond the 2.2 s timeout
    for e in others:
        assert e.team.is_silent(2)
        assert e.node("Match/Playing/Play").entry_of == {1: "defend", 2: "attack", 3: "defend"}
    t = run(others, hub, t + 0.1, striker_task_started + 6.0 + 1.5)
    for e in others:
        assert 2 not in e.team.team
        node = e.node("Match/Playing/Play")
        assert 2 not in node.entry_of and sorted(node.entry_of.values()) == ["attack", "defend"]


def test_without_validity_the_silent_agent_is_replaced_at_the_timeout() -> None:
    program, _ = soccer_program(validity=None)
    hub = MemoryHub()
    engines = [Engine(program, i, "Striker" if i == 2 else "Defender", hub.port(i), world=World())
               for i in (1, 2, 3)]
    run(engines, hub, 0.0, 1.0)
    others = [engines[0], engines[2]]
    run(others, hub, 1.1, 3.5)
    for e in others:
        assert 2 not in e.node("Match/Playing/Play").entry_of
