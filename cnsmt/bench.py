"""Benchmarks of chapter 10: ``python -m cnsmt.bench PROBLEM --n N ... --instances K --solver S``.

Problems: ``sat-sine`` (``--n`` are clause ratios m/n), ``allocation-3``, ``allocation-4``,
``allocation-5``, ``chain``, ``optimize`` (30 ms budget, reports utility against the Hungarian
optimum), plus ``junction`` (a vehicle's entry time and speed among ``n`` other vehicles, a few
milliseconds' budget), ``slots`` (the cooperative-intersection controller's query as a template
with ``n`` other vehicles, built once and bound to new constants and bounds for every call, under
a work budget; reports the gap to a dense-grid optimum), ``trivial`` (two variables: the per-call
overhead; ``--n`` ignored) and ``tick`` (the same two-variable problem solved again by one
solver, as an ALICA engine does each tick: lowering and last solution cached).
Solvers: ``cnsmt``, ``cnsmt-noip``, ``gsolver``, ``z3`` (qfnra-nlsat tactic) and ``z3-default``
when the optional extra is installed.

Times are wall-clock per ``solve`` call, lowering included; an unsolved instance counts with the
time it took (normally the time-out), so medians are lower bounds when instances fail. With
``--compare S2`` each instance is also solved by ``S2`` in the same process and ``ratio_median``
is the median of ``time(S2) / time(S)``: above 1 means ``S`` is faster; ``ratio_of_means`` is
``mean(time(S2)) / mean(time(S))``, the comparison of the dissertation's figures (averages),
which a few very slow instances dominate where the median ignores them. ``mean_ms`` is the mean
time of ``S``. ``false_solutions`` counts
SAT answers whose assignment fails an independent exact re-evaluation.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, NoReturn

import numpy as np

from . import instances
from .gsolver import GSolver
from .problem import DEFAULT_EQ_TOLERANCE, Problem, Result, Solver, verified
from .smt import CNSMT

PROBLEMS = ("sat-sine", "allocation-3", "allocation-4", "allocation-5", "chain", "optimize", "junction", "slots",
            "trivial", "tick")
SOLVERS = ("cnsmt", "cnsmt-noip", "gsolver", "z3", "z3-default")
OPTIMIZE_BUDGET_S = 0.030
JUNCTION_BUDGET_S = 0.005
SLOTS_WORK = 8  # work units per slot query: a probe and climbing rounds
MAX_SIZES = 1000  # values of --n in one command


@dataclass(frozen=True)
class Size:
    """What ``--n`` means for a problem and the sizes the bench can run (each instance builds and
    lowers in a few seconds at the largest; beyond that a command would seem to hang)."""

    what: str
    low: float
    high: float
    integer: bool = True
    low_open: bool = False

    def problem(self, n: float) -> str | None:
        shown = f"{int(n)}" if n.is_integer() else f"{n:g}"
        if self.integer and not n.is_integer():
            return f"{self.what} must be a whole number, got {shown}"
        if not (self.low < n if self.low_open else self.low <= n) or n > self.high:
            bounds = (f"{self.low:g}..{self.high:g}" if self.integer else
                      f"{'(' if self.low_open else '['}{self.low:g}, {self.high:g}]")
            return f"{self.what} must be in {bounds}, got {shown}"
        return None


#: ``--n`` per problem; ``trivial`` and ``tick`` ignore it.
SIZES = {
    "sat-sine": Size("the clause ratio m/n (n = 25 variables)", 0.0, 40.0, integer=False, low_open=True),
    "allocation-3": Size("the number of robots", 1, 50),
    "allocation-4": Size("the number of robots", 1, 50),
    "allocation-5": Size("the number of robots", 1, 50),
    "chain": Size("the chain's length", 2, 400),
    "optimize": Size("the number of robots", 1, 50),
    "junction": Size("the number of other vehicles", 0, 100),
    "slots": Size("the number of other vehicles", 0, 100),
}


class _Parser(argparse.ArgumentParser):
    """Errors are one line, ``PROG: --option: problem``, exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: {message.removeprefix('argument ')}\n")


@dataclass(frozen=True)
class Number:
    """The argparse type of a numeric option: finite, of ``kind``, at least ``low`` (more than it
    with ``low_open``); anything else is refused with the rule in the message."""

    kind: type
    low: float
    low_open: bool = False

    def __call__(self, text: str) -> Any:
        try:
            value = self.kind(text)
        except ValueError:
            value = None
        if value is None or not math.isfinite(value) or (value <= self.low if self.low_open else value < self.low):
            what = "an integer" if self.kind is int else "a finite number"
            raise argparse.ArgumentTypeError(f"must be {what} {'>' if self.low_open else '>='} {self.low:g}, "
                                             f"got {text!r}")
        return value


def make_solver(name: str, seed: int) -> Solver:
    if name == "cnsmt":
        return CNSMT(seed=seed, cache=False)
    if name == "cnsmt-noip":
        return CNSMT(seed=seed, interval_propagation=False, cache=False)
    if name == "gsolver":
        return GSolver(seed=seed, cache=False)
    if name in ("z3", "z3-default"):
        from .z3solver import Z3Solver

        return Z3Solver(tactic="qfnra-nlsat" if name == "z3" else None)
    raise ValueError(f"unknown solver {name!r}; choose from {', '.join(SOLVERS)}")


def make_instance(problem: str, n: float, rng: np.random.Generator) -> tuple[Problem, float | None]:
    """An instance and, for optimisation problems, its reference optimum."""
    if problem == "sat-sine":
        return instances.sat_sine(n, rng), None
    if problem.startswith("allocation-"):
        return instances.allocation(int(problem[-1]), int(n), rng), None
    if problem == "chain":
        return instances.chain(int(n), rng), None
    if problem == "optimize":
        return instances.optimize(int(n), rng)
    if problem == "junction":
        return instances.junction(int(n), rng)
    if problem in ("trivial", "tick"):
        return instances.trivial(rng), None
    raise ValueError(f"unknown problem {problem!r}; choose from {', '.join(PROBLEMS)}")


def budget_for(problem: str, timeout: float, budget: float | None = None) -> float:
    """The time budget per call: ``timeout``, or for the optimisation problems their fixed budget
    (30 ms, 5 ms) unless ``budget`` overrides it."""
    if problem in ("optimize", "junction") and budget is not None:
        return budget
    return {"optimize": OPTIMIZE_BUDGET_S, "junction": JUNCTION_BUDGET_S}.get(problem, timeout)


def run(problem: str, ns: Sequence[float], k: int, solver: str, seed: int, timeout: float,
        compare: str | None = None, progress: Callable[[str], None] | None = None,
        budget: float | None = None, work: int | None = None, rebuild: bool = False) -> dict:
    """Run the benchmark and return the JSON-ready report. ``work`` replaces the time budget by
    a work budget per call (deterministic results); ``slots`` always runs on one (default
    ``SLOTS_WORK``), and with ``rebuild`` compares against the same queries built afresh."""
    if problem == "slots":
        return _run_slots(ns, k, solver, seed, work or SLOTS_WORK, compare, progress, rebuild)
    limit = budget_for(problem, timeout, budget)
    key = "ratio" if problem == "sat-sine" else "n"
    rows = []
    for n in ns:
        times, other_times, ratios, utilities, optima = [], [], [], [], []
        solved = false = 0
        ticking = make_solver(solver, seed) if problem == "tick" else None
        for i in range(k):
            # "tick": one solver answers the same query again and again, as an ALICA engine does
            instance_seed = [seed, int(round(n * 1000)), 0 if ticking else i]
            prob, optimum = make_instance(problem, n, np.random.default_rng(instance_seed))
            res = _solve(ticking or make_solver(solver, seed + i), prob, limit, work)
            times.append(res.elapsed_s)
            if res.sat:
                assert res.assignment is not None
                ok, _ = verified(prob, res.assignment, DEFAULT_EQ_TOLERANCE)
                solved += ok
                false += not ok
                if res.utility is not None:
                    utilities.append(res.utility)
            if optimum is not None:
                optima.append(optimum)
            if compare is not None:
                # the same instance built again: a problem keeps its lowered form for every
                # solver, and the second solver must not be spared the lowering the first paid
                again, _ = make_instance(problem, n, np.random.default_rng(instance_seed))
                other = _solve(make_solver(compare, seed + i), again, limit, work)
                other_times.append(other.elapsed_s)
                ratios.append(other.elapsed_s / max(res.elapsed_s, 1e-9))
            if progress:
                progress(f"{problem} {key}={n:g} instance {i}: {res.status.value} in {res.elapsed_s * 1e3:.1f} ms")
        row = {key: n if key == "ratio" else int(n), "instances": k, "solved": solved,
               "median_ms": float(np.median(times) * 1e3), "p95_ms": float(np.percentile(times, 95) * 1e3),
               "mean_ms": float(np.mean(times) * 1e3), "false_solutions": false,
               "ratio_median": float(np.median(ratios)) if ratios else None,
               "ratio_of_means": float(np.mean(other_times) / max(np.mean(times), 1e-9)) if other_times else None}
        if problem in ("optimize", "junction"):
            row["utility_mean"] = float(np.mean(utilities)) if utilities else None
            row["optimum_mean"] = float(np.mean(optima)) if optima else None
        rows.append(row)
    return {"problem": problem, "solver": solver, "results": rows}


def _run_slots(ns: Sequence[float], k: int, solver: str, seed: int, work: int, compare: str | None,
               progress: Callable[[str], None] | None, rebuild: bool = False) -> dict:
    """The slot query as the controller asks it: per number ``n`` of other vehicles, one
    template and one solver, then ``k`` calls with new constants and bounds. The first call,
    which lowers the template and compiles its kernels, is timed apart (``first_call_ms``) and
    not counted. ``gap_*`` compare the utility with a dense grid's optimum over the bounds (a
    negative gap beats the grid). ``compare`` solves the same bound problems with another
    solver; ``rebuild`` instead solves each query built afresh with its numbers by the same
    solver (``ratio_median``: rebuilt time / template time, ``rebuilt_gap_mean``)."""
    rows = []
    for n in ns:
        template = instances.slots_template(int(n))
        answer = make_solver(solver, seed)
        other = make_solver(compare, seed) if compare else None
        first, _ = instances.slots_binding(template, int(n), np.random.default_rng([seed, int(n), 1 << 20]))
        first_ms = answer.solve(first, work_budget=work).elapsed_s * 1e3
        if other is not None:
            other.solve(first, work_budget=work)
        times, ratios, gaps, rebuilt_gaps = [], [], [], []
        solved = false = 0
        for i in range(k):
            prob, optimum = instances.slots_binding(template, int(n), np.random.default_rng([seed, int(n), i]))
            res = answer.solve(prob, work_budget=work)
            times.append(res.elapsed_s)
            if res.sat:
                assert res.assignment is not None and res.utility is not None
                ok, _ = verified(prob, res.assignment, DEFAULT_EQ_TOLERANCE)
                solved += ok
                false += not ok
                gaps.append(optimum - res.utility)
            if other is not None:
                ratios.append(other.solve(prob, work_budget=work).elapsed_s / max(res.elapsed_s, 1e-9))
            if rebuild:
                fresh = answer.solve(instances.slots_rebuilt(prob), work_budget=work)
                ratios.append(fresh.elapsed_s / max(res.elapsed_s, 1e-9))
                if fresh.sat and fresh.utility is not None:
                    rebuilt_gaps.append(optimum - fresh.utility)
            if progress:
                progress(f"slots n={int(n)} instance {i}: {res.status.value} in {res.elapsed_s * 1e3:.2f} ms")
        g = np.array(gaps) if gaps else None
        rows.append({"n": int(n), "instances": k, "solved": solved, "median_ms": float(np.median(times) * 1e3),
                     "p95_ms": float(np.percentile(times, 95) * 1e3), "false_solutions": false,
                     "ratio_median": float(np.median(ratios)) if ratios else None, "work": work,
                     "first_call_ms": first_ms,
                     "gap_mean": None if g is None else float(g.mean()),
                     "gap_p95": None if g is None else float(np.percentile(g, 95)),
                     "gap_max": None if g is None else float(g.max())})
        if rebuild:
            rows[-1]["rebuilt_gap_mean"] = float(np.mean(rebuilt_gaps)) if rebuilt_gaps else None
    return {"problem": "slots", "solver": solver, "results": rows}


def _solve(solver: Solver, problem: Problem, budget: float, work: int | None = None) -> Result:
    if work is not None:
        return solver.solve(problem, work_budget=work)
    return solver.solve(problem, time_budget=budget)


def parse_ns(values: Sequence[str], size: Size | None = None) -> list[float]:
    """``2 3 4``, or ranges ``2:10`` (inclusive) and ``1:10:0.5``; with ``size``, every value
    must be one the problem can run. An empty range (``5:1``) is an error, not no work."""
    out: list[float] = []
    for v in values:
        parts = v.split(":")
        try:
            nums = [float(p) for p in parts]
        except ValueError:
            nums = []
        if not 1 <= len(nums) <= 3 or not all(math.isfinite(x) for x in nums):
            raise argparse.ArgumentTypeError(f"--n: {v!r} is not a number or a range a:b[:step]")
        for x in nums[:2] if size is not None else ():
            problem = size.problem(x)
            if problem is not None:
                raise argparse.ArgumentTypeError(f"--n: {problem}")
        if len(nums) == 1:
            out.append(nums[0])
            continue
        start, stop = nums[0], nums[1]
        step = nums[2] if len(nums) == 3 else 1.0
        if step <= 0:
            raise argparse.ArgumentTypeError(f"--n: range {v!r} needs a positive step")
        if stop < start:
            raise argparse.ArgumentTypeError(f"--n: range {v!r} is empty (a:b needs a <= b)")
        if (stop - start) / step + len(out) >= MAX_SIZES:
            raise argparse.ArgumentTypeError(f"--n: {v!r} names more than {MAX_SIZES} sizes")
        out += list(np.arange(start, stop + step / 2, step))
    if size is not None:  # a step can land between whole numbers
        for x in out:
            problem = size.problem(float(x))
            if problem is not None:
                raise argparse.ArgumentTypeError(f"--n: {problem}")
    return [float(x) for x in out]


def _parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="python -m cnsmt.bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("problem", choices=PROBLEMS)
    ap.add_argument("--n", nargs="+", default=["2"], help="sizes (clause ratios for sat-sine); ranges a:b[:step]")
    ap.add_argument("--instances", type=Number(int, 1), default=5)
    ap.add_argument("--solver", default="cnsmt", choices=SOLVERS)
    ap.add_argument("--compare", choices=SOLVERS, help="second solver timed on the same instances")
    ap.add_argument("--seed", type=Number(int, 0), default=0)
    ap.add_argument("--timeout", type=Number(float, 0.0, low_open=True), default=10.0,
                    help="seconds per instance (not optimize/junction)")
    ap.add_argument("--budget", type=Number(float, 0.0, low_open=True),
                    help="seconds per call for optimize/junction (default 0.030/0.005)")
    ap.add_argument("--work", type=Number(int, 1), help="work budget per call instead of the time budget "
                                                         f"(deterministic; slots always uses one, default {SLOTS_WORK})")
    ap.add_argument("--rebuild", action="store_true",
                    help="slots: also solve each query built afresh (no template); ratio = rebuilt / template time")
    ap.add_argument("--json", action="store_true", help="print the report as JSON")
    ap.add_argument("--quiet", action="store_true", help="no per-instance progress on stderr")
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    ap = _parser()
    args = ap.parse_args(argv)
    try:
        ns = parse_ns(args.n, SIZES.get(args.problem))
    except argparse.ArgumentTypeError as e:
        ap.error(str(e))
    progress = None if args.quiet else (lambda msg: print(msg, file=sys.stderr, flush=True))
    try:
        report = run(args.problem, ns, args.instances, args.solver, args.seed, args.timeout, args.compare, progress,
                     args.budget, args.work, args.rebuild)
    except ImportError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except ValueError as e:  # e.g. z3 asked to solve a problem with sin
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        key = "ratio" if args.problem == "sat-sine" else "n"
        print(f"{report['problem']} with {report['solver']}" + (f" (ratio vs {args.compare})" if args.compare else ""))
        for r in report["results"]:
            extra = f"  ratio {r['ratio_median']:.2f}" if r["ratio_median"] is not None else ""
            if "utility_mean" in r and r["utility_mean"] is not None:
                extra += f"  utility {r['utility_mean']:.1f} (optimum {r['optimum_mean']:.1f})"
            if r.get("gap_mean") is not None:
                extra += (f"  gap mean {r['gap_mean']:.3f} p95 {r['gap_p95']:.3f} max {r['gap_max']:.3f}"
                          f"  first call {r['first_call_ms']:.1f} ms")
            print(f"{key}={r[key]:<6g} solved {r['solved']}/{r['instances']}  median {r['median_ms']:.2f} ms  "
                  f"p95 {r['p95_ms']:.2f} ms  false {r['false_solutions']}{extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
