"""Run a grid of controllers x packet-loss rates x seeds in parallel processes and tabulate it.

libsumo holds one simulation per process, so every run gets a fresh process of its own (spawned,
one task per worker). A controller that does not use the radio gives the same result at every
loss rate, so it runs once per seed and its rows carry no loss value.
"""

from __future__ import annotations

import csv
import multiprocessing
import statistics
import sys
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from traffic.controllers import CONTROLLERS
from traffic.metrics import SUMMARY_KEYS
from traffic.scenario import Scenario

__all__ = ["GridRun", "compare", "format_table", "grid"]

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


@dataclass(frozen=True)
class GridRun:
    controller: str
    loss: float | None
    """None for controllers that do not use the radio."""
    seed: int

    def folder(self, root: Path) -> Path:
        loss = "no-radio" if self.loss is None else f"loss{self.loss:g}"
        return root / self.controller / loss / f"seed{self.seed}"


def grid(controllers: Sequence[str], losses: Sequence[float], seeds: Sequence[int]) -> list[GridRun]:
    runs = []
    for name in controllers:
        radio = CONTROLLERS[name].uses_radio
        for loss in losses if radio else [None]:
            runs.extend(GridRun(name, loss, seed) for seed in seeds)
    return runs


def _run_one(scenario: Scenario, run: GridRun, root: Path) -> dict[str, Any]:
    from traffic.run import run_scenario

    chosen = scenario.with_overrides(
        controller=run.controller, seed=run.seed, loss=0.0 if run.loss is None else run.loss
    )
    return run_scenario(chosen, run.folder(root))


def compare(
    scenario: Scenario,
    controllers: Sequence[str],
    losses: Sequence[float],
    seeds: Sequence[int],
    out: Path,
    jobs: int,
    progress: bool = True,
) -> list[tuple[GridRun, dict[str, Any]]]:
    """Run the grid, write ``comparison.csv`` (one row per run) and return the results in order."""
    runs = grid(controllers, losses, seeds)
    out.mkdir(parents=True, exist_ok=True)
    context = multiprocessing.get_context("spawn")
    results: list[tuple[GridRun, dict[str, Any]]] = []
    with ProcessPoolExecutor(max_workers=jobs, mp_context=context, max_tasks_per_child=1) as pool:
        futures = [pool.submit(_run_one, scenario, run, out) for run in runs]
        for i, (run, future) in enumerate(zip(runs, futures, strict=True)):
            results.append((run, future.result()))
            if progress:
                sys.stderr.write(f"\rcompare: {i + 1}/{len(runs)} runs done ")
        if progress:
            sys.stderr.write("\n")
    with (out / "comparison.csv").open("w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(SUMMARY_KEYS)
        for run, summary in results:
            row = dict(summary, loss="" if run.loss is None else run.loss)
            writer.writerow([row[key] for key in SUMMARY_KEYS])
    return results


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
