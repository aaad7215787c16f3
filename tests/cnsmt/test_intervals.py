import numpy as np
import pytest

from cnsmt import Var, abs_, cos, exp, log, max_, min_, sin, sqrt, tan
from cnsmt.compiled import Program
from cnsmt.intervals import IntervalPropagator

x, y = Var("x", -50.0, 50.0), Var("y", -50.0, 50.0)
OPS = {
    "lin": 3 * x - 2 * y + 1, "mul": x * y, "div": x / y, "sqr": x ** 2, "cube": x ** 3, "pow-frac": abs_(x) ** 1.5,
    "pow-neg": x ** -2, "sqrt": sqrt(x), "sin": sin(x), "cos": cos(x), "tan": tan(x), "exp": exp(x / 10),
    "log": log(x), "abs": abs_(x), "min": min_(x, y), "max": max_(x, y),
}


@pytest.mark.parametrize("name", sorted(OPS))
def test_forward_intervals_contain_every_sampled_value(name):
    t = OPS[name]
    p = Program([x, y])
    root = p.node_of(t)
    ip = IntervalPropagator(p)
    k = p.kernel([root])
    rng = np.random.default_rng(3)
    for _ in range(200):
        lo = rng.uniform(-8, 8, 2)
        hi = lo + rng.choice([1e-3, 0.5, 3.0, 10.0], 2)
        L, H = ip.ranges(lo, hi, [root])
        X = lo[:, None] + (hi - lo)[:, None] * np.concatenate([rng.random((2, 62)), [[0, 1], [0, 1]]], axis=1)
        with np.errstate(all="ignore"):
            v = k.forward(X)[k.root_rows[0]]
        v = v[np.isfinite(v)]
        assert np.all(v >= L[root]) and np.all(v <= H[root]), (name, lo, hi, L[root], H[root])


def test_sin_and_cos_use_periodicity():
    p = Program([x, y])
    s, c = p.node_of(sin(x)), p.node_of(cos(x))
    ip = IntervalPropagator(p)
    L, H = ip.ranges(np.array([0.1, 0.0]), np.array([1.0, 0.0]), [s, c])
    assert L[s] == pytest.approx(np.sin(0.1)) and H[s] == pytest.approx(np.sin(1.0))  # monotone part
    assert L[c] == pytest.approx(np.cos(1.0)) and H[c] == pytest.approx(np.cos(0.1))
    L, H = ip.ranges(np.array([1.0, 0.0]), np.array([2.0, 0.0]), [s])
    assert H[s] == 1.0 and L[s] == pytest.approx(np.sin(1.0))  # contains pi/2


def test_propagation_narrows_the_box_as_in_the_dissertation_example():
    # sqrt(x^2 + y^2) < 2 with x in [0, 18], y in [0, 12] gives x, y in [0, 2] (section 6.5.3)
    a, b = Var("a", 0.0, 18.0), Var("b", 0.0, 12.0)
    p = Program([a, b])
    root = p.node_of(2 - sqrt(a ** 2 + b ** 2))  # the atom's d = rhs - lhs must be >= 0
    box = IntervalPropagator(p).propagate(np.array([0.0, 0.0]), np.array([18.0, 12.0]), [root],
                                          np.array([0.0]), np.array([np.inf]))
    assert box is not None
    np.testing.assert_allclose(box[1], [2.0, 2.0], rtol=1e-9)
    assert np.all(box[0] == 0.0)


def test_empty_interval_proves_infeasibility():
    p = Program([x, y])
    r1, r2 = p.node_of(1 - (x * x + y * y)), p.node_of(x - 2)  # x^2 + y^2 <= 1 and x >= 2
    out = IntervalPropagator(p).propagate(np.array([-10.0, -10.0]), np.array([10.0, 10.0]), [r1, r2],
                                          np.zeros(2), np.full(2, np.inf))
    assert out is None


def test_literal_boxes_propagate_each_root_on_its_own():
    # three disjuncts around different points plus one impossible in the box: each box is what
    # propagating that literal alone gives, not their intersection
    p = Program([x, y])
    centres = [(10.0, 5.0), (-20.0, 30.0), (0.0, -40.0)]
    roots = [p.node_of(4 - ((x - cx) ** 2 + (y - cy) ** 2)) for cx, cy in centres]  # within 2 of a centre
    roots.append(p.node_of(x - 60))  # x >= 60: outside x's domain [-50, 50]
    ip = IntervalPropagator(p)
    lo, hi = np.full(2, -50.0), np.full(2, 50.0)
    blo, bhi, possible = ip.literal_boxes(lo, hi, roots, np.zeros(4), np.full(4, np.inf))
    assert blo.shape == (2, 4) and possible.tolist() == [True, True, True, False]
    for j, (cx, cy) in enumerate(centres):
        np.testing.assert_allclose(blo[:, j], [cx - 2, cy - 2], atol=1e-6)
        np.testing.assert_allclose(bhi[:, j], [cx + 2, cy + 2], atol=1e-6)
        one = IntervalPropagator(p, max_rounds=1).propagate(lo, hi, [roots[j]], np.zeros(1), np.full(1, np.inf))
        assert one is not None
        np.testing.assert_array_equal(blo[:, j], one[0])
        np.testing.assert_array_equal(bhi[:, j], one[1])


def test_each_literal_is_propagated_with_the_shared_roots_in_its_own_copy():
    # shared: x + y <= 4 (x, y >= 0 from the box); alone each literal is possible in the box,
    # with the shared root x >= 5 and x^2 >= 20 are not, y >= 3 is; the same answers as one
    # propagation of the shared roots and that literal, per literal
    p = Program([x, y])
    shared = [p.node_of(4 - (x + y))]
    roots = [p.node_of(x - 5), p.node_of(y - 3), p.node_of(x * x - 20)]
    ip = IntervalPropagator(p)
    lo, hi = np.zeros(2), np.full(2, 10.0)
    alone = ip.literal_boxes(lo, hi, roots, np.zeros(3), np.full(3, np.inf))[2]
    joint = ip.each_with(lo, hi, shared, np.zeros(1), np.full(1, np.inf), roots, np.zeros(3), np.full(3, np.inf), 4)
    assert alone.tolist() == [True, True, True]
    assert joint.tolist() == [False, True, False]
    for r, ok in zip(roots, joint):
        one = ip.propagate(lo, hi, [*shared, r], np.zeros(2), np.full(2, np.inf))
        assert (one is not None) == ok
    assert ip.each_with(lo, hi, shared, np.zeros(1), np.full(1, np.inf), [], np.zeros(0), np.zeros(0), 4).shape == (0,)


def test_only_roots_with_a_projecting_path_to_a_variable_can_narrow():
    p = Program([x, y])
    roots = [p.node_of(1 - (x - 3) ** 2), p.node_of(0.5 - sin(x) * sin(y)), p.node_of(sin(x) + y), p.node_of(cos(x + y))]
    assert IntervalPropagator(p).narrows(roots).tolist() == [True, False, True, False]
