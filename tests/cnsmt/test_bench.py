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
