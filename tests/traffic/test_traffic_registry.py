"""Controllers of one's own: a class in the user's package named ``module:Class``, or a name a
distribution registers in the ``witsch.controllers`` entry-point group; every name that does not
resolve to a Controller is refused in one line before SUMO starts."""

from __future__ import annotations

import csv
import json
import sys
import tomllib
from pathlib import Path

import pytest

import traffic.controllers.registry as registry_module
import traffic.session
from traffic.cli import main
from traffic.controllers.registry import GROUP, SOURCE_PYPROJECT, UnknownController, registry, resolve
from traffic.controllers.reservation import Reservation
from traffic.controllers.sumo import SumoPriority
from traffic.provenance import controller_code, provenance, run_key
from traffic.scenario import load_scenario

CROSSING = '''
"""A user's controller: SUMO's right of way, every vehicle's zone entry recorded as a decision."""
from dataclasses import dataclass
from traffic.controllers.base import Controller

class Counting(Controller):
    """Counts zone entries as decisions (a user's controller)."""

    @dataclass(frozen=True)
    class Params:
        latency_s: float = 0.5

        def problems(self):
            return {} if self.latency_s >= 0 else {"latency_s": "must be >= 0"}

    def on_zone_enter(self, time, approach):
        self.context.recorder.decision(approach.vehicle, self.params.latency_s)

class NotAController:
    pass

def function():
    pass
'''

BUNDLED = ["free-flow", "none", "provide-mutex", "provide-slots", "reservation", "sumo-priority",
           "sumo-tls-actuated", "sumo-tls-static"]

SCENARIO = """
name = "mine"
duration = 20
drain = 60
seed = 3
[network]
name = "cross"
[demand]
routes = "default"
[controller]
name = "{name}"
"""


@pytest.fixture
def user_code(tmp_path: Path, monkeypatch) -> Path:
    """A package ``mypkg`` of the user's on sys.path, and a fresh registry (before and after)."""
    root = tmp_path / "code"
    (root / "mypkg").mkdir(parents=True)
    (root / "mypkg" / "__init__.py").write_text("")
    (root / "mypkg" / "crossing.py").write_text(CROSSING)
    (root / "mypkg" / "broken.py").write_text("raise RuntimeError('boom')\n")
    monkeypatch.syspath_prepend(str(root))
    registry.cache_clear()
    yield root
    for name in [m for m in sys.modules if m == "mypkg" or m.startswith("mypkg.")]:
        del sys.modules[name]
    registry.cache_clear()


def distribution(folder: Path, name: str, entries: dict[str, str]) -> Path:
    """An installed distribution as importlib.metadata finds one: a ``*.dist-info`` folder."""
    info = folder / f"{name.replace('-', '_')}-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 1.0\n")
    lines = [f"[{GROUP}]", *(f"{k} = {v}" for k, v in entries.items())]
    (info / "entry_points.txt").write_text("\n".join(lines) + "\n")
    return folder


@pytest.fixture
def installed(tmp_path: Path, monkeypatch, user_code: Path):
    """Install distributions (a site folder on sys.path); the registry is read afresh."""

    def install(name: str, entries: dict[str, str]) -> None:
        site = distribution(tmp_path / f"site-{name}", name, entries)
        monkeypatch.syspath_prepend(str(site))
        registry.cache_clear()

    return install


def no_sumo(monkeypatch) -> None:
    def refuse(*args, **kwargs):
        raise AssertionError("SUMO was started on bad input")

    monkeypatch.setattr(traffic.session.libsumo, "start", refuse)


def refused(capsys, argv: list[str]) -> str:
    """The one line on stderr, exit status 2, of a command that must refuse ``argv``."""
    try:
        code = main(argv)
    except SystemExit as exit_:  # argparse's own way out
        code = exit_.code
    captured = capsys.readouterr()
    assert code == 2 and captured.out == ""
    lines = captured.err.splitlines()
    assert len(lines) == 1, captured.err
    return lines[0]


# resolving -------------------------------------------------------------------------------------


def test_the_bundled_controllers_come_from_the_source_trees_pyproject() -> None:
    """Run from this tree, its pyproject.toml stands for the distribution whatever the venv's
    metadata says (here: an editable install of another tree, made before the entry points)."""
    names = registry()
    assert names.names() == BUNDLED
    declared = tomllib.loads(SOURCE_PYPROJECT.read_text())["project"]["entry-points"][GROUP]
    for name in BUNDLED:
        reg = names.registration(name)
        assert (reg.value, reg.origin) == (declared[name], "witsch-decisions (source tree)")
    assert resolve("reservation") is Reservation and resolve("sumo-priority") is SumoPriority


def test_stale_metadata_of_this_distribution_gives_way_to_the_source_tree(installed) -> None:
    installed("witsch-decisions", {"reservation": "traffic.controllers.sumo:SumoPriority"})
    assert resolve("reservation") is Reservation
    assert registry().names() == BUNDLED


def test_installed_the_bundled_controllers_come_from_the_metadata(installed, monkeypatch, tmp_path) -> None:
    """A wheel install: no pyproject.toml beside the package, the entry points setuptools wrote
    from it in the metadata."""
    declared = tomllib.loads(SOURCE_PYPROJECT.read_text())["project"]["entry-points"][GROUP]
    installed("witsch-decisions", declared)
    monkeypatch.setattr(registry_module, "SOURCE_PYPROJECT", tmp_path / "absent" / "pyproject.toml")
    registry.cache_clear()
    names = registry()
    assert names.names() == BUNDLED
    assert names.registration("reservation").origin == "witsch-decisions"
    assert resolve("reservation") is Reservation


def test_module_class_and_entry_point_resolve_to_the_users_class(installed) -> None:
    installed("mypkg-dist", {"counting": "mypkg.crossing:Counting"})
    cls = resolve("mypkg.crossing:Counting")
    assert cls.__name__ == "Counting" and cls.__module__ == "mypkg.crossing"
    assert resolve("counting") is cls
    assert registry().names() == sorted([*BUNDLED, "counting"])


# the command line and scenario files ------------------------------------------------------------


@pytest.mark.parametrize(
    ("name", "problem"),
    [
        ("nosuch.mod:Thing", "controller 'nosuch.mod:Thing': cannot import module 'nosuch.mod': No module "
                             "named 'nosuch' (is it installed, or its folder on PYTHONPATH?)"),
        ("mypkg.crossing:Missing", "controller 'mypkg.crossing:Missing': module 'mypkg.crossing' has no "
                                   "attribute 'Missing'"),
        ("mypkg.crossing:NotAController", "controller 'mypkg.crossing:NotAController': is a class that does "
                                          "not subclass traffic.controllers.base.Controller"),
        ("mypkg.crossing:function", "controller 'mypkg.crossing:function': is a function, not a subclass of "
                                    "traffic.controllers.base.Controller"),
        ("traffic.controllers.base:Controller", "controller 'traffic.controllers.base:Controller': is "
                                                "traffic.controllers.base.Controller itself; name a subclass of it"),
        ("mypkg.broken:Thing", "controller 'mypkg.broken:Thing': importing module 'mypkg.broken' failed: "
                               "RuntimeError: boom"),
        ("mypkg.crossing:", "controller 'mypkg.crossing:': expected module:Class, e.g. mypkg.crossing:MyController"),
        ("magic", "unknown controller 'magic'; registered: " + ", ".join(BUNDLED) + " (or give module:Class)"),
    ],
)
def test_bad_names_are_refused_before_sumo_naming_where_and_what(
    capsys, monkeypatch, tmp_path: Path, user_code: Path, name: str, problem: str
) -> None:
    no_sumo(monkeypatch)
    out = tmp_path / "out"
    assert refused(capsys, ["run", "cross", "--controller", name, "--out", str(out)]) == \
        f"traffic run: --controller: {problem}"
    assert refused(capsys, ["compare", "cross", "--controllers", f"none,{name}", "--out", str(out)]) == \
        f"traffic compare: --controllers: {problem}"
    path = tmp_path / "mine.toml"
    path.write_text(SCENARIO.format(name=name))
    assert refused(capsys, ["run", str(path), "--out", str(out)]) == \
        f"traffic: {path}: controller.name: {problem}"
    assert not out.exists()


def test_a_name_two_distributions_register_is_refused_naming_both(capsys, monkeypatch, installed) -> None:
    no_sumo(monkeypatch)
    installed("alpha-crossings", {"fcfs": "mypkg.crossing:Counting", "reservation": "mypkg.crossing:Counting"})
    installed("beta-crossings", {"fcfs": "traffic.controllers.sumo:SumoPriority"})
    assert refused(capsys, ["run", "cross", "--controller", "fcfs"]) == (
        "traffic run: --controller: controller 'fcfs' is registered by more than one distribution: "
        "alpha-crossings (mypkg.crossing:Counting), beta-crossings (traffic.controllers.sumo:SumoPriority)"
    )
    with pytest.raises(UnknownController, match=r"'reservation' is registered by more than one distribution: "
                       r"alpha-crossings \(mypkg.crossing:Counting\), witsch-decisions \(source tree\) "
                       r"\(traffic.controllers.reservation:Reservation\)"):
        resolve("reservation")
    assert resolve("none").__name__ == "Uncoordinated"  # the other names are not affected


def test_traffic_list_shows_every_registered_controller_and_its_origin(capsys, installed) -> None:
    installed("mypkg-dist", {"counting": "mypkg.crossing:Counting", "broken": "mypkg.broken:Thing"})
    assert main(["list"]) == 0
    lines = capsys.readouterr().out.split("\ncontrollers (registered, or give module:Class):\n")[1].splitlines()
    listed = {line.split()[0]: line for line in lines}
    assert sorted(listed) == sorted([*BUNDLED, "counting", "broken"])
    assert listed["counting"].endswith(
        "Counts zone entries as decisions (a user's controller). [mypkg-dist: mypkg.crossing:Counting]")
    assert listed["reservation"].endswith("[witsch-decisions (source tree): traffic.controllers.reservation:Reservation]")
    assert "(unusable) controller 'broken' (registered by mypkg-dist as mypkg.broken:Thing): importing module " \
           "'mypkg.broken' failed: RuntimeError: boom" in listed["broken"]


# runs ----------------------------------------------------------------------------------------------


def test_a_users_controller_runs_from_the_command_line_and_from_a_scenario(
    capsys, tmp_path: Path, installed
) -> None:
    installed("mypkg-dist", {"counting": "mypkg.crossing:Counting"})
    path = tmp_path / "mine.toml"
    path.write_text(SCENARIO.format(name="counting") + "[controller.params]\nlatency_s = 0.25\n")
    runs = {
        "command line": ["run", "cross", "--duration", "20", "--controller", "mypkg.crossing:Counting"],
        "scenario": ["run", str(path)],
    }
    for label, argv in runs.items():
        out = tmp_path / label
        assert main([*argv, "--quiet", "--json", "--out", str(out)]) == 0, label
        summary = json.loads(capsys.readouterr().out)
        details = json.loads((out / "details.json").read_text())
        named = "mypkg.crossing:Counting" if label == "command line" else "counting"
        assert summary["controller"] == named
        assert json.loads((out / "run.json").read_text())["controller"] == named
        assert summary["vehicles"] >= 8 and summary["collisions"] == 0
        assert details["decisions"] == summary["vehicles"]  # its hook ran for every vehicle
        latency = 0.5 if label == "command line" else 0.25  # and its parameters were read
        assert details["mean_decision_latency_s"] == latency


def test_a_module_class_controller_runs_in_the_workers_of_a_compare(capsys, tmp_path: Path, user_code: Path) -> None:
    out = tmp_path / "grid"
    code = main(["compare", "cross", "--controllers", "mypkg.crossing:Counting,sumo-priority", "--seeds", "2",
                 "--duration", "20", "--jobs", "2", "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    with (out / "comparison.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert sorted((r["controller"], r["seed"]) for r in rows) == [
        ("mypkg.crossing:Counting", "1"), ("mypkg.crossing:Counting", "2"),
        ("sumo-priority", "1"), ("sumo-priority", "2")]
    for seed in (1, 2):
        folder = out / "mypkg.crossing.Counting" / "no-radio" / f"seed{seed}"
        details = json.loads((folder / "details.json").read_text())
        assert details["decisions"] == json.loads((folder / "summary.json").read_text())["vehicles"] >= 8
    # the same driving as SUMO's right of way (it only records), so the same trips
    mine = {r["seed"]: r["mean_time_loss_s"] for r in rows if r["controller"] != "sumo-priority"}
    sumo = {r["seed"]: r["mean_time_loss_s"] for r in rows if r["controller"] == "sumo-priority"}
    assert mine == sumo



def test_editing_a_users_controller_changes_its_run_key(user_code: Path) -> None:
    """A grid resumes by run key: a cell of a controller of one's own reruns once its package's
    sources change (ours are in the code digest already)."""
    mine = load_scenario("cross").with_overrides(controller="mypkg.crossing:Counting")
    ours = load_scenario("cross").with_overrides(controller="reservation")
    before, theirs = run_key(mine), run_key(ours)
    assert run_key(mine) == before and provenance(ours)["controller_code"] is None
    (user_code / "mypkg" / "helpers.py").write_text("GAP_S = 1.0\n")
    assert run_key(mine) != before and run_key(ours) == theirs
    assert provenance(mine)["controller_code"] == controller_code("mypkg.crossing:Counting") is not None
