"""Command-line options of the traffic commands (``traffic``, ``python -m traffic.bench``).

A numeric option is parsed by the scenario's own :class:`~traffic.scenario.Numeric` rule for that
value, so ``--seed -1`` is refused exactly as ``seed = -1`` in a scenario file, and every error is
one line naming the option: ``traffic run: --seed: must be an integer in 0..2147483647, got -1``.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NoReturn

from networks import NETWORKS
from traffic.controllers.registry import UnknownController, resolve
from traffic.scenario import DURATION, POSITIVE, PROBABILITY, SEED, Numeric

__all__ = [
    "CONTROLLER",
    "CONTROLLER_LIST",
    "COUNT",
    "DURATION_OPTION",
    "LOSS",
    "LOSS_LIST",
    "ListOption",
    "NETWORK_LIST",
    "NumberOption",
    "Parser",
    "SCALE_LIST",
    "SEED_OPTION",
]


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line, ``PROG: --option: problem``, exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: {message.removeprefix('argument ')}\n")


@dataclass(frozen=True)
class NumberOption:
    """The argparse type of a numeric option: the text read as ``rule.kind``, then the rule."""

    rule: Numeric

    def __call__(self, text: str) -> Any:
        try:
            value = self.rule.kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be {self.rule.describe()}, got {text!r}") from None
        problem = self.rule.problem(value)
        if problem is not None:
            raise argparse.ArgumentTypeError(problem)
        return value


@dataclass(frozen=True)
class ListOption:
    """A comma-separated list: at least one item, each read by ``item``, none named twice (two
    equal items would be two runs writing one folder)."""

    item: Callable[[str], Any]

    def __call__(self, text: str) -> list[Any]:
        parts = [part.strip() for part in text.split(",")]
        if parts == [""]:
            raise argparse.ArgumentTypeError("names nothing; give at least one value")
        if "" in parts:
            raise argparse.ArgumentTypeError(f"has an empty item: {text!r}")
        values = [self.item(part) for part in parts]
        for i, value in enumerate(values):
            if value in values[:i]:
                raise argparse.ArgumentTypeError(f"names {parts[i]!r} twice")
        return values


def _controller(text: str) -> str:
    """A controller name that resolves (registered, or ``module:Class``), checked before any run."""
    try:
        resolve(text)
    except UnknownController as err:
        raise argparse.ArgumentTypeError(str(err)) from None
    return text


def _network(text: str) -> str:
    if text not in NETWORKS:
        raise argparse.ArgumentTypeError(f"unknown network {text!r}; bundled: {', '.join(NETWORKS)}")
    return text


CONTROLLER = _controller
CONTROLLER_LIST = ListOption(_controller)
NETWORK_LIST = ListOption(_network)
SEED_OPTION = NumberOption(SEED)
DURATION_OPTION = NumberOption(DURATION)
LOSS = NumberOption(PROBABILITY)
LOSS_LIST = ListOption(LOSS)
SCALE_LIST = ListOption(NumberOption(POSITIVE))
"""Demand scales (SUMO's ``--scale``), as ``demand.scale`` in a scenario."""
COUNT = NumberOption(Numeric(int, 1))
"""Numbers of seeds, of parallel processes."""
