"""The PROViDE controllers on short SUMO runs: safe under packet loss, every vehicle finishes,
and a seed fixes the run."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest

from traffic.controllers.mutex import ProvideMutex
from traffic.controllers.slots import ProvideSlots
from traffic.run import run_scenario
from traffic.scenario import ControllerConfig, load_scenario


def run(tmp_path: Path, controller: str, *, seed: int = 1, loss: float = 0.0, duration: float = 40.0,
        name: str = "cross", params=None, folder: str | None = None, scale: float = 1.0) -> tuple[dict, dict]:
    scenario = load_scenario(name).with_overrides(controller=controller, seed=seed, loss=loss,
                                                  duration=duration)
    scenario = dataclasses.replace(scenario, demand=dataclasses.replace(scenario.demand, scale=scale))
    if params is not None:
        scenario = dataclasses.replace(scenario, controller=ControllerConfig(controller, params))
    out = tmp_path / (folder or f"{name}-{controller}-{seed}-{loss}")
    summary = run_scenario(scenario, out)
    return summary, json.loads((out / "details.json").read_text())


def assert_safe_and_complete(summary: dict, details: dict, min_vehicles: int = 15) -> None:
    assert summary["collisions"] == 0
    assert details["sumo_collisions"] == [] and details["area_overlaps"] == []
    assert details["entered_without_right"] == []        # the safety invariant held throughout
    assert summary["vehicles"] >= min_vehicles and summary["unfinished"] == 0
    assert details["decisions"] >= summary["vehicles"]   # every vehicle obtained a right to cross
    assert summary["messages_per_vehicle"] > 10.0        # they negotiated over the radio
    plans = details["alica_rules"]                       # every crossing's plan, counted when done:
    assert plans["agents"] >= summary["vehicles"]        # its transitions Approach -> Negotiate ->
    assert plans["fired"]["transition"] >= 3 * plans["agents"]   # Cross -> Left, its task
    assert plans["fired"]["allocation"] >= plans["agents"]       # allocated, its plan succeeded
    assert plans["succeeded"] == plans["agents"]         # (every vehicle finished), and the vehicles
    assert plans["forgotten"] >= summary["vehicles"] // 2  # that left were forgotten by the others


@pytest.mark.parametrize(("seed", "loss"), [(1, 0.0), (2, 0.0), (1, 0.5), (3, 0.5)])
def test_slots_are_collision_free_with_and_without_loss(tmp_path: Path, seed: int, loss: float) -> None:
    summary, details = run(tmp_path, "provide-slots", seed=seed, loss=loss)
    assert_safe_and_complete(summary, details)
    assert summary["mean_time_loss_s"] < 8.0             # half of static lights' 17.7 s
    team = details["team_changes"]                       # each vehicle met others' nodes, and
    assert team["joined"] >= 2 * summary["vehicles"]     # left them saying goodbye (most did,
    departures = sum(n for k, n in team.items() if k.startswith("left_"))   # without loss)
    assert team["left_announced"] > 0 and (loss > 0.0 or 2 * team["left_announced"] > departures)


@pytest.mark.parametrize(("variant", "seed", "loss"), [("strict", 1, 0.0), ("strict", 2, 0.5),
                                                       ("weak", 3, 0.5)])
def test_mutexes_are_collision_free_with_and_without_loss(tmp_path: Path, variant: str, seed: int,
                                                          loss: float) -> None:
    summary, details = run(tmp_path, "provide-mutex", seed=seed, loss=loss,
                           params=ProvideMutex.Params(variant=variant))
    assert_safe_and_complete(summary, details)


def test_loss_costs_messages_not_safety(tmp_path: Path) -> None:
    clean, _ = run(tmp_path, "provide-slots", seed=4, loss=0.0)
    lossy, details = run(tmp_path, "provide-slots", seed=4, loss=0.3)
    assert_safe_and_complete(lossy, details)
    assert lossy["messages_per_vehicle"] > clean["messages_per_vehicle"]   # resends


def test_queued_vehicles_join_the_team_as_those_ahead_cross(tmp_path: Path) -> None:
    """At twice the design demand queues form; with one negotiating vehicle per lane the others
    join at the head of their queue, still safely, and the zone's radio carries far less."""
    single, details = run(tmp_path, "provide-slots", scale=2.0, duration=30.0, folder="single",
                          params=ProvideSlots.Params(team_per_lane=1))
    assert_safe_and_complete(single, details, min_vehicles=25)
    queued, details = run(tmp_path, "provide-slots", scale=2.0, duration=30.0, folder="queued",
                          params=ProvideSlots.Params(team_per_lane=4))
    assert_safe_and_complete(queued, details, min_vehicles=25)
    assert single["messages_per_vehicle"] < 0.5 * queued["messages_per_vehicle"]


NETWORKS = ["cross", "cross2", "tee", "grid"]
"""Every bundled network but ``city``: one 30 s run of ``provide-slots`` there takes 36 s of wall
time (48 vehicles crossing four to seven junctions each, real-time factor 4.4), so its five runs
here would add minutes to the suite; ``traffic run city --controller provide-slots`` is its check
until the controllers are fast enough for a timed test."""


@pytest.mark.parametrize("name", NETWORKS)
@pytest.mark.parametrize("loss", [0.0, 0.5])
def test_slots_are_safe_on_every_network(tmp_path: Path, name: str, loss: float) -> None:
    """``cross2`` at seed 1 without loss collided at 20.5 s before lane changes were locked
    from commitment on (a vehicle crossed on a slot planned for the other lane's link)."""
    summary, details = run(tmp_path, "provide-slots", name=name, seed=1, loss=loss, duration=30.0)
    assert_safe_and_complete(summary, details, min_vehicles=10)


@pytest.mark.parametrize("name", NETWORKS)
def test_mutexes_are_safe_on_every_network(tmp_path: Path, name: str) -> None:
    summary, details = run(tmp_path, "provide-mutex", name=name, seed=2, loss=0.2, duration=30.0)
    assert_safe_and_complete(summary, details, min_vehicles=10)


@pytest.mark.parametrize("controller", ["provide-slots", "provide-mutex"])
def test_a_radio_that_hears_a_tenth_is_slow_never_unsafe(tmp_path: Path, controller: str) -> None:
    """At loss 0.9 vehicles hear each other now and then, too seldom to agree: slots are
    committed among the few heard, and vehicles whose mutexes cannot gather agreement seize
    them, crossing on what their sensors see; every vehicle gets through."""
    summary, details = run(tmp_path, controller, seed=1, loss=0.9, duration=30.0)
    assert summary["collisions"] == 0
    assert details["sumo_collisions"] == [] and details["area_overlaps"] == []
    assert details["entered_without_right"] == []
    assert summary["vehicles"] >= 15 and summary["unfinished"] == 0
    if controller == "provide-mutex":
        assert details["fell_back"] > 0                  # unanimity at 90 % loss does not form


@pytest.mark.parametrize("name", NETWORKS)
@pytest.mark.parametrize("controller", ["provide-slots", "provide-mutex"])
def test_a_radio_that_hears_nothing_is_slow_never_unsafe(tmp_path: Path, name: str, controller: str) -> None:
    """At loss 1 every vehicle is a team of one: it crosses on what its sensors see, by the
    fallback right of way, and every vehicle still gets through."""
    summary, details = run(tmp_path, controller, name=name, seed=1, loss=1.0, duration=30.0)
    assert summary["collisions"] == 0
    assert details["sumo_collisions"] == [] and details["area_overlaps"] == []
    assert details["entered_without_right"] == []
    assert summary["vehicles"] >= 10 and summary["unfinished"] == 0
    assert details["yielded_to_unheard"] > 0             # the sensors, not the radio, decided


def test_same_seed_same_summary_and_vehicles(tmp_path: Path) -> None:
    a, _ = run(tmp_path, "provide-slots", seed=7, loss=0.3, duration=25.0, folder="a")
    b, _ = run(tmp_path, "provide-slots", seed=7, loss=0.3, duration=25.0, folder="b")
    c, _ = run(tmp_path, "provide-slots", seed=8, loss=0.3, duration=25.0, folder="c")

    def stable(s: dict) -> dict:                          # wall-clock is the only free figure
        return {k: v for k, v in s.items() if k != "real_time_factor"}

    assert stable(a) == stable(b)
    assert stable(a) != stable(c)
    vehicles = {f: (tmp_path / f / "vehicles.csv").read_text() for f in "abc"}
    assert vehicles["a"] == vehicles["b"] != vehicles["c"]   # every vehicle's figures, messages too


def test_at_twice_the_design_demand_platoons_serve_more_than_static_lights(tmp_path: Path) -> None:
    """Over capacity (4 000 vehicles an hour on single-lane arms), queues form on every arm.
    Served by platoons, the junction carries at least what static lights do, and no vehicle
    waits longer than the lights' red phases make one wait. Taking turns vehicle by vehicle
    (``platoon = 1``) it served 2 085 vehicles an hour against the lights' 2 940 (240 s)."""
    slots, details = run(tmp_path, "provide-slots", scale=2.0, duration=150.0)
    lights, _ = run(tmp_path, "sumo-tls-static", scale=2.0, duration=150.0)
    assert_safe_and_complete(slots, details, min_vehicles=150)
    assert slots["throughput_veh_h"] >= lights["throughput_veh_h"]
    assert slots["mean_time_loss_s"] < lights["mean_time_loss_s"]
    # a vehicle's traffic does not grow with the queues: heartbeats of a fixed size (two echoes),
    # compact slots (49 kB here before either), answers that do not repeat a proposal the origin
    # holds, times in microseconds (18 kB before those; 9.9 kB when last measured)
    assert slots["bytes_per_vehicle"] < 12_000
    assert details["max_time_loss_s"] <= json.loads((tmp_path / "cross-sumo-tls-static-1-0.0" / "details.json")
                                                    .read_text())["max_time_loss_s"]
