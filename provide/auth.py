"""Message authentication for a team sharing one secret key (HMAC, stdlib only), with replay
protection that survives either side restarting.

With a team key every datagram travels in an envelope

    ``b"PV" | version (1) | kind (1) | sender (4) | epoch (8) | seq (8) | body | tag (16)``

where the tag is the first 16 bytes of HMAC-SHA256 over everything before it. ``epoch`` is the
sender's incarnation (:mod:`provide.incarnation`: one number per run of the agent) and ``seq``
counts the datagrams of that run, so (sender, epoch, seq) is a unique transport message id.
``kind`` is data (a PROViDE packet), or one of the two handshake messages below.

What a receiver accepts. A replay window alone cannot protect a receiver that has just
(re)started: it has no window yet, and a datagram recorded earlier looks exactly like a live one
— whatever the clocks say, since the protocol does not trust synchronised wall clocks across
restarts. So a receiver accepts data from a sender only in the run (epoch) that has proved to be
alive to *this* run of the receiver: the first datagram of an unknown (sender, epoch) is dropped
and answered with a **challenge** carrying a fresh random nonce; the sender answers with a
**response** carrying the nonce, sealed in its current run; from then on the receiver accepts
that run's datagrams sealed *after* the response (a sliding window of :data:`WINDOW` sequence
numbers, as in IPsec, because UDP reorders), each once. Guarantee: **no datagram sealed before
the receiver's current run challenged the sender is ever accepted, and nothing of a sender's run
other than the one that answered** — so a datagram captured earlier and replayed to a restarted
receiver is dropped, whether its sender is still alive (in the same or a newer run) or has
crashed (a dead run answers no challenge). A sender that restarts is challenged and accepted
again whatever its new epoch is (a clock that went back locks nobody out); the protocol's
incarnation rule (docs/provide.md) then orders the runs. Not covered: a datagram sealed after the
handshake that an attacker intercepted before it arrived can still be delivered late, once,
inside the window (a delay, not a replay).

The handshake costs one round trip per pair of runs, during which the sender's datagrams are
dropped (counted ``auth-unverified``; the protocol resends). Challenges are repeated at most every
``challenge_interval`` seconds while the sender's datagrams keep arriving, so under loss p one
attempt succeeds with probability (1 - p)^2.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
import struct
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum, IntEnum
from pathlib import Path

MAGIC = b"PV"
VERSION = 2
TAG_SIZE = 16
NONCE_SIZE = 16
WINDOW = 1024
_HEADER = struct.Struct("!2sBBIQQ")
HEADER_SIZE = _HEADER.size
#: Offset of the sender id in the header (relays read it without the key).
SENDER_OFFSET = 4
_HANDSHAKE = struct.Struct(f"!I{NONCE_SIZE}s")
_KINDS = frozenset(int(k) for k in (0, 1, 2))
#: Keys shorter than this are refused: an HMAC is only as strong as its key.
MIN_KEY_BYTES = 16


class Kind(IntEnum):
    DATA = 0
    CHALLENGE = 1
    RESPONSE = 2


class AuthDrop(Enum):
    """Why an authenticated transport dropped a datagram (counted under ``auth-<reason>``)."""

    MISSING = "auth-missing"          # no envelope (an unkeyed or foreign sender)
    BAD_TAG = "auth-bad-tag"          # the tag does not match: forged or corrupted
    REPLAYED = "auth-replayed"        # an id seen before, older than the window or the handshake
    SENDER = "auth-sender-mismatch"   # the envelope and the packet name different senders
    UNVERIFIED = "auth-unverified"    # a run that has not answered this receiver's challenge yet


class Handshake(Enum):
    """A handshake datagram that was consumed (nothing for the protocol)."""

    ANSWERED = "answered"             # a challenge to us: the response is in take_replies()
    VERIFIED = "verified"             # the response to our challenge: the sender's run is live


@dataclass(frozen=True, slots=True)
class Opened:
    """A data datagram whose envelope checked out."""

    sender: int
    payload: bytes


@dataclass(slots=True)
class _Window:
    epoch: int
    highest: int
    seen: int          # bit i set: sequence number ``highest - i`` was received (or is too old)


@dataclass(slots=True)
class _Challenge:
    nonce: bytes
    sent_at: float


_ALL = (1 << WINDOW) - 1


class TeamKey:
    """Seals outgoing and opens incoming datagrams of one run of one agent (sans-I/O: time is an
    argument, and the handshake datagrams to send back are collected by :meth:`take_replies`).

    ``epoch`` is the run's incarnation (default: the wall clock at start in nanoseconds);
    ``payload_sender`` reads the sender id inside a data payload, so that a team member cannot
    send in another's name.
    """

    def __init__(self, key: bytes, sender: int, epoch: int | None = None,
                 payload_sender: Callable[[bytes], int | None] | None = None,
                 challenge_interval: float = 0.05) -> None:
        if len(key) < MIN_KEY_BYTES:
            raise ValueError(f"team key is {len(key)} bytes; use at least {MIN_KEY_BYTES} "
                             f"(for example 32 random bytes: python -c 'import os; print(os.urandom(32).hex())')")
        if not 0 < sender < 2**32:
            raise ValueError(f"sender id {sender} does not fit the envelope")
        self._key = bytes(key)
        self.sender = sender
        self.epoch = epoch if epoch is not None else time.time_ns()
        self.challenge_interval = challenge_interval
        self._payload_sender = payload_sender
        self._seq = 0
        self._windows: dict[int, _Window] = {}
        self._challenges: dict[int, _Challenge] = {}
        self._replies: list[bytes] = []
        self.dropped: Counter[AuthDrop] = Counter()

    def seal(self, payload: bytes) -> bytes:
        """A data datagram."""
        return self._seal(Kind.DATA, payload)

    def open(self, packet: bytes, now: float) -> Opened | AuthDrop | Handshake:
        """Check a datagram received at local time ``now``; count and return the reason if it
        must be dropped. Handshake datagrams to send back to where it came from are queued."""
        result = self._check(packet, now)
        if isinstance(result, AuthDrop):
            self.dropped[result] += 1
        return result

    def take_replies(self) -> list[bytes]:
        """Handshake datagrams to send to the address of the datagram just opened."""
        replies, self._replies = self._replies, []
        return replies

    def verified(self, sender: int) -> int | None:
        """The run (epoch) of ``sender`` this receiver accepts data from, None before any."""
        window = self._windows.get(sender)
        return None if window is None else window.epoch

    # ------------------------------------------------------------------ internals

    def _seal(self, kind: Kind, body: bytes) -> bytes:
        self._seq += 1
        header = _HEADER.pack(MAGIC, VERSION, int(kind), self.sender, self.epoch, self._seq)
        data = header + body
        return data + hmac.digest(self._key, data, hashlib.sha256)[:TAG_SIZE]

    def _check(self, packet: bytes, now: float) -> Opened | AuthDrop | Handshake:
        if len(packet) < HEADER_SIZE + TAG_SIZE or packet[:2] != MAGIC:
            return AuthDrop.MISSING
        data, tag = packet[:-TAG_SIZE], packet[-TAG_SIZE:]
        if not hmac.compare_digest(hmac.digest(self._key, data, hashlib.sha256)[:TAG_SIZE], tag):
            return AuthDrop.BAD_TAG
        _, version, kind, sender, epoch, seq = _HEADER.unpack_from(data)
        if version != VERSION or kind not in _KINDS:
            return AuthDrop.MISSING
        body = data[HEADER_SIZE:]
        if kind == Kind.DATA:
            return self._data(sender, epoch, seq, body, now)
        if len(body) != _HANDSHAKE.size:
            return AuthDrop.MISSING
        peer, nonce = _HANDSHAKE.unpack(body)
        if peer != self.sender:
            return AuthDrop.SENDER                 # a handshake meant for another agent
        if kind == Kind.CHALLENGE:
            self._replies.append(self._seal(Kind.RESPONSE, _HANDSHAKE.pack(sender, nonce)))
            return Handshake.ANSWERED
        challenge = self._challenges.get(sender)
        if challenge is None or not hmac.compare_digest(challenge.nonce, nonce):
            return AuthDrop.REPLAYED               # not the answer to a challenge we await
        del self._challenges[sender]
        window = self._windows.get(sender)
        if window is None or window.epoch != epoch:
            # the run that answered: nothing it sealed up to this response is accepted
            self._windows[sender] = _Window(epoch, seq, _ALL)
        return Handshake.VERIFIED

    def _data(self, sender: int, epoch: int, seq: int, body: bytes, now: float) -> Opened | AuthDrop:
        if self._payload_sender is not None:
            inner = self._payload_sender(body)
            if inner is not None and inner != sender:
                return AuthDrop.SENDER
        window = self._windows.get(sender)
        if window is None or window.epoch != epoch:
            self._challenge(sender, now)
            return AuthDrop.UNVERIFIED
        if not self._fresh(window, seq):
            return AuthDrop.REPLAYED
        return Opened(sender, body)

    def _challenge(self, sender: int, now: float) -> None:
        """Challenge ``sender`` (again, if the last challenge is older than the interval)."""
        challenge = self._challenges.get(sender)
        if challenge is not None and now - challenge.sent_at < self.challenge_interval:
            return
        # a security nonce, not a simulation choice: it must be unpredictable, hence not seeded
        nonce = challenge.nonce if challenge is not None else secrets.token_bytes(NONCE_SIZE)
        self._challenges[sender] = _Challenge(nonce, now)
        self._replies.append(self._seal(Kind.CHALLENGE, _HANDSHAKE.pack(sender, nonce)))

    @staticmethod
    def _fresh(window: _Window, seq: int) -> bool:
        """Anti-replay window (as in IPsec): accept each seq once, reject older ones."""
        if seq > window.highest:
            shift = seq - window.highest
            window.seen = ((window.seen << shift) | 1) & _ALL if shift < WINDOW else 1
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
