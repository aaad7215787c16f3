"""Expectations: ``[expect]`` parsed and refused before SUMO starts, judged per run (bounds and
ratios to a baseline), ``traffic check``'s lines, exit status and JUnit report."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import traffic.cli
import traffic.session
from traffic.check import judge_grid, write_junit
from traffic.compare import GridRun
from traffic.provenance import run_key
from traffic.scenario import Expectation, RatioBound, ScenarioError, load_scenario

GOOD = """
name = "t"
duration = 30
seed = 7
[network]
name = "cross"
[demand]
routes = "default"
[controller]
name = "provide-slots"
"""


def scenario_with(tmp_path: Path, expect: str, name: str = "s.toml") -> Path:
    path = tmp_path / name
    path.write_text(GOOD + "[expect]\n" + expect + "\n")
    return path


def test_every_form_of_expectation_is_read(tmp_path: Path) -> None:
    s = load_scenario(scenario_with(tmp_path, """
collisions = 0
throughput_veh_h = { min = 1800 }
mean_waiting_s = { min = 0.5, max = 5 }
mean_time_loss_s = { max_ratio_to = "sumo-tls-actuated", ratio = 0.5 }
vehicles = { min_ratio_to = "reservation", ratio = 1, max = 200 }
"""))
    assert s.expect == (
        Expectation("collisions", equal=0.0),
        Expectation("throughput_veh_h", min=1800.0),
        Expectation("mean_waiting_s", min=0.5, max=5.0),
        Expectation("mean_time_loss_s", relative=RatioBound("sumo-tls-actuated", 0.5, upper=True)),
        Expectation("vehicles", max=200.0, relative=RatioBound("reservation", 1.0, upper=False)),
    )
    assert load_scenario(scenario_with(tmp_path, "", name="none.toml")).expect == ()


def test_expectations_do_not_change_what_a_run_is(tmp_path: Path) -> None:
    """Changing an expectation judges the same runs again: it does not rerun them."""
    plain = tmp_path / "plain.toml"
    plain.write_text(GOOD)
    assert run_key(load_scenario(plain)) == run_key(load_scenario(scenario_with(tmp_path, "collisions = 0")))


@pytest.mark.parametrize(
    ("expect", "key", "problem"),
    [
        ("colisions = 0", "expect.colisions", "unknown key; expected one of "),
        ("seed = 7", "expect.seed", "unknown key; expected one of "),
        ('collisions = "none"', "expect.collisions",
         "must be a finite number (the value it must equal) or a table of bounds (max, max_ratio_to, "
         "min, min_ratio_to, ratio), got 'none'"),
        ("collisions = false", "expect.collisions", "must be a finite number"),
        ("collisions = [0]", "expect.collisions", "must be a finite number"),
        ("collisions = nan", "expect.collisions", "must be a finite number"),
        ("mean_time_loss_s = { below = 5 }", "expect.mean_time_loss_s.below",
         "unknown key; expected one of max, max_ratio_to, min, min_ratio_to, ratio"),
        ('mean_time_loss_s = { max = "5" }', "expect.mean_time_loss_s.max", "must be a finite number, got '5'"),
        ("mean_time_loss_s = { min = inf }", "expect.mean_time_loss_s.min", "must be a finite number, got inf"),
        ("mean_time_loss_s = { min = 5, max = 3 }", "expect.mean_time_loss_s",
         "min (5) is above max (3): no value passes"),
        ("mean_time_loss_s = {}", "expect.mean_time_loss_s",
         "states no bound; give min, max, max_ratio_to or min_ratio_to"),
        ('mean_time_loss_s = { max_ratio_to = "magic", ratio = 0.5 }', "expect.mean_time_loss_s.max_ratio_to",
         "unknown controller 'magic'; registered: "),
        ("mean_time_loss_s = { max_ratio_to = 3, ratio = 0.5 }", "expect.mean_time_loss_s.max_ratio_to",
         "must be a controller name, got 3"),
        ('mean_time_loss_s = { max_ratio_to = "reservation" }', "expect.mean_time_loss_s.ratio",
         "missing: max_ratio_to needs a ratio"),
        ("mean_time_loss_s = { ratio = 0.5 }", "expect.mean_time_loss_s.ratio",
         "needs max_ratio_to or min_ratio_to"),
        ('mean_time_loss_s = { min_ratio_to = "reservation", ratio = 0 }', "expect.mean_time_loss_s.ratio",
         "must be a finite number > 0, got 0"),
        ('mean_time_loss_s = { min_ratio_to = "reservation", max_ratio_to = "none", ratio = 1 }',
         "expect.mean_time_loss_s", "give one of max_ratio_to or min_ratio_to"),
    ],
)
def test_bad_expectations_name_the_key_and_the_problem(tmp_path: Path, expect: str, key: str,
                                                       problem: str) -> None:
    path = scenario_with(tmp_path, expect)
    with pytest.raises(ScenarioError) as err:
        load_scenario(path)
    assert (err.value.source, err.value.key) == (str(path), key)
    assert err.value.problem.startswith(problem), err.value.problem


@pytest.fixture
def no_sumo(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("SUMO was started on bad input")

    monkeypatch.setattr(traffic.session.libsumo, "start", refuse)


def test_traffic_check_refuses_bad_input_before_anything_runs(no_sumo, tmp_path: Path, capsys) -> None:
    good = scenario_with(tmp_path, "collisions = 0", name="good.toml")
    bad = scenario_with(tmp_path, "mean_time_loss_s = { max = 5, min = 6 }", name="bad.toml")
    plain = tmp_path / "plain.toml"
    plain.write_text(GOOD)
    out = tmp_path / "out"
    for argv, line in [
        ([str(good), str(bad)], f"traffic: {bad}: expect.mean_time_loss_s: min (6) is above max (5): no value passes"),
        ([str(good), str(plain)], f"traffic: {plain}: expect: missing: the scenario states nothing to check"),
        ([str(good), str(good)], f"traffic: {good}: name: 't' is checked twice (one folder per scenario name)"),
        ([str(good), "--seeds", "0"], "traffic check: --seeds: must be an integer >= 1, got 0"),
        ([str(good), "--controller", "magic"], "traffic check: --controller: unknown controller 'magic'; registered: "),
    ]:
        try:
            code = traffic.cli.main(["check", *argv, "--out", str(out), "--junit-xml", str(tmp_path / "r.xml")])
        except SystemExit as exit_:
            code = exit_.code
        captured = capsys.readouterr()
        assert code == 2 and captured.out == ""
        assert captured.err.splitlines()[0].startswith(line) and len(captured.err.splitlines()) == 1
    assert not out.exists() and not (tmp_path / "r.xml").exists()


def summary(controller: str, loss: float | None, seed: int, **values) -> dict:
    return {"controller": controller, "loss": loss, "seed": seed, "collisions": 0,
            "mean_time_loss_s": 2.0, "unfinished": 0} | values


def test_bounds_are_judged_on_every_run_and_ratios_on_the_same_seed_and_loss(tmp_path: Path) -> None:
    s = load_scenario(scenario_with(tmp_path, """
collisions = 0
mean_time_loss_s = { max = 3.0, max_ratio_to = "sumo-tls-actuated", ratio = 0.5 }
"""))
    results = [
        (GridRun("provide-slots", 0.0, 7), summary("provide-slots", 0.0, 7)),
        (GridRun("provide-slots", 0.0, 8), summary("provide-slots", 0.0, 8, collisions=1, mean_time_loss_s=2.5)),
        (GridRun("provide-slots", 0.3, 7), summary("provide-slots", 0.3, 7, mean_time_loss_s=None)),
        # seed 8 at loss 0.3 failed: no summary
        (GridRun("sumo-tls-actuated", None, 7), summary("sumo-tls-actuated", None, 7, mean_time_loss_s=4.2)),
        (GridRun("sumo-tls-actuated", None, 8), summary("sumo-tls-actuated", None, 8, mean_time_loss_s=8.0)),
    ]
    verdicts = judge_grid(s, results, [0.0, 0.3], [7, 8])
    got = [(v.seed, v.loss, v.key, v.passed, v.message) for v in verdicts]
    assert got == [
        (7, 0.0, "collisions", True, "collisions = 0, expected == 0"),
        (7, 0.0, "mean_time_loss_s", True, "mean_time_loss_s = 2, expected <= 3 and <= 0.5 x sumo-tls-actuated "
                                           "(4.2) = 2.1"),
        (8, 0.0, "collisions", False, "collisions = 1, expected == 0"),
        (8, 0.0, "mean_time_loss_s", True, "mean_time_loss_s = 2.5, expected <= 3 and <= 0.5 x sumo-tls-actuated "
                                           "(8) = 4"),
        (7, 0.3, "collisions", True, "collisions = 0, expected == 0"),
        (7, 0.3, "mean_time_loss_s", False, "mean_time_loss_s has no value, expected <= 3 and <= 0.5 x "
                                            "sumo-tls-actuated (4.2) = 2.1"),
        (8, 0.3, "collisions", False, "the run failed, expected == 0"),
        (8, 0.3, "mean_time_loss_s", False, "the run failed, expected <= 3 and <= 0.5 x sumo-tls-actuated (8) = 4"),
    ]
    # the ratio fails alone when the baseline is better, and when its run failed
    worse = [(GridRun("sumo-tls-actuated", None, 7), summary("sumo-tls-actuated", None, 7, mean_time_loss_s=3.9))]
    (_, ratio) = judge_grid(s, results[:1] + worse, [0.0], [7])
    assert not ratio.passed and ratio.message.endswith("(3.9) = 1.95")
    (_, ratio) = judge_grid(s, results[:1], [0.0], [7])
    assert not ratio.passed and ratio.message == ("mean_time_loss_s = 2, expected <= 3 and <= 0.5 x "
                                                  "sumo-tls-actuated (its run failed)")
    no_value = [(GridRun("sumo-tls-actuated", None, 7), summary("sumo-tls-actuated", None, 7, mean_time_loss_s=None))]
    (_, ratio) = judge_grid(s, results[:1] + no_value, [0.0], [7])
    assert not ratio.passed and ratio.bound == "<= 3 and <= 0.5 x sumo-tls-actuated (it has no mean_time_loss_s)"


def test_a_controller_without_radio_is_compared_at_every_loss_of_a_baseline_with_radio(tmp_path: Path) -> None:
    path = tmp_path / "r.toml"
    path.write_text(GOOD.replace('"provide-slots"', '"reservation"')
                    + '[expect]\nmean_time_loss_s = { min_ratio_to = "provide-slots", ratio = 1.5 }\n')
    s = load_scenario(path)
    results = [
        (GridRun("reservation", None, 7), summary("reservation", None, 7, mean_time_loss_s=3.0)),
        (GridRun("provide-slots", 0.0, 7), summary("provide-slots", 0.0, 7, mean_time_loss_s=1.0)),
        (GridRun("provide-slots", 0.5, 7), summary("provide-slots", 0.5, 7, mean_time_loss_s=2.5)),
    ]
    verdicts = judge_grid(s, results, [0.0, 0.5], [7])
    assert [(v.controller, v.loss, v.passed, v.bound) for v in verdicts] == [
        ("reservation", 0.0, True, ">= 1.5 x provide-slots (1) = 1.5"),
        ("reservation", 0.5, False, ">= 1.5 x provide-slots (2.5) = 3.75"),
    ]


def test_junit_report_has_a_case_per_run_and_expectation(tmp_path: Path) -> None:
    s = load_scenario(scenario_with(tmp_path, "collisions = 0\nunfinished = { max = 0 }"))
    results = [(GridRun("provide-slots", 0.0, 7), summary("provide-slots", 0.0, 7, unfinished=2))]
    verdicts = judge_grid(s, results, [0.0], [7, 8])
    write_junit(tmp_path / "r.xml", verdicts)
    root = ET.parse(tmp_path / "r.xml").getroot()
    assert (root.tag, root.get("tests"), root.get("failures")) == ("testsuites", "4", "3")
    (suite,) = root
    assert (suite.get("name"), suite.get("tests"), suite.get("failures")) == ("t", "4", "3")
    cases = {c.get("name"): c.find("failure") for c in suite.iter("testcase")}
    assert list(cases) == [f"provide-slots / seed {seed} / loss 0 / {key}"
                           for seed in (7, 8) for key in ("collisions", "unfinished")]
    assert cases["provide-slots / seed 7 / loss 0 / collisions"] is None
    assert cases["provide-slots / seed 7 / loss 0 / unfinished"].get("message") == "unfinished = 2, expected <= 0"
    assert cases["provide-slots / seed 8 / loss 0 / collisions"].get("message") == "the run failed, expected == 0"


def read_summary(folder: Path) -> dict:
    return json.loads((folder / "summary.json").read_text())


def test_traffic_check_passes_and_fails_on_bundled_scenarios(tmp_path: Path, capsys) -> None:
    """Short runs of ``demo`` (20 s of demand): its own [expect] holds; a stricter copy fails,
    naming each failed expectation with the value its run wrote; the report says the same."""
    out, report = tmp_path / "runs", tmp_path / "report.xml"
    demo = load_scenario("demo")
    assert {e.key for e in demo.expect} >= {"collisions", "unfinished"}
    code = traffic.cli.main(["check", "demo", "--duration", "20", "--jobs", "2", "--out", str(out),
                             "--junit-xml", str(report)])
    lines = capsys.readouterr().out.splitlines()
    assert code == 0
    assert len(lines) == len(demo.expect) + 1
    assert all(line.startswith("pass  demo / provide-slots / seed 1 / loss 0.1 / ") for line in lines[:-1])
    assert lines[-1] == f"check: {len(demo.expect)} of {len(demo.expect)} expectations passed; report: {report}"
    root = ET.parse(report).getroot()
    assert (root.get("tests"), root.get("failures")) == (str(len(demo.expect)), "0")
    assert not list(root.iter("failure"))

    strict = tmp_path / "strict.toml"
    strict.write_text(Path(demo.source).read_text().split("\n[expect]\n")[0].replace(
        'name = "demo"', 'name = "strict"') + """
[expect]
collisions = 0
mean_time_loss_s = { max = 0.5 }
p95_time_loss_s = { max_ratio_to = "sumo-tls-actuated", ratio = 0.05 }
""")
    code = traffic.cli.main(["check", "demo", str(strict), "--duration", "20", "--jobs", "2", "--out", str(out),
                             "--junit-xml", str(report)])
    lines = capsys.readouterr().out.splitlines()
    assert code == 1
    mine = read_summary(out / "strict" / "provide-slots" / "loss0.1" / "seed1")
    lights = read_summary(out / "strict" / "sumo-tls-actuated" / "no-radio" / "seed1")
    assert mine["mean_time_loss_s"] > 0.5 and mine["p95_time_loss_s"] > 0.05 * lights["p95_time_loss_s"]
    failed = [line for line in lines if line.startswith("FAIL")]
    assert failed == [
        f"FAIL  strict / provide-slots / seed 1 / loss 0.1 / mean_time_loss_s: mean_time_loss_s = "
        f"{mine['mean_time_loss_s']:g}, expected <= 0.5",
        f"FAIL  strict / provide-slots / seed 1 / loss 0.1 / p95_time_loss_s: p95_time_loss_s = "
        f"{mine['p95_time_loss_s']:g}, expected <= 0.05 x sumo-tls-actuated ({lights['p95_time_loss_s']:g}) = "
        f"{0.05 * lights['p95_time_loss_s']:.6g}",
    ]
    total = len(demo.expect) + 3
    assert lines[-1] == f"check: {total - 2} of {total} expectations passed, 2 failed; report: {report}"
    root = ET.parse(report).getroot()
    assert (root.get("tests"), root.get("failures")) == (str(total), "2")
    suites = {suite.get("name"): suite for suite in root}
    assert [(name, s.get("tests"), s.get("failures")) for name, s in suites.items()] == [
        ("demo", str(len(demo.expect)), "0"), ("strict", "3", "2")]
    messages = {case.get("name"): case.find("failure").get("message")
                for case in suites["strict"] if case.find("failure") is not None}
    assert messages == {
        "provide-slots / seed 1 / loss 0.1 / mean_time_loss_s": failed[0].split(": ", 1)[1],
        "provide-slots / seed 1 / loss 0.1 / p95_time_loss_s": failed[1].split(": ", 1)[1],
    }

    # --controller checks another controller against the same table: actuated lights are no
    # better than half of themselves
    code = traffic.cli.main(["check", "demo", "--controller", "sumo-tls-actuated", "--duration", "20",
                             "--out", str(out)])
    lines = capsys.readouterr().out.splitlines()
    assert code == (1 if any(e.relative for e in demo.expect) else 0)
    assert all(" / sumo-tls-actuated / seed 1 / loss - / " in line for line in lines[:-1])


def test_a_run_that_fails_fails_its_expectations(tmp_path: Path, capfd) -> None:
    """A run whose worker stops on an error (a sensor range too short for the net, found only when
    the run builds its geometry) fails every expectation it had to meet, and is named."""
    path = tmp_path / "blind.toml"
    path.write_text(GOOD.replace('name = "t"', 'name = "blind"') + "[perception]\nrange_m = 50\n"
                    + "[expect]\ncollisions = 0\n")
    out, report = tmp_path / "runs", tmp_path / "r.xml"
    code = traffic.cli.main(["check", str(path), "--out", str(out), "--junit-xml", str(report)])
    captured = capfd.readouterr()  # the worker's stderr too
    assert code == 1
    assert captured.out.splitlines() == [
        "FAIL  blind / provide-slots / seed 7 / loss 0 / collisions: the run failed, expected == 0",
        f"check: 0 of 1 expectations passed, 1 failed; report: {report}"]
    assert "perception.range_m: must be at least" in captured.err
    assert (f"traffic: blind: the run {out / 'blind' / 'provide-slots' / 'loss0.0' / 'seed7'} failed "
            "(exit status 2)") in captured.err.splitlines()
    (case,) = ET.parse(report).getroot().iter("testcase")
    assert case.find("failure").get("message") == "the run failed, expected == 0"
