import itertools
import random

import numpy as np

from cnsmt import And, Not, Or, Var
from cnsmt.cnf import NNFValuation, negation_normal_form, tseitin
from cnsmt.terms import atoms_of

X = Var("x", 0.0, 1.0)
ATOMS = [X < k / 10 for k in range(1, 6)]  # five distinct atoms used as propositions


def random_formula(rng: random.Random, depth: int):
    if depth == 0 or rng.random() < 0.25:
        a = rng.choice(ATOMS)
        return Not(a) if rng.random() < 0.5 else a
    kids = [random_formula(rng, depth - 1) for _ in range(rng.randint(2, 3))]
    f = And(kids) if rng.random() < 0.5 else Or(kids)
    return Not(f) if rng.random() < 0.3 else f


def truth(f, env):
    if f in ATOMS:
        return env[ATOMS.index(f)]
    if isinstance(f, Not):
        return not truth(f.arg, env)
    vals = [truth(g, env) for g in f.args]
    return all(vals) if isinstance(f, And) else any(vals)


def test_tseitin_is_equisatisfiable_for_every_atom_assignment():
    rng = random.Random(7)
    for _ in range(150):
        f = random_formula(rng, 3)
        if not hasattr(f, "args") and not isinstance(f, Not):
            continue
        nnf = negation_normal_form(f)
        cnf = tseitin(nnf)
        n_aux = cnf.n_vars - len(cnf.atoms)
        for env in itertools.product([False, True], repeat=len(ATOMS)):
            want = truth(f, env)
            base = [env[ATOMS.index(a)] for a in cnf.atoms]
            got = any(
                all(any((base + list(aux))[lit >> 1] != bool(lit & 1) for lit in c) for c in cnf.clauses)
                for aux in itertools.product([False, True], repeat=n_aux))
            assert got == want
            # the NNF valuation agrees with the formula
            assert bool(NNFValuation(nnf).nodes(np.array(base))[-1]) == want


def test_clause_count_is_linear_and_flat_cnf_needs_no_auxiliaries():
    y = [Var(f"y{i}", 0.0, 1.0) for i in range(30)]
    cnf = tseitin(negation_normal_form(And(Or(y[i] < 0.5, y[i + 1] > 0.5) for i in range(29))))
    assert cnf.n_vars == len(cnf.atoms) and len(cnf.clauses) == 29
    # a deep alternation: one auxiliary and at most (children + 1) clauses per connective
    f = y[0] < 0.5
    for i in range(1, 30):
        f = Or(And(f, y[i] < 0.5), Not(y[i] < 0.3)) if i % 2 else And(Or(f, y[i] < 0.2), y[i] > 0.1)
    cnf = tseitin(negation_normal_form(f))
    assert len(cnf.clauses) <= 3 * 30 and cnf.n_vars - len(cnf.atoms) <= 2 * 30
    assert len(atoms_of(f)) == len(cnf.atoms)


def test_nnf_numbers_atoms_in_first_occurrence_order():
    # shared subformulas met under both polarities must not reorder the atoms
    rng = random.Random(11)
    for _ in range(200):
        f = random_formula(rng, 4)
        if not hasattr(f, "args") and not isinstance(f, Not):
            continue
        shared = Or(f, Not(f), And(Not(f), ATOMS[0]))
        for g in (f, shared):
            nnf = negation_normal_form(g)
            assert nnf.atoms == tuple(atoms_of(g))
            assert all(0 <= lit.atom < len(nnf.atoms) for lit in nnf.literals)
