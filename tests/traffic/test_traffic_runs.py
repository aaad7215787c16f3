"""Short SUMO runs (tens of simulated seconds) of every controller, and the command line."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from networks import network
from traffic.cli import main
from traffic.metrics import SUMMARY_KEYS, read_tripinfo
from traffic.run import run_scenario
from traffic.scenario import load_scenario


def run(tmp_path: Path, name: str, controller: str, seed: int = 1, duration: float = 60.0,
        folder: str | None = None) -> tuple[dict, dict, Path]:
    scenario = load_scenario(name).with_overrides(controller=controller, seed=seed, duration=duration)
    out = tmp_path / (folder or f"{name}-{controller}-{seed}")
    summary = run_scenario(scenario, out)
    return summary, json.loads((out / "details.json").read_text()), out


def test_no_coordination_collides_and_both_checks_count_it(tmp_path: Path) -> None:
    summary, details, _ = run(tmp_path, "cross", "none", duration=60)
    assert len(details["sumo_collisions"]) >= 2
    assert len(details["area_overlaps"]) >= 2
    sumo = {tuple(p) for p in details["sumo_collisions"]}
    ours = {tuple(p[:2]) for p in details["area_overlaps"]}
    assert sumo & ours  # the independent check sees SUMO's collisions
    assert summary["collisions"] == len(sumo | ours)
    assert summary["messages_per_vehicle"] == 0.0 and summary["bytes_per_vehicle"] == 0.0


def test_free_flow_drives_as_none_with_sumo_collision_handling_off(tmp_path: Path) -> None:
    """The free-flow bound: the same trips as ``none`` (SUMO's ``warn`` stops nobody either),
    but SUMO runs with ``--collision.action none`` and so reports nothing; the occupancy check
    still sees every overlap."""
    none, none_details, none_out = run(tmp_path, "cross", "none", duration=60)
    free, free_details, free_out = run(tmp_path, "cross", "free-flow", duration=60)
    assert none_details["sumo_collisions"] and free_details["sumo_collisions"] == []
    assert free_details["area_overlaps"] == none_details["area_overlaps"] != []
    assert free["collisions"] == len(free_details["area_overlaps"])
    assert read_tripinfo(free_out / "tripinfo.xml") == read_tripinfo(none_out / "tripinfo.xml")
    assert free["mean_time_loss_s"] == none["mean_time_loss_s"] < 1.0


@pytest.mark.parametrize(("name", "seed"), [("cross", 1), ("cross", 2), ("cross2", 1), ("tee", 1), ("grid", 1),
                                           ("city", 1)])
def test_reservation_is_collision_free_and_everyone_finishes(tmp_path: Path, name: str, seed: int) -> None:
    summary, details, out = run(tmp_path, name, "reservation", seed=seed, duration=60)
    assert summary["collisions"] == 0
    assert details["sumo_collisions"] == [] and details["area_overlaps"] == []
    assert details["entered_without_right"] == []
    assert summary["vehicles"] > 20 and summary["unfinished"] == 0
    trips = read_tripinfo(out / "tripinfo.xml")
    assert len(trips) == summary["vehicles"] and all(t.finished for t in trips)
    assert details["decisions"] >= summary["vehicles"]  # every vehicle was granted its crossing
    assert summary["messages_per_vehicle"] >= 2.0  # at least a request and a reply each
    assert summary["mean_time_loss_s"] < 10.0


def test_same_seed_same_summary_other_seed_other_run(tmp_path: Path) -> None:
    a, _, out_a = run(tmp_path, "cross", "reservation", seed=5, duration=40, folder="a")
    b, _, out_b = run(tmp_path, "cross", "reservation", seed=5, duration=40, folder="b")
    c, _, _ = run(tmp_path, "cross", "reservation", seed=6, duration=40, folder="c")

    def stable(s: dict) -> dict:  # the real-time factor is wall-clock, everything else is not
        return {k: v for k, v in s.items() if k != "real_time_factor"}

    assert stable(a) == stable(b)
    assert (out_a / "vehicles.csv").read_text() == (out_b / "vehicles.csv").read_text()
    assert stable(a) != stable(c)


@pytest.mark.parametrize(("controller", "net"), [
    ("sumo-priority", "cross.priority.net.xml"),
    ("sumo-tls-static", "cross.tls-static.net.xml"),
    ("sumo-tls-actuated", "cross.tls-actuated.net.xml"),
])
def test_sumo_baselines_run_on_their_variant(tmp_path: Path, controller: str, net: str) -> None:
    summary, details, out = run(tmp_path, "cross", controller, duration=40)
    assert json.loads((out / "run.json").read_text())["net_file"].endswith(net)
    assert summary["collisions"] == 0 and summary["unfinished"] == 0
    assert summary["stopped_for_agreement"] == 0 and summary["messages_per_vehicle"] == 0.0


def test_cli_run_with_own_net_and_routes(tmp_path: Path, capsys) -> None:
    spec = network("tee")
    out = tmp_path / "own"
    code = main(["run", "--net", str(spec.net_file()), "--routes", str(spec.routes_file),
                 "--duration", "30", "--seed", "4", "--out", str(out), "--quiet", "--json"])
    assert code == 0
    printed = json.loads(capsys.readouterr().out)
    summary = json.loads((out / "summary.json").read_text())
    assert printed == summary and tuple(summary) == SUMMARY_KEYS
    assert summary["controller"] == "reservation" and summary["seed"] == 4
    for name in ("vehicles.csv", "tripinfo.xml", "details.json", "routes.rou.xml"):
        assert (out / name).is_file()


def test_cli_reports_bad_input_without_running(tmp_path: Path, capsys) -> None:
    assert main(["run", "no-such-scenario"]) == 2
    assert "no-such-scenario" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        main(["run", "demo", "--loss", "1.5", "--out", str(tmp_path / "x")])
    assert exit_.value.code == 2 and "--loss: must be a number in [0, 1], got 1.5" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
    with pytest.raises(SystemExit) as exit_:
        main(["compare", "demo", "--controllers", "reservation,bogus"])
    assert exit_.value.code == 2 and "unknown controller 'bogus'" in capsys.readouterr().err


def test_compare_runs_the_grid_in_processes(tmp_path: Path, capsys) -> None:
    out = tmp_path / "cmp"
    code = main(["compare", "demo", "--controllers", "none,reservation", "--seeds", "2",
                 "--loss", "0,0.5", "--duration", "20", "--jobs", "2", "--out", str(out)])
    assert code == 0
    table = capsys.readouterr().out
    assert "none" in table and "reservation" in table
    rows = list(csv.DictReader((out / "comparison.csv").open()))
    # neither controller uses the radio: one run per seed each, no loss value
    assert [(r["controller"], r["seed"], r["loss"]) for r in rows] == [
        ("none", "1", ""), ("none", "2", ""), ("reservation", "1", ""), ("reservation", "2", "")]
    assert all(r["collisions"] == "0" for r in rows if r["controller"] == "reservation")
    assert (out / "none" / "no-radio" / "seed2" / "summary.json").is_file()


def test_python_dash_m_traffic_lists_what_is_bundled() -> None:
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    done = subprocess.run([sys.executable, "-m", "traffic", "list"], cwd=root,
                          capture_output=True, text=True, check=True, timeout=60)
    for word in ("demo", "grid", "reservation", "sumo-tls-actuated", "none"):
        assert word in done.stdout


def test_progress_line_only_for_runs_longer_than_a_few_seconds() -> None:
    from traffic.run import PROGRESS_AFTER_S, _Progress

    out: list[str] = []
    progress = _Progress(load_scenario("demo"), 180.0, write=out.append)
    progress.update(10.0, 5, PROGRESS_AFTER_S / 2)
    progress.done()
    assert out == []  # a short run prints nothing
    progress.update(60.0, 12, PROGRESS_AFTER_S + 0.5)
    progress.update(61.0, 12, PROGRESS_AFTER_S + 0.7)  # less than a second later: no new line
    progress.done()
    assert len(out) == 2 and out[0].startswith("\rdemo / provide-slots / seed 1: t =")
    assert "180 s" in out[0] and out[1] == "\n"
