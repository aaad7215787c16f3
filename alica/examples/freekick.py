"""Worked example: the free-kick positioning of section 6.1, negotiated over a lossy medium.

The referee awards a free kick; the team enters the plan ``FreeKick``. One *executor* goes to the
ball, one *receiver* and two to four *blockers* take positions that a query over the plan's
constraints computes and PROViDE negotiates; further robots *cover* at home. The positions
``P_1`` (receiver) and ``P_2..P_n`` (blockers, an agent variable) satisfy (equations 6.1-6.4)::

    dist(P_n, ball) > 2 m                                     for all n        (6.1)
    not InsideArea(P_n, OpponentGoalArea)                     for all n        (6.2)
    OR_opp [dist(P_n, opp) < 1 m and InsideArea(P_n, LineOfSight(opp, ball))]  for blockers (6.3)
    dist(P_i, P_j) > 1 m                                      for blockers i != j (6.4)

and the blockers prefer places close to the ball, utility 6.6: ``sum_i maxDistance - dist(P_i,
ball)``. Once executor and receiver stand in place, they pass by a synchronised transition (the
three-way handshake of 3.1.3): the executor kicks only if the receiver is ready, and vice versa.
The task allocation prefers attackers for executor and receiver, defenders for blocking, and the
robot closest to the ball as executor.

:func:`run_freekick` plays it with ``n`` agents, each an ALICA engine with a PROViDE node on a
:class:`provide.SimNetwork` with packet loss, in virtual time.
"""

from __future__ import annotations

import itertools
import math
import random
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from cnsmt import CNSMT, And, Not, Or, Solver, sqrt, sum_
from provide import Node, NodeConfig, SimNetwork, UniformChannel

from alica import (BasicBehaviour, Behaviour, Condition, Engine, EngineConfig, EntryPoint, Library,
                   Plan, Program, Role, State, StateKind, Status, Synchronisation, Task, Transition,
                   Utility, Variable, WeightedSummand)
from alica.context import ConstraintContext, Context
from alica.provide_port import ProvidePort
from alica.queries import Negotiation, QueryResult
from alica.utility import AgentSummand

HALF_LENGTH = 9.0            # a RoboCup middle-size field, 18 m x 12 m
HALF_WIDTH = 6.0
GOAL_AREA = (HALF_LENGTH - 0.75, HALF_LENGTH, -1.75, 1.75)   # x0, x1, y0, y1 of the opponents'
MAX_DISTANCE = math.hypot(2 * HALF_LENGTH, 2 * HALF_WIDTH)     # maxDistance of equation 6.6
SIGHT_HALF_WIDTH = 0.3       # half width of the corridor LineOfSight(opp, ball)
ARRIVED = 0.15               # a robot is in place within this distance of its target
SPEED = 2.0                  # m/s
POSITIONING_RATE = 10.0      # runs per second of the positioning behaviours
NEGOTIATION = Negotiation()  # monotonic accepts, happened-after, unanimous agreement
POSITIONS = ("receiver", "block")
WORK_BUDGET = 600            # CNSMT work units per query: deterministic, about 0.2-0.3 s here


@dataclass
class Pitch:
    """The belief base all agents share (ALICA assumes a coherent mutual belief, 3.6)."""

    ball: tuple[float, float]
    opponents: list[tuple[float, float]]
    robots: dict[int, tuple[float, float]]
    free_kick: bool = False
    kicked: bool = False
    targets: dict[int, tuple[float, float]] = field(default_factory=dict)
    negotiated: dict[int, dict[str, Any]] = field(default_factory=dict)

    def move(self, agent: int, target: tuple[float, float], dt: float) -> None:
        x, y = self.robots[agent]
        d = math.hypot(target[0] - x, target[1] - y)
        step = min(d, SPEED * dt)
        if d > 0:
            self.robots[agent] = (x + (target[0] - x) * step / d, y + (target[1] - y) * step / d)
        self.targets[agent] = target

    def in_place(self, agent: int) -> bool:
        target = self.targets.get(agent)
        if target is None:
            return False
        x, y = self.robots[agent]
        return math.hypot(target[0] - x, target[1] - y) <= ARRIVED


# ---------------------------------------------------------------------------------------------
# code of the program: conditions, constraint, behaviours, summand
# ---------------------------------------------------------------------------------------------
library = Library()


@library.check
def free_kick_awarded(ctx: Context) -> bool:
    return ctx.world.free_kick


@library.check
def kicked(ctx: Context) -> bool:
    return ctx.world.kicked


@library.check
def in_place(ctx: Context) -> bool:
    return ctx.world.in_place(ctx.agent_id)


@library.check
def free_kick_done(ctx: Context) -> bool:
    return ctx.child_succeeded("FreeKick")


def _sq(t: Any) -> Any:
    return t * t


@library.constraint
def positioning(cctx: ConstraintContext) -> tuple[Any, Any]:
    """Equations 6.1-6.4 for the receiver and the blockers, and the blockers' utility 6.6."""
    pitch: Pitch = cctx.world
    bx, by = pitch.ball
    receiver = cctx.var("receiver")
    blockers = list(cctx.agent_vars("block").values())
    x0, x1, y0, y1 = GOAL_AREA
    terms = []
    for x, y in [receiver, *blockers]:
        terms.append(_sq(x - bx) + _sq(y - by) > 4.0)                          # 6.1
        terms.append(Not(And(x >= x0, x <= x1, y >= y0, y <= y1)))             # 6.2
    for x, y in blockers:                                                      # 6.3
        covers = []
        for ox, oy in pitch.opponents:
            dx, dy = bx - ox, by - oy
            length2 = dx * dx + dy * dy
            along = (x - ox) * dx + (y - oy) * dy
            across = (x - ox) * dy - (y - oy) * dx
            covers.append(And(_sq(x - ox) + _sq(y - oy) < 1.0, along >= 0.0, along <= length2,
                              _sq(across) < SIGHT_HALF_WIDTH ** 2 * length2))
        terms.append(Or(*covers))
    for (xa, ya), (xb, yb) in itertools.combinations(blockers, 2):             # 6.4
        terms.append(_sq(xa - xb) + _sq(ya - yb) > 1.0)
    utility = sum_(MAX_DISTANCE - sqrt(_sq(x - bx) + _sq(y - by)) for x, y in blockers)  # 6.6
    return And(*terms), utility


class _Positioning(BasicBehaviour):
    """Moves the robot towards a target derived from the negotiated positions (a PROViDE query
    over the plan's variables, 9.4); holds still until they are decided."""

    def run(self, ctx: Context) -> Status:
        result = ctx.provide_query("positions", POSITIONS, NEGOTIATION, work_budget=WORK_BUDGET)
        if result is not None:
            ctx.world.negotiated[ctx.agent_id] = dict(result.values)
            ctx.world.move(ctx.agent_id, self.target(ctx, result), 1.0 / POSITIONING_RATE)
        return Status.RUNNING

    def target(self, ctx: Context, result: QueryResult) -> tuple[float, float]:
        raise NotImplementedError


@library.behaviour
class MoveTo(_Positioning):
    """To the receiver's or this blocker's negotiated position."""

    def target(self, ctx: Context, result: QueryResult) -> tuple[float, float]:
        return result.value("receiver" if ctx.entry_point == "receiver" else "block")


@library.behaviour
class AlignTo(_Positioning):
    """Behind the ball, facing the negotiated pass destination."""

    def target(self, ctx: Context, result: QueryResult) -> tuple[float, float]:
        bx, by = ctx.world.ball
        rx, ry = result.value("receiver")
        d = math.hypot(rx - bx, ry - by)
        return bx - 0.5 * (rx - bx) / d, by - 0.5 * (ry - by) / d


@library.behaviour
class Kick(BasicBehaviour):
    def run(self, ctx: Context) -> Status:
        ctx.world.kicked = True
        return Status.SUCCESS


@library.behaviour
class Stay(BasicBehaviour):
    """Covers at home: nothing to decide."""


class ExecutorNearBall(AgentSummand):
    """Utility summand: ``1 - dist(executor, ball) / maxDistance`` for the executor's robot."""

    def contribution(self, agent: int, entry_point: EntryPoint, context: Context | None) -> float:
        if entry_point.name != "executor" or context is None:
            return 0.0
        pitch: Pitch = context.world
        x, y = pitch.robots[agent]
        return 1.0 - math.hypot(x - pitch.ball[0], y - pitch.ball[1]) / MAX_DISTANCE


EXECUTOR_NEAR_BALL = library.summand("executor_near_ball", ExecutorNearBall())


def free_kick_program() -> Program:
    """The program: the master plan ``Game`` with the plan ``FreeKick`` of figure 6.1 b."""
    executor, receiver, block, cover, team = (Task(n) for n in ("executor", "receiver", "block",
                                                                "cover", "team"))
    move, align, kick, stay = (Behaviour("MoveTo", MoveTo, frequency=POSITIONING_RATE),
                               Behaviour("AlignTo", AlignTo, frequency=POSITIONING_RATE),
                               Behaviour("Kick", Kick), Behaviour("Stay", Stay, frequency=1.0))
    kick_done = Condition(kicked)
    freekick = Plan(
        "FreeKick",
        states=(State("Prepare", (align,)), State("Shoot", (kick,)), State("Receive", (move,)),
                State("Catch"), State("Block", (move,)), State("Cover", (stay,)),
                State("Done", kind=StateKind.SUCCESS)),
        entry_points=(EntryPoint("executor", executor, "Prepare", 1, 1),
                      EntryPoint("receiver", receiver, "Receive", 1, 1),
                      EntryPoint("block", block, "Block", 2, 4),
                      EntryPoint("cover", cover, "Cover", 0, None)),
        transitions=(Transition("Prepare", "Shoot", Condition(in_place), "ready to pass"),
                     Transition("Receive", "Catch", Condition(in_place), "ready to receive"),
                     Transition("Shoot", "Done", kick_done), Transition("Catch", "Done", kick_done),
                     Transition("Block", "Done", kick_done), Transition("Cover", "Done", kick_done)),
        synchronisations=(Synchronisation("pass", ("ready to pass", "ready to receive")),),
        utility=Utility(0.6, (WeightedSummand(0.4, EXECUTOR_NEAR_BALL),)),
        runtime_condition=Condition(None, positioning, POSITIONS),
        variables=(Variable("receiver", -HALF_LENGTH, HALF_LENGTH, ("x", "y")),
                   Variable("block", -HALF_LENGTH, HALF_LENGTH, ("x", "y"), agent_scope="block")))
    game = Plan(
        "Game",
        states=(State("Wait"), State("Set piece", (freekick,)), State("Resume")),
        entry_points=(EntryPoint("team", team, "Wait", 1, None),),
        transitions=(Transition("Wait", "Set piece", Condition(free_kick_awarded)),
                     Transition("Set piece", "Resume", Condition(free_kick_done))))
    roles = (Role("Attacker", {"executor": 0.9, "receiver": 0.8, "block": 0.3, "cover": 0.1}),
             Role("Defender", {"executor": 0.2, "receiver": 0.3, "block": 0.9, "cover": 0.5}))
    return Program(game, roles)


# ---------------------------------------------------------------------------------------------
# running it
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FreeKickOutcome:
    """What happened: per agent its task and the positions it was told, and the checks."""

    tasks: dict[int, dict[int, str]]          # per agent, its belief of everyone's task
    positions: dict[int, dict[str, Any]]       # per agent, the negotiated values it acts on
    decided_at: dict[int, float]               # per agent, when it first had a negotiated value
    passed_at: dict[int, float]                # executor and receiver: when they took the pass
    kicked: bool
    final: dict[int, str]                      # per agent, its state of the master plan at the end
    violations: list[str]                      # problems of the decided positions (6.1-6.4)
    engine_time_s: float                       # wall time spent inside Engine.tick
    steady_tick_s: float | None                # mean tick once every agent resumed play
    ticks: int
    messages: int
    bytes: int


def make_pitch(n_agents: int, seed: int) -> Pitch:
    """Ball, five opponents and the robots in their own half, placed from ``seed``."""
    rng = random.Random(seed)
    ball = (rng.uniform(-1.0, 3.0), rng.uniform(-2.0, 2.0))
    opponents = [(ball[0] + 2.5 + rng.uniform(0.0, 3.0), rng.uniform(-4.5, 4.5)) for _ in range(5)]
    robots = {i: (rng.uniform(-8.0, -1.0), rng.uniform(-5.0, 5.0)) for i in range(1, n_agents + 1)}
    return Pitch(ball, opponents, robots)


def role_of(agent: int) -> str:
    return "Attacker" if agent <= 2 else "Defender"


def check_positions(pitch: Pitch, receiver: tuple[float, float],
                    blockers: dict[int, tuple[float, float]]) -> list[str]:
    """Independent check of equations 6.1-6.4 in plain arithmetic; the list of violations."""
    out = []
    bx, by = pitch.ball
    x0, x1, y0, y1 = GOAL_AREA
    for who, (x, y) in [("receiver", receiver), *((f"blocker {a}", p) for a, p in blockers.items())]:
        if math.hypot(x - bx, y - by) <= 2.0:
            out.append(f"6.1: {who} within 2 m of the ball")
        if x0 <= x <= x1 and y0 <= y <= y1:
            out.append(f"6.2: {who} in the goal area")
    for a, (x, y) in blockers.items():
        ok = False
        for ox, oy in pitch.opponents:
            dx, dy = bx - ox, by - oy
            t = ((x - ox) * dx + (y - oy) * dy) / (dx * dx + dy * dy)
            off = abs((x - ox) * dy - (y - oy) * dx) / math.hypot(dx, dy)
            ok |= math.hypot(x - ox, y - oy) < 1.0 and 0.0 <= t <= 1.0 and off < SIGHT_HALF_WIDTH
        if not ok:
            out.append(f"6.3: blocker {a} covers no opponent")
    for (a, p), (b, q) in itertools.combinations(sorted(blockers.items()), 2):
        if math.hypot(p[0] - q[0], p[1] - q[1]) <= 1.0:
            out.append(f"6.4: blockers {a} and {b} within 1 m")
    return out


def run_freekick(n_agents: int = 5, *, loss: float = 0.2, seed: int = 1, duration: float = 20.0,
                 award_at: float = 1.0, delay: float = 0.005,
                 solver: Callable[[int], Solver] | None = None) -> FreeKickOutcome:
    """Play the free kick with ``n_agents`` ALICA agents over a simulated medium with ``loss``.

    Every agent gets ``solver(agent)`` (by default CNSMT seeded with ``seed``, the same on all
    agents, so that equal problems give equal proposals, 6.5.6). The referee awards the kick at
    ``award_at``; the run ends at virtual time ``duration``.
    """
    import time

    if n_agents < 4:
        raise ValueError(f"a free kick needs at least 4 agents (executor, receiver, 2 blockers), got {n_agents}")
    program = free_kick_program()
    pitch = make_pitch(n_agents, seed)
    net = SimNetwork(seed=seed, channel=UniformChannel(loss=loss, delay=delay, diversity=delay / 5))
    engines: dict[int, Engine] = {}
    tasks: dict[int, dict[int, str]] = {}
    decided_at: dict[int, float] = {}
    passed_at: dict[int, float] = {}
    spent = [0.0]
    resumed: list[float] = []                  # wall time of ticks after the whole team resumed
    done: set[int] = set()
    for agent in range(1, n_agents + 1):
        node = Node(agent, NodeConfig(heartbeat_period=0.2, seed=seed))
        net.add(node)
        engine = Engine(program, agent, role_of(agent), ProvidePort(node), world=pitch,
                        config=EngineConfig(),
                        solver=CNSMT(seed=seed) if solver is None else solver(agent))
        engines[agent] = engine

        def tick(engine: Engine = engine) -> None:
            start = time.perf_counter()
            now = net.local_time(engine.agent_id)
            engine.tick(now)
            took = time.perf_counter() - start
            spent[0] += took
            if len(done) == n_agents:
                resumed.append(took)
            if engine.states().get("Game") == "Resume":
                done.add(engine.agent_id)
            a = engine.agent_id
            running = engine.node("Game/Set piece/FreeKick")
            if running is not None and running.state is not None:
                tasks[a] = dict(sorted(running.entry_of.items()))
                ep = running.entry_point.name if running.entry_point else None
                if (a not in passed_at and ep in ("executor", "receiver")
                        and running.state.name not in ("Prepare", "Receive")):
                    passed_at[a] = now
            if a not in decided_at and a in pitch.negotiated:
                decided_at[a] = now

        net.every(0.1, tick, start=0.0)
    net.at(award_at, lambda: setattr(pitch, "free_kick", True))
    net.run_until(duration)
    violations = []
    for agent, values in sorted(pitch.negotiated.items()):
        violations += [f"agent {agent}: {v}" for v in
                       check_positions(pitch, values["receiver"], values["block"])]
    counters = net.counters.values()
    final = {a: e.states().get("Game", "") for a, e in engines.items()}
    return FreeKickOutcome(tasks, dict(pitch.negotiated), decided_at, passed_at, pitch.kicked, final,
                           violations, spent[0], sum(resumed) / len(resumed) if resumed else None,
                           sum(e.stats.ticks for e in engines.values()),
                           sum(c.messages for c in counters), sum(c.bytes for c in counters))
