"""Scenario tests in your own test suite: run a scenario, judge expectations, fail naming them.

    from traffic.testing import assert_expectations, check, run

    def test_demo_is_safe_and_quick(tmp_path):
        result = run("demo", duration=20, tmp_path=tmp_path)
        assert result.summary["collisions"] == 0
        assert_expectations(result, {"unfinished": 0, "mean_time_loss_s": {"max": 5.0}})

    def test_demo_keeps_its_promises(tmp_path):
        check("demo", duration=20, tmp_path=tmp_path)  # its [expect] table, baselines included

Runs happen in the test's own process, one after another (libsumo holds one simulation at a
time). Expectations are judged as ``traffic check`` judges them (:mod:`traffic.check`): each bound
on each run, a ratio against the baseline's run of the same seed and loss. The names in
``__all__`` are the stable API (docs/traffic.md, "Python API").
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from traffic.check import Verdict, judge_grid
from traffic.check import baselines as _baselines_of
from traffic.compare import GridRun, grid
from traffic.run import run_scenario
from traffic.scenario import Scenario, load_scenario, parse_expect

__all__ = ["Run", "assert_expectations", "check", "run"]


@dataclass(frozen=True)
class Run:
    """One finished run: the scenario as run, ``summary.json``, ``details.json``, its folder."""

    scenario: Scenario
    summary: dict[str, Any]
    details: dict[str, Any]
    folder: Path


def run(
    scenario: str | Path | Scenario,
    *,
    tmp_path: Path,
    controller: str | None = None,
    seed: int | None = None,
    loss: float | None = None,
    duration: float | None = None,
) -> Run:
    """Run a scenario (a TOML file, a bundled name or a loaded :class:`Scenario`) with the given
    overrides, into a folder of its own under ``tmp_path`` (pytest's fixture of that name)."""
    chosen = _scenario(scenario).with_overrides(controller=controller, seed=seed, loss=loss,
                                                duration=duration)
    folder = (Path(tmp_path) / chosen.name / chosen.controller.name / f"loss{chosen.radio.base_loss!r}"
              / f"seed{chosen.seed}")
    summary = run_scenario(chosen, folder)
    return Run(chosen, summary, json.loads((folder / "details.json").read_text()), folder)


def assert_expectations(
    result: Run, expect: Mapping[str, Any] | None = None, *, baselines: Mapping[str, Run] | None = None
) -> list[Verdict]:
    """Judge ``expect`` (an ``[expect]`` table as a dict; None: the scenario's own) on ``result``;
    raise AssertionError listing every failed expectation with its value, else return the
    verdicts. A ratio expectation needs its baseline's run of the same seed and loss in
    ``baselines`` (by controller name)."""
    scenario = _expecting(result.scenario, expect)
    given = dict(baselines or {})
    results = [_cell(result)]
    for name in _baselines_of(scenario):
        if name not in given:
            raise ValueError(f"a ratio expectation compares with {name!r}: pass its run in "
                             f"baselines={{{name!r}: run(...)}}")
        other = given[name]
        if (other.scenario.seed, other.scenario.radio.base_loss, other.scenario.duration) != (
                result.scenario.seed, result.scenario.radio.base_loss, result.scenario.duration):
            raise ValueError(f"the {name!r} run is not of the same seed, loss and duration")
        results.append(_cell(other))
    verdicts = judge_grid(scenario, results, [result.scenario.radio.base_loss], [result.scenario.seed])
    _raise_failed(verdicts)
    return verdicts


def check(
    scenario: str | Path | Scenario,
    *,
    tmp_path: Path,
    controller: str | None = None,
    seeds: int = 1,
    losses: Sequence[float] | None = None,
    duration: float | None = None,
    expect: Mapping[str, Any] | None = None,
) -> list[Verdict]:
    """``traffic check`` in this process: run the controller and every baseline its expectations
    name for ``seeds`` seeds (from the scenario's) and ``losses`` (default: the scenario's), judge
    ``expect`` (None: the scenario's own ``[expect]``); raise AssertionError listing every failed
    expectation, else return the verdicts."""
    chosen = _expecting(_scenario(scenario).with_overrides(controller=controller, duration=duration), expect)
    if not chosen.expect:
        raise ValueError(f"{chosen.source}: no [expect] table and no expect given: nothing to check")
    losses = list(losses) if losses is not None else [chosen.radio.base_loss]
    seed_list = [chosen.seed + i for i in range(seeds)]
    controllers = list(dict.fromkeys([chosen.controller.name, *_baselines_of(chosen)]))
    results = []
    for cell in grid(controllers, losses, seed_list):
        done = run(chosen, tmp_path=tmp_path, controller=cell.controller, seed=cell.seed,
                   loss=cell.loss)
        results.append((cell, done.summary))
    verdicts = judge_grid(chosen, results, losses, seed_list)
    _raise_failed(verdicts)
    return verdicts


def _scenario(scenario: str | Path | Scenario) -> Scenario:
    return scenario if isinstance(scenario, Scenario) else load_scenario(scenario)


def _expecting(scenario: Scenario, expect: Mapping[str, Any] | None) -> Scenario:
    if expect is None:
        return scenario
    return dataclasses.replace(scenario, expect=parse_expect(expect, "traffic.testing"))



def _cell(result: Run) -> tuple[GridRun, dict[str, Any]]:
    """The run as a grid cell (a controller without radio has no loss), with its summary."""
    s = result.scenario
    (cell,) = grid([s.controller.name], [s.radio.base_loss], [s.seed])
    return cell, result.summary


def _raise_failed(verdicts: list[Verdict]) -> None:
    failed = [v for v in verdicts if not v.passed]
    if failed:
        lines = "\n".join(f"  {v.scenario} / {v.case}: {v.message}" for v in failed)
        raise AssertionError(f"{len(failed)} of {len(verdicts)} expectations failed:\n{lines}")
