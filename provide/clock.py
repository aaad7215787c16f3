"""The synchronised clock of an agent (7.3.6).

Every agent keeps an offset between its local clock and the team's distributed time. Heartbeats
carry the sender's synchronised time; compensated by the estimated one-way delay they tell the
receiver how far its own synchronised time is from the sender's. Distributed averaging (eq. 7.28,
with the sign that makes it converge) moves the offset by a control gain times the sum of those
differences, so all clocks meet near the team average and follow it as local clocks drift.

The synchronised clock never runs backwards: a negative correction is not applied as a jump but
by slowing the clock down (it runs at ``1 - slew`` of local speed until it has caught up).
"""

from __future__ import annotations


class SyncClock:
    """Local clock plus an offset that moves forward at once and backward only by slewing."""

    def __init__(self, local_now: float, slew: float = 0.5) -> None:
        if not 0.0 < slew < 1.0:
            raise ValueError(f"slew must lie strictly between 0 and 1, got {slew}")
        self._slew = slew
        self._applied = 0.0
        self._target = 0.0
        self._last_local = local_now
        self._last_sync = local_now

    def now(self, local_now: float) -> float:
        """The synchronised time at local time ``local_now`` (never less than before)."""
        elapsed = local_now - self._last_local
        if elapsed < 0.0:
            return self._last_sync
        if self._target >= self._applied:
            self._applied = self._target
        else:
            slewed = self._applied - self._slew * elapsed
            self._applied = slewed if slewed > self._target else self._target
        self._last_local = local_now
        sync = local_now + self._applied
        if sync > self._last_sync:
            self._last_sync = sync
        return self._last_sync

    def adjust(self, local_now: float, correction: float) -> None:
        """Shift the target offset by ``correction`` seconds (applied at once if positive)."""
        self.now(local_now)
        self._target += correction

    def target(self, local_now: float) -> float:
        """The distributed-time estimate the averaging works on: local time plus the target
        offset. Heartbeats carry this, not the slewed reading, so that the averaging stays
        symmetric (slewing only delays what the application sees) and converges to the mean."""
        return local_now + self._target

    @property
    def offset(self) -> float:
        """The offset being steered towards (synchronised minus local time)."""
        return self._target

    def local_at(self, sync_time: float) -> float:
        """The earliest local time at which the clock can read ``sync_time`` (it may read it
        later while slewing); used to schedule expiry wake-ups, which re-check the clock."""
        if sync_time <= self._last_sync:
            return self._last_local
        return sync_time - self._applied
