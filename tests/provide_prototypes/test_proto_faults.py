"""Crash and restart at random points, with loss up to 80 %, duplication up to 30 %, reordering
and partitions, for the mutex, the election, Paxos and the task list (provide/faults.py): no
safety violation on any seed, and every prototype live again within ten seconds of the faults
ending. ``PROVIDE_PROPERTY_SEEDS`` scales the seeds (default 20 is the CI budget); the sweep over
hundreds of seeds is ``python -m provide.bench faults`` (docs/benchmarks.md, "Reliability")."""

from __future__ import annotations

import dataclasses
import os

import pytest

from provide import NodeConfig
from provide.faults import Faults, PaxosRun, run

SCALE = int(os.environ.get("PROVIDE_PROPERTY_SEEDS", "20")) / 20
FAULTS = Faults(max_loss=0.8, max_duplicate=0.3, restarts=2, partitions=2)
#: Seeds per prototype at the CI budget, by cost per run (a mutex run is the longest).
SEEDS = {"mutex": 4, "election": 8, "paxos": 20, "tasklist": 6}


@pytest.mark.parametrize("prototype", sorted(SEEDS))
def test_prototypes_stay_safe_and_recover_under_crash_restart_and_network_faults(prototype):
    seeds = range(max(1, round(SEEDS[prototype] * SCALE)))
    outcomes = [run(prototype, seed, FAULTS) for seed in seeds]
    for o in outcomes:
        assert not o.violations, f"{prototype} seed {o.seed} (loss {o.loss:.2f}): {o.violations[:3]}"
        assert o.live_after is not None, f"{prototype} seed {o.seed}: not live {FAULTS.bound} s after the faults"
    # the faults were really there
    assert sum(o.restarts for o in outcomes) >= len(outcomes)
    assert sum(o.partitions for o in outcomes) >= len(outcomes)
    assert sum(o.duplicates for o in outcomes) > 10 * len(outcomes)
    assert max(o.loss for o in outcomes) > 0.5


def test_the_paxos_check_finds_acceptors_that_forget_on_restart():
    """Runs with volatile acceptors (no store) do break agreement, and the same runs with the
    store do not: the check is real. Four restarts a run, because with two only about one seed
    in two hundred happens to crash an acceptor between its promise and the next round."""
    faults = dataclasses.replace(FAULTS, restarts=4)
    config = lambda seed: NodeConfig(heartbeat_period=0.2, seed=seed)   # noqa: E731
    unsafe = next((seed for seed in range(100)
                   if PaxosRun(seed, faults, config(seed), durable=False).execute().violations), None)
    assert unsafe is not None
    assert not PaxosRun(unsafe, faults, config(unsafe), durable=True).execute().violations
