"""The userspace impairment relays: the UDP forwarder on loopback (always) and agents in network
namespaces behind the TUN impairer (where root and TUN devices are available)."""

from __future__ import annotations

import asyncio
import socket
import statistics
import subprocess
import sys
import time

import pytest

from provide import Distributed, Distribution, Node, NodeConfig
from provide.fleet import ChildProcess, Fleet, python_env
from provide.netns import StarNetwork, unavailable
from provide import relay
from provide.relay import Fates, Impairment, UdpRelay
from provide.udp import UdpConfig, start


def test_fates_follow_the_seeded_loss_delay_and_duplication_model():
    fates = Fates(Impairment(loss=0.3, delay=0.010, diversity=0.002, duplicate=0.1), seed=4)
    draws = [fates.draw() for _ in range(20000)]
    lost = sum(1 for d in draws if not d) / len(draws)
    delays = [x for d in draws for x in d]
    assert lost == pytest.approx(0.3, abs=0.01)
    assert statistics.median(delays) == pytest.approx(0.010, abs=0.0002)
    assert statistics.fmean(abs(x - 0.010) for x in delays) == pytest.approx(0.002, rel=0.05)  # Laplace b
    passed = fates.counts["in"] - fates.counts["lost"]
    assert fates.counts["duplicated"] / passed == pytest.approx(0.1, abs=0.01)
    again = Fates(Impairment(loss=0.3, delay=0.010, diversity=0.002, duplicate=0.1), seed=4)
    assert [again.draw() for _ in range(100)] == draws[:100]                    # a seed fixes it
    with pytest.raises(ValueError, match="must lie in"):
        Impairment(loss=1.5)


@pytest.mark.parametrize("kind", [["udp", "--agents", "1,2"], ["tun"]])
def test_an_impairment_passes_whole_through_a_relay_command_line(kind: list[str]) -> None:
    model = Impairment(loss=0.3, delay=0.010, diversity=0.002, duplicate=0.1)
    args = relay._parser().parse_args([*kind, *model.arguments()])
    assert relay._impairment(args.loss, args.delay_ms, args.diversity_ms, args.duplicate) == model
    assert relay._updated(Impairment(), {"op": "set", **model.fields()}) == model


def test_agents_behind_the_udp_relay_see_its_loss_and_delay_and_still_replicate():
    async def main() -> None:
        relay = UdpRelay([1, 2], Impairment(loss=0.4, delay=0.010, diversity=0.001), seed=5)
        await relay.open()
        config = NodeConfig(heartbeat_period=0.02, loss_decay=0.02, retries=10)
        transports = []
        for i in (1, 2):
            node = Node(i, config, now=time.monotonic())
            node.declare("/x", Distribution.MONOTONIC_UPDATES)
            transports.append(await start(node, UdpConfig(peers=tuple(relay.peers_for(i)), bind=("127.0.0.1", 0))))
        done: list[Distributed] = []
        transports[0].node.add_listener(lambda e: done.append(e) if isinstance(e, Distributed) else None)
        try:
            await asyncio.sleep(3.0)
            link = transports[0].node.link(2)
            assert link.loss == pytest.approx(0.4, abs=0.12)                    # eq. 7.24 estimate
            assert 2 * link.delay.mu == pytest.approx(0.020, abs=0.004)         # round trips of 2 x 10 ms
            proposed = []
            for k in range(5):
                transports[0].node.propose("/x", k, transports[0].now())
                proposed.append(transports[0].node.proposals("/x", transports[0].now())[1].lamport)
                await asyncio.sleep(0.3)
            succeeded = {e.lamport for e in done if e.success}      # (engagement updates end too)
            assert set(proposed) <= succeeded
            assert transports[1].node.own("/x", transports[1].now()) == 4
            assert relay.fates.counts["lost"] / relay.fates.counts["in"] == pytest.approx(0.4, abs=0.08)
            assert transports[0].routes[2] == relay.port_of(2)                  # 2 lives at R_2
        finally:
            for t in transports:
                await t.close()
            relay.close()

    asyncio.run(main())


def test_relay_command_line_reports_ports_takes_new_settings_and_refuses_nonsense():
    relay = ChildProcess("provide.relay", ["udp", "--agents", "1,2,3", "--loss", "0.1"], name="relay")
    try:
        ready = relay.expect(lambda e: e.get("event") == "ready", 10.0, "the relay starting")
        assert sorted(ready["ports"]) == ["1", "2", "3"]
        host, port = ready["ports"]["2"].split(":")
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
            probe.sendto(b"not a provide packet", (host, int(port)))
        assert relay.request("set", "set", loss=0.5, delay_ms=5)["loss"] == 0.5
        assert relay.request("set", "set", jitter=1)["message"].startswith("unknown impairment fields ['jitter']")
        time.sleep(0.1)
        assert relay.request("stats", "stats")["unknown-sender"] == 1
    finally:
        assert relay.stop() == 0
    bad = subprocess.run([sys.executable, "-m", "provide.relay", "udp", "--agents", "1"], capture_output=True,
                         text=True, timeout=20, env=python_env())
    assert bad.returncode == 2 and "at least two distinct agents" in bad.stderr


REASON = unavailable()


@pytest.mark.skipif(REASON is not None, reason=f"namespace network unavailable: {REASON}")
def test_agents_in_namespaces_replicate_across_the_impaired_hub_and_tcp_crosses_it_too():
    with StarNetwork(3, Impairment(loss=0.3, delay=0.010, diversity=0.001), seed=2) as net, Fleet() as fleet:
        for i in (1, 2, 3):
            peers = [a for k in (1, 2, 3) if k != i for a in ("--peer", f"{net.address(k)}:47000")]
            fleet.start(i, ["--bind", f"{net.address(i)}:47000", *peers, "--heartbeat-ms", "50",
                            "--duration", "20", "--declare", "/t/x=monotonic-accepts,happened-after,unanimous"],
                        prefix=net.prefix(i))
        for i in (1, 2, 3):
            for j in {1, 2, 3} - {i}:
                fleet[i].expect(lambda e, j=j: e.get("event") == "joined" and e["agent"] == j, 8.0, since=0)
        fleet[1].request("propose", "proposed", name="/t/x", value=[1, 2])
        for i in (1, 2, 3):
            fleet[i].wait_decision("/t/x", [1, 2], timeout=8.0)
        time.sleep(2.0)
        links = fleet[1].request("team", "team")["links"]
        # two impaired crossings give 20 ms, one would give 10; a loaded machine adds scheduling
        # delay on top (28 ms seen with a benchmark beside the suite), never takes it away
        assert 15.0 <= 2 * links["2"]["delay_ms"] <= 40.0
        counts = net.stats()
        assert counts["lost"] / counts["in"] == pytest.approx(0.3, abs=0.1)
        # TCP through the same hub, impaired less (a lost SYN costs TCP a second)
        net.set_model(Impairment(loss=0.05, delay=0.010, diversity=0.001))
        server = subprocess.Popen([*net.prefix(2), sys.executable, "-c",
                                   "import socket; s=socket.create_server(('0.0.0.0', 47001)); c,_=s.accept();"
                                   "print(len(c.recv(1000)), flush=True)"], stdout=subprocess.PIPE, text=True)
        try:
            time.sleep(0.5)
            client = subprocess.run([*net.prefix(1), sys.executable, "-c",
                                     f"import socket; c=socket.create_connection(('{net.address(2)}', 47001), 10);"
                                     "c.sendall(b'x' * 100); c.close()"], capture_output=True, text=True, timeout=30)
            assert client.returncode == 0, client.stderr
            assert server.communicate(timeout=30)[0].strip() == "100"
        finally:
            server.kill()
    listed = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout
    assert net.hub not in listed and not any(name in listed for name in net.names.values())
