import numpy as np
import pytest

from cnsmt import Var, abs_, cos, exp, log, max_, min_, sin, sqrt, sum_, tan
from cnsmt.compiled import Program, compiled_code, distinct, segment_sum
from cnsmt.exact import value

x, y, z = Var("x", 0.5, 2.0), Var("y", 0.5, 2.0), Var("z", 0.5, 2.0)
TERMS = {
    "poly": (x - y) ** 2 + 3 * x * y * z - z / 4,
    "trig": sin(x * y) + cos(y - z) * tan(z / 3),
    "div": (x - y) / (1 + exp(x)),
    "root": sqrt(x * x + y * y + z),
    "log": log(2 + cos(y)) * x ** 3.5,
    "pow": x ** y + 2 ** z,
    "minmax": max_(x, y) * 3 - min_(y, z, 1.2) + abs_(x - 1),
    "shared": sum_(sin(x + k * y) * sin(x + k * y) for k in range(5)),
}


def _kernel(t):
    p = Program([x, y, z])
    return p.kernel([p.node_of(t)])


@pytest.mark.parametrize("name", sorted(TERMS))
def test_compiled_values_match_exact_evaluation_for_every_seed(name):
    t = TERMS[name]
    k = _kernel(t)
    X = np.random.default_rng(1).uniform(0.5, 2.0, (3, 64))
    got = k.forward(X)[k.root_rows[0]].copy()
    want = [value(t, {"x": a, "y": b, "z": c}) for a, b, c in X.T]
    np.testing.assert_allclose(got, want, rtol=1e-12)


@pytest.mark.parametrize("name", sorted(TERMS))
def test_reverse_mode_gradient_matches_finite_differences(name):
    k = _kernel(TERMS[name])
    X = np.random.default_rng(2).uniform(0.6, 1.9, (3, 16))
    k.forward(X)
    grad = k.backward(np.ones((1, 16))).copy()
    h = 1e-6
    for i in range(3):
        Xp, Xm = X.copy(), X.copy()
        Xp[i] += h
        Xm[i] -= h
        fp = k.forward(Xp)[k.root_rows[0]].copy()
        fm = k.forward(Xm)[k.root_rows[0]].copy()
        np.testing.assert_allclose(grad[i], (fp - fm) / (2 * h), rtol=1e-5, atol=1e-6)


def test_kernel_is_generated_straight_line_code_grouped_by_operator():
    # 40 sine nodes on one level become one np.sin call: grouping, not a walk over nodes
    t = sum_(sin(x * k + y) for k in range(1, 41))
    k = _kernel(t)
    assert k.source.count("np.sin(") == 1
    assert "for " not in k.source and "while " not in k.source


def test_shared_subterms_are_computed_once():
    s = sin(x * y)
    p = Program([x, y, z])
    a, b = p.node_of(s + 1), p.node_of(s * s)
    kinds = [n.kind for n in p.nodes]
    assert kinds.count("sin") == 1 and a != b


def test_segment_sums_pad_short_segments_or_fall_back_to_reduceat():
    width, index = segment_sum(np.array([2, 1, 3]))
    # term-major block: row j holds the j-th entry of every segment, -1 where a segment is shorter
    assert width == 3 and index.reshape(3, 3).tolist() == [[0, 2, 3], [1, -1, 4], [-1, -1, 5]]
    width, starts = segment_sum(np.array([1, 1, 40]))  # padding would triple the work
    assert width == 0 and starts.tolist() == [0, 1, 2]


def test_kernels_of_the_same_shape_share_one_compiled_source():
    # the same structure with other constants and variables: one source, compiled once
    sources = []
    for c in (1.0, 2.5):
        p = Program([x, y, z])
        k = p.kernel([p.node_of((x - c) ** 2 + (y + c) ** 2), p.node_of((z - 2 * c) ** 2 + (x + c) ** 2)])
        sources.append(k.source)
        X = np.array([[1.0], [0.7], [1.3]])
        np.testing.assert_allclose(k.forward(X)[k.root_rows, 0],
                                   [(1.0 - c) ** 2 + (0.7 + c) ** 2, (1.3 - 2 * c) ** 2 + (1.0 + c) ** 2])
    assert sources[0] == sources[1]
    before = compiled_code.cache_info().hits
    compiled_code(sources[0])
    assert compiled_code.cache_info().hits == before + 1


def test_cones_match_a_walk_of_the_node_table():
    p = Program([x, y, z])
    # x + sin(x): the last round finds only nodes already in the cone
    roots = [p.node_of(t) for t in TERMS.values()] + [p.node_of(x + sin(x))]

    def walk(start: list[int]) -> list[int]:
        seen, stack = set(), list(start)
        while stack:
            n = stack.pop()
            if n not in seen:
                seen.add(n)
                stack.extend(p.nodes[n].args)
        return sorted(seen)

    copy, node = p.columns().cones(np.array(roots), len(p.nodes))
    for j, r in enumerate(roots):
        assert sorted(node[copy == j].tolist()) == walk([r])
    assert p.cone(roots[:3]).tolist() == walk(roots[:3])
    copy, node = p.columns().cones(np.array(roots[-1:]), len(p.nodes))  # x + sin(x) alone
    assert sorted(node.tolist()) == walk(roots[-1:])


def test_distinct_values_and_their_counts():
    values, counts = distinct(np.array([3, 1, 3, 2, 3]))
    assert values.tolist() == [1, 2, 3] and counts.tolist() == [1, 1, 3]
    values, counts = distinct(np.array([], dtype=np.intp))
    assert len(values) == 0 and len(counts) == 0


def test_incidence_matrix_matches_each_roots_support():
    vs = [Var(f"v{i}", 0.0, 1.0) for i in range(19)]  # more than two bytes of support bits
    p = Program(vs)
    roots = [p.node_of(vs[i] * vs[(7 * i) % 19] + sin(vs[(3 * i + 1) % 19])) for i in range(19)]
    roots.append(p.node_of(vs[0] - vs[0] + 2.0))  # a constant: no variable at all
    inc = p.incidence(roots)
    assert inc.shape == (20, 19) and inc.dtype == bool
    for j, r in enumerate(roots):
        assert set(np.flatnonzero(inc[j]).tolist()) == set(p.support(r))
    assert not inc[-1].any()
    assert p.incidence([]).shape == (0, 19)
