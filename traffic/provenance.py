"""What a run was made of: its recorded inputs (``run.json``) and the key that identifies them.

Two runs with the same key were run on the same inputs and give the same result (up to the
wall-clock real-time factor): the effective scenario (the controller and its parameters, loss,
seed, duration, and every other key), the contents of the net and routes files, and the code,
ours and SUMO's. ``traffic compare`` uses the key to resume a grid: a cell whose folder already
holds a run of the same key is not run again. The key is a plain function of a scenario, so any
other driver of runs (a Dask sweep, say) can ask it the same question.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib.metadata
import json
from pathlib import Path
from typing import Any

import alica
import cnsmt
import networks
import provide
import traffic
from traffic.controllers import CONTROLLERS
from traffic.scenario import Scenario

__all__ = ["code_version", "provenance", "run_key"]

_PACKAGES = (traffic, provide, cnsmt, alica, networks)


def provenance(scenario: Scenario) -> dict[str, Any]:
    """What ran, so a result folder can be traced back to its inputs; ``key`` is :func:`run_key`."""
    net_file = scenario.net_path(CONTROLLERS[scenario.controller.name].variant)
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
    }


def run_key(scenario: Scenario) -> str:
    """A digest of everything a run of ``scenario`` depends on (not where its files lie)."""
    net_file = scenario.net_path(CONTROLLERS[scenario.controller.name].variant)
    fields = dataclasses.asdict(scenario)
    del fields["source"], fields["description"]  # where it was read from and prose: no effect
    del fields["expect"]  # what a run is judged by, not what it runs
    fields["net_file"] = _digest(net_file.read_bytes())
    fields["demand"]["routes"] = (
        None if scenario.demand.routes is None else _digest(scenario.demand.routes.read_bytes())
    )
    inputs = {"scenario": fields, "code": code_version()}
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


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()
