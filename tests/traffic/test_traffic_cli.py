"""Bad input to the traffic commands: one line naming the option, file or value, a non-zero exit,
and no simulation started (libsumo.start is made to fail loudly here)."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import pytest

import networks
import traffic.bench
import traffic.cli
import traffic.session
from traffic.options import ListOption, NumberOption
from traffic.scenario import SEED_MAX

GOOD = """
name = "t"
duration = 30
seed = 7
[network]
name = "cross"
[demand]
routes = "default"
[controller]
name = "none"
"""


@pytest.fixture(autouse=True)
def no_sumo(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("SUMO was started on bad input")

    monkeypatch.setattr(traffic.session.libsumo, "start", refuse)


def refused(capsys, argv: list[str], status: int = 2) -> str:
    """The one line on stderr of a command that must refuse ``argv``."""
    try:
        code = traffic.cli.main(argv)
    except SystemExit as exit_:  # argparse's own way out
        code = exit_.code
    captured = capsys.readouterr()
    assert code == status
    assert captured.out == "" and captured.err.endswith("\n")
    lines = captured.err.splitlines()
    assert len(lines) == 1, captured.err
    return lines[0]


@pytest.mark.parametrize(
    ("argv", "line"),
    [
        (["run", "cross", "--seed", "1099511627776"],
         "traffic run: --seed: must be an integer in 0..2147483647, got 1099511627776"),
        (["run", "cross", "--seed", "-1"], "traffic run: --seed: must be an integer in 0..2147483647, got -1"),
        (["run", "cross", "--seed", "2147483648"],
         "traffic run: --seed: must be an integer in 0..2147483647, got 2147483648"),
        (["run", "cross", "--seed", "1.5"], "traffic run: --seed: must be an integer in 0..2147483647, got '1.5'"),
        (["run", "cross", "--duration", "nan"], "traffic run: --duration: must be a finite number > 0, got nan"),
        (["run", "cross", "--duration", "inf"], "traffic run: --duration: must be a finite number > 0, got inf"),
        (["run", "cross", "--duration", "0"], "traffic run: --duration: must be a finite number > 0, got 0.0"),
        (["run", "cross", "--loss", "nan"], "traffic run: --loss: must be a number in [0, 1], got nan"),
        (["run", "cross", "--controller", "magic"],
         "traffic run: --controller: unknown controller 'magic'; registered: free-flow, none, provide-mutex, "
         "provide-slots, reservation, sumo-priority, sumo-tls-actuated, sumo-tls-static (or give module:Class)"),
        (["compare", "cross", "--controllers", ""],
         "traffic compare: --controllers: names nothing; give at least one value"),
        (["compare", "cross", "--controllers", "none,reservation,none"],
         "traffic compare: --controllers: names 'none' twice"),
        (["compare", "cross", "--controllers", "none,,reservation"],
         "traffic compare: --controllers: has an empty item: 'none,,reservation'"),
        (["compare", "cross", "--controllers", "none", "--loss", "0,0.0"], "traffic compare: --loss: names '0.0' twice"),
        (["compare", "cross", "--controllers", "none", "--loss", ""],
         "traffic compare: --loss: names nothing; give at least one value"),
        (["compare", "cross", "--controllers", "none", "--loss", "0,1.5"],
         "traffic compare: --loss: must be a number in [0, 1], got 1.5"),
        (["compare", "cross", "--controllers", "none", "--seeds", "0"],
         "traffic compare: --seeds: must be an integer >= 1, got 0"),
        (["compare", "cross", "--controllers", "none", "--jobs", "-2"],
         "traffic compare: --jobs: must be an integer >= 1, got -2"),
        (["compare", "cross", "--controllers", "none", "--duration=-inf"],
         "traffic compare: --duration: must be a finite number > 0, got -inf"),
    ],
)
def test_bad_options_are_one_line_naming_the_option(capsys, tmp_path: Path, argv, line) -> None:
    out = tmp_path / "out"
    assert refused(capsys, [*argv, "--out", str(out)]) == line
    assert not out.exists()


def scenario_file(tmp_path: Path, old: str, new: str) -> Path:
    assert old in GOOD
    path = tmp_path / "my.toml"
    path.write_text(GOOD.replace(old, new))
    return path


@pytest.mark.parametrize(
    ("old", "new", "problem"),
    [
        ("seed = 7", "seed = 99999999999999999", "seed: must be an integer in 0..2147483647, got 99999999999999999"),
        ("seed = 7", "seed = -1", "seed: must be an integer in 0..2147483647, got -1"),
        ("duration = 30", "duration = nan", "duration: must be a finite number > 0, got nan"),
        ("duration = 30", "duration = inf", "duration: must be a finite number > 0, got inf"),
    ],
)
def test_the_scenario_file_and_the_command_line_share_one_rule(capsys, tmp_path: Path, old, new, problem) -> None:
    path = scenario_file(tmp_path, old, new)
    for command in (["run", str(path)], ["compare", str(path), "--controllers", "none"]):
        assert refused(capsys, [*command, "--out", str(tmp_path / "out")]) == f"traffic: {path}: {problem}"
    assert not (tmp_path / "out").exists()


def test_seeds_of_a_compare_must_stay_in_sumos_range(capsys, tmp_path: Path) -> None:
    path = scenario_file(tmp_path, "seed = 7", f"seed = {SEED_MAX - 1}")
    assert refused(capsys, ["compare", str(path), "--controllers", "none", "--seeds", "3"]) == (
        f"traffic: command line: --seeds: 3 seeds from the scenario's seed {SEED_MAX - 1} go past "
        f"{SEED_MAX}, the largest seed SUMO takes")


def test_bad_demand_files_are_one_line_naming_the_file(capsys, tmp_path: Path) -> None:
    spec = networks.network("tee")
    net, routes = spec.net_file(), spec.routes_file
    undefined = tmp_path / "undefined.rou.xml"
    undefined.write_text(routes.read_text().replace('route="r_we"', 'route="r_nope"'))
    empty = tmp_path / "empty.rou.xml"
    empty.write_text("<routes>\n</routes>\n")
    out = tmp_path / "out"
    for given, line in [
        (undefined, f"traffic: {undefined}: flow we: route 'r_nope' is not defined in the file"),
        (empty, f"traffic: {empty}: (demand): no vehicle, trip or flow (nor person or container) in the "
                "file: nothing would run"),
        (net, f"traffic: {net}: (xml): not a routes file: its root element is <net>, not <routes>"),
    ]:
        argv = ["run", "--net", str(net), "--routes", str(given), "--duration", "30", "--out", str(out)]
        assert refused(capsys, argv) == line
        assert not out.exists() and list(tmp_path.glob(".out.*")) == []


def subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    (action,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(action.choices)


def options(parser: argparse.ArgumentParser) -> list[argparse.Action]:
    return [a for sub in subparsers(parser).values() for a in sub._actions if a.option_strings]


COMMANDS = {"traffic": traffic.cli._parser(), "traffic.bench": traffic.bench._parser()}


@pytest.mark.parametrize("command", COMMANDS)
def test_every_numeric_option_has_a_rule(command: str) -> None:
    """No option is read by a bare int or float (which take -1, nan, inf and any size)."""
    typed = [a for a in options(COMMANDS[command]) if a.type is not None]
    assert not [a.dest for a in typed if a.type in (int, float)]
    numeric = [a for a in typed if isinstance(a.type, NumberOption | ListOption)]
    assert len(numeric) >= 5
    for action in numeric:
        number = action.type if isinstance(action.type, NumberOption) else action.type.item
        if not isinstance(number, NumberOption):
            continue  # a list of names (--controllers)
        rule = number.rule
        bad = ["nan", "inf", "-inf", "x", "", str(rule.low if rule.low_open else rule.low - 1)]
        if rule.high is not None:
            bad.append(str(rule.high + 1))
        if rule.kind is int:
            bad += ["1.5", "1e3"]
        for text in bad:
            with pytest.raises(argparse.ArgumentTypeError, match=r"^must be .*, got "):
                number(text)
            if number is not action.type and text:  # a list refuses what its items refuse
                with pytest.raises(argparse.ArgumentTypeError, match=r"^must be .*, got "):
                    action.type(f"{rule.low + 1},{text}")
        edges = [rule.high] if rule.high is not None else []
        if not rule.low_open:
            edges.append(rule.low)
        for value in edges:
            parsed = action.type(str(value))
            assert (parsed[0] if isinstance(parsed, list) else parsed) == value
            assert not (isinstance(parsed, float) and math.isnan(parsed))
