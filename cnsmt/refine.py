"""Batched climbing for optimisation problems with few variables (6.5.5).

Rprop follows only gradient signs: at a constraint's boundary it bounces instead of sliding
along it, and the best point of a propositional cell usually lies on such a boundary (or at a
variable's bound). For problems with few variables, :func:`climb` therefore works with gradient
magnitudes, obtained by forward differences: every point it evaluates comes with one shifted
copy per variable, so one batched evaluation of the problem's kernel (one work unit) gives the
values and gradients of every atom membership and of the utility at all points at once; no
backward pass is needed. Each round evaluates a fixed number of candidates:

- the incumbent's *ladder*: steps of halving length along the utility's gradient and along its
  projection onto the tangent space of the nearest *critical* literal (one that alone satisfies
  its clause; Rosen's gradient projection), holding at their bound the variables the direction
  would push out of the box;
- *repairs*: infeasible points moved by a Newton step onto the nearest literal of their most
  violated clause (for a sample inside a forbidden region, the nearest edge of that region), the
  way samples reach small feasible regions that random sampling misses;
- fresh Latin-hypercube samples while there is room.

Candidates are judged by the compiled memberships (the formula's truth from the atoms' truth);
the caller checks the result exactly.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .cnf import NNFValuation
from .localsearch import Budget
from .membership import LiteralBlock

LADDER = 6  # step lengths tried per direction and round, halving from the current largest
CANDIDATES = 32  # points evaluated per round (each with one shifted copy per variable)
REPAIR_ROUNDS = 3  # rounds whose infeasible points are repaired (and fresh samples drawn); then ladders only
_FD = 1e-7  # forward-difference step, relative to each variable's width


@dataclass(frozen=True)
class Clauses:
    """The CNF clauses over atoms as padded arrays: ``atom[c, j]`` and ``sign[c, j]`` (+1 for a
    positive literal, -1 for a negated one, 0 for padding and for auxiliary variables, which the
    repairs cannot aim at), and views of them the repairs index with."""

    atom: np.ndarray
    sign: np.ndarray
    flat: np.ndarray  # atom.ravel()
    sign3: np.ndarray  # sign[:, :, None]
    usable: np.ndarray  # sign != 0
    usable3: np.ndarray  # sign[:, :, None] != 0
    rows: np.ndarray  # arange(clauses)[:, None]

    @staticmethod
    def of(clause_lits: np.ndarray, n_atoms: int) -> Clauses:
        var = clause_lits >> 1
        on_atom = var < n_atoms
        sign = np.where(on_atom, 1.0 - 2.0 * (clause_lits & 1), 0.0)
        atom = np.where(on_atom, var, 0)
        return Clauses(atom, sign, atom.ravel(), sign[:, :, None], on_atom, on_atom[:, :, None],
                       np.arange(len(atom))[:, None])


def climb(block: LiteralBlock, valuation: NNFValuation, clauses: Clauses, X0: np.ndarray, lo: np.ndarray,
          hi: np.ndarray, budget: Budget, rounds: int, fresh: Callable[[int], np.ndarray],
          floor: float = -np.inf) -> tuple[np.ndarray | None, float]:
    """Look for the feasible point of highest utility above ``floor``, starting from the points
    in the columns of ``X0``. ``block`` holds every atom (positive) and the utility; ``fresh(k)``
    draws ``k`` new sample points. Returns the best feasible point found and its (compiled)
    utility, or ``(None, -inf)``.

    Ladder steps are fractions of the box (in coordinates scaled by each variable's width): a
    quarter at first, then four times the step that last improved, or an eighth of the previous
    largest after a round without improvement. Stops after ``rounds`` rounds, on the budget, or
    when the incumbent has no ascent direction left and no candidate needs a repair.
    """
    n = len(lo)
    width = np.where(hi > lo, hi - lo, 1.0)
    h = _FD * width
    lo_c, hi_c, width_c = lo[:, None], hi[:, None], width[:, None]
    unit = np.eye(n)[:, :, None]
    best_x: np.ndarray | None = None
    best_u = floor
    best: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  # utility gradient, literals, gradients
    directions = np.empty((n, 0))
    ladder = 0.5 ** np.arange(LADDER)
    C, steps = X0, np.zeros(X0.shape[1])
    alpha = 0.25
    with np.errstate(all="ignore"):  # NaN candidates simply lose
        for r in range(rounds):
            if budget.exhausted():
                break
            k = C.shape[1]
            # each candidate, then its copies shifted by +h (or -h at the upper bound) per variable
            step = np.where(C + h[:, None] <= hi_c, h[:, None], -h[:, None])
            X = np.concatenate([C, (C[:, None, :] + unit * step[None, :, :]).reshape(n, n * k)], axis=1)
            V, m, holds = block.memberships(X)
            u = block.utility(V)
            budget.spend()
            base, base_u = m[:, :k], u[:k]
            scaled = width_c / step
            grad_m = (m[:, k:].reshape(-1, n, k) - base[:, None, :]) * scaled  # scaled coordinates
            feasible = valuation.nodes(holds[:, :k])[-1] & np.isfinite(base_u)
            score = np.where(feasible, base_u, -np.inf)
            j = int(np.argmax(score))
            if score[j] > best_u:
                if best is not None and steps[j] > 0:
                    alpha = 4.0 * steps[j]
                best_x, best_u = C[:, j].copy(), float(score[j])
                best = ((u[k:].reshape(n, k)[:, j] - base_u[j]) * scaled[:, j], base[:, j], grad_m[:, :, j])
                directions = _directions(*best, clauses, best_x, lo, hi, width, alpha)
            elif best is not None:
                alpha /= 8.0
            if r == rounds - 1 or budget.exhausted():
                break  # no round left to evaluate more candidates
            C = np.empty((n, CANDIDATES))
            steps = np.zeros(CANDIDATES)
            used = 0
            if best_x is not None and alpha > 1e-9 and directions.shape[1]:
                a = alpha * ladder
                pts = best_x[:, None, None] + (directions * width_c)[:, :, None] * a  # n x dirs x ladder
                used = min(CANDIDATES, directions.shape[1] * LADDER)
                C[:, :used] = pts.reshape(n, -1)[:, :used]
                steps[:used] = np.tile(a, directions.shape[1])[:used]
            room = CANDIDATES - used if r < REPAIR_ROUNDS else 0
            repaired = _repairs(X[:, :k], base, grad_m, base_u, feasible, clauses, width, room)
            C[:, used: used + repaired.shape[1]] = repaired
            used += repaired.shape[1]
            if used == 0 and best_x is not None:
                break  # no way up from the incumbent and nothing to repair: converged
            if used < CANDIDATES:
                C[:, used:] = fresh(CANDIDATES - used) if r < REPAIR_ROUNDS or best_x is None else best_x[:, None]
            np.clip(C, lo_c, hi_c, out=C)
    return best_x, (best_u if best_x is not None else -np.inf)


def _repairs(C: np.ndarray, m: np.ndarray, grad: np.ndarray, u: np.ndarray, feasible: np.ndarray,
             clauses: Clauses, width: np.ndarray, limit: int) -> np.ndarray:
    """Newton steps of up to ``limit`` infeasible candidates (highest utility first) onto the
    nearest literal of their most violated clause: the literal whose membership's linearisation
    reaches zero soonest, the clause the one whose nearest literal is farthest."""
    if limit <= 0 or not clauses.atom.size:
        return np.empty((C.shape[0], 0))
    bad = np.argsort(np.where(feasible, np.inf, -u), kind="stable")[:limit]
    bad = bad[~feasible[bad] & np.isfinite(u[bad])]
    if not len(bad):
        return np.empty((C.shape[0], 0))
    M, G = m[:, bad], grad[:, :, bad]  # atoms x candidates, atoms x n x candidates
    # per atom, how far its violated literal (m < 0 positive, m > 0 negative) is from holding
    reach = np.abs(M) / np.sqrt(np.einsum("aib,aib->ab", G, G))
    lit = M.take(clauses.flat, 0).reshape(clauses.atom.shape + (len(bad),)) * clauses.sign3
    dist = np.where((lit < 0) & clauses.usable3, reach.take(clauses.flat, 0).reshape(lit.shape), np.inf)
    holds = (lit >= 0) & clauses.usable3
    nearest = np.argmin(np.where(np.isnan(dist), np.inf, dist), axis=1)  # clauses x candidates
    cols = np.arange(len(bad))
    clause_reach = dist[clauses.rows, nearest, cols]
    clause_reach[holds.max(axis=1) | ~np.isfinite(clause_reach)] = -np.inf
    worst = np.argmax(clause_reach, axis=0)
    slot = nearest[worst, cols]
    atom, sign = clauses.atom[worst, slot], clauses.sign[worst, slot]
    g = G[atom, :, cols] * sign[:, None]  # candidates x n, the chosen literals' gradients
    shift = (M[atom, cols] * sign) / np.einsum("ki,ki->k", g, g)
    ok = np.isfinite(clause_reach[worst, cols]) & np.isfinite(shift)
    # aim a little beyond the boundary, so that strict literals hold
    return (C[:, bad] - ((shift * (1.0 + 1e-9))[:, None] * g * width).T)[:, ok]


def _directions(g: np.ndarray, m: np.ndarray, J: np.ndarray, clauses: Clauses, x: np.ndarray, lo: np.ndarray,
                hi: np.ndarray, width: np.ndarray, reach: float) -> np.ndarray:
    """Unit ascent directions at ``x`` as columns (scaled coordinates): the utility gradient
    ``g``, and ``g`` projected onto the tangent space of the nearest critical literal it would
    cross (``m`` and ``J`` are the atoms' memberships and gradients). Each holds at their bound
    the variables it would push out of the box. A literal is critical when it alone satisfies a
    clause; only one within ``reach`` counts. (The problems are small: beyond selecting the
    literal, plain floats beat numpy here.)"""
    n = len(g)
    rows: list[list[float]] = []
    if clauses.atom.size and n > 1:
        true = (m[clauses.atom] * clauses.sign >= 0) & clauses.usable
        sole = true & (true.sum(axis=1) == 1)[:, None]
        atoms, signs = clauses.atom[sole], clauses.sign[sole]
        grads = J[atoms] * signs[:, None]  # the critical literals' gradients
        towards = grads @ g
        norms = np.sqrt(np.einsum("ij,ij->i", grads, grads))
        blocking = np.flatnonzero((towards < 0) & (norms > 0))
        if len(blocking):
            distance = m[atoms[blocking]] * signs[blocking] / norms[blocking]
            near = np.argsort(distance, kind="stable")[:1]
            rows = [grads[blocking[i]].tolist() for i in near if distance[i] < reach]
    gl = g.tolist()
    out_lo = ((x - lo) <= 1e-9 * width).tolist()
    out_hi = ((hi - x) <= 1e-9 * width).tolist()
    scale = 1e-12 * max(math.sqrt(sum(v * v for v in gl)), 1e-300)
    out = []
    for r in [None] + rows:
        if r is None:
            d = gl
        else:  # along the literal's boundary
            f = sum(a * b for a, b in zip(r, gl)) / sum(a * a for a in r)
            d = [a - f * b for a, b in zip(gl, r)]
        # a variable at a bound that the direction pushes out stays there
        d = [0.0 if (out_lo[i] and v < 0) or (out_hi[i] and v > 0) else v for i, v in enumerate(d)]
        norm = math.sqrt(sum(v * v for v in d))
        if norm > scale:
            out.append([v / norm for v in d])
    return np.array(out).T if out else np.empty((n, 0))
