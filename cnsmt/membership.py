"""The membership transformation of atoms and the fitness functions of local search (6.5.4).

Each literal (an atom or its negation) becomes a membership value ``m`` that is positive (or zero,
for non-strict literals) exactly when the literal holds, following equations 6.7-6.14: ``a < b``
and ``not (a >= b)`` give ``<*(a, b)`` with ``m = b - a`` strict, ``not (a < b)`` gives
``<=*(b, a)`` with ``m = a - b`` non-strict, and so on. Equality holds within an absolute tolerance
``tol``: ``m = tol - |a - b|``. A literal's *fitness* is 1 when it holds and ``min(m, 0)``
otherwise.

Conjunctions use the sum-based combination of equations 6.16-6.18: 1 when every part holds, else
the sum of the parts' ``min(0, .)``; its gradient is the sum of the violated parts' gradients
(6.18-6.20). The GSolver combines disjunctions with ``max`` (``Rprop(Sigma_and, max)``, [158]).
Everything is evaluated through a compiled :class:`~cnsmt.compiled.Kernel` for all seeds at once.
"""

from __future__ import annotations

import copy
import itertools
from collections.abc import Callable, Sequence
from typing import NamedTuple

import numpy as np

from .compiled import Kernel, Program
from .terms import Atom, Rel, abs_


Gradient = Callable[[tuple[float, float] | None], np.ndarray]  # see :meth:`Objective.score`


class Literal(NamedTuple):
    """Atom number ``atom`` of an :class:`AtomTable`, asserted true (``positive``) or false.
    (A named tuple: lowering makes one per atom and literal code, and the searches hash them.)"""

    atom: int
    positive: bool

    def negated(self) -> Literal:
        return Literal(self.atom, not self.positive)


class AtomTable:
    """The atoms of a problem lowered into one :class:`Program`.

    For atom ``i`` the program computes ``d_i = rhs - lhs`` (``|rhs - lhs|`` for equalities);
    :meth:`params` gives the sign, offset and strictness turning ``d_i`` into the membership of a
    literal, ``m = sign * d + offset``.
    """

    def __init__(self, program: Program, atoms: Sequence[Atom], eq_tolerance: float) -> None:
        self.program = program
        self.atoms = tuple(atoms)
        self.eq_tolerance = eq_tolerance
        self.root: list[int] = []
        for a in self.atoms:
            if a.rel is Rel.EQ:
                self.root.append(program.node_of(abs_(a.rhs - a.lhs)))
            else:
                self.root.append(program.difference(a.rhs, a.lhs))
        # :meth:`params` per literal code 2 * atom + negated, as arrays
        rel = np.array([a.rel.value for a in self.atoms], dtype=object)
        eq, lt = np.repeat(rel == Rel.EQ.value, 2), np.repeat(rel == Rel.LT.value, 2)
        positive = np.tile([True, False], len(self.atoms))
        self.code_sign = np.where(positive != eq, 1.0, -1.0)
        self.code_offset = np.where(eq, np.where(positive, eq_tolerance, -eq_tolerance), 0.0)
        self.code_strict = np.where(eq, ~positive, positive == lt)
        self.root_nodes = np.array(self.root, dtype=np.intp)
        self._all_roots = sorted(set(self.root))

    def kernel(self, roots: Sequence[int] | None, utility_root: int | None) -> Kernel:
        """The kernel of ``roots`` (None: every atom) and the utility, if given."""
        if roots is None and utility_root is None:
            return self.program.kernel(self._all_roots, presorted=True)
        root_list = list(self.root) if roots is None else list(roots)
        if utility_root is not None:
            root_list.append(utility_root)
        return self.program.kernel(root_list)

    def params(self, lit: Literal) -> tuple[float, float, bool]:
        """``(sign, offset, strict)`` of the membership of ``lit``: ``a < b`` and ``not (a >= b)``
        strict with ``m = d``; the negations flip the sign and the strictness; equality holds
        within the tolerance, ``m = tol - |d|`` (6.7-6.14)."""
        code = 2 * lit.atom + (not lit.positive)
        return float(self.code_sign[code]), float(self.code_offset[code]), bool(self.code_strict[code])


class LiteralBlock:
    """Memberships of a list of literals, plus an optional utility, through the problem's kernel."""

    def __init__(self, table: AtomTable, literals: Sequence[Literal], utility_root: int | None = None,
                 roots: Sequence[int] | None = None) -> None:
        self.table = table
        self.literals = tuple(literals)
        # kernels are keyed by a root set, not by the literal set: by default one kernel over every
        # atom (and the utility) serves every literal set, since generating code per set would
        # cost more than the searches it serves; a caller moving only some variables passes the
        # atoms touching them, a set that recurs
        self.kernel: Kernel = table.kernel(roots, utility_root)
        # (atom, positive) per literal; from the flattened tuples, as ``np.array`` of tuples is slow
        pairs = np.fromiter(itertools.chain.from_iterable(self.literals), dtype=np.intp,
                            count=2 * len(self.literals)).reshape(-1, 2)
        codes = 2 * pairs[:, 0] + 1 - pairs[:, 1]
        self.rows = self.kernel.row[table.root_nodes[pairs[:, 0]]]
        self.sign = table.code_sign[codes][:, None]
        self.offset = table.code_offset[codes][:, None]
        strict = table.code_strict[codes][:, None]
        # m > 0 for strict literals, m >= 0 otherwise, as one comparison: no float lies strictly
        # between -5e-324 (the least subnormal) and -0.0, so m >= 0 iff m > -5e-324
        self.threshold = np.where(strict, 0.0, -5e-324)
        # literals sharing a root (an atom and its negation, an atom in several clauses) add
        # their adjoints: sorted by row, one segmented sum per root instead of ``np.add.at``
        self._by_row = np.argsort(self.rows, kind="stable")
        sorted_rows = self.rows[self._by_row]
        repeats = sorted_rows[1:] == sorted_rows[:-1]
        self.unique_roots = not repeats.any()
        if not self.unique_roots:
            first = np.flatnonzero(~repeats) + 1
            self._row_starts = np.concatenate(([0], first))
            self._distinct_rows = sorted_rows[self._row_starts]
        self.has_offsets = bool(np.any(self.offset != 0.0))
        self.utility_row = None if utility_root is None else int(self.kernel.row[utility_root])

    def memberships(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(V, m, holds)``: node values, memberships and truth of every literal, per seed."""
        return self.memberships_of(self.kernel.forward(X))

    def memberships_of(self, V: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`memberships` from node values ``V`` of this block's kernel already computed
        (columns: seeds)."""
        m = V.take(self.rows, 0)
        m *= self.sign
        if self.has_offsets:
            m += self.offset
        return V, m, m > self.threshold

    def utility(self, V: np.ndarray) -> np.ndarray:
        assert self.utility_row is not None
        return V[self.utility_row]

    def gradient(self, literal_adjoint: np.ndarray, utility_adjoint: np.ndarray | None = None) -> np.ndarray:
        """Gradient of ``sum(adj * m) + uadj * utility`` w.r.t. the variables (after memberships)."""
        G = self.kernel.adjoints(literal_adjoint.shape[1])
        contrib = literal_adjoint * self.sign
        if self.unique_roots:
            G[self.rows] = contrib
        else:
            G[self._distinct_rows] = np.add.reduceat(contrib.take(self._by_row, 0), self._row_starts, 0)
        if utility_adjoint is not None and self.utility_row is not None:
            G[self.utility_row] += utility_adjoint
        return self.kernel.backpropagate()


class Objective:
    """A fitness to maximise by local search: 1 at a solution, <= 0 elsewhere.

    With a ``floor``, the utility must also reach it (branch and bound, 6.5.5): the literal
    ``utility >= floor`` joins the sum-based conjunction, its membership ``utility - floor``.
    """

    block: LiteralBlock
    floor: float | None = None

    def score(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, Gradient]:
        """``(fitness, feasible, V, gradient)`` for the seeds in the columns of ``X``, where
        ``gradient(ascent)`` runs the backward pass only when called (before the next
        evaluation with as many seeds): a search stopping at a feasible seed needs none.

        With ``ascent = (w_in, w_out)`` the gradient also carries the utility's, weighted
        ``w_in`` at feasible seeds and ``w_out`` elsewhere (one backward pass for both)."""
        raise NotImplementedError

    def evaluate(self, X: np.ndarray, ascent: tuple[float, float] | None = None
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(fitness, feasible, gradient, V)``: :meth:`score` with its gradient."""
        fitness, feasible, V, gradient = self.score(X)
        return fitness, feasible, gradient(ascent), V

    def _utility_adjoint(self, feasible: np.ndarray, floor_adjoint: np.ndarray | None,
                         ascent: tuple[float, float] | None) -> np.ndarray | None:
        if ascent is None:
            return floor_adjoint
        weight = np.where(feasible, ascent[0], ascent[1])
        return weight if floor_adjoint is None else weight + floor_adjoint

    def with_floor(self, floor: float | None) -> Objective:
        """This objective with the utility floor ``floor`` (None: without one); shares the
        compiled evaluation. Needs an objective built with a utility."""
        if floor is not None and self.block.utility_row is None:
            raise ValueError("a utility floor needs an objective with a utility")
        out = copy.copy(self)
        out.floor = floor
        return out

    def _floored(self, V: np.ndarray, fitness: np.ndarray, feasible: np.ndarray) -> np.ndarray | None:
        """Add the floor literal to ``fitness`` and ``feasible`` (in place); its adjoint."""
        if self.floor is None:
            return None
        mu = V[self.block.utility_row] - self.floor
        above = mu >= 0.0
        fitness += np.minimum(mu, 0.0)
        feasible &= above
        return ~above


class Conjunction(Objective):
    """The sum-based conjunction (6.16-6.18) of a set of literals: the T-solver's query."""

    def __init__(self, table: AtomTable, literals: Sequence[Literal], utility_root: int | None = None,
                 roots: Sequence[int] | None = None) -> None:
        self.block = LiteralBlock(table, literals, utility_root, roots)

    def score(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, Gradient]:
        V, m, holds = self.block.memberships(X)
        fitness = np.add.reduce(np.minimum(m, 0.0), 0)  # literals that hold have m >= 0
        feasible = np.logical_and.reduce(holds, 0)
        floor_adjoint = self._floored(V, fitness, feasible)
        fitness[feasible] = 1.0

        def gradient(ascent: tuple[float, float] | None = None) -> np.ndarray:
            # the violated literals' memberships pull
            return self.block.gradient(~holds, self._utility_adjoint(feasible, floor_adjoint, ascent))
        return fitness, feasible, V, gradient


class BoolNode(NamedTuple):
    """A node of a negation-normal-form formula for :class:`FormulaFitness`: ``kind`` is "lit"
    (``index`` into the literal list), "and" or "or" (``children`` are node numbers)."""

    kind: str
    index: int = -1
    children: tuple[int, ...] = ()


class FormulaFitness(Objective):
    """The fitness of a whole NNF formula: ``Sigma_and`` for conjunctions, ``max`` for
    disjunctions (the GSolver's ``Rprop(Sigma_and, max)``). Nodes must be listed children first;
    the last node is the root."""

    def __init__(self, table: AtomTable, literals: Sequence[Literal], nodes: Sequence[BoolNode],
                 utility_root: int | None = None) -> None:
        self.block = LiteralBlock(table, literals, utility_root)
        self.nodes = tuple(nodes)
        level = [0] * len(nodes)
        for i, nd in enumerate(nodes):
            if nd.kind != "lit":
                level[i] = 1 + max(level[c] for c in nd.children)
        self.lit_nodes = np.array([i for i, nd in enumerate(nodes) if nd.kind == "lit"], dtype=np.intp)
        self.lit_index = np.array([nodes[i].index for i in self.lit_nodes], dtype=np.intp)
        self.groups: list[tuple[str, np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
        for lv in range(1, max(level, default=0) + 1):
            for kind in ("and", "or"):
                members = [i for i, nd in enumerate(nodes) if level[i] == lv and nd.kind == kind]
                if not members:
                    continue
                children = np.array([c for i in members for c in nodes[i].children], dtype=np.intp)
                owner = np.repeat(np.arange(len(members)), [len(nodes[i].children) for i in members])
                starts = np.cumsum([0] + [len(nodes[i].children) for i in members[:-1]]).astype(np.intp)
                self.groups.append((kind, np.array(members, dtype=np.intp), children, owner, starts))

    def score(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, Gradient]:
        V, m, holds = self.block.memberships(X)
        S = X.shape[1]
        B = np.empty((len(self.nodes), S))
        B[self.lit_nodes] = np.where(holds, 1.0, np.minimum(m, 0.0))[self.lit_index]
        for kind, members, children, _, starts in self.groups:
            c = B[children]
            if kind == "and":
                total = np.add.reduceat(np.minimum(c, 0.0), starts, axis=0)
                all_hold = np.logical_and.reduceat(c == 1.0, starts, axis=0)
                B[members] = np.where(all_hold, 1.0, total)
            else:
                B[members] = np.maximum.reduceat(c, starts, axis=0)
        fitness = B[-1].copy()
        feasible = fitness == 1.0

        def gradient(ascent: tuple[float, float] | None = None) -> np.ndarray:
            A = np.zeros_like(B)
            A[-1] = 1.0
            for kind, members, children, owner, _ in reversed(self.groups):
                pa = A[members][owner]
                c = B[children]
                if kind == "and":
                    contrib = pa * (c < 1.0)
                else:
                    pv = B[members][owner]
                    contrib = pa * ((c == pv) & (pv < 1.0))
                np.add.at(A, children, contrib)
            lit_adj = np.zeros((len(self.block.literals), S))
            np.add.at(lit_adj, self.lit_index, A[self.lit_nodes] * ~holds[self.lit_index])
            return self.block.gradient(lit_adj, self._utility_adjoint(feasible, None, ascent))
        return fitness, feasible, V, gradient


class ConjunctionWithClauses(Objective):
    """The T-solver query of a decision (see ``CNSMT``): the sum-based conjunction of the asserted
    literals plus clauses, each combined by ``max`` (a clause's fitness is its best disjunct's),
    as in ``FormulaFitness`` but without its general Boolean machinery (this runs at every
    decision). The first clause is the one the decision would close; the others are clauses the
    search must satisfy too (those the model satisfies, which a guarded search must not break,
    and, for the whole-formula attempt, every open one)."""

    def __init__(self, table: AtomTable, asserted: Sequence[Literal], clauses: Sequence[Sequence[Literal]],
                 roots: Sequence[int] | None = None, utility_root: int | None = None) -> None:
        if not clauses or not all(clauses):
            raise ValueError("ConjunctionWithClauses needs at least one clause and no empty clause")
        self.block = LiteralBlock(table, list(asserted) + [lit for c in clauses for lit in c], utility_root, roots)
        self.n_asserted = len(asserted)
        sizes = np.array([len(c) for c in clauses], dtype=np.intp)
        self.starts = np.concatenate(([0], np.cumsum(sizes)[:-1])).astype(np.intp)
        self.owner = np.repeat(np.arange(len(clauses)), sizes)
        self.single = len(clauses) == 1

    def _clauses_hold(self, holds: np.ndarray) -> np.ndarray:
        """Per clause (rows) and seed, whether some literal of it holds."""
        h = holds[self.n_asserted:]
        return np.logical_or.reduce(h, 0, keepdims=True) if self.single else np.logical_or.reduceat(h, self.starts, 0)

    def score(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, Gradient]:
        V, m, holds = self.block.memberships(X)
        k = self.n_asserted
        violated = ~holds[:k]
        fitness = np.add.reduce(np.minimum(m[:k], 0.0), 0)  # literals that hold have m >= 0
        cm = np.fmax(m[k:], -np.inf)
        clause_holds = self._clauses_hold(holds)
        best = np.max(cm, 0, keepdims=True) if self.single else np.maximum.reduceat(cm, self.starts, 0)
        fitness += np.add.reduce(np.where(clause_holds, 0.0, np.minimum(best, 0.0)), 0)
        feasible = ~np.logical_or.reduce(violated, 0) & np.logical_and.reduce(clause_holds, 0)
        floor_adjoint = self._floored(V, fitness, feasible)
        fitness[feasible] = 1.0

        def gradient(ascent: tuple[float, float] | None = None) -> np.ndarray:
            adj = np.zeros_like(m)
            adj[:k] = violated
            # the best disjuncts of each violated clause pull (all of them on a tie)
            adj[k:] = (cm == best.take(self.owner, 0)) & ~clause_holds.take(self.owner, 0)
            return self.block.gradient(adj, self._utility_adjoint(feasible, floor_adjoint, ascent))
        return fitness, feasible, V, gradient
