"""The worked example: free-kick positioning (6.1) negotiated over the lossy simulated medium."""

from __future__ import annotations

from pathlib import Path

import pytest

from alica import load_program, save_program
from alica.examples.freekick import (check_positions, free_kick_program, library, make_pitch,
                                     run_freekick)


def cardinality_ok(tasks: dict[int, str], n_agents: int) -> bool:
    counts = {t: list(tasks.values()).count(t) for t in ("executor", "receiver", "block", "cover")}
    return (counts["executor"] == 1 and counts["receiver"] == 1 and 2 <= counts["block"] <= 4
            and sum(counts.values()) == n_agents)


@pytest.mark.parametrize("n_agents, loss, seed", [(5, 0.3, 2), (6, 0.5, 1), (4, 0.5, 3)])
def test_free_kick_ends_coherent_with_negotiated_positions_satisfying_6_1_to_6_4(
        n_agents: int, loss: float, seed: int) -> None:
    out = run_freekick(n_agents, loss=loss, seed=seed, duration=12.0)
    # a coherent assignment: every agent believes the same one, and it is a valid one
    views = list(out.tasks.values())
    assert len(views) == n_agents and all(v == views[0] for v in views)
    assert cardinality_ok(views[0], n_agents)
    # every agent acts on the same negotiated positions, and they satisfy the constraints
    assert len(out.positions) == n_agents - sum(1 for t in views[0].values() if t == "cover")
    values = list(out.positions.values())
    assert all(v == values[0] for v in values)
    assert sorted(values[0]["block"]) == sorted(a for a, t in views[0].items() if t == "block")
    assert out.violations == []
    assert check_positions(make_pitch(n_agents, seed), values[0]["receiver"], values[0]["block"]) == []
    # executor and receiver passed by the synchronised transition, and the set piece ended
    passers = sorted(a for a, t in views[0].items() if t in ("executor", "receiver"))
    assert sorted(out.passed_at) == passers
    assert abs(out.passed_at[passers[0]] - out.passed_at[passers[1]]) <= 0.5
    assert out.kicked and set(out.final.values()) == {"Resume"}


def test_the_example_is_reproducible() -> None:
    a = run_freekick(4, loss=0.3, seed=5, duration=6.0)
    b = run_freekick(4, loss=0.3, seed=5, duration=6.0)
    assert (a.tasks, a.positions, a.decided_at, a.passed_at, a.messages, a.bytes) == \
           (b.tasks, b.positions, b.decided_at, b.passed_at, b.messages, b.bytes)


def test_independent_check_catches_violations() -> None:
    pitch = make_pitch(5, 1)
    bx, by = pitch.ball
    problems = check_positions(pitch, (bx + 1.0, by), {3: (8.5, 0.0), 4: (8.6, 0.2)})
    assert any(p.startswith("6.1") for p in problems)
    assert any(p.startswith("6.2") for p in problems)
    assert any(p.startswith("6.3") for p in problems)
    assert any(p.startswith("6.4") for p in problems)


def test_the_example_program_round_trips_through_json(tmp_path: Path) -> None:
    program = free_kick_program()
    path = tmp_path / "freekick.json"
    save_program(program, path, library)
    assert load_program(path, library) == program


def test_too_few_agents_is_refused() -> None:
    with pytest.raises(ValueError, match="at least 4 agents"):
        run_freekick(3)
