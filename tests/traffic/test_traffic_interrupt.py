"""Results survive interruption: real commands in subprocesses, stopped by real signals.

An interrupted ``traffic run`` leaves its output folder as it was (never a mix of two runs, never
a half-written tripinfo), says so in one line and exits with 128 + the signal; an interrupted
``traffic compare`` ends its workers, writes the table of the runs that finished, and the same
command later runs only the rest.
"""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from traffic.compare import GridRun, cells, compare, finished
from traffic.metrics import read_tripinfo
from traffic.run import PARTIAL_SUFFIX, run_scenario
from traffic.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]


def start(*argv: str) -> subprocess.Popen:
    """``python -m traffic ...`` from the repository root (so this tree's packages are used)."""
    return subprocess.Popen([sys.executable, "-m", "traffic", *argv], cwd=ROOT, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def wait_for(condition, timeout: float = 60.0, what: str = "") -> None:
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)


def partial(folder: Path) -> list[Path]:
    """Unfinished run folders beside ``folder`` (``.NAME.*.partial``)."""
    return sorted(folder.parent.glob(f".{folder.name}.*{PARTIAL_SUFFIX}")) if folder.parent.is_dir() else []


def children(pid: int) -> set[int]:
    """Every live process whose parent is ``pid`` (from /proc)."""
    out = set()
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid and fields[0] != "Z":
            out.add(int(stat.parent.name))
    return out


def alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupted_run_leaves_the_previous_result_whole(tmp_path: Path, signum: int) -> None:
    out = tmp_path / "out"
    previous = run_scenario(load_scenario("cross").with_overrides(controller="none", duration=10), out)
    before = snapshot(out)
    proc = start("run", "cross", "--controller", "provide-slots", "--duration", "600", "--quiet",
                 "--out", str(out))
    # SUMO has started and writes its tripinfo into the new run's own folder, not into out
    wait_for(lambda: any((p / "tripinfo.xml").exists() for p in partial(out)), what="the run to start")
    time.sleep(0.3)
    sent = time.monotonic()
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=30)
    assert time.monotonic() - sent < 5.0  # promptly
    name = signal.Signals(signum).name
    assert proc.returncode == 128 + signum
    assert err == f"traffic: interrupted by {name}; {out} was not written (what it held before is unchanged)\n"
    assert snapshot(out) == before  # not one file of the interrupted run, not one of the old lost
    assert json.loads((out / "summary.json").read_text()) == previous
    assert len(read_tripinfo(out / "tripinfo.xml")) == previous["vehicles"]  # parses, complete
    assert partial(out) == []  # the unfinished folder was removed


def test_a_run_replaces_a_previous_result_whole(tmp_path: Path) -> None:
    out = tmp_path / "out"
    run_scenario(load_scenario("cross").with_overrides(controller="none", duration=20), out)
    (out / "stale.txt").write_text("from another run")
    summary = run_scenario(load_scenario("cross").with_overrides(controller="none", duration=10), out)
    assert sorted(p.name for p in out.iterdir()) == [
        "details.json", "routes.rou.xml", "run.json", "summary.json", "sumo.log", "tripinfo.xml",
        "vehicles.csv"]
    assert json.loads((out / "run.json").read_text())["duration_s"] == 10.0
    assert len(read_tripinfo(out / "tripinfo.xml")) == summary["vehicles"]
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no partial or old folder left beside it


def test_a_failed_run_leaves_nothing(tmp_path: Path, monkeypatch) -> None:
    import traffic.run

    def broken(*args, **kwargs):
        raise RuntimeError("controller bug")

    monkeypatch.setattr(traffic.run, "OccupancyMonitor", broken)
    with pytest.raises(RuntimeError, match="controller bug"):
        run_scenario(load_scenario("cross").with_overrides(controller="none", duration=10), tmp_path / "out")
    assert list(tmp_path.iterdir()) == []


def compare_argv(out: Path) -> list[str]:
    # "none" runs in about a second, "provide-slots" for many: jobs 1 runs them in that order
    return ["compare", "cross", "--controllers", "none,provide-slots", "--seeds", "1", "--loss", "0",
            "--duration", "120", "--jobs", "1", "--out", str(out)]


def test_an_interrupted_compare_ends_its_workers_writes_what_finished_and_resumes(tmp_path: Path) -> None:
    out = tmp_path / "cmp"
    none_cell = GridRun("none", None, 1).folder(out)
    slow_cell = GridRun("provide-slots", 0.0, 1).folder(out)
    proc = start(*compare_argv(out))
    wait_for(lambda: any((p / "tripinfo.xml").exists() for p in partial(slow_cell)), what="the slow run")
    workers = children(proc.pid)
    assert workers  # the slow run's process (and multiprocessing's resource tracker)
    proc.send_signal(signal.SIGTERM)
    table, err = proc.communicate(timeout=30)
    assert proc.returncode == 143
    assert err.splitlines()[-1] == (f"traffic: interrupted by SIGTERM with 1 of 2 runs done; "
                                    f"{out / 'comparison.csv'} has those, the same command runs the rest")
    assert "Traceback" not in err
    wait_for(lambda: not any(alive(pid) for pid in workers), timeout=10, what="the workers to end")
    assert partial(slow_cell) == [] and not slow_cell.exists()
    rows = list(csv.DictReader((out / "comparison.csv").open()))
    assert [(r["controller"], r["seed"]) for r in rows] == [("none", "1")]
    assert table.splitlines()[1].split()[:3] == ["none", "-", "1"]
    # the same grid again, here without the slow controller: the finished cell is not run again
    done_at = (none_cell / "summary.json").stat().st_mtime_ns
    again = subprocess.run([sys.executable, "-m", "traffic", *compare_argv(out)[:3], "none",
                            *compare_argv(out)[4:]], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert again.returncode == 0, again.stderr
    assert f"compare: 1 of 1 runs already done in {out}" in again.stderr
    assert (none_cell / "summary.json").stat().st_mtime_ns == done_at


def test_workers_end_when_the_compare_process_is_killed(tmp_path: Path) -> None:
    out = tmp_path / "cmp"
    slow_cell = GridRun("provide-slots", 0.0, 1).folder(out)
    proc = start(*compare_argv(out))
    wait_for(lambda: any((p / "tripinfo.xml").exists() for p in partial(slow_cell)), what="the slow run")
    workers = children(proc.pid)
    proc.kill()  # SIGKILL: the parent cannot clean up; its workers must notice on their own
    proc.communicate(timeout=10)
    wait_for(lambda: not any(alive(pid) for pid in workers), timeout=15, what="the workers to end")
    wait_for(lambda: partial(slow_cell) == [], timeout=5, what="the partial folder to go")


def stable(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k != "real_time_factor"}  # the one wall-clock figure


def test_compare_resumes_only_cells_of_the_same_inputs(tmp_path: Path) -> None:
    scenario = load_scenario("cross").with_overrides(duration=10)
    out = tmp_path / "cmp"
    first = compare(scenario, ["none"], [0.0], [1, 2], out, jobs=2, progress=False)
    (cell1, cell2) = cells(scenario, ["none"], [0.0], [1, 2], out)
    assert [finished(c) for c in (cell1, cell2)] == [s for _, s in first]
    stamps = {c.run: (c.folder / "summary.json").stat().st_mtime_ns for c in (cell1, cell2)}
    # one cell's folder damaged (its key no longer matches): only that one runs again
    record = json.loads((cell2.folder / "run.json").read_text())
    (cell2.folder / "run.json").write_text(json.dumps(dict(record, key="0" * 64)))
    again = compare(scenario, ["none"], [0.0], [1, 2], out, jobs=2, progress=False)
    assert again[0] == first[0]  # read back, real-time factor and all
    assert stable(again[1][1]) == stable(first[1][1]) and again[1][1] != first[1][1]  # run again
    assert (cell1.folder / "summary.json").stat().st_mtime_ns == stamps[cell1.run]
    assert (cell2.folder / "summary.json").stat().st_mtime_ns != stamps[cell2.run]
    # another duration is another input: the cell runs again, into the same folder
    longer = compare(scenario.with_overrides(duration=15), ["none"], [0.0], [1], out, jobs=1, progress=False)
    assert json.loads((cell1.folder / "run.json").read_text())["duration_s"] == 15.0
    assert longer[0][1]["vehicles"] > first[0][1]["vehicles"]
