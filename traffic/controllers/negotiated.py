"""What the PROViDE controllers share: vehicle agents in junction communication zones.

Every vehicle that enters a junction's zone becomes an agent of that junction: it gets a PROViDE
node on the junction's :class:`JunctionMedium` (a simulated medium with the Car2Car radio) and
an ALICA engine running the crossing plan (:mod:`traffic.crossing`), whose behaviours decide the
vehicle's speed. When the vehicle leaves the zone it announces its disengagement and leaves the
medium. A vehicle at two junctions at once (on a grid) is an agent of both. Of a queue, only
the first ``team_per_lane`` vehicles that have not reached the line are agents; the others join
as those ahead cross.

Each simulation step the controller (1) copies every vehicle's position into the media, (2)
advances the media to the step's time, so every message and protocol timer due since the last
step is processed at its exact time, (3) gives every agent what its sensors see and who its
radio hears, (4) ticks every agent's engine at the step's time, (5) takes a right back from a
vehicle that can still stop when a vehicle it sees but cannot hear could contest it, or when it
is on another link than its right is for (:mod:`traffic.perception`), (6) commands the speeds
the behaviours asked for, and (7) checks the safety invariant: a vehicle whose front reaches a
conflict area without the right to it, or on another link than its right, is recorded
(``entered_without_right``), one that stands still for lack of a right is recorded as
``stopped_for_agreement``.

Lane changes: a right is for one link, and a lane change moves a vehicle onto another. In a
zone, vehicles change lanes only where their route needs it (SUMO's strategic changes; none for
speed or to keep right), and from the moment they hold a right until they leave the zone not at
all.

The behaviours' speed wishes stand until they run again (ALICA runs behaviours at their own
frequency); the strategy's *envelope* is applied every step regardless: without a right to
cross, never faster than the speed from which the vehicle can still stop before the line.

Vehicles read their own clocks: each agent's local clock has a small seeded offset and drift (a
GNSS-disciplined clock), PROViDE synchronises them (7.3.6), and plans are in synchronised time.
"""

from __future__ import annotations

import functools
import itertools
import random
from collections.abc import Mapping
from dataclasses import dataclass, field

from alica import Engine, EngineConfig, ProvidePort
from cnsmt import CNSMT, LoweringCache
from provide import AgentJoined, AgentLeft, Event, LeaveReason, LocalClock, Node, NodeConfig, SimNetwork
from traffic.controllers.base import ControlContext, Controller, Traffic
from traffic.controllers.speeds import SpeedCommander
from traffic.crossing import CrossingStrategy, VehicleBeliefs, crossing_program
from traffic.geometry import Link
from traffic.occupancy import stopping_speed
from traffic.perception import Sensors, can_stop
from traffic.radio import Car2CarRadio
from traffic.session import (LANE_CHANGE_MODE_LOCKED, LANE_CHANGE_MODE_STRATEGIC, LANE_CHANGE_MODE_SUMO,
                             SPEED_MODE_OWN_RIGHT_OF_WAY, VehicleState)
from traffic.zones import Approach

__all__ = ["CrossingAgent", "JunctionMedium", "NegotiatedController"]

STOPPED_SPEED = 0.1
#: Vehicles' local clocks: offsets up to a millisecond and drifts up to 2 ppm (GNSS-disciplined).
CLOCK_OFFSET_S = 1e-3
CLOCK_DRIFT = 2e-6
#: How long a vehicle that left a zone may stay on its medium to finish its last distributions.
LINGER_S = 2.0
#: Peers' heartbeats echoed in each heartbeat, the ones waiting longest first (a peer measures
#: its round trip to this vehicle from the echo). Echoing every peer in every heartbeat made a
#: heartbeat grow with the team and heartbeats the largest share of a vehicle's traffic (21 of
#: 38 kB per crossing at the design demand); two a beat still give each of ten peers a round
#: trip every half second.
ECHOES_PER_HEARTBEAT = 2
#: Lowered planning problems the vehicles' solvers share: every vehicle asks queries of the same
#: few shapes (a slot query's shape is the number of windows it must respect), and one vehicle
#: asks too few for a cache of its own to pay.
LOWERED_PROBLEMS = 64
#: ALICA plan trees every two seconds: a tree also goes out at once whenever the plan's state
#: changes, the vehicles share one plan and one task (no allocation waits on a teammate's tree),
#: and a goodbye makes the engines forget a vehicle, so the refresh only repairs a lost change.
#: (One that vanishes without a goodbye stays in the others' ALICA teams for equation 3.2's 22
#: trees, 44 s; no right rests on that team, rights rest on PROViDE's and on the sensors.)
#: Every half second they were 2.2 kB of a vehicle's traffic per crossing at the design demand,
#: every two seconds 0.7 kB, at the same time loss.
PLAN_TREE_PERIOD_S = 2.0
#: A vehicle queued out of its junction's team joins at the latest this long (at its speed)
#: before it would need the stopping envelope.
ADMIT_HORIZON_S = 2.0


class JunctionMedium:
    """One junction's communication zone: a seeded simulated medium with the Car2Car radio.

    Agent ids are small integers handed out in arrival order; frames put on the air are counted
    for the sending vehicle in the run's recorder.
    """

    def __init__(self, junction: str, context: ControlContext, seed: int, node_config: NodeConfig) -> None:
        self.junction = junction
        self.node_config = node_config
        self._recorder = context.recorder
        self._rng = random.Random(seed)
        self.radio = Car2CarRadio(context.radio, on_frame=self._frame)
        self.net = SimNetwork(seed=seed, channel=self.radio)
        self.agents: dict[str, int] = {}
        self.vehicles: dict[int, str] = {}
        self._departing: dict[str, float] = {}
        self._next_id = 1

    def _frame(self, agent: int, size: int) -> None:
        self._recorder.message(self.vehicles[agent], size)

    def join(self, vehicle: str, position: tuple[float, float]) -> Node:
        agent = self._next_id
        self._next_id += 1
        clock = LocalClock(self._rng.uniform(-CLOCK_OFFSET_S, CLOCK_OFFSET_S),
                           self._rng.uniform(-CLOCK_DRIFT, CLOCK_DRIFT))
        node = Node(agent, self.node_config, now=clock.local(self.net.now))
        self.agents[vehicle] = agent
        self.vehicles[agent] = vehicle
        self.net.add(node, clock=clock, position=position)
        return node

    def depart(self, vehicle: str, now: float) -> None:
        """The vehicle left the zone: it stays on the air until its last distributions (the
        releases of what it held) are acknowledged, at most ``LINGER_S``, then leaves."""
        self._departing[vehicle] = now + LINGER_S

    def update(self, states: Mapping[str, VehicleState], now: float) -> None:
        """Copy positions into the medium, process everything due up to ``now``, and let go of
        departed vehicles whose node is idle (or whose linger time is over)."""
        for vehicle, agent in self.agents.items():
            state = states.get(vehicle)
            if state is not None:
                self.net.set_position(agent, (state.x, state.y))
        self.net.run_until(now)
        for vehicle, deadline in list(self._departing.items()):
            node = self.net.nodes[self.agents[vehicle]]
            if not node.busy or now >= deadline:
                self._leave(vehicle)

    def _leave(self, vehicle: str) -> None:
        """Announce the disengagement, voiding the vehicle's proposals (7.5.3), then go."""
        del self._departing[vehicle]
        agent = self.agents.pop(vehicle)
        self.net.nodes[agent].leave(self.net.local_time(agent), withdraw=True, copies=2)
        self.net.run_until(self.net.now)          # the goodbyes go out at the current time
        self.net.remove(agent)
        self.radio.forget(agent)
        del self.vehicles[agent]

    def local_time(self, vehicle: str) -> float:
        return self.net.local_time(self.agents[vehicle])

    def heard_by(self, vehicle: str, local_now: float) -> frozenset[str]:
        """The vehicles in the vehicle's PROViDE team estimate (those its radio hears)."""
        node = self.net.nodes[self.agents[vehicle]]
        names = self.vehicles
        return frozenset(names[a] for a in node.team(local_now) if a in names and names[a] != vehicle)


@dataclass
class CrossingAgent:
    """A vehicle as an agent of one junction: its node, its engine and its beliefs."""

    beliefs: VehicleBeliefs
    node: Node
    engine: Engine


@dataclass
class _JunctionAgents:
    medium: JunctionMedium
    agents: dict[str, CrossingAgent] = field(default_factory=dict)


class NegotiatedController(Controller):
    """Base of the PROViDE controllers; a subclass supplies the crossing strategy."""

    speed_mode = SPEED_MODE_OWN_RIGHT_OF_WAY
    uses_radio = True
    uses_perception = True

    @dataclass(frozen=True)
    class Params(Controller.Params):
        team_per_lane: int = 2
        """At most this many vehicles per approach lane that have not reached the stop line are
        agents of the junction; the ones queued behind join as those ahead cross (or sooner, if
        they come close enough to the line to need the stopping envelope). They cannot cross
        before the vehicles ahead of them anyway, and every agent acknowledges every proposal,
        so an unbounded queue (a saturated junction) would make each negotiation round cost more
        with every vehicle that joins it. Two let a follower plan behind its leader's slot."""

        def problems(self) -> dict[str, str]:
            return {} if self.team_per_lane >= 1 else {"team_per_lane": f"must be >= 1, got {self.team_per_lane}"}

    params: Params

    def __init__(self, params: Controller.Params, context: ControlContext) -> None:
        super().__init__(params, context)
        self.speeds = SpeedCommander(context.commands)
        seeds = random.Random(context.rng.random())
        self.node_config = self.node_config_for(context)
        self.junctions = {
            junction: _JunctionAgents(JunctionMedium(junction, context, seeds.randrange(2**31), self.node_config))
            for junction in sorted(context.geometry.junctions)
        }
        self.strategy = self.make_strategy()
        self.program = crossing_program()
        self.engine_config = EngineConfig(plan_tree_period=PLAN_TREE_PERIOD_S)
        self._solver_seed = seeds.randrange(2**31)
        self._lowerings = LoweringCache(size=LOWERED_PROBLEMS)
        self._arrivals: list[Approach] = []
        self.sensors = Sensors(context.perception.range_m, context.geometry, context.kinematics, self._moves)
        self._move_links: dict[tuple[str, str], tuple[Link, ...]] = {}
        self._lane_modes: dict[str, int] = {}

    # ------------------------------------------------------------------ for subclasses

    def make_strategy(self) -> CrossingStrategy:
        raise NotImplementedError

    def node_config_for(self, context: ControlContext) -> NodeConfig:
        """PROViDE settings: heartbeats at the radio's beacon rate, ids wide enough for long runs,
        the vehicle's junction scope only, and ``ECHOES_PER_HEARTBEAT`` echoes per heartbeat."""
        return NodeConfig(heartbeat_period=1.0 / context.radio.beacon_hz, id_bits=20,
                          prior_delay=context.radio.delay_mean_s,
                          prior_diversity=context.radio.delay_diversity_s, scopes=("/junction",),
                          max_echoes=ECHOES_PER_HEARTBEAT)

    # ------------------------------------------------------------------ hooks

    def on_zone_enter(self, time: float, approach: Approach) -> None:
        self._arrivals.append(approach)

    def _admit(self, approach: Approach, traffic: Traffic) -> None:
        """Make the vehicle an agent of the junction (at the step, where its position is known)."""
        junction = self.junctions[approach.junction]
        state = traffic.states[approach.vehicle]
        node = junction.medium.join(approach.vehicle, (state.x, state.y))
        node.add_listener(functools.partial(self._team_event, approach.junction, approach.vehicle))
        beliefs = VehicleBeliefs(vehicle=approach.vehicle, junction=approach.junction, node=node,
                                 kinematics=self.context.kinematics(approach.vehicle),
                                 geometry=self.context.geometry, step=self.context.step_length,
                                 strategy=self.strategy, approach=approach)
        beliefs.local_now = junction.medium.local_time(approach.vehicle)
        self.strategy.joined(beliefs)
        engine = Engine(self.program, node.id, "vehicle", ProvidePort(node), world=beliefs,
                        config=self.engine_config,
                        solver=CNSMT(seed=self._solver_seed, lowerings=self._lowerings))
        junction.agents[approach.vehicle] = CrossingAgent(beliefs, node, engine)

    def on_zone_leave(self, time: float, vehicle: str, junction: str) -> None:
        self._arrivals = [a for a in self._arrivals if (a.vehicle, a.junction) != (vehicle, junction)]
        self._move_links.pop((vehicle, junction), None)
        agents = self.junctions[junction]
        agent = agents.agents.pop(vehicle, None)
        if agent is None:
            return
        b = agent.beliefs
        b.left_zone = True                       # the crossing is over: one last tick ends the plan
        b.local_now = agents.medium.local_time(vehicle)
        agent.engine.tick(b.local_now)
        self.strategy.left(b)
        agents.medium.depart(vehicle, time)
        self._count_rules(agent)

    def close(self) -> None:
        """The run ended: the plans of the vehicles still in a zone are counted too."""
        for junction in self.junctions.values():
            for agent in junction.agents.values():
                self._count_rules(agent)

    def _count_rules(self, agent: CrossingAgent) -> None:
        """What the vehicle's plan did at the junction, for ``details.json``'s ``alica_rules``."""
        stats = agent.engine.stats
        succeeded = agent.engine.states().get("Crossing") == "Left"
        self.context.recorder.plan_ran({rule.value: n for rule, n in stats.rules.items() if n}, succeeded,
                                       stats.forgotten)

    def _team_event(self, junction: str, vehicle: str, event: Event) -> None:
        """The vehicle's node saw its team change (counted for ``details.json``'s
        ``team_changes``); a vehicle that said goodbye is forgotten by the vehicle's ALICA
        engine at once, not after its plan-tree messages time out."""
        if isinstance(event, AgentJoined):
            self.context.recorder.team_changed("joined")
        elif isinstance(event, AgentLeft):
            self.context.recorder.team_changed(f"left_{event.reason.value}")
            agent = self.junctions[junction].agents.get(vehicle)
            if agent is not None and event.reason is LeaveReason.ANNOUNCED:
                agent.engine.forget(event.agent, event.time)

    def on_arrive(self, time: float, vehicle: str) -> None:
        self._lane_modes.pop(vehicle, None)

    def _moves(self, vehicle: str, junction: str) -> tuple[Link, ...]:
        """Every link of the vehicle's move through the junction (it may still change lanes)."""
        key = (vehicle, junction)
        links = self._move_links.get(key)
        if links is None:
            links = next((c.links for c in self.context.route_crossings(vehicle) if c.junction == junction), ())
            self._move_links[key] = links
        return links

    # ------------------------------------------------------------------ per step

    def _admissible(self, approach: Approach, traffic: Traffic) -> bool:
        """Whether the vehicle joins now: fewer than ``team_per_lane`` vehicles ahead on its lane
        are still approaching, or driving on for ``ADMIT_HORIZON_S`` it could no longer stop
        before the line (it must be under the envelope before then)."""
        room = approach.distance - approach.speed * ADMIT_HORIZON_S
        if stopping_speed(room, self.context.kinematics(approach.vehicle), self.context.step_length) <= approach.speed:
            return True
        ahead = 0
        for other in traffic.lane_order(approach.junction, approach.lane):
            if other.vehicle == approach.vehicle:
                return True
            if not other.inside:
                ahead += 1
                if ahead >= self.params.team_per_lane:
                    return False
        return True

    def step(self, traffic: Traffic) -> None:
        waiting = []
        for arrival in self._arrivals:
            approach = traffic.approaches.get((arrival.vehicle, arrival.junction), arrival)
            if approach.inside or self._admissible(approach, traffic):
                self._admit(approach, traffic)
            else:
                waiting.append(arrival)
        self._arrivals = waiting
        recorder = self.context.recorder
        lane_modes: dict[str, int] = {}
        for name, junction in self.junctions.items():
            medium = junction.medium
            medium.update(traffic.states, traffic.time)
            zone = traffic.zone(name)
            agents = junction.agents
            sight = self.sensors.scan(traffic.states, (a for a in zone if a.vehicle in agents), name, agents)
            for a in zone:
                lane_modes.setdefault(a.vehicle, LANE_CHANGE_MODE_STRATEGIC)
            for vehicle, agent in agents.items():
                approach = traffic.approaches.get((vehicle, name))
                if approach is None:
                    continue
                beliefs = agent.beliefs
                had_right = beliefs.has_right
                local_now = medium.local_time(vehicle)
                beliefs.observe(traffic.time, local_now, approach, traffic.leader(approach),
                                self._seen_behind(approach, traffic), sight.get(vehicle),
                                medium.heard_by(vehicle, local_now))
                agent.engine.tick(beliefs.local_now)
                self._hold(beliefs)
                if beliefs.has_right and not had_right and beliefs.asked_at is not None:
                    recorder.decision(vehicle, traffic.time - beliefs.asked_at)
                if self.strategy.violates(beliefs) or self._off_link(beliefs):
                    recorder.entered_without_right(vehicle, name)
                elif approach.speed < STOPPED_SPEED and not beliefs.has_right and not approach.inside:
                    recorder.stopped_for_agreement(vehicle, name)
                if beliefs.has_right:
                    lane_modes[vehicle] = LANE_CHANGE_MODE_LOCKED
                self.speeds.want(vehicle, beliefs.speed_wish)
                self.speeds.want(vehicle, self.strategy.envelope(beliefs))
        self.speeds.apply(traffic.states)
        self._set_lane_modes(lane_modes, traffic.states)

    def _seen_behind(self, approach: Approach, traffic: Traffic) -> tuple[Approach, ...]:
        """The followers on the vehicle's lane within its sensors' range (none once it is inside)."""
        if approach.inside:
            return ()
        reach = approach.distance + self.context.perception.range_m
        return tuple(itertools.takewhile(lambda f: f.distance <= reach, traffic.followers(approach)))

    def _hold(self, b: VehicleBeliefs) -> None:
        """Take the right back from a vehicle that can still stop, when it is on another link
        than the right is for (a lane change) or a vehicle it sees but cannot hear could contest
        it (:mod:`traffic.perception`)."""
        a = b.approach
        if not b.has_right or a.inside or a.link is None:
            return
        on_link = self.strategy.right_link(b) == a.link.id
        if on_link and b.objection(a.link, lambda: self.strategy.clearance(b), everyone=not b.agreed) is None:
            return
        if can_stop(a, b.kinematics, self.context.step_length):
            self.strategy.give_up(b)
            if on_link:
                self.context.recorder.yielded_to_unheard(b.vehicle, b.junction)

    def _off_link(self, b: VehicleBeliefs) -> bool:
        """Inside the junction on another link than the right it holds is for."""
        a = b.approach
        return b.has_right and a.inside and a.link is not None and self.strategy.right_link(b) != a.link.id

    def _set_lane_modes(self, wanted: dict[str, int], states: Mapping[str, VehicleState]) -> None:
        """Strategic lane changes only in a zone, none while holding a right; SUMO's default
        again once out of every zone. SUMO is called only on a change."""
        commands = self.context.commands
        for vehicle in list(self._lane_modes):
            if vehicle not in wanted:
                if vehicle in states:
                    commands.set_lane_change_mode(vehicle, LANE_CHANGE_MODE_SUMO)
                del self._lane_modes[vehicle]
        for vehicle, mode in wanted.items():
            if self._lane_modes.get(vehicle) != mode and vehicle in states:
                commands.set_lane_change_mode(vehicle, mode)
                self._lane_modes[vehicle] = mode
