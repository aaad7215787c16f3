"""TDMA send slots for cyclic operation (8.3, eq. 8.1)."""

from __future__ import annotations

from collections.abc import Iterable


def slot(agent: int, team: Iterable[int], cycle: float) -> tuple[float, float]:
    """Start and end of ``agent``'s slot within a cycle: the cycle t_f split evenly among the
    team ordered by identifier (eq. 8.1)."""
    ordered = sorted(set(team) | {agent})
    i = ordered.index(agent)
    n = len(ordered)
    return i * cycle / n, (i + 1) * cycle / n


def in_slot(agent: int, team: Iterable[int], cycle: float, sync_time: float) -> bool:
    start, end = slot(agent, team, cycle)
    phase = sync_time % cycle
    return start <= phase < end


def next_slot_start(agent: int, team: Iterable[int], cycle: float, sync_time: float) -> float:
    """The synchronised time at which ``agent``'s next slot opens (now, if it is open)."""
    start, end = slot(agent, team, cycle)
    base = sync_time - sync_time % cycle
    phase = sync_time - base
    if start <= phase < end:
        return sync_time
    return base + start if phase < start else base + cycle + start
