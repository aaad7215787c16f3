"""Boolean structure of a problem: negation normal form and Tseitin CNF over atoms (6.5.1).

The dissertation converted formulas to CNF naively, which can grow exponentially; here the
formula is first put in negation normal form (negations pushed onto atoms, which the membership
transformation 6.9-6.12 handles directly) and then encoded with one auxiliary variable per
compound subformula (Tseitin). Since after NNF every subformula occurs positively, only the
implication ``aux -> subformula`` is needed (the Plaisted-Greenbaum refinement), so the clause
count stays linear in the formula's size. Top-level conjunctions and disjunctions of literals need
no auxiliary variable at all: ``And(Or(a, b), c)`` becomes the clauses ``(a | b)`` and ``(c)``.

Propositional variable ``i < len(atoms)`` stands for atom ``i``; the rest are auxiliary.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .membership import BoolNode, Literal
from .terms import And, Atom, BoolConst, Formula, Not, Or


@dataclass(frozen=True)
class NNF:
    """A formula in negation normal form as a node list, children before parents, root last.

    ``literals`` are the distinct literals over ``atoms``; "lit" nodes index into it. A constant
    formula has no nodes and ``constant`` set.
    """

    atoms: tuple[Atom, ...]
    literals: tuple[Literal, ...]
    nodes: tuple[BoolNode, ...]
    constant: bool | None = None


def negation_normal_form(formula: Formula) -> NNF:
    """``formula`` with negations pushed onto its atoms (shared subformulas stay shared).

    Atoms are numbered in first-occurrence order (as :func:`~cnsmt.terms.atoms_of` lists them):
    the walk below visits them in that order, and a subformula met again under the other
    polarity holds no atom not already numbered."""
    if isinstance(formula, BoolConst):
        return NNF((), (), (), formula.value)
    atoms: list[Atom] = []
    atom_index: dict[int, int] = {}
    literals: list[Literal] = []
    lit_index: dict[tuple[int, bool], int] = {}
    nodes: list[BoolNode] = []
    memo: dict[tuple[int, bool], int] = {}

    # iterative post-order over (formula, polarity); dispatch on the exact class (the formula
    # classes are final), which is several times cheaper than isinstance chains on big formulas
    stack: list[tuple[Formula, bool, bool]] = [(formula, True, False)]
    while stack:
        f, pos, expanded = stack.pop()
        key = (id(f), pos)
        if key in memo:
            continue
        cls = type(f)
        if cls is Atom:
            a = atom_index.get(id(f))
            if a is None:
                a = atom_index[id(f)] = len(atoms)
                atoms.append(f)  # type: ignore[arg-type]
            index = lit_index.get((a, pos))
            if index is None:
                index = lit_index[(a, pos)] = len(literals)
                literals.append(Literal(a, pos))
            memo[key] = len(nodes)
            nodes.append(BoolNode("lit", index))
        elif cls is Not:
            inner = (id(f.arg), not pos)  # type: ignore[attr-defined]
            if inner in memo:
                memo[key] = memo[inner]
            else:
                stack.append((f, pos, True))
                stack.append((f.arg, not pos, False))  # type: ignore[attr-defined]
        elif cls is And or cls is Or:
            args = f.args  # type: ignore[attr-defined]
            if not expanded:
                stack.append((f, pos, True))
                stack.extend([(g, pos, False) for g in reversed(args)])
                continue
            # De Morgan: a negated And is an Or of negations and vice versa
            children = tuple(dict.fromkeys([memo[(id(g), pos)] for g in args]))
            memo[key] = len(nodes)
            nodes.append(BoolNode("and" if (cls is And) == pos else "or", -1, children))
        elif cls is BoolConst:
            raise AssertionError("constants are folded away when formulas are built")
        else:
            raise TypeError(f"not a formula: {f!r}")
    root = memo[(id(formula), True)]
    if root != len(nodes) - 1:  # the root was shared by a Not at the top: append an alias
        nodes.append(nodes[root])
    return NNF(tuple(atoms), tuple(literals), tuple(nodes))


@dataclass(frozen=True)
class CNF:
    """Clauses over propositional variables; variables ``0 .. len(atoms)-1`` are the atoms."""

    atoms: tuple[Atom, ...]
    n_vars: int
    clauses: tuple[tuple[int, ...], ...]
    unsatisfiable: bool = False
    aux_nodes: tuple[int, ...] = ()  # NNF node of auxiliary variable len(atoms) + k


def tseitin(nnf: NNF) -> CNF:
    """Tseitin (Plaisted-Greenbaum) clauses equisatisfiable with ``nnf``."""
    atoms = nnf.atoms
    if nnf.constant is not None:
        return CNF(atoms, len(atoms), (), unsatisfiable=not nnf.constant)
    n_vars = len(atoms)
    clauses: list[tuple[int, ...]] = []
    lit_of_node: dict[int, int] = {}
    aux_nodes: list[int] = []

    def literal(i: int) -> int:
        nonlocal n_vars
        if i in lit_of_node:
            return lit_of_node[i]
        node = nnf.nodes[i]
        if node.kind == "lit":
            lit = nnf.literals[node.index]
            out = 2 * lit.atom + (0 if lit.positive else 1)
        else:
            aux = 2 * n_vars
            n_vars += 1
            aux_nodes.append(i)
            kids = [literal(c) for c in node.children]
            if node.kind == "and":
                clauses.extend((aux ^ 1, k) for k in kids)
            else:
                clauses.append((aux ^ 1, *kids))
            out = aux
        lit_of_node[i] = out
        return out

    def assert_node(i: int) -> None:
        node = nnf.nodes[i]
        if node.kind == "and":
            for c in node.children:
                assert_node(c)
        elif node.kind == "or":
            clauses.append(tuple(literal(c) for c in node.children))
        else:
            clauses.append((literal(i),))

    assert_node(len(nnf.nodes) - 1)
    del literal, assert_node  # empties their cells: recursive closures are reference cycles
    return CNF(atoms, n_vars, tuple(dict.fromkeys(clauses)), aux_nodes=tuple(aux_nodes))


class NNFValuation:
    """Truth of every NNF node given the truth of every atom, vectorised by level."""

    def __init__(self, nnf: NNF) -> None:
        self.nnf = nnf
        nodes = nnf.nodes
        level = [0] * len(nodes)
        for i, nd in enumerate(nodes):
            if nd.kind != "lit":
                level[i] = 1 + max(level[c] for c in nd.children)
        lit_nodes = [i for i, nd in enumerate(nodes) if nd.kind == "lit"]
        self.lit_nodes = np.array(lit_nodes, dtype=np.intp)
        self.lit_atom = np.array([nnf.literals[nodes[i].index].atom for i in lit_nodes], dtype=np.intp)
        self.lit_pos = np.array([nnf.literals[nodes[i].index].positive for i in lit_nodes], dtype=bool)
        self.groups = []
        for lv in range(1, max(level, default=0) + 1):
            for kind in ("and", "or"):
                members = [i for i, nd in enumerate(nodes) if level[i] == lv and nd.kind == kind]
                if members:
                    children = np.array([c for i in members for c in nodes[i].children], dtype=np.intp)
                    starts = np.cumsum([0] + [len(nodes[i].children) for i in members[:-1]]).astype(np.intp)
                    self.groups.append((kind == "and", np.array(members, dtype=np.intp), children, starts))

    def nodes(self, atom_true: np.ndarray) -> np.ndarray:
        """Truth of each node (root last) for atom truths ``atom_true``: one point (a vector over
        the atoms) or many (a matrix, atoms by points, giving nodes by points)."""
        if self.nnf.constant is not None:
            return np.full((1,) + atom_true.shape[1:], self.nnf.constant)
        out = np.zeros((len(self.nnf.nodes),) + atom_true.shape[1:], dtype=bool)
        truth = atom_true[self.lit_atom]
        out[self.lit_nodes] = truth == (self.lit_pos if truth.ndim == 1 else self.lit_pos[:, None])
        for is_and, members, children, starts in self.groups:
            c = out[children]
            out[members] = (np.logical_and if is_and else np.logical_or).reduceat(c, starts, axis=0)
        return out
