import math

import pytest

from cnsmt import And, Implies, Not, Or, Problem, Var, abs_, cos, exp, log, max_, min_, sin, sqrt, tan
from cnsmt.exact import holds, value
from cnsmt.terms import FALSE, TRUE, Atom, Rel, const


def test_operators_build_atoms_that_read_like_mathematics():
    x, y = Var("x", -5, 5), Var("y", -5, 5)
    a = x * x + y * y < 4
    assert isinstance(a, Atom) and a.rel is Rel.LT
    g = x >= y  # normalised to y <= x
    assert isinstance(g, Atom) and g.rel is Rel.LE and g.lhs is y and g.rhs is x
    ne = x != 1
    assert isinstance(ne, Not) and ne.arg.rel is Rel.EQ
    assert holds(a, {"x": 1.0, "y": 1.0}) and not holds(a, {"x": 2.0, "y": 1.0})
    assert holds(Implies(x > 0, y > 0), {"x": -1.0, "y": -1.0})
    assert not holds(Implies(x > 0, y > 0), {"x": 1.0, "y": -1.0})


def test_hash_consing_makes_equal_terms_identical():
    x, y = Var("x", 0, 1), Var("y", 0, 1)
    assert Var("x", 0, 1) is x
    assert (x + 2 * y) is (x + 2 * y)
    assert sin(x * y) is sin(x * y)
    assert (x < y) is (x < y)
    assert And(x < y, y < 1) is And(x < y, y < 1)
    assert Var("x", 0, 2) is not x  # a different domain is a different variable


def test_constants_fold_and_boolean_simplification():
    assert const(2) + 3 is const(5)
    assert (const(1) < 2) is TRUE
    x = Var("x", 0, 1)
    assert And(x < 1, True) is (x < 1)
    assert Or(x < 1, True) is TRUE and And(x < 1, False) is FALSE
    assert Not(Not(x < 1)) is (x < 1)


def test_every_function_evaluates_exactly():
    x = Var("x", -3, 3)
    p = {"x": 0.7}
    cases = [(sqrt(x), math.sqrt(0.7)), (sin(x), math.sin(0.7)), (cos(x), math.cos(0.7)), (tan(x), math.tan(0.7)),
             (exp(x), math.exp(0.7)), (log(x), math.log(0.7)), (abs_(-x), 0.7), (min_(x, 0.2), 0.2),
             (max_(x, 0.2, 1.5), 1.5), (x ** 3, 0.7 ** 3), (2 ** x, 2 ** 0.7), (x / 4 - 1, 0.7 / 4 - 1), (-x, -0.7)]
    for t, expected in cases:
        assert value(t, p) == pytest.approx(expected, rel=1e-15)
    assert math.isnan(value(log(x), {"x": -1.0}))
    assert not holds(log(x) < 10, {"x": -1.0})  # undefined points satisfy no comparison
    # powers outside their domain or range are undefined too, not errors
    assert math.isnan(value(x ** 0.5, {"x": -1.0})) and math.isnan(value(x ** -1, {"x": 0.0}))
    assert math.isnan(value(exp(x) ** 400, {"x": 3.0}))  # overflow
    assert holds(Not(x ** 0.5 < 0), {"x": -1.0})  # the negation of an undefined comparison holds
    assert value(x, {"x": 2}) == 2.0 and isinstance(value(x, {"x": 2}), float)
    with pytest.raises(KeyError, match="no value for variable 'x'"):
        value(x + 1, {})


def test_misuse_raises_clear_errors():
    x = Var("x", 0, 1)
    with pytest.raises(TypeError, match="truth value"):
        bool(x < 1)
    with pytest.raises(TypeError, match="truth value"):
        if x:  # noqa: SIM102
            pass
    with pytest.raises(TypeError, match="expected a term"):
        x + "1"
    with pytest.raises(ValueError, match="domain"):
        Var("z", 1, 0)
    with pytest.raises(ValueError, match="upper bound must be finite"):
        Var("z", 0, math.inf)


@pytest.mark.parametrize(("lo", "hi", "message"), [
    ("0", 1, "variable 'f': lower bound must be a number, got str '0'"),
    (0, "1", "variable 'f': upper bound must be a number, got str '1'"),
    (True, 1, "variable 'f': lower bound must be a number, got bool True"),
    (0, None, "variable 'f': upper bound must be a number, got NoneType None"),
    (math.nan, 1, "variable 'f': lower bound must be finite, got nan"),
])
def test_variable_bounds_must_be_finite_numbers(lo, hi, message):
    # float() would read "0" and True: a domain is a pair of numbers, said so by name
    with pytest.raises(ValueError) as info:
        Var("f", lo, hi)
    assert str(info.value) == message


def test_numpy_numbers_are_bounds():
    import numpy as np

    v = Var("f", np.int64(-2), np.float32(0.5))
    assert (v.lo, v.hi) == (-2.0, 0.5) and type(v.lo) is float


def test_problem_collects_variables_and_rejects_clashes():
    x, y = Var("x", 0, 1), Var("y", 0, 1)
    p = Problem(And(x < y, y < 0.5), utility=x)
    assert p.names == ("x", "y")
    assert Problem(x < 1, variables=[y, x]).names == ("y", "x")
    with pytest.raises(ValueError, match="not listed"):
        Problem(x < y, variables=[x])
    with pytest.raises(ValueError, match="two variables named 'x'"):
        Problem(And(x < 1, Var("x", 0, 2) < 1))
    with pytest.raises(TypeError, match="formula"):
        Problem(x)
