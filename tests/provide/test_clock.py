import pytest

from provide import LocalClock, NodeConfig
from provide.clock import SyncClock


def test_positive_corrections_jump_negative_ones_slew():
    clock = SyncClock(0.0, slew=0.5)
    clock.adjust(1.0, +2.0)
    assert clock.now(1.0) == pytest.approx(3.0)
    clock.adjust(2.0, -1.0)                      # target offset now 1.0, applied still 2.0
    readings = [clock.now(2.0 + 0.1 * i) for i in range(40)]
    assert all(b >= a for a, b in zip(readings, readings[1:]))      # never backwards
    assert readings[1] - readings[0] == pytest.approx(0.05)          # runs at half speed
    assert clock.now(10.0) == pytest.approx(11.0)                    # caught up: offset 1.0
    assert clock.offset == pytest.approx(1.0)


def test_clock_ignores_time_going_backwards():
    clock = SyncClock(5.0)
    assert clock.now(6.0) == 6.0
    assert clock.now(4.0) == 6.0


def test_team_synchronises_offset_and_drifting_clocks(team_of):
    clocks = [LocalClock(0.0, 0.0), LocalClock(4.0, 60e-6), LocalClock(-3.0, -40e-6), LocalClock(1.5, 20e-6)]
    team = team_of(4, clocks=clocks, config=NodeConfig(heartbeat_period=0.2))
    history = {a: [] for a in team.nodes}

    def sample():
        for a, node in team.nodes.items():
            history[a].append(node.sync_time(team.now(a)))

    team.net.every(0.05, sample)
    team.run(60.0)
    final = [team[a].sync_time(team.now(a)) for a in team.nodes]
    assert max(final) - min(final) < 0.002          # within 2 ms after a minute, despite drift
    for readings in history.values():                # no agent's clock ever ran backwards
        assert all(b >= a for a, b in zip(readings, readings[1:]))
    # the team met between the starting clocks (distributed averaging), not at one agent's clock
    agreed = final[0] - team.net.now
    assert -3.0 < agreed < 4.0
    assert min(abs(agreed - c.offset) for c in clocks) > 0.05
