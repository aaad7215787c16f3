"""Compiled evaluation: values and reverse-mode gradients of term DAGs as generated numpy code.

The search evaluates the same few hundred nodes thousands of times, so it never walks the term
tree. A :class:`Program` lowers terms to a flat node table (sums and constant multiples become one
linear node, ``x ** 2`` a square, ``a ** b`` ``exp(b * log(a))``, structurally equal nodes are
merged). A :class:`Kernel` then generates straight-line Python source for a chosen set of root
nodes: nodes are grouped by DAG level and operator, and each group is one numpy call over all of
its nodes and all seeds at once (rows are nodes, columns are seeds). The forward pass also stores
every local partial derivative, so the backward pass is operator-agnostic: per level, one gather,
one multiply and one segmented sum (``np.add.reduceat``) accumulate the adjoints of that level's
children. This is the grouping DESIGN.md measured at about 470x a tree walk.

Numerical faults (``log`` of a negative number, ``0/0``) produce NaN values; callers run kernels
under ``np.errstate(all="ignore")`` and treat NaN memberships as violated. Non-finite local
derivatives are clamped so a single fault cannot poison the gradients of other seeds.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .terms import Op, Term, Var

_DERIV_CLAMP = 1e150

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


@dataclass(frozen=True)
class Node:
    """One node of the lowered DAG. ``param`` is the constant value, the power's exponent, or
    ``(coefficients, offset)`` of a linear node."""

    kind: str
    args: tuple[int, ...]
    param: object
    level: int


class Program:
    """The lowered node table of a problem's terms over a fixed variable order.

    Variables are nodes ``0 .. n_vars-1``. Terms are lowered on demand with :meth:`node_of`, which
    returns the node id of a term; equal terms and equal lowered nodes share one id.
    """

    def __init__(self, variables: Sequence[Var]) -> None:
        self.variables = tuple(variables)
        self.nodes: list[Node] = [Node("var", (), i, 0) for i in range(len(self.variables))]
        self._support: list[frozenset[int]] = [frozenset((i,)) for i in range(len(self.variables))]
        self._var_index = {id(v): i for i, v in enumerate(self.variables)}
        self._by_key: dict[tuple, int] = {}
        self._by_term: dict[int, int] = {}
        self._keep: list[Term] = []  # terms memoised by id must stay alive
        self._kernels: dict[tuple[int, ...], Kernel] = {}

    @property
    def n_vars(self) -> int:
        return len(self.variables)

    # lowering -----------------------------------------------------------------------------
    def _add(self, kind: str, args: tuple[int, ...], param: object) -> int:
        key = (kind, args, param)
        found = self._by_key.get(key)
        if found is not None:
            return found
        level = 1 + max((self.nodes[a].level for a in args), default=-1)
        self._support.append(frozenset().union(*(self._support[a] for a in args)))
        self.nodes.append(Node(kind, args, param, level))
        self._by_key[key] = len(self.nodes) - 1
        return len(self.nodes) - 1

    def constant(self, value: float) -> int:
        return self._add("const", (), float(value))

    def node_of(self, term: Term) -> int:
        """The node id computing ``term``."""
        coefs, offset = self._linear_form(term)
        if not coefs:
            return self.constant(offset)
        if len(coefs) == 1 and offset == 0.0:
            (n, c), = coefs.items()
            if c == 1.0:
                return n
        items = tuple(coefs.items())
        return self._add("lin", tuple(n for n, _ in items), (tuple(c for _, c in items), offset))

    def _linear_form(self, term: Term) -> tuple[dict[int, float], float]:
        """``term`` as ``sum(c_i * node_i) + offset`` through + - neg and constant factors."""
        coefs: dict[int, float] = {}
        offset = 0.0
        stack: list[tuple[Term, float]] = [(term, 1.0)]
        while stack:
            t, c = stack.pop()
            op = t.op
            if op is Op.CONST:
                offset += c * t.value
            elif op is Op.ADD:
                stack.append((t.args[1], c))
                stack.append((t.args[0], c))
            elif op is Op.SUB:
                stack.append((t.args[1], -c))
                stack.append((t.args[0], c))
            elif op is Op.NEG:
                stack.append((t.args[0], -c))
            elif op is Op.MUL and t.args[0].op is Op.CONST:
                stack.append((t.args[1], c * t.args[0].value))
            elif op is Op.MUL and t.args[1].op is Op.CONST:
                stack.append((t.args[0], c * t.args[1].value))
            elif op is Op.DIV and t.args[1].op is Op.CONST and t.args[1].value != 0.0:
                stack.append((t.args[0], c / t.args[1].value))
            else:
                n = self._nonlinear(t)
                coefs[n] = coefs.get(n, 0.0) + c
        return {n: c for n, c in coefs.items() if c != 0.0}, offset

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
        if op is Op.VAR:
            try:
                return self._var_index[id(t)]
            except KeyError:
                raise ValueError(f"variable {t.name!r} occurs in a term but not in the problem's variables") from None
        if op is Op.CONST:
            return self.constant(t.value)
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
        return self._support[node]

    # kernels ------------------------------------------------------------------------------
    def kernel(self, roots: Sequence[int]) -> Kernel:
        """The compiled evaluator of the given root nodes (cached per root set)."""
        key = tuple(sorted(set(roots)))
        k = self._kernels.get(key)
        if k is None:
            k = Kernel(self, key)
            self._kernels[key] = k
        return k


class Kernel:
    """Generated forward/backward code for the cone of a set of root nodes.

    ``forward(X)`` takes variable values ``X`` of shape ``(n_vars, seeds)`` and returns the node
    value matrix; ``row[node]`` maps a node id to its row. ``backward(adjoint)`` takes adjoints of
    the roots (shape ``(len(roots), seeds)``, in ``roots`` order) after a forward call and returns
    the gradient with respect to every variable, shape ``(n_vars, seeds)``.
    """

    def __init__(self, program: Program, roots: tuple[int, ...]) -> None:
        self.program = program
        self.roots = roots
        nodes = program.nodes
        nv = program.n_vars
        cone: set[int] = set()
        stack = list(roots)
        while stack:
            n = stack.pop()
            if n in cone:
                continue
            cone.add(n)
            stack.extend(nodes[n].args)
        consts = sorted(n for n in cone if nodes[n].kind == "const")
        inner = sorted((n for n in cone if n >= nv and nodes[n].kind != "const"),
                       key=lambda n: (nodes[n].level, nodes[n].kind, n))
        order = list(range(nv)) + consts + inner
        self.row = {n: r for r, n in enumerate(order)}
        self.n_rows = len(order)
        self.const_rows = np.array([self.row[n] for n in consts], dtype=np.intp)
        self.const_values = np.array([nodes[n].param for n in consts], dtype=float)[:, None]
        self.root_rows = np.array([self.row[n] for n in roots], dtype=np.intp)
        self.var_mask = np.zeros(nv, dtype=bool)
        for n in cone:
            if n < nv:
                self.var_mask[n] = True
        self._buffers: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self._d_const: list[tuple[int, np.ndarray]] = []
        self._generate(order, nodes)

    # code generation ----------------------------------------------------------------------
    def _generate(self, order: list[int], nodes: list[Node]) -> None:
        ns: dict[str, object] = {"np": np, "CLAMP": _DERIV_CLAMP}
        fwd: list[str] = []
        # slots: (d_row, parent_row, child_row)
        slots: list[tuple[int, int, int]] = []
        n_d = 0
        row = self.row
        counter = [0]

        def arr(values, dtype=np.intp, column=False) -> str:
            name = f"a{counter[0]}"
            counter[0] += 1
            a = np.asarray(values, dtype=dtype)
            ns[name] = a[:, None] if column else a
            return name

        def idx(rows: list[int]) -> str:
            """A slice expression for contiguous rows, else a named index array."""
            if rows and rows == list(range(rows[0], rows[0] + len(rows))):
                return f"{rows[0]}:{rows[0] + len(rows)}"
            return arr(rows)

        start = self.program.n_vars + len(self.const_rows)
        while start < len(order):
            first = nodes[order[start]]
            end = start
            while end < len(order) and (nodes[order[end]].level, nodes[order[end]].kind) == (first.level, first.kind):
                end += 1
            group = [nodes[n] for n in order[start:end]]
            out = f"{start}:{end}"
            kind = first.kind
            m = end - start
            parents = list(range(start, end))
            if kind == "lin":
                child_rows = [row[a] for g in group for a in g.args]
                coefs = [c for g in group for c in g.param[0]]  # type: ignore[index]
                offsets = [g.param[1] for g in group]  # type: ignore[index]
                starts = np.cumsum([0] + [len(g.args) for g in group[:-1]])
                d0 = n_d
                for p, g in zip(parents, group):
                    for a in g.args:
                        slots.append((n_d, p, row[a]))
                        n_d += 1
                self._d_const.append((d0, np.asarray(coefs, dtype=float)[:, None]))
                prod = f"V[{idx(child_rows)}] * {arr(coefs, float, True)}"
                if all(len(g.args) == 1 for g in group):
                    expr = prod
                else:
                    expr = f"np.add.reduceat({prod}, {arr(starts)}, axis=0)"
                if any(o != 0.0 for o in offsets):
                    expr += f" + {arr(offsets, float, True)}"
                fwd.append(f"V[{out}] = {expr}")
                start = end
                continue
            a_rows = [row[g.args[0]] for g in group]
            fwd.append(f"A = V[{idx(a_rows)}]")
            da = f"{n_d}:{n_d + m}"
            for p, r in zip(parents, a_rows):
                slots.append((n_d, p, r))
                n_d += 1
            if len(first.args) == 2:
                b_rows = [row[g.args[1]] for g in group]
                fwd.append(f"B = V[{idx(b_rows)}]")
                db = f"{n_d}:{n_d + m}"
                for p, r in zip(parents, b_rows):
                    slots.append((n_d, p, r))
                    n_d += 1
            if kind == "mul":
                fwd += [f"V[{out}] = A * B", f"D[{da}] = B", f"D[{db}] = A"]
            elif kind == "div":
                fwd += ["Q = A / B", f"V[{out}] = Q",
                        f"D[{da}] = np.clip(1.0 / B, -CLAMP, CLAMP)", f"D[{db}] = np.clip(-Q / B, -CLAMP, CLAMP)"]
            elif kind in ("min", "max"):
                cmp = "<=" if kind == "min" else ">="
                fwd += [f"M = A {cmp} B", f"V[{out}] = np.where(M, A, B)", f"D[{da}] = M", f"D[{db}] = ~M"]
            elif kind == "sqr":
                fwd += [f"V[{out}] = A * A", f"D[{da}] = 2.0 * A"]
            elif kind == "powc":
                p = arr([g.param for g in group], float, True)
                fwd += [f"V[{out}] = A ** {p}", f"D[{da}] = np.clip({p} * A ** ({p} - 1.0), -CLAMP, CLAMP)"]
            elif kind == "sqrt":
                fwd += ["R = np.sqrt(A)", f"V[{out}] = R", f"D[{da}] = np.clip(0.5 / R, -CLAMP, CLAMP)"]
            elif kind == "sin":
                fwd += [f"V[{out}] = np.sin(A)", f"D[{da}] = np.cos(A)"]
            elif kind == "cos":
                fwd += [f"V[{out}] = np.cos(A)", f"D[{da}] = -np.sin(A)"]
            elif kind == "tan":
                fwd += ["T = np.tan(A)", f"V[{out}] = T", f"D[{da}] = np.clip(1.0 + T * T, -CLAMP, CLAMP)"]
            elif kind == "exp":
                fwd += ["E = np.exp(A)", f"V[{out}] = E", f"D[{da}] = np.clip(E, -CLAMP, CLAMP)"]
            elif kind == "log":
                fwd += [f"V[{out}] = np.log(A)", f"D[{da}] = np.clip(1.0 / A, -CLAMP, CLAMP)"]
            elif kind == "abs":
                fwd += [f"V[{out}] = np.abs(A)", f"D[{da}] = np.sign(A)"]
            else:  # pragma: no cover - every lowered kind is handled above
                raise AssertionError(kind)
            start = end
        self.n_slots = n_d

        # backward: per level of the children, top-down; constants take no adjoint
        const_set = set(self.const_rows.tolist())
        level_of_row = [nodes[n].level for n in order]
        by_level: dict[int, list[tuple[int, int, int]]] = {}
        for d, p, c in slots:
            if c not in const_set:
                by_level.setdefault(level_of_row[c], []).append((c, d, p))
        bwd: list[str] = []
        for level in sorted(by_level, reverse=True):
            entries = sorted(by_level[level])
            children = [c for c, _, _ in entries]
            unique = sorted(set(children))
            contrib = f"D[{idx([d for _, d, _ in entries])}] * G[{idx([p for _, _, p in entries])}]"
            if len(unique) == len(children):
                bwd.append(f"G[{idx(unique)}] += {contrib}")
            else:
                seg = [0] + [k for k in range(1, len(children)) if children[k] != children[k - 1]]
                bwd.append(f"G[{idx(unique)}] += np.add.reduceat({contrib}, {arr(seg)}, axis=0)")
        src = ["def forward(V, D):"] + ["    " + s for s in fwd or ["pass"]]
        src += ["def backward(V, D, G):"] + ["    " + s for s in bwd or ["pass"]]
        self.source = "\n".join(src) + "\n"
        code = compile(self.source, "<cnsmt kernel>", "exec")
        exec(code, ns)  # noqa: S102 - the source is generated above from the node table
        self._forward = ns["forward"]
        self._backward = ns["backward"]

    # evaluation ---------------------------------------------------------------------------
    def _buffers_for(self, seeds: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        bufs = self._buffers.get(seeds)
        if bufs is None:
            V = np.empty((self.n_rows, seeds))
            V[self.const_rows] = self.const_values
            D = np.zeros((max(self.n_slots, 1), seeds))
            for d0, coefs in self._d_const:
                D[d0:d0 + len(coefs)] = coefs
            G = np.zeros((self.n_rows, seeds))
            bufs = (V, D, G)
            self._buffers[seeds] = bufs
        return bufs

    def forward(self, X: np.ndarray) -> np.ndarray:
        """Values of every node of the cone for the seeds in the columns of ``X``.

        The returned matrix is a buffer reused by the next call with the same number of seeds.
        """
        V, D, _ = self._buffers_for(X.shape[1])
        V[: X.shape[0]] = X
        self._forward(V, D)
        return V

    def backward(self, root_adjoint: np.ndarray) -> np.ndarray:
        """Gradient of ``sum(root_adjoint * roots)`` with respect to the variables (after forward)."""
        V, D, G = self._buffers_for(root_adjoint.shape[1])
        G.fill(0.0)
        G[self.root_rows] = root_adjoint  # kernel roots are distinct
        self._backward(V, D, G)
        return G[: self.program.n_vars]
