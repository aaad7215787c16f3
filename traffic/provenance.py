"""What a run was made of: its recorded inputs (``run.json``) and the key that identifies them.

Two runs with the same key were run on the same inputs and give the same result (up to the
wall-clock real-time factor): the effective scenario (the controller and its parameters, loss,
seed, duration, and every other key), the contents of the net and routes files, and the code,
ours and SUMO's, and the sources of a controller's own package when it is not one of ours (a
controller of the user's, docs/controllers.md), so that editing it reruns its cells. ``traffic compare`` uses the key to resume a grid: a cell whose folder already
holds a run of the same key is not run again. The key is a plain function of a scenario, so any
other driver of runs (a Dask sweep, say) can ask it the same question.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib.metadata
import json
import sys
from pathlib import Path
from typing import Any

import alica
import cnsmt
import networks
import provide
import traffic
from traffic.controllers.registry import resolve
from traffic.scenario import Scenario

__all__ = ["code_version", "controller_code", "provenance", "run_key"]

_PACKAGES = (traffic, provide, cnsmt, alica, networks)


def provenance(scenario: Scenario) -> dict[str, Any]:
    """What ran, so a result folder can be traced back to its inputs; ``key`` is :func:`run_key`."""
    net_file = scenario.net_path(resolve(scenario.controller.name).variant)
    return {
        "key": run_key(scenario),
        "scenario": scenario.name,
        "source": scenario.source,
        "net_file": str(net_file),
        "routes_file": None if scenario.demand.routes is None else str(scenario.demand.routes),
        "demand_scale": scenario.demand.scale,
        "duration_s": scenario.duration,
        "drain_s": scenario.drain,
        "step_length_s": scenario.step_length,
        "seed": scenario.seed,
        "zone_m": scenario.zone_m,
        "controller": scenario.controller.name,
        "controller_params": dataclasses.asdict(scenario.controller.params),
        "radio": dataclasses.asdict(scenario.radio),
        "perception": dataclasses.asdict(scenario.perception),
        "near_miss_s": scenario.metrics.near_miss_s,
        "code": code_version(),
        "controller_code": controller_code(scenario.controller.name),
    }


def run_key(scenario: Scenario) -> str:
    """A digest of everything a run of ``scenario`` depends on (not where its files lie)."""
    net_file = scenario.net_path(resolve(scenario.controller.name).variant)
    fields = dataclasses.asdict(scenario)
    del fields["source"], fields["description"]  # where it was read from and prose: no effect
    del fields["expect"]  # what a run is judged by, not what it runs
    fields["net_file"] = _digest(net_file.read_bytes())
    fields["demand"]["routes"] = (
        None if scenario.demand.routes is None else _digest(scenario.demand.routes.read_bytes())
    )
    inputs: dict[str, Any] = {"scenario": fields, "code": code_version()}
    own = controller_code(scenario.controller.name)
    if own is not None:  # absent for ours, so their keys stay what they were
        inputs["controller_code"] = own
    return _digest(json.dumps(inputs, sort_keys=True, default=str).encode())


@functools.cache
def code_version() -> str:
    """A digest of our packages' Python sources and SUMO's version: a change to either may
    change a result. (The bundled nets and demand enter :func:`run_key` as file contents.)"""
    h = hashlib.sha256(f"libsumo {importlib.metadata.version('libsumo')}\n".encode())
    for package in _PACKAGES:
        root = Path(package.__file__).resolve().parent
        for path in sorted(root.rglob("*.py")):
            h.update(f"{package.__name__}/{path.relative_to(root).as_posix()}\n".encode())
            h.update(path.read_bytes())
    return h.hexdigest()[:16]


def controller_code(name: str) -> str | None:
    """A digest of the Python sources of the top-level package (or single module) the
    controller's class comes from, or None when that is one of ours (in :func:`code_version`)."""
    top = resolve(name).__module__.partition(".")[0]
    if top in {package.__name__ for package in _PACKAGES}:
        return None
    return _sources_digest(top)


def _sources_digest(top: str) -> str:
    """Not cached: a user edits their controller between runs of one process (a notebook)."""
    module = sys.modules[top]
    if hasattr(module, "__path__"):  # a package (namespace packages too)
        files = [(path.relative_to(root).as_posix(), path)
                 for root in map(Path, module.__path__) for path in sorted(root.rglob("*.py"))]
    else:
        path = Path(module.__file__ or "")
        files = [(path.name, path)]
    h = hashlib.sha256()
    for rel, path in files:
        h.update(f"{top}/{rel}\n".encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()
