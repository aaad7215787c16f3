"""Scenario files: what to simulate, read from TOML and checked before SUMO starts.

A scenario names a network (bundled, or a ``.net.xml`` of the user's), the demand (flows per route
and period, or a routes file), how long vehicles are inserted (``duration``) and how long the
simulation may run on so they can finish (``drain``), SUMO's step length and seed, the junction
communication zone, the radio, the controller with its parameters, metric thresholds, and what a
run must achieve (``[expect]``, judged by ``traffic check``, :mod:`traffic.check`). Every error
names the file, the key and the problem, e.g.
``cross.toml: radio.base_loss: must be in [0, 1], got 1.5``. The keys are documented in
``docs/traffic.md``.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import types
import typing
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import networks
from traffic.metrics import SUMMARY_KEYS

__all__ = [
    "BurstLoss",
    "ControllerConfig",
    "Demand",
    "EXPECTABLE_KEYS",
    "Expectation",
    "Flow",
    "MetricsConfig",
    "Numeric",
    "PerceptionConfig",
    "RadioConfig",
    "RatioBound",
    "SEED",
    "Scenario",
    "ScenarioError",
    "bundled_scenarios",
    "load_scenario",
    "parse_expect",
    "parse_table",
]

SCENARIO_DIR = Path(__file__).resolve().parent / "scenarios"
DEFAULT_SCENARIO = "demo"
SEED_MAX = 2**31 - 1
"""SUMO reads ``--seed`` into a C int: it refuses 2**31 and beyond."""


class ScenarioError(ValueError):
    """A scenario that cannot run; the message names the file, the key and the problem."""

    def __init__(self, source: str, key: str, problem: str) -> None:
        super().__init__(f"{source}: {key}: {problem}")
        self.source, self.key, self.problem = source, key, problem


@dataclass(frozen=True)
class Numeric:
    """The rule for one number: the same for a scenario key and for the command-line option that
    overrides it, so that a value is accepted or refused alike wherever it comes from.

    ``kind`` is ``int`` or ``float``; floats must be finite (TOML reads ``nan`` and ``inf``).
    The value must be at least ``low`` (more than it with ``low_open``) and at most ``high``.
    """

    kind: type
    low: float
    high: float | None = None
    low_open: bool = False

    def describe(self) -> str:
        if self.kind is int:
            return f"an integer in {self.low}..{self.high}" if self.high is not None else \
                f"an integer >= {self.low}"
        if self.high is not None:
            return f"a number in {'(' if self.low_open else '['}{self.low:g}, {self.high:g}]"
        return f"a finite number {'>' if self.low_open else '>='} {self.low:g}"

    def problem(self, value: Any) -> str | None:
        """None if ``value`` keeps the rule, else what is wrong with it."""
        if self.kind is int:
            ok = isinstance(value, int) and not isinstance(value, bool)
        else:
            ok = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
        ok = ok and (value > self.low if self.low_open else value >= self.low)
        ok = ok and (self.high is None or value <= self.high)
        return None if ok else f"must be {self.describe()}, got {value!r}"


SEED = Numeric(int, 0, SEED_MAX)
POSITIVE = Numeric(float, 0.0, low_open=True)
NON_NEGATIVE = Numeric(float, 0.0)
PROBABILITY = Numeric(float, 0.0, 1.0)
STEP_LENGTH = Numeric(float, 0.0, 1.0, low_open=True)
TIME_TO_TELEPORT = Numeric(float, -1.0)
DURATION = POSITIVE
"""``duration`` (also ``--duration``): seconds of demand, finite and positive."""


@dataclass(frozen=True)
class BurstLoss:
    """Gilbert-Elliott bursty loss: a two-state chain per receiver, stepped per message."""

    p_good_to_bad: float = 0.01
    p_bad_to_good: float = 0.25
    loss_bad: float = 0.8
    loss_good: float = 0.0

    def problems(self) -> dict[str, str]:
        return probability_problems(self, "p_good_to_bad", "p_bad_to_good", "loss_bad", "loss_good")


@dataclass(frozen=True)
class RadioConfig:
    """The Car2Car broadcast medium (docs/design.md, "The radio"); parsed and checked here, used by the radio.

    Loss to a receiver at distance ``d`` is ``base_loss + (1 - base_loss) * distance_loss *
    (d / range_m) ** distance_exponent`` inside the range and 1 outside it; delay is
    Laplace(``delay_mean_s``, ``delay_diversity_s``) plus the message's serialisation time at
    ``bit_rate_bps``.
    """

    range_m: float = 300.0
    base_loss: float = 0.0
    distance_loss: float = 0.2
    distance_exponent: float = 2.0
    delay_mean_s: float = 0.002
    delay_diversity_s: float = 0.0005
    bit_rate_bps: float = 6e6
    beacon_hz: float = 10.0
    burst: BurstLoss | None = None

    def problems(self) -> dict[str, str]:
        out = probability_problems(self, "base_loss", "distance_loss")
        out |= positive_problems(self, "range_m", "distance_exponent", "bit_rate_bps", "beacon_hz")
        out |= non_negative_problems(self, "delay_mean_s", "delay_diversity_s")
        if self.burst is not None:
            out |= {f"burst.{key}": problem for key, problem in self.burst.problems().items()}
        return out


@dataclass(frozen=True)
class PerceptionConfig:
    """On-board sensors (docs/design.md, "Perception"): every vehicle sees the vehicles of its junction within
    ``range_m`` of it, and never takes a right that a seen vehicle it cannot hear could contest
    (:mod:`traffic.perception`). The negotiating controllers check that the range is long enough
    for the net before the simulation starts."""

    range_m: float = 150.0

    def problems(self) -> dict[str, str]:
        return positive_problems(self, "range_m")


@dataclass(frozen=True)
class MetricsConfig:
    near_miss_s: float = 1.0
    """Two vehicles of conflicting links in one conflict area less than this apart is a near miss."""

    def problems(self) -> dict[str, str]:
        return positive_problems(self, "near_miss_s")


@dataclass(frozen=True)
class ControllerConfig:
    name: str
    params: Any
    """The controller's own frozen parameter dataclass, already validated."""


@dataclass(frozen=True)
class Flow:
    id: str
    route: tuple[str, ...]
    veh_per_hour: float
    begin: float
    end: float


@dataclass(frozen=True)
class Demand:
    """Either a routes file (``routes``) or inline flows; ``scale`` multiplies either."""

    routes: Path | None
    flows: tuple[Flow, ...]
    scale: float = 1.0


EXPECTABLE_KEYS = tuple(k for k in SUMMARY_KEYS if k not in ("scenario", "controller", "loss", "seed"))
"""The summary keys an ``[expect]`` table may bound: every one but those naming what ran."""


@dataclass(frozen=True)
class RatioBound:
    """The key at most (``upper``) or at least ``ratio`` times the same key of the ``baseline``
    controller's run of the same seed and loss."""

    baseline: str
    ratio: float
    upper: bool


@dataclass(frozen=True)
class Expectation:
    """What one summary key must be in every run ``traffic check`` judges: ``equal`` to a
    number, at least ``min``, at most ``max``, within a ratio of a baseline's; all that are set
    must hold."""

    key: str
    equal: float | None = None
    min: float | None = None
    max: float | None = None
    relative: RatioBound | None = None


@dataclass(frozen=True)
class Scenario:
    name: str
    source: str
    """The file it came from (or how it was built), for messages."""
    network: str | None
    """Bundled network name, or None for a net file of the user's."""
    net_file: Path | None
    demand: Demand
    duration: float
    drain: float
    step_length: float
    seed: int
    zone_m: float
    time_to_teleport: float
    controller: ControllerConfig
    radio: RadioConfig = field(default_factory=RadioConfig)
    metrics: MetricsConfig = field(default_factory=MetricsConfig)
    description: str = ""
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    expect: tuple[Expectation, ...] = ()
    """The ``[expect]`` table: what a run must achieve; no effect on the run itself."""

    def net_path(self, variant: networks.Variant) -> Path:
        """The net to run: the bundled variant a controller asks for, or the user's own net."""
        if self.network is not None:
            return networks.network(self.network).net_file(variant)
        assert self.net_file is not None
        return self.net_file

    def with_overrides(
        self,
        *,
        controller: str | None = None,
        loss: float | None = None,
        seed: int | None = None,
        duration: float | None = None,
    ) -> Scenario:
        """This scenario with command-line overrides applied and validated."""
        out = self
        if controller is not None and controller != self.controller.name:
            out = dataclasses.replace(out, controller=_controller(controller, {}, out.source))
        if loss is not None:
            radio = dataclasses.replace(out.radio, base_loss=float(loss))
            _raise_problems(radio, out.source, "radio")
            out = dataclasses.replace(out, radio=radio)
        if seed is not None:
            _check(SEED, seed, out.source, "seed")
            out = dataclasses.replace(out, seed=seed)
        if duration is not None:
            _check(DURATION, duration, out.source, "duration")
            out = dataclasses.replace(out, duration=float(duration))
        return out


def bundled_scenarios() -> dict[str, Path]:
    return {path.stem: path for path in sorted(SCENARIO_DIR.glob("*.toml"))}


def load_scenario(name_or_path: str | Path | None = None) -> Scenario:
    """A scenario from a TOML file, or a bundled one by name (``None``: the bundled default)."""
    target = DEFAULT_SCENARIO if name_or_path is None else str(name_or_path)
    path = Path(target)
    if not path.is_file():
        bundled = bundled_scenarios()
        if target not in bundled:
            raise ScenarioError(
                target, "scenario",
                f"no such file and no bundled scenario of that name; bundled: {', '.join(bundled)}",
            )
        path = bundled[target]
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as err:
        raise ScenarioError(str(path), "(syntax)", str(err)) from None
    return scenario_from_mapping(data, source=str(path), base=path.parent, name=path.stem)


def scenario_for_files(
    net_file: str | Path, routes: str | Path, controller: str = "reservation", **values: Any
) -> Scenario:
    """A scenario for the user's own net and routes (``traffic run --net ... --routes ...``)."""
    data: dict[str, Any] = {
        "network": {"file": str(Path(net_file).resolve())},
        "demand": {"routes": str(Path(routes).resolve())},
        "controller": {"name": controller},
    }
    data.update(values)
    return scenario_from_mapping(data, source="command line", base=Path.cwd(), name="custom")


_TOP_KEYS = {
    "name", "description", "duration", "drain", "step_length", "seed", "time_to_teleport",
    "network", "demand", "zone", "radio", "perception", "controller", "metrics", "expect",
}


def scenario_from_mapping(
    data: Mapping[str, Any], *, source: str, base: Path, name: str
) -> Scenario:
    """Validate a parsed TOML document; relative paths are relative to ``base``."""
    _unknown(data, _TOP_KEYS, source, "")
    network_name, net_file = _network(_table(data, "network", source), source, base)
    duration = _number(data, "duration", source, 600.0, DURATION)
    demand = _demand(_table(data, "demand", source), source, base, network_name, duration)
    zone = _table(data, "zone", source, required=False)
    _unknown(zone, {"length_m"}, source, "zone")
    ctrl = _table(data, "controller", source)
    _unknown(ctrl, {"name", "params"}, source, "controller")
    if "name" not in ctrl:
        raise ScenarioError(source, "controller.name", "missing")
    params = ctrl.get("params", {})
    if not isinstance(params, dict):
        raise ScenarioError(source, "controller.params", "must be a table")
    radio_table = dict(_table(data, "radio", source, required=False))
    burst_table = radio_table.pop("burst", None)
    burst = None
    if burst_table is not None:
        if not isinstance(burst_table, dict):
            raise ScenarioError(source, "radio.burst", "must be a table")
        burst = parse_table(BurstLoss, burst_table, source, "radio.burst")
    radio = dataclasses.replace(
        parse_table(RadioConfig, radio_table, source, "radio", skip=("burst",)), burst=burst
    )
    _raise_problems(radio, source, "radio")
    step = _number(data, "step_length", source, 0.1, STEP_LENGTH)
    seed = data.get("seed", 1)
    _check(SEED, seed, source, "seed")
    desc = data.get("description", "")
    if not isinstance(desc, str):
        raise ScenarioError(source, "description", "must be a string")
    scenario_name = data.get("name", name)
    if not isinstance(scenario_name, str) or not scenario_name:
        raise ScenarioError(source, "name", "must be a non-empty string")
    return Scenario(
        name=scenario_name,
        source=source,
        network=network_name,
        net_file=net_file,
        demand=demand,
        duration=duration,
        drain=_number(data, "drain", source, 300.0, NON_NEGATIVE),
        step_length=step,
        seed=seed,
        zone_m=_number(zone, "length_m", source, 150.0, POSITIVE, prefix="zone"),
        time_to_teleport=_number(data, "time_to_teleport", source, -1.0, TIME_TO_TELEPORT),
        controller=_controller(str(ctrl["name"]), params, source),
        radio=radio,
        metrics=_checked(parse_table(MetricsConfig, _table(data, "metrics", source, required=False),
                                     source, "metrics"), source, "metrics"),
        description=desc,
        perception=_checked(parse_table(PerceptionConfig, _table(data, "perception", source, required=False),
                                        source, "perception"), source, "perception"),
        expect=parse_expect(_table(data, "expect", source, required=False), source),
    )


_BOUND_KEYS = {"min", "max", "max_ratio_to", "min_ratio_to", "ratio"}


def parse_expect(table: Mapping[str, Any], source: str) -> tuple[Expectation, ...]:
    """The ``[expect]`` table: for each summary key a number (equality) or a table of bounds,
    ``min``, ``max``, and ``max_ratio_to``/``min_ratio_to`` a controller with a ``ratio`` > 0.
    Unknown keys, wrong types, unknown controllers and a ``min`` above ``max`` fail here."""
    _unknown(table, set(EXPECTABLE_KEYS), source, "expect")
    return tuple(_expectation(key, value, source) for key, value in table.items())


def _expectation(key: str, value: Any, source: str) -> Expectation:
    where = f"expect.{key}"
    if not isinstance(value, dict):
        if not _finite(value):
            raise ScenarioError(source, where, "must be a finite number (the value it must equal) or a "
                                               f"table of bounds ({', '.join(sorted(_BOUND_KEYS))}), "
                                               f"got {value!r}")
        return Expectation(key, equal=float(value))
    _unknown(value, _BOUND_KEYS, source, where)
    low, high = (_bound(value, name, source, where) for name in ("min", "max"))
    if low is not None and high is not None and low > high:
        raise ScenarioError(source, where, f"min ({low:g}) is above max ({high:g}): no value passes")
    sides = [name for name in ("max_ratio_to", "min_ratio_to") if name in value]
    if len(sides) == 2:
        raise ScenarioError(source, where, "give one of max_ratio_to or min_ratio_to (they share one ratio)")
    relative = None
    if sides:
        baseline = value[sides[0]]
        if not isinstance(baseline, str):
            raise ScenarioError(source, f"{where}.{sides[0]}", f"must be a controller name, got {baseline!r}")
        try:
            _controller(baseline, {}, source)
        except ScenarioError as err:
            raise ScenarioError(source, f"{where}.{sides[0]}", err.problem) from None
        if "ratio" not in value:
            raise ScenarioError(source, f"{where}.ratio", f"missing: {sides[0]} needs a ratio")
        ratio = value["ratio"]
        _check(POSITIVE, ratio, source, f"{where}.ratio")
        relative = RatioBound(baseline, float(ratio), upper=sides[0] == "max_ratio_to")
    elif "ratio" in value:
        raise ScenarioError(source, f"{where}.ratio", "needs max_ratio_to or min_ratio_to (the controller "
                                                      "it is a ratio to)")
    if low is None and high is None and relative is None:
        raise ScenarioError(source, where, "states no bound; give min, max, max_ratio_to or min_ratio_to")
    return Expectation(key, min=low, max=high, relative=relative)


def _bound(table: Mapping[str, Any], name: str, source: str, where: str) -> float | None:
    if name not in table:
        return None
    value = table[name]
    if not _finite(value):
        raise ScenarioError(source, f"{where}.{name}", f"must be a finite number, got {value!r}")
    return float(value)


def _finite(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, int | float) and math.isfinite(value)


def parse_table(
    cls: type, table: Mapping[str, Any], source: str, prefix: str, skip: tuple[str, ...] = ()
) -> Any:
    """Build the frozen dataclass ``cls`` from a TOML table: unknown keys and wrong types fail.

    Fields keep their defaults when absent; ints are accepted for floats. Range checks are the
    dataclass's own ``problems()``.
    """
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.name not in skip}
    _unknown(table, set(fields), source, prefix)
    values: dict[str, Any] = {}
    for key, value in table.items():
        expected = hints[key]
        values[key] = _coerce(value, expected, source, _join(prefix, key))
    return cls(**values)


def _checked(obj: Any, source: str, prefix: str) -> Any:
    _raise_problems(obj, source, prefix)
    return obj


def _coerce(value: Any, expected: Any, source: str, key: str) -> Any:
    origin = typing.get_origin(expected)
    if origin in (typing.Union, types.UnionType):
        options = [t for t in typing.get_args(expected) if t is not type(None)]
        expected = options[0]
    if expected is bool:
        if not isinstance(value, bool):
            raise ScenarioError(source, key, f"must be true or false, got {value!r}")
        return value
    if expected is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ScenarioError(source, key, f"must be a number, got {value!r}")
        if not math.isfinite(value):
            raise ScenarioError(source, key, f"must be a finite number, got {value!r}")
        return float(value)
    if expected is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(source, key, f"must be an integer, got {value!r}")
        return value
    if expected is str:
        if not isinstance(value, str):
            raise ScenarioError(source, key, f"must be a string, got {value!r}")
        return value
    if isinstance(expected, type) and issubclass(expected, str):  # StrEnum
        try:
            return expected(value)
        except ValueError:
            choices = ", ".join(m.value for m in expected)  # type: ignore[attr-defined]
            raise ScenarioError(source, key, f"must be one of {choices}, got {value!r}") from None
    raise ScenarioError(source, key, f"cannot read a {expected} from TOML")


def _raise_problems(obj: Any, source: str, prefix: str) -> None:
    for key, problem in obj.problems().items():
        raise ScenarioError(source, _join(prefix, key), problem)


def _controller(name: str, params: Mapping[str, Any], source: str) -> ControllerConfig:
    from traffic.controllers.registry import UnknownController, resolve

    try:
        cls = resolve(name)
    except UnknownController as err:
        raise ScenarioError(source, "controller.name", str(err)) from None
    parsed = parse_table(cls.Params, params, source, "controller.params")
    _raise_problems(parsed, source, "controller.params")
    return ControllerConfig(name=name, params=parsed)


def _network(table: Mapping[str, Any], source: str, base: Path) -> tuple[str | None, Path | None]:
    _unknown(table, {"name", "file"}, source, "network")
    if ("name" in table) == ("file" in table):
        raise ScenarioError(source, "network", "give exactly one of name (bundled) or file")
    if "name" in table:
        name = table["name"]
        if name not in networks.NETWORKS:
            raise ScenarioError(
                source, "network.name",
                f"no bundled network {name!r}; bundled: {', '.join(sorted(networks.NETWORKS))}",
            )
        return name, None
    path = _path(table["file"], base, source, "network.file")
    if not path.name.endswith(".net.xml"):
        raise ScenarioError(source, "network.file", f"expected a .net.xml file, got {path.name}")
    return None, _xml_of(path, "net", "a SUMO net")


def _demand(
    table: Mapping[str, Any], source: str, base: Path, network_name: str | None, duration: float
) -> Demand:
    _unknown(table, {"routes", "flow", "scale"}, source, "demand")
    scale = _number(table, "scale", source, 1.0, POSITIVE, prefix="demand")
    has_routes, has_flows = "routes" in table, "flow" in table
    if has_routes == has_flows:
        raise ScenarioError(source, "demand", "give exactly one of routes (a file) or [[demand.flow]]")
    if has_routes:
        value = table["routes"]
        if value == "default":
            if network_name is None:
                raise ScenarioError(source, "demand.routes",
                                    "'default' needs a bundled network; name a routes file")
            return Demand(networks.network(network_name).routes_file, (), scale)
        return Demand(_xml_of(_path(value, base, source, "demand.routes"), "routes", "a routes file"),
                      (), scale)
    flows = table["flow"]
    if not isinstance(flows, list) or not flows:
        raise ScenarioError(source, "demand.flow", "must be a non-empty array of tables")
    parsed = []
    for i, flow in enumerate(flows):
        key = f"demand.flow[{i}]"
        if not isinstance(flow, dict):
            raise ScenarioError(source, key, "must be a table")
        _unknown(flow, {"id", "route", "veh_per_hour", "begin", "end"}, source, key)
        route = flow.get("route")
        if isinstance(route, str):
            route = route.split()
        if not isinstance(route, list) or not route or not all(isinstance(e, str) for e in route):
            raise ScenarioError(source, f"{key}.route", "must be a list of edge ids")
        if "veh_per_hour" not in flow:
            raise ScenarioError(source, f"{key}.veh_per_hour", "missing")
        vph = _number(flow, "veh_per_hour", source, 0.0, POSITIVE, prefix=key)
        begin = _number(flow, "begin", source, 0.0, NON_NEGATIVE, prefix=key)
        end = _number(flow, "end", source, duration, NON_NEGATIVE, prefix=key)
        if end <= begin:
            raise ScenarioError(source, f"{key}.end", f"must be after begin ({begin}), got {end}")
        flow_id = flow.get("id", f"f{i}")
        if not isinstance(flow_id, str) or not flow_id:
            raise ScenarioError(source, f"{key}.id", "must be a non-empty string")
        parsed.append(Flow(flow_id, tuple(route), vph, begin, end))
    ids = [f.id for f in parsed]
    if len(set(ids)) != len(ids):
        raise ScenarioError(source, "demand.flow", f"flow ids must be unique, got {ids}")
    return Demand(None, tuple(parsed), scale)


def _path(value: Any, base: Path, source: str, key: str) -> Path:
    if not isinstance(value, str) or not value:
        raise ScenarioError(source, key, f"must be a file path, got {value!r}")
    path = Path(value)
    path = path if path.is_absolute() else base / path
    if not path.is_file():
        raise ScenarioError(source, key, f"no such file: {path}")
    return path


def _xml_of(path: Path, root: str, what: str) -> Path:
    """``path``, checked to be an XML file whose root element is ``<root>`` (only the start of the
    file is read): SUMO runs a net given as routes, or routes given as a net, as an empty demand."""
    try:
        _, elem = next(iter(ET.iterparse(path, events=("start",))))  # an empty file raises
    except ET.ParseError as err:
        raise ScenarioError(str(path), "(xml)", str(err)) from None
    if elem.tag != root:
        raise ScenarioError(str(path), "(xml)", f"not {what}: its root element is <{elem.tag}>, not <{root}>")
    return path


def _table(data: Mapping[str, Any], key: str, source: str, required: bool = True) -> Mapping[str, Any]:
    if key not in data:
        if required:
            raise ScenarioError(source, key, "missing table")
        return {}
    value = data[key]
    if not isinstance(value, dict):
        raise ScenarioError(source, key, "must be a table")
    return value


def _number(
    data: Mapping[str, Any], key: str, source: str, default: float, rule: Numeric, prefix: str = ""
) -> float:
    value = data.get(key, default)
    _check(rule, value, source, _join(prefix, key))
    return float(value)


def _check(rule: Numeric, value: Any, source: str, key: str) -> None:
    problem = rule.problem(value)
    if problem is not None:
        raise ScenarioError(source, key, problem)


def _unknown(data: Mapping[str, Any], known: set[str], source: str, prefix: str) -> None:
    for key in data:
        if key not in known:
            raise ScenarioError(
                source, _join(prefix, key), f"unknown key; expected one of {', '.join(sorted(known))}"
            )


def _join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def rule_problems(rule: Numeric, obj: Any, *names: str) -> dict[str, str]:
    """The fields among ``names`` of ``obj`` that break ``rule``, with what is wrong."""
    problems = {n: rule.problem(getattr(obj, n)) for n in names}
    return {n: p for n, p in problems.items() if p is not None}


def probability_problems(obj: Any, *names: str) -> dict[str, str]:
    return rule_problems(PROBABILITY, obj, *names)


def positive_problems(obj: Any, *names: str) -> dict[str, str]:
    return rule_problems(POSITIVE, obj, *names)


def non_negative_problems(obj: Any, *names: str) -> dict[str, str]:
    return rule_problems(NON_NEGATIVE, obj, *names)
