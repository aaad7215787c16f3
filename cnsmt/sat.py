"""CDCL SAT core (6.5.2), usable alone: ``python -m cnsmt.sat FILE.cnf``.

MiniSat-style conflict-driven clause learning: two watched literals per clause (Chaff), first-UIP
conflict analysis (GRASP), VSIDS decisions with decaying variable activities and phase saving,
and reduction of the learned-clause database every ``reduce_interval`` decisions once it exceeds
a threshold, removing the least active learned clauses whose activity decays over time.

Clause origins (8.2): every clause carries a *taint*. Problem clauses and clauses learned from
interval propagation are ``SAFE``; clauses excluding an already-found solution during optimisation
are ``BLOCKING``; clauses from the incomplete local search are ``UNSAFE``. A learned clause, and a
literal implied at level 0, inherit the highest taint of everything they were derived from. A
conflict at level 0 is a proof of unsatisfiability only if its derivation is ``SAFE``; otherwise
the SMT loop deletes the tainted clauses and starts over instead of answering a false UNSAT.

Literals are integers: variable ``v`` (0-based) is ``2v`` positive and ``2v + 1`` negative.
"""

from __future__ import annotations

import argparse
import enum
import heapq
import random
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path


class Taint(enum.IntEnum):
    """Origin of a clause, ordered by how much a conclusion drawn from it can be trusted."""

    SAFE = 0
    BLOCKING = 1
    UNSAFE = 2


def lit_of(dimacs: int) -> int:
    """The literal of a DIMACS integer (``3`` -> ``4``, ``-3`` -> ``5``)."""
    return 2 * (abs(dimacs) - 1) + (dimacs < 0)


def dimacs_of(lit: int) -> int:
    """The DIMACS integer of a literal."""
    return -((lit >> 1) + 1) if lit & 1 else (lit >> 1) + 1


class CDCL:
    """A CDCL solver. Add clauses with :meth:`add_clause`, then :meth:`solve`; or drive the search
    step by step (:meth:`propagate`, :meth:`resolve_conflict`, :meth:`decide`) as the SMT loop does."""

    def __init__(self, n_vars: int = 0, *, seed: int = 0, var_decay: float = 0.95,
                 clause_decay: float = 0.999, reduce_interval: int = 1000, max_learnts: int = 2000) -> None:
        self._rng = random.Random(seed)
        self.var_decay = var_decay
        self.clause_decay = clause_decay
        self.reduce_interval = reduce_interval
        self.max_learnts = max_learnts
        self.clauses: list[list[int] | None] = []
        self.taint: list[Taint] = []
        self.learnt: list[bool] = []
        self.cla_activity: list[float] = []
        self.cla_inc = 1.0
        self.watches: list[list[int]] = []
        self.val: list[int] = []  # per literal: 1 true, -1 false, 0 unassigned
        self.level: list[int] = []
        self.reason: list[int | None] = []
        self.level0_taint: list[Taint] = []
        self.activity: list[float] = []
        self.phase: list[bool] = []
        self.var_inc = 1.0
        self._heap: list[tuple[float, int]] = []
        self.trail: list[int] = []
        self.trail_lim: list[int] = []
        self.qhead = 0
        self.units: list[int] = []  # clause ids of unit clauses, re-asserted after a reset
        self.inconsistent = False
        self.decisions = 0
        self.conflicts = 0
        self.propagations = 0
        self.reductions = 0
        for _ in range(n_vars):
            self.new_var()

    # variables ------------------------------------------------------------------------------
    @property
    def n_vars(self) -> int:
        return len(self.level)

    def new_var(self) -> int:
        v = self.n_vars
        self.val += [0, 0]
        self.watches += [[], []]
        self.level.append(-1)
        self.reason.append(None)
        self.level0_taint.append(Taint.SAFE)
        # tiny random initial activities break ties without favouring low indices
        self.activity.append(self._rng.random() * 1e-6)
        self.phase.append(False)
        heapq.heappush(self._heap, (-self.activity[v], v))
        return v

    @property
    def decision_level(self) -> int:
        return len(self.trail_lim)

    def value(self, lit: int) -> int:
        return self.val[lit]

    # clauses --------------------------------------------------------------------------------
    def add_clause(self, lits: Iterable[int], taint: Taint = Taint.SAFE) -> bool:
        """Add a clause at decision level 0. Returns False if the formula became inconsistent."""
        if self.decision_level != 0:
            raise RuntimeError("add_clause is for level 0; theory clauses go through add_conflict_clause")
        clause: list[int] = []
        for lit in lits:
            if lit < 0 or (lit >> 1) >= self.n_vars:
                raise ValueError(f"literal {lit} names no variable (the solver has {self.n_vars})")
            if lit ^ 1 in clause:
                return True  # tautology
            if lit not in clause:
                clause.append(lit)
        if any(self.val[lit] == 1 and self.level[lit >> 1] == 0 and self.level0_taint[lit >> 1] <= taint
               for lit in clause):
            return True
        if not clause:
            self.inconsistent = True
            return False
        ci = self._store(clause, taint, learnt=False)
        if len(clause) == 1:
            self.units.append(ci)
            lit = clause[0]
            if self.val[lit] == -1:
                self.inconsistent = self.level0_taint[lit >> 1] == Taint.SAFE and taint == Taint.SAFE
                return False
            if self.val[lit] == 0:
                self._enqueue(lit, ci)
            return True
        self._order_watches(clause)
        self._watch(ci)
        if self.val[clause[0]] == -1:  # every literal is false at level 0
            self.inconsistent = taint == Taint.SAFE and all(
                self.level0_taint[q >> 1] == Taint.SAFE for q in clause)
            return False
        if self.val[clause[0]] == 0 and self.val[clause[1]] == -1:
            self._enqueue(clause[0], ci)
        return True

    def _store(self, clause: list[int], taint: Taint, learnt: bool) -> int:
        self.clauses.append(clause)
        self.taint.append(taint)
        self.learnt.append(learnt)
        self.cla_activity.append(0.0)
        return len(self.clauses) - 1

    def _watch(self, ci: int) -> None:
        c = self.clauses[ci]
        assert c is not None
        self.watches[c[0]].append(ci)
        self.watches[c[1]].append(ci)

    def _order_watches(self, clause: list[int]) -> None:
        """Put the two best literals first: true or unassigned before false, high level first."""
        def rank(lit: int) -> tuple[int, int]:
            v = self.val[lit]
            return (0 if v != -1 else 1, -self.level[lit >> 1] if v == -1 else 0)
        clause.sort(key=rank)

    def add_conflict_clause(self, lits: Sequence[int], taint: Taint) -> int | None:
        """Add a clause that is false under the current assignment (a theory conflict) and return
        its id for :meth:`resolve_conflict`; None when it is empty (nothing to learn from)."""
        clause = list(dict.fromkeys(lits))
        if not clause:
            return None
        ci = self._store(clause, taint, learnt=True)
        if len(clause) == 1:
            self.units.append(ci)
        else:
            self._order_watches(clause)
            self._watch(ci)
        return ci

    # assignment -----------------------------------------------------------------------------
    def _enqueue(self, lit: int, reason: int | None) -> None:
        v = lit >> 1
        self.val[lit] = 1
        self.val[lit ^ 1] = -1
        self.level[v] = self.decision_level
        self.reason[v] = reason
        if self.decision_level == 0:
            t = Taint.SAFE
            if reason is not None:
                t = self.taint[reason]
                c = self.clauses[reason]
                assert c is not None
                for q in c:
                    if q != lit:
                        t = max(t, self.level0_taint[q >> 1])
            self.level0_taint[v] = t
        self.trail.append(lit)

    def decide(self, lit: int) -> None:
        """Open a new decision level and assign ``lit`` true."""
        if self.val[lit] != 0:
            raise ValueError(f"decision literal {lit} is already assigned")
        self.decisions += 1
        self.trail_lim.append(len(self.trail))
        self._enqueue(lit, None)
        if self.decisions % self.reduce_interval == 0:
            self.reduce_db()

    def backtrack(self, level: int) -> None:
        """Undo every assignment above ``level``."""
        if self.decision_level <= level:
            return
        start = self.trail_lim[level]
        for lit in self.trail[start:]:
            v = lit >> 1
            self.val[lit] = 0
            self.val[lit ^ 1] = 0
            self.reason[v] = None
            self.level[v] = -1
            self.phase[v] = not (lit & 1)
            heapq.heappush(self._heap, (-self.activity[v], v))
        del self.trail[start:]
        del self.trail_lim[level:]
        self.qhead = len(self.trail)

    def propagate(self) -> int | None:
        """Unit propagation over the watched literals; the id of a conflicting clause, or None."""
        trail, val, clauses, watches = self.trail, self.val, self.clauses, self.watches
        while self.qhead < len(trail):
            p = trail[self.qhead]
            self.qhead += 1
            self.propagations += 1
            fl = p ^ 1
            ws = watches[fl]
            kept: list[int] = []
            i, n = 0, len(ws)
            while i < n:
                ci = ws[i]
                i += 1
                c = clauses[ci]
                if c is None:
                    continue
                if c[0] == fl:
                    c[0], c[1] = c[1], fl
                first = c[0]
                if val[first] == 1:
                    kept.append(ci)
                    continue
                for k in range(2, len(c)):
                    lk = c[k]
                    if val[lk] != -1:
                        c[1], c[k] = lk, fl
                        watches[lk].append(ci)
                        break
                else:
                    kept.append(ci)
                    if val[first] == -1:
                        kept.extend(ws[i:])
                        watches[fl] = kept
                        self.qhead = len(trail)
                        return ci
                    self._enqueue(first, ci)
            watches[fl] = kept
        return None

    # conflicts ------------------------------------------------------------------------------
    def _analyze(self, confl: int) -> tuple[list[int], int, Taint]:
        """First-UIP learning: the learned clause (asserting literal first), the backjump level and
        the clause's taint."""
        seen = set()
        learnt: list[int] = [0]
        path = 0
        p: int | None = None
        idx = len(self.trail) - 1
        cur = self.decision_level
        taint = self.taint[confl]
        c_id: int | None = confl
        while True:
            assert c_id is not None
            c = self.clauses[c_id]
            assert c is not None
            if self.learnt[c_id]:
                self._bump_clause(c_id)
            for q in c if p is None else c[1:]:
                v = q >> 1
                if v in seen:
                    continue
                lv = self.level[v]
                if lv > 0:
                    seen.add(v)
                    self._bump_var(v)
                    if lv >= cur:
                        path += 1
                    else:
                        learnt.append(q)
                else:
                    taint = max(taint, self.level0_taint[v])
            while (self.trail[idx] >> 1) not in seen:
                idx -= 1
            p = self.trail[idx]
            idx -= 1
            v = p >> 1
            seen.discard(v)
            path -= 1
            if path == 0:
                break
            # a reason clause lists its implied literal first (propagation keeps it there)
            c_id = self.reason[v]
            assert c_id is not None
            taint = max(taint, self.taint[c_id])
        learnt[0] = p ^ 1
        if len(learnt) == 1:
            return learnt, 0, taint
        k = max(range(1, len(learnt)), key=lambda i: self.level[learnt[i] >> 1])
        learnt[1], learnt[k] = learnt[k], learnt[1]
        return learnt, self.level[learnt[1] >> 1], taint

    def resolve_conflict(self, confl: int) -> bool:
        """Learn from a conflicting clause and backjump. False if the conflict is at level 0."""
        self.conflicts += 1
        c = self.clauses[confl]
        assert c is not None
        top = max(self.level[q >> 1] for q in c)
        if top < self.decision_level:
            self.backtrack(top)  # a theory clause may be false already below the current level
        if self.decision_level == 0:
            return False
        learnt, back, taint = self._analyze(confl)
        self.backtrack(back)
        ci = self._store(learnt, taint, learnt=True)
        if len(learnt) == 1:
            self.units.append(ci)
        else:
            self._watch(ci)
        self._bump_clause(ci)
        self._enqueue(learnt[0], ci)
        self.var_inc /= self.var_decay
        self.cla_inc /= self.clause_decay
        return True

    def conflict_taint(self, confl: int) -> Taint:
        """The taint of a level-0 conflict: what the proof of inconsistency rests on."""
        c = self.clauses[confl]
        assert c is not None
        return max([self.taint[confl]] + [self.level0_taint[q >> 1] for q in c])

    def delete_tainted(self, at_least: Taint) -> int:
        """Delete every clause with taint >= ``at_least`` and restart from level 0 with the rest.
        Returns how many were deleted. Level-0 assignments are recomputed from the kept units."""
        self.backtrack(0)
        deleted = 0
        for ci, c in enumerate(self.clauses):
            if c is not None and self.taint[ci] >= at_least:
                self.clauses[ci] = None
                deleted += 1
        self.units = [ci for ci in self.units if self.clauses[ci] is not None]
        for lit in self.trail:
            v = lit >> 1
            self.val[lit] = self.val[lit ^ 1] = 0
            self.reason[v] = None
            self.level[v] = -1
            heapq.heappush(self._heap, (-self.activity[v], v))
        self.trail.clear()
        self.qhead = 0
        for w in self.watches:
            w[:] = [ci for ci in w if self.clauses[ci] is not None]
        self.inconsistent = False
        for ci in self.units:
            lit = self.clauses[ci][0]  # type: ignore[index]
            if self.val[lit] == 0:
                self._enqueue(lit, ci)
            elif self.val[lit] == -1:
                self.inconsistent = True
        return deleted

    # heuristics -----------------------------------------------------------------------------
    def _bump_var(self, v: int) -> None:
        self.activity[v] += self.var_inc
        if self.activity[v] > 1e100:
            self.activity = [a * 1e-100 for a in self.activity]
            self.var_inc *= 1e-100
            self._heap = [(-self.activity[u], u) for u in range(self.n_vars) if self.level[u] < 0]
            heapq.heapify(self._heap)
        elif self.level[v] < 0:
            heapq.heappush(self._heap, (-self.activity[v], v))

    def _bump_clause(self, ci: int) -> None:
        self.cla_activity[ci] += self.cla_inc
        if self.cla_activity[ci] > 1e100:
            self.cla_activity = [a * 1e-100 for a in self.cla_activity]
            self.cla_inc *= 1e-100

    def pick_branch_var(self) -> int | None:
        """The unassigned variable of highest activity (VSIDS), or None if all are assigned."""
        heap = self._heap
        while heap:
            neg_act, v = heap[0]
            if self.level[v] < 0 and -neg_act == self.activity[v]:
                return v
            heapq.heappop(heap)
        for v in range(self.n_vars):  # entries may have been dropped while stale
            if self.level[v] < 0:
                heapq.heappush(heap, (-self.activity[v], v))
        return heap[0][1] if heap else None

    def reduce_db(self) -> None:
        """Remove the less active half of the learned clauses once there are too many of them."""
        cands = [ci for ci, c in enumerate(self.clauses)
                 if c is not None and self.learnt[ci] and len(c) > 2 and not self._locked(ci)]
        if len(cands) <= self.max_learnts:
            return
        self.reductions += 1
        cands.sort(key=lambda ci: self.cla_activity[ci])
        for ci in cands[: len(cands) // 2]:
            self.clauses[ci] = None  # watch lists drop it lazily

    def _locked(self, ci: int) -> bool:
        c = self.clauses[ci]
        assert c is not None
        v = c[0] >> 1
        return self.reason[v] == ci and self.val[c[0]] == 1

    # stand-alone solving --------------------------------------------------------------------
    def solve(self, max_conflicts: int | None = None) -> bool | None:
        """Decide satisfiability: True (see :meth:`model`), False, or None if out of conflicts."""
        if self.inconsistent:
            return False
        budget = max_conflicts
        while True:
            confl = self.propagate()
            if confl is not None:
                if not self.resolve_conflict(confl):
                    self.inconsistent = True
                    return False
                if budget is not None:
                    budget -= 1
                    if budget <= 0:
                        return None
                continue
            v = self.pick_branch_var()
            if v is None:
                return True
            self.decide(2 * v + (0 if self.phase[v] else 1))

    def model(self) -> list[bool]:
        """Truth value of every variable after a satisfiable :meth:`solve`."""
        return [self.val[2 * v] == 1 for v in range(self.n_vars)]


# ------------------------------------------------------------------------------------------
# DIMACS


class DimacsError(ValueError):
    """A malformed DIMACS CNF file, with the file name and line of the problem."""


def parse_dimacs(text: str, source: str = "<string>") -> tuple[int, list[list[int]]]:
    """``(n_vars, clauses)`` of a DIMACS CNF text; clauses as lists of DIMACS integers."""
    n_vars = n_clauses = None
    clauses: list[list[int]] = []
    current: list[int] = []
    for lineno, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line or line.startswith("c"):
            continue
        if line.startswith("%"):
            break  # SATLIB files end with '%'
        if line.startswith("p"):
            parts = line.split()
            if len(parts) != 4 or parts[1] != "cnf":
                raise DimacsError(f"{source}:{lineno}: expected 'p cnf VARS CLAUSES', got {line!r}")
            try:
                n_vars, n_clauses = int(parts[2]), int(parts[3])
            except ValueError:
                raise DimacsError(f"{source}:{lineno}: header counts must be integers, got {line!r}") from None
            if n_vars < 0 or n_clauses < 0:
                raise DimacsError(f"{source}:{lineno}: header counts must be non-negative, got {line!r}")
            continue
        if n_vars is None:
            raise DimacsError(f"{source}:{lineno}: clause before the 'p cnf' header")
        for tok in line.split():
            try:
                x = int(tok)
            except ValueError:
                raise DimacsError(f"{source}:{lineno}: {tok!r} is not an integer literal") from None
            if x == 0:
                clauses.append(current)
                current = []
            elif abs(x) > n_vars:
                raise DimacsError(f"{source}:{lineno}: literal {x} exceeds the declared {n_vars} variables")
            else:
                current.append(x)
    if n_vars is None:
        raise DimacsError(f"{source}: no 'p cnf' header")
    if current:
        clauses.append(current)
    if n_clauses is not None and len(clauses) != n_clauses:
        raise DimacsError(f"{source}: header declares {n_clauses} clauses, file has {len(clauses)}")
    return n_vars, clauses


def solve_dimacs(n_vars: int, clauses: Sequence[Sequence[int]], seed: int = 0) -> list[int] | None:
    """A model as DIMACS integers (``[1, -2, 3]``) or None if unsatisfiable."""
    s = CDCL(n_vars, seed=seed)
    for c in clauses:
        if not s.add_clause(lit_of(x) for x in c):
            return None
    if not s.solve():
        return None
    return [v + 1 if b else -(v + 1) for v, b in enumerate(s.model())]


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cnsmt.sat", description="CDCL SAT solver for DIMACS CNF files.")
    ap.add_argument("file", type=Path, help="DIMACS CNF file")
    ap.add_argument("--seed", type=int, default=0, help="seed of the decision tie-breaking")
    args = ap.parse_args(argv)
    try:
        text = args.file.read_text()
    except OSError as e:
        print(f"c error: cannot read {args.file}: {e.strerror}", file=sys.stderr)
        return 1
    try:
        n_vars, clauses = parse_dimacs(text, str(args.file))
    except DimacsError as e:
        print(f"c error: {e}", file=sys.stderr)
        return 1
    model = solve_dimacs(n_vars, clauses, args.seed)
    if model is None:
        print("s UNSATISFIABLE")
        return 20
    print("s SATISFIABLE")
    print("v " + " ".join(map(str, model)) + " 0")
    return 10


if __name__ == "__main__":
    sys.exit(main())
