"""Run a grid of controllers x packet-loss rates x seeds in parallel processes and tabulate it.

libsumo holds one simulation per process, so every run gets a fresh process of its own (spawned;
at most ``jobs`` at once). A controller that does not use the radio gives the same result at every
loss rate, so it runs once per seed and its rows carry no loss value.

A grid resumes: a cell whose folder already holds a complete run with the same
:func:`~traffic.provenance.run_key` is read, not run again. Interrupted (SIGINT, SIGTERM), the
grid ends its workers (each removes its unfinished run folder), writes ``comparison.csv`` with the
cells that finished and raises :class:`GridInterrupted`; running it again runs only the rest. A
worker also ends itself when the process that started it is gone, however that one ended.
"""

from __future__ import annotations

import csv
import json
import multiprocessing
import os
import signal
import statistics
import sys
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from pathlib import Path
from typing import Any

from traffic.controllers.registry import folder_name, resolve
from traffic.interrupt import Interrupted, interruptible, signal_of
from traffic.metrics import SUMMARY_KEYS
from traffic.provenance import run_key
from traffic.scenario import Scenario, ScenarioError

__all__ = ["Cell", "GridFailed", "GridInterrupted", "GridRun", "cells", "compare", "finished",
           "format_table", "grid"]

STOP_GRACE_S = 10.0
"""How long an interrupted grid waits for its workers to clean up before it kills them."""

TABLE_COLUMNS = (
    ("collisions", "coll", "{:.1f}"),
    ("near_misses", "near", "{:.1f}"),
    ("mean_time_loss_s", "loss_s", "{:.2f}"),
    ("p95_time_loss_s", "p95_s", "{:.2f}"),
    ("mean_waiting_s", "wait_s", "{:.2f}"),
    ("throughput_veh_h", "veh/h", "{:.0f}"),
    ("unfinished", "unfin", "{:.1f}"),
    ("messages_per_vehicle", "msg/veh", "{:.1f}"),
    ("bytes_per_vehicle", "B/veh", "{:.0f}"),
    ("stopped_for_agreement", "stopped", "{:.1f}"),
    ("real_time_factor", "rtf", "{:.0f}"),
)

Results = list[tuple["GridRun", dict[str, Any]]]


@dataclass(frozen=True)
class GridRun:
    controller: str
    loss: float | None
    """None for controllers that do not use the radio."""
    seed: int

    def folder(self, root: Path) -> Path:
        loss = "no-radio" if self.loss is None else f"loss{self.loss!r}"
        return root / folder_name(self.controller) / loss / f"seed{self.seed}"


@dataclass(frozen=True)
class Cell:
    """One run of a grid: what it is, the scenario it runs, its key and its folder."""

    run: GridRun
    scenario: Scenario
    key: str
    folder: Path


class GridInterrupted(Interrupted):
    """A grid stopped by a signal; ``results`` are the cells that had finished, in grid order."""

    def __init__(self, signum: int, results: Results, total: int) -> None:
        super().__init__(signum)
        self.results, self.total = results, total


class GridFailed(RuntimeError):
    """Some runs of a grid failed (their errors went to stderr); the others are in ``results``."""

    def __init__(self, failed: list[tuple[GridRun, int]], results: Results) -> None:
        names = ", ".join(f"{r.controller}/{'-' if r.loss is None else r.loss}/seed {r.seed} "
                          f"(exit status {code})" for r, code in failed)
        super().__init__(f"{len(failed)} run(s) failed: {names}")
        self.failed, self.results = failed, results


def grid(controllers: Sequence[str], losses: Sequence[float], seeds: Sequence[int]) -> list[GridRun]:
    runs = []
    for name in controllers:
        radio = resolve(name).uses_radio
        for loss in losses if radio else [None]:
            runs.extend(GridRun(name, loss, seed) for seed in seeds)
    return runs


def cells(
    scenario: Scenario, controllers: Sequence[str], losses: Sequence[float], seeds: Sequence[int],
    root: Path,
) -> list[Cell]:
    """The grid's cells, each with its scenario validated (a seed out of range fails here)."""
    out = []
    for run in grid(controllers, losses, seeds):
        chosen = scenario.with_overrides(
            controller=run.controller, seed=run.seed, loss=0.0 if run.loss is None else run.loss
        )
        out.append(Cell(run, chosen, run_key(chosen), run.folder(root)))
    folders = [c.folder for c in out]
    if len(set(folders)) != len(folders):
        raise ScenarioError("grid", "cells", "two runs would write one folder: name each controller, "
                                             "loss and seed once")
    return out


def finished(cell: Cell) -> dict[str, Any] | None:
    """The summary in the cell's folder if it holds a complete run of the cell's key, else None.
    (A run's folder appears only complete, :func:`traffic.run.run_scenario`.)"""
    try:
        key = json.loads((cell.folder / "run.json").read_text())["key"]
        summary = json.loads((cell.folder / "summary.json").read_text())
    except (OSError, ValueError, KeyError, TypeError):
        return None
    if key != cell.key or not isinstance(summary, dict) or tuple(summary) != SUMMARY_KEYS:
        return None
    return summary


def compare(
    scenario: Scenario,
    controllers: Sequence[str],
    losses: Sequence[float],
    seeds: Sequence[int],
    out: Path,
    jobs: int,
    progress: bool = True,
) -> Results:
    """Run the grid (skipping the cells already done), write ``comparison.csv`` (one row per run)
    and return the results in grid order.

    Raises :class:`GridInterrupted` on SIGINT/SIGTERM and :class:`GridFailed` when a run failed,
    after writing ``comparison.csv`` with the cells that finished.
    """
    todo = cells(scenario, controllers, losses, seeds, out)
    out.mkdir(parents=True, exist_ok=True)
    done: dict[GridRun, dict[str, Any]] = {}
    for cell in todo:
        summary = finished(cell)
        if summary is not None:
            done[cell.run] = summary
    failed: list[tuple[GridRun, int]] = []
    say = (lambda text: sys.stderr.write(text)) if progress else (lambda text: None)
    if done:
        say(f"compare: {len(done)} of {len(todo)} runs already done in {out}\n")

    def collect(cell: Cell, status: int) -> None:
        summary = finished(cell) if status == 0 else None
        if summary is None:
            failed.append((cell.run, status))
        else:
            done[cell.run] = summary
        say(f"\rcompare: {len(done)}/{len(todo)} runs done ")

    def ordered() -> Results:
        return [(c.run, done[c.run]) for c in todo if c.run in done]

    try:
        _execute([c for c in todo if c.run not in done], jobs, collect)
    except KeyboardInterrupt as err:
        say("\n")
        _write_csv(out / "comparison.csv", ordered())
        raise GridInterrupted(signal_of(err), ordered(), len(todo)) from None
    say("\n")
    _write_csv(out / "comparison.csv", ordered())
    if failed:
        raise GridFailed(failed, ordered())
    return ordered()


def _execute(todo: list[Cell], jobs: int, collect: Callable[[Cell, int], None]) -> None:
    """Run every cell in a spawned process of its own, at most ``jobs`` at once; on any way out
    (an interruption included) no worker is left running."""
    context = multiprocessing.get_context("spawn")
    parent_alive, held = context.Pipe(duplex=False)  # the workers read; only we hold the writer
    running: dict[int, tuple[BaseProcess, Cell]] = {}
    queue = list(todo)
    try:
        while queue or running:
            while queue and len(running) < jobs:
                cell = queue.pop(0)
                process = context.Process(target=_work, args=(cell.scenario, cell.folder, parent_alive),
                                          name=f"traffic-{cell.run.controller}-s{cell.run.seed}")
                process.start()
                running[process.sentinel] = (process, cell)
            for sentinel in wait(list(running)):
                process, cell = running.pop(sentinel)  # type: ignore[index]
                process.join()
                collect(cell, process.exitcode if process.exitcode is not None else -1)
    finally:
        _stop([process for process, _ in running.values()])
        held.close()
        parent_alive.close()


def _stop(processes: list[BaseProcess]) -> None:
    """SIGTERM every worker (each cleans up its run), wait for them, kill the ones that linger."""
    for process in processes:
        process.terminate()
    for process in processes:
        process.join(STOP_GRACE_S)
        if process.is_alive():
            process.kill()
            process.join()


def _work(scenario: Scenario, folder: Path, parent_alive: Connection) -> None:
    """A worker: one run; its exit status says how it ended (0, 2 for a bad scenario, 128 +
    signal when interrupted)."""
    from traffic.run import run_scenario

    with interruptible():
        threading.Thread(target=_end_with_parent, args=(parent_alive,), daemon=True).start()
        try:
            run_scenario(scenario, folder)
        except KeyboardInterrupt as err:
            raise SystemExit(128 + signal_of(err)) from None
        except ScenarioError as err:
            print(f"traffic: {err}", file=sys.stderr)
            raise SystemExit(2) from None


def _end_with_parent(parent_alive: Connection) -> None:
    """Wait until the parent's end of the pipe closes (it exited, or was killed), then stop this
    worker as the parent would have: SIGTERM, which the worker's handler turns into a clean end."""
    try:
        parent_alive.recv()
    except (EOFError, OSError):
        pass
    os.kill(os.getpid(), signal.SIGTERM)


def _write_csv(path: Path, results: Results) -> None:
    """``comparison.csv``, replaced whole (written beside it, then renamed)."""
    part = path.with_name(path.name + ".part")
    with part.open("w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(SUMMARY_KEYS)
        for run, summary in results:
            row = dict(summary, loss="" if run.loss is None else run.loss)
            writer.writerow([row[key] for key in SUMMARY_KEYS])
    part.replace(path)


def aggregate(
    results: Sequence[tuple[GridRun, dict[str, Any]]],
) -> list[tuple[str, float | None, int, dict[str, float | None]]]:
    """Means over seeds per (controller, loss): (controller, loss, runs, {key: mean})."""
    groups: dict[tuple[str, float | None], list[dict[str, Any]]] = {}
    for run, summary in results:
        groups.setdefault((run.controller, run.loss), []).append(summary)
    rows = []
    for (controller, loss), summaries in groups.items():
        means: dict[str, float | None] = {}
        for key, _, _ in TABLE_COLUMNS:
            values = [s[key] for s in summaries if s[key] is not None]
            means[key] = statistics.fmean(values) if values else None
        rows.append((controller, loss, len(summaries), means))
    return rows


def format_table(results: Sequence[tuple[GridRun, dict[str, Any]]]) -> str:
    """A plain-text table of the means over seeds."""
    header = ["controller", "loss", "runs"] + [label for _, label, _ in TABLE_COLUMNS]
    lines = [header]
    for controller, loss, n, means in aggregate(results):
        cells = [controller, "-" if loss is None else f"{loss:g}", str(n)]
        for key, _, fmt in TABLE_COLUMNS:
            cells.append("-" if means[key] is None else fmt.format(means[key]))
        lines.append(cells)
    widths = [max(len(row[i]) for row in lines) for i in range(len(header))]
    return "\n".join(
        "  ".join(cell.rjust(w) if i > 0 else cell.ljust(w) for i, (cell, w) in enumerate(zip(row, widths)))
        for row in lines
    )


def plot(results: Sequence[tuple[GridRun, dict[str, Any]]], path: Path) -> bool:
    """Mean time loss and collisions against packet loss; False when matplotlib is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    rows = aggregate(results)
    losses = sorted({loss for _, loss, _, _ in rows if loss is not None})
    names = list(dict.fromkeys(c for c, _, _, _ in rows))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key, label in (
        (axes[0], "mean_time_loss_s", "mean time loss [s]"),
        (axes[1], "collisions", "collisions (distinct pairs)"),
    ):
        if len(losses) < 2:  # nothing varies with loss: one bar per controller (and loss)
            bars = [(f"{c}" if loss is None else f"{c}\n{loss:g}", m[key] or 0.0)
                    for c, loss, _, m in rows]
            ax.bar(range(len(bars)), [v for _, v in bars],
                   color=[f"C{names.index(c)}" for c, _, _, _ in rows])
            ax.set_xticks(range(len(bars)), [b for b, _ in bars], rotation=30, ha="right",
                          fontsize=8)
        else:
            for i, controller in enumerate(names):
                mine = sorted(
                    (loss, m[key]) for c, loss, _, m in rows
                    if c == controller and loss is not None and m[key] is not None
                )
                flat = [m[key] for c, loss, _, m in rows if c == controller and loss is None]
                if mine:
                    ax.plot([p[0] for p in mine], [p[1] for p in mine], "o-", color=f"C{i}",
                            label=controller)
                elif flat and flat[0] is not None:  # no radio: the same at every loss rate
                    ax.plot([losses[0], losses[-1]], [flat[0]] * 2, "--", color=f"C{i}",
                            label=controller)
            ax.set_xlabel("base packet loss")
            ax.legend(fontsize=8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True
