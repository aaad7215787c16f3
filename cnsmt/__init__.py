"""CNSMT: a solver for continuous nonlinear constraint satisfaction and optimisation problems.

Write constraints over real variables with domains, as in z3py::

    from cnsmt import CNSMT, Or, Problem, Var, sqrt

    x, y = Var("x", -10, 10), Var("y", -10, 10)
    result = CNSMT(seed=1).solve(Problem(Or(sqrt(x * x + y * y) < 2, x > 8)), time_budget=0.05)
    result.status, result.assignment

See docs/cnsmt.md for the guide, and the dissertation's chapter 6 for the method.
"""

from .gsolver import GSolver
from .localsearch import RpropConfig
from .problem import Problem, Result, Solver, Status
from .smt import CNSMT
from .terms import (
    And,
    Atom,
    Formula,
    Implies,
    Not,
    Or,
    Term,
    Var,
    abs_,
    const,
    cos,
    exp,
    log,
    max_,
    min_,
    sin,
    sqrt,
    sum_,
    tan,
)


def __getattr__(name: str):
    if name in ("Z3Solver", "UnsupportedByZ3"):
        from . import z3solver

        return getattr(z3solver, name)
    raise AttributeError(f"module 'cnsmt' has no attribute {name!r}")


__all__ = [
    "CNSMT", "GSolver", "Z3Solver", "UnsupportedByZ3", "Problem", "Result", "Solver", "Status", "RpropConfig",
    "Var", "Term", "Formula", "Atom", "And", "Or", "Not", "Implies", "const",
    "sqrt", "sin", "cos", "tan", "exp", "log", "abs_", "min_", "max_", "sum_",
]
