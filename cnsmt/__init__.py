"""CNSMT: a solver for continuous nonlinear constraint satisfaction and optimisation problems.

Write constraints over real variables with domains, as in z3py::

    from cnsmt import CNSMT, Or, Problem, Var, sqrt

    x, y = Var("x", -10, 10), Var("y", -10, 10)
    result = CNSMT(seed=1).solve(Problem(Or(sqrt(x * x + y * y) < 2, x > 8)), time_budget=0.05)
    result.status, result.assignment

See docs/cnsmt.md for the guide, and the dissertation's chapter 6 for the method.
"""

from importlib import import_module
from typing import TYPE_CHECKING

from .terms import (
    And,
    Atom,
    Formula,
    Implies,
    Not,
    Or,
    Param,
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

# solvers load on first use, so that ``python -m cnsmt.sat`` does not import its own module twice
_LAZY = {
    "CNSMT": "smt", "GSolver": "gsolver", "Z3Solver": "z3solver", "UnsupportedByZ3": "z3solver",
    "Problem": "problem", "Result": "problem", "Solver": "problem", "Status": "problem",
    "RpropConfig": "localsearch", "LoweringCache": "lowering",
}

if TYPE_CHECKING:
    from .gsolver import GSolver
    from .localsearch import RpropConfig
    from .lowering import LoweringCache
    from .problem import Problem, Result, Solver, Status
    from .smt import CNSMT
    from .z3solver import UnsupportedByZ3, Z3Solver


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'cnsmt' has no attribute {name!r}")
    return getattr(import_module(f".{module}", __name__), name)


__all__ = [
    "CNSMT", "GSolver", "Z3Solver", "UnsupportedByZ3", "Problem", "Result", "Solver", "Status", "RpropConfig",
    "LoweringCache",
    "Var", "Param", "Term", "Formula", "Atom", "And", "Or", "Not", "Implies", "const",
    "sqrt", "sin", "cos", "tan", "exp", "log", "abs_", "min_", "max_", "sum_",
]
