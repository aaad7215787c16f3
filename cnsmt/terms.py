"""The term language: real-valued terms and the Boolean formulas over comparisons of them.

Terms read like mathematics (``sqrt((x - 3) ** 2 + y ** 2) < 2``) through operator overloading, in the
style of z3py. They are hash-consed: building the same term twice returns the same object, so a
problem is a DAG in which shared subterms are stored and evaluated once, and two terms are
structurally equal exactly when they are the same object (``a is b``). Because ``==`` builds an
equality atom (as in z3py), terms must not be used as dictionary keys by value; code keys them by
``id()``, which hash-consing makes safe.

The intern table is a weak-value cache: it holds no term alive and has no observable effect beyond
object identity, so it is not global state in any sense that matters for results.

A problem's Boolean structure (section 6.4 of the dissertation): a propositional formula whose
propositional variables are *atoms* ``f(x) o g(x)`` with ``o`` one of ``< <= > >= == !=``. ``>`` and
``>=`` are normalised to ``<`` and ``<=`` with swapped sides; ``!=`` is ``Not(==)``. Equality over the
reals is decided with an absolute tolerance chosen by the solver (documented in docs/cnsmt.md).
"""

from __future__ import annotations

import enum
import math
import numbers
import weakref
from collections.abc import Iterable, Iterator
from typing import Union


class Op(enum.Enum):
    """Operators of real-valued terms."""

    VAR = "var"
    CONST = "const"
    PARAM = "param"
    ADD = "+"
    SUB = "-"
    NEG = "neg"
    MUL = "*"
    DIV = "/"
    POW = "**"
    SQRT = "sqrt"
    SIN = "sin"
    COS = "cos"
    TAN = "tan"
    EXP = "exp"
    LOG = "log"
    ABS = "abs"
    MIN = "min"
    MAX = "max"


UNARY_FUNCTIONS = (Op.SQRT, Op.SIN, Op.COS, Op.TAN, Op.EXP, Op.LOG, Op.ABS)

_interned: weakref.WeakValueDictionary[tuple, object] = weakref.WeakValueDictionary()


def _intern(cls: type, key: tuple, init) -> object:
    found = _interned.get(key)
    if found is not None:
        return found
    obj = object.__new__(cls)
    init(obj)
    _interned[key] = obj
    return obj


Number = Union[int, float]
TermLike = Union["Term", int, float]


class Term:
    """A real-valued term: a variable, a constant, or an operator applied to terms."""

    __slots__ = ("op", "args", "value", "__weakref__")
    op: Op
    args: tuple[Term, ...]
    value: float  # the constant's value (CONST only)

    def __new__(cls, *a, **k):  # noqa: D102 - construction goes through the helpers below
        raise TypeError("build terms with Var(), const() and the operators, not Term()")

    def __bool__(self) -> bool:
        raise TypeError("a term has no truth value; compare it (x < 3) to make an atom")

    __hash__ = object.__hash__

    # arithmetic -------------------------------------------------------------------------------
    def __add__(self, other: TermLike) -> Term:
        return _binary(Op.ADD, self, other)

    def __radd__(self, other: TermLike) -> Term:
        return _binary(Op.ADD, other, self)

    def __sub__(self, other: TermLike) -> Term:
        return _binary(Op.SUB, self, other)

    def __rsub__(self, other: TermLike) -> Term:
        return _binary(Op.SUB, other, self)

    def __mul__(self, other: TermLike) -> Term:
        return _binary(Op.MUL, self, other)

    def __rmul__(self, other: TermLike) -> Term:
        return _binary(Op.MUL, other, self)

    def __truediv__(self, other: TermLike) -> Term:
        return _binary(Op.DIV, self, other)

    def __rtruediv__(self, other: TermLike) -> Term:
        return _binary(Op.DIV, other, self)

    def __pow__(self, other: TermLike) -> Term:
        return _binary(Op.POW, self, other)

    def __rpow__(self, other: TermLike) -> Term:
        return _binary(Op.POW, other, self)

    def __neg__(self) -> Term:
        if self.op is Op.CONST:
            return const(-self.value)
        return _node(Op.NEG, (self,))

    def __pos__(self) -> Term:
        return self

    # comparisons -> atoms -----------------------------------------------------------------------
    def __lt__(self, other: TermLike) -> Formula:
        return Atom.make(self, Rel.LT, other)

    def __le__(self, other: TermLike) -> Formula:
        return Atom.make(self, Rel.LE, other)

    def __gt__(self, other: TermLike) -> Formula:
        return Atom.make(other, Rel.LT, self)

    def __ge__(self, other: TermLike) -> Formula:
        return Atom.make(other, Rel.LE, self)

    def __eq__(self, other: object) -> Formula:  # type: ignore[override]
        return Atom.make(self, Rel.EQ, other)  # type: ignore[arg-type]

    def __ne__(self, other: object) -> Formula:  # type: ignore[override]
        return Not(Atom.make(self, Rel.EQ, other))  # type: ignore[arg-type]

    def __repr__(self) -> str:
        return format_term(self)


class Var(Term):
    """A real variable with a finite domain ``[lo, hi]`` (the solution interval of section 6.5.3)."""

    __slots__ = ("name", "lo", "hi")
    name: str
    lo: float
    hi: float

    def __new__(cls, name: str, lo: Number, hi: Number) -> Var:  # type: ignore[misc]
        if not isinstance(name, str) or not name:
            raise ValueError(f"variable name must be a non-empty string, got {name!r}")
        lo_f = finite_number(lo, f"variable {name!r}: lower bound")
        hi_f = finite_number(hi, f"variable {name!r}: upper bound")
        if lo_f > hi_f:
            raise ValueError(f"variable {name!r}: domain [{lo!r}, {hi!r}] must have lo <= hi")

        def init(obj: Var) -> None:
            obj.op, obj.args, obj.value = Op.VAR, (), math.nan
            obj.name, obj.lo, obj.hi = name, lo_f, hi_f

        return _intern(cls, ("var", name, lo_f, hi_f), init)  # type: ignore[return-value]


class Param(Term):
    """A named constant whose value is given per solve, not when the term is built.

    A problem with parameters is a *template*: it is lowered (compiled kernels, atom table,
    Tseitin CNF) once, and each call binds new values with :meth:`cnsmt.Problem.bind`, which costs
    no lowering. Parameters are hash-consed by name, so ``Param("a") is Param("a")``; within one
    problem a name denotes either a parameter or a variable, not both.
    """

    __slots__ = ("name",)
    name: str

    def __new__(cls, name: str) -> Param:  # type: ignore[misc]
        if not isinstance(name, str) or not name:
            raise ValueError(f"parameter name must be a non-empty string, got {name!r}")

        def init(obj: Param) -> None:
            obj.op, obj.args, obj.value = Op.PARAM, (), math.nan
            obj.name = name

        return _intern(cls, ("param", name), init)  # type: ignore[return-value]


def finite_number(value: object, what: str) -> float:
    """``value`` as a float, or a ValueError naming ``what``: a real number (numpy's included),
    not a bool, a string or anything else ``float()`` would also read, and finite."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{what} must be a number, got {type(value).__name__} {value!r}")
    f = float(value)
    if not math.isfinite(f):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return f


def _const_key(value: float) -> tuple:
    return ("const", value, math.copysign(1.0, value), math.isnan(value))


def const(value: Number) -> Term:
    """The constant term of a Python number."""
    v = float(value)

    def init(obj: Term) -> None:
        obj.op, obj.args, obj.value = Op.CONST, (), v

    return _intern(Term, _const_key(v), init)  # type: ignore[return-value]


def as_term(x: TermLike) -> Term:
    """A term from a term or a Python number; a clear error for anything else."""
    if isinstance(x, Term):
        return x
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise TypeError(f"expected a term or a number, got {type(x).__name__} {x!r}")
    return const(x)


def _node(op: Op, args: tuple[Term, ...]) -> Term:
    def init(obj: Term) -> None:
        obj.op, obj.args, obj.value = op, args, math.nan

    return _intern(Term, (op, *map(id, args)), init)  # type: ignore[return-value]


def _fold(op: Op, a: float, b: float) -> float | None:
    """Constant folding with the same semantics as exact evaluation (None when undefined)."""
    from .exact import apply_op  # local import: exact depends on terms

    r = apply_op(op, (a, b))
    return None if math.isnan(r) else r


def _binary(op: Op, a: TermLike, b: TermLike) -> Term:
    ta, tb = as_term(a), as_term(b)
    if ta.op is Op.CONST and tb.op is Op.CONST:
        folded = _fold(op, ta.value, tb.value)
        if folded is not None:
            return const(folded)
    return _node(op, (ta, tb))


def _unary(op: Op, x: TermLike) -> Term:
    t = as_term(x)
    if t.op is Op.CONST:
        from .exact import apply_op

        r = apply_op(op, (t.value,))
        if not math.isnan(r):
            return const(r)
    return _node(op, (t,))


def sqrt(x: TermLike) -> Term:
    """Square root (defined for x >= 0)."""
    return _unary(Op.SQRT, x)


def sin(x: TermLike) -> Term:
    """Sine."""
    return _unary(Op.SIN, x)


def cos(x: TermLike) -> Term:
    """Cosine."""
    return _unary(Op.COS, x)


def tan(x: TermLike) -> Term:
    """Tangent."""
    return _unary(Op.TAN, x)


def exp(x: TermLike) -> Term:
    """Exponential."""
    return _unary(Op.EXP, x)


def log(x: TermLike) -> Term:
    """Natural logarithm (defined for x > 0)."""
    return _unary(Op.LOG, x)


def abs_(x: TermLike) -> Term:
    """Absolute value (named with a trailing underscore to leave the builtin alone)."""
    return _unary(Op.ABS, x)


def _fold_many(op: Op, xs: tuple[TermLike, ...], name: str) -> Term:
    if not xs:
        raise ValueError(f"{name}() needs at least one argument")
    terms = [as_term(x) for x in xs]
    out = terms[0]
    for t in terms[1:]:
        out = _binary(op, out, t)
    return out


def min_(*xs: TermLike) -> Term:
    """Minimum of one or more terms."""
    return _fold_many(Op.MIN, xs, "min_")


def max_(*xs: TermLike) -> Term:
    """Maximum of one or more terms."""
    return _fold_many(Op.MAX, xs, "max_")


def sum_(xs: Iterable[TermLike]) -> Term:
    """Sum of terms as a balanced tree (keeps the DAG shallow; ``sum()`` builds a deep chain)."""
    items = [as_term(x) for x in xs]
    if not items:
        return const(0.0)
    while len(items) > 1:
        items = [items[i] + items[i + 1] if i + 1 < len(items) else items[i] for i in range(0, len(items), 2)]
    return items[0]


# --------------------------------------------------------------------------------------------
# Boolean formulas


class Rel(enum.Enum):
    """Relation of an atom after normalisation (``>``/``>=`` swap sides, ``!=`` is ``Not(==)``)."""

    LT = "<"
    LE = "<="
    EQ = "=="


class Formula:
    """A Boolean formula over atoms. ``&``, ``|`` and ``~`` are shorthands for And, Or, Not."""

    __slots__ = ("__weakref__",)

    def __new__(cls, *a, **k):  # noqa: D102
        raise TypeError("build formulas with comparisons of terms and And/Or/Not/Implies")

    def __bool__(self) -> bool:
        raise TypeError(
            "a formula has no Python truth value; use And/Or/Not (chained comparisons like "
            "a < b < c and the keywords and/or/not do not work on formulas)"
        )

    __hash__ = object.__hash__

    def __and__(self, other: FormulaLike) -> Formula:
        return And(self, other)

    def __rand__(self, other: FormulaLike) -> Formula:
        return And(other, self)

    def __or__(self, other: FormulaLike) -> Formula:
        return Or(self, other)

    def __ror__(self, other: FormulaLike) -> Formula:
        return Or(other, self)

    def __invert__(self) -> Formula:
        return Not(self)

    def __repr__(self) -> str:
        return format_formula(self)


FormulaLike = Union[Formula, bool]


class BoolConst(Formula):
    """The constant true or false."""

    __slots__ = ("value",)
    value: bool


def _bool_const(value: bool) -> BoolConst:
    def init(obj: BoolConst) -> None:
        obj.value = value

    return _intern(BoolConst, ("bool", value), init)  # type: ignore[return-value]


TRUE = _bool_const(True)
FALSE = _bool_const(False)


class Atom(Formula):
    """The comparison ``lhs rel rhs``: a propositional variable of the problem (section 6.4)."""

    __slots__ = ("lhs", "rel", "rhs")
    lhs: Term
    rel: Rel
    rhs: Term

    @staticmethod
    def make(lhs: TermLike, rel: Rel, rhs: TermLike) -> Formula:
        a, b = as_term(lhs), as_term(rhs)
        if a.op is Op.CONST and b.op is Op.CONST:
            from .exact import compare

            return _bool_const(compare(a.value, rel, b.value, 0.0))

        def init(obj: Atom) -> None:
            obj.lhs, obj.rel, obj.rhs = a, rel, b

        return _intern(Atom, ("atom", id(a), rel, id(b)), init)  # type: ignore[return-value]


class Not(Formula):
    """Negation."""

    __slots__ = ("arg",)
    arg: Formula

    def __new__(cls, arg: FormulaLike) -> Formula:  # type: ignore[misc]
        f = as_formula(arg)
        if isinstance(f, BoolConst):
            return _bool_const(not f.value)
        if isinstance(f, Not):
            return f.arg

        def init(obj: Not) -> None:
            obj.arg = f

        return _intern(cls, ("not", id(f)), init)  # type: ignore[return-value]


class _NAry(Formula):
    __slots__ = ("args",)
    args: tuple[Formula, ...]
    _unit: bool  # the neutral element: True for And, False for Or

    def __new__(cls, *args: FormulaLike | Iterable[FormulaLike]) -> Formula:  # type: ignore[misc]
        flat: list[Formula] = []
        seen: set[int] = set()
        for f in _flatten_args(cls, args):
            if isinstance(f, BoolConst):
                if f.value != cls._unit:
                    return f  # the absorbing element
                continue
            if id(f) not in seen:
                seen.add(id(f))
                flat.append(f)
        if not flat:
            return _bool_const(cls._unit)
        if len(flat) == 1:
            return flat[0]
        items = tuple(flat)

        def init(obj: _NAry) -> None:
            obj.args = items

        return _intern(cls, (cls.__name__, *map(id, items)), init)  # type: ignore[return-value]


def _flatten_args(cls: type, args: tuple) -> Iterator[Formula]:
    for a in args:
        if isinstance(a, (Formula, bool)):
            f = as_formula(a)
            if type(f) is cls:
                yield from f.args  # type: ignore[attr-defined]
            else:
                yield f
        elif isinstance(a, Iterable) and not isinstance(a, (str, bytes)):
            yield from _flatten_args(cls, tuple(a))
        else:
            raise TypeError(f"{cls.__name__}() expects formulas, got {type(a).__name__} {a!r}")


class And(_NAry):
    """Conjunction of formulas (arguments may also be iterables of formulas)."""

    __slots__ = ()
    _unit = True


class Or(_NAry):
    """Disjunction of formulas (arguments may also be iterables of formulas)."""

    __slots__ = ()
    _unit = False


def Implies(a: FormulaLike, b: FormulaLike) -> Formula:  # noqa: N802 - reads like the logic
    """Implication ``a -> b``, that is ``Or(Not(a), b)``."""
    return Or(Not(a), b)


def as_formula(x: FormulaLike) -> Formula:
    """A formula from a formula or a Python bool; a clear error for anything else."""
    if isinstance(x, Formula):
        return x
    if isinstance(x, bool):
        return _bool_const(x)
    raise TypeError(f"expected a formula (a comparison of terms) or a bool, got {type(x).__name__} {x!r}")


# --------------------------------------------------------------------------------------------
# traversal and printing


def walk_terms(roots: Iterable[Term]) -> list[Term]:
    """All distinct subterms of ``roots``, children before parents (iterative, no recursion limit)."""
    order: list[Term] = []
    seen: set[int] = set()
    for root in roots:
        if id(root) in seen:
            continue
        stack: list[tuple[Term, int]] = [(root, 0)]
        while stack:
            t, i = stack.pop()
            if i < len(t.args):
                stack.append((t, i + 1))
                c = t.args[i]
                if id(c) not in seen:
                    stack.append((c, 0))
            elif id(t) not in seen:
                seen.add(id(t))
                order.append(t)
    return order


def atoms_of(f: Formula) -> list[Atom]:
    """The distinct atoms of a formula in first-occurrence order."""
    out: list[Atom] = []
    seen: set[int] = set()
    stack = [f]
    while stack:
        g = stack.pop()
        if id(g) in seen:
            continue
        seen.add(id(g))
        if isinstance(g, Atom):
            out.append(g)
        elif isinstance(g, Not):
            stack.append(g.arg)
        elif isinstance(g, _NAry):
            stack.extend(reversed(g.args))
    return out


def leaves_of(roots: Iterable[Term]) -> tuple[list[Var], list[Param]]:
    """The distinct variables and parameters occurring in ``roots``, each in first-occurrence order."""
    vs: list[Var] = []
    ps: list[Param] = []
    for t in walk_terms(roots):
        if t.op is Op.VAR:
            vs.append(t)  # type: ignore[arg-type]
        elif t.op is Op.PARAM:
            ps.append(t)  # type: ignore[arg-type]
    return vs, ps


def format_term(t: Term) -> str:
    if isinstance(t, (Var, Param)):
        return t.name
    if t.op is Op.CONST:
        return repr(t.value)
    if t.op is Op.NEG:
        return f"-({format_term(t.args[0])})"
    if t.op in (Op.ADD, Op.SUB, Op.MUL, Op.DIV, Op.POW):
        return f"({format_term(t.args[0])} {t.op.value} {format_term(t.args[1])})"
    return f"{t.op.value}({', '.join(format_term(a) for a in t.args)})"


def format_formula(f: Formula) -> str:
    if isinstance(f, BoolConst):
        return repr(f.value)
    if isinstance(f, Atom):
        return f"{format_term(f.lhs)} {f.rel.value} {format_term(f.rhs)}"
    if isinstance(f, Not):
        return f"Not({format_formula(f.arg)})"
    assert isinstance(f, _NAry)
    return f"{type(f).__name__}({', '.join(format_formula(a) for a in f.args)})"
