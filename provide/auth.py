"""Message authentication for a team sharing one secret key (HMAC, stdlib only).

With a team key every datagram travels in an envelope

    ``b"PV" | version (1) | sender (4) | epoch (8) | seq (8) | payload | tag (16)``

where the tag is the first 16 bytes of HMAC-SHA256 over everything before it. ``epoch`` names one
run of the sender (its wall-clock start in nanoseconds, used as an identifier only) and ``seq``
counts its datagrams, so (sender, epoch, seq) is a unique transport message id. A receiver keeps,
per sender, the newest epoch and a sliding window of the last :data:`WINDOW` sequence numbers, and
drops a packet without an envelope, with a wrong tag, whose sender differs from the sender inside
the payload, or whose id it has seen or that is older than the window or the epoch — a replay.
UDP reorders datagrams, hence a window rather than "newer than the last".

Limitation: a receiver that has never heard the sender in its current epoch cannot tell a replay
of that epoch's datagrams from the live stream, so the first replayed datagrams can pass until the
sender's live traffic moves the window past them. The protocol's own duplicate filter (Lamport
times and message ids, 8.3) then still discards replayed proposals it already holds.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import struct
import time
from collections import Counter
from dataclasses import dataclass
from enum import Enum
from pathlib import Path

MAGIC = b"PV"
VERSION = 1
TAG_SIZE = 16
WINDOW = 1024
_HEADER = struct.Struct("!2sBIQQ")
HEADER_SIZE = _HEADER.size
#: Keys shorter than this are refused: an HMAC is only as strong as its key.
MIN_KEY_BYTES = 16


class AuthDrop(Enum):
    """Why an authenticated transport dropped a datagram (counted under ``auth-<reason>``)."""

    MISSING = "auth-missing"          # no envelope (an unkeyed or foreign sender)
    BAD_TAG = "auth-bad-tag"          # the tag does not match: forged or corrupted
    REPLAYED = "auth-replayed"        # an id seen before, or older than the window or epoch
    SENDER = "auth-sender-mismatch"   # the envelope and the packet name different senders


@dataclass(frozen=True, slots=True)
class Opened:
    """A datagram whose envelope checked out."""

    sender: int
    payload: bytes


@dataclass(slots=True)
class _Window:
    epoch: int
    highest: int
    seen: int          # bit i set: sequence number ``highest - i`` was received


class TeamKey:
    """Seals outgoing and opens incoming datagrams of one agent.

    ``epoch`` defaults to the wall-clock start time in nanoseconds: it only has to grow from one
    run of an agent to the next, so a restarted agent is not mistaken for a replay of itself.
    """

    def __init__(self, key: bytes, sender: int, epoch: int | None = None) -> None:
        if len(key) < MIN_KEY_BYTES:
            raise ValueError(f"team key is {len(key)} bytes; use at least {MIN_KEY_BYTES} "
                             f"(for example 32 random bytes: python -c 'import os; print(os.urandom(32).hex())')")
        if not 0 < sender < 2**32:
            raise ValueError(f"sender id {sender} does not fit the envelope")
        self._key = bytes(key)
        self.sender = sender
        self.epoch = epoch if epoch is not None else time.time_ns()
        self._seq = 0
        self._windows: dict[int, _Window] = {}
        self.dropped: Counter[AuthDrop] = Counter()

    def seal(self, payload: bytes) -> bytes:
        self._seq += 1
        header = _HEADER.pack(MAGIC, VERSION, self.sender, self.epoch, self._seq)
        body = header + payload
        return body + hmac.digest(self._key, body, hashlib.sha256)[:TAG_SIZE]

    def open(self, packet: bytes) -> Opened | AuthDrop:
        """Check a datagram; count and return the reason if it must be dropped."""
        result = self._check(packet)
        if isinstance(result, AuthDrop):
            self.dropped[result] += 1
        return result

    def _check(self, packet: bytes) -> Opened | AuthDrop:
        if len(packet) < HEADER_SIZE + TAG_SIZE or packet[:2] != MAGIC:
            return AuthDrop.MISSING
        body, tag = packet[:-TAG_SIZE], packet[-TAG_SIZE:]
        if not hmac.compare_digest(hmac.digest(self._key, body, hashlib.sha256)[:TAG_SIZE], tag):
            return AuthDrop.BAD_TAG
        _, version, sender, epoch, seq = _HEADER.unpack_from(body)
        if version != VERSION:
            return AuthDrop.MISSING
        if not self._fresh(sender, epoch, seq):
            return AuthDrop.REPLAYED
        return Opened(sender, body[HEADER_SIZE:])

    def _fresh(self, sender: int, epoch: int, seq: int) -> bool:
        """Anti-replay window (as in IPsec): accept each (epoch, seq) once, reject older ones."""
        window = self._windows.get(sender)
        if window is None or epoch > window.epoch:
            self._windows[sender] = _Window(epoch, seq, 1)
            return True
        if epoch < window.epoch:
            return False
        if seq > window.highest:
            shift = seq - window.highest
            window.seen = ((window.seen << shift) | 1) & ((1 << WINDOW) - 1) if shift < WINDOW else 1
            window.highest = seq
            return True
        offset = window.highest - seq
        if offset >= WINDOW or window.seen >> offset & 1:
            return False
        window.seen |= 1 << offset
        return True


def load_key(path: str | None = None, hex_key: str | None = None, env: str | None = None) -> bytes | None:
    """The team key from a file (raw bytes, or hex text), a hex string, or an environment
    variable holding hex; None when none is given. Errors name the source."""
    given = [s for s in (path, hex_key, env) if s is not None]
    if len(given) > 1:
        raise ValueError("give the team key one way only (file, hex or environment variable)")
    if path is not None:
        try:
            data = Path(path).read_bytes()
        except OSError as error:
            raise ValueError(f"team key file {path}: {error.strerror}") from None
        text = data.strip()
        try:
            return bytes.fromhex(text.decode("ascii"))
        except (UnicodeDecodeError, ValueError):
            return data
    if hex_key is not None:
        return _hex(hex_key, "--key-hex")
    if env is not None:
        value = os.environ.get(env)
        if value is None:
            raise ValueError(f"team key environment variable {env} is not set")
        return _hex(value, f"${env}")
    return None


def _hex(text: str, source: str) -> bytes:
    try:
        return bytes.fromhex(text.strip())
    except ValueError:
        raise ValueError(f"team key {source} is not hexadecimal") from None
