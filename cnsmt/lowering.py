"""A problem lowered once for search: compiled program, atom table, NNF, CNF and domain box.

Lowering costs far more than a small solve, and ALICA asks the same question every tick. A
problem keeps its lowered forms (shared with every binding of a template, and with every
solver), and thanks to hash-consing a rebuilt constraint is the same object as long as one copy
is alive, so solvers also keep a small cache of lowered problems keyed by identity
(:class:`LoweringCache`). Nothing here depends on parameter values or bounds: those are read per
solve (:meth:`~cnsmt.compiled.Program.set_parameters`).
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from .cnf import CNF, NNF, NNFValuation, negation_normal_form, tseitin
from .compiled import Program
from .intervals import IntervalPropagator
from .membership import AtomTable, Conjunction, Literal, LiteralBlock
from .problem import Problem
from .refine import Clauses


OBJECTIVE_CACHE = 256  # local-search objectives a lowered problem keeps


@dataclass
class Lowered:
    """Everything the searches need about one problem (not the problem itself: a problem's
    memo holds its lowered form, and a reference back would make a cycle)."""

    program: Program
    table: AtomTable
    nnf: NNF
    cnf: CNF
    utility_root: int | None
    lo: np.ndarray
    hi: np.ndarray
    all_atoms: LiteralBlock  # every atom, positive, for valuations of the model
    incidence: np.ndarray  # (atoms, variables): whether the atom depends on the variable
    literals: tuple[Literal, ...]  # the atom literal of each CNF literal code 2 * atom + negated
    valuation: NNFValuation
    clause_lits: np.ndarray  # the CNF's clauses as rows, padded with the literal 2 * n_vars
    clauses: Clauses  # the same over atoms, for the climb's repairs
    # CNSMT's level-0 interval propagation per binding (parameter values and box): the narrowed
    # box (None: empty) and the atoms it decides
    level0: OrderedDict[bytes, tuple[tuple[np.ndarray, np.ndarray] | None, list[tuple[int, bool]]]] = field(
        default_factory=OrderedDict)
    # CNSMT's literal boxes per binding and search box: per literal code, where it can hold
    # alone (None: nowhere), as (lo, hi) of the variables and whether that is narrower than the box
    literal_boxes: OrderedDict[bytes, dict[int, tuple[np.ndarray, np.ndarray, bool] | None]] = field(
        default_factory=OrderedDict)
    # per set of moving variables: kernel roots (None: the full kernel) and the atoms touched
    touching: dict[bytes, tuple[tuple[int, ...] | None, frozenset[int]]] = field(default_factory=dict)
    # local-search objectives by literal set and kernel roots, the most recent last
    objectives: OrderedDict[tuple, Conjunction] = field(default_factory=OrderedDict)
    _intervals: IntervalPropagator | None = None
    _probe: LiteralBlock | None = None

    @property
    def n_vars(self) -> int:
        return len(self.lo)

    @property
    def intervals(self) -> IntervalPropagator:
        """Interval propagation over the atoms (plans and static intervals kept across calls)."""
        if self._intervals is None:
            self._intervals = IntervalPropagator(self.program, self.table.root)
        return self._intervals

    @property
    def probe(self) -> LiteralBlock:
        """Every atom, positive, and the utility (if any): batched probes and the model's utility
        (compiled on first use)."""
        if self._probe is None:
            self._probe = (LiteralBlock(self.table, self.all_atoms.literals, self.utility_root)
                           if self.utility_root is not None else self.all_atoms)
        return self._probe

    def objective(self, literals: tuple[Literal, ...], roots: tuple[int, ...] | None) -> Conjunction:
        """The conjunction of ``literals`` over the kernel of ``roots`` (None: every atom)."""
        key = (literals, roots)
        obj = self.objectives.get(key)
        if obj is None:
            obj = Conjunction(self.table, literals, self.utility_root, roots)
            self.objectives[key] = obj
            if len(self.objectives) > OBJECTIVE_CACHE:
                self.objectives.popitem(last=False)
        else:
            self.objectives.move_to_end(key)
        return obj


def lower(problem: Problem, eq_tolerance: float) -> Lowered:
    program = Program(problem.variables, problem.parameters)
    nnf = negation_normal_form(problem.constraint)
    table = AtomTable(program, nnf.atoms, eq_tolerance)
    utility_root = None if problem.utility is None else program.node_of(problem.utility)
    lo = np.array([v.lo for v in problem.variables], dtype=float)
    hi = np.array([v.hi for v in problem.variables], dtype=float)
    literals = tuple(Literal(code >> 1, not code & 1) for code in range(2 * len(nnf.atoms)))
    all_atoms = LiteralBlock(table, literals[0::2])
    incidence = program.incidence(table.root)
    cnf = tseitin(nnf)
    width = max((len(c) for c in cnf.clauses), default=1)
    clause_lits = np.full((len(cnf.clauses), width), 2 * cnf.n_vars, dtype=np.intp)
    for i, c in enumerate(cnf.clauses):
        clause_lits[i, : len(c)] = c
    return Lowered(program, table, nnf, cnf, utility_root, lo, hi, all_atoms, incidence, literals,
                   NNFValuation(nnf), clause_lits, Clauses.of(clause_lits, len(nnf.atoms)))


class LoweringCache:
    """The last few lowered problems, keyed by the identity of constraint, utility and variables."""

    def __init__(self, size: int = 8) -> None:
        self.size = size
        self._items: OrderedDict[tuple, tuple[Problem, Lowered]] = OrderedDict()

    def get(self, problem: Problem, eq_tolerance: float) -> Lowered:
        shared = problem._memo.get(("lowered", eq_tolerance))  # type: ignore[attr-defined]
        if shared is not None:
            return shared
        low = self._get(problem, eq_tolerance)
        problem._memo[("lowered", eq_tolerance)] = low  # type: ignore[attr-defined]
        return low

    def _get(self, problem: Problem, eq_tolerance: float) -> Lowered:
        key = (id(problem.constraint), id(problem.utility), tuple(map(id, problem.variables)), eq_tolerance)
        hit = self._items.get(key)
        if hit is not None:
            self._items.move_to_end(key)
            return hit[1]
        low = lower(problem.template, eq_tolerance)
        self._items[key] = (problem, low)  # holding the problem keeps the ids in the key valid
        while len(self._items) > self.size:
            self._items.popitem(last=False)
        return low
