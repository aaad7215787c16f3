"""Compiled evaluation: values and reverse-mode gradients of term DAGs as generated numpy code.

The search evaluates the same few hundred nodes thousands of times, so it never walks the term
tree. A :class:`Program` lowers terms to a flat node table: ``x ** 2`` becomes a square,
``a ** b`` ``exp(b * log(a))``, structurally equal nodes are merged, and every sum with scaled
terms becomes one *linear* node ``sum_j c_j x_j + c_0``. A node that depends on no variable
(a constant, a parameter, or anything computed from those only) is *static*: it is computed once
per set of parameter values, not once per step. So the coefficients of a linear node may be any
static subterms, not only numbers: ``(sqrt(v*v + 2*acc*s) - v) / acc`` with a parameter ``acc``
is one linear node over ``sqrt(...)`` and ``v`` with coefficients ``1/acc`` and ``-1/acc``.

A :class:`Kernel` then generates straight-line Python source for a chosen set of root nodes:
dynamic nodes are grouped by DAG level and operator, and each group is a few numpy calls over all
of its nodes and all seeds at once (rows are nodes, columns are seeds). A group of linear nodes is
summed as term-major blocks in one reduction. The forward pass also stores every local
partial derivative, so the backward pass is operator-agnostic: per level, one gather, one multiply
and one reduction accumulate the adjoints of that level's children. This is the grouping measured at about
470x a tree walk (docs/design.md, "Solver figures"). A generated ``prelude`` computes the static rows, the
coefficients and the constant derivatives whenever the parameter values change.

Numerical faults (``log`` of a negative number, ``0/0``) produce NaN values; callers run kernels
under ``np.errstate(all="ignore")`` and treat NaN memberships as violated. Infinite local
derivatives are clamped to a large finite value, so that multiplying one by a zero adjoint does not
turn a seed's gradient into NaN.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from itertools import chain
from types import CodeType
from typing import NamedTuple, Union

import numpy as np

from .terms import Op, Param, Term, Var, as_term

_DERIV_CLAMP = 1e150
# the operators lowering dispatches on most, bound once (an enum member's attribute lookup is
# slow enough to show in the lowering of a few hundred atoms)
_CONST, _ADD, _SUB, _NEG, _MUL, _DIV, _VAR, _POW = Op.CONST, Op.ADD, Op.SUB, Op.NEG, Op.MUL, Op.DIV, Op.VAR, Op.POW
BUFFER_SIZES = 8  # numbers of seeds a kernel keeps evaluation buffers for
CODE_CACHE = 256  # generated kernel sources whose compiled code is kept


@functools.lru_cache(maxsize=CODE_CACHE)
def compiled_code(source: str) -> CodeType:
    """The code object of a generated kernel source. Kernels name their index and coefficient
    arrays instead of spelling them out, so kernels of the same shape (a problem's instances, the
    per-clause kernels of one problem, a template's bindings) share one source, compiled once per
    process: compiling costs about as much as generating a small kernel."""
    return compile(source, "<cnsmt kernel>", "exec")

_UNARY_KINDS = {
    Op.SQRT: "sqrt",
    Op.SIN: "sin",
    Op.COS: "cos",
    Op.TAN: "tan",
    Op.EXP: "exp",
    Op.LOG: "log",
    Op.ABS: "abs",
}
_BINARY_KINDS = {Op.MUL: "mul", Op.DIV: "div", Op.MIN: "min", Op.MAX: "max"}


class Node(NamedTuple):
    """One node of the lowered DAG.

    ``param`` is the constant's value, the variable's or parameter's index, the power's exponent,
    or for a linear node ``(m, specs)``: its ``args`` are the terms ``x_1..x_m`` followed by the
    static nodes its coefficients use, and ``specs`` holds the ``m`` coefficients and the offset,
    each a number or ``(node,)``, a static node's value (:class:`Columns` flattens them). ``level``
    counts dynamic nodes only (0 for variables and static nodes); ``slevel`` orders static nodes.
    """

    kind: str
    args: tuple[int, ...]
    param: object
    level: int
    static: bool = False
    slevel: int = 0


_new_node = tuple.__new__  # a Node from its fields, skipping the generated __new__ (hot in lowering)


class Layout(NamedTuple):
    """The nodes of a cone by role, each in evaluation order: constants, parameters, other
    static nodes (by static level and operator), dynamic nodes (by level and operator); variables
    are not listed."""

    consts: np.ndarray
    params: np.ndarray
    static: np.ndarray
    dynamic: np.ndarray


KINDS = ("var", "const", "param", "lin", "sqr", "powc", "mul", "div", "min", "max", *_UNARY_KINDS.values())
_KIND_CODE = {k: i for i, k in enumerate(KINDS)}


class Columns:
    """The node table as numpy columns, so that kernels gather their index arrays per group
    instead of walking nodes one by one. ``value``: a constant's value, a power's exponent, a
    variable's or parameter's index. A linear node's terms are its first ``m`` arguments,
    ``args[arg_start:arg_start + m]``; its coefficients and then its offset are
    ``spec_value/spec_node[spec_start:spec_start + m + 1]`` (``spec_node`` is the static node a
    coefficient reads, -1 for a number). ``glevel`` is the level grouping uses: the static level
    for static nodes, else the level."""

    _INT = ("kind", "static", "level", "slevel", "spec_node", "nargs", "args")
    _FLOAT = ("value", "spec_value")

    def __init__(self) -> None:
        self.size = 0
        self._lists: dict[str, list] = {name: [] for name in self._INT + self._FLOAT}
        self._lin_m: list[int] = []  # the linear nodes' term counts, in node order
        self.static = np.zeros(0, dtype=bool)
        self.kind = self.level = self.slevel = self.glevel = self.arg0 = self.arg1 = self.m = np.zeros(0, dtype=np.intp)
        self.spec_start = self.spec_node = np.zeros(0, dtype=np.intp)
        self.nargs = self.arg_start = self.args = self.nspecs = np.zeros(0, dtype=np.intp)
        self.value = self.spec_value = np.zeros(0)
        self.static_specs = False  # some linear coefficient reads a static node

    def extend(self, nodes: Sequence[Node], numeric: bool = False) -> None:
        """Add the columns of ``nodes[self.size:]``; ``numeric``: every linear coefficient is a
        number (a program without parameters). Python touches each new node a few times; the
        columns derived from others (first arguments, term counts, starts) are numpy gathers."""
        new = nodes[self.size:]
        if not new:
            return
        cols = self._lists
        kinds, argss, params, levels, statics, slevels = zip(*new)
        cols["kind"] += map(_KIND_CODE.__getitem__, kinds)
        cols["static"] += statics
        cols["level"] += levels
        cols["slevel"] += slevels
        cols["nargs"] += map(len, argss)
        cols["args"] += chain.from_iterable(argss)  # every argument, terms and static coefficients: the edges
        lin = [p for k, p in zip(kinds, params) if k == "lin"]
        self._lin_m += [p[0] for p in lin]  # type: ignore[index]
        cols["value"] += [p if type(p) is float else 0.0 if p is None or k == "lin" else float(p)  # type: ignore[arg-type]
                          for k, p in zip(kinds, params)]
        specs = chain.from_iterable(p[1] for p in lin)  # type: ignore[index]
        if numeric:
            cols["spec_value"] += specs
            cols["spec_node"] += [-1] * (len(cols["spec_value"]) - len(cols["spec_node"]))
        else:
            for sp in specs:
                static = isinstance(sp, tuple)
                cols["spec_value"].append(0.0 if static else sp)
                cols["spec_node"].append(sp[0] if static else -1)
        self.size = len(nodes)
        for name in self._INT:
            setattr(self, name, np.array(cols[name], dtype=np.intp))
        for name in self._FLOAT:
            setattr(self, name, np.array(cols[name], dtype=float))
        self.static = self.static.astype(bool)
        self.glevel = np.where(self.static, self.slevel, self.level)
        is_lin = self.kind == _KIND_CODE["lin"]
        self.m = np.zeros(self.size, dtype=np.intp)
        self.m[is_lin] = self._lin_m
        self.nspecs = np.where(is_lin, self.m + 1, 0)
        # where each node's arguments (a linear node's terms first) and coefficients start in the
        # flat columns
        self.arg_start = np.cumsum(self.nargs) - self.nargs
        self.spec_start = np.cumsum(self.nspecs) - self.nspecs
        self.arg0 = np.full(self.size, -1, dtype=np.intp)
        self.arg1 = np.full(self.size, -1, dtype=np.intp)
        unary, binary = self.nargs > 0, (self.nargs > 1) & ~is_lin
        self.arg0[unary] = self.args[self.arg_start[unary]]
        self.arg1[binary] = self.args[self.arg_start[binary] + 1]
        self.static_specs = bool((self.spec_node >= 0).any())

    def by_level(self, members: np.ndarray) -> np.ndarray:
        """``members`` in evaluation order: by (static) level, then operator, then id."""
        return members[np.lexsort((members, self.kind[members], self.glevel[members]))]

    def runs(self, members: np.ndarray) -> list[tuple[int, int]]:
        """``(start, stop)`` of the maximal runs of ``members`` with equal level and operator."""
        if not len(members):
            return []
        level, kind = self.glevel[members], self.kind[members]
        cuts = np.flatnonzero((level[1:] != level[:-1]) | (kind[1:] != kind[:-1])) + 1
        bounds = [0, *cuts.tolist(), len(members)]
        return list(zip(bounds, bounds[1:]))

    def _arguments(self, node: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The arguments of ``node`` (all of them, node by node) and how many each has."""
        count = self.nargs[node]
        return self.args[np.repeat(self.arg_start[node] - (np.cumsum(count) - count), count)
                         + np.arange(int(count.sum()))], count

    def cone(self, roots: np.ndarray, size: int) -> np.ndarray:
        """The nodes ``roots`` depend on, roots included, in id order: breadth first, one level
        of the DAG per round."""
        seen = np.zeros(size, dtype=bool)
        node = distinct(roots)[0]
        seen[node] = True
        while len(node):
            child, _ = self._arguments(node)
            child = child[~seen[child]]
            seen[child] = True
            node = distinct(child)[0]
        return np.flatnonzero(seen)

    def cones(self, roots: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
        """The cone of each of ``roots`` (the root and every node it depends on), as pairs
        ``(copy[i], node[i])``: ``copy`` is the position in ``roots``. Breadth first, one
        level of the DAG per round for all roots at once."""
        k = len(roots)
        seen = np.zeros((k, size), dtype=bool)
        copy, node = np.arange(k), np.asarray(roots, dtype=np.intp)
        seen[copy, node] = True
        copies, nodes = [copy], [node]
        while len(node):
            child, count = self._arguments(node)
            owner = np.repeat(copy, count)
            fresh = ~seen[owner, child]
            key = np.sort(owner[fresh] * size + child[fresh])
            if not len(key):
                break
            key = key[np.concatenate(([True], key[1:] != key[:-1]))]  # each (copy, node) once
            copy, node = key // size, key % size
            seen[copy, node] = True
            copies.append(copy)
            nodes.append(node)
        return np.concatenate(copies), np.concatenate(nodes)

    def linear_terms(self, members: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The terms of the linear nodes ``members``, member by member: ``(owner, node,
        coefficient spec, within)`` per term (``owner`` the member's position, ``within`` the
        term's), and no offsets: member ``i``'s offset is spec ``spec_start[members[i]] + m``."""
        m = self.m[members]
        total = int(m.sum())
        owner = np.repeat(np.arange(len(members)), m)
        within = np.arange(total) - np.repeat(np.cumsum(m) - m, m)
        node = self.args[np.repeat(self.arg_start[members], m) + within]
        return owner, node, np.repeat(self.spec_start[members], m) + within, within


Coefficient = Union[float, Term]  # a number, or a static term once a parameter is involved
Spec = Union[float, tuple[int]]  # a linear node's coefficient: a number, or (static node,)


def distinct(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct values of ``values``, sorted, and how often each occurs. (``np.unique``
    would do, but its first call imports ``numpy.ma``, some 30 ms: longer than a whole query.)"""
    values = np.sort(values)
    first = np.flatnonzero(np.concatenate(([True], values[1:] != values[:-1]))) if len(values) else values
    return values[first], np.diff(np.append(first, len(values)))


def _bits(bits: int) -> frozenset[int]:
    """The positions of the set bits of ``bits``."""
    out = []
    while bits:
        low = bits & -bits
        out.append(low.bit_length() - 1)
        bits ^= low
    return frozenset(out)


def _times(c: Coefficient, t: Term) -> Coefficient:
    if isinstance(c, float):
        if t.op is Op.CONST:
            return c * t.value
        return t if c == 1.0 else c * t
    return c * t


def _divided(c: Coefficient, t: Term) -> Coefficient:
    if isinstance(c, float) and t.op is Op.CONST:
        return c / t.value
    return c / t


def _plus(a: Coefficient, b: Coefficient) -> Coefficient:
    if isinstance(a, float) and isinstance(b, float):
        return a + b
    if isinstance(a, float) and a == 0.0:
        return b
    if isinstance(b, float) and b == 0.0:
        return a
    return as_term(a) + b


class ParameterValues:
    """A program's current parameter values and how often they changed (``generation``):
    kernels keep this, not their program, whose kernel cache holds them (no reference cycle)."""

    __slots__ = ("values", "generation")

    def __init__(self, values: np.ndarray) -> None:
        self.values = values
        self.generation = 0


class Program:
    """The lowered node table of a problem's terms over a fixed variable order.

    Variables are nodes ``0 .. n_vars-1``, parameters the next ``n_params`` nodes. Terms are
    lowered on demand with :meth:`node_of`, which returns the node id of a term; equal terms and
    equal lowered nodes share one id. Parameter values are not part of the code: kernels read
    them from :attr:`param_values`, set per solve with :meth:`set_parameters`.
    """

    def __init__(self, variables: Sequence[Var], parameters: Sequence[Param] = ()) -> None:
        self.variables = tuple(variables)
        self.parameters = tuple(parameters)
        nv = len(self.variables)
        self.nodes: list[Node] = [Node("var", (), i, 0) for i in range(nv)]
        self.nodes += [Node("param", (), k, 0, static=True) for k in range(len(self.parameters))]
        # per node, the variables it depends on as a bit set (bit i: variable i)
        self._support: list[int] = [1 << i for i in range(nv)] + [0] * len(self.parameters)
        self._var_index = {id(v): i for i, v in enumerate(self.variables)}
        self._param_node = {id(p): nv + k for k, p in enumerate(self.parameters)}
        # without parameters the only static terms are numbers (and the rare constant term that
        # did not fold, such as log(-1)), so lowering need not look for static subterms
        self._has_params = bool(self.parameters)
        self._parameters = ParameterValues(np.zeros(len(self.parameters)))
        self._by_key: dict[tuple, int] = {}
        self._by_term: dict[int, int] = {}
        self._static_term: dict[int, bool] = {}
        self._keep: list[Term] = []  # terms memoised by id must stay alive
        self._kernels: dict[tuple[int, ...], Kernel] = {}
        self._layouts: dict[tuple[int, ...], Layout] = {}
        self._columns = Columns()
        self._static_values: tuple[tuple[int, int], np.ndarray] | None = None

    @property
    def n_vars(self) -> int:
        return len(self.variables)

    @property
    def param_values(self) -> np.ndarray:
        return self._parameters.values

    @property
    def param_generation(self) -> int:
        return self._parameters.generation

    def set_parameters(self, values: np.ndarray) -> None:
        """The parameter values every kernel and interval propagation reads from now on."""
        if len(values) != len(self.parameters):
            raise ValueError(f"{len(self.parameters)} parameter values needed, got {len(values)}")
        state = self._parameters
        if not np.array_equal(values, state.values):
            state.values = np.array(values, dtype=float)
            state.generation += 1

    # lowering -----------------------------------------------------------------------------
    def _add(self, kind: str, args: tuple[int, ...], param: object) -> int:
        key = (kind, args, param)
        found = self._by_key.get(key)
        if found is not None:
            return found
        nodes, support = self.nodes, self._support
        level = slevel = 0
        static = True
        bits = 0
        for a in args:
            nd = nodes[a]
            bits |= support[a]
            if nd.static:
                if nd.slevel >= slevel:
                    slevel = nd.slevel + 1
            else:
                static = False
                if nd.level >= level:
                    level = nd.level + 1
        if static:
            level = 0
        else:
            slevel = 0
        support.append(bits)
        n = len(nodes)
        nodes.append(_new_node(Node, (kind, args, param, level, static, slevel)))
        self._by_key[key] = n
        return n

    def constant(self, value: float) -> int:
        return self._add("const", (), float(value))

    def is_static(self, term: Term) -> bool:
        """Whether ``term`` contains no variable (iterative: no recursion limit on deep terms)."""
        memo = self._static_term
        found = memo.get(id(term))
        if found is not None:
            return found
        stack = [term]
        while stack:
            t = stack[-1]
            if id(t) in memo:
                stack.pop()
                continue
            if t.op is Op.VAR:
                value = False
            elif not t.args:
                value = True
            else:
                pending = [a for a in t.args if id(a) not in memo]
                if pending:
                    stack.extend(pending)
                    continue
                value = all(memo[id(a)] for a in t.args)
            memo[id(t)] = value
            self._keep.append(t)
            stack.pop()
        return memo[id(term)]

    def node_of(self, term: Term) -> int:
        """The node id computing ``term``."""
        return self._linear_node([(term, 1.0)], self._has_params and self.is_static(term))

    def difference(self, a: Term, b: Term) -> int:
        """The node id computing ``a - b`` (an atom's ``rhs - lhs``) without building the term."""
        return self._linear_node([(b, -1.0), (a, 1.0)],
                                 self._has_params and self.is_static(a) and self.is_static(b))

    def _linear_node(self, parts: list[tuple[Term, Coefficient]], static: bool) -> int:
        """The node of ``sum(c * t for t, c in parts)`` (the last part is expanded first)."""
        coefs, offset = self._linear_form(parts, static)
        if not coefs:
            return self._coefficient(offset)
        if len(coefs) == 1 and type(offset) is float and offset == 0.0:
            (n, c), = coefs.items()
            if isinstance(c, float) and c == 1.0:
                return n
        xs = tuple(coefs)
        specs = (*coefs.values(), offset)
        # without parameters every coefficient is a number (see _linear_form)
        if not self._has_params or all(type(c) is float for c in specs):
            return self._add("lin", xs, (len(xs), specs))
        specs = tuple(self._spec(c) for c in specs)
        static_args = tuple(dict.fromkeys(sp[0] for sp in specs if isinstance(sp, tuple)))
        return self._add("lin", xs + static_args, (len(xs), specs))

    def _spec(self, c: Coefficient) -> Spec:
        if isinstance(c, float):
            return c
        return c.value if c.op is Op.CONST else (self._nonlinear(c),)

    def _coefficient(self, c: Coefficient) -> int:
        if isinstance(c, float):
            return self.constant(c)
        return self.constant(c.value) if c.op is Op.CONST else self._nonlinear(c)

    def _linear_form(self, parts: list[tuple[Term, Coefficient]], static: bool
                     ) -> tuple[dict[int, Coefficient], Coefficient]:
        """``sum(c * t for t, c in parts)`` as ``sum(c_i * node_i) + offset`` through
        ``+ - neg`` and scaling.

        For a dynamic term, every static factor is a coefficient and every static summand part
        of the offset; a static term is split over numeric factors only, so that its nonlinear
        parts become nodes of their own."""
        coefs: dict[int, Coefficient] = {}
        offset: Coefficient = 0.0
        numbers_only = static or not self._has_params
        by_term, var_index = self._by_term, self._var_index

        cancelled = False
        stack = parts
        while stack:
            t, c = stack.pop()
            op = t.op
            if op is _CONST:
                offset = offset + c * t.value if type(c) is float and type(offset) is float \
                    else _plus(offset, _times(c, t))
            elif not numbers_only and self._is_coefficient(t, numbers_only):
                offset = _plus(offset, _times(c, t))
            elif op is _ADD:
                a, b = t.args
                stack.append((b, c))
                stack.append((a, c))
            elif op is _SUB:
                a, b = t.args
                stack.append((b, -c))
                stack.append((a, c))
            elif op is _NEG:
                stack.append((t.args[0], -c))
            elif op is _MUL and (t.args[0].op is _CONST or self._is_coefficient(t.args[0], numbers_only)):
                stack.append((t.args[1], _times(c, t.args[0])))
            elif op is _MUL and (t.args[1].op is _CONST or self._is_coefficient(t.args[1], numbers_only)):
                stack.append((t.args[0], _times(c, t.args[1])))
            elif (op is _DIV and self._is_coefficient(t.args[1], numbers_only)
                  and not (t.args[1].op is _CONST and t.args[1].value == 0.0)):
                stack.append((t.args[0], _divided(c, t.args[1])))
            else:
                # the commonest leaves inline: a variable, and a square already lowered
                n = var_index.get(id(t)) if op is _VAR else by_term.get(id(t))
                if n is None:
                    n = self._nonlinear(t)
                if n in coefs:
                    coefs[n] = _plus(coefs[n], c)
                    cancelled = True
                else:
                    coefs[n] = c
                    if type(c) is float and c == 0.0:
                        cancelled = True
        if cancelled:  # a coefficient may have become 0 (or been 0): drop its term
            return {n: c for n, c in coefs.items() if not (type(c) is float and c == 0.0)}, offset
        return coefs, offset

    def _is_coefficient(self, t: Term, numbers_only: bool) -> bool:
        """Whether ``t`` is a coefficient of a linear form: a number, or (when static parts may
        be coefficients) a term without variables."""
        if t.op is Op.CONST:
            return True
        if numbers_only:
            return False
        found = self._static_term.get(id(t))
        return self.is_static(t) if found is None else found

    def _nonlinear(self, t: Term) -> int:
        found = self._by_term.get(id(t))
        if found is not None:
            return found
        n = self._lower(t)
        self._by_term[id(t)] = n
        self._keep.append(t)
        return n

    def _lower(self, t: Term) -> int:
        op = t.op
        if op is _POW and t.args[1].op is _CONST and t.args[1].value == 2.0:  # the commonest power
            return self._add("sqr", (self.node_of(t.args[0]),), None)
        if op is Op.VAR:
            try:
                return self._var_index[id(t)]
            except KeyError:
                raise ValueError(f"variable {t.name!r} occurs in a term but not in the problem's variables") from None
        if op is Op.PARAM:
            try:
                return self._param_node[id(t)]
            except KeyError:
                raise ValueError(f"parameter {t.name!r} occurs in a term but not in the problem's parameters") from None
        if op is Op.CONST:
            return self.constant(t.value)
        if op in (Op.ADD, Op.SUB, Op.NEG) or (op is Op.MUL and (t.args[0].op is Op.CONST or t.args[1].op is Op.CONST)) \
                or (op is Op.DIV and t.args[1].op is Op.CONST and t.args[1].value != 0.0):
            return self.node_of(t)  # a static linear combination reached as a coefficient
        if op in _UNARY_KINDS:
            return self._add(_UNARY_KINDS[op], (self.node_of(t.args[0]),), None)
        if op is Op.MUL and t.args[0] is t.args[1]:
            return self._add("sqr", (self.node_of(t.args[0]),), None)
        if op in _BINARY_KINDS:
            return self._add(_BINARY_KINDS[op], (self.node_of(t.args[0]), self.node_of(t.args[1])), None)
        if op is Op.POW:
            base, expo = t.args
            if expo.op is Op.CONST:
                p = expo.value
                b = self.node_of(base)
                if p == 2.0:
                    return self._add("sqr", (b,), None)
                if p == 0.5:
                    return self._add("sqrt", (b,), None)
                return self._add("powc", (b,), p)
            # a ** b = exp(b * log(a)), defined for a > 0 as in exact evaluation of math.pow
            log_a = self._add("log", (self.node_of(base),), None)
            prod = self._add("mul", (self.node_of(expo), log_a), None)
            return self._add("exp", (prod,), None)
        raise ValueError(f"cannot compile operator {op}")

    def support(self, node: int) -> frozenset[int]:
        """The variables (indices) a node depends on."""
        return _bits(self._support[node])

    def cone(self, roots: Sequence[int]) -> np.ndarray:
        """The nodes the given roots depend on, roots included, in id order."""
        return self.columns().cone(np.asarray(roots, dtype=np.intp), len(self.nodes))

    def static_values(self) -> np.ndarray:
        """The value of every static node at the current parameter values (NaN for dynamic
        nodes), as the kernels compute them."""
        key = (self.param_generation, len(self.nodes))
        if self._static_values is None or self._static_values[0] != key:
            values = np.full(len(self.nodes), np.nan)
            computed = []
            for i, nd in enumerate(self.nodes):
                if nd.kind == "const":
                    values[i] = nd.param  # type: ignore[assignment]
                elif nd.static:
                    computed.append(i)
            if computed:  # parameters and what depends on them: a kernel's prelude computes them
                k = self.kernel(computed)
                V = k._buffers_for(1)[0]
                values[computed] = V[k.row[computed], 0]
            self._static_values = (key, values)
        return self._static_values[1]

    def incidence(self, roots: Sequence[int]) -> np.ndarray:
        """``(roots, variables)``: whether each root depends on each variable (the support bit
        sets unpacked in one call rather than bit by bit)."""
        width = max((self.n_vars + 7) // 8, 1)
        packed = b"".join([self._support[r].to_bytes(width, "little") for r in roots])
        bits = np.unpackbits(np.frombuffer(packed, dtype=np.uint8).reshape(len(roots), width), axis=1,
                             bitorder="little")
        return bits[:, : self.n_vars].astype(bool)

    def support_of(self, roots: Sequence[int]) -> frozenset[int]:
        """The variables (indices) some of the given nodes depend on."""
        bits = 0
        for r in roots:
            bits |= self._support[r]
        return _bits(bits)

    def layout(self, roots: Sequence[int]) -> Layout:
        """The cone of ``roots`` in evaluation order (cached per root set): kernels and interval
        propagation both group it by level and operator."""
        key = tuple(sorted(set(roots)))
        found = self._layouts.get(key)
        if found is None:
            col = self.columns()
            cone = self.cone(key)
            kind, static = col.kind[cone], col.static[cone]
            leaf = (kind == _KIND_CODE["var"]) | (kind == _KIND_CODE["const"]) | (kind == _KIND_CODE["param"])
            found = Layout(cone[kind == _KIND_CODE["const"]], cone[kind == _KIND_CODE["param"]],
                           col.by_level(cone[static & ~leaf]), col.by_level(cone[~static & (kind != _KIND_CODE["var"])]))
            self._layouts[key] = found
        return found

    def columns(self) -> Columns:
        """The node table as columns (extended to the nodes lowered since the last call)."""
        self._columns.extend(self.nodes, numeric=not self._has_params)
        return self._columns

    # kernels ------------------------------------------------------------------------------
    def kernel(self, roots: Sequence[int], presorted: bool = False) -> Kernel:
        """The compiled evaluator of the given root nodes (cached per root set; ``presorted``:
        ``roots`` are already sorted and distinct)."""
        key = tuple(roots) if presorted else tuple(sorted(set(roots)))
        k = self._kernels.get(key)
        if k is None:
            k = Kernel(self, key)
            self._kernels[key] = k
        return k


def segment_sum(counts: np.ndarray) -> tuple[int, np.ndarray]:
    """How generated code sums consecutive segments of the given sizes (entries listed segment
    by segment). When padding is cheap: ``(width, index)``, the entries as a term-major
    ``width x segments`` block (``index`` holds entry numbers, -1 for padding) that one
    reduction over the block axis sums; otherwise ``(0, starts)`` for a segmented sum."""
    g, total = len(counts), int(counts.sum())
    width = int(counts.max())
    starts = np.concatenate(([0], np.cumsum(counts)[:-1])).astype(np.intp)
    if width * g > 2 * total + 16:
        return 0, starts
    owner = np.repeat(np.arange(g), counts)
    index = np.full(width * g, -1, dtype=np.intp)
    index[(np.arange(total) - starts[owner]) * g + owner] = np.arange(total)
    return width, index


def _no_prelude(V: np.ndarray, D: np.ndarray) -> None:
    """The prelude of a kernel without parameters: nothing to compute per binding."""


class Kernel:
    """Generated forward/backward code for the cone of a set of root nodes.

    ``forward(X)`` takes variable values ``X`` of shape ``(n_vars, seeds)`` and returns the node
    value matrix; ``row[node]`` maps a node id to its row. ``backward(adjoint)`` takes adjoints of
    the roots (shape ``(len(roots), seeds)``, in ``roots`` order) after a forward call and returns
    the gradient with respect to every variable, shape ``(n_vars, seeds)``.
    """

    def __init__(self, program: Program, roots: tuple[int, ...]) -> None:
        self.n_vars = nv = program.n_vars
        self._parameters = program._parameters
        self.roots = roots
        consts, params, static, dynamic = program.layout(roots)
        col = program.columns()
        order = np.concatenate([np.arange(nv), consts, params, static, dynamic]).astype(np.intp)
        self.n_rows = len(order)
        # node id -> row (-1 outside the cone)
        self.row = np.full(col.size, -1, dtype=np.intp)
        self.row[order] = np.arange(self.n_rows)
        const_nodes = order[nv: nv + len(consts)]
        param_nodes = order[nv + len(consts): nv + len(consts) + len(params)]
        self.const_rows = self.row[const_nodes]
        self.const_values = col.value[const_nodes][:, None]
        self.param_rows = self.row[param_nodes]
        self.param_index = col.value[param_nodes].astype(np.intp)
        self.root_rows = self.row[np.array(roots, dtype=np.intp)]
        self.root_position = {n: i for i, n in enumerate(roots)}  # node id -> position in roots
        self.var_mask = np.zeros(nv, dtype=bool)
        self.var_mask[list(program.support_of(roots))] = True
        # per number of seeds: value, derivative and adjoint buffers, and the parameter
        # generation their static rows and coefficients were computed for
        self._buffers: dict[int, list] = {}
        self._master: list | None = None  # a one-column buffer the prelude runs on
        self._pending = 0
        first_static = nv + len(consts) + len(params)
        self._generate(order, col, first_static, first_static + len(static))

    # code generation ----------------------------------------------------------------------
    def _generate(self, order: np.ndarray, col: Columns, static_start: int, dynamic_start: int) -> None:
        """Emit ``prelude`` (static rows and coefficients, once per parameter values),
        ``forward`` and ``backward``. Value and adjoint matrices carry two extra rows after the
        nodes, always 0 and 1 (``ZERO``, ``ONE``): padding and offset terms read them; the
        derivative matrix carries one extra row always 0. Index arrays are gathered from the
        node table's columns per group, never node by node."""
        ns: dict[str, object] = {"np": np, "CLAMP": _DERIV_CLAMP}
        row = self.row
        zero_row, one_row = self.n_rows, self.n_rows + 1
        counter = [0]

        def name() -> str:
            counter[0] += 1
            return f"a{counter[0] - 1}"

        def arr(values, dtype=np.intp) -> str:
            key = name()
            ns[key] = np.asarray(values, dtype=dtype)
            return key

        def contiguous(rs: np.ndarray) -> bool:
            n = len(rs)
            if not n or int(rs[-1]) - int(rs[0]) != n - 1:
                return False
            return n < 3 or bool((np.diff(rs) == 1).all())

        def rows(rs: np.ndarray, src: str = "V") -> str:
            """``src`` restricted to rows ``rs``: a slice view when contiguous, else a gather."""
            if contiguous(rs):
                return f"{src}[{rs[0]}:{rs[0] + len(rs)}]"
            return f"{src}.take({arr(rs)}, 0)"

        def span(rs: np.ndarray) -> str:
            """An index expression for rows ``rs`` on the left of an assignment."""
            if contiguous(rs):
                return f"{rs[0]}:{rs[0] + len(rs)}"
            return arr(rs)

        def reduction(prod: str, width: int, groups: int, index: np.ndarray) -> str:
            """The per-row sums of ``prod`` laid out by :func:`segment_sum`."""
            if width == 1:
                return prod
            if width:
                return f"np.add.reduce(({prod}).reshape({width}, {groups}, -1), 0)"
            return f"np.add.reduceat({prod}, {arr(index)}, axis=0)"

        prelude: list[str] = []  # static rows, coefficients, constant derivatives
        fixed_d: list[np.ndarray] = []  # derivative rows the prelude sets
        d_const: list[tuple[int, np.ndarray]] = []  # derivative rows that are numbers
        fwd: list[str] = []
        slots: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []  # (derivative, parent, child rows)
        n_d = 0

        def derivative_rows(parents: np.ndarray, children: np.ndarray) -> tuple[int, int]:
            """Reserve derivative rows for the given (parent row, child row) pairs."""
            nonlocal n_d
            d0 = n_d
            n_d += len(children)
            slots.append((np.arange(d0, n_d), parents, children))
            return d0, n_d

        def weights(spec: np.ndarray, key: str, setup: list[str]) -> str:
            """A column of the coefficients ``spec`` (indices into the spec columns, -1 for a
            padding 0): numbers are copied now; static nodes' values are copied in by ``setup``
            lines (the prelude, or before use for static groups)."""
            pad = spec < 0
            at = np.where(pad, 0, spec)
            values = col.spec_value[at]
            values[pad] = 0.0
            ns[key] = values[:, None]
            if col.static_specs:  # coefficients read from static nodes (0 in ``values``)
                refs = np.where(pad, -1, col.spec_node[at])
                dyn = np.flatnonzero(refs >= 0)
                if len(dyn):
                    setup.append(f"{key}[{arr(dyn)}, 0] = V[{arr(row[refs[dyn]])}, 0]")
            return key

        def linear(members: np.ndarray, start: int, lines: list[str], derivatives: bool) -> None:
            m = col.m[members]
            total = int(m.sum())
            owner, term_nodes, coef_spec, within = col.linear_terms(members)
            term_rows = row[term_nodes]
            offset_spec = col.spec_start[members] + m
            setup = lines if not derivatives else prelude
            if np.all(m == 1):  # one term each: a scaled copy plus offsets
                coef, offset = weights(coef_spec, name(), setup), weights(offset_spec, name(), setup)
                expr = f"{rows(term_rows)} * {coef} + {offset}"
            else:
                # per node its terms, then its offset (a term reading the ONE row)
                counts = m + 1
                first = np.cumsum(counts) - counts
                entry_rows = np.empty(total + len(members), dtype=np.intp)
                entry_spec = np.empty(total + len(members), dtype=np.intp)
                entry_rows[first[owner] + within], entry_spec[first[owner] + within] = term_rows, coef_spec
                entry_rows[first + m], entry_spec[first + m] = one_row, offset_spec
                width, index = segment_sum(counts)
                if width:  # padding reads the zero row with coefficient 0
                    entry_rows = np.where(index >= 0, entry_rows[index], zero_row)
                    entry_spec = np.where(index >= 0, entry_spec[index], -1)
                coef = weights(entry_spec, name(), setup)
                expr = reduction(f"{rows(entry_rows)} * {coef}", width, len(members), index)
            lines.append(f"V[{start}:{start + len(members)}] = {expr}")
            if derivatives:
                d0, d1 = derivative_rows(start + owner, term_rows)
                if not col.static_specs or np.all(col.spec_node[coef_spec] < 0):  # numbers: set once
                    d_const.append((d0, col.spec_value[coef_spec][:, None]))
                else:
                    prelude.append(f"D[{d0}:{d1}] = {weights(coef_spec, name(), prelude)}")
                    fixed_d.append(np.arange(d0, d1))

        def group_code(start: int, end: int, lines: list[str], derivatives: bool) -> None:
            members = order[start:end]
            kind = KINDS[col.kind[members[0]]]
            if kind == "lin":
                linear(members, start, lines, derivatives)
                return
            parents = np.arange(start, end)
            a_rows = row[col.arg0[members]]
            lines.append(f"A = {rows(a_rows)}")
            da = db = ""
            if derivatives:
                da = "D[{}:{}]".format(*derivative_rows(parents, a_rows))
            if col.arg1[members[0]] >= 0:
                b_rows = row[col.arg1[members]]
                lines.append(f"B = {rows(b_rows)}")
                if derivatives:
                    db = "D[{}:{}]".format(*derivative_rows(parents, b_rows))
            o = f"V[{start}:{end}]"
            if kind == "mul":
                lines.append(f"np.multiply(A, B, out={o})")
                if derivatives:
                    lines += [f"{da} = B", f"{db} = A"]
            elif kind == "div":
                lines.append(f"np.divide(A, B, out={o})")
                if derivatives:
                    lines += [f"np.minimum(np.maximum(1.0 / B, -CLAMP), CLAMP, out={da})",
                              f"np.minimum(np.maximum(-{o} / B, -CLAMP), CLAMP, out={db})"]
            elif kind in ("min", "max"):
                # NaN in either argument gives NaN, as in exact evaluation
                lines.append(f"np.{'minimum' if kind == 'min' else 'maximum'}(A, B, out={o})")
                if derivatives:
                    lines += [f"np.{'less_equal' if kind == 'min' else 'greater_equal'}(A, B, out={da})",
                              f"np.subtract(1.0, {da}, out={db})"]
            elif kind == "sqr":
                lines.append(f"np.multiply(A, A, out={o})")
                if derivatives:
                    lines.append(f"np.multiply(A, 2.0, out={da})")
            elif kind == "powc":
                p = f"{arr(col.value[members], float)}[:, None]"
                lines.append(f"np.power(A, {p}, out={o})")
                if derivatives:
                    lines.append(f"np.minimum(np.maximum({p} * A ** ({p} - 1.0), -CLAMP), CLAMP, out={da})")
            elif kind == "sqrt":
                lines.append(f"np.sqrt(A, out={o})")
                if derivatives:
                    lines.append(f"np.minimum(0.5 / {o}, CLAMP, out={da})")
            elif kind == "sin":
                lines.append(f"np.sin(A, out={o})")
                if derivatives:
                    lines.append(f"np.cos(A, out={da})")
            elif kind == "cos":
                lines.append(f"np.cos(A, out={o})")
                if derivatives:
                    lines.append(f"np.negative(np.sin(A), out={da})")
            elif kind == "tan":
                lines.append(f"np.tan(A, out={o})")
                if derivatives:
                    lines.append(f"np.minimum(1.0 + {o} * {o}, CLAMP, out={da})")
            elif kind == "exp":
                lines.append(f"np.exp(A, out={o})")
                if derivatives:
                    lines.append(f"np.minimum({o}, CLAMP, out={da})")
            elif kind == "log":
                lines.append(f"np.log(A, out={o})")
                if derivatives:
                    lines.append(f"np.minimum(np.maximum(1.0 / A, -CLAMP), CLAMP, out={da})")
            elif kind == "abs":
                lines.append(f"np.abs(A, out={o})")
                if derivatives:
                    lines.append(f"np.sign(A, out={da})")
            else:  # pragma: no cover - every lowered kind is handled above
                raise AssertionError(kind)

        static_lines: list[str] = []
        for s, e in col.runs(order[static_start:dynamic_start]):
            group_code(static_start + s, static_start + e, static_lines, derivatives=False)
        for s, e in col.runs(order[dynamic_start:]):
            group_code(dynamic_start + s, dynamic_start + e, fwd, derivatives=True)
        prelude[:0] = static_lines  # static rows first: coefficients and derivatives read them
        self.n_slots = n_d
        self._fixed_rows = slice(self.n_vars, dynamic_start)
        self._fixed_d = np.concatenate(fixed_d) if fixed_d else np.zeros(0, dtype=np.intp)
        self._d_const = d_const
        self._has_prelude = bool(prelude)

        # backward: per level of the children, top-down; static rows take no adjoint
        bwd: list[str] = []
        if slots:
            nv = self.n_vars
            d_all, p_all, c_all = (np.concatenate(part) for part in zip(*slots))
            keep = (c_all < nv) | (c_all >= dynamic_start)
            d_all, p_all, c_all = d_all[keep], p_all[keep], c_all[keep]
            level = col.glevel[order[c_all]]
            by = np.lexsort((p_all, d_all, c_all, -level))  # levels top-down, then (child, slot, parent)
            d_all, p_all, c_all, level = d_all[by], p_all[by], c_all[by], level[by]
            cuts = [0, *(np.flatnonzero(np.diff(level)) + 1).tolist(), len(level)] if len(level) else []
            for a, b in zip(cuts, cuts[1:]):
                ds, ps = d_all[a:b], p_all[a:b]
                unique, counts = distinct(c_all[a:b])
                width, index = segment_sum(counts)
                if width:  # the padding pairs read the zero rows of D and G, so they add exactly 0
                    ds = np.where(index >= 0, ds[index], n_d)
                    ps = np.where(index >= 0, ps[index], zero_row)
                prod = f"{rows(ds, 'D')} * {rows(ps, 'G')}"
                bwd.append(f"G[{span(unique)}] += {reduction(prod, width, len(unique), index)}")
        src = ["def prelude(V, D):"] + ["    " + s for s in prelude] if prelude else []
        src += ["def forward(V, D):"] + ["    " + s for s in fwd or ["pass"]]
        src += ["def backward(V, D, G):"] + ["    " + s for s in bwd or ["pass"]]
        self.source = "\n".join(src) + "\n"
        exec(compiled_code(self.source), ns)  # noqa: S102 - the source is generated above from the node table
        # taken out of their own globals: a function in its globals is a reference cycle, which
        # would leave the kernel's arrays to the cyclic collector
        self._prelude = ns.pop("prelude", _no_prelude)
        self._forward = ns.pop("forward")
        self._backward = ns.pop("backward")

    # evaluation ---------------------------------------------------------------------------
    def _new_buffers(self, seeds: int) -> list:
        V = np.zeros((self.n_rows + 2, seeds))
        V[self.const_rows] = self.const_values
        V[self.n_rows + 1] = 1.0
        D = np.zeros((self.n_slots + 1, seeds))
        for d0, values in self._d_const:
            D[d0: d0 + len(values)] = values
        return [V, D, np.zeros((self.n_rows + 2, seeds)), -1 if self._has_prelude or len(self.param_rows) else 0]

    def _buffers_for(self, seeds: int) -> list:
        bufs = self._buffers.get(seeds)
        if bufs is None:
            bufs = self._new_buffers(seeds)
            self._buffers[seeds] = bufs
            if len(self._buffers) > BUFFER_SIZES:  # the oldest size goes (dicts keep insertion order)
                del self._buffers[next(iter(self._buffers))]
        generation = self._parameters.generation
        if bufs[3] != generation:
            # the prelude runs once per set of parameter values, on one column; every buffer
            # copies its rows
            if self._master is None or self._master[3] != generation:
                master = self._master or self._new_buffers(1)
                master[0][self.param_rows] = self._parameters.values[self.param_index][:, None]
                with np.errstate(all="ignore"):
                    self._prelude(master[0], master[1])
                master[3] = generation
                self._master = master
            V, D = bufs[0], bufs[1]
            V[self._fixed_rows] = self._master[0][self._fixed_rows]
            if len(self._fixed_d):
                D[self._fixed_d] = self._master[1][self._fixed_d]
            bufs[3] = generation
        return bufs

    def forward(self, X: np.ndarray) -> np.ndarray:
        """Values of every node of the cone for the seeds in the columns of ``X``, with the
        program's current parameter values.

        The returned matrix is a buffer reused by the next call with the same number of seeds.
        """
        V, D, _, _ = self._buffers_for(X.shape[1])
        V[: X.shape[0]] = X
        self._forward(V, D)
        return V

    def backward(self, root_adjoint: np.ndarray) -> np.ndarray:
        """Gradient of ``sum(root_adjoint * roots)`` with respect to the variables (after forward)."""
        G = self.adjoints(root_adjoint.shape[1])
        G[self.root_rows] = root_adjoint  # kernel roots are distinct
        return self.backpropagate()

    def adjoints(self, seeds: int) -> np.ndarray:
        """The zeroed adjoint matrix for ``seeds`` seeds, to be filled at root rows and then
        passed on by :meth:`backpropagate` (after a forward call with as many seeds)."""
        G = self._buffers_for(seeds)[2]
        G.fill(0.0)
        self._pending = seeds
        return G

    def backpropagate(self) -> np.ndarray:
        """Gradient of the adjoints set in :meth:`adjoints` with respect to the variables."""
        V, D, G, _ = self._buffers[self._pending]
        self._backward(V, D, G)
        return G[: self.n_vars]
