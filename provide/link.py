"""The estimated state of the link to one peer: delay, loss, resend time (7.3.3, 7.3.4, 8.5)."""

from __future__ import annotations

from .config import NodeConfig
from .netmodel import (DelayEstimate, DelayEstimator, LossEstimator, consistency_probability,
                       resend_time)


class Link:
    """Network model of one peer link, fed by heartbeat sequence numbers and echoes.

    The resend time is recomputed only when a new delay sample arrives, because the Lambert W
    evaluation is the expensive part and resend times are read on every transmission.
    """

    def __init__(self, config: NodeConfig) -> None:
        self._config = config
        prior = DelayEstimate(mu=config.prior_delay, b=config.prior_diversity, samples=0)
        self._delay = DelayEstimator(prior, config.delay_samples, config.delay_window)
        self._loss = LossEstimator(config.loss_decay, config.prior_loss)
        self._last_seq: int | None = None
        self.resend_time = self._compute_resend_time()

    def _compute_resend_time(self) -> float:
        c = self._config
        d = self._delay.estimate
        t_r = resend_time(c.p_resend, 2.0 * d.mu + c.processing, d.b)
        return min(max(t_r, c.resend_min), c.resend_max)

    def heartbeat(self, now: float, seq: int) -> None:
        """Count a heartbeat and the ones its sequence number shows were lost (eq. 7.24)."""
        if self._last_seq is None:
            self._loss.observe(now, expected=1, received=1)
        elif seq > self._last_seq:
            self._loss.observe(now, expected=seq - self._last_seq, received=1)
        else:
            return
        self._last_seq = seq

    def round_trip(self, now: float, rtt: float) -> None:
        self._delay.add(now, rtt)
        self.resend_time = self._compute_resend_time()

    @property
    def delay(self) -> DelayEstimate:
        return self._delay.estimate

    @property
    def loss(self) -> float:
        return self._loss.loss

    def consistency(self, elapsed: float, resends: int) -> float:
        return consistency_probability(elapsed, self.delay, self.loss, self.resend_time, resends)
