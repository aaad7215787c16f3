"""Scoped variable names (7.2.1, 7.5.2).

A name is structured like a UNIX path, ``/mission/discovery/goalArea``: the last component is the
variable, everything before it is its scope. Agents hold scopes too; a variable is relevant to an
agent when the variable's scope lies inside one of the agent's scopes (condition 7.40).
"""

from __future__ import annotations

MAX_NAME_LENGTH = 255


def check_name(name: object) -> str:
    """Return ``name`` if it is a valid variable name, else raise ``ValueError`` saying why."""
    if not isinstance(name, str):
        raise ValueError(f"variable name must be a string, got {type(name).__name__}")
    if len(name) > MAX_NAME_LENGTH:
        raise ValueError(f"variable name longer than {MAX_NAME_LENGTH} characters: {name[:40]!r}...")
    if not name.startswith("/") or name.endswith("/") or "//" in name or len(name) < 2:
        raise ValueError(f"variable name must look like /scope/name, got {name!r}")
    return name


def check_scope(scope: object) -> str:
    """Return a normalised scope (``/`` or ``/a/b``) or raise ``ValueError``."""
    if scope == "/":
        return "/"
    return check_name(scope)


def scope_of(name: str) -> str:
    """The scope a variable lives in: ``/a/b/x`` -> ``/a/b``, ``/x`` -> ``/``."""
    head = name.rsplit("/", 1)[0]
    return head or "/"


def within(scope: str, outer: str) -> bool:
    """True when ``scope`` equals ``outer`` or is one of its sub-scopes."""
    if outer == "/":
        return True
    return scope == outer or scope.startswith(outer + "/")
