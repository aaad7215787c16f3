"""Team-key envelopes: tags, the handshake that proves a run alive, replay windows across restarts,
key loading."""

from __future__ import annotations

import pytest

from provide.auth import WINDOW, AuthDrop, Handshake, Opened, TeamKey, load_key

KEY = bytes(range(32))


def handshake(receiver: TeamKey, sender: TeamKey, now: float = 0.0) -> None:
    """Let ``receiver`` verify ``sender``'s run: a datagram, the challenge, the response."""
    assert receiver.open(sender.seal(b"hello"), now) is AuthDrop.UNVERIFIED
    (challenge,) = receiver.take_replies()
    assert sender.open(challenge, now) is Handshake.ANSWERED
    (response,) = sender.take_replies()
    assert receiver.open(response, now) is Handshake.VERIFIED
    assert receiver.verified(sender.sender) == sender.epoch


def test_sealed_packets_open_once_and_forgeries_are_counted_by_reason():
    alice, bob = TeamKey(KEY, 1, epoch=10), TeamKey(KEY, 2)
    handshake(bob, alice)
    packet = alice.seal(b"payload")
    assert bob.open(packet, 0.1) == Opened(1, b"payload")
    assert bob.open(packet, 0.1) is AuthDrop.REPLAYED                 # the very same datagram again
    forged = bytearray(alice.seal(b"payload"))
    forged[-20] ^= 1                                                  # a bit flipped in the body
    assert bob.open(bytes(forged), 0.1) is AuthDrop.BAD_TAG
    assert bob.open(TeamKey(b"x" * 32, 1, epoch=11).seal(b"payload"), 0.1) is AuthDrop.BAD_TAG
    assert bob.open(b"\x98\x01\x02\x01", 0.1) is AuthDrop.MISSING     # a plain, unsealed packet
    assert bob.open(b"", 0.1) is AuthDrop.MISSING
    assert dict(bob.dropped) == {AuthDrop.UNVERIFIED: 1, AuthDrop.REPLAYED: 1, AuthDrop.BAD_TAG: 2,
                                 AuthDrop.MISSING: 2}


def test_nothing_sealed_before_the_handshake_is_accepted_and_the_window_allows_reordering():
    alice, bob = TeamKey(KEY, 1, epoch=5), TeamKey(KEY, 2)
    early = [alice.seal(b"early") for _ in range(3)]
    handshake(bob, alice)
    assert all(bob.open(p, 0.1) is AuthDrop.REPLAYED for p in early)  # sealed before the response
    packets = [alice.seal(k.to_bytes(2, "big")) for k in range(WINDOW + 10)]
    assert isinstance(bob.open(packets[5], 0.1), Opened)
    assert isinstance(bob.open(packets[3], 0.1), Opened)              # late, inside the window
    assert bob.open(packets[3], 0.1) is AuthDrop.REPLAYED
    assert isinstance(bob.open(packets[-1], 0.1), Opened)             # jumps ahead
    assert bob.open(packets[5], 0.1) is AuthDrop.REPLAYED             # now older than the window
    assert isinstance(bob.open(packets[-2], 0.1), Opened)
    assert bob.open(packets[-2], 0.1) is AuthDrop.REPLAYED


def test_a_restarted_receiver_accepts_no_replay_whether_the_sender_lives_or_crashed():
    alice = TeamKey(KEY, 1, epoch=100)
    bob = TeamKey(KEY, 2, epoch=1)
    handshake(bob, alice)
    recorded = alice.seal(b"stale value")
    assert isinstance(bob.open(recorded, 0.1), Opened)
    bob = TeamKey(KEY, 2, epoch=2)                                    # bob restarts: no state
    assert bob.open(recorded, 1.0) is AuthDrop.UNVERIFIED             # replayed at once ...
    challenge = bob.take_replies()
    handshake_reply = alice.open(challenge[0], 1.0)                   # (alice is alive)
    assert handshake_reply is Handshake.ANSWERED
    assert bob.open(alice.take_replies()[0], 1.0) is Handshake.VERIFIED
    assert bob.open(recorded, 1.1) is AuthDrop.REPLAYED               # ... or after the handshake
    assert isinstance(bob.open(alice.seal(b"fresh"), 1.1), Opened)
    carol = TeamKey(KEY, 3, epoch=7)                                  # carol crashes after this
    handshake(bob, carol)
    old = carol.seal(b"carol's last words")
    bob = TeamKey(KEY, 2, epoch=3)                                    # bob restarts again
    for t in (2.0, 2.01, 2.1, 2.2):
        assert bob.open(old, t) is AuthDrop.UNVERIFIED                # nobody answers for carol
    assert len(bob.take_replies()) == 3                               # challenges, rate-limited


def test_a_restarted_sender_is_accepted_whatever_its_epoch_and_its_old_run_is_not():
    bob = TeamKey(KEY, 2)
    old = TeamKey(KEY, 1, epoch=200)
    handshake(bob, old)
    stale = old.seal(b"a")
    behind = TeamKey(KEY, 1, epoch=150)                               # restarted, clock went back
    handshake(bob, behind, now=1.0)
    assert isinstance(bob.open(behind.seal(b"c"), 1.0), Opened)
    assert bob.open(stale, 1.0) is AuthDrop.UNVERIFIED                # the old run: challenged,
    bob.take_replies()                                                # but only `behind` answers


def test_handshakes_for_others_and_stale_responses_are_refused():
    alice, bob, carol = TeamKey(KEY, 1, epoch=1), TeamKey(KEY, 2), TeamKey(KEY, 3)
    assert bob.open(alice.seal(b"x"), 0.0) is AuthDrop.UNVERIFIED
    (challenge,) = bob.take_replies()
    assert carol.open(challenge, 0.0) is AuthDrop.SENDER             # addressed to alice
    assert alice.open(challenge, 0.0) is Handshake.ANSWERED
    (response,) = alice.take_replies()
    assert bob.open(response, 0.0) is Handshake.VERIFIED
    assert bob.open(response, 0.0) is AuthDrop.REPLAYED               # no challenge awaits it
    insider = TeamKey(KEY, 3, payload_sender=lambda payload: payload[0])
    bob_checking = TeamKey(KEY, 2, payload_sender=lambda payload: payload[0])
    assert bob_checking.open(insider.seal(bytes([1])), 0.0) is AuthDrop.SENDER   # 3 speaking as 1


def test_keys_load_from_file_hex_or_environment_with_clear_errors(tmp_path, monkeypatch):
    raw = tmp_path / "raw.key"
    raw.write_bytes(b"\xff" * 32)
    text = tmp_path / "hex.key"
    text.write_text(KEY.hex() + "\n")
    assert load_key(path=str(raw)) == b"\xff" * 32
    assert load_key(path=str(text)) == KEY
    assert load_key(hex_key=KEY.hex()) == KEY
    monkeypatch.setenv("TEAM_KEY", KEY.hex())
    assert load_key(env="TEAM_KEY") == KEY
    assert load_key() is None
    with pytest.raises(ValueError, match="missing.key"):
        load_key(path=str(tmp_path / "missing.key"))
    with pytest.raises(ValueError, match="not hexadecimal"):
        load_key(hex_key="zz")
    with pytest.raises(ValueError, match="NOPE is not set"):
        load_key(env="NOPE")
    with pytest.raises(ValueError, match="one way only"):
        load_key(path=str(raw), hex_key="00")
    with pytest.raises(ValueError, match="at least 16"):
        TeamKey(b"short", 1)
