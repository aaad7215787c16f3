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
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Mapping, Sequence
from typing import Any

from cnsmt import CNSMT, Problem, Result

from alica.examples.freekick import run_freekick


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


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m alica.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--agents", type=int, nargs="+", default=[20],
                        help="team sizes to run (at least 4 each; default 20)")
    parser.add_argument("--loss", type=float, default=0.2, help="packet loss of the medium (default 0.2)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the pitch, medium and solvers")
    parser.add_argument("--duration", type=float, default=15.0, help="virtual seconds per run")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    args = parser.parse_args(argv)
    if any(n < 4 for n in args.agents):
        parser.error("--agents: the free kick needs at least 4 agents")
    if not 0.0 <= args.loss < 1.0:
        parser.error(f"--loss must be in [0, 1), got {args.loss}")
    if args.duration <= 0:
        parser.error(f"--duration must be positive, got {args.duration}")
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
