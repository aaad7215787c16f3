"""The messages ALICA agents exchange (9.4), and their plain wire form.

Every message kind is *state*, not an event: each agent publishes its current value of each kind
(its plan tree, its synchronisation talks and readies, the assignments it asserts authority over,
its role, its latest solver results) and the newest value replaces the older one at the
receivers. This is what lets each kind travel as one PROViDE variable with one proposal per agent
(:mod:`alica.provide_port`). The sender is named by the transport, never inside the message.

``encode`` turns a payload into msgpack-serialisable lists; ``decode`` checks every field and
raises :class:`MessageError` on anything malformed, so that a port can drop and count it.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Union


class MessageKind(enum.Enum):
    """The kinds of ALICA messages; each is one PROViDE variable in the binding."""

    PLAN_TREE = "plantree"
    SYNC_TALK = "synctalk"
    SYNC_READY = "syncready"
    AUTHORITY = "authority"
    ROLE = "role"
    SOLUTION = "solution"


@dataclass(frozen=True, slots=True)
class PlanTreeEntry:
    """One running plan of an agent: where it is (context), which plan, its task and state.

    ``validity`` is the remaining estimated execution time of the agent's task there in seconds
    (9.5), or ``None`` when the task has none; ``succeeded`` marks a success state.
    """

    context: str
    plan: str
    entry_point: str
    state: str
    succeeded: bool = False
    validity: float | None = None


@dataclass(frozen=True, slots=True)
class PlanTree:
    """An agent's plan tree, flattened (3.3).

    ``seq`` grows with every periodic publication; ``revision`` only when the plans, tasks or
    states in it change (not when just the remaining validities shrink), so that a receiver can
    tell a fresh copy from news without comparing the entries.
    """

    seq: int
    revision: int
    entries: tuple[PlanTreeEntry, ...]


@dataclass(frozen=True, slots=True)
class SyncTalk:
    """In context ``context``, the sender's transition condition of synchronisation ``sync``
    holds (or no longer holds) in its attempt number ``epoch`` (3.1.3)."""

    context: str
    sync: str
    epoch: int
    holds: bool


@dataclass(frozen=True, slots=True)
class SyncReady:
    """The sender saw every participant's condition hold at the epochs in ``vector`` and commits."""

    context: str
    sync: str
    epoch: int
    vector: tuple[tuple[int, int], ...]


@dataclass(frozen=True, slots=True)
class AuthorityInfo:
    """The sender resolves a conflicting allocation in ``context`` with this plan and assignment
    (3.6.2)."""

    context: str
    plan: str
    entries: tuple[tuple[int, str], ...]


@dataclass(frozen=True, slots=True)
class RoleSwitch:
    """The sender's current role (3.1.4)."""

    role: str


@dataclass(frozen=True, slots=True)
class SolverResult:
    """A solution the sender computed for the variables of a query in ``context`` (9.3)."""

    context: str
    values: tuple[tuple[str, float], ...]


Payload = Union[PlanTree, RoleSwitch, tuple[SyncTalk, ...], tuple[SyncReady, ...],
                tuple[AuthorityInfo, ...], tuple[SolverResult, ...]]


@dataclass(frozen=True, slots=True)
class Received:
    """A payload as delivered by a port: who sent it, which kind, and what."""

    sender: int
    kind: MessageKind
    payload: Payload


class MessageError(ValueError):
    """A malformed ALICA message (the text names the field)."""


def encode(kind: MessageKind, payload: Payload) -> list[Any]:
    """The msgpack-serialisable form of ``payload``."""
    return _CODECS[kind][0](payload)


def decode(kind: MessageKind, data: Any) -> Payload:
    """The payload of ``kind`` encoded in ``data``; :class:`MessageError` if anything is off."""
    try:
        return _CODECS[kind][1](data)
    except MessageError:
        raise
    except (TypeError, ValueError, IndexError, KeyError) as exc:
        raise MessageError(f"{kind.value}: malformed ({exc})") from None


def _str(value: Any, name: str) -> str:
    if not isinstance(value, str):
        raise MessageError(f"{name}: expected a string, got {type(value).__name__}")
    return value


def _int(value: Any, name: str) -> int:
    if not isinstance(value, int) or isinstance(value, bool):
        raise MessageError(f"{name}: expected an integer, got {type(value).__name__}")
    return value


def _bool(value: Any, name: str) -> bool:
    if not isinstance(value, bool):
        raise MessageError(f"{name}: expected a boolean, got {type(value).__name__}")
    return value


def _float(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise MessageError(f"{name}: expected a finite number, got {value!r}")
    return float(value)


def _list(value: Any, name: str, length: int | None = None) -> list[Any] | tuple[Any, ...]:
    if not isinstance(value, (list, tuple)):
        raise MessageError(f"{name}: expected a list, got {type(value).__name__}")
    if length is not None and len(value) != length:
        raise MessageError(f"{name}: expected {length} fields, got {len(value)}")
    return value


def _pairs(value: Any, name: str, first: Callable[[Any, str], Any],
           second: Callable[[Any, str], Any]) -> tuple[tuple[Any, Any], ...]:
    out = []
    for i, pair in enumerate(_list(value, name)):
        a, b = _list(pair, f"{name}[{i}]", 2)
        out.append((first(a, f"{name}[{i}][0]"), second(b, f"{name}[{i}][1]")))
    return tuple(out)


def _enc_tree(tree: PlanTree) -> list[Any]:
    return [tree.seq, tree.revision,
            [[e.context, e.plan, e.entry_point, e.state, e.succeeded, e.validity] for e in tree.entries]]


def _dec_tree(data: Any) -> PlanTree:
    seq, revision, entries = _list(data, "plantree", 3)
    out = []
    for i, e in enumerate(_list(entries, "plantree.entries")):
        if type(e) in (list, tuple) and len(e) == 6:
            ctx, plan, ep, state, succ, validity = e
            if (type(ctx) is str and type(plan) is str and type(ep) is str and type(state) is str
                    and type(succ) is bool and (validity is None or type(validity) is float
                                                and math.isfinite(validity))):
                out.append(PlanTreeEntry(ctx, plan, ep, state, succ, validity))
                continue
        # the slow path finds the field to blame (or accepts an integer validity)
        ctx, plan, ep, state, succ, validity = _list(e, f"plantree.entries[{i}]", 6)
        where = f"plantree.entries[{i}]"
        out.append(PlanTreeEntry(_str(ctx, f"{where}.context"), _str(plan, f"{where}.plan"),
                                 _str(ep, f"{where}.entry_point"), _str(state, f"{where}.state"),
                                 _bool(succ, f"{where}.succeeded"),
                                 None if validity is None else _float(validity, f"{where}.validity")))
    return PlanTree(_int(seq, "plantree.seq"), _int(revision, "plantree.revision"), tuple(out))


def _enc_talks(talks: tuple[SyncTalk, ...]) -> list[Any]:
    return [[t.context, t.sync, t.epoch, t.holds] for t in talks]


def _dec_talks(data: Any) -> tuple[SyncTalk, ...]:
    out = []
    for i, t in enumerate(_list(data, "synctalk")):
        ctx, sync, epoch, holds = _list(t, f"synctalk[{i}]", 4)
        out.append(SyncTalk(_str(ctx, f"synctalk[{i}].context"), _str(sync, f"synctalk[{i}].sync"),
                            _int(epoch, f"synctalk[{i}].epoch"), _bool(holds, f"synctalk[{i}].holds")))
    return tuple(out)


def _enc_readies(readies: tuple[SyncReady, ...]) -> list[Any]:
    return [[r.context, r.sync, r.epoch, [list(p) for p in r.vector]] for r in readies]


def _dec_readies(data: Any) -> tuple[SyncReady, ...]:
    out = []
    for i, r in enumerate(_list(data, "syncready")):
        ctx, sync, epoch, vector = _list(r, f"syncready[{i}]", 4)
        out.append(SyncReady(_str(ctx, f"syncready[{i}].context"), _str(sync, f"syncready[{i}].sync"),
                             _int(epoch, f"syncready[{i}].epoch"),
                             _pairs(vector, f"syncready[{i}].vector", _int, _int)))
    return tuple(out)


def _enc_authority(infos: tuple[AuthorityInfo, ...]) -> list[Any]:
    return [[a.context, a.plan, [list(p) for p in a.entries]] for a in infos]


def _dec_authority(data: Any) -> tuple[AuthorityInfo, ...]:
    out = []
    for i, a in enumerate(_list(data, "authority")):
        ctx, plan, entries = _list(a, f"authority[{i}]", 3)
        out.append(AuthorityInfo(_str(ctx, f"authority[{i}].context"), _str(plan, f"authority[{i}].plan"),
                                 _pairs(entries, f"authority[{i}].entries", _int, _str)))
    return tuple(out)


def _enc_role(role: RoleSwitch) -> list[Any]:
    return [role.role]


def _dec_role(data: Any) -> RoleSwitch:
    (role,) = _list(data, "role", 1)
    return RoleSwitch(_str(role, "role.role"))


def _enc_solutions(results: tuple[SolverResult, ...]) -> list[Any]:
    return [[r.context, [list(p) for p in r.values]] for r in results]


def _dec_solutions(data: Any) -> tuple[SolverResult, ...]:
    out = []
    for i, r in enumerate(_list(data, "solution")):
        ctx, values = _list(r, f"solution[{i}]", 2)
        out.append(SolverResult(_str(ctx, f"solution[{i}].context"),
                                _pairs(values, f"solution[{i}].values", _str, _float)))
    return tuple(out)


_CODECS: dict[MessageKind, tuple[Callable[[Any], list[Any]], Callable[[Any], Any]]] = {
    MessageKind.PLAN_TREE: (_enc_tree, _dec_tree),
    MessageKind.SYNC_TALK: (_enc_talks, _dec_talks),
    MessageKind.SYNC_READY: (_enc_readies, _dec_readies),
    MessageKind.AUTHORITY: (_enc_authority, _dec_authority),
    MessageKind.ROLE: (_enc_role, _dec_role),
    MessageKind.SOLUTION: (_enc_solutions, _dec_solutions),
}
