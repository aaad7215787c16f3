"""The mutex prototype (12.2, 8.9) on the simulated medium, with its safety property test."""

from __future__ import annotations

import math
import os
import random

import pytest

from provide import AgentLeft, LinkModel, LocalClock, MsgType, Node, NodeConfig, SimNetwork, UniformChannel
from provide.prototypes import LockView, Mutex, MutexState, MutexVariant
from provide.prototypes.mutex import MAX_GENERATION, MUTEX_ORDER
from tests.provide.conftest import Team

NAME = "/junction/J1/area3"
CONFIG = NodeConfig(heartbeat_period=0.2)


def mutexes(team: Team, variant: MutexVariant = MutexVariant.STRICT, lease: float = 2.0) -> dict[int, Mutex]:
    return {a: Mutex(node, NAME, variant, lease=lease, now=team.now(a)) for a, node in team.nodes.items()}


def holders(team: Team, mx: dict[int, Mutex]) -> list[int]:
    return [a for a in team.net.nodes if mx[a].held(team.now(a))]


def test_simultaneous_requests_are_granted_one_at_a_time_first_come_first_served():
    team = Team(3, config=CONFIG, seed=3)
    mx = mutexes(team)
    team.run(1.0)
    order = [2, 3, 1]
    for k, a in enumerate(order):                      # requests 1 ms apart, before any arrives
        team.net.at(1.0 + 0.001 * k, lambda a=a: mx[a].request(team.now(a)))
    granted: list[int] = []
    while team.net.now < 3.0 and len(granted) < 3:
        team.run(team.net.now + 0.005)
        now_holding = holders(team, mx)
        assert len(now_holding) <= 1
        for a in now_holding:
            granted.append(a)
            mx[a].release(team.now(a))
    assert granted == order                            # the earliest request wins each round
    assert all(mx[a].grants == 1 for a in order)


def test_holder_is_not_displaced_by_a_later_request_even_from_an_early_clock():
    team = Team(3, config=CONFIG, seed=4)
    mx = mutexes(team)
    team.run(1.0)
    assert mx[1].request(team.now(1)) is False
    team.run(1.2)
    assert mx[1].held(team.now(1))
    # a newcomer whose clock reads 5 s behind everybody else's requests at once: its request
    # time is the earliest of all, but the granted claim outranks every claim not granted
    clock = LocalClock(offset=-5.0)
    late = Node(4, CONFIG, now=clock.local(team.net.now))
    team.net.add(late, clock=clock)
    team.nodes[4] = late
    mx[4] = Mutex(late, NAME, now=team.now(4))
    mx[4].request(team.now(4))                         # claims only after settling (0.6 s)
    mx[2].request(team.now(2))
    for _ in range(100):
        team.run(team.net.now + 0.01)
        assert holders(team, mx) == [1]
    assert mx[4].holder(team.now(4)) == 1 and mx[4].state(team.now(4)) is MutexState.WAITING
    mx[1].release(team.now(1))
    team.run(team.net.now + 1.0)
    assert len(holders(team, mx)) == 1 and holders(team, mx)[0] in (2, 4)


def test_a_vanished_holder_blocks_until_its_lease_ends_and_it_is_forgotten():
    """The waiter takes over once the holder's claim has expired and the holder, dropped from
    the team estimate for missed heartbeats, has been silent for ``memory`` (one lease)."""
    team = Team(3, config=CONFIG, seed=5)
    mx = mutexes(team, lease=1.5)
    left: list[float] = []
    team[2].add_listener(lambda e: left.append(team[2].sync_time(team.now(2)))
                         if isinstance(e, AgentLeft) and e.agent == 1 else None)
    team.run(1.0)
    mx[1].request(team.now(1))
    team.run(1.2)
    assert mx[1].held(team.now(1))
    validity = team[1].proposals(NAME, team.now(1))[1].validity
    mx[2].request(team.now(2))
    team.net.remove(1)                                 # crashes while holding
    first_grant = None
    while team.net.now < 6.0 and first_grant is None:
        team.run(team.net.now + 0.005)
        if mx[2].held(team.now(2)):
            first_grant = team[2].sync_time(team.now(2))
    assert len(left) == 1 and first_grant is not None
    ready = max(validity, left[0] + mx[2].memory)
    assert ready <= first_grant < ready + 0.1


def test_a_holder_cut_off_at_its_grant_loses_the_lock_with_its_supporters_copies():
    """Agent 1 is cut off for 1 s the moment it learns it is granted, so its granted mark never
    leaves; it keeps renewing its lease. Its right ends when the supporters' copies of its claim
    expire in its store (lease 1 s from the claim at 1.0), not with its own renewed lease; it
    cannot take the lock back alone while it remembers the others; and nobody ever holds the
    lock together with it."""
    team = Team(3, config=CONFIG, seed=10, diversity=0.0)
    mx = mutexes(team, lease=1.0)
    channel = team.net.channel

    cuts: list[float] = []

    def cut_off_at_grant(change):
        view = LockView.parse(change.new.value) if change.new is not None else None
        if change.agent == 1 and view is not None and view.granted and not cuts:
            cuts.append(team.net.now)
            for b in (2, 3):
                channel.set_link(1, b, LinkModel(1.0))
                team.net.at(team.net.now + 1.0, lambda b=b: channel.set_link(1, b, channel.default))

    team[1].subscribe(NAME, cut_off_at_grant)
    team.run(1.0)
    mx[1].request(team.now(1))
    team.run(1.002)                                     # agent 2 asks second, not in a tie
    mx[2].request(team.now(2))
    lost_at = None
    while team.net.now < 4.0:
        team.run(team.net.now + 0.01)
        one, two = mx[1].held(team.now(1)), mx[2].held(team.now(2))
        assert not (one and two)
        if one and round(team.net.now * 100) % 30 == 0:
            mx[1].renew(team.now(1))                    # renewals that reach nobody
        if mx[1].grants and not one and lost_at is None:
            lost_at = team.net.now
            with pytest.raises(RuntimeError, match="does not hold"):
                mx[1].renew(team.now(1))
            renewed = team[1].proposals(NAME, team.now(1))[1].validity
    assert lost_at is not None and 1.9 < lost_at < 2.0 < renewed
    assert len(holders(team, mx)) == 1                  # together again: one holder


@pytest.mark.parametrize("restarted", [True, False])
def test_an_agent_restarting_inside_a_partition_does_not_take_a_held_lock(restarted):
    """Agent 2 holds the lock and renews it; agent 3 crashes and restarts cut off from everyone
    for 0.8 s and asks for the lock at once. Having heard nobody since it started, it must not
    be granted alone before its memory (one lease) has passed, by which time the partition has
    healed and it sees 2's claim. Without ``restarted`` it takes the lock beside 2 after its
    settle time: the case the flag exists for."""
    team = Team(3, config=CONFIG, seed=14, diversity=0.0)
    mx = mutexes(team, lease=2.0)
    channel = team.net.channel
    team.run(1.0)
    mx[2].request(team.now(2))
    team.run(1.5)
    assert mx[2].held(team.now(2))
    clock = team.net.clocks[3]
    team.net.remove(3)
    node = Node(3, team.config, now=clock.local(team.net.now), incarnation=2)
    for b in (1, 2):
        channel.set_link(3, b, LinkModel(1.0))
        team.net.at(team.net.now + 0.8, lambda b=b: channel.set_link(3, b, channel.default))
    team.net.add(node, clock=clock)
    team.nodes[3] = node
    mx[3] = Mutex(node, NAME, lease=2.0, now=team.now(3), restarted=restarted)
    mx[3].request(team.now(3))
    both = False
    while team.net.now < 4.0:
        team.run(team.net.now + 0.01)
        if mx[2].held(team.now(2)) and round(team.net.now * 100) % 30 == 0:
            mx[2].renew(team.now(2))
        both |= mx[2].held(team.now(2)) and mx[3].held(team.now(3))
    assert both is not restarted
    if restarted:
        assert mx[2].held(team.now(2)) and mx[3].state(team.now(3)) is MutexState.WAITING


def test_a_supporter_leaving_with_a_goodbye_neither_ends_a_hold_nor_delays_the_next_grant():
    """Regression (provide-mutex, half demand, seed 5): a vehicle that had supported a holder's
    claim left the zone with a withdrawing goodbye; its voided copy ended the hold for one step,
    while the holder was inside the area. An agent that announced its departure can take nothing
    over: the hold goes on, and the next strict grant does not wait for the memory to pass."""
    team = Team(3, config=CONFIG, seed=3)
    mx = mutexes(team, lease=2.0)
    team.run(1.0)
    mx[1].request(team.now(1))
    team.run(1.3)
    assert holders(team, mx) == [1]
    team[3].leave(team.now(3), withdraw=True)
    team.run(team.net.now)
    team.net.remove(3)
    for _ in range(50):
        team.run(team.net.now + 0.01)
        assert mx[1].held(team.now(1))
    assert mx[1].grants == 1                            # one hold, not ended and granted again
    mx[2].request(team.now(2))
    mx[1].release(team.now(1))
    start = team.net.now
    while not mx[2].held(team.now(2)):
        team.run(team.net.now + 0.01)
        assert team.net.now - start < 0.5              # the memory (one lease, 2 s) is not waited


def test_withdrawing_a_request_not_yet_granted_frees_the_lock_for_others():
    team = Team(3, config=CONFIG, seed=6)
    mx = mutexes(team)
    team.run(1.0)
    mx[1].request(team.now(1))
    team.run(1.2)
    mx[2].request(team.now(2))                         # waits behind 1
    team.run(1.4)
    assert mx[2].state(team.now(2)) is MutexState.WAITING
    mx[2].release(team.now(2))                         # gives up
    mx[1].release(team.now(1))
    mx[3].request(team.now(3))
    team.run(1.8)
    assert holders(team, mx) == [3]
    assert mx[2].state(team.now(2)) is MutexState.IDLE


def test_renewing_keeps_the_lock_past_the_first_lease_without_a_gap():
    team = Team(3, config=CONFIG, seed=7)
    mx = mutexes(team, lease=1.0)
    team.run(1.0)
    mx[1].request(team.now(1))
    mx[2].request(team.now(2))
    team.run(1.3)
    assert holders(team, mx) == [1]
    for step in range(300):                            # 3 s, renewing every 0.4 s
        if step % 40 == 0:
            mx[1].renew(team.now(1))
        team.run(team.net.now + 0.01)
        assert holders(team, mx) == [1]
    with pytest.raises(RuntimeError, match="does not hold"):
        mx[2].renew(team.now(2))


def test_a_holding_is_secure_until_the_earliest_copy_it_rests_on_expires():
    team = Team(3, config=CONFIG, seed=7)
    mx = mutexes(team, lease=1.0)
    team.run(1.0)
    assert mx[1].secure_until(team.now(1)) == -math.inf
    mx[1].request(team.now(1))
    team.run(1.3)
    assert holders(team, mx) == [1]
    now = team.now(1)
    copies = team[1].proposals(NAME, now)
    secure = mx[1].secure_until(now)
    assert secure == pytest.approx(min(p.validity for p in copies.values()) - mx[1].guard)
    assert team[1].sync_time(now) < secure < copies[1].validity
    mx[1].renew(now)
    team.run(1.5)
    assert mx[1].secure_until(team.now(1)) > secure + 0.15     # the renewal reached every supporter
    assert mx[2].secure_until(team.now(2)) == -math.inf


def test_weak_variant_asks_only_agents_in_range_and_costs_less():
    def cost(variant: MutexVariant) -> tuple[int, list[int]]:
        team = Team(4, config=CONFIG, seed=8, diversity=0.0)
        mx = mutexes(team, variant)
        team.run(1.0)
        before = sum(c.messages for c in team.net.counters.values())
        heartbeats = sum(c.sent[MsgType.HEARTBEAT] for c in team.net.counters.values())
        mx[1].request(team.now(1))
        team.run(1.3)
        total = sum(c.messages for c in team.net.counters.values()) - before
        total -= sum(c.sent[MsgType.HEARTBEAT] for c in team.net.counters.values()) - heartbeats
        return total, holders(team, mx)

    strict, weak = cost(MutexVariant.STRICT), cost(MutexVariant.WEAK)
    assert strict[1] == weak[1] == [1]
    assert weak[0] < strict[0] / 2                     # monotonic updates vs accepts, eq. 11.1/11.2

    team = Team(3, config=CONFIG, seed=9)
    mx = mutexes(team, MutexVariant.WEAK)
    team.run(1.0)
    team.net.remove(3)                                 # out of range: leaves the team estimate
    team.run(3.0)
    mx[1].request(team.now(1))
    team.run(3.3)
    assert holders(team, mx) == [1]


def test_a_release_after_a_lock_state_at_the_generation_limit_does_not_overflow():
    team = Team(2, config=CONFIG, seed=9)
    mx = mutexes(team)
    team.run(1.0)
    team.propose(2, NAME, [2**64 - 1, -1, 0.0, 0])         # beyond the limit: not a lock state
    team.run(1.2)
    mx[1].request(team.now(1))
    team.run(2.0)
    assert mx[1].held(team.now(1)) and LockView.parse(team[1].own(NAME, team.now(1))).generation == 0
    mx[1].release(team.now(1))
    team.run(2.2)
    team.propose(2, NAME, [MAX_GENERATION, -1, 0.0, 0])    # the last generation, free
    team.run(2.4)
    mx[1].request(team.now(1))                             # claims in that generation
    team.run(3.5)
    assert mx[1].held(team.now(1)) and LockView.parse(team[1].own(NAME, team.now(1))).generation == MAX_GENERATION
    mx[1].release(team.now(1))                             # the next generation is past the limit:
    team.run(4.0)                                          # not a lock state, and no overflow
    assert not mx[1].held(team.now(1))
    assert all(LockView.parse(p.value).generation == MAX_GENERATION
               for p in team[2].proposals(NAME, team.now(2)).values())


def test_lock_values_parse_strictly_and_bad_arguments_are_refused():
    assert LockView.parse([2, -1, 0.0, 0]) == LockView(2, None)
    assert LockView.parse([2, 5, 1.5, 1]) == LockView(2, 5, 1.5, True)
    for bad in ([2, 5, 1.5], "free", [-1, 5, 0.0, 0], [1, 0, 0.0, 0], [1, 2, float("nan"), 0], [1, 2, 0.0, 3],
                [MAX_GENERATION + 1, -1, 0.0, 0], [2**64 - 1, 5, 1.5, 1], [1, 2**63, 1.5, 1]):
        assert LockView.parse(bad) is None
    assert LockView.parse([MAX_GENERATION, -1, 0.0, 0]) == LockView(MAX_GENERATION, None)
    node = Node(1, CONFIG)
    with pytest.raises(ValueError, match="lease"):
        Mutex(node, NAME, lease=0.01, guard=0.02)


# ---------------------------------------------------------------------------------- property

def _run_mutex_scenario(seed: int) -> tuple[list[tuple[float, int, int]], dict[int, int], list[int]]:
    """Four agents cycle request/hold/release under random loss, delay, a loss burst cutting one
    agent off for up to 0.8 s, and one crash; then
    loss stops and every live agent asks once more. Returns violations of mutual exclusion
    (checked after every event), grants per agent, and live agents never granted at the end."""
    rng = random.Random(seed)
    loss, delay = rng.uniform(0.0, 0.4), rng.uniform(0.002, 0.02)
    channel = UniformChannel(loss, delay, delay * rng.uniform(0.0, 0.5))
    net = SimNetwork(seed=seed, channel=channel)
    config = NodeConfig(heartbeat_period=0.2, seed=seed)
    mx: dict[int, Mutex] = {}
    violations: list[tuple[float, int, int]] = []

    def check(agent: int) -> None:
        if agent in net.nodes and mx[agent].held(net.local_time(agent)):
            violations.extend((net.now, agent, b) for b in net.nodes
                              if b != agent and mx[b].held(net.local_time(b)))

    for a in range(1, 5):
        node = Node(a, config)
        net.add(node)
        mx[a] = Mutex(node, NAME, MutexVariant.STRICT, lease=1.0, guard=0.01, now=0.0)
        receive, wake = node.receive, node.wake        # check after every event of the node
        node.receive = lambda data, now, a=a, f=receive: (f(data, now), check(a))  # type: ignore[method-assign]
        node.wake = lambda now, a=a, f=wake: (f(now), check(a))                    # type: ignore[method-assign]

    plan = {a: ["idle", 1.0] for a in mx}               # phase, time of the next move
    grants = {a: 0 for a in mx}
    loss_ends, end = 5.0, 15.0
    final_round: set[int] = set()

    def step(a: int) -> None:
        if a not in net.nodes:
            return
        now, phase = net.local_time(a), plan[a]
        if phase[0] == "idle" and net.now >= phase[1] and (net.now < loss_ends or a in final_round):
            final_round.discard(a)
            phase[0] = "want"
            mx[a].request(now)
        elif phase[0] == "want" and mx[a].held(now):
            phase[:] = ["hold", net.now + rng.uniform(0.02, 0.25)]
            grants[a] += 1
        elif phase[0] == "hold" and net.now >= phase[1]:
            mx[a].release(now)
            phase[:] = ["idle", net.now + rng.uniform(0.0, 0.4)]
        check(a)

    for a in mx:
        net.every(0.02, lambda a=a: step(a), start=1.0 + 0.003 * a)
    if rng.random() < 0.75:
        victim = rng.randint(1, 4)
        net.at(rng.uniform(1.5, loss_ends), lambda: net.remove(victim))
    for _ in range(2):                                 # bursts: one agent hears nothing for a
        cut, start = rng.randint(1, 4), rng.uniform(1.5, loss_ends - 1.0)   # while (< lease)
        others = [b for b in mx if b != cut]
        net.at(start, lambda cut=cut, others=others: [channel.set_link(cut, b, LinkModel(1.0)) for b in others])
        net.at(start + rng.uniform(0.4, 0.9),
               lambda cut=cut, others=others: [channel.set_link(cut, b, channel.default) for b in others])

    def loss_stops() -> None:
        channel.default = LinkModel(0.0, channel.default.delay, channel.default.diversity)
        final_round.update(net.nodes)

    net.at(loss_ends, loss_stops)
    while net.now < end:
        net.run_until(net.now + 0.5)
        if net.now > loss_ends and not final_round and all(plan[a][0] == "idle" for a in net.nodes):
            break
    never = [a for a in net.nodes if a in final_round or plan[a][0] == "want"]
    return violations, grants, never


SEEDS = int(os.environ.get("PROVIDE_PROPERTY_SEEDS", "20"))


def test_strict_mutex_property_exclusion_and_eventual_grant_under_loss_delay_and_crashes():
    """Under random loss (0-40 %, and bursts), Laplace delay (2-20 ms) and a
    crash, two
    agents never both believe they hold the strict mutex at the same virtual time, and once loss
    stops every live agent's request is granted. ``PROVIDE_PROPERTY_SEEDS`` runs more seeds."""
    total_grants = 0
    for seed in range(SEEDS):
        violations, grants, never = _run_mutex_scenario(seed)
        assert not violations, f"seed {seed}: two holders at once {violations[:3]}"
        assert not never, f"seed {seed}: agents {never} never granted after loss stopped ({grants})"
        total_grants += sum(grants.values())
    assert total_grants > 15 * SEEDS                    # the scenario really contends for the lock


class _OneWay:
    """A lossless channel that drops the frames of the directed links in ``cut``."""

    def __init__(self) -> None:
        self.inner = UniformChannel(0.0, 0.005, 0.0005)
        self.cut: set[tuple[int, int]] = set()

    def transmit(self, net: SimNetwork, sender: int, dest: int | None, size: int) -> list[tuple[int, float]]:
        return [(r, t) for r, t in self.inner.transmit(net, sender, dest, size) if (sender, r) not in self.cut]


def _one_way_team(seed: int, lease: float) -> tuple[_OneWay, SimNetwork, dict[int, Node], dict[int, Mutex]]:
    """Agents 1-3 with a mutex each, on a channel whose directed links the test cuts."""
    channel = _OneWay()
    net = SimNetwork(seed=seed, channel=channel)
    nodes = {a: Node(a, CONFIG) for a in (1, 2, 3)}
    for node in nodes.values():
        net.add(node)
    return channel, net, nodes, {a: Mutex(node, NAME, lease=lease, now=0.0) for a, node in nodes.items()}


def test_withdrawing_a_claim_never_ends_a_grant_it_did_not_know_of():
    """Agents 1 and 3 do not hear each other, so 1 is granted the lock on 2's support alone;
    3, which has just stopped hearing 2 as well, claims it too, knowing of no claim, and waits
    for 2. 3's withdrawal must free only its own claim: a release that outranked every claim of
    its generation would make 2 drop its support and end 1's holding while 1 still needs it (a
    vehicle lost an area mid-junction on ``cross2`` at 50 % loss this way)."""
    channel, net, nodes, mx = _one_way_team(seed=9, lease=2.0)
    net.run_until(1.0)
    channel.cut = {(1, 3), (3, 1)}
    net.run_until(4.9)                                   # 1 and 3 lose each other, past memory
    assert 3 not in nodes[1].team(net.local_time(1)) and 1 not in nodes[3].team(net.local_time(3))
    channel.cut.add((2, 3))                              # 3 stops hearing 2, but remembers it
    mx[1].request(net.local_time(1))
    net.at(4.95, lambda: mx[3].request(net.local_time(3)))   # 3 sees the lock free and claims it
    net.run_until(5.5)
    assert mx[1].held(net.local_time(1))
    assert mx[3].state(net.local_time(3)) is MutexState.WAITING and not mx[3].held(net.local_time(3))
    granted = nodes[1].own(NAME, net.local_time(1))
    mx[3].release(net.local_time(3))
    for _ in range(100):
        net.run_until(net.now + 0.01)
        assert mx[1].held(net.local_time(1)), "a withdrawal ended another agent's grant"
        # not even for an instant: the holding is the grant of 5.0 s, never taken anew
        assert nodes[1].own(NAME, net.local_time(1)) == granted and mx[1].grants == 1
    channel.cut = set()
    mx[1].release(net.local_time(1))
    mx[3].request(net.local_time(3))
    net.run_until(net.now + 4.0)                         # 3's stale claim expires with its lease at worst
    assert [a for a in mx if mx[a].held(net.local_time(a))] == [3]


def test_asking_again_takes_up_a_withdrawn_claim_that_still_stands():
    """3's claim waits for 2, which hears nobody; 3 withdraws, but 1 still holds a copy of
    the claim, and a claim outranks the free state of its generation. Asking again takes the old
    claim up with its place in the order, instead of waiting a lease for the copies to expire,
    and it is granted once 2 hears it."""
    channel, net, nodes, mx = _one_way_team(seed=10, lease=5.0)
    net.run_until(1.0)
    channel.cut = {(3, 2), (1, 2)}
    mx[3].request(net.local_time(3))
    net.run_until(1.5)
    first = LockView.parse(nodes[1].own(NAME, net.local_time(1)))
    assert first is not None and first.holder == 3 and not mx[3].held(net.local_time(3))
    mx[3].release(net.local_time(3))
    net.run_until(1.8)
    mx[3].request(net.local_time(3))
    channel.cut = set()
    net.run_until(2.5)                                   # well within the 5 s lease
    assert mx[3].held(net.local_time(3))
    again = LockView.parse(nodes[3].own(NAME, net.local_time(3)))
    assert again is not None and again.requested == first.requested


def test_a_supporter_gone_with_a_goodbye_no_longer_counts_when_its_copy_would_have_expired():
    """Regression (provide-mutex, cross2, 50 % loss, seed 1): three supporters of a holder left
    with withdrawing goodbyes; their voided copies kept the validity of the claim they had
    copied, and when it passed the hold ended, mid-junction, although the holder had renewed
    its claim with everyone still there. Departed supporters take nothing over, ever: the hold
    stands as long as the holder renews it, and secure_until says so too."""
    team = Team(4, config=CONFIG, seed=11)
    mx = mutexes(team, lease=1.0)
    team.run(1.0)
    mx[1].request(team.now(1))
    team.run(1.3)
    assert holders(team, mx) == [1]
    team[3].leave(team.now(3), withdraw=True)
    team[4].leave(team.now(4), withdraw=True)
    team.run(team.net.now)
    team.net.remove(3)
    team.net.remove(4)
    for step in range(300):                            # 3 s, three leases, renewing every 0.4 s
        if step % 40 == 0:
            mx[1].renew(team.now(1))
        team.run(team.net.now + 0.01)
        assert mx[1].held(team.now(1)), f"hold ended {team.net.now - 1.3:.2f} s after the grant"
        assert mx[1].secure_until(team.now(1)) > team[1].sync_time(team.now(1))
    assert mx[1].grants == 1


def test_a_seized_lock_still_excludes_every_agent_that_hears_its_holder():
    """Agent 1's radio receives nothing, so its claim cannot gather support; it seizes the lock
    (its own claim stands in its view). Agents 2 and 3 hear it: neither is granted while 1
    holds, since 1's copy backs its own claim, and one of them is once 1 releases. Seizing is
    refused while another agent's claim stands."""
    channel, net, nodes, mx = _one_way_team(seed=12, lease=2.0)
    net.run_until(1.0)
    channel.cut = {(2, 1), (3, 1)}
    mx[1].request(net.local_time(1))
    net.run_until(1.5)
    assert not mx[1].held(net.local_time(1))              # no support reaches it
    assert mx[1].seize(net.local_time(1))
    mx[2].request(net.local_time(2))
    mx[3].request(net.local_time(3))
    for step in range(150):
        if step % 50 == 0:
            mx[1].renew(net.local_time(1))
        net.run_until(net.now + 0.01)
        assert [a for a in mx if mx[a].held(net.local_time(a))] == [1]
        assert not mx[2].seize(net.local_time(2))          # 1's granted claim stands in its view
    mx[1].release(net.local_time(1))
    channel.cut = set()
    net.run_until(net.now + 1.0)
    assert [a for a in mx if mx[a].held(net.local_time(a))] in ([2], [3])


def test_a_lock_seized_at_a_generation_the_team_left_behind_moves_on_and_still_excludes():
    """Agent 1, cut off, seizes the lock at generation 0 while 2, no longer hearing it, is
    granted the lock and releases it (generation 1). When the radio heals, the old release
    outranks 1's claim; the seized lock must move to generation 1 and stay held (a vehicle on
    ``cross2`` at 90 % loss lost an area mid-junction this way, and its copy would then have
    backed the next claim), and nobody else may be granted while 1 holds."""
    channel, net, nodes, mx = _one_way_team(seed=13, lease=2.0)
    net.run_until(1.0)
    channel.cut = {(1, 2), (1, 3), (2, 1), (3, 1)}
    mx[1].request(net.local_time(1))
    mx[2].request(net.local_time(2))
    net.run_until(1.5)
    assert mx[1].seize(net.local_time(1))
    while not mx[2].held(net.local_time(2)):            # until 1 is forgotten: 2 is granted
        net.run_until(net.now + 0.01)                   # on 3's support
        assert mx[1].held(net.local_time(1)) and net.now < 6.0
        if round(net.now * 100) % 50 == 0:
            mx[1].renew(net.local_time(1))
    mx[2].release(net.local_time(2))
    net.run_until(net.now + 0.1)
    assert LockView.parse(nodes[3].own(NAME, net.local_time(3))) == LockView(1, None)
    assert LockView.parse(nodes[1].own(NAME, net.local_time(1))).generation == 0
    channel.cut = set()
    mx[2].request(net.local_time(2))
    mx[3].request(net.local_time(3))
    for step in range(200):
        net.run_until(net.now + 0.01)
        assert [a for a in mx if mx[a].held(net.local_time(a))] == [1]
        if step % 50 == 0:
            mx[1].renew(net.local_time(1))
    assert all(LockView.parse(nodes[a].own(NAME, net.local_time(a))) ==
               LockView(1, 1, LockView.parse(nodes[1].own(NAME, net.local_time(1))).requested, True) for a in nodes)
    mx[1].release(net.local_time(1))
    net.run_until(net.now + 1.0)
    assert [a for a in mx if mx[a].held(net.local_time(a))] in ([2], [3])


def _run_seize_scenario(seed: int) -> tuple[list[str], int]:
    """Agent 1's radio fails in random bursts (incoming, and sometimes outgoing, links cut for
    0.2-1.5 s); it seizes the lock whenever it has waited 0.3 s, holds it for a while, renewing,
    and releases it. Agents 2 and 3 cycle request/hold/release. Returns what went wrong with a
    seized holding (lost to anything but another agent's granted claim, or the holder's copy
    backing another claim) and how often a holding moved to a later generation."""
    rng = random.Random(seed)
    channel, net, nodes, mx = _one_way_team(seed=seed, lease=1.0)
    faults: list[str] = []
    moved = 0
    plan = {a: ["idle", rng.uniform(1.0, 1.5)] for a in mx}
    burst_ends = 0.0
    seized: int | None = None                           # the generation agent 1 holds seized
    while net.now < 12.0:
        net.run_until(net.now + 0.01)
        if net.now >= burst_ends:
            deaf = rng.random() < 0.6
            mute = deaf and rng.random() < 0.5
            channel.cut = ({(2, 1), (3, 1)} if deaf else set()) | ({(1, 2), (1, 3)} if mute else set())
            burst_ends = net.now + rng.uniform(0.2, 1.5)
        now = net.local_time(1)
        if seized is not None:
            own = LockView.parse(nodes[1].own(NAME, now))
            if not mx[1].held(now):
                best = MUTEX_ORDER.favourite(nodes[1].proposals(NAME, now).values())
                view = None if best is None else LockView.parse(best.value)
                if view is None or view.holder in (None, 1) or not view.granted:
                    faults.append(f"t={net.now:.2f}: seized lock lost to {view}")
                plan[1] = ["idle", net.now + rng.uniform(0.2, 0.5)]
                seized = None
            elif own is None or own.holder != 1 or not own.granted:
                faults.append(f"t={net.now:.2f}: holder's copy is {own}")
            elif own.generation != seized:
                moved += 1
                seized = own.generation
        for a in mx:
            now, phase = net.local_time(a), plan[a]
            if phase[0] == "idle" and net.now >= phase[1]:
                mx[a].request(now)
                phase[:] = ["want", net.now + 0.3]
            elif phase[0] == "want" and mx[a].held(now):
                phase[:] = ["hold", net.now + rng.uniform(0.3, 1.5), net.now]
            elif phase[0] == "want" and a == 1 and net.now >= phase[1] and mx[a].seize(now):
                phase[:] = ["hold", net.now + rng.uniform(0.3, 1.5), net.now]
                seized = LockView.parse(nodes[1].own(NAME, now)).generation
            elif phase[0] == "hold":
                if net.now >= phase[1] or not mx[a].held(now):
                    mx[a].release(now)
                    if a == 1:
                        seized = None
                    phase[:] = ["idle", net.now + rng.uniform(0.2, 0.5)]
                elif net.now - phase[2] >= 0.3:
                    mx[a].renew(now)
                    phase[2] = net.now
    return faults, moved


def test_seized_locks_property_kept_until_another_agent_holds_and_never_backing_another_claim():
    """Over many seeds of a failing radio: a seized holding ends only by its release or by
    another agent's granted claim, and while it lasts the holder's copy is its own claim."""
    moved = 0
    for seed in range(SEEDS):
        faults, moves = _run_seize_scenario(seed)
        assert not faults, f"seed {seed}: {faults[:3]}"
        moved += moves
    assert moved > 0                                     # stale generations really arrive


def test_a_supporter_that_said_goodbye_after_timing_out_never_ends_the_holding():
    """Agent 1 is granted the lock on 2's and 3's support; 3 falls silent and times out of 1's
    team (its copy of the claim still valid), then its withdrawing goodbye arrives. No departure
    is reported for an agent already gone from the team, yet the goodbye voided its copy: the
    holding must outlast that copy's validity (a vehicle on ``grid`` at 95 % loss lost an area
    mid-junction when the void expired)."""
    channel, net, nodes, mx = _one_way_team(seed=14, lease=4.0)
    net.run_until(1.0)
    mx[1].request(net.local_time(1))
    net.run_until(1.3)
    assert mx[1].held(net.local_time(1))
    expires = nodes[1].proposals(NAME, net.local_time(1))[3].validity
    channel.cut = {(3, 1), (1, 3)}
    while 3 in nodes[1].team(net.local_time(1)):
        net.run_until(net.now + 0.05)
        assert net.now < expires - 1.0
    channel.cut = {(1, 3)}
    nodes[3].leave(net.local_time(3), withdraw=True)
    net.run_until(net.now + 0.05)
    assert nodes[1].proposals(NAME, net.local_time(1))[3].empty
    while net.now < expires + 2.0:
        net.run_until(net.now + 0.01)
        assert mx[1].held(net.local_time(1))
        assert mx[1].secure_until(net.local_time(1)) > nodes[1].sync_time(net.local_time(1))
        if round(net.now * 100) % 50 == 0:
            mx[1].renew(net.local_time(1))


def _run_goodbye_scenario(seed: int) -> tuple[list[str], int]:
    """Agent 1 holds the lock throughout, renewing; agents 2-5 each fall silent at a random time
    for 0.3-1.3 s (long enough, at times, to time out of 1's team) and then leave with a
    withdrawing goodbye that reaches 1 before the copy it voids would have expired. Returns the
    times the holding was lost (never, when every silent supporter said goodbye) and how many
    goodbyes arrived from agents already timed out of 1's team."""
    rng = random.Random(seed)
    channel = _OneWay()
    net = SimNetwork(seed=seed, channel=channel)
    nodes = {a: Node(a, CONFIG) for a in range(1, 6)}
    for node in nodes.values():
        net.add(node)
    mx = {a: Mutex(node, NAME, lease=2.0, now=0.0) for a, node in nodes.items()}
    net.run_until(1.0)
    mx[1].request(net.local_time(1))
    net.run_until(1.3)
    silent = {a: rng.uniform(1.5, 5.0) for a in range(2, 6)}
    goodbye = {a: t + rng.uniform(0.3, 1.3) for a, t in silent.items()}
    lost: list[str] = []
    late = 0
    while net.now < 8.0:
        net.run_until(net.now + 0.01)
        for a in range(2, 6):
            if abs(net.now - silent[a]) < 0.005:
                channel.cut |= {(a, 1), (1, a)}
            if abs(net.now - goodbye[a]) < 0.005:
                late += a not in nodes[1].team(net.local_time(1))
                channel.cut -= {(a, 1)}
                nodes[a].leave(net.local_time(a), withdraw=True)
        now = net.local_time(1)
        if not mx[1].held(now):
            lost.append(f"t={net.now:.2f}")
            break
        if round(net.now * 100) % 50 == 0:
            mx[1].renew(now)
    return lost, late


def test_goodbyes_property_a_supporter_that_said_goodbye_never_ends_a_holding():
    """Over many seeds, whether a silent supporter's goodbye arrives before or after it timed
    out of the holder's team, the holding outlasts every voided copy."""
    late = 0
    for seed in range(SEEDS):
        lost, goodbyes_after_timeout = _run_goodbye_scenario(seed)
        assert not lost, f"seed {seed}: holding lost at {lost}"
        late += goodbyes_after_timeout
    assert 0 < late < 4 * SEEDS                          # both kinds of goodbye occur
