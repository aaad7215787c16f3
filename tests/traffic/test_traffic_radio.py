"""The Car2Car radio channel: range, distance-dependent and bursty loss, serialisation, delay."""

import pytest

from provide import Node, SimNetwork
from traffic.radio import Car2CarRadio
from traffic.scenario import BurstLoss, RadioConfig


def network(radio, positions):
    net = SimNetwork(seed=7, channel=radio)
    for agent, position in positions.items():
        net.add(Node(agent), position=position)
    return net


def test_loss_rises_with_distance_on_top_of_the_base_loss():
    radio = Car2CarRadio(RadioConfig(range_m=300.0, base_loss=0.1, distance_loss=0.2, distance_exponent=2.0))
    assert radio.loss(0.0) == pytest.approx(0.1)
    assert radio.loss(150.0) == pytest.approx(0.1 + 0.9 * 0.2 * 0.25)
    assert radio.loss(300.0) == pytest.approx(0.1 + 0.9 * 0.2)
    assert radio.loss(300.1) == 1.0


def test_measured_loss_follows_the_model_and_the_range():
    radio = Car2CarRadio(RadioConfig(base_loss=0.3, distance_loss=0.5, delay_diversity_s=0.0))
    net = network(radio, {1: (0.0, 0.0), 2: (200.0, 0.0), 3: (0.0, 320.0)})
    heard = {2: 0, 3: 0}
    frames = 20000
    for _ in range(frames):
        for receiver, _ in radio.transmit(net, 1, None, 100):
            heard[receiver] += 1
    assert heard[3] == 0                                           # out of range
    assert heard[2] / frames == pytest.approx(1 - radio.loss(200.0), abs=0.01)


def test_bursty_loss_has_the_stationary_rate_and_comes_in_bursts():
    burst = BurstLoss(p_good_to_bad=0.05, p_bad_to_good=0.25, loss_bad=0.9, loss_good=0.0)
    radio = Car2CarRadio(RadioConfig(distance_loss=0.0, burst=burst))
    net = network(radio, {1: (0.0, 0.0), 2: (10.0, 0.0)})
    lost = [not radio.transmit(net, 1, 2, 50) for _ in range(40000)]
    bad = 0.05 / (0.05 + 0.25)
    assert sum(lost) / len(lost) == pytest.approx(bad * 0.9, abs=0.015)
    after_loss = [b for a, b in zip(lost, lost[1:]) if a]
    assert sum(after_loss) / len(after_loss) > 2 * sum(lost) / len(lost)     # losses cluster


def test_frames_queue_at_the_bit_rate_and_are_counted():
    frames = []
    radio = Car2CarRadio(RadioConfig(bit_rate_bps=6e6, delay_mean_s=0.002, delay_diversity_s=0.0,
                                     distance_loss=0.0), on_frame=lambda a, n: frames.append((a, n)))
    net = network(radio, {1: (0.0, 0.0), 2: (50.0, 0.0)})
    first = radio.transmit(net, 1, None, 750)        # 1 ms on the air at 6 Mbit/s
    second = radio.transmit(net, 1, None, 750)
    assert first[0][1] == pytest.approx(0.001 + 0.002)
    assert second[0][1] == pytest.approx(0.002 + 0.002)
    assert frames == [(1, 750), (1, 750)]


def test_a_sender_without_position_reaches_nobody():
    radio = Car2CarRadio(RadioConfig())
    net = network(radio, {2: (0.0, 0.0)})
    net.add(Node(1))
    assert radio.transmit(net, 1, None, 10) == []
