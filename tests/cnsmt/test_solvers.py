import math
import sys

import numpy as np
import pytest

import cnsmt.smt
from cnsmt import CNSMT, GSolver, And, Not, Or, Problem, RpropConfig, Solver, Status, Var, cos, sin, sqrt
from cnsmt.exact import holds
from cnsmt.instances import allocation, chain, sat_sine
from cnsmt.seeds import rank_by_support

x, y = Var("x", -10.0, 10.0), Var("y", -10.0, 10.0)
SOLVERS = [CNSMT(seed=3), CNSMT(seed=3, interval_propagation=False), GSolver(seed=3)]


def check_sat(problem, result):
    assert result.status is Status.SAT
    assert holds(problem.constraint, result.assignment, 1e-9)
    assert all(v.lo <= result.assignment[v.name] <= v.hi for v in problem.variables)


@pytest.mark.parametrize("solver", SOLVERS, ids=lambda s: f"{s.name}")
def test_solvers_satisfy_nonlinear_disjunctive_problems(solver):
    assert isinstance(solver, Solver)
    problems = [
        Problem(Or(sqrt(x * x + y * y) < 2, x > 8)),
        Problem(And(x * y > 2, x + y < 3.5, x - y < 1, sin(x) > 0)),
        Problem(And(Or(x < -5, x > 5), Or(y < -5, y > 5), cos(x + y) > 0.9)),
        Problem(And(x == y * y, y > 1.5)),
    ]
    for p in problems:
        check_sat(p, solver.solve(p, work_budget=20_000))


def test_cnsmt_proves_unsat_by_interval_propagation_only():
    p = Problem(And(x * x + y * y < 1, x > 2))
    r = CNSMT(seed=0).solve(p, work_budget=1000)
    assert r.status is Status.UNSAT and r.assignment is None
    # without intervals the incomplete search cannot prove it: unknown, never a false unsat
    r = CNSMT(seed=0, interval_propagation=False).solve(p, work_budget=1000)
    assert r.status is Status.UNKNOWN
    q = Problem(Or(And(x > 1, x < 0), And(y > 1, y < 0)))  # propositionally fine, theory-infeasible
    assert CNSMT(seed=0).solve(q, work_budget=1000).status is Status.UNSAT


def test_unsafe_theory_conflicts_never_become_a_false_unsat():
    # satisfiable, but the crippled local search misses both tiny regions: its failures are
    # learned as unsafe clauses, the propositional level runs out, and instead of answering
    # UNSAT the solver deletes the unsafe conclusions and searches on until the budget ends
    z = Var("z", 0.0, 1000.0)
    p = Problem(Or((z - 500.3) ** 2 < 1e-8, (z - 200.7) ** 2 < 1e-8))
    crippled = CNSMT(seed=0, interval_propagation=False, rprop=RpropConfig(max_steps=2, patience=1))
    r = crippled.solve(p, work_budget=300)
    assert r.status is Status.UNKNOWN
    assert r.stats["theory_conflicts"] > 0 and r.stats["unsafe_deletions"] > 0


def test_results_are_a_pure_function_of_problem_seeds_and_seed_with_a_work_budget():
    p = allocation(5, 4, np.random.default_rng(2))
    a = CNSMT(seed=5, cache=False).solve(p, work_budget=5000)
    b = CNSMT(seed=5, cache=False).solve(p, work_budget=5000)
    assert a.status is Status.SAT and a.assignment == b.assignment and a.stats == b.stats
    c = CNSMT(seed=6, cache=False).solve(p, work_budget=5000)
    check_sat(p, c)
    g1, g2 = GSolver(seed=1, cache=False).solve(p, work_budget=5000), GSolver(seed=1, cache=False).solve(p, work_budget=5000)
    assert g1.assignment == g2.assignment


def test_benchmark_problems_are_solved_with_exact_solutions():
    rng = np.random.default_rng(4)
    for p in (allocation(5, 6, rng), allocation(4, 5, rng), allocation(3, 5, rng), chain(5, rng), sat_sine(2, rng)):
        check_sat(p, CNSMT(seed=0).solve(p, work_budget=20_000))


def test_clause_searches_start_inside_the_literals_interval_boxes():
    # allocation 10.5: each robot's clause "near one of the locations"; seeds drawn in each
    # literal's own box (its location's 2 eps square) satisfy the clause at once, where seeds
    # from the whole 10 km square need Rprop steps to reach a location; and since the robots'
    # clauses share no variable, one probe moves the other robots into staggered boxes too
    # (joint seeds), closing most clauses in one decision instead of one clause per decision
    for i in range(3):
        p = allocation(5, 8, np.random.default_rng([7, i]))
        with_ip = CNSMT(seed=i, cache=False).solve(p, work_budget=20_000)
        without = CNSMT(seed=i, interval_propagation=False, cache=False).solve(p, work_budget=20_000)
        check_sat(p, with_ip)
        check_sat(p, without)
        assert with_ip.stats["clause_searches"] <= 2 and with_ip.stats["ls_steps"] <= 1
        assert without.stats["clause_searches"] == 8
        assert without.stats["ls_steps"] >= 3 * without.stats["clause_searches"]


def test_seeds_and_cache_start_the_search_at_previous_solutions():
    p = Problem(And((x - 3.3) ** 2 + (y + 1.2) ** 2 < 0.01))
    shared = {"x": 3.31, "y": -1.19}
    for s in (CNSMT(seed=0), GSolver(seed=0)):
        r = s.solve(p, work_budget=1000, seeds=[shared])
        assert r.assignment == shared  # the seed already satisfies: returned as is
    solver = CNSMT(seed=0)
    first = solver.solve(p, work_budget=5000)
    again = solver.solve(p, work_budget=5000)
    assert again.assignment == first.assignment and again.stats["ls_steps"] == 0


def test_most_supported_shared_seed_comes_first():
    vs = [np.array([1.0, 1.0]), np.array([5.0, 5.0]), np.array([5.01, 5.0]), np.array([4.99, 5.0])]
    ranked = rank_by_support(vs, np.array([10.0, 10.0]))
    np.testing.assert_allclose(ranked[0], [5.0, 5.0])
    assert len(ranked) == 2


def test_agents_with_different_seeds_agree_when_seeded_with_a_shared_solution():
    p = allocation(5, 3, np.random.default_rng(9))
    proposal = CNSMT(seed=1).solve(p, work_budget=20_000).assignment
    others = [CNSMT(seed=k, cache=False).solve(p, work_budget=20_000, seeds=[proposal]).assignment for k in (2, 3)]
    assert others == [proposal, proposal]


def test_bad_seeds_and_budgets_are_rejected_clearly():
    p = Problem(x < 1)
    with pytest.raises(ValueError, match="seed 0: value of 'x' is not finite"):
        CNSMT().solve(p, seeds=[{"x": math.nan}])
    with pytest.raises(ValueError, match="work_budget"):
        CNSMT().solve(p, work_budget=0)
    with pytest.raises(ValueError, match="time_budget"):
        GSolver().solve(p, time_budget=-1)
    with pytest.raises(ValueError, match="guard_seeds >= 0.*got 1, 64, -1, 32, 20"):
        CNSMT(guard_seeds=-1)


def test_optimisation_keeps_the_best_utility_over_propositional_solutions():
    # maximise x + y on two disjoint discs: the better disc is found and its optimum approached
    p = Problem(Or((x - 2) ** 2 + (y - 2) ** 2 < 1, (x + 5) ** 2 + (y + 5) ** 2 < 1), utility=x + y)
    r = CNSMT(seed=0).solve(p, work_budget=3000)
    check_sat(p, r)
    assert 4 + math.sqrt(2) - 0.3 < r.utility <= 4 + math.sqrt(2)  # the better disc, near its optimum
    assert r.stats["solutions"] >= 1


def test_a_constant_non_finite_utility_is_rejected_when_the_problem_is_built():
    for bad in (math.nan, math.inf, -math.inf):
        with pytest.raises(ValueError, match=f"utility is the constant {bad!r}; it must be finite"):
            Problem(x < 1, utility=bad)


@pytest.mark.parametrize("solver", [CNSMT(seed=0), CNSMT(seed=0, interval_propagation=False), GSolver(seed=0)])
def test_a_point_where_the_utility_is_undefined_is_no_solution(solver):
    # sqrt(y - 2) is NaN for y < 2: the solver must look where the utility is defined (y >= 2) ...
    p = Problem(And(x > 0.5, y > -3), utility=sqrt(y - 2) - x)
    r = solver.solve(p, work_budget=400)
    check_sat(p, r)
    assert r.assignment["y"] >= 2 and math.isfinite(r.utility)
    # ... and where it is defined nowhere, say UNKNOWN (no bare assertion of the search's state)
    nowhere = Problem(And(x > 0.5, y > -3), utility=sqrt(-3 - y) + x)
    r = solver.solve(nowhere, work_budget=200)
    assert r.status is Status.UNKNOWN and r.assignment is None and r.utility is None


def test_a_solution_failing_the_exact_check_is_never_returned(monkeypatch):
    monkeypatch.setattr(cnsmt.smt, "verified", lambda problem, point, tol: (False, None))
    r = CNSMT(seed=0).solve(Problem(And(x > 0.3, Not(y > 2))), work_budget=300)
    assert r.status is Status.UNKNOWN and r.assignment is None


def test_constant_problems():
    assert CNSMT().solve(Problem(True, variables=[x]), work_budget=10).status is Status.SAT
    assert CNSMT().solve(Problem(False, variables=[x]), work_budget=10).status is Status.UNSAT
    assert GSolver().solve(Problem(False, variables=[x]), work_budget=10).status is Status.UNSAT


def test_z3_solver_reports_a_clear_error_without_z3(monkeypatch):
    import cnsmt.z3solver as zs

    monkeypatch.setitem(sys.modules, "z3", None)
    with pytest.raises(ImportError, match="pip install"):
        zs.Z3Solver()


def test_z3_solver_behind_the_interface():
    pytest.importorskip("z3")  # optional extra; the adapter is not a core component
    from cnsmt import UnsupportedByZ3, Z3Solver

    p = Problem(And(x * y > 2, x + y < 3.5, Or(x < 0, sqrt(x) > 0.5)))
    r = Z3Solver().solve(p, time_budget=5)
    check_sat(p, r)
    assert Z3Solver().solve(Problem(And(x * x + y * y < 1, x > 2)), time_budget=5).status is Status.UNSAT
    with pytest.raises(UnsupportedByZ3, match="sin"):
        Z3Solver().solve(Problem(sin(x) > 0))


@pytest.mark.parametrize("make", [lambda: CNSMT(seed=0, cache=False), lambda: GSolver(seed=0)], ids=["cnsmt", "gsolver"])
def test_a_dropped_problem_is_freed_without_the_cycle_collector(make):
    # problems, their lowered forms and kernels hold no reference cycle: a bench or a caller
    # dropping a solved problem frees its thousands of lowered nodes at once, instead of
    # leaving them to the cyclic collector's full passes (measured at 15 ms each, more than a
    # small query); the garbage collector stays off while the objects die
    import gc
    import weakref

    gc.collect()
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        problem = allocation(5, 4, np.random.default_rng(3))
        solver = make()
        result = solver.solve(problem, work_budget=400)
        assert result.status is Status.SAT
        lowered = next(v for k, v in problem._memo.items() if k[0] == "lowered")
        alive = [weakref.ref(problem), weakref.ref(lowered), weakref.ref(lowered.program),
                 weakref.ref(lowered.all_atoms.kernel)]
        del problem, solver, result, lowered
        assert [r() is None for r in alive] == [True] * len(alive)
    finally:
        if was_enabled:
            gc.enable()


def test_interval_propagation_refutes_focused_clause_searches_in_chains(monkeypatch):
    # the clause "some node near the base": with the chain's links asserted, moving only the
    # nodes that could reach the base (the others at the model) is provably hopeless, so the
    # clause search moves everything at once instead of failing its focused attempts first
    refuted, steps = [], []
    for i in range(3):
        r = CNSMT(seed=i, cache=False).solve(chain(8, np.random.default_rng([5, i])), work_budget=20_000)
        check_sat(chain(8, np.random.default_rng([5, i])), r)
        refuted.append(r.stats["ip_refutations"])
        steps.append(r.stats["ls_steps"])
    monkeypatch.setattr(cnsmt.smt._Search, "_refuted", lambda self, asserted, clause, mask: False)
    unrefuted = [CNSMT(seed=i, cache=False).solve(chain(8, np.random.default_rng([5, i])), work_budget=20_000)
                 for i in range(3)]
    assert all(k >= 1 for k in refuted)
    assert all(u.status is Status.SAT for u in unrefuted)
    assert sum(steps) * 3 < sum(u.stats["ls_steps"] for u in unrefuted)


def test_guarded_clause_searches_close_clauses_without_opening_others():
    # 3-SAT-sine at ratio 3, whose literals interval propagation cannot aim at (below sines):
    # a clause search holding only the asserted literals breaks clauses the model satisfied,
    # which later decisions must close again (14-24 decisions); the guarded search of the first
    # decision closes every open clause at once while keeping the others (with or without
    # interval propagation). Where guarded searches keep failing (ratio 10), the whole-formula
    # attempt fails once and the guarded ones stop after GUARD_SLACK + 1.
    for i in range(3):
        p = sat_sine(3, np.random.default_rng([9, i]))
        guarded = CNSMT(seed=i, cache=False).solve(p, work_budget=20_000)
        no_ip = CNSMT(seed=i, cache=False, interval_propagation=False).solve(p, work_budget=20_000)
        plain = CNSMT(seed=i, cache=False, guard_seeds=0).solve(p, work_budget=20_000)
        for r in (guarded, no_ip, plain):
            check_sat(p, r)
        assert guarded.stats["guarded_searches"] == 1 and guarded.stats["whole_failures"] == 0
        assert guarded.stats["decisions"] == 1 and no_ip.stats["guarded_searches"] >= 1
        assert plain.stats["guarded_searches"] == 0 and plain.stats["decisions"] >= 10
        assert 4 * guarded.stats["ls_steps"] <= plain.stats["ls_steps"]
    p = sat_sine(10, np.random.default_rng([9, 0]))
    tight = CNSMT(seed=0, cache=False).solve(p, work_budget=20_000)
    check_sat(p, tight)
    assert tight.stats["whole_failures"] == 1
    assert tight.stats["guarded_failures"] == tight.stats["guarded_searches"] == cnsmt.smt.GUARD_SLACK + 1
    assert tight.stats["decisions"] >= 10


@pytest.mark.parametrize("ip", [True, False], ids=["ip", "no-ip"])
def test_clauses_interval_reasoning_can_aim_at_get_no_guarded_search(ip):
    # chains and allocations are polynomial: their literals narrow the box (with propagation,
    # the decision's probe seeds go into each literal's box), so their clause searches stay the
    # focused ones, with and without interval propagation alike
    for p in (chain(8, np.random.default_rng([5, 0])), allocation(4, 6, np.random.default_rng([5, 1]))):
        r = CNSMT(seed=0, cache=False, interval_propagation=ip).solve(p, work_budget=20_000)
        check_sat(p, r)
        assert r.stats["clause_searches"] >= 1 and r.stats["guarded_searches"] == 0
