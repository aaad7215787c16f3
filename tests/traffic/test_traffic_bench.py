"""The saturation benchmark: its aggregation on made-up runs (figures worked out by hand) and
one short real grid through the command line; the safety benchmark on two short real runs."""

from __future__ import annotations

import json
from typing import Any

import pytest

from traffic.bench import GridResult, free_flow_excess, main, saturation_report
from traffic.compare import GridRun


def run(controller: str, loss: float | None, seed: int, *, time_loss: float | None,
        collisions: int = 0, unauthorised: int = 0, vehicles: int = 10, finished: int = 10,
        messages: int = 0, nbytes: int = 0,
        throughput: float = 100.0) -> tuple[GridRun, dict[str, Any], dict[str, Any]]:
    summary = {"vehicles": vehicles, "throughput_veh_h": throughput, "mean_time_loss_s": time_loss,
               "p95_time_loss_s": None if time_loss is None else 2 * time_loss,
               "mean_waiting_s": 0.5, "unfinished": vehicles - finished, "collisions": collisions,
               "real_time_factor": 20.0}
    details = {"finished": finished, "messages": messages, "bytes": nbytes, "wall_s": 3.0,
               "entered_without_right": [["v", "link"]] * unauthorised}
    return GridRun(controller, loss, seed), summary, details


GRIDS = [
    GridResult("cross", 2.0, [
        run("provide-slots", 0.3, 1, time_loss=4.0, collisions=0, unauthorised=1, vehicles=10,
            finished=8, messages=30, nbytes=1000, throughput=100.0),
        run("provide-slots", 0.3, 2, time_loss=7.0, collisions=1, vehicles=14, finished=12,
            messages=50, nbytes=3000, throughput=200.0),
        run("reservation", None, 1, time_loss=3.0),       # seed 1 only: its bound is seed 1's
        run("sumo-tls-static", None, 3, time_loss=9.0),   # no bound was run for seed 3
        run("free-flow", None, 1, time_loss=1.0, collisions=7),
        run("free-flow", None, 2, time_loss=2.0, collisions=5),
    ]),
    GridResult("cross", 1.0, [
        run("reservation", None, 1, time_loss=0.75),
        run("free-flow", None, 1, time_loss=0.5, collisions=3),
    ]),
]


def test_rows_carry_the_bound_of_their_own_grid_and_seeds_and_per_crossing_figures() -> None:
    report = saturation_report(GRIDS)
    rows = {(r["scale"], r["controller"]): r for r in report["rows"]}
    assert set(rows) == {(2.0, "provide-slots"), (2.0, "reservation"), (2.0, "sumo-tls-static"),
                         (1.0, "reservation")}
    slots = rows[2.0, "provide-slots"]
    assert slots["loss"] == 0.3 and slots["seeds"] == 2 and slots["vehicles"] == 24
    assert slots["mean_time_loss_s"] == 5.5 and slots["p95_time_loss_s"] == 11.0
    assert slots["served_veh_h"] == 150.0 and slots["unfinished"] == 4
    assert slots["free_flow_time_loss_s"] == 1.5 and slots["excess_time_loss_s"] == 4.0
    assert slots["bytes_per_crossing"] == 200.0      # (1000 + 3000) / (8 + 12) finished
    assert slots["messages_per_crossing"] == 4.0     # (30 + 50) / 20
    assert slots["collisions"] == 1 and slots["entered_without_right"] == 1
    assert rows[2.0, "reservation"]["free_flow_time_loss_s"] == 1.0
    assert rows[2.0, "reservation"]["excess_time_loss_s"] == 2.0
    assert rows[2.0, "sumo-tls-static"]["excess_time_loss_s"] is None
    assert rows[1.0, "reservation"]["free_flow_time_loss_s"] == 0.5
    assert rows[1.0, "reservation"]["excess_time_loss_s"] == 0.25


def test_the_bound_is_listed_apart_and_its_overlaps_are_in_no_safety_sum() -> None:
    report = saturation_report(GRIDS)
    assert not [r for r in report["rows"] if r["controller"] == "free-flow"]
    bounds = {b["scale"]: b for b in report["free_flow"]}
    assert bounds[2.0]["mean_time_loss_s"] == 1.5 and bounds[2.0]["overlaps"] == 12
    assert bounds[1.0]["overlaps"] == 3
    assert report["safety"] == {"collisions": 1, "entered_without_right": 1, "unsafe_cells": 1}


def test_excess_needs_every_seed_of_the_row() -> None:
    assert free_flow_excess({1: 3.0, 2: 5.0}, {1: 1.0, 2: 2.0, 3: 9.0}) == (1.5, 2.5)
    assert free_flow_excess({1: 3.0, 2: None}, {1: 1.0, 2: 2.0}) == (None, None)
    assert free_flow_excess({1: 3.0}, {2: 1.0}) == (None, None)


def test_a_short_real_grid_keeps_the_bound_below_every_controller(capsys, tmp_path) -> None:
    """Twice the design demand on ``cross`` for 30 s: the bound ignores conflicts (it overlaps)
    and loses less time than lights and reservations, which are safe and lose more."""
    assert main(["saturation", "--networks", "cross", "--scales", "2", "--losses", "0", "--seeds", "1",
                 "--duration", "30", "--controllers", "reservation,sumo-tls-static", "--jobs", "2",
                 "--out", str(tmp_path), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    (bound,) = report["free_flow"]
    assert bound["overlaps"] > 0 and bound["vehicles"] > 20
    assert {r["controller"]: r["loss"] for r in report["rows"]} == {"reservation": None, "sumo-tls-static": None}
    for row in report["rows"]:
        assert row["free_flow_time_loss_s"] == bound["mean_time_loss_s"]
        assert row["excess_time_loss_s"] > 0
    assert report["safety"] == {"collisions": 0, "entered_without_right": 0, "unsafe_cells": 0}
    assert (tmp_path / "cross" / "scale2" / "free-flow" / "no-radio" / "seed1" / "summary.json").is_file()


def test_the_safety_bench_sums_its_runs_details_and_prints_every_column(capsys, tmp_path) -> None:
    """A radio that hears nothing on ``cross`` for 10 s of demand, two seeds of ``provide-mutex``:
    the row's counts are the sums of the runs' own files, and the table shows each of them."""
    assert main(["safety", "--networks", "cross", "--controllers", "provide-mutex", "--loss", "1",
                 "--seeds", "2", "--duration", "10", "--jobs", "2", "--out", str(tmp_path)]) == 0
    table = capsys.readouterr().out
    assert "fell back" in table and "wall" in table
    assert main(["safety", "--networks", "cross", "--controllers", "provide-mutex", "--loss", "1",
                 "--seeds", "2", "--duration", "10", "--jobs", "2", "--out", str(tmp_path), "--json"]) == 0
    (row,) = json.loads(capsys.readouterr().out)["rows"]
    folders = [tmp_path / "cross" / "provide-mutex" / "loss1.0" / f"seed{s}" for s in (1, 2)]
    details = [json.loads((f / "details.json").read_text()) for f in folders]
    summaries = [json.loads((f / "summary.json").read_text()) for f in folders]
    assert row["seeds"] == 2 and row["vehicles"] == sum(s["vehicles"] for s in summaries) > 5
    assert row["collisions"] == row["entered_without_right"] == row["unfinished"] == 0
    assert row["yielded_to_unheard"] == sum(d["yielded_to_unheard"] for d in details) > 0
    assert row["fell_back"] == sum(d["fell_back"] for d in details)
    assert row["wall_s"] == pytest.approx(sum(d["wall_s"] for d in details) / 2, abs=0.05) and row["wall_s"] > 0
