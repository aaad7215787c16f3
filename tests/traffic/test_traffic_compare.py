"""The comparison grid, its table and its plot, on synthetic results (no SUMO)."""

from __future__ import annotations

import sys
from pathlib import Path

from traffic.compare import GridRun, aggregate, format_table, grid, plot
from traffic.metrics import SUMMARY_KEYS


def summary(controller: str, loss: float, seed: int, time_loss: float, collisions: int) -> dict:
    s = dict.fromkeys(SUMMARY_KEYS, 0.0)
    s.update(scenario="x", controller=controller, loss=loss, seed=seed,
             mean_time_loss_s=time_loss, collisions=collisions)
    return s


def results() -> list:
    out = []
    for seed in (1, 2):
        out.append((GridRun("sumo-priority", None, seed), summary("sumo-priority", 0.0, seed, 60.0 + seed, 0)))
        for loss in (0.0, 0.3):
            out.append((GridRun("radio-ctl", loss, seed), summary("radio-ctl", loss, seed, 5.0 + 10 * loss, seed - 1)))
    return out


def test_grid_runs_radio_free_controllers_once_per_seed() -> None:
    runs = grid(["sumo-priority", "reservation"], [0.0, 0.1, 0.5], [1, 2])
    assert [(r.controller, r.loss, r.seed) for r in runs] == [
        ("sumo-priority", None, 1), ("sumo-priority", None, 2),
        ("reservation", None, 1), ("reservation", None, 2)]
    assert runs[0].folder(Path("o")) == Path("o/sumo-priority/no-radio/seed1")
    # the loss exactly, so that two close rates never share a folder
    assert GridRun("x", 0.1, 3).folder(Path("o")) != GridRun("x", 0.1000001, 3).folder(Path("o"))
    assert GridRun("x", 0.1, 3).folder(Path("o")) == Path("o/x/loss0.1/seed3")


def test_means_over_seeds_and_table() -> None:
    rows = {(c, loss): (n, m) for c, loss, n, m in aggregate(results())}
    assert rows[("sumo-priority", None)][0] == 2
    assert rows[("sumo-priority", None)][1]["mean_time_loss_s"] == 61.5
    assert rows[("radio-ctl", 0.3)][1]["mean_time_loss_s"] == 8.0
    assert rows[("radio-ctl", 0.3)][1]["collisions"] == 0.5
    lines = format_table(results()).splitlines()
    assert lines[0].split()[:4] == ["controller", "loss", "runs", "coll"]
    assert any(line.split()[:2] == ["radio-ctl", "0.3"] for line in lines)
    assert any(line.split()[:2] == ["sumo-priority", "-"] for line in lines)


def test_plot_draws_lines_over_loss_and_bars_without(tmp_path: Path) -> None:
    """matplotlib is in the test extra, so the plot is drawn here: lines when loss varies, bars
    when it does not, each a PNG image of the figure's size."""
    for name, rs in (("lines.png", results()), ("bars.png", results()[:1])):
        assert plot(rs, tmp_path / name) is True
        data = (tmp_path / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
        width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
        assert (width, height) == (1200, 480)               # figsize 10 x 4 at 120 dpi
    assert (tmp_path / "lines.png").read_bytes() != (tmp_path / "bars.png").read_bytes()


def test_plot_without_matplotlib_says_so_and_writes_nothing(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)     # as if it were not installed
    assert plot(results(), tmp_path / "x.png") is False and not (tmp_path / "x.png").exists()
