"""Starting and driving agent processes (``python -m provide.agent --control``) and impairment
relays for tests and the real-network benchmarks.

Each :class:`ChildProcess` owns one process, writes JSON control lines to its stdin and collects
the JSON lines it prints, in a reader thread. :class:`Fleet` starts several and, on leaving its
``with`` block — also after an error — stops every process it started (end of input, then
SIGTERM, then SIGKILL), so no agent outlives its test or benchmark.
"""

from __future__ import annotations

import json
import os
import queue
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

Event = dict[str, Any]


def python_env() -> dict[str, str]:
    """The environment for a child Python that must import this package, installed or not."""
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
    return env


class AgentError(RuntimeError):
    """An agent process did not do what was expected in time; the message has its stderr."""


class ChildProcess:
    """A ``python -m MODULE`` child speaking JSON lines, optionally run under ``prefix``
    (for example ``ip netns exec NAME``)."""

    def __init__(self, module: str, argv: Sequence[str], prefix: Sequence[str] = (), name: str = "agent") -> None:
        self.name = name
        self.argv = [*prefix, sys.executable, "-m", module, *argv]
        self.process = subprocess.Popen(self.argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True, env=python_env())
        self.events: list[Event] = []
        self._queue: queue.Queue[Event | None] = queue.Queue()
        self._stderr: list[str] = []
        threading.Thread(target=self._read, daemon=True).start()
        threading.Thread(target=self._read_errors, daemon=True).start()
        self._seen = 0

    def _read(self) -> None:
        assert self.process.stdout is not None
        for line in self.process.stdout:
            try:
                event = json.loads(line)
            except json.JSONDecodeError:
                event = {"event": "output", "text": line.rstrip()}
            self._queue.put(event)
        self._queue.put(None)

    def _read_errors(self) -> None:
        assert self.process.stderr is not None
        for line in self.process.stderr:
            self._stderr.append(line)

    def send(self, op: str, **fields: Any) -> None:
        assert self.process.stdin is not None
        try:
            self.process.stdin.write(json.dumps({"op": op, **fields}) + "\n")
            self.process.stdin.flush()
        except (BrokenPipeError, ValueError):
            raise AgentError(f"{self.name} is gone: {self.stderr()}") from None

    def _pump(self, timeout: float) -> bool:
        try:
            event = self._queue.get(timeout=timeout)
        except queue.Empty:
            return True
        if event is None:
            self._queue.put(None)
            return False
        self.events.append(event)
        return True

    def _drain(self) -> None:
        while not self._queue.empty() and self._pump(0.0):
            pass

    def expect(self, predicate: Callable[[Event], bool], timeout: float, what: str = "an event",
               since: int | None = None) -> Event:
        """The first event (from index ``since``, default: after the last match) satisfying
        ``predicate``; waits up to ``timeout`` seconds, then raises :class:`AgentError`."""
        start = self._seen if since is None else since
        deadline = time.monotonic() + timeout
        index = start
        while True:
            while index < len(self.events):
                event = self.events[index]
                index += 1
                if predicate(event):
                    self._seen = index
                    return event
            remaining = deadline - time.monotonic()
            ended = remaining > 0 and not self._pump(min(remaining, 0.05))
            if remaining <= 0 or (ended and index >= len(self.events)):
                raise AgentError(f"{self.name}: no {what} within {timeout} s; exit code "
                                 f"{self.process.poll()}; stderr: {self.stderr()}")

    def request(self, op: str, reply: str, timeout: float = 5.0, **fields: Any) -> Event:
        """Send a control line and wait for the reply event of kind ``reply``."""
        self._drain()
        mark = len(self.events)
        self.send(op, **fields)
        return self.expect(lambda e: e.get("event") in (reply, "error"), timeout, reply, since=mark)

    def wait_decision(self, name: str, value: Any, timeout: float = 5.0) -> Event:
        """Ask for the state of ``name`` until its decision is ``value`` (as JSON)."""
        deadline = time.monotonic() + timeout
        while True:
            state = self.request("state", "state", timeout=max(deadline - time.monotonic(), 0.1), name=name)
            if state.get("decision") == value:
                return state
            if time.monotonic() > deadline:
                raise AgentError(f"{self.name}: decision of {name} is {state.get('decision')!r}, "
                                 f"not {value!r}, after {timeout} s; proposals {state.get('proposals')}")
            time.sleep(0.05)

    def stderr(self) -> str:
        return "".join(self._stderr)[-2000:]

    def stop(self, timeout: float = 3.0) -> int:
        """End of input (the agent says goodbye), then SIGTERM, then SIGKILL."""
        process = self.process
        if process.poll() is None and process.stdin is not None:
            try:
                process.stdin.close()
            except (BrokenPipeError, OSError):
                pass
        for signal_step in (None, process.terminate, process.kill):
            if signal_step is not None and process.poll() is None:
                signal_step()
            try:
                process.wait(timeout)
                break
            except subprocess.TimeoutExpired:
                continue
        self._drain()
        return process.returncode if process.returncode is not None else -9

    def kill(self) -> None:
        """Crash the agent: no goodbye."""
        self.process.kill()
        self.process.wait(5.0)


class Fleet:
    """A ``with`` block owning agent processes."""

    def __init__(self) -> None:
        self.agents: dict[int, ChildProcess] = {}

    def start(self, agent_id: int, argv: Sequence[str], prefix: Sequence[str] = ()) -> ChildProcess:
        handle = ChildProcess("provide.agent", ["--id", str(agent_id), "--control", *argv], prefix,
                              name=f"agent {agent_id}")
        self.agents[agent_id] = handle
        return handle

    def __getitem__(self, agent_id: int) -> ChildProcess:
        return self.agents[agent_id]

    def __enter__(self) -> Fleet:
        return self

    def __exit__(self, *exc: object) -> None:
        for handle in self.agents.values():
            handle.stop()
