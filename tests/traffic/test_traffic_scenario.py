"""Scenario files: bundled ones load, bad ones fail before SUMO with file, key and problem."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import networks
from traffic.controllers.registry import registry, resolve
from traffic.demand import write_routes
from traffic.scenario import ScenarioError, bundled_scenarios, load_scenario, scenario_for_files

GOOD = """
name = "t"
duration = 30
seed = 7
[network]
name = "cross"
[demand]
routes = "default"
[controller]
name = "reservation"
"""


def write(tmp_path: Path, text: str, name: str = "s.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_every_bundled_scenario_loads_and_names_a_bundled_network() -> None:
    names = bundled_scenarios()
    assert {"demo", "cross", "cross2", "tee", "grid", "city"} <= set(names)
    for name in names:
        scenario = load_scenario(name)
        assert scenario.network in networks.NETWORKS
        assert scenario.controller.name in registry().names()
        assert scenario.step_length == 0.1


def test_default_is_the_short_demo() -> None:
    demo = load_scenario(None)
    assert demo.name == "demo" and demo.duration <= 120


def test_cross_scenario_is_the_design_baseline() -> None:
    cross = load_scenario("cross")
    assert (cross.network, cross.duration, cross.demand.scale) == ("cross", 600.0, 1.0)
    flows = {f.get("id"): float(f.get("vehsPerHour")) for f in ET.parse(cross.demand.routes).iter("flow")}
    assert flows == {"ns": 600.0, "sn": 600.0, "ew": 400.0, "we": 400.0}


def test_values_and_defaults(tmp_path: Path) -> None:
    s = load_scenario(write(tmp_path, GOOD + "[radio]\nbase_loss = 0.3\n[radio.burst]\nloss_bad = 0.9\n"))
    assert (s.name, s.duration, s.seed, s.step_length, s.zone_m) == ("t", 30.0, 7, 0.1, 150.0)
    assert s.radio.base_loss == 0.3 and s.radio.range_m == 300.0 and s.radio.bit_rate_bps == 6e6
    assert s.radio.burst is not None and s.radio.burst.loss_bad == 0.9
    assert s.controller.params == resolve("reservation").Params()


@pytest.mark.parametrize(
    ("edit", "key", "problem"),
    [
        (("duration = 30", "duration = -3"), "duration", "must be a finite number > 0, got -3"),
        (("duration = 30", "duration = nan"), "duration", "must be a finite number > 0, got nan"),
        (("duration = 30", "duration = inf"), "duration", "must be a finite number > 0, got inf"),
        (("duration = 30", "duration = 30\ndrain = -inf"), "drain", "must be a finite number >= 0, got -inf"),
        (("duration = 30", "duration = 30\nstep_length = 2"), "step_length", "must be a number in (0, 1], got 2"),
        (("seed = 7", "seed = 1.5"), "seed", "must be an integer in 0..2147483647, got 1.5"),
        (("seed = 7", "seed = -1"), "seed", "must be an integer in 0..2147483647, got -1"),
        (("seed = 7", "seed = 99999999999999999"), "seed",
         "must be an integer in 0..2147483647, got 99999999999999999"),
        (("seed = 7", "seed = 2147483648"), "seed", "must be an integer in 0..2147483647, got 2147483648"),
        (('name = "cross"\n[demand]', 'name = "nowhere"\n[demand]'), "network.name", "no bundled network"),
        (('name = "reservation"', 'name = "magic"'), "controller.name", "unknown controller"),
        (("duration = 30", "duration = 30\nstep_lenght = 0.1"), "step_lenght", "unknown key"),
        (('routes = "default"', 'routes = "missing.rou.xml"'), "demand.routes", "no such file"),
        (('routes = "default"', ""), "demand", "exactly one of routes"),
        (('name = "reservation"', 'name = "reservation"\n[controller.params]\nsafety_gap_s = -1'),
         "controller.params.safety_gap_s", "must be a finite number >= 0, got -1"),
        (('name = "reservation"', 'name = "reservation"\n[controller.params]\nretry_s = nan'),
         "controller.params.retry_s", "must be a finite number, got nan"),
        (('name = "reservation"', 'name = "reservation"\n[controller.params]\nretry_s = inf'),
         "controller.params.retry_s", "must be a finite number, got inf"),
        (('name = "reservation"', 'name = "reservation"\n[controller.params]\nretry = 1'),
         "controller.params.retry", "unknown key"),
        (('name = "reservation"', 'name = "reservation"\n[controller.params]\nretry_s = "x"'),
         "controller.params.retry_s", "must be a number"),
        (('name = "reservation"', 'name = "provide-slots"\n[controller.params]\nteam_per_lane = 0'),
         "controller.params.team_per_lane", "must be >= 1"),
    ],
)
def test_errors_name_file_key_and_problem(tmp_path: Path, edit, key: str, problem: str) -> None:
    old, new = edit
    assert old in GOOD
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    err = info.value
    assert err.source == str(path) and err.key == key and problem in err.problem
    assert str(path) in str(err) and key in str(err)


@pytest.mark.parametrize(
    ("table", "key", "problem"),
    [
        ("[radio]\nbase_loss = 1.5", "radio.base_loss", "must be a number in [0, 1], got 1.5"),
        ("[radio]\nbase_loss = nan", "radio.base_loss", "must be a finite number, got nan"),
        ("[radio]\nrange_m = 0", "radio.range_m", "must be a finite number > 0, got 0.0"),
        ("[radio]\nrange_m = inf", "radio.range_m", "must be a finite number, got inf"),
        ("[radio]\nbit_rate_bps = -6e6", "radio.bit_rate_bps", "must be a finite number > 0, got -6000000.0"),
        ("[radio]\ndelay_diversity_s = -0.1", "radio.delay_diversity_s",
         "must be a finite number >= 0, got -0.1"),
        ("[radio]\nloss = 0.1", "radio.loss", "unknown key"),
        ("[radio.burst]\np_bad_to_good = 2", "radio.burst.p_bad_to_good", "must be a number in [0, 1], got 2.0"),
        ("[zone]\nlength_m = 0", "zone.length_m", "must be a finite number > 0, got 0"),
        ("[zone]\nlength_m = nan", "zone.length_m", "must be a finite number > 0, got nan"),
        ("[metrics]\nnear_miss_s = true", "metrics.near_miss_s", "must be a number"),
    ],
)
def test_radio_zone_and_metrics_are_validated(tmp_path: Path, table: str, key: str, problem: str) -> None:
    with pytest.raises(ScenarioError) as info:
        load_scenario(write(tmp_path, GOOD + table + "\n"))
    assert info.value.key == key and info.value.problem.startswith(problem)


def test_syntax_error_names_the_file(tmp_path: Path) -> None:
    path = write(tmp_path, "duration = = 3")
    with pytest.raises(ScenarioError, match=str(path)):
        load_scenario(path)


def test_unknown_name_lists_the_bundled_scenarios() -> None:
    with pytest.raises(ScenarioError, match="demo"):
        load_scenario("no-such-scenario")


def test_inline_flows_become_a_routes_file(tmp_path: Path) -> None:
    text = GOOD.replace('routes = "default"', "").replace("[demand]\n", "") + """
[[demand.flow]]
id = "ns"
route = ["N2C", "C2S"]
veh_per_hour = 300
[[demand.flow]]
route = "W2C C2E"
veh_per_hour = 200
begin = 10
end = 100
"""
    text = text.replace("[controller]", '[demand]\nscale = 2\n[controller]')
    s = load_scenario(write(tmp_path, text.replace("[demand]\nscale", "[demand]\nscale", 1)))
    assert [f.id for f in s.demand.flows] == ["ns", "f1"] and s.demand.scale == 2.0
    out = write_routes(s, s.net_path(networks.Variant.PRIORITY), tmp_path / "r.rou.xml")
    flows = {f.get("id"): f for f in ET.parse(out).iter("flow")}
    assert flows["ns"].get("end") == "30.0"  # cut to the scenario's duration
    assert flows["f1"].get("begin") == "10.0" and flows["f1"].get("end") == "30.0"


def test_a_route_over_a_missing_edge_fails_before_sumo(tmp_path: Path) -> None:
    text = GOOD.replace('routes = "default"', '[[demand.flow]]\nroute = ["N2C", "C2X"]\nveh_per_hour = 1')
    text = text.replace("[demand]\n[[demand.flow]]", "[[demand.flow]]")
    s = load_scenario(write(tmp_path, text))
    with pytest.raises(ScenarioError) as info:
        write_routes(s, s.net_path(networks.Variant.PRIORITY), tmp_path / "r.rou.xml")
    assert info.value.key == "demand.flow[0].route" and "'C2X'" in info.value.problem


def test_routes_file_is_cut_at_the_duration(tmp_path: Path) -> None:
    spec = networks.network("tee")
    s = scenario_for_files(spec.net_file(), spec.routes_file, duration=45)
    out = write_routes(s, s.net_path(networks.Variant.PRIORITY), tmp_path / "r.rou.xml")
    ends = {f.get("end") for f in ET.parse(out).iter("flow")}
    assert ends == {"45.0"}


def test_overrides_are_validated() -> None:
    cross = load_scenario("cross")
    changed = cross.with_overrides(controller="none", loss=0.25, seed=9, duration=20)
    assert (changed.controller.name, changed.radio.base_loss, changed.seed, changed.duration) == (
        "none", 0.25, 9, 20.0)
    with pytest.raises(ScenarioError, match="radio.base_loss"):
        cross.with_overrides(loss=2.0)
    with pytest.raises(ScenarioError, match="unknown controller"):
        cross.with_overrides(controller="nope")


def test_own_net_and_routes_relative_to_the_scenario_file(tmp_path: Path) -> None:
    import shutil

    spec = networks.network("tee")
    (tmp_path / "nets").mkdir()
    shutil.copy(spec.net_file(), tmp_path / "nets" / "mine.net.xml")
    shutil.copy(spec.routes_file, tmp_path / "nets" / "mine.rou.xml")
    text = GOOD.replace('name = "cross"\n[demand]', 'file = "nets/mine.net.xml"\n[demand]')
    text = text.replace('routes = "default"', 'routes = "nets/mine.rou.xml"')
    s = load_scenario(write(tmp_path, text))
    assert s.network is None and s.net_file == tmp_path / "nets" / "mine.net.xml"
    # every controller runs the user's own net as it is
    assert {s.net_path(v) for v in networks.Variant} == {tmp_path / "nets" / "mine.net.xml"}
    with pytest.raises(ScenarioError, match="needs a bundled network"):
        load_scenario(write(tmp_path, text.replace('"nets/mine.rou.xml"', '"default"')))


TEE_ROUTES = networks.network("tee").routes_file.read_text()


@pytest.mark.parametrize(
    ("edit", "key", "problem"),
    [
        (('type="car" route="r_we"', 'type="car" route="r_nope"'), "flow we",
         "route 'r_nope' is not defined in the file"),
        (('type="car" route="r_ew"', 'type="bus" route="r_ew"'), "flow ew",
         "vehicle type 'bus' is not defined in the file"),
        (('route="r_se" begin="0"', 'route="r_se" begin="soon"'), "flow se",
         "begin: must be a finite number of seconds, got 'soon'"),
        (('route="r_se" begin="0" end="3600"', 'route="r_se" begin="0" end="nan"'), "flow se",
         "end: must be a finite number of seconds, got 'nan'"),
        (('begin="0"', 'begin="100"'), "(demand)",
         "nothing departs before the end of the demand (duration = 45 s)"),
    ],
)
def test_a_routes_file_sumo_would_refuse_fails_before_sumo(tmp_path: Path, edit, key: str, problem: str) -> None:
    old, new = edit
    assert old in TEE_ROUTES
    routes = write(tmp_path, TEE_ROUTES.replace(old, new), "r.rou.xml")
    spec = networks.network("tee")
    s = scenario_for_files(spec.net_file(), routes, duration=45)
    with pytest.raises(ScenarioError) as info:
        write_routes(s, s.net_path(networks.Variant.PRIORITY), tmp_path / "out.rou.xml")
    assert (info.value.source, info.value.key, info.value.problem) == (str(routes), key, problem)


def test_sumo_default_vehicle_types_need_no_definition(tmp_path: Path) -> None:
    routes = write(tmp_path, TEE_ROUTES.replace('type="car"', 'type="DEFAULT_VEHTYPE"'), "r.rou.xml")
    spec = networks.network("tee")
    s = scenario_for_files(spec.net_file(), routes, duration=45)
    out = write_routes(s, s.net_path(networks.Variant.PRIORITY), tmp_path / "out.rou.xml")
    assert len(list(ET.parse(out).iter("flow"))) == 6


@pytest.mark.parametrize(
    ("text", "problem"),
    [
        ("", "no element found: line 1, column 0"),
        ("<routes>\n</routes>\n",
         "no vehicle, trip or flow (nor person or container) in the file: nothing would run"),
        ('<routes><vType id="car"/><route id="r" edges="W2C C2E"/></routes>',
         "no vehicle, trip or flow (nor person or container) in the file: nothing would run"),
    ],
)
def test_an_empty_demand_is_an_error(tmp_path: Path, text: str, problem: str) -> None:
    routes = write(tmp_path, text, "r.rou.xml")
    spec = networks.network("tee")
    with pytest.raises(ScenarioError) as info:
        s = scenario_for_files(spec.net_file(), routes, duration=45)
        write_routes(s, s.net_path(networks.Variant.PRIORITY), tmp_path / "out.rou.xml")
    assert str(info.value).endswith(problem) and str(routes) in str(info.value)


def test_inline_flows_that_all_begin_after_the_duration_are_an_error(tmp_path: Path) -> None:
    text = GOOD.replace('routes = "default"', '[[demand.flow]]\nroute = ["N2C", "C2S"]\nveh_per_hour = 60\n'
                        'begin = 20\nend = 30').replace("[demand]\n[[demand.flow]]", "[[demand.flow]]")
    s = load_scenario(write(tmp_path, text)).with_overrides(duration=10)
    with pytest.raises(ScenarioError) as info:
        write_routes(s, s.net_path(networks.Variant.PRIORITY), tmp_path / "r.rou.xml")
    assert info.value.key == "demand.flow" and "no flow begins before the end of the demand" in info.value.problem


def test_a_net_given_as_routes_or_routes_given_as_a_net_is_named(tmp_path: Path) -> None:
    spec = networks.network("tee")
    with pytest.raises(ScenarioError) as info:
        scenario_for_files(spec.net_file(), spec.net_file())
    assert str(info.value) == (f"{spec.net_file()}: (xml): not a routes file: its root element is <net>, "
                               "not <routes>")
    fake = tmp_path / "fake.net.xml"
    fake.write_text(TEE_ROUTES)
    with pytest.raises(ScenarioError) as info:
        scenario_for_files(fake, spec.routes_file)
    assert str(info.value) == f"{fake}: (xml): not a SUMO net: its root element is <routes>, not <net>"
