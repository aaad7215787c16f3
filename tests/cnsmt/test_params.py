"""Problems with parameters: built once, bound to new constants and bounds for every solve."""

import math

import numpy as np
import pytest

import cnsmt.lowering
from cnsmt import CNSMT, GSolver, And, Or, Param, Problem, Status, Var, min_, sin, sqrt
from cnsmt.compiled import Kernel
from cnsmt.exact import holds, value
from cnsmt.instances import slots_binding, slots_template, travel_time
from cnsmt.problem import verified

x, y = Var("x", -10.0, 10.0), Var("y", -10.0, 10.0)
a, b, c = Param("a"), Param("b"), Param("c")


def template_terms(pa, pb, pc):
    """One problem's terms with whatever stands for the constants: parameters or numbers."""
    constraint = And(Or((x - pa) ** 2 + y * y < pb, x > pa + 5), y < pc * x + sin(pa * y), sqrt(pb + x * x) > pc)
    return constraint, -(x - pc) ** 2 - y * y + min_(pa, y)


TEMPLATE = Problem(*template_terms(a, b, c))
BINDINGS = [(1.0, 2.0, 0.5), (3.0, 0.5, -1.0), (-2.0, 4.0, 2.0), (0.25, 9.0, 0.0)]


def test_template_lists_its_parameters_and_binds_cheaply():
    assert TEMPLATE.parameter_names == ("a", "b", "c") and not TEMPLATE.bound
    bound = TEMPLATE.bind(a=1.0, b=2.0, c=0.5)
    assert bound.bound and dict(bound.values) == {"a": 1.0, "b": 2.0, "c": 0.5}
    assert bound.template is TEMPLATE and bound.constraint is TEMPLATE.constraint
    assert bound.bind({"a": 3.0, "b": 1.0, "c": 0.0}).values["a"] == 3.0  # rebinding starts from the template
    assert Param("a") is a  # hash-consed by name: a rebuilt template is the same object
    assert Problem(*template_terms(a, b, c)).constraint is TEMPLATE.constraint


def test_exact_evaluation_of_a_binding_equals_the_problem_built_with_numbers():
    rng = np.random.default_rng(0)
    for va, vb, vc in BINDINGS:
        bound = TEMPLATE.bind(a=va, b=vb, c=vc)
        fresh = Problem(*template_terms(va, vb, vc))
        for _ in range(50):
            point = {"x": float(rng.uniform(-10, 10)), "y": float(rng.uniform(-10, 10))}
            ok, u = verified(bound, point, 1e-9)
            assert ok == holds(fresh.constraint, point, 1e-9)
            assert ok == holds(TEMPLATE.constraint, point, 1e-9, params=bound.values)
            if ok:
                assert u == value(fresh.utility, point)  # the same float operations, bit for bit


def test_compiled_kernels_of_a_binding_match_the_numeric_problem():
    # values and gradients of every atom at many points, template against the numeric build
    rng = np.random.default_rng(1)
    X = rng.uniform(-3, 3, (2, 40))
    for va, vb, vc in BINDINGS:
        bound = TEMPLATE.bind(a=va, b=vb, c=vc)
        fresh = Problem(*template_terms(va, vb, vc))
        lows = [cnsmt.lowering.lower(p, 1e-9) for p in (bound, fresh)]
        lows[0].program.set_parameters(bound.parameter_values)
        assert [str(t) for t in lows[0].table.atoms] != [str(t) for t in lows[1].table.atoms]  # really different builds
        with np.errstate(all="ignore"):
            (_, m0, _), (_, m1, _) = (low.all_atoms.memberships(X) for low in lows)
            m0, m1 = m0.copy(), m1.copy()
            g0, g1 = (low.all_atoms.gradient(np.ones((len(low.table.atoms), 40))).copy() for low in lows)
        np.testing.assert_allclose(m0, m1, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(g0, g1, rtol=1e-9, atol=1e-9)


def test_solving_bindings_gives_the_answers_of_fresh_problems_and_lowers_once(monkeypatch):
    lowerings, kernels = [], []
    real_lower, real_init = cnsmt.lowering.lower, Kernel.__init__
    monkeypatch.setattr(cnsmt.lowering, "lower", lambda p, tol: lowerings.append(p) or real_lower(p, tol))
    monkeypatch.setattr(Kernel, "__init__", lambda self, *args: kernels.append(1) or real_init(self, *args))
    template = Problem(*template_terms(Param("pa"), Param("pb"), Param("pc")))
    results = []
    for i, (va, vb, vc) in enumerate(BINDINGS * 2):
        solver = CNSMT(seed=3, cache=False)  # a new solver each time: the template keeps its lowering
        results.append(solver.solve(template.bind(pa=va, pb=vb, pc=vc), work_budget=3000))
        if i == len(BINDINGS) - 1:
            compiled = len(kernels)
    assert len(lowerings) == 1 and len(kernels) == compiled  # the second round compiled nothing
    for (va, vb, vc), r, again in zip(BINDINGS, results, results[len(BINDINGS):]):
        fresh = Problem(*template_terms(va, vb, vc))
        f = CNSMT(seed=3, cache=False).solve(fresh, work_budget=3000)
        assert r.status is f.status is Status.SAT
        assert holds(fresh.constraint, r.assignment, 1e-9) and holds(fresh.constraint, f.assignment, 1e-9)
        assert r.utility == pytest.approx(f.utility, abs=1e-3 * (1 + abs(f.utility)))
        assert again.assignment == r.assignment and again.stats == r.stats  # deterministic per binding


def test_bounds_replace_the_declared_domain_for_one_binding():
    t = Var("t", 0.0, 100.0)
    p = Problem(And(t > Param("early"), t * t < 400.0), utility=-t)
    narrow = p.bind(early=2.0, bounds={"t": (5.0, 7.0)})
    r = CNSMT(seed=0).solve(narrow, work_budget=500)
    assert r.status is Status.SAT and 5.0 <= r.assignment["t"] <= 7.0 and r.assignment["t"] == pytest.approx(5.0)
    assert narrow.domains == ((5.0, 7.0),) and p.domains == ((0.0, 100.0),)
    assert not verified(narrow, {"t": 4.0}, 1e-9)[0] and verified(p.bind(early=2.0), {"t": 4.0}, 1e-9)[0]
    wide = p.bind(early=-50.0, bounds={"t": (-30.0, 30.0)})  # bounds may reach beyond the domain
    r = GSolver(seed=0).solve(wide, work_budget=3000)
    assert r.status is Status.SAT and r.assignment["t"] < 0.0
    # interval propagation proves infeasibility under a binding and not under another
    assert CNSMT(seed=0).solve(p.bind(early=25.0), work_budget=500).status is Status.UNSAT


def test_parameter_errors_are_named():
    with pytest.raises(ValueError, match=r"no value for parameters \['c'\]"):
        TEMPLATE.bind(a=1.0, b=2.0)
    with pytest.raises(ValueError, match="'d' is not a parameter of the problem"):
        TEMPLATE.bind(a=1.0, b=2.0, c=3.0, d=4.0)
    with pytest.raises(ValueError, match="'x' is a variable, not a parameter; give its range as bounds"):
        TEMPLATE.bind(a=1.0, b=2.0, c=3.0, x=4.0)
    with pytest.raises(ValueError, match="parameter 'a' must be finite, got nan"):
        TEMPLATE.bind(a=math.nan, b=2.0, c=3.0)
    with pytest.raises(ValueError, match="parameter 'b' must be a number, got str"):
        TEMPLATE.bind(a=1.0, b="2", c=3.0)
    with pytest.raises(ValueError, match=r"given twice"):
        TEMPLATE.bind({"a": 1.0}, a=1.0, b=2.0, c=3.0)
    with pytest.raises(ValueError, match=r"bounds for 'x' need lo <= hi, got \(3.0, 1.0\)"):
        TEMPLATE.bind(a=1.0, b=2.0, c=3.0, bounds={"x": (3.0, 1.0)})
    with pytest.raises(ValueError, match="bounds for 'z', which is not a variable"):
        TEMPLATE.bind(a=1.0, b=2.0, c=3.0, bounds={"z": (0.0, 1.0)})
    with pytest.raises(ValueError, match="must be a pair"):
        TEMPLATE.bind(a=1.0, b=2.0, c=3.0, bounds={"x": 1.0})
    with pytest.raises(ValueError, match="parameters without values.*bind"):
        CNSMT().solve(TEMPLATE)
    with pytest.raises(ValueError, match="parameters without values"):
        GSolver().solve(TEMPLATE)
    with pytest.raises(ValueError, match=r"\['x'\] name both a variable and a parameter"):
        Problem(x < Param("x"))
    with pytest.raises(ValueError, match="parameter name"):
        Param("")
    with pytest.raises(KeyError, match="no value for parameter 'a'"):
        holds(TEMPLATE.constraint, {"x": 0.0, "y": 0.0})


def test_the_slot_query_template_against_its_grid_optimum():
    template = slots_template(6)
    assert len(template.parameters) == 4 + 4 * 6 and template.names == ("t", "v")
    solver = CNSMT(seed=0, cache=False)
    for i in range(4):
        problem, optimum = slots_binding(template, 6, np.random.default_rng([11, i]))
        r = solver.solve(problem, work_budget=60)
        assert r.status is Status.SAT and verified(problem, r.assignment, 1e-9)[0]
        assert r.utility > optimum - 0.5  # near the dense grid's optimum (which it may beat)
    # the travel time term: accelerate from v to vc at acc, then cruise
    t = travel_time(100.0, 5.0, 2.0, 15.0)
    assert value(t, {}) == pytest.approx(5.0 + (100.0 - 50.0) / 15.0)


def test_z3_solves_a_binding():
    pytest.importorskip("z3")  # optional extra
    from cnsmt import Z3Solver

    r = Z3Solver().solve(Problem(And(x * x < Param("r"), x > Param("s"))).bind(r=4.0, s=1.0, bounds={"x": (0, 3)}),
                         time_budget=5)
    assert r.status is Status.SAT and 1.0 < r.assignment["x"] < 2.0


def test_solvers_sharing_a_lowering_cache_lower_a_rebuilt_template_once(monkeypatch):
    """Agents that each rebuild the same template and solve it with their own solver: with one
    shared LoweringCache the template is lowered once for all of them, and every answer is the
    one a solver of its own gives."""
    lowered = []
    real = cnsmt.lowering.lower
    monkeypatch.setattr(cnsmt.lowering, "lower", lambda *args: lowered.append(args) or real(*args))
    shared = cnsmt.LoweringCache(size=4)
    for i, (va, vb, vc) in enumerate(BINDINGS):
        problem = Problem(*template_terms(a, b, c)).bind(a=va, b=vb, c=vc)   # rebuilt by each agent
        answer = CNSMT(seed=i, lowerings=shared, cache=False).solve(problem, work_budget=20)
        alone = CNSMT(seed=i, cache=False).solve(Problem(*template_terms(a, b, c)).bind(a=va, b=vb, c=vc),
                                                 work_budget=20)
        assert (answer.status, answer.assignment, answer.utility) == (alone.status, alone.assignment, alone.utility)
    assert len(lowered) == 1 + len(BINDINGS)                   # once shared, once per lone solver
