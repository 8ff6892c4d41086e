"""Generate the vehicle's MAVLink 2 C library (core/fc/mavlink/) with the official generator.

The flight code speaks a subset of MAVLink's common message set. The message definitions are copied verbatim from
the XML files that pymavlink ships (common.xml, standard.xml, minimal.xml: same ids, fields and so CRC_EXTRA as
every ground station's), only the messages the vehicle sends or reads, with every enum; pymavlink's mavgen then
writes the header-only C library for that dialect. The subset keeps the message table that the parser looks CRC_EXTRA
up in to the messages listed here (MAVLink's whole common table is about 2 KB of the ATmega2560's 8 KB RAM); a
frame of any other message fails its CRC check and is dropped, which is what the vehicle would do with it anyway.

    python scripts/mavlink_generate.py          # rewrites core/fc/mavlink/ (needs pymavlink)
    python scripts/mavlink_generate.py --check  # exits 1 when the committed files differ from a fresh generation

The generated files are committed, so that neither the firmware nor the package build needs pymavlink.
"""

from __future__ import annotations

import argparse
import filecmp
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "core" / "fc" / "mavlink"
DIALECT = "omnicopter"

#: What the vehicle sends and reads (docs/ground-station.md): the messages of its link, by their common names.
MESSAGES = (
    "HEARTBEAT",
    "SYS_STATUS",
    "PARAM_REQUEST_READ",
    "PARAM_REQUEST_LIST",
    "PARAM_VALUE",
    "PARAM_SET",
    "ATTITUDE",
    "ATTITUDE_QUATERNION",
    "LOCAL_POSITION_NED",
    "SERVO_OUTPUT_RAW",
    "COMMAND_INT",
    "COMMAND_LONG",
    "COMMAND_ACK",
    "SET_POSITION_TARGET_LOCAL_NED",
    "POSITION_TARGET_LOCAL_NED",
    "VISION_POSITION_ESTIMATE",
    "VISION_SPEED_ESTIMATE",
    "ATT_POS_MOCAP",
    "AUTOPILOT_VERSION",
    "HOME_POSITION",
    "EXTENDED_SYS_STATE",
    "STATUSTEXT",
)
SOURCES = ("minimal.xml", "standard.xml", "common.xml")


def _pymavlink_dialects() -> Path:
    import pymavlink

    return Path(pymavlink.__file__).parent / "dialects" / "v20"


def dialect_xml() -> str:
    """The subset dialect: every enum of the three files, the listed messages, in id order."""
    src = _pymavlink_dialects()
    enums: list[ET.Element] = []
    messages: dict[str, ET.Element] = {}
    for name in SOURCES:
        tree = ET.parse(src / name).getroot()
        enums += list(tree.iter("enum"))
        for m in tree.iter("message"):
            if m.get("name") in MESSAGES:
                messages[m.get("name", "")] = m
    missing = sorted(set(MESSAGES) - set(messages))
    if missing:
        raise SystemExit(f"mavlink_generate: not in pymavlink's dialects: {', '.join(missing)}")
    root = ET.Element("mavlink")
    ET.SubElement(root, "version").text = "3"
    ET.SubElement(root, "dialect").text = "0"
    enums_el = ET.SubElement(root, "enums")
    enums_el.extend(enums)
    msgs_el = ET.SubElement(root, "messages")
    msgs_el.extend(sorted(messages.values(), key=lambda m: int(m.get("id", "0"))))
    ET.indent(root)
    head = (
        "<?xml version=\"1.0\"?>\n<!-- The omnicopter's MAVLink messages: copied from pymavlink's "
        + ", ".join(SOURCES)
        + " by scripts/mavlink_generate.py. Do not edit. -->\n"
    )
    return head + ET.tostring(root, encoding="unicode") + "\n"


def generate(out: Path) -> None:
    """Write the dialect's XML and mavgen's C library for it into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    xml = out / f"{DIALECT}.xml"
    xml.write_text(dialect_xml())
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(
            [
                sys.executable,
                "-m",
                "pymavlink.tools.mavgen",
                "--lang=C",
                "--wire-protocol=2.0",
                f"--output={tmp}",
                str(xml),
            ],
            check=True,
            capture_output=True,
        )
        # the protocol's fixed headers and the dialect's folder, less mavgen's own test program
        for p in sorted(Path(tmp).rglob("*.h")):
            rel = p.relative_to(tmp)
            if rel.name == "testsuite.h":
                continue
            (out / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(p, out / rel)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare a fresh generation with the committed files")
    args = ap.parse_args()
    if not args.check:
        shutil.rmtree(OUT, ignore_errors=True)
        generate(OUT)
        print(f"wrote {OUT.relative_to(ROOT)}")
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        generate(Path(tmp))
        fresh = sorted(p.relative_to(tmp) for p in Path(tmp).rglob("*") if p.is_file())
        have = sorted(p.relative_to(OUT) for p in OUT.rglob("*") if p.is_file())
        differ = [str(p) for p in fresh if p not in have or not filecmp.cmp(Path(tmp) / p, OUT / p, shallow=False)]
        differ += [str(p) for p in have if p not in fresh]
    if differ:
        print("core/fc/mavlink differs from a fresh generation: " + ", ".join(differ))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
