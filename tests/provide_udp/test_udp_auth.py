"""Team-key envelopes: tags, replay window, epochs, key loading."""

from __future__ import annotations

import pytest

from provide.auth import WINDOW, AuthDrop, Opened, TeamKey, load_key

KEY = bytes(range(32))


def test_sealed_packets_open_once_and_forgeries_are_counted_by_reason():
    alice, bob = TeamKey(KEY, 1, epoch=10), TeamKey(KEY, 2)
    packet = alice.seal(b"payload")
    assert bob.open(packet) == Opened(1, b"payload")
    assert bob.open(packet) is AuthDrop.REPLAYED                      # the very same datagram again
    forged = bytearray(alice.seal(b"payload"))
    forged[-20] ^= 1                                                  # a bit flipped in the body
    assert bob.open(bytes(forged)) is AuthDrop.BAD_TAG
    assert bob.open(TeamKey(b"x" * 32, 1, epoch=11).seal(b"payload")) is AuthDrop.BAD_TAG   # wrong key
    assert bob.open(b"\x98\x01\x02\x01") is AuthDrop.MISSING          # a plain, unsealed packet
    assert bob.open(b"") is AuthDrop.MISSING
    assert dict(bob.dropped) == {AuthDrop.REPLAYED: 1, AuthDrop.BAD_TAG: 2, AuthDrop.MISSING: 2}


def test_the_window_accepts_reordering_but_not_old_or_repeated_ids():
    alice, bob = TeamKey(KEY, 1, epoch=5), TeamKey(KEY, 2)
    packets = [alice.seal(k.to_bytes(2, "big")) for k in range(WINDOW + 10)]
    assert isinstance(bob.open(packets[5]), Opened)
    assert isinstance(bob.open(packets[3]), Opened)                   # late, inside the window
    assert bob.open(packets[3]) is AuthDrop.REPLAYED
    assert isinstance(bob.open(packets[-1]), Opened)                  # jumps ahead
    assert bob.open(packets[5]) is AuthDrop.REPLAYED                  # now older than the window
    assert isinstance(bob.open(packets[-2]), Opened)
    assert bob.open(packets[-2]) is AuthDrop.REPLAYED


def test_a_restarted_sender_is_new_and_its_old_run_is_a_replay():
    bob = TeamKey(KEY, 2)
    old, new = TeamKey(KEY, 1, epoch=100), TeamKey(KEY, 1, epoch=200)
    stale = old.seal(b"a")
    assert isinstance(bob.open(old.seal(b"b")), Opened)
    assert isinstance(bob.open(new.seal(b"c")), Opened)               # seq restarts at 1: fine
    assert bob.open(stale) is AuthDrop.REPLAYED                       # anything of the old run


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
