"""The demand a run feeds SUMO: a routes file written into the run's folder, checked against the net.

Inline flows become ``<flow>`` elements; a routes file is copied with every flow cut off at the
scenario's duration and every vehicle departing later dropped, so ``duration`` always means "how
long vehicles are inserted". Everything SUMO would refuse or silently run empty is checked before
SUMO starts and reported with its file and key rather than as a SUMO error: edges that are not in
the net, a route or vehicle type named but not defined, a time that is not a number, and a demand
in which nothing departs within the duration. (That the file is a routes file at all is checked
when the scenario is loaded.)
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import sumolib

from traffic.scenario import Scenario, ScenarioError

__all__ = ["SUMO_VTYPES", "VTYPE_CAR", "write_routes"]

VTYPE_CAR = {
    "id": "car", "vClass": "passenger", "accel": "2.6", "decel": "4.5", "emergencyDecel": "9",
    "sigma": "0.5", "length": "5", "minGap": "2.5", "maxSpeed": "33.33", "width": "1.8",
}  # fmt: skip
"""SUMO's passenger-car defaults written out, as in the bundled networks' demand."""
SUMO_VTYPES = frozenset({
    "DEFAULT_VEHTYPE", "DEFAULT_PEDTYPE", "DEFAULT_BIKETYPE", "DEFAULT_CONTAINERTYPE",
    "DEFAULT_TAXITYPE", "DEFAULT_RAILTYPE",
})  # fmt: skip
"""The vehicle types SUMO defines itself (``vehicletype.getIDList()`` of an empty simulation)."""
DEPARTING = ("vehicle", "trip", "flow", "person", "personFlow", "container", "containerFlow")
"""The elements of a routes file that put something on the road."""


def write_routes(scenario: Scenario, net_file: Path, out: Path) -> Path:
    """Write the run's routes file to ``out`` and return it."""
    net = sumolib.net.readNet(str(net_file))
    if scenario.demand.routes is None:
        root = ET.Element("routes")
        ET.SubElement(root, "vType", VTYPE_CAR)
        for i, flow in enumerate(scenario.demand.flows):
            key = f"demand.flow[{i}].route"
            _check_route(net, flow.route, scenario.source, key)
            ET.SubElement(root, "route", {"id": f"r_{flow.id}", "edges": " ".join(flow.route)})
        for flow in scenario.demand.flows:
            if flow.begin >= scenario.duration:
                continue  # it would start after the demand period: nothing of it departs
            ET.SubElement(root, "flow", {
                "id": flow.id, "type": "car", "route": f"r_{flow.id}",
                "begin": repr(flow.begin), "end": repr(min(flow.end, scenario.duration)),
                "vehsPerHour": repr(flow.veh_per_hour), "departLane": "best", "departSpeed": "max",
            })  # fmt: skip
        tree = ET.ElementTree(root)
        if root.find("flow") is None:
            raise ScenarioError(scenario.source, "demand.flow",
                                f"no flow begins before the end of the demand (duration = "
                                f"{scenario.duration:g} s)")
    else:
        tree = _truncated(scenario.demand.routes, scenario.duration, net)
    ET.indent(tree)
    tree.write(out, encoding="UTF-8", xml_declaration=True)
    return out


def _check_route(net: sumolib.net.Net, edges: tuple[str, ...], source: str, key: str) -> None:
    for edge in edges:
        if not net.hasEdge(edge):
            raise ScenarioError(source, key, f"edge {edge!r} is not in the net")
    for a, b in zip(edges, edges[1:]):
        if net.getEdge(b) not in net.getEdge(a).getOutgoing():
            raise ScenarioError(source, key, f"edge {a!r} does not lead to {b!r}")


def _truncated(path: Path, duration: float, net: sumolib.net.Net) -> ET.ElementTree:
    try:
        tree = ET.parse(path)
    except ET.ParseError as err:
        raise ScenarioError(str(path), "(xml)", str(err)) from None
    root = tree.getroot()
    if not any(elem.tag in DEPARTING for elem in root):
        raise ScenarioError(str(path), "(demand)", "no vehicle, trip or flow (nor person or container) in "
                                                   "the file: nothing would run")
    routes = _ids(root, ("route", "routeDistribution"))
    vtypes = _ids(root, ("vType", "vTypeDistribution")) | SUMO_VTYPES
    for elem in list(root):
        tag = elem.tag
        if tag in DEPARTING:
            _check_references(elem, routes, vtypes, str(path))
        if tag == "route" and elem.get("edges"):
            _check_route(net, tuple(elem.get("edges", "").split()), str(path),
                         f"route {elem.get('id')}")
        for child in elem.iter("route"):
            if child is not elem and child.get("edges"):
                _check_route(net, tuple(child.get("edges", "").split()), str(path),
                             f"{tag} {elem.get('id')}")
        if tag == "flow":
            begin = _time(elem, "begin", "0", str(path))
            if begin >= duration:
                root.remove(elem)
            elif elem.get("end") is None or _time(elem, "end", "0", str(path)) > duration:
                elem.set("end", repr(duration))
        elif tag in ("vehicle", "trip"):
            depart = elem.get("depart", "0")
            if depart.replace(".", "", 1).isdigit() and float(depart) > duration:
                root.remove(elem)
        if tag in ("trip", "flow"):
            for attr in ("from", "to"):
                edge = elem.get(attr)
                if edge is not None and not net.hasEdge(edge):
                    raise ScenarioError(str(path), f"{tag} {elem.get('id')}",
                                        f"{attr} edge {edge!r} is not in the net")
    if not any(elem.tag in DEPARTING for elem in root):
        raise ScenarioError(str(path), "(demand)",
                            f"nothing departs before the end of the demand (duration = {duration:g} s)")
    return tree


def _ids(root: ET.Element, tags: tuple[str, ...]) -> set[str]:
    """The ids defined by top-level elements of ``tags`` and by those nested in distributions."""
    out = set()
    for elem in root:
        if elem.tag in tags:
            out.add(elem.get("id", ""))
            out.update(child.get("id", "") for child in elem if child.tag in tags)
    return out


def _check_references(elem: ET.Element, routes: set[str], vtypes: set[str], source: str) -> None:
    """SUMO refuses to start on a route or vehicle type that the file does not define."""
    key = f"{elem.tag} {elem.get('id')}"
    for attr, known, what in (("route", routes, "route"), ("type", vtypes, "vehicle type")):
        name = elem.get(attr)
        if name is not None and name not in known:
            raise ScenarioError(source, key, f"{what} {name!r} is not defined in the file")


def _time(elem: ET.Element, attr: str, default: str, source: str) -> float:
    text = elem.get(attr, default)
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise ScenarioError(source, f"{elem.tag} {elem.get('id')}",
                            f"{attr}: must be a finite number of seconds, got {text!r}")
    return value
