"""The console monitor (8.8) driven by scripted input against live agent processes."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

from provide.fleet import Fleet
from provide.monitor import CommandError, parse_value

GOAL = "/team/goal"


def agent_args(group) -> list[str]:
    return ["--group", f"{group[0]}:{group[1]}", "--interface", "127.0.0.1", "--bind", "127.0.0.1:0",
            "--heartbeat-ms", "100", "--duration", "20",
            "--declare", f"{GOAL}=monotonic-accepts,happened-after,unanimous",
            "--declare", "/robot/target=local", "--propose", "/robot/target=[10, 20]"]


def start_monitor(group, script: str, *extra: str) -> subprocess.Popen[str]:
    process = subprocess.Popen([sys.executable, "-m", "provide.monitor", "--group", f"{group[0]}:{group[1]}",
                                "--interface", "127.0.0.1", "--bind", "127.0.0.1:0", "--heartbeat-ms", "100",
                                *extra], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    assert process.stdin is not None
    process.stdin.write(script)
    process.stdin.close()
    return process


def finish(process: subprocess.Popen[str]) -> list[str]:
    try:
        process.wait(30)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.stdout is not None and process.stderr is not None
    assert process.returncode == 0, process.stderr.read()
    return process.stdout.read().splitlines()


def monitor(group, script: str, *extra: str) -> list[str]:
    return finish(start_monitor(group, script, *extra))


def test_scripted_session_inspects_distributes_and_accesses_remote_proposals(group):
    script = "\n".join([
        "sleep 0.6", "robots", "time",
        "cd /team", "cmd goal [1.5, \"north\"]", "wait", "sleep 0.3", "ls",
        "req 1 /robot/target", "write 2 /robot/target [5, 5]", "sleep 0.3",
        "tasks", "rem 2", "add 2",
        "fly", "cmd goal [1,", "req two /robot/target", "cd ..", "ls /robot", "quit", "ls",
    ]) + "\n"
    with Fleet() as fleet:
        for i in (1, 2):
            fleet.start(i, agent_args(group))
        fleet[1].expect(lambda e: e.get("event") == "joined" and e["agent"] == 2, 5.0, since=0)
        out = monitor(group, script)
        text = "\n".join(out)
        robots = [line.split()[0] for line in out if line.strip()[:1].isdigit() and ("delay" in line or "monitor" in line)]
        assert robots == ["1", "2", "65534"]
        assert "/team/goal := [1.5, \"north\"] (monotonic-accepts, happened-after)" in out
        listing = out.index("/team/goal (monotonic-accepts, happened-after)  decision: [1.5, \"north\"]")
        assert [line.split(":")[0].strip() for line in out[listing + 1:listing + 4]] == ["1", "2", "65534"]
        answers = [line.split("] ", 1)[1] for line in out if line.startswith("[request ")]
        assert sorted(answers) == ["/robot/target at 1: [10, 20]", "/robot/target at 2: [5, 5]"]
        assert "agent 2 disengaged" in out and "agent 2 engaged" in out
        assert "unknown command 'fly'; type help for the list" in out
        assert any(line.startswith("cmd: cannot read the value '[1,'") for line in out)
        assert "req: 'two' is not an agent id (a positive integer)" in out
        assert not text.rstrip().endswith("lamport 1")                  # quit ended the script
        fleet[1].wait_decision(GOAL, [1.5, "north"])
        state = fleet[2].request("state", "state", name="/robot/target")
        assert state["proposals"]["2"] == [5, 5]                  # the remote write took effect


def listing(out: list[str]) -> dict[int, str]:
    """Agent -> shown value from the proposal rows of ``ls``."""
    rows = [line.split() for line in out if line.startswith("  ") and "lamport" in line]
    return {int(r[0].rstrip(":")): r[1] for r in rows}


def test_quiet_monitor_listens_without_joining_and_still_commands(group):
    script = "\n".join(["sleep 0.8", "ls /team", "cmd /team/goal \"from monitor\"", "sleep 0.3", "quit"]) + "\n"
    with Fleet() as fleet:
        for i in (1, 2):
            fleet.start(i, agent_args(group))
        fleet[1].expect(lambda e: e.get("event") == "joined" and e["agent"] == 2, 5.0, since=0)
        launched = time.monotonic()
        process = start_monitor(group, script, "--quiet")
        assert process.stdout is not None
        banner = process.stdout.readline()    # its sockets are open: it hears from now on
        fleet[1].request("propose", "proposed", name=GOAL, value="agents")
        out = [banner.rstrip()] + finish(process)
        rows = listing(out)
        assert rows[1] == rows[2] == '"agents"'                      # it hears the team
        fleet[1].wait_decision(GOAL, "from monitor")                # its explicit command went out
        joined = fleet[1].expect(lambda e: e.get("event") == "joined" and e["agent"] == 65534, 2.0, since=0)
        left = fleet[1].expect(lambda e: e.get("event") == "left" and e["agent"] == 65534, 3.0, since=0)
    assert joined["t"] - launched > 0.8          # first heard at its command: no heartbeats before
    assert left["reason"] in ("timeout", "retries")                   # and no goodbye after


def test_values_parse_as_json_or_a_bare_word():
    assert parse_value("[1, \"a\", [2.5]]") == [1, "a", [2.5]]
    assert parse_value("north") == "north"
    assert parse_value("true") is True and parse_value("null") is None
    with pytest.raises(CommandError, match="quote strings with spaces"):
        parse_value("two words")
    with pytest.raises(CommandError, match="missing"):
        parse_value("  ")
