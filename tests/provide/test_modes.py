"""Cyclic operation with TDMA slots (8.3, eq. 8.1) and determinism of the simulated medium."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from provide import Distribution, Mode, NodeConfig, SimNetwork, UniformChannel
from provide.tdma import in_slot, next_slot_start, slot


def test_slots_split_the_cycle_by_identifier():
    assert slot(5, [9, 1, 5], 0.030) == pytest.approx((0.010, 0.020))
    assert in_slot(5, [1, 9], 0.030, 0.915) and not in_slot(5, [1, 9], 0.030, 0.925)
    assert next_slot_start(5, [1, 9], 0.030, 0.925) == pytest.approx(0.940)
    assert next_slot_start(5, [1, 9], 0.030, 0.912) == pytest.approx(0.912)
    assert next_slot_start(5, [1, 9], 0.030, 0.905) == pytest.approx(0.910)


class _Recorder(UniformChannel):
    def __init__(self) -> None:
        super().__init__(delay=0.001)
        self.sends: list[tuple[int, float]] = []

    def transmit(self, net, sender, dest, size):
        self.sends.append((sender, net.nodes[sender].sync_time(net.local_time(sender))))
        return super().transmit(net, sender, dest, size)


def test_cyclic_mode_sends_only_in_the_own_slot(team_of):
    from provide import Node
    channel = _Recorder()
    net = SimNetwork(seed=3, channel=channel)
    config = NodeConfig(heartbeat_period=0.1, mode=Mode.CYCLIC, cycle=0.030)
    nodes = [Node(i, config) for i in (1, 2, 3)]
    for node in nodes:
        net.add(node)
        node.declare("/x", Distribution.MONOTONIC_ACCEPTS)
    net.run_until(5.0)                     # teams known, clocks synchronised (all start at 0)
    channel.sends.clear()
    for k in range(20):
        net.at(5.0 + 0.037 * k, lambda k=k: nodes[k % 3].propose("/x", k, net.now))
    net.run_until(8.0)
    assert len(channel.sends) > 100
    for sender, sync in channel.sends:                 # checked on the sender's synchronised clock
        start, end = slot(sender, [1, 2, 3], 0.030)
        phase = sync % 0.030
        assert start - 1e-4 <= phase < end + 1e-4, (sender, sync, phase)
    assert {n.own("/x", net.now) for n in nodes} == {19}


def _digest_of_a_lossy_run(seed: int) -> str:
    from tests.provide.conftest import Team
    team = Team(5, loss=0.3, seed=seed)
    team.declare_all("/d/x", Distribution.MONOTONIC_ACCEPTS)
    for k in range(30):
        team.net.at(1.0 + 0.1 * k, lambda k=k: team.propose(1 + k % 5, "/d/x", {"k": k, "s": str(k)}))
    team.run(8.0)
    summary: dict[str, object] = {str(a): [sorted((int(t), n) for t, n in c.sent.items()), c.bytes]
                                  for a, c in team.net.counters.items()}
    summary["values"] = [team.values(a, "/d/x") for a in team.nodes]
    return hashlib.sha256(json.dumps(summary, sort_keys=True, default=str).encode()).hexdigest()


def test_same_seed_same_run_different_seed_different_run():
    assert _digest_of_a_lossy_run(1) == _digest_of_a_lossy_run(1)
    assert _digest_of_a_lossy_run(1) != _digest_of_a_lossy_run(2)


def test_runs_do_not_depend_on_string_hash_order():
    root = Path(__file__).resolve().parents[2]
    code = "from tests.provide.test_modes import _digest_of_a_lossy_run as d; print(d(7))"
    digests = set()
    for hash_seed in ("1", "2", "3"):
        env = dict(os.environ, PYTHONHASHSEED=hash_seed, PYTHONPATH=str(root))
        out = subprocess.run([sys.executable, "-c", code], cwd=root, env=env, capture_output=True,
                             text=True, check=True)
        digests.add(out.stdout.strip())
    assert len(digests) == 1 and _digest_of_a_lossy_run(7) in digests
