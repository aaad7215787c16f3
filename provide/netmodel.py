"""The network model behind loss detection (7.3.1, 7.3.3, 7.3.4).

Delay is Laplace-distributed (eq. 7.11). An acknowledgement arrives after the sum of two one-way
delays plus a processing offset, whose distribution is the convolution of eq. 7.17/7.18; its
inverse (eq. 7.22, via the Lambert W function) gives the resend time ``t_r`` for an a-priori
probability ``P(D_e <= t_r)`` that an acknowledgement should have arrived if nothing was lost.

The samples are round-trip times measured on one local clock (heartbeat echoes), so no clock
synchronisation is needed to estimate delay. For two independent Laplace(mu, b) one-way delays
the round trip has mean 2 mu and mean absolute deviation 1.5 b, which gives the maximum
likelihood-style estimates of eq. 7.14 from round trips.

Two corrections to the printed formulas, both checked against the cumulative distribution 7.21
in the tests: the second case of eq. 7.22 reads ``Delta - b W_-1(4(P-1)/e^2) - 2b`` (the text has
``+ 2b``, which does not invert 7.21), and the probability of consistency (7.26) is computed
exactly as ``1 - prod_i (1 - (1-L) F(t - i t_r))`` over the sent copies, of which 7.26 is the
approximation for copies whose delay distribution has settled before the next resend.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from scipy.special import lambertw

_E2 = math.e**2


def laplace_cdf(t: float, mu: float, b: float) -> float:
    """P(D <= t) for a Laplace(mu, b) delay (eq. 7.15)."""
    if b <= 0.0:
        return 1.0 if t >= mu else 0.0
    x = (t - mu) / b
    return 0.5 * math.exp(x) if x < 0.0 else 1.0 - 0.5 * math.exp(-x)


def round_trip_cdf(t: float, delta: float, b: float) -> float:
    """P(D_e <= t) for the acknowledgement delay with offset Delta = 2 mu + c_p (eq. 7.21)."""
    if b <= 0.0:
        return 1.0 if t >= delta else 0.0
    x = (t - delta) / b
    if x <= 0.0:
        return 0.25 * math.exp(x) * (2.0 - x)
    return 1.0 - 0.25 * math.exp(-x) * (2.0 + x)


def resend_time(p: float, delta: float, b: float) -> float:
    """Invert eq. 7.21 for t_r (eq. 7.22, with the corrected sign of its second case)."""
    if not 0.0 < p < 1.0:
        raise ValueError(f"P(D_e <= t_r) must lie strictly between 0 and 1, got {p}")
    if b <= 0.0:
        return delta
    if p <= 0.5:
        w = float(lambertw(-4.0 * p / _E2, -1).real)
        return delta + b * w + 2.0 * b
    w = float(lambertw(4.0 * (p - 1.0) / _E2, -1).real)
    return delta - b * w - 2.0 * b


@dataclass(frozen=True, slots=True)
class DelayEstimate:
    """One-way Laplace parameters of a link: mean ``mu`` and diversity ``b`` (seconds)."""

    mu: float
    b: float
    samples: int


class DelayEstimator:
    """Laplace parameters of one link from its recent round-trip samples (eq. 7.14, 8.5)."""

    def __init__(self, prior: DelayEstimate, max_samples: int, window: float) -> None:
        self._prior = prior
        self._window = window
        self._max = max_samples
        self._samples: deque[tuple[float, float]] = deque()
        self._sum = 0.0
        self._estimate: DelayEstimate | None = prior
        self._fresh = 0

    def add(self, now: float, round_trip: float) -> None:
        samples = self._samples
        rtt = max(round_trip, 0.0)
        samples.append((now, rtt))
        self._sum += rtt
        while len(samples) > self._max or now - samples[0][0] > self._window:
            self._sum -= samples.popleft()[1]
        self._fresh += 1
        # Re-estimate once a tenth of the samples is new: the diversity is a scan over them
        # all, and resend times are asked for with every transmission.
        if self._estimate is None or self._estimate.samples < 10 or 10 * self._fresh >= len(samples):
            self._estimate = None

    @property
    def current(self) -> DelayEstimate | None:
        """The estimate as it stands, None when it is due to be recomputed."""
        return self._estimate

    @property
    def mu(self) -> float:
        """The one-way mean delay, kept up to date in constant time (every heartbeat asks)."""
        samples = self._samples
        return self._sum / (2.0 * len(samples)) if samples else self._prior.mu

    @property
    def estimate(self) -> DelayEstimate:
        """Mean and diversity; the diversity is computed when asked for (resend times), not with
        every sample."""
        if self._estimate is None:
            n = len(self._samples)
            mean = self._sum / n
            spread = sum(abs(rtt - mean) for _, rtt in self._samples) / n
            self._estimate = DelayEstimate(mu=mean / 2.0, b=spread / 1.5, samples=n)
            self._fresh = 0
        return self._estimate


class LossEstimator:
    """Exponentially weighted packet-loss rate of one link (eq. 7.23-7.24).

    Received and expected events carry weights ``exp(-lambda * age)``; the estimate is
    ``1 - sum(received weights) / sum(expected weights)``: a loss rate, not an arrival rate.
    """

    def __init__(self, decay: float, prior: float) -> None:
        self._decay = decay
        self._prior = prior
        self._received = 0.0
        self._expected = 0.0
        self._time: float | None = None

    def observe(self, now: float, expected: int, received: int) -> None:
        if self._time is not None:
            factor = math.exp(-self._decay * max(now - self._time, 0.0))
            self._received *= factor
            self._expected *= factor
        self._time = now
        self._received += received
        self._expected += expected

    @property
    def loss(self) -> float:
        if self._expected <= 0.0:
            return self._prior
        return min(max(1.0 - self._received / self._expected, 0.0), 1.0)


def consistency_probability(elapsed: float, delay: DelayEstimate, loss: float, t_r: float,
                            resends: int) -> float:
    """Probability that a proposal sent ``elapsed`` seconds ago has reached a peer (7.25-7.26).

    Copy ``i`` goes out at ``i * t_r`` while no acknowledgement came back, up to ``resends``
    resends; each arrives with probability ``1 - loss`` after a Laplace delay.
    """
    if elapsed < 0.0:
        return 0.0
    copies = 1 + (min(int(elapsed / t_r), resends) if t_r > 0.0 else resends)
    missing = 1.0
    for i in range(copies):
        missing *= 1.0 - (1.0 - loss) * laplace_cdf(elapsed - i * t_r, delay.mu, delay.b)
    return 1.0 - missing


def missed_heartbeat_limit(loss: float, threshold: float, lowest: int, highest: int) -> int:
    """Consecutive missed heartbeats after which an agent leaves the team (7.5.1).

    The smallest k with P(L)^k below ``threshold``: k misses in a row are then too unlikely to be
    packet loss alone.
    """
    if loss <= 0.0:
        return lowest
    if loss >= 1.0:
        return highest
    k = math.ceil(math.log(threshold) / math.log(loss))
    return min(max(k, lowest), highest)
