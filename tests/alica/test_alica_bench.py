"""The engine benchmark's command line runs and reports what it measured."""

from __future__ import annotations

import json

import pytest

from alica.bench import main


def test_bench_json_report(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--agents", "4", "--duration", "8", "--loss", "0.1", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    (run,) = report["runs"]
    assert run["agents"] == 4 and run["ticks"] == 4 * 81
    assert run["ticks_per_s"] > 0 and run["solver_calls"] >= 1
    assert run["coherent"] and run["positions_agreed"] and run["violations"] == 0 and run["passed"]


def test_bench_allocation_mode(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--allocation", "--agents", "6", "--json"]) == 0
    (row,) = json.loads(capsys.readouterr().out)["runs"]
    assert row["joint_utility"] == row["strict_utility"] == row["separate_utility"]   # all optimal
    assert row["joint_expanded"] == row["strict_expanded"] < row["separate_expanded"]  # idle choices pruned


def test_bench_rejects_bad_arguments() -> None:
    with pytest.raises(SystemExit):
        main(["--agents", "3"])
    with pytest.raises(SystemExit):
        main(["--loss", "1.5"])
