"""The real-network benchmarks in short runs on loopback (``python -m provide.bench --transport udp``)."""

from __future__ import annotations

import json

import pytest

from provide.bench import main


def run(capsys, *argv: str):
    assert main([*argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_latency_reports_provide_beside_raw_udp_of_the_same_payload(capsys):
    row = run(capsys, "latency", "--trials", "60", "--size", "256")
    assert set(row) >= {"raw_udp_us", "consistency_us", "agreement_us", "ratio_consistency", "ratio_agreement"}
    assert row["size"] == 256 and row["trials"] == 60
    assert 0 < row["raw_udp_us"] < row["consistency_us"] < row["agreement_us"]
    assert row["ratio_consistency"] == pytest.approx(row["consistency_us"] / row["raw_udp_us"])
    assert row["ratio_consistency"] < 12                     # a gross regression guard; see docs


def test_replication_and_bandwidth_over_the_relay_match_the_link(capsys):
    link = ("--transport", "udp", "--network", "loopback", "--interval", "0.15", "--heartbeat-ms", "50")
    row = run(capsys, "replication", *link, "--trials", "4", "--loss", "0")
    assert row["network"] == "loopback" and row["success_rate"] == 1.0
    assert 20.0 <= row["median_agreement_ms"] < 40.0         # command and acks cross 10 ms links
    row = run(capsys, "bandwidth", *link, "--trials", "12", "--loss", "0", "--distribution",
              "monotonic-updates", "--p-resend", "0.99", "--agents", "2")
    sizes = row["message_sizes"]
    assert row["bytes_formula"] == sizes["command"] + sizes["ack"]              # eq. 11.2, n = 2
    # the formula counts no resend; over real sockets a late acknowledgement now and then draws
    # one (a command and its answer again): twelve trials keep three of them within the bound
    assert row["bytes_formula"] <= row["bytes_measured"] <= 1.25 * row["bytes_formula"]
    assert row["success_rate"] == 1.0


def test_message_times_on_loopback_say_why_tcp_is_missing(capsys):
    row = run(capsys, "message-times", "--network", "loopback", "--trials", "5", "--interval", "0.05",
              "--loss", "0.2", "--horizon-ms", "1000", "--heartbeat-ms", "50")
    assert row["provide_delivered"] == 1.0 and 9.0 < row["provide_median_ms"] < 40.0
    assert row["tcp_median_ms"] is None and "TCP cannot be impaired on loopback" in row["tcp_note"]


@pytest.mark.parametrize("argv, message", [
    (["latency", "--transport", "sim"], "latency measures real sockets; use --transport udp"),
    (["consistency", "--transport", "udp"], "consistency runs on the simulated medium only"),
    (["latency", "--size", "big"], "--size: must be an integer in 0..60000, got 'big'"),
])
def test_transport_errors_are_explained(capsys, argv, message):
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    (line,) = capsys.readouterr().err.splitlines()  # one line
    assert exit_.value.code == 2 and message in line
