"""Agents as separate processes on loopback (``python -m provide.agent``), driven over their
JSON-line control channel. Every process is bounded by ``--duration`` and stopped by the fleet
even when an assertion fails."""

from __future__ import annotations

import subprocess
import sys

from provide.fleet import Fleet

KEY = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff"
NAME = "/team/goal"


def args(group, *extra: str) -> list[str]:
    return ["--group", f"{group[0]}:{group[1]}", "--interface", "127.0.0.1", "--bind", "127.0.0.1:0",
            "--heartbeat-ms", "100", "--retries", "4", "--duration", "20",
            "--declare", f"{NAME}=monotonic-accepts,happened-after,unanimous", *extra]


def joined(agent: int):
    return lambda e: e.get("event") == "joined" and e.get("agent") == agent


def test_three_processes_negotiate_detect_a_crash_and_a_goodbye(group):
    with Fleet() as fleet:
        for i in (1, 2, 3):
            fleet.start(i, args(group, "--key-hex", KEY))
        for i in (1, 2, 3):
            for j in {1, 2, 3} - {i}:
                fleet[i].expect(joined(j), 5.0, f"agent {j} joining", since=0)
        fleet[2].request("propose", "proposed", name=NAME, value=[1.5, "north"])
        for i in (1, 2, 3):
            fleet[i].wait_decision(NAME, [1.5, "north"])
        done = fleet[2].expect(lambda e: e.get("event") == "distributed", 2.0, "the distribution", since=0)
        assert done["acknowledged"] == [1, 3] and not done["failed"]
        fleet[3].kill()                                            # a crash: no goodbye
        left = fleet[1].expect(lambda e: e.get("event") == "left" and e["agent"] == 3, 5.0, "agent 3 leaving")
        assert left["reason"] in ("timeout", "retries")
        assert fleet[2].stop() == 0                                # end of input: a goodbye
        left = fleet[1].expect(lambda e: e.get("event") == "left" and e["agent"] == 2, 3.0, "agent 2 leaving")
        assert left["reason"] == "announced"
        stats = fleet[1].request("stats", "stats")
        dropped = stats["transport"]["dropped"]
        assert set(dropped) <= {"own", "auth-unverified"} and not stats["dropped"]
        assert dropped.get("auth-unverified", 0) <= 6               # until each peer's run answered
        assert stats["transport"]["handshakes"]["verified"] == 2   # agent 1 verified 2 and 3


def test_an_agent_with_the_wrong_key_is_not_heard(group):
    with Fleet() as fleet:
        fleet.start(1, args(group, "--key-hex", KEY))
        fleet.start(2, args(group, "--key-hex", KEY))
        fleet.start(9, args(group, "--key-hex", "ff" * 32))       # a forger with its own key
        fleet[1].expect(joined(2), 5.0, "agent 2 joining", since=0)
        fleet[9].request("propose", "proposed", name=NAME, value="forged")
        fleet[2].request("propose", "proposed", name=NAME, value="real")
        fleet[1].wait_decision(NAME, "real")
        stats = fleet[1].request("stats", "stats")
        assert stats["transport"]["dropped"]["auth-bad-tag"] >= 1
        team = fleet[1].request("team", "team")
        assert team["team"] == [1, 2]


def test_command_line_and_control_errors_are_reported(group):
    bad = subprocess.run([sys.executable, "-m", "provide.agent", "--id", "1", "--group", "239.1.1.1",
                          "--duration", "1"], capture_output=True, text=True, timeout=20)
    assert bad.returncode == 2 and "--group '239.1.1.1' is not ADDR:PORT" in bad.stderr
    bad = subprocess.run([sys.executable, "-m", "provide.agent", "--id", "1", "--group", f"{group[0]}:{group[1]}",
                          "--declare", "/x=sometimes", "--duration", "1"], capture_output=True, text=True, timeout=20)
    assert bad.returncode == 2 and "distribution 'sometimes' is not one of" in bad.stderr
    with Fleet() as fleet:
        agent = fleet.start(1, args(group))
        error = agent.request("fly", "nothing")
        assert error["event"] == "error" and "unknown op 'fly'" in error["message"]
        error = agent.request("propose", "proposed", name="no-slash", value=1)
        assert error["event"] == "error" and "/scope/name" in error["message"]
        agent.send("state", name=NAME)
        assert agent.expect(lambda e: e.get("event") == "state", 3.0)["decision"] is None


def test_a_restarted_agent_process_takes_a_larger_incarnation_from_its_state_directory(group, tmp_path):
    runs = []
    with Fleet() as fleet:
        for _ in range(2):
            agent = fleet.start(4, args(group, "--state-dir", str(tmp_path), "--key-hex", KEY))
            runs.append(agent.expect(lambda e: e.get("event") == "ready", 5.0, "ready", since=0)["incarnation"])
            assert agent.stop() == 0
    assert runs[0] < runs[1]
    assert (tmp_path / "agent-4.incarnation").read_text() == f"{runs[1]}\n"
