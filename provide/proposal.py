"""Replicated proposals (7.2.1), the empty proposal, and the shape of proposal values."""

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


_SCALARS = frozenset({int, float, str, bytes, bool, type(None), msgpack.ExtType, msgpack.Timestamp})


@dataclass(frozen=True, slots=True)
class Shape:
    """How a value is built: ``depth`` levels of lists and maps (0 for a scalar), ``containers``
    lists and maps, ``elements`` items in them (a map entry counts as two)."""

    depth: int
    containers: int
    elements: int


_SCALAR = Shape(0, 0, 0)


def shape(value: Any, max_depth: int) -> Shape | None:
    """The shape of a msgpack value, or None when it nests deeper than ``max_depth``.

    Breadth-first and without recursion; a list whose items are all scalars costs one C-level
    pass over their types, so flat values (the common case) are cheap.
    """
    if type(value) is not list and type(value) is not dict:
        return _SCALAR
    depth = containers = elements = 0
    level: list[Any] = [value]
    while level:
        depth += 1
        if depth > max_depth:
            return None
        containers += len(level)
        below: list[Any] = []
        for container in level:
            items = container if type(container) is list else container.values()
            elements += len(container) if type(container) is list else 2 * len(container)
            if not _SCALARS.issuperset(set(map(type, items))):
                below.extend(x for x in items if type(x) is list or type(x) is dict)
        level = below
    return Shape(depth, containers, elements)
