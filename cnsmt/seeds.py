"""Seeds for local search: shared solutions of other agents and cached solutions (6.5.6).

Agents post their solutions to a variable-synchronisation module; the seed generator first
returns the solution that most agents support, where two solutions support each other when their
distance (Euclidean, each variable scaled by its domain width) is below a threshold. Starting all
agents from the same seed makes them likely to converge on the same solution. The order here is
deterministic: groups by support (descending), ties by first appearance.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from .terms import Var


def seed_matrix(variables: Sequence[Var], seeds: Sequence[Mapping[str, float]],
                lo: np.ndarray | None = None, hi: np.ndarray | None = None) -> list[np.ndarray]:
    """Seeds as vectors over ``variables``. Names a seed lacks take the domain's midpoint; names
    the problem lacks are ignored (another agent's problem may have more variables); values are
    clipped to the domain (to ``[lo, hi]`` when given: a bound problem's bounds). A non-finite
    value is an error naming the seed and the variable."""
    if lo is None or hi is None:
        lo = np.array([v.lo for v in variables], dtype=float)
        hi = np.array([v.hi for v in variables], dtype=float)
    out = []
    for k, s in enumerate(seeds):
        if not isinstance(s, Mapping):
            raise TypeError(f"seed {k} must be a mapping of variable names to values, got {type(s).__name__}")
        x = np.empty(len(variables))
        for i, v in enumerate(variables):
            val = s.get(v.name)
            if val is None:
                x[i] = 0.5 * (lo[i] + hi[i])
                continue
            try:
                f = float(val)
            except (TypeError, ValueError):
                raise ValueError(f"seed {k}: value of {v.name!r} is not a number: {val!r}") from None
            if not math.isfinite(f):
                raise ValueError(f"seed {k}: value of {v.name!r} is not finite: {val!r}")
            x[i] = min(max(f, lo[i]), hi[i])
        out.append(x)
    return out


def rank_by_support(vectors: Sequence[np.ndarray], widths: np.ndarray, threshold: float = 0.05) -> list[np.ndarray]:
    """One representative per group of mutually close seeds, most supported group first."""
    if not vectors:
        return []
    scale = np.where(widths > 0, widths, 1.0)
    X = np.array(vectors) / scale
    support = [int(np.sum(np.linalg.norm(X - X[i], axis=1) < threshold)) for i in range(len(X))]
    order = sorted(range(len(X)), key=lambda i: (-support[i], i))
    chosen: list[int] = []
    for i in order:
        if all(np.linalg.norm(X[i] - X[j]) >= threshold for j in chosen):
            chosen.append(i)
    return [np.asarray(vectors[i], dtype=float) for i in chosen]
