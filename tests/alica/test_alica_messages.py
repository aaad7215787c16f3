"""The wire form of ALICA messages: round trips through msgpack, malformed data rejected."""

from __future__ import annotations

import msgpack
import pytest

from alica.messages import (AuthorityInfo, MessageError, MessageKind, PlanTree, PlanTreeEntry,
                            RoleSwitch, SolverResult, SyncReady, SyncTalk, decode, encode)

SAMPLES = {
    MessageKind.PLAN_TREE: PlanTree(7, 3, (PlanTreeEntry("M", "M", "team", "Run"),
                                           PlanTreeEntry("M/Run/P", "P", "a", "S", True, 4.5))),
    MessageKind.SYNC_TALK: (SyncTalk("M/Run/P", "lift", 3, True), SyncTalk("M/Run/Q", "x", 1, False)),
    MessageKind.SYNC_READY: (SyncReady("M/Run/P", "lift", 3, ((1, 3), (2, 5))),),
    MessageKind.AUTHORITY: (AuthorityInfo("M/Run/P", "P", ((1, "a"), (2, "b"))),),
    MessageKind.ROLE: RoleSwitch("Striker"),
    MessageKind.SOLUTION: (SolverResult("M/Run/P", (("M/Run/P/x", 1.5), ("M/Run/P/y@2", -2.0))),),
}


@pytest.mark.parametrize("kind", list(MessageKind))
def test_round_trip_through_msgpack(kind: MessageKind) -> None:
    payload = SAMPLES[kind]
    wire = msgpack.packb(encode(kind, payload))
    assert decode(kind, msgpack.unpackb(wire)) == payload


@pytest.mark.parametrize("kind, data, field", [
    (MessageKind.PLAN_TREE, [1, 2], "plantree"),
    (MessageKind.PLAN_TREE, [1, 2, [["M", "M", "team", 5, False, None]]], "plantree.entries[0].state"),
    (MessageKind.PLAN_TREE, [1, 2, [["M", "M", "team", "S", False, float("nan")]]], "validity"),
    (MessageKind.SYNC_TALK, [["c", "s", "1", True]], "synctalk[0].epoch"),
    (MessageKind.SYNC_TALK, [["c", "s", 1, 1]], "synctalk[0].holds"),
    (MessageKind.SYNC_READY, [["c", "s", 1, [[1]]]], "syncready[0].vector[0]"),
    (MessageKind.AUTHORITY, [["c", "p", [[1, 2]]]], "authority[0].entries[0][1]"),
    (MessageKind.ROLE, "Striker", "role"),
    (MessageKind.SOLUTION, [["c", [["x", "1.0"]]]], "solution[0].values[0][1]"),
    (MessageKind.SOLUTION, {"c": 1}, "solution"),
])
def test_malformed_data_names_the_field(kind: MessageKind, data, field: str) -> None:
    with pytest.raises(MessageError, match=field.replace("[", r"\[").replace("]", r"\]")):
        decode(kind, data)
