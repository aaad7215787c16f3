"""Drawings of a program's plans with matplotlib (the ``plot`` extra; ``python -m alica show``).

Each plan gets a panel showing its state machines (3.1.2): states as circles in columns by their
distance from the entry points, success states as green and failure states as red double circles
(terminal, as in an automaton's accepting states), each normal state with the behaviours and plans
it hosts beneath it; transitions as arrows with their names, synchronised ones (3.1.3) dashed in
one colour per synchronisation; entry points as boxes naming the task and its cardinality
``min..max`` with an arrow to their initial state.
"""

from __future__ import annotations

import math

from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, FancyArrowPatch, Patch

from alica.model import Plan, Program, StateKind

PANEL_INCHES = (6.0, 4.2)
LEGEND_INCHES = 0.5
PANELS_PER_ROW = 2
DPI = 100

_RADIUS = 0.42
_COLUMN_STEP = 2.6
_ROW_STEP = 1.5
_BEND = 0.15                    # the arc of transitions, so that opposite ones do not overlap
_WIDE_BEND = 0.5
_STATE_COLOURS = {StateKind.NORMAL: ("white", "black"), StateKind.SUCCESS: ("#c9efc9", "#1b7a1b"),
                  StateKind.FAILURE: ("#f6cccc", "#a11a1a")}
_ENTRY_COLOURS = ("#fff4cc", "#9a7400")


def draw_program(program: Program) -> Figure:
    """A figure with one panel per plan, the master first; its size grows with the plan count."""
    plans = list(program.plans())
    columns = min(PANELS_PER_ROW, len(plans))
    rows = math.ceil(len(plans) / columns)
    figure = Figure(figsize=(PANEL_INCHES[0] * columns, PANEL_INCHES[1] * rows + LEGEND_INCHES),
                    dpi=DPI, layout="constrained")
    extents = [_extent(plan, layout(plan)) for plan in plans]
    extent = (max(w for w, _ in extents), max(h for _, h in extents))
    for i, plan in enumerate(plans):
        draw_plan(figure.add_subplot(rows, columns, i + 1), plan, master=plan is program.master,
                  extent=extent)
    figure.legend(handles=_legend(), loc="outside lower center", ncol=5 if columns > 1 else 3,
                  frameon=False, fontsize=8)
    return figure


def draw_plan(ax: Axes, plan: Plan, master: bool = False,
              extent: tuple[float, float] | None = None) -> None:
    """Draw ``plan`` into ``ax``; ``extent`` (width, height in layout units) gives panels one scale."""
    positions = layout(plan)
    circles = _draw_states(ax, plan, positions)
    _draw_transitions(ax, plan, positions, circles)
    for ep in plan.entry_points:
        x, y = positions[ep.state]
        sharing = [e.name for e in plan.entry_points if e.state == ep.state]
        offset = (sharing.index(ep.name) - (len(sharing) - 1) / 2) * 0.55
        name = "" if ep.name == ep.task.name else f"{ep.name}: "
        cardinality = f"{ep.min}..{'∞' if ep.max is None else ep.max}"
        ax.annotate(f"{name}{ep.task.name} {cardinality}", xy=(x, y), xytext=(x - 1.6, y + offset),
                    ha="center", va="center", fontsize=7, zorder=4,
                    bbox={"boxstyle": "round,pad=0.25", "facecolor": _ENTRY_COLOURS[0],
                          "edgecolor": _ENTRY_COLOURS[1]},
                    arrowprops={"arrowstyle": "-|>", "color": _ENTRY_COLOURS[1],
                                "patchB": circles[ep.state]})
    for k, sync in enumerate(plan.synchronisations):
        ax.text(0.0, 0.02 + 0.06 * k, f"synchronisation {sync.name}: {', '.join(sync.transitions)}",
                transform=ax.transAxes, fontsize=7, color=f"C{k}")
    width, height = extent or _extent(plan, positions)
    top = max((y for _, y in positions.values()), default=0.0) + 1.0
    ax.set_xlim(-2.5, width - 2.5)
    ax.set_ylim(top - height, top)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(f"{plan.name} (master plan)" if master else plan.name, fontsize=10)


def _draw_states(ax: Axes, plan: Plan, positions: dict[str, tuple[float, float]]) -> dict[str, Circle]:
    circles: dict[str, Circle] = {}
    for state in plan.states:
        x, y = positions[state.name]
        face, edge = _STATE_COLOURS[state.kind]
        circles[state.name] = ax.add_patch(Circle((x, y), _RADIUS, facecolor=face, edgecolor=edge,
                                                  linewidth=1.5, zorder=2))
        if state.terminal:
            ax.add_patch(Circle((x, y), _RADIUS * 0.8, fill=False, edgecolor=edge, linewidth=1, zorder=3))
        # a long name in a smaller font, to stay inside its circle; above transition labels
        ax.text(x, y, state.name, ha="center", va="center", zorder=6,
                fontsize=min(8.0, 56 / max(len(state.name), 1)))
        below = state.kind.value if state.terminal else ", ".join(c.name for c in state.children)
        ax.text(x, y - _RADIUS - 0.1, below, ha="center", va="top", fontsize=6.5, style="italic",
                color=edge)
    return circles


def _draw_transitions(ax: Axes, plan: Plan, positions: dict[str, tuple[float, float]],
                      circles: dict[str, Circle]) -> None:
    synced = {name: f"C{k}" for k, sync in enumerate(plan.synchronisations) for name in sync.transitions}
    for t in plan.transitions:
        colour = synced.get(t.name, "black")
        style = {"arrowstyle": "-|>", "mutation_scale": 10, "color": colour, "linewidth": 1.1,
                 "linestyle": "--" if t.name in synced else "-", "zorder": 1}
        (x1, y1), (x2, y2) = positions[t.source], positions[t.target]
        if t.source == t.target:
            ax.add_patch(FancyArrowPatch((x1 - 0.2, y1 + _RADIUS), (x1 + 0.2, y1 + _RADIUS),
                                         connectionstyle="arc3,rad=-2", **style))
            label = (x1, y1 + _RADIUS + 0.45)
        else:
            # within a column, around the states between the two
            bend = _WIDE_BEND if x1 == x2 and abs(y2 - y1) > _ROW_STEP else _BEND
            ax.add_patch(FancyArrowPatch((x1, y1), (x2, y2), patchA=circles[t.source],
                                         patchB=circles[t.target], connectionstyle=f"arc3,rad={bend}",
                                         **style))
            # the middle of matplotlib's arc3 curve: half way to its control point
            label = ((x1 + x2) / 2 + bend * (y2 - y1) / 2, (y1 + y2) / 2 - bend * (x2 - x1) / 2)
        ax.text(*label, t.name, ha="center", va="center", fontsize=6.5, color=colour, zorder=4,
                bbox={"boxstyle": "round,pad=0.1", "facecolor": "white", "edgecolor": "none",
                      "alpha": 0.8})


def layout(plan: Plan) -> dict[str, tuple[float, float]]:
    """Each state's centre: columns by the distance in transitions from the entry points' states
    (states no entry point reaches come last), a column's states in the order of the plan."""
    depth: dict[str, int] = {}
    frontier = [ep.state for ep in plan.entry_points]
    for state in frontier:
        depth.setdefault(state, 0)
    while frontier:
        state = frontier.pop(0)
        for t in plan.outgoing(state):
            if t.target not in depth:
                depth[t.target] = depth[state] + 1
                frontier.append(t.target)
    unreached = max(depth.values(), default=-1) + 1
    columns: dict[int, list[str]] = {}
    for state in plan.states:
        columns.setdefault(depth.get(state.name, unreached), []).append(state.name)
    return {name: (column * _COLUMN_STEP, ((len(names) - 1) / 2 - row) * _ROW_STEP)
            for column, names in columns.items() for row, name in enumerate(names)}


def _extent(plan: Plan, positions: dict[str, tuple[float, float]]) -> tuple[float, float]:
    """Width and height of the drawing of ``plan``: its states with room for the entry points on
    the left, the labels below and the list of synchronisations at the bottom."""
    xs = [x for x, _ in positions.values()]
    ys = [y for _, y in positions.values()]
    return (max(xs, default=0.0) - min(xs, default=0.0) + 3.5,
            max(ys, default=0.0) - min(ys, default=0.0) + 2.1 + 0.35 * len(plan.synchronisations))


def _legend() -> list[Patch | Line2D]:
    return [Patch(facecolor=face, edgecolor=edge, label=f"{kind.value} state")
            for kind, (face, edge) in _STATE_COLOURS.items()] + [
        Line2D([], [], color="C0", linestyle="--", label="synchronised transition"),
        Patch(facecolor=_ENTRY_COLOURS[0], edgecolor=_ENTRY_COLOURS[1], label="entry point: task min..max")]
