"""Generators of the benchmark problems of chapter 10.

Every generator takes a numpy ``Generator`` so an instance is a function of its seed.

- :func:`sat_sine` - 10.1: ``n`` variables in [0, 1], ``l`` atoms
  ``k * sum_i prod_j a_ij sin(2 pi x_ij + b_ij) < theta`` with ``theta`` the sampled median (each
  atom holds on half the domain), and ``m = ratio * n`` random 3-clauses over the atoms, made
  satisfiable by a planted point (one literal per clause agrees with it).
- :func:`allocation` - 10.2: ``n`` robots' targets ``t_i`` in a 10 x 10 km square must each be
  within ``eps = 50 m`` of one of ``n`` locations ``p_k`` (10.2), and the locations must be covered
  exactly once in one of three formulations: every location covered (10.3); no location shared,
  as a 2-SAT structure (10.4); or robots pairwise apart (10.5). As docs/design.md notes, "apart" must
  be ``2 eps`` (not ``eps``) to force distinct locations; locations are drawn at least ``4 eps``
  apart so that every formulation means "a perfect assignment".
- :func:`chain` - 10.3 (equations 10.6-10.8): relay nodes between a base station and a goal
  ``90 n`` m apart, consecutive nodes within 100 m, some node within 100 m of the base, none inside
  two 50 x 500 m obstacles in the middle between base and goal (above and below the line, leaving a
  40 m passage). Obstacle sides are half-planes ``u . p > c`` rather than the slope form
  ``y < m x + b`` of the dissertation, which needed its slopes clamped.
- :func:`optimize` - 10.4: formulation 10.4 plus the utility 10.9,
  ``n c_max - sum_i |t_i - x_i|`` for current robot positions ``x_i``.
- :func:`slots_template`, :func:`slots_binding` - the cooperative-intersection controller's
  query: a vehicle's entry time and speed among ``k`` other vehicles' occupancy windows, built once
  with parameters and bound with new constants and bounds for every call.
"""

from __future__ import annotations

import math

import numpy as np

from .problem import Problem
from .terms import And, Formula, Not, Or, Param, Term, TermLike, Var, max_, min_, sin, sqrt, sum_

AREA = 10_000.0
EPS = 50.0
C_MAX = math.hypot(AREA, AREA)


def sat_sine(ratio: float, rng: np.random.Generator, n: int = 25, atoms: int = 50, samples: int = 2000) -> Problem:
    xs = [Var(f"x{i}", 0.0, 1.0) for i in range(n)]
    preds: list[Formula] = []
    planted = rng.random(n)
    truth = []
    for _ in range(atoms):
        a = rng.uniform(-1.0, 1.0, (3, 3))
        b = rng.uniform(-2 * math.pi, 2 * math.pi, (3, 3))
        idx = rng.integers(0, n, (3, 3))
        k = 1.0 / float(np.sum(np.prod(a, axis=1)))
        terms: list[Term] = []
        for i in range(3):
            prod: Term = sin(2 * math.pi * xs[idx[i, 0]] + b[i, 0])
            for j in (1, 2):
                prod = prod * sin(2 * math.pi * xs[idx[i, j]] + b[i, j])
            terms.append(float(np.prod(a[i])) * prod)
        lhs = k * sum_(terms)

        def value(P: np.ndarray) -> np.ndarray:
            s = np.sin(2 * math.pi * P[..., idx] + b)  # (..., 3, 3)
            return k * np.sum(np.prod(a, axis=1) * np.prod(s, axis=-1), axis=-1)

        theta = float(np.median(value(rng.random((samples, n)))))
        preds.append(lhs < theta)
        truth.append(bool(value(planted) < theta))
    clauses = []
    for _ in range(int(round(ratio * n))):
        chosen = rng.choice(atoms, 3, replace=False)
        signs = rng.random(3) < 0.5
        j = int(rng.integers(0, 3))
        signs[j] = truth[chosen[j]]
        clauses.append(Or(*(preds[c] if s else Not(preds[c]) for c, s in zip(chosen, signs))))
    return Problem(And(clauses), variables=xs)


def _locations(n: int, rng: np.random.Generator, min_gap: float) -> np.ndarray:
    pts: list[np.ndarray] = []
    while len(pts) < n:
        p = rng.uniform(0.0, AREA, 2)
        if all(np.hypot(*(p - q)) >= min_gap for q in pts):
            pts.append(p)
    return np.array(pts)


def _robots(n: int) -> list[tuple[Var, Var]]:
    return [(Var(f"t{i}x", 0.0, AREA), Var(f"t{i}y", 0.0, AREA)) for i in range(n)]


def _close(t: tuple[Var, Var], p: np.ndarray) -> Formula:
    return (t[0] - float(p[0])) ** 2 + (t[1] - float(p[1])) ** 2 < EPS**2


def allocation(formulation: int, n: int, rng: np.random.Generator) -> Problem:
    return _allocation(formulation, _locations(n, rng, 4 * EPS))


def _allocation(formulation: int, p: np.ndarray) -> Problem:
    if formulation not in (3, 4, 5):
        raise ValueError(f"allocation formulation must be 3, 4 or 5 (equations 10.3-10.5), got {formulation}")
    n = len(p)
    t = _robots(n)
    close = [[_close(t[i], p[k]) for k in range(n)] for i in range(n)]
    parts: list[Formula] = [Or(close[i]) for i in range(n)]  # 10.2
    if formulation == 3:
        parts += [Or(close[i][k] for i in range(n)) for k in range(n)]
    elif formulation == 4:
        parts += [Or(Not(close[i][k]), Not(close[j][k])) for k in range(n) for i in range(n) for j in range(i)]
    else:
        parts += [(t[i][0] - t[j][0]) ** 2 + (t[i][1] - t[j][1]) ** 2 > (2 * EPS) ** 2
                  for i in range(n) for j in range(i)]
    return Problem(And(parts), variables=[v for pair in t for v in pair])


def chain(n: int, rng: np.random.Generator, reach: float = 100.0) -> Problem:
    side = 100.0 * (n + 2)
    c = np.array([side / 2, side / 2])
    angle = rng.uniform(0.0, 2 * math.pi)
    u = np.array([math.cos(angle), math.sin(angle)])
    w = np.array([-u[1], u[0]])
    base, goal = c - 45.0 * n * u, c + 45.0 * n * u
    nodes = [(Var(f"p{i}x", 0.0, side), Var(f"p{i}y", 0.0, side)) for i in range(1, n)]
    points: list[tuple[Term | float, Term | float]] = [*nodes, (float(goal[0]), float(goal[1]))]

    def dist2(a, b) -> Term:
        return (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2

    parts: list[Formula | bool] = [dist2(points[i], points[i + 1]) < reach**2 for i in range(n - 1)]
    parts.append(Or(dist2(pt, (float(base[0]), float(base[1]))) < reach**2 for pt in points))
    for centre in (c + 270.0 * w, c - 270.0 * w):  # 500 m long across the line, 40 m passage
        for q in nodes:
            du = (q[0] - float(centre[0])) * float(u[0]) + (q[1] - float(centre[1])) * float(u[1])
            dw = (q[0] - float(centre[0])) * float(w[0]) + (q[1] - float(centre[1])) * float(w[1])
            parts.append(Or(du > 25.0, du < -25.0, dw > 250.0, dw < -250.0))
    return Problem(And(parts), variables=[v for pair in nodes for v in pair])


def optimize(n: int, rng: np.random.Generator) -> tuple[Problem, float]:
    """Formulation 10.4 with utility 10.9, and the optimum utility: the Hungarian method's
    assignment (scipy's ``linear_sum_assignment``) with each robot stopping ``eps`` short."""
    from scipy.optimize import linear_sum_assignment

    p = _locations(n, rng, 4 * EPS)
    x = rng.uniform(0.0, AREA, (n, 2))
    base = _allocation(4, p)
    t = [(base.variables[2 * i], base.variables[2 * i + 1]) for i in range(n)]
    utility = n * C_MAX - sum_(sqrt((ti[0] - float(xi[0])) ** 2 + (ti[1] - float(xi[1])) ** 2)
                               for ti, xi in zip(t, x))
    cost = np.maximum(np.linalg.norm(x[:, None, :] - p[None, :, :], axis=2) - EPS, 0.0)
    r, c = linear_sum_assignment(cost)
    return Problem(base.constraint, utility, base.variables), float(n * C_MAX - cost[r, c].sum())


def junction(n: int, rng: np.random.Generator, gap: float = 1.0) -> tuple[Problem, float]:
    """A vehicle plans its entry time ``t`` and crossing speed ``v`` through a junction with two
    conflict areas (reached ``0`` and ``off`` metres after entry) among ``n`` other vehicles' fixed
    occupancy windows ``[a, b]`` on either area; windows of one area must not overlap by less than
    ``gap`` seconds: ``Or(exit + gap <= a, b + gap <= enter)``. The utility ``-(t + (off + L)/v)``
    (the time the vehicle clears the junction, negated) is maximised. Returns the problem and a
    reference optimum from a dense grid over ``(t, v)``.
    """
    dist, v_max, v_min, length, off = 60.0, 14.0, 4.0, 10.0, 12.0
    t_free = dist / v_max
    t = Var("t_enter", t_free, t_free + 40.0)
    v = Var("v_cross", v_min, v_max)
    windows = []
    for _ in range(n):
        area = int(rng.integers(0, 2))
        a = float(rng.uniform(t_free - 2.0, t_free + 20.0))
        windows.append((area, a, a + float(rng.uniform(1.0, 3.0))))
    parts: list[Formula] = []
    for area, a, b in windows:
        enter = t + (area * off) / v
        leave = t + (area * off + length) / v
        parts.append(Or(leave + gap <= a, b + gap <= enter))
    utility = -(t + (off + length) / v)
    T, Vv = np.meshgrid(np.linspace(t.lo, t.hi, 4001), np.linspace(v_min, v_max, 41), indexing="ij")
    ok = np.ones_like(T, dtype=bool)
    for area, a, b in windows:
        enter, leave = T + area * off / Vv, T + (area * off + length) / Vv
        ok &= (leave + gap <= a) | (b + gap <= enter)
    u = np.where(ok, -(T + (off + length) / Vv), -np.inf)
    return Problem(And(parts), utility, [t, v]), float(u.max())


def trivial(rng: np.random.Generator) -> Problem:
    """Two variables, two linear atoms: the per-call overhead of a solver."""
    x, y = Var("x", -10.0, 10.0), Var("y", -10.0, 10.0)
    c = float(rng.uniform(-1.0, 1.0))
    return Problem(And(x + y < 3.0 + c, x - y > 1.0))


SLOTS_SPEED_WEIGHT = 0.05  # utility per m/s of entry speed, against 1 per second of entry time
SLOTS_HORIZON = 40.0  # seconds of entry times a call may choose from


def travel_time(s: TermLike, v: TermLike, acc: TermLike, vc: TermLike) -> Term:
    """Time to cover ``s`` metres from speed ``v``, accelerating at ``acc`` up to the link speed
    ``vc`` and holding it: ``r = (vc^2 - v^2) / (2 acc)`` metres of acceleration, then cruise."""
    r = (vc * vc - v * v) / (2 * acc)
    return (sqrt(v * v + 2 * acc * min_(s, r)) - v) / acc + max_(0, s - r) / vc


def _travel_time_np(s, v, acc, vc):
    r = (vc * vc - v * v) / (2 * acc)
    return (np.sqrt(v * v + 2 * acc * np.minimum(s, r)) - v) / acc + np.maximum(0.0, s - r) / vc


def slots_template(k: int) -> Problem:
    """The slot query with ``k`` other vehicles as a template. Variables: entry time ``t`` and
    entry speed ``v`` (bounds per call). Parameters: vehicle length ``L``, acceleration ``acc``,
    link speed ``vc``, safety gap ``gap``, and per other vehicle ``i`` its occupancy window
    ``[a{i}, b{i}]`` of a conflict area that starts ``s_in{i}`` and ends ``s_out{i}`` metres after
    the entry: either this vehicle has cleared the area ``gap`` before ``a{i}``, or it reaches the
    area ``gap`` after ``b{i}``. Utility: ``-t + 0.05 v``."""
    return _slots(k, Param, Var("t", 0.0, SLOTS_HORIZON), Var("v", 0.0, 20.0))


def slots_rebuilt(bound: Problem) -> Problem:
    """The same query as the bound ``slots`` problem ``bound``, built afresh with its numbers in
    place of the parameters and its bounds as the domains: what a caller without templates
    builds (and solvers lower) every call."""
    (t_lo, t_hi), (v_lo, v_hi) = bound.domains
    values = bound.values
    k = sum(1 for name in values if name.startswith("s_in"))
    return _slots(k, lambda name: values[name], Var("t", t_lo, t_hi), Var("v", v_lo, v_hi))


def _slots(k: int, constant, t: Var, v: Var) -> Problem:
    length, acc, vc, gap = constant("L"), constant("acc"), constant("vc"), constant("gap")
    parts: list[Formula] = []
    for i in range(k):
        a, b, s_in, s_out = constant(f"a{i}"), constant(f"b{i}"), constant(f"s_in{i}"), constant(f"s_out{i}")
        parts.append(Or(t + travel_time(s_out + length, v, acc, vc) + gap <= a,
                        b + gap <= t + travel_time(s_in, v, acc, vc)))
    return Problem(And(parts), utility=-t + SLOTS_SPEED_WEIGHT * v, variables=[t, v])


def slots_binding(template: Problem, k: int, rng: np.random.Generator,
                  grid: tuple[int, int] = (4001, 61)) -> tuple[Problem, float]:
    """``template`` (from :func:`slots_template`) bound to a random situation: an earliest entry
    ``t_lo`` 1-8 s ahead, entry speeds within a reachable range below the link speed, and ``k``
    windows of 0.5-2.5 s starting up to ``k + 4`` s after ``t_lo``. Returns the bound problem and
    the best utility on a ``grid`` over the bounds (a reference optimum, slightly below the true
    one)."""
    vc = float(rng.uniform(10.0, 14.0))
    values = {"L": float(rng.uniform(4.0, 5.5)), "acc": float(rng.uniform(1.5, 3.0)), "vc": vc,
              "gap": float(rng.uniform(0.8, 1.2))}
    t_lo = float(rng.uniform(1.0, 8.0))
    v_lo = float(rng.uniform(0.0, 4.0))
    v_hi = float(rng.uniform(v_lo + 3.0, vc))
    windows = []
    for i in range(k):
        a = float(rng.uniform(t_lo - 2.0, t_lo + k + 4.0))
        s_in = float(rng.uniform(0.0, 20.0))
        w = {f"a{i}": a, f"b{i}": a + float(rng.uniform(0.5, 2.5)), f"s_in{i}": s_in,
             f"s_out{i}": s_in + float(rng.uniform(2.0, 6.0))}
        values.update(w)
        windows.append(w)
    bounds = {"t": (t_lo, t_lo + SLOTS_HORIZON), "v": (v_lo, v_hi)}
    T, V = np.meshgrid(np.linspace(t_lo, t_lo + SLOTS_HORIZON, grid[0]), np.linspace(v_lo, v_hi, grid[1]),
                       indexing="ij")
    ok = np.ones_like(T, dtype=bool)
    acc, gap, length = values["acc"], values["gap"], values["L"]
    for i, w in enumerate(windows):
        out = _travel_time_np(w[f"s_out{i}"] + length, V, acc, vc)
        into = _travel_time_np(w[f"s_in{i}"], V, acc, vc)
        ok &= (T + out + gap <= w[f"a{i}"]) | (w[f"b{i}"] + gap <= T + into)
    u = np.where(ok, -T + SLOTS_SPEED_WEIGHT * V, -np.inf)
    used = set(template.parameter_names)  # without windows, L, acc, vc and gap occur nowhere
    return template.bind({n: x for n, x in values.items() if n in used}, bounds=bounds), float(u.max())
