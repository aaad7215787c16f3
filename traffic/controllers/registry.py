"""Controllers by name: the entry points of the ``witsch.controllers`` group, or ``module:Class``.

Scenarios (``controller.name``) and the command line (``--controller``, ``--controllers``) name
a controller in one of two ways:

- a registered name, such as ``reservation``: an entry point of the group :data:`GROUP`, which
  any installed distribution may declare (``[project.entry-points."witsch.controllers"]`` in its
  ``pyproject.toml``; the bundled controllers are declared so in this project's);
- ``module:Class``, such as ``mypkg.crossing:FirstComeFirstServed``: a class in any importable
  module (installed, or on ``PYTHONPATH``).

Either must name a subclass of :class:`traffic.controllers.base.Controller`; anything else is an
:class:`UnknownController` whose message says what is wrong with which name. Names are read from
the distributions' metadata once per process (:func:`registry`), a class is imported only when
its name is resolved, and a name that two distributions register is refused, naming both, rather
than one of them winning by the order of ``sys.path``.

One source of the bundled names: this project's ``pyproject.toml``. Installed, its entry points
are in the distribution's metadata; run from a source tree (a checkout on ``PYTHONPATH``, or an
editable install made before the entry points were declared) the metadata may lack them or be
another tree's, so the ``pyproject.toml`` beside the running ``traffic`` package, when there is
one, stands for its own distribution. (docs/controllers.md)
"""

from __future__ import annotations

import functools
import importlib
import importlib.metadata
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from traffic.controllers.base import Controller

__all__ = ["GROUP", "Registration", "Registry", "UnknownController", "folder_name", "registry", "resolve"]

GROUP = "witsch.controllers"
"""The entry-point group that registers controller names."""

SOURCE_PYPROJECT = Path(__file__).resolve().parents[2] / "pyproject.toml"
"""This project's ``pyproject.toml`` when ``traffic`` runs from a source tree (absent installed)."""

_DOTTED = re.compile(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)*")


class UnknownController(ValueError):
    """A controller name that does not resolve to a Controller; the message says why."""


@dataclass(frozen=True)
class Registration:
    """One registered name: ``value`` is its ``module:Class``, ``origin`` the distribution."""

    name: str
    value: str
    origin: str


@dataclass(frozen=True)
class Registry:
    """Every registered name, with every distribution that registers it (two is a conflict)."""

    entries: Mapping[str, tuple[Registration, ...]]

    @classmethod
    def from_registrations(cls, registrations: list[Registration]) -> Registry:
        entries: dict[str, tuple[Registration, ...]] = {}
        for reg in sorted(registrations, key=lambda r: (r.name, r.origin)):
            entries[reg.name] = entries.get(reg.name, ()) + (reg,)
        return cls(entries)

    def names(self) -> list[str]:
        return list(self.entries)

    def registration(self, name: str) -> Registration:
        """The one registration of ``name``; a name of two distributions is refused."""
        regs = self.entries[name]
        if len(regs) > 1:
            raise UnknownController(
                f"controller {name!r} is registered by more than one distribution: "
                + ", ".join(f"{r.origin} ({r.value})" for r in regs)
            )
        return regs[0]

    def resolve(self, name: str) -> type[Controller]:
        """The controller class ``name`` stands for: a registered name, else ``module:Class``."""
        if name in self.entries:
            reg = self.registration(name)
            return _load(reg.value, f"controller {name!r} (registered by {reg.origin} as {reg.value})")
        if ":" in name:
            return _load(name, f"controller {name!r}")
        raise UnknownController(
            f"unknown controller {name!r}; registered: {', '.join(self.entries)} "
            "(or give module:Class)"
        )


@functools.cache
def registry() -> Registry:
    """The names registered in this process's environment, read once."""
    own = _source_registrations()
    own_dist = own[0] if own is not None else None
    found = [] if own is None else list(own[1])
    for ep in importlib.metadata.entry_points(group=GROUP):
        dist = ep.dist.name if ep.dist is not None else "(unknown distribution)"
        if own_dist is not None and _normal(dist) == _normal(own_dist):
            continue  # the source tree being run stands for its distribution
        found.append(Registration(ep.name, ep.value, dist))
    return Registry.from_registrations(found)


def resolve(name: str) -> type[Controller]:
    """:meth:`Registry.resolve` on :func:`registry`."""
    return registry().resolve(name)


def folder_name(name: str) -> str:
    """A controller name as one path component of a run's folder: ``module:Class`` becomes
    ``module.Class`` (SUMO reads a ``:`` in a file name as a port), any character but letters,
    digits, ``_``, ``.`` and ``-`` an ``_``."""
    return re.sub(r"[^\w.-]", "_", name.replace(":", "."), flags=re.ASCII)


def _source_registrations() -> tuple[str, list[Registration]] | None:
    """The distribution name and entry points of ``SOURCE_PYPROJECT``, if ``traffic`` runs from
    a source tree whose ``pyproject.toml`` declares the group."""
    try:
        project = tomllib.loads(SOURCE_PYPROJECT.read_text())["project"]
        name, group = project["name"], project["entry-points"][GROUP]
    except (OSError, tomllib.TOMLDecodeError, KeyError, TypeError):
        return None
    origin = f"{name} (source tree)"
    return name, [Registration(key, value, origin) for key, value in group.items()]


def _load(value: str, what: str) -> type[Controller]:
    """The class ``value`` (``module:Class``) names, checked to be a Controller."""
    module_name, _, attr = value.partition(":")
    if not _DOTTED.fullmatch(module_name) or not _DOTTED.fullmatch(attr):
        raise UnknownController(f"{what}: expected module:Class, e.g. mypkg.crossing:MyController")
    try:
        obj: object = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        raise UnknownController(f"{what}: cannot import module {module_name!r}: {err} "
                                "(is it installed, or its folder on PYTHONPATH?)") from None
    except Exception as err:  # the user's module failed while being imported: say how
        raise UnknownController(f"{what}: importing module {module_name!r} failed: "
                                f"{type(err).__name__}: {err}") from None
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise UnknownController(f"{what}: module {module_name!r} has no attribute {attr!r}")
        obj = getattr(obj, part)
    base = "traffic.controllers.base.Controller"
    if obj is Controller:
        raise UnknownController(f"{what}: is {base} itself; name a subclass of it")
    if not isinstance(obj, type):
        raise UnknownController(f"{what}: is a {type(obj).__name__}, not a subclass of {base}")
    if not issubclass(obj, Controller):
        raise UnknownController(f"{what}: is a class that does not subclass {base}")
    return obj


def _normal(name: str) -> str:
    """A distribution name as packaging compares them (PEP 503)."""
    return re.sub(r"[-_.]+", "-", name).lower()
