"""Bundled SUMO road networks and their default demand, as package data.

Each network has a folder holding its plain-XML source (``NAME.nod.xml``, ``NAME.edg.xml`` and,
where lane use is prescribed, ``NAME.con.xml``), the nets ``netconvert`` generated from it in three
variants (:class:`Variant`), and a default demand ``NAME.rou.xml``. The nets are committed so that
running a scenario needs only ``libsumo``; ``python -m networks.regenerate`` rebuilds them with the
``netconvert`` of the ``eclipse-sumo`` development extra.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

__all__ = ["NETWORKS", "NetworkSpec", "Variant", "network", "package_dir"]


class Variant(StrEnum):
    """How the coordinated junctions of a bundled net are controlled by SUMO itself."""

    PRIORITY = "priority"
    """Right of way by road priority (the net our own controllers drive on)."""
    TLS_STATIC = "tls-static"
    """netconvert's default fixed-time traffic-light program."""
    TLS_ACTUATED = "tls-actuated"
    """Vehicle-actuated traffic lights (gap-based phase extension from induction loops)."""


def package_dir() -> Path:
    """The folder of this data package (networks are plain files beside it)."""
    return Path(__file__).resolve().parent


@dataclass(frozen=True)
class NetworkSpec:
    """One bundled network: its name, what it is, and which nodes get traffic lights."""

    name: str
    description: str
    signalised: tuple[str, ...]

    @property
    def folder(self) -> Path:
        return package_dir() / self.name

    def net_file(self, variant: Variant = Variant.PRIORITY) -> Path:
        """The generated ``.net.xml`` of one variant."""
        return self.folder / f"{self.name}.{Variant(variant).value}.net.xml"

    @property
    def routes_file(self) -> Path:
        """The default demand (flows) of this network."""
        return self.folder / f"{self.name}.rou.xml"

    @property
    def sources(self) -> tuple[Path, ...]:
        """The plain-XML sources netconvert reads, in the order of its options."""
        suffixes = ("nod", "edg", "con")
        return tuple(
            path
            for path in (self.folder / f"{self.name}.{s}.xml" for s in suffixes)
            if path.exists()
        )

    def netconvert_args(self, variant: Variant, output: Path) -> list[str]:
        """The netconvert command line that builds ``variant`` from the sources into ``output``.

        It is meant to run in :attr:`folder` (sources are named relative to it, so the header
        netconvert writes names no machine's paths). U-turns are left out (they would add links,
        and conflicts, nobody drives), coordinates are kept as written, and the XML is never
        validated against a remote schema.
        """
        options = {"nod": "--node-files", "edg": "--edge-files", "con": "--connection-files"}
        args = ["netconvert"]
        for path in self.sources:
            args += [options[path.name.split(".")[-2]], path.name]
        args += [
            "--output-file", str(output),
            "--no-turnarounds", "true",
            "--offset.disable-normalization", "true",
            "--xml-validation", "never",
            "--no-warnings", "true",
        ]
        if variant is not Variant.PRIORITY:
            kind = "static" if variant is Variant.TLS_STATIC else "actuated"
            args += ["--tls.set", ",".join(self.signalised), "--tls.default-type", kind]
        return args


NETWORKS: dict[str, NetworkSpec] = {
    spec.name: spec
    for spec in (
        NetworkSpec(
            "cross",
            "single 4-arm junction, single-lane 200 m arms, through traffic",
            ("C",),
        ),
        NetworkSpec(
            "cross2",
            "4-arm junction, two-lane 200 m arms, left/through/right turning movements",
            ("C",),
        ),
        NetworkSpec("tee", "T-junction, single-lane 200 m arms, main road W-E", ("C",)),
        NetworkSpec(
            "grid",
            "2x2 grid of 4-arm junctions 200 m apart, single-lane streets",
            ("A", "B", "C", "D"),
        ),
        NetworkSpec(
            "city",
            "4x4 grid of 4-arm junctions 200 m apart, two-lane arterials, one-lane side streets, turns",
            tuple(f"{column}{row}" for row in "1234" for column in "ABCD"),
        ),
    )
}


def network(name: str) -> NetworkSpec:
    """The bundled network called ``name``; the error lists the names there are."""
    try:
        return NETWORKS[name]
    except KeyError:
        raise KeyError(
            f"no bundled network {name!r}; bundled: {', '.join(sorted(NETWORKS))}"
        ) from None
