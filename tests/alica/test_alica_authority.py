"""Conflicting allocations from inconsistent beliefs: detection and authority resolution (3.6.2)."""

from __future__ import annotations

import pytest

from alica import AuthorityOrder, Engine, EngineConfig
from alica.authority import ChangeReason, CycleDetector
from alica_memory_port import MemoryHub
from alica_programs import BelievedBest, BeliefWorld, soccer_program


def disagreeing_team(order: AuthorityOrder, seed: int = 0, loss: float = 0.0):
    program, _ = soccer_program(summands=((0.6, BelievedBest("attack")),))
    hub = MemoryHub(seed=seed, loss=loss)
    config = EngineConfig(authority_order=order, adaptation_period=0.3)
    engines = [Engine(program, i, "Defender", hub.port(i), world=BeliefWorld(best=i), config=config)
               for i in (1, 2, 3)]
    return hub, engines


def attackers(engine: Engine) -> list[int]:
    node = engine.node("Match/Playing/Play")
    return sorted(a for a, e in node.entry_of.items() if e == "attack")


def step(engines, hub, t):
    for e in engines:
        e.tick(t)
    hub.resend()


@pytest.mark.parametrize("order, winner", [(AuthorityOrder.LOWEST_ID, 1), (AuthorityOrder.HIGHEST_ID, 3)])
def test_conflict_is_detected_and_the_authority_wins(order: AuthorityOrder, winner: int) -> None:
    hub, engines = disagreeing_team(order)
    most_attacking = 0
    for k in range(30):
        step(engines, hub, k * 0.1)
        actual = [e for e in engines if e.states().get("Match/Playing/Play") == "Attack"]
        most_attacking = max(most_attacking, len(actual))
    assert most_attacking >= 2          # each agent believed itself closest and attacked
    assert sum(e.stats.conflicts for e in engines) >= 1
    assert next(e for e in engines if e.agent_id == winner).node("Match/Playing/Play").overriding_until > 0
    for e in engines:
        assert attackers(e) == [winner]
        assert e.states()["Match/Playing/Play"] == ("Attack" if e.agent_id == winner else "Defend")
    assert sum(e.stats.authority_overrides for e in engines) >= 1


def test_coherence_holds_most_of_the_time_despite_the_disagreement() -> None:
    hub, engines = disagreeing_team(AuthorityOrder.LOWEST_ID, seed=3, loss=0.2)
    coherent = 0
    steps = 300
    for k in range(steps):
        step(engines, hub, k * 0.1)
        if k >= 50:
            views = {tuple(attackers(e)) for e in engines}
            real = sorted(e.agent_id for e in engines if e.states()["Match/Playing/Play"] == "Attack")
            coherent += views == {tuple(real)} and len(real) == 1
    assert coherent / (steps - 50) > 0.9


def test_cycle_detector_counts_reversals_within_its_window() -> None:
    d = CycleDetector(window=1.0, threshold=2)
    d.record(5, "a", "b", ChangeReason.MESSAGE, 0.0)
    d.record(5, "b", "a", ChangeReason.UTILITY, 0.1)      # reverts the message change: cycle 1
    d.record(5, "a", "b", ChangeReason.MESSAGE, 0.2)      # cycle 2
    assert not d.conflict(0.2)
    d.record(5, "b", "a", ChangeReason.UTILITY, 0.3)      # cycle 3 > 2
    assert d.conflict(0.3)
    assert not d.conflict(1.15)                           # the first two left the window
    d.record(6, "x", "y", ChangeReason.UTILITY, 2.0)
    d.record(6, "y", "z", ChangeReason.MESSAGE, 2.1)      # not a reversal
    assert not d.conflict(2.1)
