"""Expectations judged: the runs of ``traffic check`` against a scenario's ``[expect]`` table.

``traffic check`` runs a scenario's controller for every seed and loss rate, together with the
baseline controllers its ratio expectations name, as one :func:`traffic.compare.compare` grid
(so in parallel processes, resuming, with the same folders), and judges every expectation on
every run of the checked controller.

A bound applies to each run on its own, not to a mean over seeds: ``collisions = 0`` means no
collision in any run, and one bad seed fails the check however good the others are. A ratio
compares runs of the same seed and loss rate (a controller without radio has one run per seed,
which stands for every loss rate). Values are the rounded figures of ``summary.json``, so an
equality is exact on counts; a key without a value (``mean_time_loss_s`` when no vehicle
finished) fails every bound.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from traffic.compare import GridFailed, GridRun, Results, compare, grid
from traffic.scenario import Expectation, Scenario

__all__ = ["Checked", "Verdict", "baselines", "check", "judge", "judge_grid", "write_junit"]


@dataclass(frozen=True)
class Verdict:
    """One expectation judged on one run: the run, the key's value, the bound and the outcome."""

    scenario: str
    controller: str
    seed: int
    loss: float | None
    """None for a controller without radio (and no ratio to one with radio)."""
    key: str
    value: float | None
    bound: str
    """What the value had to be, e.g. ``<= 5``, ``== 0``, ``<= 0.5 x sumo-tls-actuated (9.12) = 4.56``."""
    passed: bool
    note: str = ""
    """Why there is no value to judge: the run failed, or the key has none."""

    @property
    def case(self) -> str:
        """The run and key, e.g. ``provide-slots / seed 1 / loss 0.1 / collisions``."""
        loss = "-" if self.loss is None else f"{self.loss:g}"
        return f"{self.controller} / seed {self.seed} / loss {loss} / {self.key}"

    @property
    def message(self) -> str:
        """The value against the bound, e.g. ``collisions = 2, expected == 0``."""
        value = self.note or f"{self.key} = {_number(self.value)}"
        return f"{value}, expected {self.bound}"

    def line(self) -> str:
        return f"{'pass' if self.passed else 'FAIL'}  {self.scenario} / {self.case}: {self.message}"


@dataclass(frozen=True)
class Checked:
    """What :func:`check` found: every verdict, and the runs that failed (with exit status)."""

    verdicts: list[Verdict]
    failed_runs: list[tuple[GridRun, int]]

    @property
    def passed(self) -> bool:
        """Every expectation held (a failed run fails those it had to meet, or be compared in)."""
        return all(v.passed for v in self.verdicts)


def baselines(scenario: Scenario) -> list[str]:
    """The controllers the scenario's ratio expectations compare with, each once, in order."""
    names = [e.relative.baseline for e in scenario.expect if e.relative is not None]
    return list(dict.fromkeys(names))


def check(
    scenario: Scenario, losses: Sequence[float], seeds: Sequence[int], out: Path, jobs: int,
    progress: bool = True,
) -> Checked:
    """Run the scenario's controller and its baselines over ``losses`` x ``seeds`` into ``out``
    (a :func:`~traffic.compare.compare` grid) and judge the expectations. A run that fails fails
    the expectations it had to meet; :class:`~traffic.compare.GridInterrupted` propagates."""
    controllers = list(dict.fromkeys([scenario.controller.name, *baselines(scenario)]))
    failed: list[tuple[GridRun, int]] = []
    try:
        results = compare(scenario, controllers, losses, seeds, out, jobs, progress)
    except GridFailed as err:
        results, failed = err.results, err.failed
    return Checked(judge_grid(scenario, results, losses, seeds), failed)


def judge_grid(
    scenario: Scenario, results: Results, losses: Sequence[float], seeds: Sequence[int]
) -> list[Verdict]:
    """Every expectation of ``scenario`` on every run of its controller in the grid ``losses`` x
    ``seeds``; a run missing from ``results`` (it failed) fails them all."""
    by_run = dict(results)
    verdicts = []
    for run in grid([scenario.controller.name], losses, seeds):
        summary = by_run.get(run)
        for expectation in scenario.expect:
            if expectation.relative is None:
                verdicts.append(judge(scenario.name, run, run.loss, expectation, summary))
                continue
            for other in grid([expectation.relative.baseline], losses, [run.seed]):
                if run.loss is None or other.loss is None or other.loss == run.loss:
                    loss = run.loss if run.loss is not None else other.loss
                    verdicts.append(judge(scenario.name, run, loss, expectation, summary, by_run.get(other)))
    return verdicts


def judge(
    scenario: str, run: GridRun, loss: float | None, expectation: Expectation,
    summary: dict[str, Any] | None, baseline: dict[str, Any] | None = None,
) -> Verdict:
    """One expectation on one run's summary (None: the run failed); ``baseline`` is the summary of
    the ratio's baseline run (None: that run failed), unused without a ratio."""
    bounds: list[tuple[str, float | None, str]] = []  # (relation, limit or None if unknown, as text)
    for relation, limit in (("==", expectation.equal), (">=", expectation.min), ("<=", expectation.max)):
        if limit is not None:
            bounds.append((relation, limit, f"{relation} {_number(limit)}"))
    if expectation.relative is not None:
        rel = expectation.relative
        relation = "<=" if rel.upper else ">="
        reference = None if baseline is None else baseline[expectation.key]
        of = f"{relation} {rel.ratio:g} x {rel.baseline}"
        if reference is None:
            why = "its run failed" if baseline is None else f"it has no {expectation.key}"
            bounds.append((relation, None, f"{of} ({why})"))
        else:
            limit = rel.ratio * reference
            bounds.append((relation, limit, f"{of} ({_number(reference)}) = {_number(limit)}"))
    value = None if summary is None else summary[expectation.key]
    note = "the run failed" if summary is None else f"{expectation.key} has no value" if value is None else ""
    passed = value is not None and all(
        limit is not None and _holds(relation, value, limit) for relation, limit, _ in bounds
    )
    return Verdict(scenario, run.controller, run.seed, loss, expectation.key, value,
                   " and ".join(text for _, _, text in bounds), passed, note)


def _holds(relation: str, value: float, limit: float) -> bool:
    if relation == "==":
        return value == limit
    return value >= limit if relation == ">=" else value <= limit


def _number(value: float | None) -> str:
    if value is None:
        return "none"
    return str(int(value)) if float(value).is_integer() and math.isfinite(value) else f"{value:.6g}"


def write_junit(path: Path, verdicts: Sequence[Verdict]) -> None:
    """A JUnit XML report: a test suite per scenario, a test case per verdict (run x
    expectation), a ``<failure>`` with the message for each failed one."""
    counts = Counter(v.scenario for v in verdicts)
    failures = Counter(v.scenario for v in verdicts if not v.passed)
    root = ET.Element("testsuites", name="traffic check", tests=str(len(verdicts)),
                      failures=str(sum(failures.values())), errors="0")
    suites: dict[str, ET.Element] = {}
    for name in counts:
        suites[name] = ET.SubElement(root, "testsuite", name=name, tests=str(counts[name]),
                                     failures=str(failures[name]), errors="0", skipped="0")
    for verdict in verdicts:
        case = ET.SubElement(suites[verdict.scenario], "testcase", name=verdict.case,
                             classname=f"traffic.check.{verdict.scenario}")
        if not verdict.passed:
            ET.SubElement(case, "failure", message=verdict.message, type="expectation").text = verdict.line()
    ET.indent(root)
    path.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)
