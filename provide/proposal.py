"""Replicated proposals (7.2.1) and the empty proposal."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Final

import msgpack

from .methods import Acceptance, Distribution


class _Empty:
    """The empty proposal's value: no value is supported (distinct from ``None``, a real value)."""

    _instance: _Empty | None = None

    def __new__(cls) -> _Empty:
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __repr__(self) -> str:
        return "EMPTY"

    def __bool__(self) -> bool:
        return False

    def __reduce__(self) -> str:
        return "EMPTY"


EMPTY: Final = _Empty()


@dataclass(frozen=True, slots=True)
class Proposal:
    """One agent's proposal for one variable.

    ``lamport`` orders the proposals of one agent (eq. 7.2) and drives happened-after;
    ``decision_time`` and ``validity`` are synchronised-clock times (7.3.6); ``validity`` is the
    absolute time the proposal turns into the empty proposal, ``None`` for never.
    """

    agent: int
    value: Any
    lamport: int
    decision_time: float
    validity: float | None
    distribution: Distribution
    acceptance: Acceptance

    @property
    def empty(self) -> bool:
        return self.value is EMPTY

    def valid_at(self, sync_now: float) -> bool:
        return self.validity is None or sync_now < self.validity


def normalise(value: Any) -> Any:
    """Round-trip a value through msgpack, so local and remote copies compare equal.

    Tuples become lists, for example, exactly as they arrive at other agents. Raises
    ``TypeError`` naming the problem when the value cannot be serialised.
    """
    if value is EMPTY:
        return EMPTY
    try:
        packed = msgpack.packb(value, use_bin_type=True)
    except (TypeError, ValueError, OverflowError) as error:
        raise TypeError(f"proposal value is not msgpack-serialisable: {error}") from None
    return msgpack.unpackb(packed, raw=False, strict_map_key=False)
