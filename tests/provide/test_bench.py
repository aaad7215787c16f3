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


def test_the_consistency_estimate_meets_its_target_and_throughput_runs(capsys):
    """Eq. 7.26 against the measured replication times at 40 % loss: within the 0.10 that
    docs/benchmarks.md claims (figure 11.9), from link estimates close to the true loss and delay."""
    out = run(capsys, "consistency", "--samples", "400")
    assert out["samples"] == 400 and out["max_abs_error"] <= 0.10
    assert abs(out["estimated_loss"] - 0.4) < 0.05 and abs(out["estimated_delay_ms"] - 10.0) < 0.5
    out = run(capsys, "throughput", "--agents", "5", "--duration", "1")
    assert out["deliveries_per_s"] > 0


def refused(capsys, argv) -> str:
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    captured = capsys.readouterr()
    assert exit_.value.code == 2 and captured.out == ""
    (line,) = captured.err.splitlines()  # one line, no usage, no traceback
    return line


@pytest.mark.parametrize(("argv", "line"), [
    (["replication", "--loss", "1.5"], "replication: --loss: must be a number in [0, 1), got '1.5'"),
    (["replication", "--loss", "0,,0.1"],
     "replication: --loss: must be one value or a comma-separated list, each a number in [0, 1), got '0,,0.1'"),
    (["replication", "--agents", "1"], "replication: --agents: must be an integer in 2..65535, got '1'"),
    (["replication", "--agents", "70000"], "replication: --agents: must be an integer in 2..65535, got '70000'"),
    (["replication", "--retries", "-1"], "replication: --retries: must be an integer >= 0, got '-1'"),
    (["replication", "--interval", "-1"], "replication: --interval: must be a finite number > 0, got '-1'"),
    (["replication", "--size", "-1"], "replication: --size: must be an integer in 0..60000, got '-1'"),
    (["latency", "--size", "16,70000"], "latency: --size: must be an integer in 0..60000, got '70000'"),
    (["replication", "--p-resend", "1"], "replication: --p-resend: must be a number in (0, 1), got '1'"),
    (["throughput", "--duration", "nan"], "throughput: --duration: must be a finite number > 0, got 'nan'"),
    (["bandwidth", "--delay-ms", "inf"], "bandwidth: --delay-ms: must be a finite number >= 0, got 'inf'"),
    (["consistency", "--samples", "0"], "consistency: --samples: must be an integer >= 1, got '0'"),
    (["replication", "--seed", "-3"], "replication: --seed: must be an integer >= 0, got '-3'"),
    (["message-times", "--size", "10,20"], "--size: message-times takes one payload size, got 2"),
    (["faults", "--duplicate", "2"], "faults: --duplicate: must be a number in [0, 1], got '2'"),
    (["faults", "--restarts", "-1"], "faults: --restarts: must be an integer >= 0, got '-1'"),
    (["consistency", "--transport", "udp"],
     "--transport: consistency runs on the simulated medium only (no --transport udp)"),
])
def test_bad_arguments_are_one_line_naming_the_option(capsys, argv, line):
    assert refused(capsys, argv).endswith(line)


def test_every_numeric_option_has_a_range():
    import argparse

    from provide.bench import _parser
    from provide.options import Number, NumberList

    (subs,) = [a for a in _parser()._actions if isinstance(a, argparse._SubParsersAction)]
    checked = 0
    for sub in subs.choices.values():
        for action in sub._actions:
            assert action.type not in (int, float), action.dest  # -1, nan, inf and any size pass those
            number = action.type.item if isinstance(action.type, NumberList) else action.type
            if not isinstance(number, Number):
                continue
            checked += 1
            outside = [number.low] if number.low_open else [number.low - 1]
            if number.high is not None:
                outside.append(number.high if number.high_open else number.high + 1)
            for text in ["nan", "inf", "-inf", "x", *map(str, outside), *(["0.5"] if number.kind is int else [])]:
                with pytest.raises(argparse.ArgumentTypeError, match=r"^must be .*, got "):
                    action.type(text)
    assert checked >= 6 * 13


def test_faults_reports_safety_and_liveness_per_prototype(capsys):
    out = run(capsys, "faults", "--prototype", "paxos", "--trials", "3", "--loss", "0.5")
    assert out["prototype"] == "paxos" and out["seeds"] == 3 and out["agents"] == 5
    assert out["unsafe_seeds"] == 0 and out["violations"] == []
    assert out["live_seeds"] == 3 and out["max_live_after_s"] <= out["bound_s"]
    assert out["restarts"] >= 3 and out["partitions"] >= 3
