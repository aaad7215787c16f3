"""The benchmark command line: stable JSON keys and exact zero-loss figures (small runs)."""

import json

import pytest

from provide.bench import main


def run(capsys, *argv):
    assert main([*argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_replication_keys_and_zero_loss_success(capsys):
    out = run(capsys, "replication", "--trials", "5", "--loss", "0")
    assert {"success_rate", "median_agreement_ms", "mean_agreement_ms", "trials"} <= set(out)
    assert out["success_rate"] == 1.0 and out["trials"] == 5
    assert 20.0 <= out["median_agreement_ms"] < 30.0          # two 10 ms hops


@pytest.mark.parametrize("distribution, n", [("fire-and-forget", 3), ("monotonic-updates", 4),
                                             ("monotonic-accepts", 3)])
def test_bandwidth_equals_eq_11_1_and_11_2_at_zero_loss(capsys, distribution, n):
    out = run(capsys, "bandwidth", "--trials", "3", "--loss", "0", "--agents", str(n),
              "--distribution", distribution)
    assert out["bytes_measured"] == out["bytes_formula"] > 0


def test_bandwidth_sweep_and_formula_is_null_under_loss(capsys):
    out = run(capsys, "bandwidth", "--trials", "3", "--loss", "0,0.3")
    assert [row["loss"] for row in out] == [0.0, 0.3]
    assert out[1]["bytes_formula"] is None and out[1]["bytes_measured"] > out[0]["bytes_measured"]


def test_consistency_and_throughput_keys(capsys):
    assert "max_abs_error" in run(capsys, "consistency", "--samples", "50")
    out = run(capsys, "throughput", "--agents", "5", "--duration", "1")
    assert out["deliveries_per_s"] > 0


def test_bad_arguments_are_named():
    with pytest.raises(SystemExit, match="--loss"):
        main(["replication", "--loss", "1.5"])
    with pytest.raises(SystemExit, match="--agents"):
        main(["replication", "--agents", "1"])


def test_faults_reports_safety_and_liveness_per_prototype(capsys):
    out = run(capsys, "faults", "--prototype", "paxos", "--trials", "3", "--loss", "0.5")
    assert out["prototype"] == "paxos" and out["seeds"] == 3 and out["agents"] == 5
    assert out["unsafe_seeds"] == 0 and out["violations"] == []
    assert out["live_seeds"] == 3 and out["max_live_after_s"] <= out["bound_s"]
    assert out["restarts"] >= 3 and out["partitions"] >= 3
    with pytest.raises(SystemExit, match="--duplicate"):
        main(["faults", "--duplicate", "2"])
