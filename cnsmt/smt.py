"""CNSMT: the SMT loop of listing 6.2 over a CDCL core, interval propagation and Rprop (6.5).

One iteration: unit propagation; on a conflict, first-UIP learning, or at level 0 the deletion of
unsafe conclusions instead of a false UNSAT. Otherwise the asserted atom literals go to the theory:
interval propagation narrows the box (an empty box is a *safe* conflict), then local search looks
for a point satisfying them, starting from the cached last solution (so, as figure 6.2 shows, each
new query starts next to a point satisfying most of it) and freeing first only the variables of the
violated literals, then all variables, with restarts from random seeds inside the box.
A failure is learned as the *unsafe* clause negating the current decisions. When the model point
satisfies the whole formula it is checked exactly and returned.

Decisions are guided by the model point. The solver looks at the clauses that neither the
assignment nor the model satisfies and ranks their unassigned literals by how many such clauses
they would close, then by their membership at the model (least violated first), then by VSIDS
activity. For the best literal's clause it first runs a *clause search*: Rprop on the asserted
literals plus that clause (combined by ``max``), moving only the clause's variables (with more seeds,
or all variables, on a retry). If it succeeds, the model moves there and the literal now true is
decided at no cost to the theory; only otherwise is the ranked literal decided blind. Literals
already true at the model need no decision at all. Where interval propagation can aim the clause
search (literal boxes, 6.5.3), its seeds start inside them; where it cannot (literals reaching
the variables only through sin, cos or tan), the clause search is *guarded*: it must keep every
clause the model satisfies, moving all variables, and first tries to close all open clauses at
once.

Optimisation (6.5.5) takes one of two forms. With many variables, as in the dissertation, each
propositional solution is improved by Rprop on the utility while staying feasible; then a
*blocking* clause excludes that propositional cell and the search continues until the cells are
exhausted (the best found is then optimal at the propositional level) or the budget ends. With
few variables (``CLIMB_VARIABLES``), where every point's gradients cost only a few more columns
of one batched evaluation, the search starts with a probe of the box that climbs at once
(:func:`~cnsmt.refine.climb`: gradient projection along the boundaries, Newton repairs of
infeasible samples), and is then branch and bound: each solution raises a floor on the utility
that every later theory call, clause search and interval propagation includes, and a conflict
at level 0 ends the search with the best solution.

Interval propagation at level 0 waits until the search first needs a theory call or a decision.
Work units: one batched evaluation (an Rprop step, a probe or climbing round), one SAT conflict,
one interval propagation or one exact check of a candidate solution.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence

import numpy as np

from .compiled import distinct
from .localsearch import RpropConfig, SearchResult, ascend_utility, rprop
from .lowering import LoweringCache
from .membership import Conjunction, ConjunctionWithClauses, Literal, LiteralBlock
from .problem import DEFAULT_EQ_TOLERANCE, Problem, Result, Status, verified
from .refine import CANDIDATES, climb
from .sat import CDCL, Taint
from .searchsolver import DEFAULT_WORK_BUDGET, Call, SearchSolver
from .seeds import rank_by_support


CLIMB_VARIABLES = 4  # up to this many variables, optimisation climbs by batched gradient projection
LEVEL0_CACHE = 4  # bindings whose level-0 interval propagation a lowering remembers
GUARD_SCALES = 5  # a guarded clause search's seeds lie around the model at this many scales
GUARD_SLACK = 1  # a call stops its guarded clause searches once their failures exceed their successes by more
PROBE_CORNERS = 5  # up to this many variables, the first probe includes every corner of the box
REFUTE_ROUNDS = 4  # forward and backward passes of a focused clause search's refutation (as a propagation's most)


class CNSMT(SearchSolver):
    """The CNSMT solver (chapter 6). ``interval_propagation=False`` is the dissertation's
    "CNSMT-no IP". ``cache`` keeps the last solution of each variable set as a seed for the next
    call (6.5.4); with it off, a call's result depends only on its arguments and the seed.
    ``lowerings`` shares lowered problems with other solvers (one :class:`LoweringCache` for many
    agents asking queries of the same shape: each solver's own holds only its last few).
    ``guard_seeds`` and ``guard_steps`` size a decision's guarded clause search
    (:meth:`_Search._guarded_search`); ``guard_seeds=0`` leaves it out, so that each clause search
    keeps only the asserted literals."""

    name = "cnsmt"

    def __init__(self, seed: int = 0, interval_propagation: bool = True, *, n_seeds: int = 8, clause_seeds: int = 32,
                 restarts: int = 1, rprop: RpropConfig = RpropConfig(max_steps=150, patience=15),
                 eq_tolerance: float = DEFAULT_EQ_TOLERANCE, cache: bool = True,
                 utility_steps: int = 40, default_work_budget: int = DEFAULT_WORK_BUDGET,
                 probe_seeds: int = 64, utility_tolerance: float = 1e-3, refine_rounds: int = 12,
                 guard_seeds: int = 16, guard_steps: int = 20, lowerings: LoweringCache | None = None) -> None:
        super().__init__(seed, n_seeds, rprop, eq_tolerance, cache, utility_steps, default_work_budget, lowerings)
        if restarts < 0 or clause_seeds < 1 or probe_seeds < 0 or guard_seeds < 0 or guard_steps < 1:
            raise ValueError(f"CNSMT needs restarts, probe_seeds and guard_seeds >= 0 and clause_seeds and "
                             f"guard_steps >= 1, got {restarts}, {probe_seeds}, {guard_seeds}, {clause_seeds}, "
                             f"{guard_steps}")
        if not utility_tolerance >= 0.0:
            raise ValueError(f"utility_tolerance must be >= 0, got {utility_tolerance!r}")
        self.interval_propagation = interval_propagation
        self.clause_seeds = clause_seeds
        self.restarts = restarts
        self.probe_seeds = probe_seeds
        self.utility_tolerance = utility_tolerance
        self.refine_rounds = refine_rounds
        self.guard_seeds = guard_seeds
        self.guard_rprop = dataclasses.replace(rprop, max_steps=min(guard_steps, rprop.max_steps))

    def solve(self, problem: Problem, time_budget: float | None = None,
              seeds: Sequence[Mapping[str, float]] = (), *, work_budget: int | None = None) -> Result:
        call = self._begin(problem, time_budget, seeds, work_budget)
        search = _Search(self, call)
        status, point, utility = search.run()
        return self._finish(call, status, point, utility, search.stats())


class _Search:
    """The state of one CNSMT call."""

    def __init__(self, cfg: CNSMT, call: Call) -> None:
        low = call.low
        self.cfg = cfg
        self.problem = call.problem
        self.low = low
        self.budget = call.budget
        self.domain = (call.lo, call.hi)
        self.rng = np.random.default_rng(cfg.seed)
        self.n_atoms = len(low.nnf.atoms)
        self.sat = CDCL(low.cnf.n_vars, seed=cfg.seed)
        self.valuation = low.valuation
        self.ip = low.intervals if cfg.interval_propagation else None
        self.seeds = rank_by_support(call.seeds, call.hi - call.lo)
        self.x = self.seeds[0].copy() if self.seeds else self._random(call.lo, call.hi, 1)[:, 0]
        self.box = (call.lo.copy(), call.hi.copy())
        self.best: tuple[float, np.ndarray] | None = None
        self.floor: float | None = None  # branch and bound: later solutions must reach it
        self.level0_done = False  # level-0 interval propagation has run
        self.tightened_floor: float | None = None  # the floor level-0 propagation last ran with
        self.climbed: np.ndarray | None = None  # the point the last climb returned
        self.counts = dict(ls_calls=0, ls_steps=0, theory_conflicts=0, ip_conflicts=0, ip_units=0,
                           unsafe_deletions=0, solutions=0, clause_searches=0, bound_units=0, ip_refutations=0,
                           guarded_searches=0, guarded_failures=0, whole_failures=0)
        self.clause_lits = low.clause_lits

    # helpers --------------------------------------------------------------------------------
    def _random(self, lo: np.ndarray, hi: np.ndarray, k: int) -> np.ndarray:
        return lo[:, None] + (hi - lo)[:, None] * self.rng.random((len(lo), k))

    def stats(self) -> dict[str, int]:
        s = self.sat
        return dict(decisions=s.decisions, conflicts=s.conflicts, propagations=s.propagations,
                    learned_reductions=s.reductions, work=self.budget.work, **self.counts)

    def _model_block(self) -> LiteralBlock:
        # with a floor (small problems only) the model's utility counts too
        return self.low.probe if self.low.n_vars <= CLIMB_VARIABLES else self.low.all_atoms

    def _evaluate_model(self, V: np.ndarray | None = None) -> None:
        """Membership of every atom's positive literal at the model point, and its truth;
        ``V``: the model block's node values at the model point, if already computed."""
        block = self._model_block()
        with np.errstate(all="ignore"):
            V, m, holds = block.memberships(self.x[:, None]) if V is None else block.memberships_of(V)
            self.u = float(block.utility(V)[0]) if block.utility_row is not None else 0.0
        self.m = m[:, 0]
        self.atom_true = holds[:, 0]
        self.lit_true = np.repeat(self.atom_true, 2)  # per literal code 2 * atom + negated
        self.lit_true[1::2] ^= True
        self.node_true = self.valuation.nodes(self.atom_true)

    def _literal_holds(self, lit: Literal) -> bool:
        return bool(self.atom_true[lit.atom]) == lit.positive

    def _asserted_codes(self) -> list[int]:
        """The codes of the atom literals on the trail."""
        end = 2 * self.n_atoms
        return [lit for lit in self.sat.trail if lit < end]

    def _asserted(self, codes: list[int] | None = None) -> list[Literal]:
        literals = self.low.literals
        return [literals[lit] for lit in (self._asserted_codes() if codes is None else codes)]

    def _decisions(self) -> list[int]:
        return [self.sat.trail[i] for i in self.sat.trail_lim]

    def _trail_taint(self) -> Taint:
        s = self.sat
        t = Taint.SAFE
        for lit in s.trail:
            r = s.reason[lit >> 1]
            if r is not None:
                t = max(t, s.taint[r])
        return t

    def _objective(self, lits: list[Literal], free: np.ndarray | None = None) -> Conjunction:
        """The conjunction of ``lits``; restricted to the literals touching ``free`` variables
        when only those move (the others keep holding at the model)."""
        roots = None
        if free is not None and not free.all():
            roots, touching = self._touching(free)
            lits = [lit for lit in lits if lit.atom in touching]
        return self.low.objective(tuple(lits), roots).with_floor(self.floor)

    def _touching(self, free: np.ndarray) -> tuple[tuple[int, ...] | None, frozenset[int]]:
        """The kernel roots for moving the ``free`` variables (None: the full kernel) and the
        numbers of the atoms depending on some of them."""
        key = free.tobytes()
        hit = self.low.touching.get(key)
        if hit is None:
            atoms = frozenset(np.flatnonzero(self.low.incidence[:, free].any(axis=1)).tolist())
            if 3 * len(atoms) > len(self.low.table.atoms):
                roots = None  # most atoms: the problem's full kernel beats compiling another
            else:
                roots = tuple(sorted({self.low.table.root[i] for i in atoms}))
            hit = (roots, atoms)
            self.low.touching[key] = hit
        return hit

    # the loop -------------------------------------------------------------------------------
    def run(self) -> tuple[Status, np.ndarray | None, float | None]:
        low, sat = self.low, self.sat
        if low.cnf.unsatisfiable:
            return Status.UNSAT, None, None
        climbing = low.utility_root is not None and self.cfg.probe_seeds > 0 and low.n_vars <= CLIMB_VARIABLES
        if climbing:
            found, _ = self._climb(self._probe_points())
            if found is not None:
                self.x = found
            if self.budget.exhausted():  # the usual end of a small query: no search set up
                return self._give_up()
        for c in low.cnf.clauses:
            if not sat.add_clause(c):
                return Status.UNSAT, None, None
        self._evaluate_model()
        if low.utility_root is not None and not climbing and not self.seeds:
            outcome = self._prepare_intervals()  # the utility start stays in the narrowed box
            if outcome is not None:
                return outcome
            self._utility_start()
        while not self.budget.exhausted():
            confl = sat.propagate()
            if confl is not None:
                self.budget.spend()
                if not sat.resolve_conflict(confl):
                    outcome = self._level0_conflict(sat.conflict_taint(confl))
                    if outcome is not None:
                        return outcome
                continue
            codes = self._asserted_codes()
            lits = self._asserted(codes)
            below = self.floor is not None and not self.u >= self.floor
            holds = bool(self.lit_true[codes].all())
            solved = not below and self.node_true[-1] and holds
            if not solved and self._intervals_pending():
                outcome = self._prepare_intervals()
                if outcome is not None:
                    return outcome
                continue
            if below or not holds:
                clause = self._theory(lits)
                if clause is not None:
                    confl = sat.add_conflict_clause(clause[0], clause[1])
                    if confl is None:  # nothing decided: the level-0 facts themselves conflict
                        if clause[1] == Taint.UNSAFE and self.floor is None:
                            # the level-0 facts may rest on unsafe conclusions: drop them (else
                            # the local search simply retries with new seeds)
                            if any(t == Taint.UNSAFE for t in sat.level0_taint):
                                self.counts["unsafe_deletions"] += 1
                                sat.delete_tainted(Taint.UNSAFE)
                            continue
                        outcome = self._level0_conflict(clause[1])
                        if outcome is not None:
                            return outcome
                        continue
                    if not sat.resolve_conflict(confl):
                        outcome = self._level0_conflict(sat.conflict_taint(confl))
                        if outcome is not None:
                            return outcome
                    continue
            if self.node_true[-1]:
                done = self._solution(lits)
                if done is not None:
                    return done
                continue
            self._decide()
        return self._give_up()

    def _utility_start(self) -> None:
        """With a utility and no seeds, start the model at a point of high utility ignoring the
        constraints, so that model-guided decisions choose the propositional cells near it."""
        lo, hi = self.box
        X = np.concatenate([np.clip(self.x, lo, hi)[:, None], self._random(lo, hi, self.cfg.n_seeds - 1)], axis=1)
        obj = self.low.objective((), ())
        bx, _ = ascend_utility(obj, X, lo, hi, np.ones(self.low.n_vars, dtype=bool), self.cfg.rprop,
                               self.budget, max(1, self.cfg.utility_steps // 8))
        if bx is not None:
            self.x = bx
            self._evaluate_model()

    def _probe_points(self) -> np.ndarray:
        """The seeds, the model point, the box's corners (up to ``PROBE_CORNERS`` variables) and
        a Latin-hypercube sample of the box, ``probe_seeds`` points in all (or more)."""
        lo, hi = self.box
        given = [np.clip(s, lo, hi) for s in self.seeds] + [np.clip(self.x, lo, hi)]
        if len(lo) <= PROBE_CORNERS:  # where a utility's optimum often lies
            bits = (np.arange(2 ** len(lo))[:, None] >> np.arange(len(lo))) & 1
            given += list(np.where(bits, hi, lo))
        return np.concatenate([np.array(given).T, self._latin(lo, hi, max(self.cfg.probe_seeds - len(given), 0))],
                              axis=1)

    def _climb(self, X0: np.ndarray) -> tuple[np.ndarray | None, float]:
        """Batched climbing from the points in the columns of ``X0`` (:func:`~cnsmt.refine.climb`)
        above the floor; remembers the point it returns."""
        lo, hi = self.box
        low = self.low
        found, u = climb(low.probe, low.valuation, low.clauses, X0, lo, hi, self.budget, self.cfg.refine_rounds,
                         lambda k: self._latin(lo, hi, k), -np.inf if self.floor is None else self.floor)
        self.climbed = found
        if found is not None:  # checked at once: the climb may have used up the budget
            ok, exact = verified(self.problem, dict(zip(self.problem.names, map(float, found))),
                                 low.table.eq_tolerance)
            if ok:
                self._record(found, exact)
        return found, u

    def _latin(self, lo: np.ndarray, hi: np.ndarray, k: int) -> np.ndarray:
        """``k`` points of a Latin-hypercube sample of the box: each variable's range cut into
        ``k`` strata, one point in each."""
        strata = np.argsort(self.rng.random((len(lo), k)), axis=1) + self.rng.random((len(lo), k))
        return lo[:, None] + (hi - lo)[:, None] * strata / max(k, 1)

    def _give_up(self) -> tuple[Status, np.ndarray | None, float | None]:
        if self.best is not None:
            return Status.SAT, self.best[1], self.best[0]
        return Status.UNKNOWN, None, None

    def _level0_conflict(self, taint: Taint) -> tuple[Status, np.ndarray | None, float | None] | None:
        """A conflict at level 0: UNSAT if it rests on safe clauses only, the end of the
        enumeration if it rests on blocking clauses, otherwise delete unsafe clauses and go on."""
        if self.floor is not None:
            # branch and bound: nothing left can beat the floor (cells the local search could not
            # enter count as empty, as in a satisfiability search that ends on its budget)
            assert self.best is not None
            return Status.SAT, self.best[1], self.best[0]
        if taint == Taint.UNSAFE:
            self.counts["unsafe_deletions"] += 1
            self.sat.delete_tainted(Taint.UNSAFE)
            if self.sat.inconsistent:
                return self._give_up() if self.best is not None else (Status.UNSAT, None, None)
            return None
        if self.best is not None:
            return Status.SAT, self.best[1], self.best[0]
        return Status.UNSAT, None, None

    def _intervals_pending(self) -> bool:
        """Whether level-0 interval propagation (or its repetition under a raised floor) is due.
        It waits until the search needs a theory call or a decision: a probe that finds the
        answer within the budget needs none."""
        return self.ip is not None and (not self.level0_done or self.floor != self.tightened_floor)

    def _prepare_intervals(self) -> tuple[Status, np.ndarray | None, float | None] | None:
        """Run the pending level-0 interval propagation (at level 0: nothing is decided yet, or
        the floor's rise restarted the search). Returns an outcome when it ends the search."""
        if not self.level0_done:
            self.level0_done = True
            if not self._level0_intervals():
                return self._give_up() if self.best is not None else (Status.UNSAT, None, None)
        if self.floor != self.tightened_floor:
            self.tightened_floor = self.floor
            return self._tighten()
        return None

    def _level0_intervals(self) -> bool:
        """Interval propagation in the initialisation phase: narrow the box under the level-0
        literals and turn atoms whose truth the box decides into safe unit clauses."""
        if self.ip is None:
            return True
        if self.sat.propagate() is not None:
            return False
        low = self.low
        lo, hi = self.domain
        key = low.program.param_values.tobytes() + lo.tobytes() + hi.tobytes()
        found = low.level0.get(key)
        if found is None:  # a function of the problem and its binding: computed once for each
            box = self._propagate(self._asserted(), (lo, hi), None, whole=True)
            found = (box, [] if box is None else self._decided_atoms(box))
            low.level0[key] = found
            while len(low.level0) > LEVEL0_CACHE:
                low.level0.popitem(last=False)
        box, decided = found
        if box is None:
            return False
        self.box = box
        for atom, truth in decided:
            if self.sat.val[2 * atom] == 0:
                self.counts["ip_units"] += 1
                if not self.sat.add_clause([2 * atom + (0 if truth else 1)], Taint.SAFE):
                    return False
        return self.sat.propagate() is None

    def _propagate(self, lits: list[Literal], box: tuple[np.ndarray, np.ndarray],
                   floor: float | None, whole: bool = False) -> tuple[np.ndarray, np.ndarray] | None:
        """Interval propagation of ``lits`` (and of the utility floor, if any) in ``box``;
        ``whole``: at level 0, over the plan of every atom, which deciding atoms needs next."""
        assert self.ip is not None
        roots, rlo, rhi = self._root_bounds(lits)
        if floor is not None:
            roots.append(self.low.utility_root)
            rlo.append(floor)
            rhi.append(np.inf)
        if not roots:
            return box
        return self.ip.propagate(box[0], box[1], roots, np.array(rlo), np.array(rhi), whole)

    def _root_bounds(self, lits: list[Literal]) -> tuple[list[int], list[float], list[float]]:
        """The atom roots of ``lits`` and the interval each root must lie in for its literal to
        hold (``m = sign * d + offset >= 0``)."""
        table = self.low.table
        roots, rlo, rhi = [], [], []
        for lit in lits:
            sign, offset, _ = table.params(lit)
            roots.append(table.root[lit.atom])
            if sign > 0:  # d >= -offset
                rlo.append(-offset)
                rhi.append(np.inf)
            else:  # d <= offset
                rlo.append(-np.inf)
                rhi.append(offset)
        return roots, rlo, rhi

    def _literal_boxes(self, codes: list[int], batch: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """The boxes (columns of ``(lo, hi)``) where each of a clause's literals (``codes``)
        can hold on its own, by interval propagation of that literal alone (6.5.3), leaving
        out those that cannot hold in the box; None without interval propagation, when none
        can hold, or when none is narrower than the box. A literal's box depends only on the
        search box and the parameters, so the lowered problem keeps them (with whether the box
        is narrower than the search box), and the literals missing are propagated together with
        those of the other open clauses the decision ranked (``batch``), in one pass."""
        if self.ip is None:
            return None
        low = self.low
        lo, hi = self.box
        key = low.program.param_values.tobytes() + lo.tobytes() + hi.tobytes()
        known = low.literal_boxes.get(key)
        if known is None:
            known = low.literal_boxes[key] = {}
            while len(low.literal_boxes) > LEVEL0_CACHE:
                low.literal_boxes.popitem(last=False)
        missing = np.array(list(dict.fromkeys(c for c in (*codes, *batch.tolist()) if c not in known)), dtype=np.intp)
        if len(missing):
            # a literal propagation cannot narrow (below a sine, say) keeps the whole box
            narrows = self.ip.narrows([low.table.root[c >> 1] for c in missing.tolist()])
            for c in missing[~narrows].tolist():
                known[c] = (lo, hi, False)
            missing = missing[narrows]
        if len(missing):
            roots, rlo, rhi = self._root_bounds([low.literals[c] for c in missing.tolist()])
            blo, bhi, possible = self.ip.literal_boxes(lo, hi, roots, np.array(rlo), np.array(rhi))
            blo, bhi = np.maximum(blo, lo[:, None]), np.minimum(bhi, hi[:, None])
            narrower = (blo > lo[:, None]).any(axis=0) | (bhi < hi[:, None]).any(axis=0)
            for j, c in enumerate(missing.tolist()):
                known[c] = (blo[:, j], bhi[:, j], bool(narrower[j])) if possible[j] else None
        boxes = [known[c] for c in codes if known[c] is not None]
        if not any(b[2] for b in boxes):
            return None  # nowhere, or everywhere: seeds from the whole box
        return np.stack([b[0] for b in boxes], axis=1), np.stack([b[1] for b in boxes], axis=1)

    def _first_feasible(self, asserted: list[Literal], clause: list[Literal], utility: int | None,
                        X: np.ndarray, closing: np.ndarray | None = None) -> bool:
        """Whether some seed (column of ``X``) satisfies ``asserted`` and one literal of
        ``clause``, by one evaluation through the problem's full kernel; if so the model moves
        to the such seed nearest to it (box-scaled distance: the decision stays guided by the
        model, whose neighbourhood an optimisation keeps good), or under a utility floor to the
        one of highest utility, its valuation read from the same evaluation when it can be.
        With ``closing`` (CNF clause numbers), a feasible seed satisfying more of those clauses
        wins over a nearer one."""
        self.budget.spend()
        probe = ConjunctionWithClauses(self.low.table, asserted, [clause], utility_root=utility).with_floor(self.floor)
        with np.errstate(all="ignore"):
            _, ok, V, _ = probe.score(X)
        if not ok.any():
            return False
        shared = probe.block.kernel is self._model_block().kernel
        if self.floor is not None:  # branch and bound: the best utility raises the floor most
            j = int(np.argmax(np.where(ok, probe.block.utility(V), -np.inf)))
        else:
            lo, hi = self.box
            distance = np.sum(((X - self.x[:, None]) / np.maximum(hi - lo, 1e-300)[:, None]) ** 2, axis=0)
            if closing is not None and shared:
                closed = self._clauses_true(closing, self._model_block().memberships_of(V)[2])
                j = int(np.lexsort((np.where(ok, distance, np.inf), -np.where(ok, closed, -1)))[0])
            else:
                j = int(np.argmin(np.where(ok, distance, np.inf)))
        self.x = X[:, j].copy()
        self._evaluate_model(V[:, j: j + 1] if shared else None)
        return True

    def _unsettled(self, ci: int, val: np.ndarray) -> tuple[list[list[Literal]], list[list[Literal]]]:
        """The CNF clauses other than ``ci`` that the assignment ``val`` leaves to the model (no
        true assigned literal), each as its unassigned literals: those the model satisfies,
        which a move could break, and those still open. Clauses with an unassigned auxiliary
        literal are left out: their truth rests on Tseitin gates, not on atoms alone."""
        L = self.clause_lits
        v = val[L]
        unassigned = v == 0
        model_true = (self._literal_truth(self.atom_true)[L] & unassigned).any(axis=1)
        keep = unassigned.any(axis=1) & ~(v == 1).any(axis=1) & ~(unassigned & ((L >> 1) >= self.n_atoms)).any(axis=1)
        keep[ci] = False
        literals = self.low.literals

        def clauses(rows: np.ndarray) -> list[list[Literal]]:
            flat = [literals[c] for c in L[rows][unassigned[rows]].tolist()]  # clause by clause
            ends = np.cumsum(unassigned[rows].sum(axis=1)).tolist()
            return [flat[a:b] for a, b in zip([0, *ends[:-1]], ends)]
        return clauses(keep & model_true), clauses(keep & ~model_true)

    def _guarded_search(self, ci: int, val: np.ndarray, clause: list[Literal], utility: int | None,
                        free: np.ndarray) -> SearchResult | None:
        """Rprop on the asserted literals, the decision's ``clause`` (CNF clause ``ci``) and
        every clause the model satisfies that the move could break (:meth:`_unsettled`), all
        variables free (to repair what the clause's variables break), for at most
        ``guard_steps`` steps from ``guard_seeds`` seeds around the model. On success the
        decision closes its clause and opens none, where a search holding only the asserted
        literals often breaks others that the next decisions must close again (at 3-SAT-sine
        ratio 3, 14-24 decisions per instance instead of 1). Until such an attempt has
        failed once in this call, the same search first also has to close every other open
        clause: where the formula is loose, one search then finishes it (as the GSolver's
        batched search over the whole formula does at low clause ratios), and where it is not,
        the attempt costs at most ``guard_steps`` steps once.

        None when it does not run: nothing to guard, or this call's guarded searches have failed
        more than ``GUARD_SLACK`` times beyond their successes (a formula too tight for them,
        where the focused searches do better)."""
        c = self.counts
        failures = c["guarded_failures"]
        if not self.cfg.guard_seeds or failures > c["guarded_searches"] - failures + GUARD_SLACK:
            return None
        guarded, opened = self._unsettled(ci, val)
        if not guarded:
            return None
        lo, hi = self.box
        asserted = self._asserted()
        c["guarded_searches"] += 1
        # the model, and points around it moving only the clause's (``free``) variables, within
        # cubes whose half-widths halve from half the box's, seed by seed: wide moves reach the
        # clause's far disjuncts, narrow ones keep the guarded clauses holding from the start
        k = self.cfg.guard_seeds
        x = np.clip(self.x, lo, hi)
        G = np.repeat(x[:, None], k, axis=1)
        radius = (hi - lo)[:, None] / 2 * 0.5 ** (np.arange(k) % GUARD_SCALES)
        around = np.clip(x[:, None] + radius * (2 * self.rng.random((len(x), k)) - 1), lo[:, None], hi[:, None])
        G[free, 1:] = around[free, 1:]
        free_all = np.ones(self.low.n_vars, dtype=bool)
        if opened and not c["whole_failures"]:
            # first the boldest move: every open clause at once (at most one failure per call)
            whole = ConjunctionWithClauses(self.low.table, asserted, [clause, *guarded, *opened],
                                           utility_root=utility).with_floor(self.floor)
            res = rprop(whole, G.copy(), lo, hi, free_all, self.cfg.guard_rprop, self.budget)
            c["ls_steps"] += res.steps
            if res.solution is not None or self.budget.exhausted():
                return res
            c["whole_failures"] += 1
        obj = ConjunctionWithClauses(self.low.table, asserted, [clause, *guarded], utility_root=utility).with_floor(self.floor)
        res = rprop(obj, G, lo, hi, free_all, self.cfg.guard_rprop, self.budget)
        c["ls_steps"] += res.steps
        if res.solution is None:
            c["guarded_failures"] += 1
        return res

    def _clauses_true(self, clauses: np.ndarray, holds: np.ndarray) -> np.ndarray:
        """Per seed, how many of the CNF ``clauses`` a literal on an atom satisfies, from every
        atom's truth per seed (``holds``, atoms x seeds)."""
        return self._literal_truth(holds)[self.clause_lits[clauses]].any(axis=1).sum(axis=0)

    def _literal_truth(self, atoms: np.ndarray) -> np.ndarray:
        """The truth of every literal code (rows; auxiliary literals and the clause padding
        false) from the atoms' truth (rows, and optionally a column per seed)."""
        n = self.n_atoms
        out = np.zeros((2 * self.low.cnf.n_vars + 2, *atoms.shape[1:]), dtype=bool)
        out[0 : 2 * n : 2] = atoms
        out[1 : 2 * n : 2] = ~atoms
        return out

    def _joint_seeds(self, probe: np.ndarray, free: np.ndarray, ci: int, ranked: np.ndarray,
                     val: np.ndarray) -> np.ndarray | None:
        """Copies of the probe's seeds (all but the model) in which further open clauses of
        ``ranked`` move too, each on variables that neither clause ``ci`` (``free``) nor
        another moved clause touches, into the boxes of its literals in turn, staggered by
        clause (so that clauses with the same literal boxes, such as robots choosing among the
        same locations, try different ones in one seed). One evaluation then may close several
        variable-disjoint clauses, which sequential decisions would close one per decision.
        None when no other clause can move."""
        low = self.low
        taken = free.copy()
        J = probe[:, 1:].copy()
        none = np.zeros(0, dtype=np.intp)
        moved = 0
        for c in ranked.tolist():
            if taken.all():
                break
            if c == ci:
                continue
            codes = [lit for lit in low.cnf.clauses[c] if val[lit] == 0]
            if not codes or any((lit >> 1) >= self.n_atoms for lit in codes):
                continue
            mask = low.incidence[[lit >> 1 for lit in codes]].any(axis=0)
            if (mask & taken).any():
                continue
            boxes = self._literal_boxes(codes, none)
            if boxes is None:
                continue
            taken |= mask
            moved += 1
            pick = (np.arange(J.shape[1]) + moved) % boxes[0].shape[1]
            slo, shi = boxes[0][:, pick], boxes[1][:, pick]
            J[mask] = (slo + (shi - slo) * self.rng.random(slo.shape))[mask]
        return J if moved else None

    def _refuted(self, asserted: list[Literal], clause: list[Literal], mask: np.ndarray) -> bool:
        """Whether interval propagation proves that no point moving only the ``mask``
        variables (the others staying at the model) satisfies ``asserted`` and some literal of
        ``clause`` (6.5.3 used on the search's own question): each literal propagated with the
        asserted ones, all in one batched pass of private cone copies (narrowing the box by the
        asserted literals first and testing the literals in what is left refutes far less, as
        the bounds must flow both ways). A local search over those variables must then fail,
        and the clause search moves every variable at once instead of spending its focused
        attempts first (in a chain, only the links next to the base can reach it, and moving
        them alone cannot)."""
        assert self.ip is not None
        self.budget.spend()
        lo, hi = self.box
        x = np.clip(self.x, lo, hi)
        shared, slo, shi = self._root_bounds(asserted)
        if self.floor is not None:
            shared.append(self.low.utility_root)
            slo.append(self.floor)
            shi.append(np.inf)
        roots, rlo, rhi = self._root_bounds(clause)
        possible = self.ip.each_with(np.where(mask, lo, x), np.where(mask, hi, x), shared, np.array(slo),
                                     np.array(shi), roots, np.array(rlo), np.array(rhi), REFUTE_ROUNDS)
        return not possible.any()

    def _clause_seeds(self, boxes: tuple[np.ndarray, np.ndarray] | None, mask: np.ndarray, n_seeds: int) -> np.ndarray:
        """Seeds for a clause search moving the ``mask`` variables: the model point, then points
        drawn in turn inside each literal's box (:meth:`_literal_boxes`), so that every disjunct
        gets seeds near it, or inside the whole box."""
        lo, hi = self.box
        X = np.repeat(np.clip(self.x, lo, hi)[:, None], n_seeds, axis=1)
        if boxes is None:
            X[mask, 1:] = self._random(lo, hi, n_seeds - 1)[mask]
            return X
        pick = np.arange(n_seeds - 1) % boxes[0].shape[1]
        slo, shi = boxes[0][:, pick], boxes[1][:, pick]
        X[mask, 1:] = (slo + (shi - slo) * self.rng.random(slo.shape))[mask]
        return X

    def _decided_atoms(self, box: tuple[np.ndarray, np.ndarray]) -> list[tuple[int, bool]]:
        """Atoms whose truth is the same everywhere in ``box`` (collapsed intervals, 6.5.3)."""
        assert self.ip is not None
        roots = list(self.low.table.root)
        if not roots:
            return []
        L, H = self.ip.ranges(box[0], box[1], roots)
        table = self.low.table
        r = np.array(roots, dtype=np.intp)
        lo, hi = L[r], H[r]
        # a positive literal holds where m = sign * d + offset > 0 (>= 0 if not strict): the
        # atom is true in the whole box when its positive literal holds at both ends of d's
        # range, false when its negation does
        pos, neg = slice(0, None, 2), slice(1, None, 2)

        def everywhere(codes: slice) -> np.ndarray:
            sign, offset, strict = table.code_sign[codes], table.code_offset[codes], table.code_strict[codes]
            worst = np.minimum(sign * lo, sign * hi) + offset
            return np.where(strict, worst > 0, worst >= 0)

        true, false = everywhere(pos), everywhere(neg)
        return [(int(i), bool(true[i])) for i in np.flatnonzero(true | false)]

    # theory -----------------------------------------------------------------------------------
    def _theory(self, lits: list[Literal]) -> tuple[list[int], Taint] | None:
        """Find a point satisfying ``lits``; None on success, else the conflict clause to learn."""
        low = self.low
        blame = [lit ^ 1 for lit in self._decisions()]
        box = self.box
        if self.ip is not None:
            self.budget.spend()
            narrowed = self._propagate(lits, box, self.floor)
            if narrowed is None:
                self.counts["ip_conflicts"] += 1
                return blame, self._trail_taint()
            box = narrowed
        lo, hi = box
        x0 = np.clip(self.x, lo, hi)
        violated = [lit for lit in lits if not self._literal_holds(lit)]
        free = low.incidence[[lit.atom for lit in violated]].any(axis=0)
        attempts: list[np.ndarray] = []
        if free.any() and not free.all():
            attempts.append(free)
        attempts += [np.ones(low.n_vars, dtype=bool)] * (1 + self.cfg.restarts)
        self.counts["ls_calls"] += 1
        for k, mask in enumerate(attempts):
            S = self.cfg.n_seeds
            X = np.repeat(x0[:, None], S, axis=1)
            rand = self._random(lo, hi, S - 1)
            X[mask, 1:] = rand[mask]
            if mask.all():
                for j, s in enumerate(self.seeds[: S - 1]):
                    X[:, 1 + j] = np.clip(s, lo, hi)
                if k > 0 and attempts[k - 1].all():
                    X[:, 0] = rand[:, 0]  # a true restart: the model point already failed
            res = rprop(self._objective(lits, mask), X, lo, hi, mask, self.cfg.rprop, self.budget)
            self.counts["ls_steps"] += res.steps
            if res.solution is not None:
                self.x = res.solution
                self._evaluate_model()
                return None
            if self.budget.exhausted():
                break
        self.counts["theory_conflicts"] += 1
        return blame, Taint.UNSAFE

    # decisions ----------------------------------------------------------------------------------
    def _decide(self) -> None:
        sat, low = self.sat, self.low
        n_atoms = self.n_atoms
        val = np.array(sat.val + [-1, -1], dtype=np.int8)
        # model truth of every literal: atoms from the model point, auxiliaries from their gates
        model = self._literal_truth(self.atom_true)
        if low.cnf.aux_nodes:
            gates = self.node_true[np.array(low.cnf.aux_nodes, dtype=np.intp)]
            model[2 * n_atoms : 2 * low.cnf.n_vars : 2] = gates
            model[2 * n_atoms + 1 : 2 * low.cnf.n_vars : 2] = ~gates
        true_now = (val == 1) | ((val == 0) & model)
        open_mask = ~true_now[self.clause_lits].any(axis=1)
        open_clauses = np.flatnonzero(open_mask)
        best_lit, best_clause = None, -1
        if len(open_clauses):
            # how many open clauses each literal would close (a Jeroslow-Wang-like count)
            counts = np.bincount(self.clause_lits[open_clauses].ravel(), minlength=len(true_now))
            # the unassigned literals of the first 64 open clauses, ranked by (on an atom, count,
            # membership at the model (NaN last), VSIDS activity), the first of equals winning
            shown = self.clause_lits[open_clauses[:64]]
            lits = shown.ravel()
            owner = np.repeat(open_clauses[:64], shown.shape[1])
            keep = val[lits] == 0
            lits, owner = lits[keep], owner[keep]
            if len(lits):
                v = lits >> 1
                on_atom = v < n_atoms
                m = self.m[np.minimum(v, n_atoms - 1)]
                m = np.where(on_atom, np.fmax(np.where(lits & 1, -m, m), -np.inf), 0.0)
                act = np.asarray(sat.activity)[v]
                j = int(np.lexsort((-np.arange(len(lits)), act, m, counts[lits], on_atom))[-1])
                best_lit, best_clause = int(lits[j]), int(owner[j])
        if best_lit is not None:
            found = self._clause_search(best_clause, val, counts, distinct(lits[on_atom])[0], open_clauses[:64])
            if found is not None:
                best_lit = found
        if best_lit is None:
            v = sat.pick_branch_var()
            if v is None:  # everything assigned yet the model fails the formula: blame decisions
                clause = [lit ^ 1 for lit in self._decisions()]
                confl = sat.add_conflict_clause(clause, Taint.UNSAFE)
                if confl is not None and not sat.resolve_conflict(confl):
                    sat.delete_tainted(Taint.UNSAFE)
                return
            truth = bool(model[2 * v])
            best_lit = 2 * v + (0 if truth else 1)
        sat.decide(best_lit)

    def _clause_search(self, ci: int, val: np.ndarray, counts: np.ndarray, batch: np.ndarray,
                       ranked: np.ndarray) -> int | None:
        """Local search for a point satisfying the asserted literals and the open clause ``ci``
        (sum-based conjunction with the clause's ``max``), moving only the clause's variables
        (for a clause interval reasoning cannot aim at, first a guarded search moving all of
        them, see :meth:`_guarded_search`). On success the model moves there and the clause literal now true is returned: deciding it
        costs the theory nothing. Lets the local search, not the order of literals, pick which
        disjunct is reachable. ``batch``: the literal codes and ``ranked`` the open clauses the
        decision ranked (their literal boxes are computed together; the first probe may close
        several of them, see :meth:`_joint_seeds`)."""
        low = self.low
        clause = low.cnf.clauses[ci]
        cand = [lit for lit in clause if val[lit] == 0]
        if not cand or any((lit >> 1) >= self.n_atoms for lit in cand):
            return None
        top = max(counts[lit] for lit in cand)  # only literals closing the most open clauses
        cand = [lit for lit in cand if counts[lit] == top]
        free = low.incidence[[lit >> 1 for lit in cand]].any(axis=0)
        roots, touching = self._touching(free)
        asserted = [lit for lit in self._asserted() if lit.atom in touching]
        # the utility joins the kernel only when a floor needs it
        utility = None if self.floor is None else low.utility_root
        clause_lits = [low.literals[lit] for lit in cand]
        lo, hi = self.box
        self.counts["clause_searches"] += 1
        S = self.cfg.clause_seeds
        everything = np.ones(low.n_vars, dtype=bool)
        # retries: more seeds for the same variables, and all variables (a disjunct may be
        # reachable only if variables it does not mention move too, as in a chain); when the
        # clause already moves most variables, moving all of them is the likelier cure
        wide = (4 * S, free)
        retries = [(S, everything), wide] if 2 * free.sum() >= len(free) else [wide, (S, everything)]
        boxes = self._literal_boxes(cand, batch)
        # at least one seed per literal box: the probe below tries each disjunct
        X = self._clause_seeds(boxes, free, S if boxes is None else max(S, 1 + boxes[0].shape[1]))
        # seeds inside the literals' boxes often satisfy the clause at once: one evaluation
        # through the problem's kernel then spares generating the clause's own
        # (the model point and one seed per literal box: the full kernel is dear per seed)
        probe = None if boxes is None else X[:, : 1 + boxes[0].shape[1]]
        # joint seeds only for satisfaction: with a utility, the model's neighbourhood (started
        # at high utility, or the incumbent's) is worth more than closing clauses elsewhere
        joint = None if probe is None or low.utility_root is not None else self._joint_seeds(probe, free, ci, ranked, val)
        probed = asserted
        if joint is not None:  # seeds moving other clauses' variables too must hold every asserted literal
            probed, probe = self._asserted(), np.concatenate([probe, joint], axis=1)
        if not (probe is not None
                and self._first_feasible(probed, clause_lits, utility, probe, None if joint is None else ranked)):
            plan = [(S, free)] + retries
            # the literals' boxes hold no feasible seed: worth asking whether any point moving
            # only the clause's variables can do
            refuted = probe is not None and not free.all() and self._refuted(asserted, clause_lits, free)
            if refuted:
                self.counts["ip_refutations"] += 1
                plan = [(S, everything)]
            # a clause no interval reasoning can aim at (its literals reach the variables only
            # through sin, cos or tan: no literal box, with or without propagation) is searched
            # for blind: keep what the model satisfies (see :meth:`_guarded_search`)
            aimless = not low.intervals.narrows([low.table.root[lit >> 1] for lit in cand]).any()
            res = self._guarded_search(ci, val, clause_lits, utility, free) if aimless and not refuted else None
            if res is not None and (res.solution is not None or self.budget.exhausted()):
                plan = []
            for attempt, (n_seeds, mask) in enumerate(plan):
                if mask is everything:
                    if free.all():
                        continue
                    obj = ConjunctionWithClauses(low.table, self._asserted(), [clause_lits],
                                                 utility_root=utility).with_floor(self.floor)
                elif attempt == 0:
                    obj = ConjunctionWithClauses(low.table, asserted, [clause_lits], roots, utility).with_floor(self.floor)
                if attempt or mask is everything:
                    X = self._clause_seeds(boxes, mask, n_seeds)
                res = rprop(obj, X, lo, hi, mask, self.cfg.rprop, self.budget)
                self.counts["ls_steps"] += res.steps
                if res.solution is not None or self.budget.exhausted():
                    break
            if res is None or res.solution is None:
                return None
            self.x = res.solution
            self._evaluate_model()
        holding = [lit for lit in cand if self._literal_holds(low.literals[lit])]
        if not holding:
            return None
        return max(holding, key=lambda lit: (self.m[lit >> 1] * (1 if not lit & 1 else -1), -lit))

    # solutions ----------------------------------------------------------------------------------
    def _solution(self, lits: list[Literal]) -> tuple[Status, np.ndarray | None, float | None] | None:
        """The model satisfies the formula: check it exactly; optimise and block when there is a
        utility. Returns the final outcome, or None to continue the search."""
        low = self.low
        self.budget.spend()  # every exact check is work: a loop of rejected points must end
        point = dict(zip(self.problem.names, map(float, self.x)))
        ok, utility = verified(self.problem, point, low.table.eq_tolerance)
        if low.utility_root is not None and not (utility is not None and np.isfinite(utility)):
            ok = False  # the utility is undefined here (a NaN): not a solution of the optimisation,
            # as for GSolver, so the search goes on elsewhere and ends UNKNOWN if it finds no other
        if not ok:  # rounding at a boundary: treat as a theory failure of this assignment
            self.counts["theory_conflicts"] += 1
            clause = [lit ^ 1 for lit in self._decisions()]
            confl = self.sat.add_conflict_clause(clause, Taint.UNSAFE)
            self.x = self._random(*self.box, 1)[:, 0]
            self._evaluate_model()
            if confl is not None and not self.sat.resolve_conflict(confl):
                return self._level0_conflict(Taint.UNSAFE)
            return None
        self.counts["solutions"] += 1
        if low.utility_root is None:
            return Status.SAT, self.x.copy(), None
        self._record(self.x, utility)
        if low.n_vars <= CLIMB_VARIABLES:
            if self.climbed is None or not np.array_equal(self.climbed, self.x):
                lo, hi = self.box
                self._climb(np.concatenate([self.x[:, None], self._latin(lo, hi, CANDIDATES - 1)], axis=1))
            assert self.best is not None
            self.x = self.best[1].copy()  # the search goes on from the best point
            self._evaluate_model()
            self._raise_floor()
            return None
        # the dissertation's enumeration: improve within this propositional cell (the asserted
        # literals plus the literals of the atoms the model currently relies on), then block it
        cell = list(dict.fromkeys(lits + [Literal(i, bool(t)) for i, t in enumerate(self.atom_true)
                                          if self.sat.val[2 * i] == 0]))
        obj = self._objective(cell)
        X = np.repeat(self.x[:, None], self.cfg.n_seeds, axis=1)
        bx, _ = ascend_utility(obj, X, self.box[0], self.box[1], np.ones(low.n_vars, dtype=bool), self.cfg.rprop,
                               self.budget, self.cfg.utility_steps)
        if bx is not None:
            p = dict(zip(self.problem.names, map(float, bx)))
            ok, u = verified(self.problem, p, low.table.eq_tolerance)
            if ok:
                self._record(bx, u)
        for lit in cell:  # block the cell: assert the literals it rests on, exclude the decisions
            code = 2 * lit.atom + (0 if lit.positive else 1)
            if self.sat.val[code] == 0:
                self.sat.decide(code)
                if self.sat.propagate() is not None:
                    break
        clause = [lit ^ 1 for lit in self._decisions()]
        confl = self.sat.add_conflict_clause(clause, Taint.BLOCKING)
        if confl is None or not self.sat.resolve_conflict(confl):
            return self._level0_conflict(Taint.BLOCKING if confl is not None else Taint.SAFE)
        return None

    def _raise_floor(self) -> None:
        """Branch and bound (6.5.5): from now on a solution must beat the best by the utility
        tolerance. The floor, not a blocking clause, excludes what was found, so a better point of
        the same propositional cell stays reachable; every theory call and clause search takes
        the floor as one more literal, and the search restarts from level 0, where interval
        propagation of the floor is due (:meth:`_tighten`)."""
        assert self.best is not None
        best = self.best[0]
        self.floor = best + self.cfg.utility_tolerance * (1.0 + abs(best))
        self.sat.backtrack(0)

    def _tighten(self) -> tuple[Status, np.ndarray | None, float | None] | None:
        """Interval propagation of the floor at level 0: it narrows the box for all later theory
        calls and turns the atoms it decides into unit clauses (tainted *blocking*: valid while
        the floor holds, and it only rises). An empty box ends the search: nothing can improve
        on the best."""
        assert self.best is not None
        sat = self.sat
        self.budget.spend()
        box = self._propagate(self._asserted(), self.domain, self.floor, whole=True)
        if box is None:
            return Status.SAT, self.best[1], self.best[0]
        self.box = box
        for atom, truth in self._decided_atoms(box):
            if sat.val[2 * atom] == 0:
                self.counts["bound_units"] += 1
                if not sat.add_clause([2 * atom + (0 if truth else 1)], Taint.BLOCKING):
                    return Status.SAT, self.best[1], self.best[0]
        return None

    def _record(self, x: np.ndarray, utility: float | None) -> None:
        if utility is None or not np.isfinite(utility):
            return
        if self.best is None or utility > self.best[0]:
            self.best = (float(utility), x.copy())
