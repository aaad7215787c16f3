"""Synchronised transitions by three-way handshake: all participants transition, or none."""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Any

import pytest

from provide import LocalClock, Node, NodeConfig, SimNetwork, UniformChannel

from alica import Engine, Library, PlanError
from alica.messages import MessageKind, Received, SyncReady, SyncTalk
from alica.provide_port import ProvidePort
from alica.sync import SyncModule
from alica_memory_port import MemoryHub
from alica_programs import World, lift_program

KEY = ("Rescue/Carry/Lift", "lift")


def exchange(modules: dict[int, SyncModule], deliver: set[tuple[int, int]] | None = None) -> None:
    """Every module's talks and readies reach the others (or only the links in ``deliver``)."""
    out = {a: (m.talks(), m.readies()) for a, m in modules.items()}
    for a, (talks, readies) in out.items():
        for b, m in modules.items():
            if b != a and (deliver is None or (a, b) in deliver):
                m.on_talks(a, talks)
                m.on_readies(a, readies)


def test_handshake_completes_only_after_everyone_is_ready() -> None:
    mods = {a: SyncModule(a, linger=5.0) for a in (1, 2)}
    team = (1, 2)
    assert not mods[1].step(KEY, team, True, team, 0.0)          # 1 talks
    exchange(mods)
    assert not mods[2].step(KEY, team, True, team, 0.1)          # 2 sees 1's talk: commits
    assert mods[2].readies() and not mods[1].readies()
    exchange(mods)
    assert not mods[2].step(KEY, team, False, team, 0.2)         # committed: 2 does not retract
    assert mods[2].active(KEY)
    assert mods[1].step(KEY, team, True, team, 0.2)              # 1 commits, has 2's ready: go
    assert not mods[2].step(KEY, team, True, team, 0.25)         # 2 still lacks 1's ready
    exchange(mods)
    assert mods[2].step(KEY, team, False, team, 0.3)             # now 2 goes, whatever its condition
    assert not mods[2].step(KEY, team, True, team, 0.4)          # once


def test_retraction_before_ready_aborts_the_committed_agent() -> None:
    mods = {a: SyncModule(a, linger=5.0) for a in (1, 2, 3)}
    team = (1, 2, 3)
    for a in team:
        mods[a].step(KEY, team, True, team, 0.0)
    exchange(mods)
    assert not mods[1].step(KEY, team, True, team, 0.1)          # 1 commits
    assert mods[1].active(KEY)
    assert not mods[3].step(KEY, team, False, team, 0.1)         # 3's condition fails: retracts
    exchange(mods)
    assert not mods[2].step(KEY, team, True, team, 0.2)          # 2 does not commit
    assert not mods[1].step(KEY, team, True, team, 0.2)          # 1 sees the retraction: gives up
    assert not mods[1].active(KEY) and mods[1].aborted == 1
    assert mods[1].talks()[0].epoch == 2                         # and talks again in a new epoch
    for _ in range(4):
        exchange(mods)
        fired = {a: mods[a].step(KEY, team, a != 3, team, 0.3) for a in team}
        assert not any(fired.values())
    for t in (0.4, 0.5, 0.6, 0.7):
        exchange(mods)
        fired = {a: mods[a].step(KEY, team, True, team, t) for a in team}
        if any(fired.values()):
            break
    assert all(fired.values())


def test_committed_agents_with_different_vectors_never_both_fire() -> None:
    mods = {a: SyncModule(a, linger=5.0) for a in (1, 2, 3)}
    for a in (1, 2, 3):
        mods[a].step(KEY, (1, 2, 3), True, (1, 2, 3), 0.0)
    exchange(mods)
    # agent 1 does not count 3 as a participant; 2 does: their vectors differ
    mods[1].step(KEY, (1, 2), True, (1, 2, 3), 0.1)
    mods[2].step(KEY, (1, 2, 3), True, (1, 2, 3), 0.1)
    exchange(mods)
    assert not mods[1].step(KEY, (1, 2), True, (1, 2, 3), 0.2)
    assert not mods[2].step(KEY, (1, 2, 3), True, (1, 2, 3), 0.2)
    assert mods[1].aborted == 1                                   # 2's ready is for another vector


def test_messages_say_talk_ready_and_retraction() -> None:
    m = SyncModule(7, linger=1.0)
    m.step(KEY, (7,), True, (7,), 0.0)
    assert m.talks() == (SyncTalk(KEY[0], KEY[1], 1, True),)
    assert m.readies() == (SyncReady(KEY[0], KEY[1], 1, ((7, 1),)),)
    m2 = SyncModule(8, linger=1.0)
    m2.step(KEY, (8, 9), True, (8, 9), 0.0)
    m2.step(KEY, (8, 9), False, (8, 9), 0.1)
    assert m2.talks() == (SyncTalk(KEY[0], KEY[1], 1, False),)
    m2.leave(KEY, 0.2)
    m2.sweep(1.3, lambda key, agent: True)
    assert m2.talks() == ()


def test_talk_timeout_starts_an_unanswered_attempt_afresh() -> None:
    mods = {a: SyncModule(a, linger=5.0) for a in (1, 2)}
    team = (1, 2)
    limits = {"talk_timeout": 0.5}
    assert not mods[1].step(KEY, team, True, team, 0.0, **limits)
    assert not mods[1].step(KEY, team, True, team, 0.5, **limits)      # 2 never talked
    assert mods[1].talks()[0].epoch == 1 and mods[1].timed_out == 0
    assert not mods[1].step(KEY, team, True, team, 0.6, **limits)
    assert mods[1].talks()[0].epoch == 2 and mods[1].timed_out == 1    # a new attempt
    assert not mods[2].step(KEY, team, True, team, 0.6, **limits)
    exchange(mods)                                                     # the new one completes
    assert not mods[1].step(KEY, team, True, team, 0.7, **limits)
    exchange(mods)
    assert mods[2].step(KEY, team, True, team, 0.7, **limits)          # 2 commits, 1 is ready
    exchange(mods)
    assert mods[1].step(KEY, team, True, team, 0.8, **limits)


def _talked_pair() -> tuple[dict[int, SyncModule], tuple[int, int], dict[str, float]]:
    """Agents 1 and 2 with a 1 s sync timeout, their talks exchanged at time 0."""
    mods = {a: SyncModule(a, linger=5.0) for a in (1, 2)}
    team = (1, 2)
    limits = {"sync_timeout": 1.0}
    for a in team:
        mods[a].step(KEY, team, True, team, 0.0, **limits)
    exchange(mods)
    return mods, team, limits


def test_sync_timeout_abandons_the_attempt_and_late_readies_do_not_revive_it() -> None:
    mods, team, limits = _talked_pair()
    for a in team:
        assert not mods[a].step(KEY, team, True, team, 0.1, **limits)  # both commit
        assert mods[a].active(KEY)
    late = {a: m.readies() for a, m in mods.items()}                  # the readies are lost
    for a in team:
        assert not mods[a].step(KEY, team, False, team, 1.0, **limits)
        assert mods[a].active(KEY)                                     # up to the deadline
        assert not mods[a].step(KEY, team, False, team, 1.05, **limits)
        assert not mods[a].active(KEY) and mods[a].timed_out == 1     # past it: abandoned
    mods[1].on_readies(2, late[2])                                     # the lost readies arrive
    mods[2].on_readies(1, late[1])
    for a in team:
        assert not mods[a].step(KEY, team, True, team, 1.1, **limits)
    for t in (1.2, 1.3, 1.4):                                          # and it can start again
        exchange(mods)
        fired = {a: mods[a].step(KEY, team, True, team, t, **limits) for a in team}
        if any(fired.values()):
            break
    assert all(fired.values())


def test_sync_timeout_can_split_the_participants_when_the_last_ready_is_lost() -> None:
    """The two generals bound: 1 holds both readies before its deadline and goes; 1's ready to 2
    is lost until 2's deadline has passed, so 2 abandons and never goes for that vector."""
    mods, team, limits = _talked_pair()
    for a in team:
        mods[a].step(KEY, team, True, team, 0.1, **limits)
    exchange(mods, deliver={(2, 1)})
    assert mods[1].step(KEY, team, True, team, 0.2, **limits)          # 1 takes the transition
    assert not mods[2].step(KEY, team, True, team, 1.1, **limits)      # 2 times out first
    exchange(mods)
    assert not mods[2].step(KEY, team, True, team, 1.2, **limits)
    assert (mods[1].completed, mods[2].completed, mods[2].timed_out) == (1, 0, 1)


def test_timeouts_must_be_positive_times() -> None:
    with pytest.raises(PlanError) as err:
        lift_program(talk_timeout=float("inf"), sync_timeout=0.0)
    assert [(i.element, i.field) for i in err.value.issues] == [
        ("plan 'Lift' / synchronisation 'lift'", "talk_timeout"),
        ("plan 'Lift' / synchronisation 'lift'", "sync_timeout")]


def lifted(engine: Engine) -> bool:
    return engine.states().get("Rescue/Carry/Lift", "").startswith("Lift")


def lift_run(agents: int, loss: float, seed: int) -> tuple[list[float | None], int]:
    """Lifters whose conditions flicker for 5 s, then settle to true; returns each agent's lift
    time (``None`` if it never lifted) and the number of abandoned commitments."""
    rng = random.Random(seed * 97 + agents)
    program = lift_program(Library(), right=agents - 1)
    hub = MemoryHub(seed=seed, loss=loss)
    world = World()
    engines = [Engine(program, i, "Lifter", hub.port(i), world=world) for i in range(1, agents + 1)]
    lift_time: list[float | None] = [None] * agents
    for k in range(150):
        t = k * 0.1
        for e in engines:
            key = f"ready{e.agent_id}"
            if 10 <= k < 60 and not lifted(e):
                world.flags[key] = rng.random() < (0.8 if world.flag(key) else 0.25)
            elif k >= 60:
                world.flags[key] = True
        for e in engines:
            e.tick(t)
        hub.resend()
        for i, e in enumerate(engines):
            if lift_time[i] is None and lifted(e):
                lift_time[i] = t
    return lift_time, sum(e.sync.aborted for e in engines)


@pytest.mark.parametrize("agents", [2, 3])
@pytest.mark.parametrize("loss", [0.0, 0.3, 0.6])
@pytest.mark.parametrize("seed", range(12))
def test_all_or_none_under_loss(agents: int, loss: float, seed: int) -> None:
    times, _ = lift_run(agents, loss, seed)
    assert all(t is not None for t in times) or all(t is None for t in times), times
    assert all(t is not None for t in times), "with resends the handshake completes"
    assert max(times) - min(times) <= 1.0           # together, up to the delivery of the readies


def test_loss_exercises_abandoned_commitments() -> None:
    aborts = sum(lift_run(3, 0.6, seed)[1] for seed in range(12))
    assert aborts > 0


class LoggedPort(ProvidePort):
    """A PROViDE port that logs the synchronisation messages it sends and hands to the engine,
    with the virtual time (to order events across agents) and the agent's local time."""

    def __init__(self, node: Node, net: SimNetwork) -> None:
        super().__init__(node)
        self.net = net
        self.sent: list[tuple[float, float, MessageKind, Any]] = []
        self.received: list[tuple[float, int, Any]] = []

    def publish(self, kind: MessageKind, payload: Any, now: float) -> None:
        if kind in (MessageKind.SYNC_TALK, MessageKind.SYNC_READY):
            self.sent.append((self.net.now, now, kind, payload))
        super().publish(kind, payload, now)

    def poll(self, now: float) -> list[Received]:
        out = super().poll(now)
        self.received.extend((self.net.now, r.sender, r.payload) for r in out
                             if r.kind is MessageKind.SYNC_READY)
        return out


@dataclass(frozen=True)
class Lift:
    """One agent's synchronised transition: when (virtual and local time) and for which vector."""

    agent: int
    virtual: float
    local: float
    vector: tuple[tuple[int, int], ...]


SYNC_TIMEOUT = 0.6


def provide_lift_run(agents: int, loss: float, seed: int, talk_timeout: float | None = None,
                     sync_timeout: float | None = None) -> tuple[list[Lift], dict[int, LoggedPort], int]:
    """Lifters over PROViDE with seeded loss, drifting clocks and staggered ticks, whose
    readiness flickers for 4 s and then holds; returns the lifts, the ports' logs and the number
    of attempts that timed out."""
    rng = random.Random(seed)
    program = lift_program(Library(), right=agents - 1, talk_timeout=talk_timeout,
                           sync_timeout=sync_timeout)
    net = SimNetwork(seed=seed, channel=UniformChannel(loss=loss, delay=0.01, diversity=0.005))
    world = World()
    engines: dict[int, Engine] = {}
    ports: dict[int, LoggedPort] = {}
    lifts: list[Lift] = []

    def tick(engine: Engine) -> None:
        local = net.local_time(engine.agent_id)
        engine.tick(local)
        if lifted(engine) and all(lift.agent != engine.agent_id for lift in lifts):
            ready = next(p for _, _, kind, p in reversed(ports[engine.agent_id].sent)
                         if kind is MessageKind.SYNC_READY and p)
            lifts.append(Lift(engine.agent_id, net.now, local, ready[0].vector))

    for agent in range(1, agents + 1):
        node = Node(agent, NodeConfig(heartbeat_period=0.2, seed=seed))
        net.add(node, LocalClock(offset=rng.uniform(0.0, 3.0), drift=rng.uniform(-2e-3, 2e-3)))
        ports[agent] = LoggedPort(node, net)
        engines[agent] = Engine(program, agent, "Lifter", ports[agent], world=world)
        net.every(0.1, lambda e=engines[agent]: tick(e), start=rng.uniform(0.0, 0.1))
    for k in range(120):
        for agent in engines:
            key = f"ready{agent}"
            if k < 40:
                world.flags[key] = rng.random() < (0.8 if world.flag(key) else 0.3)
            else:
                world.flags[key] = True
        net.run_until((k + 1) * 0.1)
    return lifts, ports, sum(e.sync.timed_out for e in engines.values())


@pytest.mark.parametrize("agents", [2, 3])
def test_all_or_none_over_provide_with_drifting_clocks(agents: int) -> None:
    """Without timeouts every lifter lifts, on one vector. (An agent that completed in the tick
    its teammate's ready arrived, before that teammate's plan tree had, used to stop publishing
    its own ready at once, stranding the teammate: 5 of these 60 runs.)"""
    for seed in range(30):
        lifts, _, _ = provide_lift_run(agents, 0.6, seed)
        assert sorted(lift.agent for lift in lifts) == list(range(1, agents + 1)), seed
        assert len({lift.vector for lift in lifts}) == 1


def attempt_start(port: LoggedPort, epoch: int) -> float:
    """The local time at which the agent first talked in ``epoch`` (its attempt's start)."""
    return next(local for _, local, kind, talks in port.sent
                if kind is MessageKind.SYNC_TALK and any(t.epoch == epoch and t.holds for t in talks))


@pytest.mark.parametrize("agents, loss, sync_timeout",
                         [(2, 0.0, 0.6), (2, 0.3, 0.6), (2, 0.6, 0.6), (3, 0.6, 0.6), (2, 0.6, 0.3),
                          (3, 0.6, 0.3)])
def test_sync_timeouts_under_loss_keep_what_the_two_generals_bound_allows(
        agents: int, loss: float, sync_timeout: float) -> None:
    """Over many seeds: an agent takes the synchronised transition only after it received a
    ready for its vector from every other participant, and never later than the sync timeout
    after its attempt started, on its own clock. All-or-none is not guaranteed under loss with a
    timeout (with 0.3 s at 60 % loss most runs of three split); without loss every agent lifts."""
    runs = [provide_lift_run(agents, loss, seed, 0.4, sync_timeout) for seed in range(12)]
    for lifts, ports, _ in runs:
        for lift in lifts:
            own_epoch = dict(lift.vector)[lift.agent]
            assert lift.local - attempt_start(ports[lift.agent], own_epoch) <= sync_timeout
            for other, _ in lift.vector:
                if other != lift.agent:
                    assert any(t <= lift.virtual and sender == other and
                               any(r.vector == lift.vector for r in readies)
                               for t, sender, readies in ports[lift.agent].received), (lift, other)
    complete = sum(len(lifts) == agents for lifts, _, _ in runs)
    if loss == 0.0:
        assert complete == len(runs)
    else:   # the checks above were not vacuous: agents lifted, and attempts timed out
        assert complete > 0 and sum(timed_out for _, _, timed_out in runs) > 0
