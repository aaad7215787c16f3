"""The wire format: versioned msgpack arrays, every field validated on decode (8.3, 8.7).

A packet is ``[version, type, sender, incarnation, ...fields]``. ``incarnation`` names the run of
the sender that sent it (a restarted agent has a new, normally higher one), so a receiver sees a
restart in the new run's packets (docs/provide.md, "Agents that restart"). Decoding never raises
into the protocol: a packet that is oversized, not msgpack, truncated, of another version, of an
unknown type, or has any field of the wrong type or range yields a :class:`Dropped` with the
reason, which the node counts. Message identifiers follow 8.3: ``lamport << id_bits | sender``, unique per transmission;
they fit the wire's integers (at most ``MAX_INT``), so a logical time is at most
:attr:`Codec.max_lamport`. Values (of proposals and write requests) nest at most ``max_depth``
lists and maps deep and encode in at most :attr:`Codec.max_value` bytes, so that any message a
node builds from what it received fits a packet again; error details never ``repr`` a whole
value (see docs/provide.md, "Limits"). Times and durations travel as whole microseconds (version
4): five bytes for the first 71 minutes of a clock where a 64-bit float takes nine, and a node
rounds its own proposals' times the same way (:func:`quantised`), so its copy and its peers'
copies order alike.
"""

from __future__ import annotations

import reprlib
from dataclasses import dataclass, replace
from enum import Enum, IntEnum
from typing import Any

import msgpack

from .methods import Acceptance, Distribution
from .names import check_name
from .proposal import EMPTY, Proposal, shape

VERSION = 4
MAX_INT = 2**63 - 1
#: Bytes of a packet that are not the value, at most: header, identifiers, a name of 255
#: four-byte characters, the proposal's other fields (an agent list that does not fit is left out).
VALUE_OVERHEAD = 1200
#: Times and durations travel in whole microseconds.
PER_SECOND = 1_000_000
#: The largest time (seconds, either sign) that fits the wire's integers.
MAX_TIME = MAX_INT / PER_SECOND
_INT = {int}


class MsgType(IntEnum):
    HEARTBEAT = 1
    COMMAND = 2
    ACK = 3
    SHORT_ACK = 4
    READ = 5
    WRITE = 6
    RESPONSE = 7
    BYE = 8


_DISTRIBUTIONS = tuple(Distribution)
_ACCEPTANCES = tuple(Acceptance)


class DropReason(Enum):
    OVERSIZED = "oversized"
    MALFORMED = "malformed"
    TRUNCATED = "truncated"
    VERSION = "version"
    UNKNOWN_TYPE = "unknown-type"
    INVALID_FIELD = "invalid-field"
    TOO_DEEP = "too-deep"                 # a value nests deeper than max_depth
    # dropped by the node's limits (docs/provide.md, "Limits"), not by the codec
    LAMPORT_JUMP = "lamport-jump"         # a logical time too far ahead, not confirmed
    LAMPORT_RANGE = "lamport-range"       # a logical time past half the identifier range
    PERIOD = "period"                     # a heartbeat period above max_peer_period
    PEERS = "peers"                       # a new sender while max_peers others are known


@dataclass(frozen=True, slots=True)
class Heartbeat:
    """Presence, clock data, and echoes: peer ``echo_peers[i]``'s heartbeat number
    ``echo_seqs[i]`` was held ``echo_hold[i]`` seconds before this one went out.

    An echo names the heartbeat by its number, not its send time, and the hold travels in whole
    microseconds: three bytes each where two 64-bit floats took eighteen. The clock data is the
    sender's synchronised time alone: a receiver corrects its clock from that (7.3.6), and the
    sender's local reading, which versions up to 3 carried too, was read by no receiver."""

    sender: int
    seq: int
    period: float
    sync_time: float
    echo_peers: tuple[int, ...] = ()
    echo_seqs: tuple[int, ...] = ()
    echo_hold: tuple[float, ...] = ()
    incarnation: int = 1

    def echo_for(self, agent: int) -> tuple[int, float] | None:
        """(heartbeat number, hold) of the echo addressed to ``agent``, if any."""
        try:
            i = self.echo_peers.index(agent)
        except ValueError:
            return None
        return self.echo_seqs[i], self.echo_hold[i]


@dataclass(frozen=True, slots=True)
class Command:
    """A proposal distribution; ``awaiting`` names who must acknowledge (empty: everyone)."""

    sender: int
    msg_id: int
    name: str
    proposal: Proposal
    awaiting: tuple[int, ...]
    update: bool
    incarnation: int = 1


@dataclass(frozen=True, slots=True)
class Ack:
    """Acknowledges command ``acked_id`` of ``origin`` and carries the sender's own proposal.

    ``confirm`` asks the receivers listed in ``awaiting`` (empty: all) for short
    acknowledgements, the third step of monotonic accepts.
    """

    sender: int
    msg_id: int
    name: str
    origin: int
    acked_id: int
    proposal: Proposal | None
    awaiting: tuple[int, ...]
    confirm: bool
    incarnation: int = 1


@dataclass(frozen=True, slots=True)
class ShortAck:
    """Confirms the arrival of acknowledgement ``acked_id`` sent by ``acker`` (level 3)."""

    sender: int
    acker: int
    acked_id: int
    incarnation: int = 1


@dataclass(frozen=True, slots=True)
class Read:
    sender: int
    msg_id: int
    request: int
    name: str
    incarnation: int = 1


@dataclass(frozen=True, slots=True)
class Write:
    sender: int
    msg_id: int
    request: int
    name: str
    value: Any
    validity: float | None
    incarnation: int = 1


@dataclass(frozen=True, slots=True)
class Response:
    """Answer to a read or write request, with the responder's resulting proposal."""

    sender: int
    msg_id: int
    request: int
    name: str
    proposal: Proposal | None
    incarnation: int = 1


@dataclass(frozen=True, slots=True)
class Bye:
    """Announced disengagement (7.5.3); with ``withdraw`` the sender's proposals are void."""

    sender: int
    withdraw: bool = False
    incarnation: int = 1


Message = Heartbeat | Command | Ack | ShortAck | Read | Write | Response | Bye


@dataclass(frozen=True, slots=True)
class Dropped:
    reason: DropReason
    detail: str


class _Invalid(Exception):
    """A field failed validation; caught inside :meth:`Codec.decode` only."""

    def __init__(self, detail: str, reason: DropReason = DropReason.INVALID_FIELD) -> None:
        super().__init__(detail)
        self.reason = reason


_BRIEF = reprlib.Repr()
_BRIEF.maxlevel = 2
_BRIEF.maxlist = _BRIEF.maxdict = 4
_BRIEF.maxstring = _BRIEF.maxother = _BRIEF.maxlong = 30


def _brief(value: Any) -> str:
    """A short repr for error details: bounded in depth and length, whatever the value."""
    return _BRIEF.repr(value)


def _int(value: Any, lo: int = 0, hi: int = MAX_INT) -> int:
    if type(value) is not int or not lo <= value <= hi:
        raise _Invalid(f"expected an integer in [{lo}, {hi}], got {_brief(value)}")
    return value


def microseconds(seconds: float) -> int:
    """``seconds`` in whole microseconds, as it travels; a time not within :data:`MAX_TIME` (or
    not a number) raises ``ValueError``."""
    if not -MAX_TIME < seconds < MAX_TIME:
        raise ValueError(f"time {seconds} s is beyond the wire's range of +-{MAX_TIME:.3g} s")
    return round(seconds * PER_SECOND)


def quantised(seconds: float) -> float:
    """``seconds`` as it reads back from the wire."""
    return microseconds(seconds) / PER_SECOND


def _time(value: Any) -> float:
    if type(value) is not int or not -MAX_INT <= value <= MAX_INT:
        raise _Invalid(f"expected a time in whole microseconds, got {_brief(value)}")
    return value / PER_SECOND


def _nonnegative(value: Any) -> float:
    result = _time(value)
    if result < 0.0:
        raise _Invalid(f"expected a non-negative duration, got {result}")
    return result


def _optional_time(value: Any) -> float | None:
    return None if value is None else _time(value)


def _optional_microseconds(seconds: float | None) -> int | None:
    return None if seconds is None else microseconds(seconds)


def _list(value: Any, length: int | None = None) -> list[Any]:
    if type(value) is not list or (length is not None and len(value) != length):
        raise _Invalid(f"expected a list{'' if length is None else f' of {length}'}, got {_brief(value)}")
    return value


def _name(value: Any) -> str:
    try:
        return check_name(value)
    except ValueError as error:
        raise _Invalid(str(error)) from None


def _bool(value: Any) -> bool:
    if type(value) is not bool:
        raise _Invalid(f"expected a boolean, got {_brief(value)}")
    return value


class Codec:
    """Encodes and validates messages for one team's identifier layout and packet size limit."""

    def __init__(self, id_bits: int = 16, max_packet: int = 65507, max_list: int = 1024,
                 max_depth: int = 32) -> None:
        self.id_bits = id_bits
        self.max_id = (1 << id_bits) - 1
        #: The largest logical time a message identifier can carry.
        self.max_lamport = MAX_INT >> id_bits
        self.max_packet = max_packet
        #: The largest encoded value: any message carrying it fits ``max_packet``.
        self.max_value = max_packet - VALUE_OVERHEAD
        self.max_list = max_list
        self.max_depth = max_depth
        self.max_names = 4096
        self._names: set[str] = set()
        self._cache: dict[bytes, Message | Dropped | None] | None = None

    def message_id(self, lamport: int, sender: int) -> int:
        return (lamport << self.id_bits) | sender

    def lamport_of(self, msg_id: int) -> int:
        return msg_id >> self.id_bits

    # -- encoding ---------------------------------------------------------------------------

    @staticmethod
    def _proposal(p: Proposal | None) -> list[Any] | None:
        if p is None:
            return None
        empty = p.value is EMPTY
        return [p.lamport, empty, None if empty else p.value, microseconds(p.decision_time),
                _optional_microseconds(p.validity), int(p.distribution), int(p.acceptance)]

    def encode(self, m: Message) -> bytes:
        if isinstance(m, Heartbeat):
            body: list[Any] = [m.seq, microseconds(m.period), microseconds(m.sync_time),
                               list(m.echo_peers), list(m.echo_seqs),
                               [microseconds(x) for x in m.echo_hold]]
            kind = MsgType.HEARTBEAT
        elif isinstance(m, Command):
            body = [m.msg_id, m.name, self._proposal(m.proposal), list(m.awaiting), m.update]
            kind = MsgType.COMMAND
        elif isinstance(m, Ack):
            body = [m.msg_id, m.name, m.origin, m.acked_id, self._proposal(m.proposal),
                    list(m.awaiting), m.confirm]
            kind = MsgType.ACK
        elif isinstance(m, ShortAck):
            body = [m.acker, m.acked_id]
            kind = MsgType.SHORT_ACK
        elif isinstance(m, Read):
            body = [m.msg_id, m.request, m.name]
            kind = MsgType.READ
        elif isinstance(m, Write):
            empty = m.value is EMPTY
            body = [m.msg_id, m.request, m.name, empty, None if empty else m.value,
                    _optional_microseconds(m.validity)]
            kind = MsgType.WRITE
        elif isinstance(m, Response):
            body = [m.msg_id, m.request, m.name, self._proposal(m.proposal)]
            kind = MsgType.RESPONSE
        elif isinstance(m, Bye):
            body = [m.withdraw]
            kind = MsgType.BYE
        else:
            raise TypeError(f"not a PROViDE message: {m!r}")
        data = msgpack.packb([VERSION, int(kind), m.sender, m.incarnation, *body], use_bin_type=True)
        if len(data) > self.max_packet and isinstance(m, Command | Ack) and m.awaiting:
            # a list of the agents awaited that does not fit is left out: an empty list asks
            # every receiver to answer, which costs answers but guarantees the same
            return self.encode(replace(m, awaiting=()))
        if len(data) > self.max_packet:
            raise ValueError(f"{kind.name.lower()} for sender {m.sender} is {len(data)} bytes, "
                             f"over the packet limit of {self.max_packet}")
        return data

    # -- decoding ---------------------------------------------------------------------------

    def share_decoded(self, cache: dict[bytes, Message | Dropped | None]) -> None:
        """Share decoding results with other codecs of the same layout.

        A simulated broadcast hands the same datagram to every receiver; decoding and validating
        it once is exact, because decoding is a pure function of the bytes. The medium enters
        each packet it sends (as None) and removes it when its last copy has arrived, so the
        cache holds decodings of the packets in flight and of nothing else; packets it does not
        hold are decoded alone. Decoded values are shared between receivers, so applications
        must treat proposal values as immutable (they are replicas).
        """
        self._cache = cache

    def decode(self, data: bytes) -> Message | Dropped:
        """Decode and validate one packet; never raises."""
        cache = self._cache
        if cache is None or data not in cache:
            return self._decode_packet(data)
        result = cache[data]
        if result is None:
            result = cache[data] = self._decode_packet(data)
        return result

    def _decode_packet(self, data: bytes) -> Message | Dropped:
        if len(data) > self.max_packet:
            return Dropped(DropReason.OVERSIZED, f"{len(data)} bytes")
        try:
            raw = msgpack.unpackb(data, raw=False, strict_map_key=False, use_list=True)
        except msgpack.ExtraData:
            return Dropped(DropReason.MALFORMED, "trailing bytes after the packet")
        except (ValueError, TypeError) as error:
            text = str(error)
            if "incomplete" in text or "exceeds max" in text:
                return Dropped(DropReason.TRUNCATED, text)
            return Dropped(DropReason.MALFORMED, text or type(error).__name__)
        if type(raw) is not list or len(raw) < 3:
            return Dropped(DropReason.MALFORMED, "not a message array")
        if raw[0] != VERSION or type(raw[0]) is not int:
            return Dropped(DropReason.VERSION, f"version {_brief(raw[0])}")
        try:
            kind = MsgType(raw[1]) if type(raw[1]) is int else None
        except ValueError:
            kind = None
        if kind is None:
            return Dropped(DropReason.UNKNOWN_TYPE, f"type {_brief(raw[1])}")
        try:
            return self._decode(kind, raw, len(data) > self.max_value)
        except _Invalid as error:
            return Dropped(error.reason, f"{kind.name.lower()}: {error}")

    def _sender(self, value: Any) -> int:
        return _int(value, 1, self.max_id)

    def _msg_id(self, value: Any, sender: int) -> int:
        msg_id = _int(value)
        if msg_id & self.max_id != sender:
            raise _Invalid(f"message id {msg_id} does not carry sender {sender}")
        return msg_id

    def _agents(self, value: Any) -> tuple[int, ...]:
        """A list of agent ids, checked with C-level passes (heartbeats list every peer)."""
        items = _list(value)
        if not items:
            return ()
        if (len(items) > self.max_list or set(map(type, items)) != _INT
                or min(items) < 1 or max(items) > self.max_id):
            raise _Invalid(f"bad agent list {_brief(items)}")
        return tuple(items)

    def _counts(self, value: Any, length: int) -> tuple[int, ...]:
        """A list of ``length`` integers in [0, MAX_INT], checked with C-level passes."""
        items = _list(value, length)
        if not items:
            return ()
        if set(map(type, items)) != _INT or min(items) < 0 or max(items) > MAX_INT:
            raise _Invalid(f"bad count list {_brief(items)}")
        return tuple(items)

    def _value(self, value: Any, big: bool) -> Any:
        """A value bounded in nesting and (for packets that could hold more) in encoded size."""
        if (type(value) is list or type(value) is dict) and shape(value, self.max_depth) is None:
            raise _Invalid(f"value nested deeper than {self.max_depth}", DropReason.TOO_DEEP)
        if big and len(msgpack.packb(value, use_bin_type=True)) > self.max_value:
            raise _Invalid(f"value over {self.max_value} bytes", DropReason.OVERSIZED)
        return value

    def _decode_proposal(self, value: Any, agent: int, big: bool) -> Proposal | None:
        if value is None:
            return None
        f = _list(value, 7)
        lamport = _int(f[0], 0, self.max_lamport)
        empty = _bool(f[1])
        distribution = _DISTRIBUTIONS[_int(f[5], 0, len(_DISTRIBUTIONS) - 1)]
        acceptance = _ACCEPTANCES[_int(f[6], 0, len(_ACCEPTANCES) - 1)]
        return Proposal(agent, EMPTY if empty else self._value(f[2], big), lamport, _time(f[3]),
                        _optional_time(f[4]), distribution, acceptance)

    def _name(self, value: Any) -> str:
        """Validate a variable name, remembering valid ones: names repeat in every message."""
        if type(value) is str and value in self._names:
            return value  # type: ignore[no-any-return]
        name = _name(value)
        if len(self._names) < self.max_names:
            self._names.add(name)
        return name

    def _decode(self, kind: MsgType, raw: list[Any], big: bool) -> Message:
        sender = self._sender(raw[2])
        if len(raw) < 4:
            raise _Invalid("no incarnation")
        inc = _int(raw[3], 1)
        f = raw[4:]
        if kind is MsgType.HEARTBEAT:
            _list(f, 6)
            period = _nonnegative(f[1])
            if period == 0.0:
                raise _Invalid("heartbeat period is zero")
            peers = self._agents(f[3])
            return Heartbeat(sender, _int(f[0]), period, _time(f[2]), peers,
                             self._counts(f[4], len(peers)),
                             tuple(x / PER_SECOND for x in self._counts(f[5], len(peers))), inc)
        if kind is MsgType.COMMAND:
            _list(f, 5)
            proposal = self._decode_proposal(f[2], sender, big)
            if proposal is None:
                raise _Invalid("command without a proposal")
            return Command(sender, self._msg_id(f[0], sender), self._name(f[1]), proposal,
                           self._agents(f[3]), _bool(f[4]), inc)
        if kind is MsgType.ACK:
            _list(f, 7)
            origin = self._sender(f[2])
            return Ack(sender, self._msg_id(f[0], sender), self._name(f[1]), origin,
                       self._msg_id(f[3], origin), self._decode_proposal(f[4], sender, big),
                       self._agents(f[5]), _bool(f[6]), inc)
        if kind is MsgType.SHORT_ACK:
            _list(f, 2)
            acker = self._sender(f[0])
            return ShortAck(sender, acker, self._msg_id(f[1], acker), inc)
        if kind is MsgType.READ:
            _list(f, 3)
            return Read(sender, self._msg_id(f[0], sender), _int(f[1]), self._name(f[2]), inc)
        if kind is MsgType.WRITE:
            _list(f, 6)
            empty = _bool(f[3])
            return Write(sender, self._msg_id(f[0], sender), _int(f[1]), self._name(f[2]),
                         EMPTY if empty else self._value(f[4], big), _optional_time(f[5]), inc)
        if kind is MsgType.RESPONSE:
            _list(f, 4)
            return Response(sender, self._msg_id(f[0], sender), _int(f[1]), self._name(f[2]),
                            self._decode_proposal(f[3], sender, big), inc)
        _list(f, 1)
        return Bye(sender, _bool(f[0]), inc)
