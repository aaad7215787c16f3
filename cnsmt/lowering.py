"""A problem lowered once for search: compiled program, atom table, NNF, CNF and domain box.

Lowering costs far more than a small solve, and ALICA asks the same question every tick; thanks
to hash-consing, a rebuilt constraint is the same object as long as one copy is alive, so solvers
keep a small cache of lowered problems keyed by identity (:class:`LoweringCache`).
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from .cnf import CNF, NNF, negation_normal_form, tseitin
from .compiled import Program
from .membership import AtomTable, Literal, LiteralBlock
from .problem import Problem


@dataclass
class Lowered:
    """Everything the searches need about one problem."""

    problem: Problem
    program: Program
    table: AtomTable
    nnf: NNF
    cnf: CNF
    utility_root: int | None
    lo: np.ndarray
    hi: np.ndarray
    all_atoms: LiteralBlock  # every atom, positive, for valuations of the model
    atom_vars: list[np.ndarray]  # variable indices each atom depends on
    # CNSMT's level-0 interval propagation: the narrowed box (None: empty) and decided atoms
    level0: tuple[tuple[np.ndarray, np.ndarray] | None, list[tuple[int, bool]]] | None = None
    # per set of moving variables: kernel roots (None: the full kernel) and the atoms touched
    touching: dict[bytes, tuple[tuple[int, ...] | None, frozenset[int]]] = field(default_factory=dict)

    @property
    def n_vars(self) -> int:
        return len(self.lo)


def lower(problem: Problem, eq_tolerance: float) -> Lowered:
    program = Program(problem.variables)
    nnf = negation_normal_form(problem.constraint)
    table = AtomTable(program, nnf.atoms, eq_tolerance)
    utility_root = None if problem.utility is None else program.node_of(problem.utility)
    lo = np.array([v.lo for v in problem.variables], dtype=float)
    hi = np.array([v.hi for v in problem.variables], dtype=float)
    all_atoms = LiteralBlock(table, [Literal(i, True) for i in range(len(nnf.atoms))])
    atom_vars = [np.array(sorted(program.support(r)), dtype=np.intp) for r in table.root]
    return Lowered(problem, program, table, nnf, tseitin(nnf), utility_root, lo, hi, all_atoms, atom_vars)


class LoweringCache:
    """The last few lowered problems, keyed by the identity of constraint, utility and variables."""

    def __init__(self, size: int = 8) -> None:
        self.size = size
        self._items: OrderedDict[tuple, tuple[Problem, Lowered]] = OrderedDict()

    def get(self, problem: Problem, eq_tolerance: float) -> Lowered:
        key = (id(problem.constraint), id(problem.utility), tuple(map(id, problem.variables)), eq_tolerance)
        hit = self._items.get(key)
        if hit is not None:
            self._items.move_to_end(key)
            return hit[1]
        low = lower(problem, eq_tolerance)
        self._items[key] = (problem, low)  # holding the problem keeps the ids in the key valid
        while len(self._items) > self.size:
            self._items.popitem(last=False)
        return low
