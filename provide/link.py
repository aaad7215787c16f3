"""The estimated state of the link to one peer: delay, loss, resend time (7.3.3, 7.3.4, 8.5)."""

from __future__ import annotations

from .config import NodeConfig
from .netmodel import (DelayEstimate, DelayEstimator, LossEstimator, consistency_probability,
                       missed_heartbeat_limit, resend_time)


class Link:
    """Network model of one peer link, fed by heartbeat sequence numbers and echoes."""

    def __init__(self, config: NodeConfig) -> None:
        self._config = config
        prior = DelayEstimate(mu=config.prior_delay, b=config.prior_diversity, samples=0)
        self._delay = DelayEstimator(prior, config.delay_samples, config.delay_window)
        self._loss = LossEstimator(config.loss_decay, config.prior_loss)
        self._last_seq: int | None = None
        self._resend_time: float | None = None
        self.missed_limit = self._limit()

    def _limit(self) -> int:
        """Consecutive missed heartbeats before the peer leaves the team (7.5.1): the smallest k
        whose probability P(L)^k under the estimated loss is below ``leave_threshold``."""
        c = self._config
        return missed_heartbeat_limit(self._loss.loss, c.leave_threshold, c.min_missed, c.max_missed)

    @property
    def resend_time(self) -> float:
        """t_r of eq. 7.22 for this link, clamped to the configured bounds; recomputed only
        after new delay samples, because the Lambert W evaluation is the expensive part."""
        if self._resend_time is None:
            c = self._config
            d = self._delay.estimate
            t_r = resend_time(c.p_resend, 2.0 * d.mu + c.processing, d.b)
            self._resend_time = min(max(t_r, c.resend_min), c.resend_max)
        return self._resend_time

    def heartbeat(self, now: float, seq: int) -> None:
        """Count a heartbeat and the ones its sequence number shows were lost (eq. 7.24)."""
        if self._last_seq is None:
            self._loss.observe(now, expected=1, received=1)
        elif seq > self._last_seq:
            self._loss.observe(now, expected=seq - self._last_seq, received=1)
        else:
            return
        self._last_seq = seq
        self.missed_limit = self._limit()

    def restarted(self) -> None:
        """The peer restarted: its heartbeats count from 1 again. Delay and loss estimates
        describe the path and stay."""
        self._last_seq = None

    def round_trip(self, now: float, rtt: float) -> None:
        before = self._delay.current
        self._delay.add(now, rtt)
        if self._delay.current is not before:
            self._resend_time = None

    @property
    def delay(self) -> DelayEstimate:
        return self._delay.estimate

    @property
    def mean_delay(self) -> float:
        """The estimated one-way mean delay, without computing the diversity."""
        return self._delay.mu

    @property
    def loss(self) -> float:
        return self._loss.loss

    def consistency(self, elapsed: float, resends: int) -> float:
        return consistency_probability(elapsed, self.delay, self.loss, self.resend_time, resends)
