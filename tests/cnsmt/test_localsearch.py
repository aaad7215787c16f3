import numpy as np
import pytest

from cnsmt import Var
from cnsmt.cnf import negation_normal_form
from cnsmt.compiled import Program
from cnsmt.localsearch import Budget, RpropConfig, rprop
from cnsmt.membership import AtomTable, BoolNode, Conjunction, ConjunctionWithClauses, FormulaFitness, Literal
from cnsmt.terms import And, Or

x, y = Var("x", -10.0, 10.0), Var("y", -10.0, 10.0)


def table_for(*atoms):
    p = Program([x, y])
    return AtomTable(p, atoms, 1e-9)


def test_membership_follows_equations_6_7_to_6_14():
    t = table_for(x < y, x <= y, x == y)
    lits = [Literal(0, True), Literal(0, False), Literal(1, True), Literal(1, False), Literal(2, True), Literal(2, False)]
    obj = Conjunction(t, lits)
    X = np.array([[1.0, 2.0, 3.0], [2.0, 2.0, 1.0]])  # x < y, x == y, x > y
    _, m, holds = obj.block.memberships(X)
    np.testing.assert_allclose(m[0], [1.0, 0.0, -2.0])  # <*(x, y) = y - x
    np.testing.assert_allclose(m[1], [-1.0, 0.0, 2.0])  # not (x < y) is <=*(y, x)
    assert holds[0].tolist() == [True, False, False]  # strict: the boundary violates
    assert holds[1].tolist() == [False, True, True]  # non-strict: the boundary holds
    assert holds[2].tolist() == [True, True, False] and holds[3].tolist() == [False, False, True]
    assert holds[4].tolist() == [False, True, False] and holds[5].tolist() == [True, False, True]


def test_sum_conjunction_fitness_is_one_exactly_at_solutions():
    t = table_for(x + y > 3, x - y < -1)
    obj = Conjunction(t, [Literal(0, True), Literal(1, True)])
    fit, feas, grad, _ = obj.evaluate(np.array([[1.0, 0.0], [3.0, 0.0]]))
    assert fit[0] == 1.0 and feas[0] and not feas[1]
    assert fit[1] == pytest.approx(-3.0 - 1.0)  # both violated: the sum of min(0, m)
    np.testing.assert_allclose(grad[:, 1], [1.0 - 1.0, 1.0 + 1.0])  # gradient of the violated sum (6.18)


def test_rprop_finds_a_point_and_moves_only_free_variables():
    t = table_for(x * x + y * y < 1, x > 0.5)
    obj = Conjunction(t, [Literal(0, True), Literal(1, True)])
    lo, hi = np.array([-10.0, -10.0]), np.array([10.0, 10.0])
    X = np.array([[-9.0, 7.0, 3.0], [9.0, -4.0, 8.0]])
    res = rprop(obj, X, lo, hi, np.array([True, True]), RpropConfig(), Budget(1000, None))
    assert res.solution is not None and res.solution[0] > 0.5 and res.solution @ res.solution < 1
    X = np.array([[-9.0], [9.0]])
    res = rprop(obj, X, lo, hi, np.array([True, False]), RpropConfig(max_steps=50), Budget(1000, None))
    assert res.solution is None and X[1, 0] == 9.0  # y fixed: infeasible, and y never moved


def test_formula_fitness_takes_the_best_disjunct():
    f = And(Or(x > 5, y > 5), x + y < 100)
    nnf = negation_normal_form(f)
    t = table_for(*nnf.atoms)
    obj = FormulaFitness(t, nnf.literals, nnf.nodes)
    fit, feas, grad, _ = obj.evaluate(np.array([[4.0, 6.0], [1.0, 0.0]]))
    assert fit[0] == pytest.approx(-1.0) and not feas[0] and feas[1]
    assert grad[0, 0] == 1.0 and grad[1, 0] == 0.0  # only the best disjunct (x > 5) pulls


def test_conjunction_with_clauses_is_the_formula_fitness_of_its_cnf():
    # asserted x + y < 3 and the clauses (x > 5 or y > 5), (x <= 5 or x y > 1), (y > 5 or x y > 1):
    # atoms recur across clauses, so their adjoints add up on shared kernel roots
    t = table_for(x > 5, y > 5, x + y < 3, x * y > 1)
    lits = [Literal(2, True), Literal(0, True), Literal(1, True), Literal(0, False), Literal(3, True),
            Literal(1, True), Literal(3, True)]
    nodes = [BoolNode("lit", i) for i in range(7)] + [BoolNode("or", children=(1, 2)), BoolNode("or", children=(3, 4)),
                                                      BoolNode("or", children=(5, 6)),
                                                      BoolNode("and", children=(0, 7, 8, 9))]
    whole = FormulaFitness(t, lits, nodes)
    cw = ConjunctionWithClauses(t, lits[:1], [lits[1:3], lits[3:5], lits[5:7]])
    X = np.random.default_rng(0).uniform(-10.0, 10.0, (2, 200))
    X[:, 0] = [-4.0, 6.0]  # a solution: y > 5, x <= 5, x + y < 3 (x y = -24 fails, x <= 5 holds)
    fw, sw, gw, _ = whole.evaluate(X)
    fc, sc, gc, _ = cw.evaluate(X)
    np.testing.assert_allclose(fc, fw)
    assert sc.tolist() == sw.tolist() and sc[0] and 0 < sc.sum() < len(sc)
    np.testing.assert_allclose(gc, gw)
    # and the fitness's own gradient, by central differences away from solutions
    h = 1e-6
    for v in range(2):
        step = np.zeros_like(X)
        step[v] = h
        up, down = cw.evaluate(X + step)[0], cw.evaluate(X - step)[0]
        smooth = (up < 1.0) & (down < 1.0) & ~sc
        np.testing.assert_allclose(gc[v, smooth], (up - down)[smooth] / (2 * h), atol=1e-5)
    with pytest.raises(ValueError, match="at least one clause"):
        ConjunctionWithClauses(t, lits[:1], [])


def test_budget_counts_steps_and_config_is_validated():
    t = table_for(x * x < -1)  # infeasible: runs until patience
    obj = Conjunction(t, [Literal(0, True)])
    b = Budget(7, None)
    res = rprop(obj, np.zeros((2, 4)) + 3.0, np.full(2, -10.0), np.full(2, 10.0), np.ones(2, bool), RpropConfig(), b)
    assert res.solution is None and b.work == 7 and res.steps == 7
    with pytest.raises(ValueError):
        RpropConfig(eta_plus=0.9)
    with pytest.raises(ValueError):
        RpropConfig(initial_step=1.0, max_step=0.5)
