"""The demand a run feeds SUMO: a routes file written into the run's folder, checked against the net.

Inline flows become ``<flow>`` elements; a routes file is copied with every flow cut off at the
scenario's duration and every vehicle departing later dropped, so ``duration`` always means "how
long vehicles are inserted". Edges are checked against the net before SUMO starts, so a typo in a
route is reported with its file and key rather than as a SUMO error.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import sumolib

from traffic.scenario import Scenario, ScenarioError

__all__ = ["VTYPE_CAR", "write_routes"]

VTYPE_CAR = {
    "id": "car", "vClass": "passenger", "accel": "2.6", "decel": "4.5", "emergencyDecel": "9",
    "sigma": "0.5", "length": "5", "minGap": "2.5", "maxSpeed": "33.33", "width": "1.8",
}  # fmt: skip
"""SUMO's passenger-car defaults written out, as in the bundled networks' demand."""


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
            ET.SubElement(root, "flow", {
                "id": flow.id, "type": "car", "route": f"r_{flow.id}",
                "begin": repr(flow.begin), "end": repr(min(flow.end, scenario.duration)),
                "vehsPerHour": repr(flow.veh_per_hour), "departLane": "best", "departSpeed": "max",
            })  # fmt: skip
        tree = ET.ElementTree(root)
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
    for elem in list(root):
        tag = elem.tag
        if tag == "route" and elem.get("edges"):
            _check_route(net, tuple(elem.get("edges", "").split()), str(path),
                         f"route {elem.get('id')}")
        for child in elem.iter("route"):
            if child is not elem and child.get("edges"):
                _check_route(net, tuple(child.get("edges", "").split()), str(path),
                             f"{tag} {elem.get('id')}")
        if tag == "flow":
            begin = float(elem.get("begin", "0"))
            if begin >= duration:
                root.remove(elem)
            elif elem.get("end") is None or float(elem.get("end", "0")) > duration:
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
    return tree
