"""``provide-mutex``: crossing rights as PROViDE mutexes, one per conflict area (12.2).

Every conflict area of a junction is a mutex variable ``/junction/<id>/area/<area>``. A vehicle
that has listened to the zone long enough, is within ``request_m`` of its stop line and whose
leader on the lane has passed its own stop line requests the mutexes of every area its link
passes, one after the other in the canonical order (sorted area ids): so no two vehicles wait
for each other's locks in a cycle, and no follower holds a lock its leader still needs. It crosses only while it holds all of
them; until then it keeps its stopping distance to the line. It releases each area once its rear
has left it, and withdraws everything when it leaves the zone. Claims carry a lease (the mutex's
validity time) against vanished holders, renewed while they are held.

Variants, by the ``variant`` parameter (12.2): ``strict`` negotiates with monotonic accepts and
unanimous agreement; ``weak`` with monotonic updates and weak agreement (quicker; agents out of
range are not asked). Both order claims first-come first-served and never displace a holder
(:mod:`provide.prototypes.mutex`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from alica.context import ConstraintContext, Context
from provide.prototypes.mutex import MUTEX_METHODS, MUTEX_ORDER, Mutex, MutexVariant
from traffic.controllers.base import ControlContext
from traffic.controllers.negotiated import NegotiatedController
from traffic.crossing import VehicleBeliefs
from traffic.geometry import ConflictSpan
from traffic.occupancy import EntryPlan, commanded_speed
from traffic.scenario import non_negative_problems, positive_problems, probability_problems

__all__ = ["ProvideMutex"]

#: How much longer than the estimate from its state a crossing may take (a slow vehicle ahead):
#: the mutexes a vehicle crosses on must stand that much longer.
CLEAR_MARGIN_S = 2.0
#: The slowest speed the estimate assumes a vehicle drives on at.
CRAWL_SPEED = 2.0


@dataclass
class _Claims:
    """One vehicle's mutexes at one junction, in the canonical order of its link's areas."""

    link: str
    spans: tuple[ConflictSpan, ...]
    mutexes: list[Mutex]
    released: set[str] = field(default_factory=set)
    renewed: dict[str, float] = field(default_factory=dict)
    seized: set[str] = field(default_factory=set)
    """Areas whose mutex the vehicle seized, its radio failing (:meth:`provide.prototypes.Mutex.seize`)."""


class MutexStrategy:
    """The crossing strategy of ``provide-mutex`` (see the module docstring)."""

    def __init__(self, params: ProvideMutex.Params, context: ControlContext) -> None:
        self.params = params
        self.context = context
        self.variant = MutexVariant(params.variant)

    # ------------------------------------------------------------------ lifecycle

    def joined(self, b: VehicleBeliefs) -> None:
        """Declare every area mutex of the junction: a vehicle supports (adopts) claims on areas
        it does not need too, or unanimity among the vehicles in range could never form."""
        b.memory["joined"] = b.local_now
        distribution, decision = MUTEX_METHODS[self.variant]
        for area in self.context.geometry.junctions[b.junction].areas:
            b.node.declare(self._variable(b.junction, area.id), distribution, MUTEX_ORDER, decision)

    def left(self, b: VehicleBeliefs) -> None:
        claims: _Claims | None = b.memory.pop("claims", None)
        if claims is not None:
            for mutex in claims.mutexes:
                mutex.release(b.local_now)

    # ------------------------------------------------------------------ phases

    def approach(self, b: VehicleBeliefs) -> None:
        b.speed_wish = None
        self._claims(b)                                # settle while approaching

    def envelope(self, b: VehicleBeliefs) -> float | None:
        """Without every mutex of its link, keep the stopping distance to the line."""
        return None if b.has_right or b.approach.inside else self._stopping(b)

    def ready(self, b: VehicleBeliefs) -> bool:
        a = b.approach
        return (a.link is not None and not a.inside and a.distance <= self.params.request_m
                and b.local_now - b.memory["joined"] >= self.params.listen_s and self._leader_gone(b))

    @staticmethod
    def _leader_gone(b: VehicleBeliefs) -> bool:
        """First come, first served along a lane: the vehicle ahead (seen by the vehicle's own
        sensors) has passed its stop line. Otherwise a follower could hold an area its leader
        still needs while it waits behind that leader: a deadlock the canonical order of the
        mutexes alone does not prevent."""
        return b.leader is None or b.leader.inside

    def negotiate(self, b: VehicleBeliefs, ctx: Context) -> None:
        claims = self._claims(b)
        if claims is None:
            return
        now = b.local_now
        if not self._leader_gone(b):                   # someone pulled in ahead: back off
            self._back_off(claims, now)
            return
        failing = self._radio_failing(b)
        link = self.context.geometry.links[claims.link]
        everyone = failing or bool(claims.seized)     # a seized mutex rests on the sensors alone
        if b.objection(link, lambda: self._clearance(b, claims), everyone=everyone) is not None:
            self._back_off(claims, now)                # hold nothing while it must wait anyway:
            self.context.recorder.yielded_to_unheard(b.vehicle, b.junction)
            return                                     # the vehicle it waits for may need it
        for span, mutex in zip(claims.spans, claims.mutexes):
            if span.area in claims.released:
                continue
            held = mutex.request(now, self.params.lease_s)
            if not held and failing and mutex.seize(now):
                held = True
                claims.seized.add(span.area)
            if not held:
                break                                  # canonical order: one at a time
            self._renew(claims, span.area, mutex, now)
        else:
            if not self._secure(b, claims):
                return
            agreed = not claims.seized
            b.take_right(agreed)
            if not agreed:
                self.context.recorder.fell_back(b.vehicle, b.junction)

    @staticmethod
    def _back_off(claims: _Claims, now: float) -> None:
        """Give back every mutex not yet released (held or asked for): ask again later."""
        for span, mutex in zip(claims.spans, claims.mutexes):
            if span.area not in claims.released:
                mutex.release(now)
        claims.seized.clear()

    def _radio_failing(self, b: VehicleBeliefs) -> bool:
        """Whether the vehicle may seize its mutexes: it has asked for ``fallback_s`` and its
        PROViDE loss estimate (eq. 7.24) to the vehicles it hears averages ``fallback_loss`` or
        more, so agreement among them is not to be expected. Its sensors then stand in for the
        agreement of every vehicle it sees, heard or not (:mod:`traffic.perception`)."""
        now = b.local_now
        if now - b.memory.setdefault("asked", now) < self.params.fallback_s:
            return False
        peers = b.node.team(now) - {b.node.id}
        if not peers:
            return False                               # alone, it is granted without seizing
        return sum(b.node.link(p).loss for p in peers) / len(peers) >= self.params.fallback_loss

    def cross(self, b: VehicleBeliefs, ctx: Context) -> None:
        claims: _Claims = b.memory["claims"]
        now = b.local_now
        a = b.approach
        rear = a.position - b.kinematics.length
        for span, mutex in zip(claims.spans, claims.mutexes):
            if span.area in claims.released:
                continue
            if rear > span.exit:
                mutex.release(now)
                claims.released.add(span.area)
            elif mutex.held(now):
                self._renew(claims, span.area, mutex, now)
            elif not a.inside:
                b.has_right = False                    # lost before the line: ask again
        if b.has_right and not a.inside and not self._secure(b, claims):
            b.has_right = False                        # would not last the crossing: wait

    def cleared(self, b: VehicleBeliefs) -> bool:
        claims: _Claims | None = b.memory.get("claims")
        return claims is not None and len(claims.released) == len(claims.spans)

    def violates(self, b: VehicleBeliefs) -> bool:
        """The front is in a conflict area whose mutex the vehicle does not hold."""
        claims: _Claims | None = b.memory.get("claims")
        a = b.approach
        spans = claims.spans if claims is not None else (
            self.context.geometry.spans(a.link.id) if a.link is not None else ())
        front, rear = a.position, a.position - b.kinematics.length
        for k, span in enumerate(spans):
            if front >= span.enter and rear <= span.exit:
                if claims is None or span.area in claims.released or not claims.mutexes[k].held(b.local_now):
                    return True
        return False

    def right_link(self, b: VehicleBeliefs) -> str | None:
        claims: _Claims | None = b.memory.get("claims")
        return None if claims is None else claims.link

    def clearance(self, b: VehicleBeliefs) -> dict[str, float]:
        claims: _Claims | None = b.memory.get("claims")
        return {} if claims is None else self._clearance(b, claims)

    def _clearance(self, b: VehicleBeliefs, claims: _Claims) -> dict[str, float]:
        """Per area not yet released, seconds from now until the vehicle has left it, driving on
        from its state (plus ``CLEAR_MARGIN_S``, as its holds must last)."""
        plan = self._onward(b, claims)
        a, length = b.approach, b.kinematics.length
        return {span.area: plan.time_at(max(a.distance + span.exit + length, 0.0)) + CLEAR_MARGIN_S
                for span in claims.spans if span.area not in claims.released}

    def give_up(self, b: VehicleBeliefs) -> None:
        """Keep the mutexes (the vehicle it yields to cannot hear of them, so they block nobody it
        waits for) and wait at the line until nothing objects."""
        b.has_right = False

    def constraint(self, cctx: ConstraintContext) -> bool:
        return True                                    # no solver query for mutexes

    # ------------------------------------------------------------------ helpers

    def _claims(self, b: VehicleBeliefs) -> _Claims | None:
        link = b.approach.link
        claims: _Claims | None = b.memory.get("claims")
        if link is None:
            return claims
        if claims is not None and claims.link != link.id:
            if claims.released or b.has_right:
                return claims                          # committed to the old link's path
            self.left(b)                               # changed lanes before asking was done
            claims = None
        if claims is None:
            spans = tuple(sorted(self.context.geometry.spans(link.id), key=lambda s: s.area))
            mutexes = [Mutex(b.node, self._variable(b.junction, span.area), self.variant,
                             lease=self.params.lease_s, now=b.local_now) for span in spans]
            claims = b.memory["claims"] = _Claims(link.id, spans, mutexes)
        return claims

    @staticmethod
    def _variable(junction: str, area: str) -> str:
        return f"/junction/{junction}/area/{area}"

    def _renew(self, claims: _Claims, area: str, mutex: Mutex, now: float, every: float | None = None) -> None:
        """Renew a held claim every half lease (or every ``every`` seconds)."""
        last = claims.renewed.setdefault(area, now)
        if now - last >= (self.params.lease_s / 2.0 if every is None else every):
            mutex.renew(now)
            claims.renewed[area] = now

    def _secure(self, b: VehicleBeliefs, claims: _Claims) -> bool:
        """Whether every held mutex stands, on the copies known now, until the vehicle is through
        its areas (driving on from its state, plus ``CLEAR_MARGIN_S``). A holding rests on its
        supporters' copies, and a supporter that left the zone without its goodbye arriving
        ends it when its copy expires: better to wait at the line for that than to lose the right
        inside. Renews the claims that fall short (at most once a second)."""
        a = b.approach
        far = max(span.exit for span in claims.spans) + b.kinematics.length
        needed = b.sync_now + self._onward(b, claims).time_at(max(a.distance + far, 0.0)) + CLEAR_MARGIN_S
        now = b.local_now
        secure = True
        for span, mutex in zip(claims.spans, claims.mutexes):
            if span.area in claims.released:
                continue
            until = mutex.secure_until(now)
            if until < needed:
                secure = False
                if until > -math.inf:                  # held, but not for long enough
                    self._renew(claims, span.area, mutex, now, every=1.0)
        return secure

    def _onward(self, b: VehicleBeliefs, claims: _Claims) -> EntryPlan:
        """The vehicle driving on from where it is now (time 0, arc length 0), at least at
        ``CRAWL_SPEED``, accelerating to its speed on the link."""
        speed = max(b.approach.speed, CRAWL_SPEED)
        link = self.context.geometry.links[claims.link]
        return EntryPlan(claims.link, 0.0, speed, max(speed, b.kinematics.limit(link.speed_limit)),
                         b.kinematics.accel)

    def _stopping(self, b: VehicleBeliefs) -> float | None:
        a = b.approach
        lane = a.link.from_lane if a.inside and a.link else a.lane
        lane_speed = b.kinematics.limit(self.context.geometry.lane_speeds[lane])
        return commanded_speed(b.sim_now, a.distance, None, b.kinematics, lane_speed,
                               self.context.step_length, self.params.stop_margin_m)


class ProvideMutex(NegotiatedController):
    """Crossing rights as PROViDE mutexes per conflict area, acquired in canonical order."""

    @dataclass(frozen=True)
    class Params(NegotiatedController.Params):
        variant: str = "strict"
        """``strict`` (monotonic accepts, unanimous) or ``weak`` (monotonic updates, weak agreement)."""
        request_m: float = 60.0
        """Distance to the stop line from which the vehicle requests its mutexes."""
        listen_s: float = 1.0
        """Time in the zone before the first request, to hear the vehicles already there."""
        lease_s: float = 15.0
        """Validity of a claim: how long a vanished holder (one whose goodbye was lost) can block
        an area; held claims are renewed every half lease, each renewal a monotonic-accepts
        round, so a longer lease costs fewer messages."""
        stop_margin_m: float = 1.0
        fallback_s: float = 3.0
        """How long a vehicle asks before it may seize its mutexes when its radio fails."""
        fallback_loss: float = 0.8
        """The mean estimated loss to the vehicles it hears from which its radio counts as failing:
        a monotonic-accepts round to n vehicles then succeeds with probability below
        ``0.2 ** (2 n)`` per try."""
        team_per_lane: int = 1
        """Only the vehicle at the head of a lane requests (its leader must have passed the
        line), so followers in the team would only acknowledge: they join as their leader
        crosses."""

        def problems(self) -> dict[str, str]:
            out = super().problems() | positive_problems(self, "request_m", "lease_s") | non_negative_problems(
                self, "listen_s", "stop_margin_m", "fallback_s") | probability_problems(self, "fallback_loss")
            if self.variant not in ("strict", "weak"):
                out["variant"] = f"must be 'strict' or 'weak', got {self.variant!r}"
            return out

    def make_strategy(self) -> MutexStrategy:
        return MutexStrategy(self.params, self.context)
