"""The ``python -m alica`` command line: check a plan file, or draw its plans.

    python -m alica check rescue.json                       # the file's structure alone
    python -m alica check rescue.json --library rescue:lib  # and that its code names exist
    python -m alica show rescue.json --out rescue.png       # needs matplotlib (the plot extra)

Without ``--library`` every code name (behaviour implementation, check, constraint, summand)
resolves to a :class:`alica.library.Stub`, so a plan file can be checked and drawn without writing
or importing any code; with it, the names must be registered in that :class:`Library`.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from pathlib import Path

from alica.library import Library, StubLibrary
from alica.model import Program
from alica.plan_json import load_program
from alica.validation import PlanError

__all__ = ["main"]

PLOT_HINT = "alica show draws with matplotlib, which is not installed: pip install '.[plot]'"


class LibraryError(Exception):
    """A ``--library module:attr`` that does not name a Library."""


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        library = StubLibrary() if args.library is None else import_library(args.library)
    except LibraryError as exc:
        print(f"alica {args.command}: --library {args.library}: {exc}", file=sys.stderr)
        return 2
    try:
        program = load_program(args.plan, library)
    except PlanError as exc:
        for line in exc.lines():
            print(line)
        print(f"{args.plan}: {_count(len(exc.issues), 'problem')}", file=sys.stderr)
        return 1
    if args.command == "check":
        code = (f"code names resolved in {args.library}" if args.library
                else "code names not checked (no --library)")
        print(f"{args.plan}: valid: {summary(program)}; {code}")
        return 0
    try:
        from alica.plan_drawing import draw_program
    except ModuleNotFoundError as exc:
        if (exc.name or "").split(".")[0] != "matplotlib":
            raise
        print(PLOT_HINT, file=sys.stderr)
        return 1
    figure = draw_program(program)
    figure.savefig(args.out)
    width, height = (round(v * figure.dpi) for v in figure.get_size_inches())
    print(f"{args.out}: {_count(len(list(program.plans())), 'plan')} drawn, {width}x{height} pixels")
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m alica",
                                     description="Check ALICA plan files and draw their plans.")
    sub = parser.add_subparsers(dest="command", required=True)
    check = sub.add_parser("check", help="validate a plan file, printing every problem in one line each")
    show = sub.add_parser("show", help="draw the plans of a plan file (needs matplotlib)")
    for command in (check, show):
        command.add_argument("plan", type=Path, help="the plan file (JSON)")
        command.add_argument("--library", metavar="MODULE:ATTR",
                             help="the Library holding the file's code; without it, code names are "
                                  "not checked")
    show.add_argument("--out", type=Path, required=True, help="the image to write (PNG, SVG, PDF)")
    return parser


def import_library(spec: str) -> Library:
    """The :class:`Library` named ``module:attribute``, imported as Python would."""
    module_name, _, attr = spec.partition(":")
    if not module_name or not attr:
        raise LibraryError("expected module:attribute")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise LibraryError(f"cannot import {module_name!r}: {exc}") from None
    if not hasattr(module, attr):
        raise LibraryError(f"module {module_name!r} has no attribute {attr!r}")
    library = getattr(module, attr)
    if not isinstance(library, Library):
        raise LibraryError(f"{module_name}.{attr} is {type(library).__name__}, not an alica.Library")
    return library


def summary(program: Program) -> str:
    """What a program holds, in one line."""
    parts = [_count(len(list(elements)), name) for elements, name in (
        (program.plans(), "plan"), (program.plan_types(), "plan type"),
        (program.behaviours(), "behaviour"), (program.tasks(), "task"), (program.roles, "role"))]
    return f"master plan {program.master.name!r}, " + ", ".join(parts)


def _count(n: int, name: str) -> str:
    return f"{n} {name}{'' if n == 1 else 's'}"
