import itertools
import random

import pytest

from cnsmt.sat import CDCL, DimacsError, Taint, lit_of, main, parse_dimacs, solve_dimacs


def brute_force(n, clauses):
    return any(all(any(bits[abs(x) - 1] == (x > 0) for x in c) for c in clauses)
               for bits in itertools.product([False, True], repeat=n))


def test_agrees_with_brute_force_on_random_small_formulas():
    rng = random.Random(11)
    for t in range(600):
        n = rng.randint(1, 8)
        clauses = [[rng.choice([-1, 1]) * rng.randint(1, n) for _ in range(rng.randint(1, 4))]
                   for _ in range(rng.randint(1, 40))]
        model = solve_dimacs(n, clauses, seed=t)
        assert (model is not None) == brute_force(n, clauses)
        if model is not None:
            assert all(any(x in model for x in c) for c in clauses)


def pigeonhole(holes):
    var = lambda i, j: i * holes + j + 1  # noqa: E731
    clauses = [[var(i, j) for j in range(holes)] for i in range(holes + 1)]
    clauses += [[-var(a, j), -var(b, j)] for j in range(holes) for a in range(holes + 1) for b in range(a)]
    return (holes + 1) * holes, clauses


def test_known_unsatisfiable_and_satisfiable_instances():
    for h in (3, 4, 5):
        assert solve_dimacs(*pigeonhole(h)) is None
    rng = random.Random(5)
    n = 60
    planted = [rng.random() < 0.5 for _ in range(n)]
    clauses = []
    while len(clauses) < 250:  # random 3-SAT near the threshold, satisfied by the planted model
        c = [v * rng.choice([-1, 1]) for v in rng.sample(range(1, n + 1), 3)]
        if any(planted[abs(x) - 1] == (x > 0) for x in c):
            clauses.append(c)
    model = solve_dimacs(n, clauses)
    assert model is not None and all(any(x in model for x in c) for c in clauses)


def test_learned_clause_reduction_runs_and_keeps_answers_correct():
    s = CDCL(20, reduce_interval=10, max_learnts=5)
    for c in pigeonhole(4)[1]:
        s.add_clause(lit_of(x) for x in c)
    assert s.solve() is False
    assert s.reductions > 0 and s.conflicts > 0


def test_unsafe_conclusions_are_deleted_instead_of_a_false_unsat():
    s = CDCL(2)
    s.add_clause([lit_of(1), lit_of(2)])
    s.decide(lit_of(-1))
    assert s.propagate() is None
    ci = s.add_conflict_clause([lit_of(1)], Taint.UNSAFE)  # "theory": x1 must be true
    assert s.resolve_conflict(ci) and s.propagate() is None
    x1 = lit_of(1) >> 1
    assert s.val[lit_of(1)] == 1 and s.level[x1] == 0 and s.level0_taint[x1] == Taint.UNSAFE
    # a level-0 conflict of the unsafe unit with a safe one is no proof of inconsistency
    s.backtrack(0)
    assert s.add_clause([lit_of(-1)]) is False and not s.inconsistent
    assert s.delete_tainted(Taint.UNSAFE) == 2           # the theory clause, the unit learnt from it
    assert not s.inconsistent and s.solve() is True and s.model() == [False, True]


def test_dimacs_parsing_and_errors_name_file_and_line():
    n, clauses = parse_dimacs("c hi\np cnf 3 2\n1 -2 0\n2 3\n0\n%\n0\n", "f.cnf")
    assert n == 3 and clauses == [[1, -2], [2, 3]]
    with pytest.raises(DimacsError, match="f.cnf:2"):
        parse_dimacs("p cnf 2 1\n1 x 0\n", "f.cnf")
    with pytest.raises(DimacsError, match="exceeds"):
        parse_dimacs("p cnf 2 1\n3 0\n", "f.cnf")
    with pytest.raises(DimacsError, match="header declares 2"):
        parse_dimacs("p cnf 2 2\n1 0\n", "f.cnf")
    with pytest.raises(DimacsError, match="before the 'p cnf'"):
        parse_dimacs("1 0\n", "f.cnf")


def test_command_line_answers_with_model_and_exit_code(tmp_path, capsys):
    sat = tmp_path / "sat.cnf"
    sat.write_text("p cnf 3 3\n1 2 0\n-1 3 0\n-3 0\n")
    assert main([str(sat)]) == 10
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "s SATISFIABLE" and out[1].endswith(" 0")
    model = [int(v) for v in out[1].split()[1:-1]]
    assert 2 in model and -3 in model and -1 in model
    unsat = tmp_path / "unsat.cnf"
    n, clauses = pigeonhole(3)
    unsat.write_text(f"p cnf {n} {len(clauses)}\n" + "".join(" ".join(map(str, c)) + " 0\n" for c in clauses))
    assert main([str(unsat)]) == 20
    assert capsys.readouterr().out.strip() == "s UNSATISFIABLE"
    bad = tmp_path / "bad.cnf"
    bad.write_text("p cnf 1 1\nfoo 0\n")
    assert main([str(bad)]) == 1
    assert "bad.cnf:2" in capsys.readouterr().err
