"""Interval arithmetic and forward/backward propagation over the lowered DAG (6.5.3).

Every node of the cone of the asserted atoms holds an interval ``[lo, hi]``. The upward pass
evaluates each node's interval from its children's; the asserted literals then bound their atom
roots; the downward pass projects each node's interval back onto its children (``x = out - y`` for
sums, ``x in +-sqrt(out)`` for squares, ...). Passes alternate until the summed relative narrowing
of the variables falls below a threshold (the dissertation notes two rounds usually suffice).

Arithmetic is outward-correct: every computed bound is widened by ulps with ``np.nextafter``
(two for transcendental functions, whose library results may be off by one), ``sin`` and ``cos``
take their extrema where the interval contains ``pi/2 + k pi``, and operations that cannot narrow
safely (projections through ``sin``/``cos``/``tan``, through a product whose other factor
contains 0) leave the child unchanged. So an empty interval proves that the asserted literals
have no common solution in the domain box: a *safe* conclusion for the SAT core (8.2).
Operations are grouped by level and operator like the compiled kernels, one numpy call per group.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .compiled import KINDS, Columns, Program, distinct

_INF = np.inf
_TWO_PI = 2.0 * np.pi


def _down(x: np.ndarray, ulps: int = 1) -> np.ndarray:
    for _ in range(ulps):
        x = np.nextafter(x, -_INF)
    return x


def _up(x: np.ndarray, ulps: int = 1) -> np.ndarray:
    for _ in range(ulps):
        x = np.nextafter(x, _INF)
    return x


def _contains_point(lo: np.ndarray, hi: np.ndarray, t0: float, period: float) -> np.ndarray:
    """Whether ``[lo, hi]`` contains some ``t0 + k * period`` (conservatively true when huge)."""
    k = np.ceil((lo - t0) / period)
    return ((t0 + k * period) <= hi) | (np.abs(lo) > 1e15) | (np.abs(hi) > 1e15) | ((hi - lo) >= period)


def _periodic(lo: np.ndarray, hi: np.ndarray, fn, t_max: float, t_min: float) -> tuple[np.ndarray, np.ndarray]:
    """Range of sin or cos over ``[lo, hi]`` using its maxima at ``t_max + 2k pi``, minima at ``t_min``."""
    a, b = fn(lo), fn(hi)
    out_lo = np.where(_contains_point(lo, hi, t_min, _TWO_PI), -1.0, _down(np.minimum(a, b), 2))
    out_hi = np.where(_contains_point(lo, hi, t_max, _TWO_PI), 1.0, _up(np.maximum(a, b), 2))
    return np.maximum(out_lo, -1.0), np.minimum(out_hi, 1.0)


def _mul(al, ah, bl, bh) -> tuple[np.ndarray, np.ndarray]:
    with np.errstate(invalid="ignore"):
        p = np.stack([al * bl, al * bh, ah * bl, ah * bh])
    p = np.where(np.isnan(p), 0.0, p)  # 0 * inf contributes 0
    return _down(p.min(axis=0)), _up(p.max(axis=0))


def _div(al, ah, bl, bh) -> tuple[np.ndarray, np.ndarray]:
    """``a / b``; the whole line when ``b`` contains 0."""
    zero = (bl <= 0.0) & (bh >= 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        rl, rh = _mul(al, ah, _down(1.0 / bh), _up(1.0 / bl))
    return np.where(zero, -_INF, rl), np.where(zero, _INF, rh)


def _scaled(cl, ch, xl, xh) -> tuple[np.ndarray, np.ndarray]:
    """``c * x`` for linear terms: coefficients are mostly points, where this is two products
    (rounding is left to the caller's sum slack); otherwise the general product."""
    if not np.array_equal(cl, ch):
        return _mul(cl, ch, xl, xh)
    with np.errstate(invalid="ignore"):
        a, b = cl * xl, cl * xh
    lo, hi = np.minimum(a, b), np.maximum(a, b)  # NaN where 0 * inf: that term is 0
    return np.where(np.isnan(lo), 0.0, lo), np.where(np.isnan(hi), 0.0, hi)


def _even_inverse(ol, oh, xl, xh, root) -> tuple[np.ndarray, np.ndarray]:
    """Project ``out = f(x)`` for an even function with inverse ``root`` on ``[0, inf)``."""
    with np.errstate(invalid="ignore"):
        r_hi = _up(root(np.maximum(oh, 0.0)))
        r_lo = _down(root(np.maximum(ol, 0.0)))
    # x lies in [-r_hi, -r_lo] or in [r_lo, r_hi]: intersect each part with x, take the hull
    pl, ph = np.maximum(xl, r_lo), np.minimum(xh, r_hi)
    nl, nh = np.maximum(xl, -r_hi), np.minimum(xh, -r_lo)
    p_ok, n_ok = pl <= ph, nl <= nh
    lo = np.where(n_ok, nl, np.where(p_ok, pl, _INF))
    hi = np.where(p_ok, ph, np.where(n_ok, nh, -_INF))
    return lo, hi


@dataclass(frozen=True)
class _Specs:
    """Linear coefficients: numbers, or static nodes' values (``node >= 0``)."""

    value: np.ndarray
    node: np.ndarray | None  # None: all numbers

    def points(self, L: np.ndarray, H: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if self.node is None:
            return self.value, self.value
        at = np.maximum(self.node, 0)
        use = self.node >= 0
        return np.where(use, L[at], self.value), np.where(use, H[at], self.value)


def _specs(col: Columns, spec: np.ndarray, rows: Callable[[np.ndarray], np.ndarray]) -> _Specs:
    """The coefficients ``spec`` (indices into the spec columns), static nodes mapped by ``rows``."""
    nodes = col.spec_node[spec]
    if not (nodes >= 0).any():
        return _Specs(col.spec_value[spec], None)
    return _Specs(col.spec_value[spec], np.where(nodes >= 0, rows(np.maximum(nodes, 0)), -1))


@dataclass(frozen=True)
class _Group:
    kind: str
    nodes: np.ndarray
    args: tuple[np.ndarray, ...]  # child node ids per argument position (lin: the terms, flattened)
    coefs: _Specs | None = None  # lin: each term's coefficient
    offsets: _Specs | None = None  # lin: each member's offset
    starts: np.ndarray | None = None
    owner: np.ndarray | None = None
    terms: np.ndarray | None = None  # lin: number of terms of each member
    param: np.ndarray | None = None


def _groups(col: Columns, members: np.ndarray, copies: tuple[Callable, np.ndarray] | None = None) -> list[_Group]:
    """The dynamic nodes ``members`` (sorted by level and operator) grouped by level and
    operator, with their argument index arrays: node ids, or with ``copies = (row, copy)``
    the rows ``row(copy[i], node)`` of member ``i``'s copy of each node
    (:meth:`IntervalPropagator.literal_boxes`)."""
    plan = []
    for i, j in col.runs(members):
        ids = members[i:j]
        if copies is None:
            def rows(nodes: np.ndarray, owner: np.ndarray | None = None) -> np.ndarray:
                return nodes
        else:
            row, copy = copies[0], copies[1][i:j]

            def rows(nodes: np.ndarray, owner: np.ndarray | None = None) -> np.ndarray:
                return row(copy if owner is None else copy[owner], nodes)
        kind = KINDS[col.kind[ids[0]]]
        if kind == "lin":
            sizes = col.m[ids]
            owner, terms, coefs, _ = col.linear_terms(ids)
            plan.append(_Group(
                kind, rows(ids), (rows(terms, owner),), coefs=_specs(col, coefs, lambda n: rows(n, owner)),
                offsets=_specs(col, col.spec_start[ids] + sizes, rows),
                starts=(np.cumsum(sizes) - sizes).astype(np.intp), owner=owner, terms=sizes.astype(float)))
        else:
            args = (col.arg0[ids],) if col.arg1[ids[0]] < 0 else (col.arg0[ids], col.arg1[ids])
            plan.append(_Group(kind, rows(ids), tuple(rows(a) for a in args),
                               param=col.value[ids] if kind == "powc" else None))
    return plan


COPY_PLANS = 16  # root lists whose plan of private cone copies a propagator keeps


class IntervalPropagator:
    """Interval propagation for sets of asserted atom roots of one :class:`Program`.

    Static nodes (constants, parameters and what depends on them only) get their intervals once
    per set of parameter values; propagation then narrows the variables and dynamic nodes only.
    """

    def __init__(self, program: Program, roots: list[int] | None = None, max_rounds: int = 4,
                 threshold: float = 1e-2) -> None:
        self.program = program
        self.roots = None if roots is None else tuple(sorted(set(roots)))
        self._root_set = set(self.roots or ())
        self.max_rounds = max_rounds
        self.threshold = threshold
        self._plans: dict[tuple[int, ...], list[_Group]] = {}
        self._narrows: np.ndarray | None = None  # per node: bounding it can narrow a variable
        self._copy_plans: dict[tuple[int, ...], tuple[np.ndarray, np.ndarray, np.ndarray, list[_Group]]] = {}
        # (parameter generation, node count) and the node intervals with the static ones set
        self._static: tuple[tuple[int, int], np.ndarray, np.ndarray] | None = None

    def _all_roots(self, roots: list[int], whole: bool = False) -> tuple[int, ...]:
        """The plan key: the registered root set when ``roots`` are many of them (one plan per
        problem instead of one per query) or ``whole`` asks for it, else the roots' own smaller
        cone."""
        if (self.roots is not None and (whole or 3 * len(roots) > len(self.roots))
                and set(roots) <= self._root_set):
            return self.roots
        return tuple(sorted(set(roots)))

    def _plan(self, roots: tuple[int, ...]) -> list[_Group]:
        plan = self._plans.get(roots)
        if plan is not None:
            return plan
        plan = _groups(self.program.columns(), self.program.layout(roots).dynamic)
        self._plans[roots] = plan
        return plan

    def narrows(self, roots: list[int]) -> np.ndarray:
        """Per root, whether bounding it can narrow some variable at all: some path from it
        down to a variable passes only operators the downward pass projects through (not
        ``sin``, ``cos`` or ``tan``). Computed once per node table, level by level."""
        program = self.program
        col = program.columns()
        if self._narrows is None or len(self._narrows) != col.size:
            ok = np.zeros(col.size, dtype=bool)
            ok[: program.n_vars] = True
            members = col.by_level(np.flatnonzero(~col.static & (col.kind != KINDS.index("var"))))
            for i, j in col.runs(members):
                ids = members[i:j]
                kind = KINDS[col.kind[ids[0]]]
                if kind == "lin":
                    owner, terms, _, _ = col.linear_terms(ids)
                    ok[ids] = np.bincount(owner, weights=ok[terms], minlength=len(ids)) > 0
                elif kind not in ("sin", "cos", "tan"):
                    ok[ids] = ok[col.arg0[ids]] | (ok[col.arg1[ids]] & (col.arg1[ids] >= 0))
            self._narrows = ok
        return self._narrows[np.asarray(roots, dtype=np.intp)]

    def _copies(self, groups: tuple[tuple[int, ...], ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[_Group]]:
        """A private copy of the cone of each group of roots, all in one plan: row ``i`` holds
        node ``node[i]`` of copy ``copy[i]``, and ``top`` the rows of the groups' roots, group
        by group. One propagation of this plan is one independent propagation per group, at the
        cost of one (the plan is kept for the last few group lists)."""
        found = self._copy_plans.get(groups)
        if found is not None:
            return found
        program = self.program
        col = program.columns()
        size = len(program.nodes)
        flat = np.array([r for g in groups for r in g], dtype=np.intp)
        owner = np.repeat(np.arange(len(groups)), [len(g) for g in groups])
        at, node = col.cones(flat, size)
        keys = distinct(owner[at] * size + node)[0]  # each (copy, node) once, in that order
        copy, node = keys // size, keys % size

        def row(of_copy: np.ndarray, of_node: np.ndarray) -> np.ndarray:
            return np.searchsorted(keys, of_copy * size + of_node)

        dynamic = np.flatnonzero(~col.static[node] & (col.kind[node] != KINDS.index("var")))
        by = dynamic[np.lexsort((col.kind[node[dynamic]], col.glevel[node[dynamic]]))]  # rows by level
        found = (node, copy, row(owner, flat), _groups(col, node[by], (row, copy[by])))
        self._copy_plans[groups] = found
        while len(self._copy_plans) > COPY_PLANS:
            del self._copy_plans[next(iter(self._copy_plans))]
        return found

    def initial(self, lo: np.ndarray, hi: np.ndarray, nodes: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Node intervals for variable boxes ``lo``/``hi`` (of every node, or of the rows
        holding ``nodes``): static nodes are the points the kernels compute for the current
        parameter values (a static subterm is a constant of the problem, as a folded constant
        is), the rest unbounded."""
        program = self.program
        key = (program.param_generation, len(program.nodes))
        if self._static is None or self._static[0] != key:
            values = program.static_values()
            L = np.where(np.isnan(values), -_INF, values)
            H = np.where(np.isnan(values), _INF, values)
            self._static = (key, L, H)
        nv = len(lo)
        if nodes is None:
            L, H = self._static[1].copy(), self._static[2].copy()
            L[:nv], H[:nv] = lo, hi
            return L, H
        L, H = self._static[1][nodes], self._static[2][nodes]
        at = np.flatnonzero(nodes < nv)
        L[at], H[at] = lo[nodes[at]], hi[nodes[at]]
        return L, H

    def ranges(self, var_lo: np.ndarray, var_hi: np.ndarray, roots: list[int]) -> tuple[np.ndarray, np.ndarray]:
        """One upward pass: the interval of every node of the roots' cone over the box."""
        L, H = self.initial(var_lo, var_hi)
        with np.errstate(all="ignore"):
            self._upward(self._plan(self._all_roots(roots)), L, H)
        return L, H

    def propagate(self, var_lo: np.ndarray, var_hi: np.ndarray, roots: list[int],
                  root_lo: np.ndarray, root_hi: np.ndarray, whole: bool = False) -> tuple[np.ndarray, np.ndarray] | None:
        """Narrow the variable box given that each root node lies in ``[root_lo, root_hi]``.
        ``whole``: over the plan of every registered root (one the caller needs anyway, as for
        level-0 propagation followed by :meth:`ranges`).

        Returns the narrowed ``(lo, hi)`` of the variables, or None when some interval became
        empty (the roots' bounds are jointly infeasible in the box).
        """
        plan = self._plan(self._all_roots(roots, whole))
        L, H = self.initial(var_lo, var_hi)
        r = np.array(roots, dtype=np.intp)
        nv = self.program.n_vars
        width0 = np.maximum(var_hi - var_lo, 1e-300)
        with np.errstate(all="ignore"):
            for _ in range(self.max_rounds):
                before_lo, before_hi = L[:nv].copy(), H[:nv].copy()
                self._upward(plan, L, H)
                np.maximum.at(L, r, root_lo)
                np.minimum.at(H, r, root_hi)
                if np.any(L > H):
                    return None
                for g in reversed(plan):
                    self._backward(g, L, H)
                if np.any(L > H) or np.any(np.isnan(L[:nv])) or np.any(np.isnan(H[:nv])):
                    return None
                change = (np.abs(L[:nv] - before_lo) + np.abs(before_hi - H[:nv])) / width0
                if not np.isfinite(change).all() or change.sum() < self.threshold:
                    break
        return L[:nv].copy(), H[:nv].copy()

    def literal_boxes(self, var_lo: np.ndarray, var_hi: np.ndarray, roots: list[int], root_lo: np.ndarray,
                      root_hi: np.ndarray, rounds: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For each root ``j`` on its own, the box in which it can lie in ``[root_lo[j],
        root_hi[j]]``: the candidate literals of a clause, each propagated alone, so that local
        search can start inside the part of the box where a disjunct can hold.

        Every root propagates in a private copy of its cone (:meth:`_copies`), ``rounds``
        forward and backward passes. Returns ``(lo, hi)`` of shape ``(n_vars, len(roots))``
        (a variable outside a root's cone keeps the box) and, per root, whether its box is
        non-empty (an empty one proves the literal false in the box)."""
        node, copy, L, H, possible = self._propagate_copies(
            var_lo, var_hi, tuple((r,) for r in roots), root_lo, root_hi, rounds)
        k = len(roots)
        lo, hi = np.repeat(var_lo[:, None], k, axis=1), np.repeat(var_hi[:, None], k, axis=1)
        at = np.flatnonzero(node < len(var_lo))
        lo[node[at], copy[at]], hi[node[at], copy[at]] = L[at], H[at]
        return lo, hi, possible

    def each_with(self, var_lo: np.ndarray, var_hi: np.ndarray, shared: list[int], shared_lo: np.ndarray,
                  shared_hi: np.ndarray, roots: list[int], root_lo: np.ndarray, root_hi: np.ndarray,
                  rounds: int) -> np.ndarray:
        """Per root ``j``: whether it can lie in ``[root_lo[j], root_hi[j]]`` together with the
        ``shared`` roots in their bounds, in the box (False: proved impossible). Each pair is
        one private copy of the cones of the shared roots and root ``j``, all propagated in one
        plan (``rounds`` passes): the disjuncts of a clause each with the asserted literals."""
        groups = tuple((*shared, r) for r in roots)
        bound_lo = np.concatenate([np.append(shared_lo, lo) for lo in root_lo]) if len(roots) else root_lo
        bound_hi = np.concatenate([np.append(shared_hi, hi) for hi in root_hi]) if len(roots) else root_hi
        return self._propagate_copies(var_lo, var_hi, groups, bound_lo, bound_hi, rounds)[4]

    def _propagate_copies(self, var_lo: np.ndarray, var_hi: np.ndarray, groups: tuple[tuple[int, ...], ...],
                          bound_lo: np.ndarray, bound_hi: np.ndarray, rounds: int
                          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``rounds`` forward and backward passes over private copies of the groups' cones with
        the groups' roots bounded (``bound_lo/hi`` group by group, root by root): the rows'
        nodes and copies, their intervals, and per group whether none became empty."""
        node, copy, r, plan = self._copies(groups)
        L, H = self.initial(var_lo, var_hi, node)
        with np.errstate(all="ignore"):
            for _ in range(rounds):
                self._upward(plan, L, H)
                np.maximum.at(L, r, bound_lo)
                np.minimum.at(H, r, bound_hi)
                for g in reversed(plan):
                    self._backward(g, L, H)
            empty = (L > H) | np.isnan(L) | np.isnan(H)
        return node, copy, L, H, np.bincount(copy[empty], minlength=len(groups)) == 0

    # forward ------------------------------------------------------------------------------
    def _upward(self, plan: list[_Group], L: np.ndarray, H: np.ndarray) -> None:
        """One upward pass: every group's interval from its arguments', intersected with what
        its rows already hold."""
        for g in plan:
            lo, hi = self._forward(g, L, H)
            L[g.nodes] = np.maximum(L[g.nodes], lo)
            H[g.nodes] = np.minimum(H[g.nodes], hi)

    def _forward(self, g: _Group, L: np.ndarray, H: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        k = g.kind
        al, ah = L[g.args[0]], H[g.args[0]]
        if k == "lin":
            tl, th = _scaled(*g.coefs.points(L, H), al, ah)
            ol, oh = g.offsets.points(L, H)
            lo = np.add.reduceat(tl, g.starts) + ol
            hi = np.add.reduceat(th, g.starts) + oh
            n = g.terms + 1.0  # one rounding per product and per addition
            return _down(lo - np.abs(lo) * 2.3e-16 * n), _up(hi + np.abs(hi) * 2.3e-16 * n)
        if k in ("mul", "div", "min", "max"):
            bl, bh = L[g.args[1]], H[g.args[1]]
            if k == "mul":
                return _mul(al, ah, bl, bh)
            if k == "div":
                return _div(al, ah, bl, bh)
            if k == "min":
                return np.minimum(al, bl), np.minimum(ah, bh)
            return np.maximum(al, bl), np.maximum(ah, bh)
        if k == "sqr":
            a2, b2 = al * al, ah * ah
            lo = np.where(al >= 0, a2, np.where(ah <= 0, b2, 0.0))
            return _down(lo), _up(np.maximum(a2, b2))
        if k == "powc":
            return self._pow_forward(al, ah, g.param)
        if k == "sqrt":
            return _down(np.sqrt(np.maximum(al, 0.0))), np.where(ah < 0, -_INF, _up(np.sqrt(np.maximum(ah, 0.0))))
        if k == "exp":
            return np.maximum(_down(np.exp(al), 2), 0.0), _up(np.exp(ah), 2)
        if k == "log":
            return _down(np.log(np.maximum(al, 0.0)), 2), np.where(ah <= 0, -_INF, _up(np.log(np.maximum(ah, 0.0)), 2))
        if k == "abs":
            lo = np.where(al >= 0, al, np.where(ah <= 0, -ah, 0.0))
            return lo, np.maximum(np.abs(al), np.abs(ah))
        if k == "sin":
            return _periodic(al, ah, np.sin, np.pi / 2, -np.pi / 2)
        if k == "cos":
            return _periodic(al, ah, np.cos, 0.0, np.pi)
        if k == "tan":
            pole = _contains_point(al, ah, np.pi / 2, np.pi)
            return np.where(pole, -_INF, _down(np.tan(al), 2)), np.where(pole, _INF, _up(np.tan(ah), 2))
        raise AssertionError(k)

    @staticmethod
    def _pow_forward(al, ah, p) -> tuple[np.ndarray, np.ndarray]:
        integer = p == np.round(p)
        a, b = al ** p, ah ** p
        lo_e, hi_e = np.minimum(a, b), np.maximum(a, b)
        straddles = (al < 0) & (ah > 0)
        even = integer & (np.mod(p, 2) == 0)
        # integer powers: monotone on each half-line; across 0 even powers bottom out at 0,
        # odd positive powers stay monotone, negative powers blow up
        lo = np.where(straddles, np.where(p < 0, -_INF, np.where(even, 0.0, a)), lo_e)
        hi = np.where(straddles, np.where(p < 0, _INF, np.where(even, hi_e, b)), hi_e)
        # non-integer powers are defined for x >= 0 only (math.pow semantics)
        c = np.maximum(al, 0.0) ** p
        d = np.where(ah < 0, np.nan, ah ** p)
        lo = np.where(integer, lo, np.minimum(c, d))
        hi = np.where(integer, hi, np.where(ah < 0, -_INF, np.maximum(c, d)))
        lo = np.where(np.isnan(lo), -_INF, lo)
        hi = np.where(np.isnan(hi), _INF, hi)
        return _down(lo, 2), _up(hi, 2)

    # backward -----------------------------------------------------------------------------
    def _narrow(self, L: np.ndarray, H: np.ndarray, idx: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
        lo = np.where(np.isnan(lo), -_INF, lo)
        hi = np.where(np.isnan(hi), _INF, hi)
        np.maximum.at(L, idx, _down(lo))
        np.minimum.at(H, idx, _up(hi))

    def _backward(self, g: _Group, L: np.ndarray, H: np.ndarray) -> None:
        k = g.kind
        ol, oh = L[g.nodes], H[g.nodes]
        a = g.args[0]
        al, ah = L[a], H[a]
        if k == "lin":
            cl, ch = g.coefs.points(L, H)
            tl, th = _scaled(cl, ch, al, ah)
            sl = np.add.reduceat(tl, g.starts)[g.owner]
            sh = np.add.reduceat(th, g.starts)[g.owner]
            # the other terms' sum, computed by subtraction (valid while all finite)
            others_l, others_h = sl - tl, sh - th
            finite = np.isfinite(others_l) & np.isfinite(others_h)
            slack = (np.abs(sl) + np.abs(sh) + 1.0) * 1e-15 * g.terms[g.owner]
            off_l, off_h = g.offsets.points(L, H)
            t_lo = ol[g.owner] - off_h[g.owner] - others_h - slack
            t_hi = oh[g.owner] - off_l[g.owner] - others_l + slack
            if np.array_equal(cl, ch):  # numeric coefficients: divide, none where 0
                c = cl
                x_lo = np.where(c > 0, t_lo / c, np.where(c < 0, t_hi / c, -_INF))
                x_hi = np.where(c > 0, t_hi / c, np.where(c < 0, t_lo / c, _INF))
            else:
                x_lo, x_hi = _div(t_lo, t_hi, cl, ch)
            self._narrow(L, H, a, np.where(finite, x_lo, -_INF), np.where(finite, x_hi, _INF))
            return
        if k in ("mul", "div", "min", "max"):
            b = g.args[1]
            bl, bh = L[b], H[b]
            if k == "mul":  # a = out / b where b excludes 0, and symmetrically
                lo, hi = _div(ol, oh, bl, bh)
                self._narrow(L, H, a, lo, hi)
                lo, hi = _div(ol, oh, L[a], H[a])
                self._narrow(L, H, b, lo, hi)
            elif k == "div":  # out = a / b: a = out * b; b = a / out
                lo, hi = _mul(ol, oh, bl, bh)
                self._narrow(L, H, a, lo, hi)
                lo, hi = _div(L[a], H[a], ol, oh)
                self._narrow(L, H, b, lo, hi)
            elif k == "min":  # both arguments are >= the minimum
                self._narrow(L, H, a, ol, np.full_like(ol, _INF))
                self._narrow(L, H, b, ol, np.full_like(ol, _INF))
            else:
                self._narrow(L, H, a, np.full_like(oh, -_INF), oh)
                self._narrow(L, H, b, np.full_like(oh, -_INF), oh)
            return
        if k == "sqr":
            self._narrow(L, H, a, *_even_inverse(ol, oh, al, ah, np.sqrt))
        elif k == "abs":
            self._narrow(L, H, a, *_even_inverse(ol, oh, al, ah, lambda v: v))
        elif k == "sqrt":
            o = np.maximum(ol, 0.0)
            self._narrow(L, H, a, np.where(oh < 0, _INF, o * o), oh * oh)
        elif k == "exp":
            self._narrow(L, H, a, _down(np.log(np.maximum(ol, 0.0)), 2), _up(np.log(oh), 2))
        elif k == "log":
            self._narrow(L, H, a, _down(np.exp(ol), 2), _up(np.exp(oh), 2))
        elif k == "powc":
            p = g.param
            odd = (p == np.round(p)) & (np.mod(p, 2) == 1) & (p > 0)
            even = (p == np.round(p)) & (np.mod(p, 2) == 0) & (p > 0)
            frac = (p != np.round(p)) & (p > 0)
            root = lambda v: np.sign(v) * np.abs(v) ** (1.0 / p)  # noqa: E731
            lo = np.where(odd | frac, root(ol), -_INF)
            hi = np.where(odd | frac, root(oh), _INF)
            elo, ehi = _even_inverse(ol, oh, al, ah, lambda v: v ** (1.0 / p))
            lo = np.where(even, elo, lo)
            hi = np.where(even, ehi, hi)
            self._narrow(L, H, a, _down(lo, 2), _up(hi, 2))
        # sin, cos, tan: no narrowing through periodic functions (still outward-correct)
