"""A* task allocation against brute force, utilities (3.1) and the auction summand (9.1-9.7)."""

from __future__ import annotations

import itertools
import random
from dataclasses import dataclass

import pytest

from alica import (AuctionHeuristic, AuctionSummand, EntryPoint, Plan, Program, Role, State, Task,
                   Utility, WeightedSummand, allocate, assignment_utility, role_priorities)
from alica.utility import AgentSummand, AssignmentView, FORBIDDEN, evaluate_utility


@dataclass(frozen=True)
class TableSummand:
    """A summand from a table ``value[agent][task]``: the mean over assigned agents, bounded by
    each unassigned agent's best open task (or 0 when it can only idle)."""

    table: dict

    def evaluate(self, view: AssignmentView) -> float:
        n = len(view.agents)
        total = sum(self.table[a][ep.task.name] for a, ep in view.entry_of.items())
        open_eps = view.open_entry_points()
        total += sum(max((self.table[a][ep.task.name] for ep in open_eps), default=0.0)
                     for a in view.unassigned)
        return total / n


class TableAgentSummand(AgentSummand):
    """The table summand as per-agent contributions, bounded jointly with the priorities."""

    def __init__(self, table: dict) -> None:
        self.table = table

    def contribution(self, agent, entry_point, context) -> float:
        return self.table[agent][entry_point.task.name] / len(self.table)


@dataclass(frozen=True)
class BalanceSummand:
    """A non-additive summand: 1 minus the spread of task sizes; the bound is 1 until complete."""

    def evaluate(self, view: AssignmentView) -> float:
        if not view.complete:
            return 1.0
        sizes = [view.counts.get(ep.name, 0) for ep in view.plan.entry_points]
        return 1.0 - (max(sizes) - min(sizes)) / len(view.agents)


def choices(plan, allow_idling):
    """Each agent's options: the plan's entry points, and idling (``None``) if allowed."""
    return plan.entry_points + ((None,) if allow_idling else ())


def completion_utility(plan, agents, combo, priority):
    entry_of = {a: ep.name for a, ep in zip(agents, combo) if ep is not None}
    idle = [a for a, ep in zip(agents, combo) if ep is None]
    return assignment_utility(plan, entry_of, priority, idle=idle)


def brute_force(plans, agents, priority, allow_idling):
    best = None
    for plan in plans:
        for combo in itertools.product(choices(plan, allow_idling), repeat=len(agents)):
            u = completion_utility(plan, agents, combo, priority)
            if u >= 0 and (best is None or u > best[0] + 1e-12):
                best = (u, plan.name, combo)
    return best


def random_plan(rng: random.Random, name: str, tasks: list[Task], summands) -> Plan:
    k = rng.randint(1, 3)
    chosen = rng.sample(tasks, k)
    eps = []
    for t in chosen:
        lo = rng.randint(0, 2)
        hi = rng.choice([None, max(lo, 1), max(lo, 1) + rng.randint(0, 2)])
        eps.append(EntryPoint(f"{name}-{t.name}", t, "S", lo, hi))
    weights = [rng.random() for _ in range(len(summands) + 1)]
    total = sum(weights)
    utility = Utility(weights[0] / total,
                      tuple(WeightedSummand(w / total, s) for w, s in zip(weights[1:], summands)))
    return Plan(name, (State("S"),), tuple(eps), utility=utility)


def random_problem(rng: random.Random, n_agents: int):
    tasks = [Task(f"t{i}") for i in range(4)]
    agents = list(range(1, n_agents + 1))
    table = {a: {t.name: round(rng.random(), 3) for t in tasks} for a in agents}
    bids = {a: {t.name: round(rng.uniform(-0.2, 1.0), 3) for t in tasks if rng.random() < 0.9}
            for a in agents}
    summand_sets = [
        (), (TableSummand(table),), (BalanceSummand(),), (TableAgentSummand(table),),
        (TableAgentSummand(table), BalanceSummand()),
        (AuctionSummand(lambda ctx: bids, AuctionHeuristic.AGENT_MAXIMA),),
        (AuctionSummand(lambda ctx: bids, AuctionHeuristic.TASK_MAXIMA), TableSummand(table)),
    ]
    summands = rng.choice(summand_sets)
    plans = [random_plan(rng, f"P{i}", tasks, summands) for i in range(rng.randint(1, 2))]
    used = sorted({ep.task.name for p in plans for ep in p.entry_points})
    roles = [Role(f"R{i}", {t: round(rng.uniform(-0.3, 1.0), 2) for t in used}) for i in range(3)]
    master = Plan("M", (State("S", tuple(plans)),), (EntryPoint("m", Task("m"), "S", 1, None),))
    program = Program(master, tuple(roles))
    role_of = {a: rng.choice(roles) for a in agents}
    return program, plans, agents, role_priorities(program, role_of)


@pytest.mark.parametrize("allow_idling", [False, True])
@pytest.mark.parametrize("seed", range(300))
def test_astar_finds_the_brute_force_optimum(seed: int, allow_idling: bool) -> None:
    rng = random.Random(seed)
    program, plans, agents, priority = random_problem(rng, rng.randint(1, 5))
    expected = brute_force(plans, agents, priority, allow_idling)
    got = allocate(plans, agents, priority, allow_idling=allow_idling)
    if expected is None:
        assert got is None
        return
    assert got is not None
    assert got.utility == pytest.approx(expected[0], abs=1e-9)
    # the allocation is what it claims: valid and worth its utility, every agent working or idle
    assert assignment_utility(got.plan, got.entry_of(), priority, idle=got.idle) == \
        pytest.approx(got.utility, abs=1e-9)
    assert sorted((*got.entry_of(), *got.idle)) == agents
    assert allow_idling or not got.idle


@pytest.mark.parametrize("allow_idling", [False, True])
@pytest.mark.parametrize("seed", range(60))
def test_bounds_are_admissible_on_every_partial_assignment(seed: int, allow_idling: bool) -> None:
    rng = random.Random(1000 + seed)
    program, plans, agents, priority = random_problem(rng, rng.randint(2, 4))
    plan = plans[0]
    options = choices(plan, allow_idling)
    for k in range(len(agents) + 1):
        for prefix in itertools.product(options, repeat=k):
            view = _view(plan, agents, dict(zip(agents, prefix)), priority, allow_idling)
            bound = evaluate_utility(plan, view)
            completions = [completion_utility(plan, agents, prefix + rest, priority)
                           for rest in itertools.product(options, repeat=len(agents) - k)]
            valid = [u for u in completions if u >= 0]
            if valid:
                assert bound >= max(valid) - 1e-12


def _view(plan, agents, prefix, priority, allow_idling=False):
    """The view of ``prefix`` (agent to entry point, ``None`` for idle)."""
    entry_of = {a: ep for a, ep in prefix.items() if ep is not None}
    counts = {ep.name: 0 for ep in plan.entry_points}
    for ep in entry_of.values():
        counts[ep.name] += 1
    return AssignmentView(plan, tuple(agents), entry_of, tuple(a for a in agents if a not in prefix),
                          counts, priority, None, {},
                          idle=tuple(a for a, ep in prefix.items() if ep is None),
                          allow_idling=allow_idling)


def _two_task_plan(summand, w_pri=0.0) -> Plan:
    eps = (EntryPoint("x", Task("x"), "S", 1, 1), EntryPoint("y", Task("y"), "S", 1, 1))
    return Plan("P", (State("S"),), eps,
                utility=Utility(w_pri, (WeightedSummand(1.0 - w_pri, summand),)))


def test_priority_summand_follows_equation_3_1() -> None:
    eps = (EntryPoint("x", Task("x"), "S", 1, 1), EntryPoint("y", Task("y"), "S", 0, None))
    plan = Plan("P", (State("S"),), eps)
    master = Plan("M", (State("S", (plan,)),), (EntryPoint("m", Task("m"), "S", 1, None),))
    program = Program(master, (Role("A", {"x": 0.8, "y": 0.2}), Role("B", {"x": -1.0, "y": 0.6})))
    roles = {1: program.role("A"), 2: program.role("B")}
    prio = role_priorities(program, roles)
    assert assignment_utility(plan, {1: "x", 2: "y"}, prio) == pytest.approx((0.8 + 0.6) / 2)
    assert assignment_utility(plan, {1: "y", 2: "x"}, prio) == FORBIDDEN    # B may not do x
    got = allocate([plan], [1, 2], prio)
    assert got is not None and got.entry_of() == {1: "x", 2: "y"}
    assert got.utility == pytest.approx(0.7)


def test_auction_summand_values_of_equation_9_1() -> None:
    bids = {1: {"x": 0.9, "y": 0.4}, 2: {"x": 0.5}}
    plan = _two_task_plan(AuctionSummand(lambda ctx: bids))
    prio = lambda a, ep: 0.0  # noqa: E731
    assert assignment_utility(plan, {1: "x", 2: "y"}, prio) == 0.0       # 2 has not bid on y
    assert assignment_utility(plan, {1: "y", 2: "x"}, prio) == pytest.approx((0.4 + 0.5) / 2)
    bids[2]["y"] = 0.0
    assert assignment_utility(plan, {1: "x", 2: "y"}, prio) == FORBIDDEN  # a bid <= 0 forbids
    bids[2]["y"] = 0.7
    got = allocate([plan], [1, 2], prio)
    assert got is not None and got.entry_of() == {1: "x", 2: "y"}
    assert got.utility == pytest.approx(0.8)


@pytest.mark.parametrize("heuristic", list(AuctionHeuristic))
def test_auction_heuristics_reach_the_optimum_and_prune(heuristic: AuctionHeuristic) -> None:
    rng = random.Random(7)
    n = 7
    tasks = [Task(f"t{i}") for i in range(n)]
    bids = {a: {t.name: round(rng.uniform(0.05, 1.0), 3) for t in tasks} for a in range(1, n + 1)}
    eps = tuple(EntryPoint(t.name, t, "S", 1, 1) for t in tasks)
    plan = Plan("P", (State("S"),), eps,
                utility=Utility(0.0, (WeightedSummand(1.0, AuctionSummand(lambda c: bids, heuristic)),)))
    prio = lambda a, ep: 0.0  # noqa: E731
    got = allocate([plan], range(1, n + 1), prio)
    best = max(sum(bids[a][t.name] for a, t in zip(range(1, n + 1), perm)) / n
               for perm in itertools.permutations(tasks))
    assert got is not None and got.utility == pytest.approx(best)
    # a one-to-one allocation of 7 agents has 7! = 5040 leaves; the heuristic expands far fewer
    assert got.expanded < 1000


def test_plan_type_chooses_its_best_plan() -> None:
    t = Task("t")
    cheap = Plan("Cheap", (State("S"),), (EntryPoint("e", t, "S", 1, None),))
    better = Plan("Better", (State("S"),), (EntryPoint("e2", Task("u"), "S", 1, None),))
    master = Plan("M", (State("S", (cheap, better)),), (EntryPoint("m", Task("m"), "S", 1, None),))
    program = Program(master, (Role("R", {"t": 0.3, "u": 0.6}),))
    prio = role_priorities(program, {1: program.role("R"), 2: program.role("R")})
    got = allocate([cheap, better], [1, 2], prio)
    assert got is not None and got.plan.name == "Better"


def test_fixed_agents_keep_their_entry_points_and_infeasible_gives_none() -> None:
    eps = (EntryPoint("x", Task("x"), "S", 1, 1), EntryPoint("y", Task("y"), "S", 1, 2))
    plan = Plan("P", (State("S"),), eps)
    prio = lambda a, ep: 1.0 if (a, ep.name) == (1, "x") else 0.5  # noqa: E731
    assert allocate([plan], [1, 2, 3], prio).entry_of() == {1: "x", 2: "y", 3: "y"}
    fixed = allocate([plan], [1, 2, 3], prio, fixed={"P": {2: "x"}})
    assert fixed.entry_of() == {1: "y", 2: "x", 3: "y"}
    assert allocate([plan], [1], prio) is None                  # y needs one more agent
    assert allocate([plan], [1, 2, 3, 4], prio, allow_idling=False) is None  # room for three only


def test_surplus_agents_idle_and_count_for_nothing() -> None:
    eps = (EntryPoint("x", Task("x"), "S", 1, 1), EntryPoint("y", Task("y"), "S", 0, 1))
    plan = Plan("P", (State("S"),), eps)
    prio = lambda a, ep: {1: 0.2, 2: 0.9, 3: 0.6}[a]  # noqa: E731
    got = allocate([plan], [1, 2, 3], prio)
    assert got is not None and got.idle == (1,)              # the lowest priority does not fit
    assert got.entry_of() == {2: "x", 3: "y"}
    assert got.utility == pytest.approx((0.9 + 0.6) / 3)     # the idle agent adds nothing
    assert allocate([plan], [1, 2, 3], prio, allow_idling=False) is None
    # an agent whose priorities forbid every entry point idles instead of forbidding the plan
    forbid = lambda a, ep: -1.0 if a == 2 else 0.5  # noqa: E731
    got = allocate([plan], [1, 2, 3], forbid)
    assert got is not None and got.idle == (2,) and got.entry_of() == {1: "x", 3: "y"}
    # minimum cardinalities still have to be met
    assert allocate([plan], [2], forbid) is None


def test_ties_between_working_and_idling_go_to_working() -> None:
    eps = (EntryPoint("x", Task("x"), "S", 1, 1), EntryPoint("y", Task("y"), "S", 0, None))
    plan = Plan("P", (State("S"),), eps)
    got = allocate([plan], [1, 2, 3], lambda a, ep: 0.0)
    assert got is not None and got.idle == () and got.entry_of() == {1: "x", 2: "y", 3: "y"}


def test_allocation_is_deterministic_under_ties() -> None:
    eps = (EntryPoint("x", Task("x"), "S", 1, 1), EntryPoint("y", Task("y"), "S", 1, 1))
    plan = Plan("P", (State("S"),), eps)
    prio = lambda a, ep: 0.5  # noqa: E731
    results = {allocate([plan], order, prio).entries for order in ([1, 2], [2, 1], (2, 1))}
    assert results == {((1, "x"), (2, "y"))}
