"""``traffic.testing``: the example test of docs/traffic.md runs as written, and a failed
expectation fails a test with its name and value."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from traffic.testing import assert_expectations, check, run

DOCS = Path(__file__).resolve().parents[2] / "docs" / "traffic.md"


def docs_example() -> str:
    """The Python block of the "Python API" section of docs/traffic.md."""
    section = DOCS.read_text().split("\n## Python API\n", 1)[1].split("\n## ", 1)[0]
    (block,) = re.findall(r"```python\n(.*?)```", section, flags=re.S)
    return block


def test_the_example_in_the_docs_runs_and_passes(tmp_path: Path) -> None:
    namespace: dict = {}
    exec(compile(docs_example(), str(DOCS), "exec"), namespace)
    tests = {name: f for name, f in namespace.items() if name.startswith("test_")}
    assert len(tests) == 3
    for name, test in tests.items():
        folder = tmp_path / name
        folder.mkdir()
        test(folder)
        assert list(folder.rglob("summary.json")), f"{name} ran nothing"


@pytest.fixture(scope="module")
def demo(tmp_path_factory) -> tuple:
    folder = tmp_path_factory.mktemp("demo")
    return (run("demo", duration=20, tmp_path=folder),
            run("demo", duration=20, controller="sumo-tls-static", tmp_path=folder))


def test_a_failed_expectation_fails_naming_it_with_its_value(demo) -> None:
    slots, lights = demo
    value = slots.summary["mean_time_loss_s"]
    with pytest.raises(AssertionError) as err:
        assert_expectations(slots, {"collisions": 0, "mean_time_loss_s": {"max": value / 2},
                                    "vehicles": {"min_ratio_to": "sumo-tls-static", "ratio": 1.5}},
                            baselines={"sumo-tls-static": lights})
    assert str(err.value) == (
        "2 of 3 expectations failed:\n"
        f"  demo / provide-slots / seed 1 / loss 0.1 / mean_time_loss_s: mean_time_loss_s = {value:g}, "
        f"expected <= {value / 2:g}\n"
        f"  demo / provide-slots / seed 1 / loss 0.1 / vehicles: vehicles = {slots.summary['vehicles']}, "
        f"expected >= 1.5 x sumo-tls-static ({lights.summary['vehicles']}) = {1.5 * lights.summary['vehicles']:g}")
    verdicts = assert_expectations(slots, {"mean_time_loss_s": {"max": value}})
    assert [(v.key, v.value, v.passed) for v in verdicts] == [("mean_time_loss_s", value, True)]
    assert slots.details["decisions"] >= slots.summary["vehicles"] > 0


def test_a_ratio_needs_its_baselines_run_of_the_same_seed_and_loss(demo, tmp_path: Path) -> None:
    slots, lights = demo
    ratio = {"mean_time_loss_s": {"max_ratio_to": "sumo-tls-static", "ratio": 0.5}}
    with pytest.raises(ValueError, match=r"compares with 'sumo-tls-static': pass its run in baselines="):
        assert_expectations(slots, ratio)
    other_seed = run("demo", duration=20, seed=2, controller="sumo-tls-static", tmp_path=tmp_path)
    with pytest.raises(ValueError, match="not of the same seed, loss and duration"):
        assert_expectations(slots, ratio, baselines={"sumo-tls-static": other_seed})


def test_check_runs_every_seed_and_baseline(tmp_path: Path) -> None:
    expect = {"collisions": 0, "mean_time_loss_s": {"max_ratio_to": "sumo-tls-static", "ratio": 0.1}}
    with pytest.raises(AssertionError) as err:
        check("demo", tmp_path=tmp_path, seeds=2, duration=20, expect=expect)
    assert sorted(p.parent.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("summary.json")) == [
        "demo/provide-slots/loss0.1/seed1", "demo/provide-slots/loss0.1/seed2",
        "demo/sumo-tls-static/loss0.1/seed1", "demo/sumo-tls-static/loss0.1/seed2"]
    expected = []
    for seed in (1, 2):
        mine, lights = (json.loads((tmp_path / "demo" / c / "loss0.1" / f"seed{seed}" / "summary.json").read_text())
                        for c in ("provide-slots", "sumo-tls-static"))
        assert mine["collisions"] == 0
        limit = 0.1 * lights["mean_time_loss_s"]
        if mine["mean_time_loss_s"] > limit:
            expected.append(f"  demo / provide-slots / seed {seed} / loss 0.1 / mean_time_loss_s: mean_time_loss_s "
                            f"= {mine['mean_time_loss_s']:g}, expected <= 0.1 x sumo-tls-static "
                            f"({lights['mean_time_loss_s']:g}) = {limit:.6g}")
    assert expected, "the bound was meant to fail on some seed"
    assert str(err.value) == f"{len(expected)} of 4 expectations failed:\n" + "\n".join(expected)
    with pytest.raises(ValueError, match="no \\[expect\\] table and no expect given"):
        check("tee", tmp_path=tmp_path, duration=20)
