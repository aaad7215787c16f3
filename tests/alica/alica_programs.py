"""Small ALICA programs used by several engine tests."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from alica import (AssignmentView, BasicBehaviour, Behaviour, Condition, EntryPoint, Library, Plan,
                   PlanType, Program, Role, State, StateKind, Status, Synchronisation, Task,
                   Transition, Utility, WeightedSummand)


@dataclass
class World:
    """A belief base the tests steer: flags read by conditions, scripted behaviour outcomes."""

    flags: dict[str, bool] = field(default_factory=dict)
    outcomes: dict[str, list[Status]] = field(default_factory=dict)
    log: list[tuple[str, str]] = field(default_factory=list)

    def flag(self, name: str) -> bool:
        return self.flags.get(name, False)


@dataclass
class BeliefWorld(World):
    """A world in which the agent believes agent ``best`` best placed for a task."""

    best: int = 0


@dataclass(frozen=True)
class BelievedBest:
    """A summand: 1 if the first agent of ``task`` is the one this agent believes best placed
    (its world's ``best``), else 0. Agents that believe differently allocate differently: the
    conflicts authority resolves (3.6.2)."""

    task: str

    def evaluate(self, view: AssignmentView) -> float:
        agents = view.agents_of(self.task)
        return 1.0 if not agents or agents[0] == view.context.world.best else 0.0


class Scripted(BasicBehaviour):
    """Reports the next scripted outcome for its behaviour name on each run (RUNNING when none)."""

    name = "Scripted"

    def initialise(self, ctx) -> None:
        ctx.world.log.append(("init", ctx.node.element.name))

    def run(self, ctx) -> Status:
        ctx.world.log.append(("run", ctx.node.element.name))
        script = ctx.world.outcomes.get(ctx.node.element.name)
        return script.pop(0) if script else Status.RUNNING

    def terminate(self, ctx) -> None:
        ctx.world.log.append(("terminate", ctx.node.element.name))


def flag(name: str) -> Condition:
    def check(ctx) -> bool:
        return ctx.world.flag(name)
    check.__name__ = f"flag_{name}"
    return Condition(check)


def child_done(ctx) -> bool:
    return ctx.child_succeeded()


def soccer_program(validity: float | None = None, summands=()) -> tuple[Program, Library]:
    """Attack (1..1) and defend (1..n) under a master plan; roles prefer one task each.

    ``validity`` is the attack task's estimated execution time (persistent states, 9.5);
    ``summands`` are extra ``(weight, summand)`` pairs of Play's utility."""
    lib = Library()
    lib.behaviour(Scripted)
    lib.check(child_done)
    attack, defend, team = Task("attack"), Task("defend"), Task("team")
    go = Behaviour("Go", Scripted, frequency=5.0)
    hold = Behaviour("Hold", Scripted)
    play = Plan(
        "Play",
        states=(State("Attack", (go,)), State("Scored", kind=StateKind.SUCCESS), State("Defend", (hold,))),
        entry_points=(EntryPoint("attack", attack, "Attack", 1, 1, validity=validity),
                      EntryPoint("defend", defend, "Defend", 1, None)),
        transitions=(Transition("Attack", "Scored", Condition(child_done)),),
        utility=Utility(1.0 - sum(w for w, _ in summands),
                        tuple(WeightedSummand(w, f) for w, f in summands)))
    match = Plan("Match", states=(State("Playing", (play,)),),
                 entry_points=(EntryPoint("team", team, "Playing", 1, None),))
    roles = (Role("Striker", {"attack": 0.9, "defend": 0.1}),
             Role("Defender", {"attack": 0.2, "defend": 0.8}))
    return Program(match, roles), lib


def lift_program(lib: Library | None = None, right: int = 1, talk_timeout: float | None = None,
                 sync_timeout: float | None = None) -> Program:
    """Lifters (one on the left, ``right`` on the right) wait, then lift a stretcher together
    (figure 3.2), within the synchronisation's timeouts if given."""
    lib = lib or Library()

    @lib.check
    def ready(ctx) -> bool:
        return ctx.world.flag(f"ready{ctx.agent_id}")

    lib.behaviour(Scripted)

    left, right_task, team = Task("left"), Task("right"), Task("team")
    wait = Behaviour("Wait", Scripted)
    lift = Plan(
        "Lift",
        states=(State("WaitL", (wait,)), State("LiftL"), State("WaitR", (wait,)), State("LiftR")),
        entry_points=(EntryPoint("left", left, "WaitL", 1, 1),
                      EntryPoint("right", right_task, "WaitR", right, right)),
        transitions=(Transition("WaitL", "LiftL", Condition(ready), "liftL"),
                     Transition("WaitR", "LiftR", Condition(ready), "liftR")),
        synchronisations=(Synchronisation("lift", ("liftL", "liftR"), talk_timeout, sync_timeout),))
    master = Plan("Rescue", states=(State("Carry", (lift,)),),
                  entry_points=(EntryPoint("team", team, "Carry", 1, None),))
    return Program(master, (Role("Lifter"),))


def alternatives_program() -> Program:
    """A plan type with a preferred plan and a fallback, for the replace rule (no conditions)."""
    a, b, team = Task("a"), Task("b"), Task("team")
    work = Behaviour("Work", Scripted)
    fallback_work = Behaviour("FallbackWork", Scripted)
    preferred = Plan("Preferred", states=(State("Do", (work,)),),
                     entry_points=(EntryPoint("a", a, "Do", 1, None),))
    fallback = Plan("Fallback", states=(State("Do", (fallback_work,)),),
                    entry_points=(EntryPoint("b", b, "Do", 1, None),))
    kind = PlanType("Ways", (preferred, fallback))
    master = Plan("Top", states=(State("Run", (kind,)),),
                  entry_points=(EntryPoint("team", team, "Run", 1, None),))
    return Program(master, (Role("Worker", {"a": 0.9, "b": 0.5}),))


DOCS = Path(__file__).resolve().parents[2] / "docs" / "alica.md"


def doc_block(language: str) -> str:
    """The one fenced block of ``language`` in docs/alica.md (the plan file example is ``json``)."""
    blocks = re.findall(rf"^```{language}\n(.*?)^```$", DOCS.read_text(encoding="utf-8"), re.S | re.M)
    assert len(blocks) == 1, f"docs/alica.md has {len(blocks)} {language} blocks, expected one"
    return blocks[0]


# the code docs/alica.md says its plan file example needs, by library kind
RESCUE_CODE = {"behaviour": ("Wait", "Lift", "Pull"),
               "check": ("holding", "child_done", "ready", "dropped", "stretcher_seen"),
               "constraint": ("grips_apart",), "summand": ("near_stretcher",)}


def rescue_library(leave_out: str | None = None) -> Library:
    """A library with stand-in code for each name of :data:`RESCUE_CODE` but ``leave_out``."""
    lib = Library()
    for kind, names in RESCUE_CODE.items():
        for name in names:
            if name == leave_out:
                continue
            if kind == "summand":
                lib.summand(name, object())
            else:
                getattr(lib, kind)(lambda *args: None, name=name)
    return lib
