"""Fault-injection runs of the variable prototypes: crash and restart, loss, duplication,
reordering and partitions on the simulated medium, with safety checked after every event.

One run (:func:`run`) draws its faults from a seed within the maxima of a :class:`Faults`: a
loss rate, a duplication rate, a delay diversity of up to twice the mean delay (so copies of one
datagram and consecutive datagrams overtake each other), partitions that cut a random group off
the rest, and crashes at random moments, each followed after a random down time by a restart of
the same agent id with a new incarnation and nothing of its memory but what the prototype keeps
durably (a Paxos acceptor's record). When the faults end, loss stops, partitions heal and every
crashed agent is up again; the run then measures how long the prototype takes to be live again.

Safety, checked after every event of every node (a datagram processed, a timer fired):

- mutex: no two agents hold the strict mutex at the same virtual time;
- election: no two agents name different winners at the same time;
- Paxos: no two agents (any of their runs) ever learn different values, no run learns twice;
- task list: a task id always carries the payload it was added with, and in each run of each
  agent the view only grows (a task it has seen is never lost, a removal never undone).

Liveness after the faults end, within ``Faults.bound`` seconds: every agent's last request for
the mutex is granted; all agents name the same winner; all agents have learned; all agents see
the same task list. Used by the property tests (tests/provide_prototypes/test_proto_faults.py)
and by ``python -m provide.bench faults`` (docs/benchmarks.md, "Reliability").
"""

from __future__ import annotations

import random
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from .config import NodeConfig
from .node import Node
from .prototypes import Election, MemoryAcceptorStore, Mutex, MutexVariant, Paxos, TaskId, TaskList
from .sim import LinkModel, LocalClock, SimNetwork, UniformChannel

PROTOTYPES = ("mutex", "election", "paxos", "tasklist")


@dataclass(frozen=True)
class Faults:
    """The maxima one seeded run draws its faults from, and the time frame.

    ``restarts`` crashes happen at uniform times in [1 s, ``duration``), each agent down for up to
    ``down`` seconds; ``partitions`` cuts of a random group last up to ``cut`` seconds (below the
    mutex lease: longer separations are partitions the mutex does not claim to survive).
    """

    max_loss: float = 0.8
    max_duplicate: float = 0.3
    partitions: int = 2
    cut: float = 0.9
    restarts: int = 2
    down: float = 1.0
    duration: float = 6.0
    bound: float = 10.0
    delay: float = 0.010

    def __post_init__(self) -> None:
        if not 0.0 <= self.max_loss < 1.0 or not 0.0 <= self.max_duplicate <= 1.0:
            raise ValueError(f"max_loss {self.max_loss} must lie in [0, 1) and max_duplicate "
                             f"{self.max_duplicate} in [0, 1]")
        if self.duration <= 1.0 or self.bound <= 0.0:
            raise ValueError(f"duration {self.duration} must exceed 1 s and bound {self.bound} be positive")


@dataclass
class Outcome:
    """What one run injected and found. ``live_after`` is the time from the end of the faults
    until the liveness condition held, None if it did not within the bound."""

    prototype: str
    seed: int
    loss: float
    duplicate: float
    restarts: int
    partitions: int
    duplicates: int = 0
    violations: list[str] = field(default_factory=list)
    live_after: float | None = None


class FaultChannel(UniformChannel):
    """Uniform loss and Laplace delay, plus delayed duplicates and cut links (partitions)."""

    def __init__(self, loss: float, delay: float, diversity: float, duplicate: float) -> None:
        super().__init__(loss, delay, diversity)
        self.duplicate = duplicate
        self.cut: set[frozenset[int]] = set()
        self.duplicates = 0
        self._blocked = LinkModel(1.0)

    def link(self, a: int, b: int) -> LinkModel:
        return self._blocked if frozenset((a, b)) in self.cut else super().link(a, b)

    def transmit(self, net: SimNetwork, sender: int, dest: int | None, size: int) -> list[tuple[int, float]]:
        arrivals = super().transmit(net, sender, dest, size)
        extra = [(r, t + net.rng.uniform(0.0, 4 * self.default.delay)) for r, t in arrivals
                 if self.duplicate > 0.0 and net.rng.random() < self.duplicate]
        self.duplicates += len(extra)
        return arrivals + extra


class FaultRun(ABC):
    """One seeded run: the medium, the agents' runs, the fault schedule and the checks."""

    agents = 4

    def __init__(self, name: str, seed: int, faults: Faults, config: NodeConfig) -> None:
        self.rng = random.Random(seed)
        rng = self.rng
        self.faults = faults
        loss = rng.uniform(0.0, faults.max_loss)
        duplicate = rng.uniform(0.0, faults.max_duplicate)
        self.channel = FaultChannel(loss, faults.delay, faults.delay * rng.uniform(0.5, 2.0), duplicate)
        self.net = SimNetwork(seed=seed, channel=self.channel)
        self.config = config
        self.outcome = Outcome(name, seed, loss, duplicate, 0, 0)
        self.ids = list(range(1, self.agents + 1))
        self.clocks = {a: LocalClock(rng.uniform(-0.005, 0.005)) for a in self.ids}
        self.incarnation = dict.fromkeys(self.ids, 0)
        self.over = False                      # the faults have ended
        for a in self.ids:
            self.start(a)

    # -- agents ------------------------------------------------------------------------------

    def local(self, agent: int) -> float:
        return self.net.local_time(agent)

    def up(self, agent: int) -> bool:
        return agent in self.net.nodes

    def start(self, agent: int) -> None:
        """Start a run of ``agent``: a fresh node with the next incarnation, then the application."""
        self.incarnation[agent] += 1
        clock = self.clocks[agent]
        node = Node(agent, self.config, now=clock.local(self.net.now), incarnation=self.incarnation[agent])
        self.net.add(node, clock=clock)
        receive, wake = node.receive, node.wake
        node.receive = lambda data, now: (receive(data, now), self.check(agent))  # type: ignore[method-assign]
        node.wake = lambda now: (wake(now), self.check(agent))                    # type: ignore[method-assign]
        self.started(agent, node)

    def crash(self, agent: int) -> None:
        if self.up(agent):
            self.net.remove(agent)
            self.outcome.restarts += 1

    def violation(self, text: str) -> None:
        if len(self.outcome.violations) < 20:
            self.outcome.violations.append(f"t={self.net.now:.3f}: {text}")

    # -- the schedule ------------------------------------------------------------------------

    def schedule(self) -> None:
        rng, f, net = self.rng, self.faults, self.net
        for _ in range(f.restarts):
            agent, at = rng.choice(self.ids), rng.uniform(1.0, f.duration)
            back = at + rng.uniform(0.0, f.down)
            net.at(at, lambda agent=agent, back=back: self._crash_until(agent, back))
        for _ in range(f.partitions):
            group = rng.sample(self.ids, rng.randint(1, len(self.ids) - 1))
            at = rng.uniform(1.0, f.duration - 0.5)
            net.at(at, lambda group=group: self._cut(group))
            net.at(min(at + rng.uniform(0.3, f.cut), f.duration), lambda group=group: self._heal(group))
        net.at(f.duration, self._end_faults)

    def _crash_until(self, agent: int, back: float) -> None:
        if not self.up(agent):
            return
        self.crash(agent)
        self.net.at(max(back, self.net.now), lambda: None if self.up(agent) else self.start(agent))

    def _cut(self, group: list[int]) -> None:
        self.outcome.partitions += 1
        self.channel.cut |= {frozenset((a, b)) for a in group for b in self.ids if b not in group}

    def _heal(self, group: list[int]) -> None:
        self.channel.cut -= {frozenset((a, b)) for a in group for b in self.ids if b not in group}

    def _end_faults(self) -> None:
        self.over = True
        self.channel.cut.clear()
        self.channel.default = LinkModel(0.0, self.channel.default.delay, self.channel.default.diversity)
        self.channel.duplicate = 0.0
        for agent in self.ids:
            if not self.up(agent):
                self.start(agent)
        self.faults_ended()

    def execute(self) -> Outcome:
        self.schedule()
        f, net = self.faults, self.net
        net.run_until(f.duration)
        while net.now < f.duration + f.bound:
            net.run_until(net.now + 0.05)
            if self.live():
                self.outcome.live_after = round(net.now - f.duration, 3)
                break
        self.outcome.duplicates = self.channel.duplicates
        return self.outcome

    # -- per prototype -----------------------------------------------------------------------

    @abstractmethod
    def started(self, agent: int, node: Node) -> None:
        """The application of a new run of ``agent`` starts on ``node``."""

    @abstractmethod
    def check(self, agent: int) -> None:
        """Check safety after an event of ``agent``'s node; record violations."""

    def faults_ended(self) -> None:
        """Hook: the application's last moves once the faults are over."""

    @abstractmethod
    def live(self) -> bool:
        """Whether the prototype serves every agent again."""


class MutexRun(FaultRun):
    """Four agents cycle request, hold, release on one strict mutex (lease 1 s)."""

    NAME = "/faults/mutex"

    def __init__(self, seed: int, faults: Faults, config: NodeConfig) -> None:
        self.mx: dict[int, Mutex] = {}
        self.plan: dict[int, list[Any]] = {}
        self.final: set[int] = set()
        self.checking = False
        super().__init__("mutex", seed, faults, config)
        for a in self.ids:
            self.net.every(0.02, lambda a=a: self.step(a), start=1.0 + 0.003 * a)

    def started(self, agent: int, node: Node) -> None:
        self.mx[agent] = Mutex(node, self.NAME, MutexVariant.STRICT, lease=1.0, guard=0.01,
                               now=self.local(agent), restarted=self.incarnation[agent] > 1)
        self.plan[agent] = ["idle", self.net.now]

    def step(self, a: int) -> None:
        if not self.up(a):
            return
        now, phase, mx = self.local(a), self.plan[a], self.mx[a]
        if phase[0] == "idle" and self.net.now >= phase[1] and (not self.over or a in self.final):
            self.final.discard(a)
            phase[0] = "want"
            mx.request(now)
        elif phase[0] == "want" and mx.held(now):
            phase[:] = ["hold", self.net.now + self.rng.uniform(0.02, 0.25)]
        elif phase[0] == "hold" and self.net.now >= phase[1]:
            mx.release(now)
            phase[:] = ["idle", self.net.now + self.rng.uniform(0.0, 0.4)]
        self.check(a)

    def check(self, agent: int) -> None:
        if self.checking or not self.up(agent):
            return
        self.checking = True                   # held() may propose, which is an event too
        try:
            if self.mx[agent].held(self.local(agent)):
                others = [b for b in self.net.nodes if b != agent and self.mx[b].held(self.local(b))]
                if others:
                    self.violation(f"agents {agent} and {others} hold the mutex")
        finally:
            self.checking = False

    def faults_ended(self) -> None:
        self.final = set(self.ids)

    def live(self) -> bool:
        return not self.final and all(self.plan[a][0] == "idle" for a in self.ids)


class ElectionRun(FaultRun):
    """Five agents stand at once in one election; restarted agents stand again at once."""

    agents = 5
    NAME = "/faults/leader"

    def __init__(self, seed: int, faults: Faults, config: NodeConfig) -> None:
        self.elections: dict[int, Election] = {}
        super().__init__("election", seed, faults, config)
        for a in self.ids:
            self.net.at(1.0 + self.rng.uniform(0.0, 0.01), lambda a=a: self.stand(a))

    def started(self, agent: int, node: Node) -> None:
        self.elections[agent] = Election(node, self.NAME, now=self.local(agent))
        if self.net.now > 1.0:
            self.stand(agent)                  # a restarted agent re-enters the plan at once

    def stand(self, agent: int) -> None:
        if self.up(agent):
            self.elections[agent].start(self.local(agent))
            self.check(agent)

    def winners(self) -> dict[int, int | None]:
        return {a: self.elections[a].winner(self.local(a)) for a in self.net.nodes}

    def check(self, agent: int) -> None:
        named = {w for w in self.winners().values() if w is not None}
        if len(named) > 1:
            self.violation(f"winners {self.winners()}")

    def live(self) -> bool:
        winners = set(self.winners().values())
        return len(winners) == 1 and None not in winners


class PaxosRun(FaultRun):
    """Five acceptors, two to four competing proposers; acceptor records survive restarts
    (``durable=False`` makes them volatile, which the checks must catch)."""

    agents = 5
    NAME = "/faults/plan"

    def __init__(self, seed: int, faults: Faults, config: NodeConfig,
                 durable: bool = True) -> None:
        self.durable = durable
        self.stores = {a: MemoryAcceptorStore() for a in range(1, self.agents + 1)}
        self.paxos: dict[int, Paxos] = {}
        self.learned: dict[int, list[tuple[int, Any]]] = {}
        self.proposers: dict[int, str] = {}
        super().__init__("paxos", seed, faults, config)
        for a in self.rng.sample(self.ids, self.rng.randint(2, 4)):
            self.net.at(self.rng.uniform(1.0, 3.0), lambda a=a: self.propose(a))
        for a in self.ids:
            self.net.every(0.05, lambda a=a: self.up(a) and self.paxos[a].poll(self.local(a)), start=0.5)

    def started(self, agent: int, node: Node) -> None:
        run = self.incarnation[agent]
        paxos = Paxos(node, self.NAME, acceptors=self.ids, retry=0.3,
                      store=self.stores[agent] if self.durable else None)
        paxos.on_learned(lambda value: self.learned.setdefault(agent, []).append((run, value)))
        self.paxos[agent] = paxos
        if agent in self.proposers:
            paxos.propose(self.proposers[agent], self.local(agent))   # the application asks again

    def propose(self, agent: int) -> None:
        self.proposers[agent] = f"v{agent}"
        if self.up(agent):
            self.paxos[agent].propose(self.proposers[agent], self.local(agent))

    def check(self, agent: int) -> None:
        history = self.learned.get(agent, [])
        if not history:
            return
        values = {v for h in self.learned.values() for _, v in h}
        runs = [r for r, _ in history]
        if len(values) > 1:
            self.violation(f"learned {self.learned}")
        if len(runs) != len(set(runs)):
            self.violation(f"agent {agent} learned twice in one run: {history}")

    def live(self) -> bool:
        return all(self.paxos[a].chosen for a in self.ids)


class TaskListRun(FaultRun):
    """Four agents add tasks and consume visible ones on one task list."""

    SCOPE = "/faults/tasks"

    def __init__(self, seed: int, faults: Faults, config: NodeConfig) -> None:
        self.lists: dict[int, TaskList] = {}
        self.payloads: dict[TaskId, Any] = {}
        self.seen: dict[int, set[TaskId]] = {}
        self.gone: dict[int, set[TaskId]] = {}
        super().__init__("tasklist", seed, faults, config)
        for a in self.ids:
            self.net.every(0.3, lambda a=a: self.work(a), start=1.0 + 0.05 * a)

    def started(self, agent: int, node: Node) -> None:
        self.lists[agent] = TaskList(node, self.SCOPE)
        self.seen[agent] = set()
        self.gone[agent] = set()

    def work(self, agent: int) -> None:
        if not self.up(agent) or self.over:
            return
        tasks, now = self.lists[agent], self.local(agent)
        roll = self.rng.random()
        if roll < 0.5:
            payload = {"by": agent, "n": len(self.payloads)}
            task = tasks.add(payload, now)
            self.payloads[task] = payload
        elif roll < 0.8:
            visible = tasks.items(now)
            if visible:
                tasks.consume(self.rng.choice(visible).id, now)
        self.check(agent)

    def view(self, agent: int) -> tuple[dict[TaskId, Any], set[TaskId]]:
        tasks, now = self.lists[agent], self.local(agent)
        return {t.id: t.payload for t in tasks.items(now)}, tasks.removed(now)

    def check(self, agent: int) -> None:
        if not self.up(agent):
            return
        items, removed = self.view(agent)
        wrong = [t for t, p in items.items() if self.payloads.get(t) != p]
        if wrong:
            self.violation(f"agent {agent} sees tasks {wrong} with other payloads")
        lost = self.seen[agent] - items.keys() - removed
        if lost:
            self.violation(f"agent {agent} lost tasks {sorted(lost)}")
        revived = self.gone[agent] - removed
        if revived:
            self.violation(f"agent {agent} sees removed tasks {sorted(revived)} again")
        self.seen[agent] |= items.keys() | removed
        self.gone[agent] |= removed

    def live(self) -> bool:
        views = [self.view(a) for a in self.ids]
        return all(v == views[0] for v in views)


RUNS: dict[str, Callable[[int, Faults, NodeConfig], FaultRun]] = {
    "mutex": MutexRun, "election": ElectionRun, "paxos": PaxosRun, "tasklist": TaskListRun,
}


def run(prototype: str, seed: int, faults: Faults = Faults(),
        config: NodeConfig | None = None) -> Outcome:
    """One seeded fault-injection run of ``prototype`` (one of :data:`PROTOTYPES`)."""
    if prototype not in RUNS:
        raise ValueError(f"unknown prototype {prototype!r} (choose from {', '.join(PROTOTYPES)})")
    config = config or NodeConfig(heartbeat_period=0.2, seed=seed)
    return RUNS[prototype](seed, faults, config).execute()
