"""Names for the code of a program: condition checks, constraint builders, behaviours, summands.

A plan file holds the structure of a program; the code it needs is referenced by name, as ALICA's
generated code stubs are referenced by id (3.2.2). A :class:`Library` maps names to code and back:
register functions and classes with its decorators while writing the plans in Python, then save
and load the program with :mod:`alica.plan_json` against the same library. A :class:`StubLibrary`
has every name, so a plan file can be checked and drawn without its code (``python -m alica``).
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

T = TypeVar("T")


class CodeKind(enum.Enum):
    CHECK = "check"
    CONSTRAINT = "constraint"
    BEHAVIOUR = "behaviour"
    SUMMAND = "summand"


class Library:
    """A registry of named code, one namespace per :class:`CodeKind`."""

    def __init__(self) -> None:
        self._by_name: dict[CodeKind, dict[str, Any]] = {k: {} for k in CodeKind}
        self._name_of: dict[CodeKind, dict[int, str]] = {k: {} for k in CodeKind}

    def add(self, kind: CodeKind, name: str, code: T) -> T:
        """Register ``code`` under ``name``; a name or an object can be registered only once."""
        if not name:
            raise ValueError(f"a {kind.value} needs a non-empty name")
        known = self._by_name[kind].get(name)
        if known is not None and known is not code:
            raise ValueError(f"a different {kind.value} is already registered as {name!r}")
        other = self._name_of[kind].get(id(code))
        if other is not None and other != name:
            raise ValueError(f"this {kind.value} is already registered as {other!r}")
        self._by_name[kind][name] = code
        self._name_of[kind][id(code)] = name
        return code

    def get(self, kind: CodeKind, name: str) -> Any | None:
        return self._by_name[kind].get(name)

    def name_of(self, kind: CodeKind, code: Any) -> str | None:
        return self._name_of[kind].get(id(code))

    def names(self, kind: CodeKind) -> list[str]:
        return sorted(self._by_name[kind])

    def _decorator(self, kind: CodeKind, code: Any, name: str | None) -> Any:
        if code is None:
            return lambda c: self.add(kind, name or c.__name__, c)
        return self.add(kind, name or code.__name__, code)

    def check(self, fn: Callable[..., bool] | None = None, *, name: str | None = None) -> Any:
        """Register a condition check ``fn(ctx) -> bool`` (usable as ``@lib.check``)."""
        return self._decorator(CodeKind.CHECK, fn, name)

    def constraint(self, fn: Callable[..., Any] | None = None, *, name: str | None = None) -> Any:
        """Register a constraint builder ``fn(constraint_ctx) -> term | (term, utility)``."""
        return self._decorator(CodeKind.CONSTRAINT, fn, name)

    def behaviour(self, cls: type | None = None, *, name: str | None = None) -> Any:
        """Register a behaviour implementation (a BasicBehaviour subclass or factory)."""
        return self._decorator(CodeKind.BEHAVIOUR, cls, name)

    def summand(self, name: str, summand: T) -> T:
        """Register a utility summand instance under ``name``."""
        return self.add(CodeKind.SUMMAND, name, summand)


@dataclass(frozen=True)
class Stub:
    """Stands in for the code a plan file names when that code is not at hand.

    A program holding stubs can be validated, drawn and saved, but not run: calling a stub (or
    evaluating it as a utility summand) raises.
    """

    kind: CodeKind
    name: str

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        raise RuntimeError(f"{self.kind.value} {self.name!r} is a stub: load the program with the "
                           "library that holds its code to run it")

    def evaluate(self, view: Any) -> float:
        return self(view)


class StubLibrary(Library):
    """A library that has every name: those registered resolve to their code, all others to a
    :class:`Stub` of them.

    Loading a plan file against it checks the file's structure and its references between plan
    elements, but not whether its code exists.
    """

    def get(self, kind: CodeKind, name: str) -> Any | None:
        code = super().get(kind, name)
        return Stub(kind, name) if code is None else code

    def name_of(self, kind: CodeKind, code: Any) -> str | None:
        if isinstance(code, Stub) and code.kind is kind:
            return code.name
        return super().name_of(kind, code)
