import math
import random

import pytest

from provide.netmodel import (DelayEstimate, DelayEstimator, LossEstimator, consistency_probability,
                              laplace_cdf, missed_heartbeat_limit, resend_time, round_trip_cdf)
from provide.sim import laplace_delay


@pytest.mark.parametrize("p", [0.01, 0.1, 0.3, 0.5, 0.6, 0.75, 0.9, 0.99, 0.999])
@pytest.mark.parametrize("b", [0.0001, 0.00075, 0.005])
def test_resend_time_inverts_the_round_trip_cdf(p, b):
    delta = 2 * 0.005 + 0.0005
    t_r = resend_time(p, delta, b)
    assert round_trip_cdf(t_r, delta, b) == pytest.approx(p, abs=1e-9)
    # both branches of eq. 7.22 meet at the median
    assert (t_r <= delta + 1e-12) == (p <= 0.5)


def test_resend_time_grows_with_the_required_certainty():
    times = [resend_time(p, 0.01, 0.00075) for p in (0.5, 0.75, 0.9, 0.99)]
    assert times == sorted(times) and times[0] == pytest.approx(0.01)
    with pytest.raises(ValueError):
        resend_time(1.0, 0.01, 0.001)


def test_round_trip_cdf_matches_the_sum_of_two_laplace_delays():
    rng = random.Random(5)
    mu, b = 0.010, 0.002
    samples = [laplace_delay(rng, mu, b) + laplace_delay(rng, mu, b) for _ in range(40000)]
    for t in (0.016, 0.019, 0.020, 0.022, 0.026):
        measured = sum(s <= t for s in samples) / len(samples)
        assert measured == pytest.approx(round_trip_cdf(t, 2 * mu, b), abs=0.01)


def test_delay_estimator_recovers_laplace_parameters_from_round_trips():
    rng = random.Random(7)
    prior = DelayEstimate(0.1, 0.1, 0)
    est = DelayEstimator(prior, max_samples=5000, window=1e9)
    assert est.estimate == prior
    for i in range(5000):
        est.add(i * 0.01, laplace_delay(rng, 0.010, 0.002) + laplace_delay(rng, 0.010, 0.002))
    assert est.estimate.mu == pytest.approx(0.010, rel=0.02)
    assert est.estimate.b == pytest.approx(0.002, rel=0.05)


def test_delay_estimator_forgets_old_samples():
    est = DelayEstimator(DelayEstimate(0.1, 0.1, 0), max_samples=32, window=30.0)
    est.add(0.0, 0.5)
    est.add(31.0, 0.02)
    assert est.estimate.samples == 1 and est.estimate.mu == pytest.approx(0.01)


def test_loss_estimate_is_a_loss_rate_not_an_arrival_rate():
    est = LossEstimator(decay=0.0, prior=0.0)
    rng = random.Random(3)
    last = 0
    for seq in range(1, 5001):
        if rng.random() >= 0.3:
            est.observe(seq * 0.1, expected=seq - last, received=1)
            last = seq
    assert est.loss == pytest.approx(0.3, abs=0.02)


def test_loss_estimate_weights_recent_events_more():
    est = LossEstimator(decay=0.5, prior=0.0)
    for t in range(10):            # a long lossless past
        est.observe(float(t), 1, 1)
    est.observe(20.0, 3, 0)        # then recent losses
    assert est.loss > 0.8
    assert LossEstimator(decay=0.5, prior=0.25).loss == 0.25


def test_consistency_probability_properties():
    d = DelayEstimate(mu=0.010, b=0.001, samples=10)
    t_r = resend_time(0.9, 0.0205, 0.001)
    curve = [consistency_probability(t, d, 0.4, t_r, 10) for t in [i * 0.002 for i in range(200)]]
    assert curve == sorted(curve)
    assert curve[0] < 1e-4 and curve[-1] == pytest.approx(1.0, abs=1e-4)
    # fire and forget sends one copy: at most 1 - P(L)
    assert consistency_probability(5.0, d, 0.4, t_r, 0) == pytest.approx(0.6)
    # eq. 7.26 is the limit once every copy's delay has settled
    t = 3.5 * t_r
    m = 3
    approx = (1 - 0.4) * sum(0.4**i for i in range(m + 1))
    assert consistency_probability(t, DelayEstimate(0.0, 0.0, 1), 0.4, t_r, 10) == pytest.approx(approx)


def test_consistency_probability_matches_a_monte_carlo_of_resends():
    rng = random.Random(11)
    mu, b, loss, resends = 0.010, 0.002, 0.4, 10
    t_r = resend_time(0.75, 2 * mu, b)
    arrivals = []
    for _ in range(20000):
        first = math.inf
        for i in range(resends + 1):
            if rng.random() >= loss:
                first = min(first, i * t_r + laplace_delay(rng, mu, b))
        arrivals.append(first)
    for t in (0.008, 0.012, 0.03, 0.05, 0.08):
        measured = sum(a <= t for a in arrivals) / len(arrivals)
        assert consistency_probability(t, DelayEstimate(mu, b, 1), loss, t_r, resends) == pytest.approx(measured, abs=0.015)


def test_missed_heartbeat_limit_adapts_to_loss():
    assert missed_heartbeat_limit(0.0, 1e-3, 3, 40) == 3
    assert missed_heartbeat_limit(0.5, 1e-3, 3, 40) == 10        # 0.5**10 < 1e-3 <= 0.5**9
    assert missed_heartbeat_limit(0.9, 1e-3, 3, 40) == 40         # clamped
    assert missed_heartbeat_limit(1.0, 1e-3, 3, 40) == 40


def test_laplace_cdf():
    assert laplace_cdf(0.01, 0.01, 0.002) == 0.5
    assert laplace_cdf(1.0, 0.01, 0.0) == 1.0 and laplace_cdf(0.0, 0.01, 0.0) == 0.0
