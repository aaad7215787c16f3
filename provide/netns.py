"""Agents in their own network namespaces, joined through an impairing hub (figure 11.2).

The dissertation connected three robots through a switch and used netem for delay and loss.
Here each agent ``i`` gets a namespace with one veth link (``10.231.i.2/24``) to a hub
namespace (``10.231.i.1``). The hub routes between the links, but policy routing sends every
packet arriving from an agent into a TUN device first, where :class:`provide.relay.TunImpairer`
drops or delays it and writes it back; the kernel then routes it to its destination. So UDP and
TCP cross the same impaired link, which a UDP-only relay could not offer. Multicast is not
routed: agents reach each other with peer lists (``--peer 10.231.k.2:PORT``).

Needs root, ``ip`` (iproute2), ``sysctl`` and ``/dev/net/tun``. :func:`unavailable` says what is
missing. :class:`StarNetwork` is a ``with`` block that removes everything it created — the
impairer process and every namespace, with their links — also after an error.
"""

from __future__ import annotations

import os
import random
import shutil
import subprocess
from typing import Any

from .fleet import ChildProcess
from .relay import Impairment

SUBNET = "10.231"
_TABLE = "100"


def _run(*argv: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(list(argv), capture_output=True, text=True, timeout=20)


def unavailable() -> str | None:
    """None if namespace networks can be built here, else the reason."""
    if os.geteuid() != 0:
        return "network namespaces need root"
    for tool in ("ip", "sysctl"):
        if shutil.which(tool) is None:
            return f"the {tool} command is missing"
    if not os.path.exists("/dev/net/tun"):
        return "/dev/net/tun is missing (no TUN devices for the impairer)"
    probe = f"pvprobe{os.getpid()}"
    made = _run("ip", "netns", "add", probe)
    if made.returncode != 0:
        return f"ip netns add failed: {made.stderr.strip()}"
    _run("ip", "netns", "del", probe)
    return None


class StarNetwork:
    """``agents`` namespaces around an impairing hub; agent ids are 1..agents."""

    def __init__(self, agents: int, model: Impairment, seed: int = 1) -> None:
        if not 2 <= agents <= 250:
            raise ValueError(f"a star network has 2..250 agents, got {agents}")
        self.agents = agents
        self.model = model
        self.seed = seed
        tag = f"{os.getpid() % 10000:04d}{random.Random().randrange(256):02x}"  # unique, not a result
        self.hub = f"pv{tag}-hub"
        self.names = {i: f"pv{tag}-a{i}" for i in range(1, agents + 1)}
        self._links = {i: (f"pv{tag}h{i}", f"pv{tag}a{i}") for i in range(1, agents + 1)}
        self.device = f"pv{tag}imp"
        self.impairer: ChildProcess | None = None
        self._made: list[str] = []

    def address(self, agent: int) -> str:
        return f"{SUBNET}.{agent}.2"

    def prefix(self, agent: int) -> list[str]:
        """Run a command inside ``agent``'s namespace: ``[*prefix, command...]``."""
        return ["ip", "netns", "exec", self.names[agent]]

    def set_model(self, model: Impairment) -> None:
        assert self.impairer is not None
        self.model = model
        reply = self.impairer.request("set", "set", **model.fields())
        if reply.get("event") == "error":
            raise RuntimeError(f"impairer: {reply['message']}")

    def stats(self) -> dict[str, Any]:
        assert self.impairer is not None
        return self.impairer.request("stats", "stats")

    # ------------------------------------------------------------------ set-up and removal

    def __enter__(self) -> StarNetwork:
        try:
            self._build()
        except BaseException:
            self._remove()
            raise
        return self

    def __exit__(self, *exc: object) -> None:
        self._remove()

    def _must(self, *argv: str) -> None:
        done = _run(*argv)
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(argv)}: {done.stderr.strip()}")

    def _build(self) -> None:
        hub = self.hub
        for name in (hub, *self.names.values()):
            self._must("ip", "netns", "add", name)
            self._made.append(name)
            self._must("ip", "-n", name, "link", "set", "lo", "up")
            self._must("ip", "netns", "exec", name, "sysctl", "-qw", "net.ipv6.conf.all.disable_ipv6=1",
                       "net.ipv6.conf.default.disable_ipv6=1")
        self._must("ip", "netns", "exec", hub, "sysctl", "-qw", "net.ipv4.ip_forward=1",
                   "net.ipv4.conf.all.rp_filter=0", "net.ipv4.conf.default.rp_filter=0")
        for i, name in self.names.items():
            outer, inner = self._links[i]
            self._must("ip", "link", "add", outer, "netns", hub, "type", "veth", "peer", "name", inner, "netns", name)
            self._must("ip", "-n", hub, "addr", "add", f"{SUBNET}.{i}.1/24", "dev", outer)
            self._must("ip", "-n", hub, "link", "set", outer, "up")
            self._must("ip", "-n", name, "addr", "add", f"{SUBNET}.{i}.2/24", "dev", inner)
            self._must("ip", "-n", name, "link", "set", inner, "up")
            self._must("ip", "-n", name, "route", "add", "default", "via", f"{SUBNET}.{i}.1")
            self._must("ip", "-n", hub, "rule", "add", "iif", outer, "lookup", _TABLE, "pref", "100")
        m = self.model
        self.impairer = ChildProcess("provide.relay", [
            "tun", "--device", self.device, *m.arguments(), "--seed", str(self.seed)],
            prefix=["ip", "netns", "exec", hub], name="impairer")
        self.impairer.expect(lambda e: e.get("event") == "ready", 10.0, "the impairer starting")
        self._must("ip", "-n", hub, "link", "set", self.device, "up")
        self._must("ip", "-n", hub, "addr", "add", f"{SUBNET}.254.1/32", "dev", self.device)
        self._must("ip", "-n", hub, "route", "add", "default", "dev", self.device, "table", _TABLE)
        self._must("ip", "netns", "exec", hub, "sysctl", "-qw", f"net.ipv4.conf.{self.device}.rp_filter=0")

    def _remove(self) -> None:
        if self.impairer is not None:
            self.impairer.stop()
            self.impairer = None
        for name in reversed(self._made):
            _run("ip", "netns", "del", name)
        self._made.clear()
