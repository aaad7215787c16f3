import json

import cnsmt.searchsolver
from cnsmt.bench import main, parse_ns, run


def test_bench_cli_prints_the_issue_json_keys(capsys):
    assert main(["allocation-5", "--n", "2", "3", "--instances", "2", "--solver", "cnsmt", "--seed", "1",
                 "--json", "--compare", "gsolver", "--quiet"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert set(report) == {"problem", "solver", "results"} and report["problem"] == "allocation-5"
    assert [r["n"] for r in report["results"]] == [2, 3]
    for r in report["results"]:
        assert set(r) == {"n", "instances", "solved", "median_ms", "p95_ms", "mean_ms", "false_solutions",
                          "ratio_median", "ratio_of_means"}
        assert r["solved"] == 2 and r["false_solutions"] == 0 and r["ratio_median"] > 0 and r["ratio_of_means"] > 0
        assert r["mean_ms"] > 0


def test_bench_compare_solver_lowers_its_own_copy(monkeypatch):
    # a problem keeps its lowered form for every solver; the compared solver must pay for its own
    lowered = []
    real = cnsmt.searchsolver.LoweringCache._get
    monkeypatch.setattr(cnsmt.searchsolver.LoweringCache, "_get",
                        lambda self, problem, tol: lowered.append(problem) or real(self, problem, tol))
    run("allocation-5", [3], 2, "cnsmt", 0, 5.0, compare="gsolver")
    assert len(lowered) == 4 and len({id(p) for p in lowered}) == 4  # all alive: distinct ids


def test_bench_sat_sine_uses_ratio_and_optimize_reports_utility(capsys):
    assert main(["sat-sine", "--n", "1", "--instances", "1", "--json", "--quiet", "--timeout", "5"]) == 0
    r = json.loads(capsys.readouterr().out)["results"][0]
    assert r["ratio"] == 1.0 and r["ratio_median"] is None and r["ratio_of_means"] is None and r["solved"] == 1
    assert main(["optimize", "--n", "2", "--instances", "1", "--json", "--quiet"]) == 0
    r = json.loads(capsys.readouterr().out)["results"][0]
    assert r["solved"] == 1 and 0 < r["utility_mean"] <= r["optimum_mean"] + 1e-6


def test_bench_ranges_and_errors(capsys):
    assert parse_ns(["2:4", "7"]) == [2.0, 3.0, 4.0, 7.0]
    # z3 cannot take sine problems; without the optional extra it is not there at all: either way
    # a clear message and exit code 2, never a traceback
    assert main(["sat-sine", "--n", "1", "--instances", "1", "--solver", "z3", "--quiet"]) == 2
    assert "z3" in capsys.readouterr().err


def test_bench_slots_reuses_one_template_and_reports_the_gap(capsys):
    assert main(["slots", "--n", "0", "4", "--instances", "3", "--json", "--quiet", "--work", "8"]) == 0
    rows = json.loads(capsys.readouterr().out)["results"]
    for r in rows:
        assert r["solved"] == 3 and r["false_solutions"] == 0 and r["work"] == 8
        assert r["gap_max"] < 1.0 and r["first_call_ms"] > 0
    assert rows[0]["gap_max"] == 0.0  # without other vehicles: the earliest entry at the highest speed


def refused(capsys, argv) -> str:
    import pytest

    with pytest.raises(SystemExit) as exit_:
        main(argv)
    captured = capsys.readouterr()
    assert exit_.value.code == 2 and captured.out == ""
    (line,) = captured.err.splitlines()  # one line: no usage, no traceback
    return line


def test_sizes_the_bench_cannot_run_are_refused_before_any_work(capsys, monkeypatch):
    import cnsmt.bench

    monkeypatch.setattr(cnsmt.bench, "run", lambda *a, **k: (_ for _ in ()).throw(AssertionError("ran")))
    cases = {
        ("sat-sine", "5:1"): "--n: range '5:1' is empty (a:b needs a <= b)",
        ("allocation-5", "1000000000"): "--n: the number of robots must be in 1..50, got 1000000000",
        ("allocation-5", "2:1000000000"): "--n: the number of robots must be in 1..50, got 1000000000",
        ("allocation-3", "2.5"): "--n: the number of robots must be a whole number, got 2.5",
        ("junction", "2:4:0.5"): "--n: the number of other vehicles must be a whole number, got 2.5",
        ("chain", "1"): "--n: the chain's length must be in 2..400, got 1",
        ("sat-sine", "0"): "--n: the clause ratio m/n (n = 25 variables) must be in (0, 40], got 0",
        ("sat-sine", "1:10:0.001"): "--n: '1:10:0.001' names more than 1000 sizes",
        ("optimize", "nan"): "--n: 'nan' is not a number or a range a:b[:step]",
        ("slots", "1:2:3:4"): "--n: '1:2:3:4' is not a number or a range a:b[:step]",
    }
    for (problem, n), line in cases.items():
        assert refused(capsys, [problem, "--n", n, "--quiet"]) == f"python -m cnsmt.bench: {line}"


def test_every_numeric_option_has_a_rule(capsys):
    import cnsmt.bench

    cases = {
        "--instances": ["0", "-1", "1.5", "nan"],
        "--seed": ["-1", "0.5", "inf"],
        "--timeout": ["0", "-1", "nan", "inf"],
        "--budget": ["0", "nan", "-inf"],
        "--work": ["0", "2.5", "nan"],
    }
    for option, values in cases.items():
        for value in values:
            line = refused(capsys, ["trivial", f"{option}={value}", "--quiet"])
            assert line.startswith(f"python -m cnsmt.bench: {option}: must be ") and line.endswith(
                f", got {value!r}")
    parser_actions = [a for a in cnsmt.bench._parser()._actions if a.option_strings]
    typed = {a.option_strings[0] for a in parser_actions if a.type is not None}
    assert not [a.dest for a in parser_actions if a.type in (int, float)]  # none unchecked
    assert typed == set(cases)  # and every checked one is tested here
    assert all(isinstance(a.type, cnsmt.bench.Number) for a in parser_actions if a.type is not None)
