"""Engine benchmark: ``python -m alica.bench --agents 20 [--loss P] [--seed S] [--json]``.

Plays the worked example (:mod:`alica.examples.freekick`) with each requested number of agents,
every agent an ALICA engine with a PROViDE node on the simulated medium, ticked at 10 Hz in
virtual time, and reports how fast the engines tick: ticks per second of wall time spent inside
``Engine.tick`` (with and without the solver calls that queries make from behaviours), the mean
tick, the ticks per second once the set piece is over (the plain engine: team observer, rules
and messages, no queries), the real-time factor of the whole simulation (medium and PROViDE included), the traffic,
and whether the run ended as it must (one coherent assignment, negotiated positions satisfying
6.1-6.4, the pass taken together). Several ``--agents`` values in one command give a scaling
comparison measured under the same machine load.

``--allocation`` instead times the task allocation alone: A* over the free-kick plan for each
team size (milliseconds and nodes expanded), with the joint bound of
:func:`alica.utility.joint_bound` and, for comparison in the same process, with the agent summand
bounded on its own (the search the joint bound replaced).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Mapping, Sequence
from typing import Any

from cnsmt import CNSMT, Problem, Result

from alica import allocate, role_priorities
from alica.examples.freekick import ExecutorNearBall, free_kick_program, make_pitch, role_of, run_freekick
from alica.model import Plan, Utility, WeightedSummand
from alica.utility import AssignmentView


class TimedSolver:
    """A solver that counts its calls and the wall time they took (the engine never reads clocks)."""

    def __init__(self, inner: CNSMT) -> None:
        self.inner = inner
        self.calls = 0
        self.seconds = 0.0

    def solve(self, problem: Problem, time_budget: float | None = None,
              seeds: Sequence[Mapping[str, float]] = (), *, work_budget: int | None = None) -> Result:
        start = time.perf_counter()
        try:
            return self.inner.solve(problem, time_budget, seeds, work_budget=work_budget)
        finally:
            self.calls += 1
            self.seconds += time.perf_counter() - start


def measure(agents: int, loss: float, seed: int, duration: float) -> dict[str, Any]:
    """One run of the example and its figures."""
    solvers: list[TimedSolver] = []

    def make(agent: int) -> TimedSolver:
        s = TimedSolver(CNSMT(seed=seed))
        solvers.append(s)
        return s

    start = time.perf_counter()
    out = run_freekick(agents, loss=loss, seed=seed, duration=duration, solver=make)
    wall = time.perf_counter() - start
    solver_s = sum(s.seconds for s in solvers)
    views = list(out.tasks.values())
    values = list(out.positions.values())
    award = 1.0
    return {
        "agents": agents, "loss": loss, "seed": seed, "duration_s": duration,
        "ticks": out.ticks,
        "engine_s": round(out.engine_time_s, 4),
        "ticks_per_s": round(out.ticks / out.engine_time_s, 1),
        "mean_tick_us": round(1e6 * out.engine_time_s / out.ticks, 1),
        "solver_calls": sum(s.calls for s in solvers),
        "solver_s": round(solver_s, 4),
        "ticks_per_s_without_solver": round(out.ticks / max(out.engine_time_s - solver_s, 1e-9), 1),
        "steady_ticks_per_s": None if out.steady_tick_s is None else round(1.0 / out.steady_tick_s, 1),
        "wall_s": round(wall, 3),
        "real_time_factor": round(duration / wall, 2),
        "messages": out.messages, "bytes": out.bytes,
        "coherent": bool(views) and all(v == views[0] for v in views) and len(views) == agents,
        "positions_agreed": bool(values) and all(v == values[0] for v in values),
        "violations": len(out.violations),
        "passed": len(out.passed_at) == 2,
        "decision_latency_s": round(max(out.decided_at.values()) - award, 3) if out.decided_at else None,
        "ended": set(out.final.values()) == {"Resume"},
    }


class _Separate:
    """The executor summand bounded on its own (no joint bound with the priorities)."""

    def __init__(self) -> None:
        self.inner = ExecutorNearBall()

    def evaluate(self, view: AssignmentView) -> float:
        return self.inner.evaluate(view)


def measure_allocation(agents: int, seed: int, repeat: int = 3) -> dict[str, Any]:
    """A* time and expansions for the free-kick plan: the joint bound as the engine runs it
    (idling allowed), and the joint bound versus separate bounds under the strict rule (every
    agent in an entry point). The free kick has a place for every agent, so idling never wins
    here, but each agent's idle choice is one more branch, which separate bounds cannot prune:
    with idling they do not finish 20 agents in half an hour."""
    program = free_kick_program()
    plan = next(p for p in program.plans() if p.name == "FreeKick")
    u = plan.utility
    separate = Plan(plan.name, plan.states, plan.entry_points, plan.transitions, plan.synchronisations,
                    Utility(u.priority_weight, (WeightedSummand(u.summands[0].weight, _Separate()),),
                            u.threshold), plan.precondition, plan.runtime_condition, plan.variables)
    pitch = make_pitch(agents, seed)

    class _World:
        world = pitch

    priority = role_priorities(program, {a: program.role(role_of(a)) for a in range(1, agents + 1)})
    row: dict[str, Any] = {"agents": agents}
    for label, candidate, idling in (("joint", plan, True), ("strict", plan, False), ("separate", separate, False)):
        best = None
        for _ in range(repeat):
            start = time.perf_counter()
            alloc = allocate([candidate], range(1, agents + 1), priority, context=_World(),  # type: ignore[arg-type]
                             allow_idling=idling)
            took = time.perf_counter() - start
            best = took if best is None else min(best, took)
        assert alloc is not None
        row[f"{label}_ms"] = round(1000 * best, 3)
        row[f"{label}_expanded"] = alloc.expanded
        row[f"{label}_utility"] = round(alloc.utility, 6)
    row["speedup"] = round(row["separate_ms"] / row["strict_ms"], 1)
    return row


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m alica.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--agents", type=int, nargs="+", default=[20],
                        help="team sizes to run (at least 4 each; default 20)")
    parser.add_argument("--loss", type=float, default=0.2, help="packet loss of the medium (default 0.2)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the pitch, medium and solvers")
    parser.add_argument("--duration", type=float, default=15.0, help="virtual seconds per run")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--allocation", action="store_true",
                        help="time the A* task allocation alone (joint versus separate bounds)")
    args = parser.parse_args(argv)
    if any(n < 4 for n in args.agents):
        parser.error("--agents: the free kick needs at least 4 agents")
    if not 0.0 <= args.loss < 1.0:
        parser.error(f"--loss must be in [0, 1), got {args.loss}")
    if args.duration <= 0:
        parser.error(f"--duration must be positive, got {args.duration}")
    if args.allocation:
        rows = [measure_allocation(n, args.seed) for n in args.agents]
        if args.json:
            print(json.dumps({"benchmark": "alica-allocation", "runs": rows}, indent=2))
        else:
            for r in rows:
                print(f"{r['agents']:3d} agents: joint bound {r['joint_ms']:9.2f} ms "
                      f"({r['joint_expanded']} expanded); strict rule: joint {r['strict_ms']:9.2f} ms "
                      f"({r['strict_expanded']} expanded), separate {r['separate_ms']:9.2f} ms "
                      f"({r['separate_expanded']} expanded); same utility: "
                      f"{r['joint_utility'] == r['strict_utility'] == r['separate_utility']}")
        return 0
    rows = []
    for n in args.agents:
        rows.append(measure(n, args.loss, args.seed, args.duration))
        if not args.json:
            r = rows[-1]
            print(f"{n:3d} agents: {r['ticks_per_s']:8.1f} ticks/s ({r['mean_tick_us']:.0f} us/tick), "
                  f"{r['ticks_per_s_without_solver']:8.1f} without {r['solver_calls']} solver calls, "
                  f"{r['steady_ticks_per_s']} once play resumed; real-time factor "
                  f"{r['real_time_factor']}; coherent={r['coherent']} violations={r['violations']} "
                  f"passed={r['passed']}")
    if args.json:
        print(json.dumps({"benchmark": "alica-engine", "runs": rows}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
