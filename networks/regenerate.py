"""Rebuild every bundled ``.net.xml`` from its plain-XML source with ``netconvert``.

Run ``python -m networks.regenerate`` after editing a source; ``--check`` only compares. netconvert
comes with the ``eclipse-sumo`` development extra (``pip install '.[dev]'``), not with libsumo.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from networks import NETWORKS, NetworkSpec, Variant


def netconvert_available() -> bool:
    return shutil.which("netconvert") is not None


def build(spec: NetworkSpec, variant: Variant, output: Path) -> None:
    """Run netconvert for one variant; a failure raises with netconvert's own message."""
    result = subprocess.run(
        spec.netconvert_args(variant, output),
        cwd=spec.folder,
        capture_output=True,
        text=True,
        check=False,
    )
    if result.returncode != 0:
        raise RuntimeError(
            f"netconvert failed for {spec.name} ({variant.value}):\n{result.stderr.strip()}"
        )


def canonical(path: Path) -> bytes:
    """The net's XML without comments (netconvert's header names the date and the paths)."""
    root = ET.parse(path, parser=ET.XMLParser(target=ET.TreeBuilder(insert_comments=False)))
    return ET.canonicalize(ET.tostring(root.getroot()), strip_text=True).encode()


def stale(spec: NetworkSpec, variant: Variant, scratch: Path) -> bool:
    """Whether the committed net differs from what netconvert builds from the source now."""
    fresh = scratch / spec.net_file(variant).name
    build(spec, variant, fresh)
    committed = spec.net_file(variant)
    return not committed.exists() or canonical(fresh) != canonical(committed)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m networks.regenerate", description=__doc__)
    parser.add_argument("--check", action="store_true", help="compare only; exit 1 if stale")
    parser.add_argument("names", nargs="*", default=sorted(NETWORKS), help="networks to build")
    args = parser.parse_args(argv)
    if not netconvert_available():
        print("netconvert not found: pip install '.[dev]' (eclipse-sumo)", file=sys.stderr)
        return 2
    out_of_date = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.names:
            spec = NETWORKS[name]
            for variant in Variant:
                if args.check:
                    if stale(spec, variant, Path(tmp)):
                        out_of_date.append(spec.net_file(variant).name)
                else:
                    build(spec, variant, Path(spec.net_file(variant).name))
                    print(spec.net_file(variant))
    if out_of_date:
        print("stale: " + ", ".join(out_of_date), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
