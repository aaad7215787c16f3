"""The Car2Car radio: a broadcast medium for vehicle agents on PROViDE's simulated network.

It is a :class:`provide.sim.Channel`, so the unchanged PROViDE protocol (resend timer of eq. 7.22
included) runs on it. Who hears a transmission follows the vehicles' SUMO positions, which the
controller copies into the :class:`provide.SimNetwork` every step:

- range: receivers farther than ``range_m`` get nothing (DSRC reaches about 300 m without line
  of sight);
- loss per receiver, independent: ``base_loss + (1 - base_loss) * distance_loss *
  (d / range_m) ** distance_exponent``, so links degrade towards the edge of the range;
- optional bursty loss (Gilbert-Elliott): each receiver's chain steps once per frame it could
  hear, and a frame is lost if either the distance model or the chain's state loses it;
- delay: the frame's serialisation time at ``bit_rate_bps`` after the sender's previous frames
  (one frame on the air at a time per sender), plus a Laplace(``delay_mean_s``,
  ``delay_diversity_s``) access and propagation delay.

Every random draw comes from the network's seeded generator, so a seed fixes the radio too.
"""

from __future__ import annotations

from collections.abc import Callable

from provide.sim import SimNetwork, laplace_delay

from .scenario import RadioConfig

#: Called for every frame put on the air: (sender agent, bytes).
FrameListener = Callable[[int, int], None]


class Car2CarRadio:
    """Range- and distance-dependent loss, bursty loss, serialisation and Laplace delay."""

    def __init__(self, config: RadioConfig, on_frame: FrameListener | None = None) -> None:
        self.config = config
        self._on_frame = on_frame
        self._busy: dict[int, float] = {}
        self._bad: dict[int, bool] = {}

    def loss(self, distance: float) -> float:
        """Loss probability of one frame at ``distance`` metres, bursts aside."""
        c = self.config
        if distance > c.range_m:
            return 1.0
        return c.base_loss + (1.0 - c.base_loss) * c.distance_loss * (distance / c.range_m) ** c.distance_exponent

    def _burst_lost(self, receiver: int, draw: Callable[[], float]) -> bool:
        burst = self.config.burst
        if burst is None:
            return False
        bad = self._bad.get(receiver, False)
        bad = draw() >= burst.p_bad_to_good if bad else draw() < burst.p_good_to_bad
        self._bad[receiver] = bad
        return draw() < (burst.loss_bad if bad else burst.loss_good)

    def transmit(self, net: SimNetwork, sender: int, dest: int | None, size: int) -> list[tuple[int, float]]:
        c = self.config
        start = max(net.now, self._busy.get(sender, 0.0))
        departure = start + 8.0 * size / c.bit_rate_bps
        self._busy[sender] = departure
        if self._on_frame is not None:
            self._on_frame(sender, size)
        here = net.positions.get(sender)
        if here is None:
            return []
        rng = net.rng
        draw = rng.random
        x, y = here
        range_sq = c.range_m * c.range_m
        # loss(d) = base + (1 - base) * distance_loss * (d / range) ** exponent, inlined: this
        # loop runs for every receiver of every frame
        scale = (1.0 - c.base_loss) * c.distance_loss
        half_exponent = c.distance_exponent / 2.0
        positions = net.positions
        nodes = net.nodes
        bursty = c.burst is not None
        arrivals = []
        for receiver in ([dest] if dest is not None else nodes):
            if receiver == sender or receiver not in nodes:
                continue
            there = positions.get(receiver)
            if there is None:
                continue
            dx, dy = there[0] - x, there[1] - y
            d_sq = dx * dx + dy * dy
            if d_sq > range_sq:
                continue
            lost = draw() < c.base_loss + scale * (d_sq / range_sq) ** half_exponent
            if (bursty and self._burst_lost(receiver, draw)) or lost:
                continue
            arrivals.append((receiver, departure + laplace_delay(rng, c.delay_mean_s, c.delay_diversity_s)))
        return arrivals

    def forget(self, agent: int) -> None:
        """Drop the state kept for an agent that left the simulation."""
        self._busy.pop(agent, None)
        self._bad.pop(agent, None)
