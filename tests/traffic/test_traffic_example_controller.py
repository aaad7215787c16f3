"""The guide's example controller (examples/first_come.py), run as a user runs it: ``traffic run``
and ``traffic compare`` in a process of their own, with ``examples`` on ``PYTHONPATH`` and the
controller named ``module:Class`` (docs/controllers.md)."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
NAME = "first_come:FirstComeFirstServed"


def traffic(*argv: str) -> subprocess.CompletedProcess:
    """``python -m traffic ...`` from the repository root, ``examples`` on PYTHONPATH."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "examples"))
    done = subprocess.run([sys.executable, "-m", "traffic", *argv], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done


def test_the_example_runs_one_vehicle_at_a_time_without_collision(tmp_path: Path) -> None:
    out = tmp_path / "run"
    done = traffic("run", "demo", "--controller", NAME, "--duration", "30", "--quiet", "--json",
                   "--out", str(out))
    summary = json.loads(done.stdout)
    details = json.loads((out / "details.json").read_text())
    assert summary["controller"] == NAME
    assert json.loads((out / "run.json").read_text())["controller_params"] == {
        "request_m": 30.0, "stop_margin_m": 1.0}
    assert summary["vehicles"] >= 15 and summary["unfinished"] == 0
    assert summary["collisions"] == 0 and details["sumo_collisions"] == [] and details["area_overlaps"] == []
    assert details["entered_without_right"] == []
    assert details["decisions"] == summary["vehicles"]  # each got the junction once, in turn
    assert summary["stopped_for_agreement"] >= summary["vehicles"] // 2  # and most waited for it


def test_the_example_compares_with_the_bundled_controllers(tmp_path: Path) -> None:
    """One vehicle at a time is safe and slow: it costs more time than reservations, which let
    streams whose paths do not cross go together, and more than SUMO's right of way."""
    out = tmp_path / "grid"
    done = traffic("compare", "demo", "--controllers", f"{NAME},reservation,sumo-priority", "--seeds", "1",
                   "--duration", "30", "--jobs", "2", "--out", str(out))
    assert NAME in done.stdout
    with (out / "comparison.csv").open() as fh:
        rows = {r["controller"]: r for r in csv.DictReader(fh)}
    assert sorted(rows) == sorted([NAME, "reservation", "sumo-priority"])
    for row in rows.values():
        assert int(row["collisions"]) == 0 and int(row["unfinished"]) == 0
    mine = float(rows[NAME]["mean_time_loss_s"])
    assert mine > 2 * float(rows["reservation"]["mean_time_loss_s"])
    assert mine > 2 * float(rows["sumo-priority"]["mean_time_loss_s"])
    assert (out / "first_come.FirstComeFirstServed" / "no-radio" / "seed1" / "summary.json").is_file()
