"""QGroundControl's parameter files (``.params``): the vehicle's MAVLink parameters (core/fc/oc_mavlink.c) with the
values a design gives them, as QGroundControl saves and loads them (Parameters, Tools, Load from file).

The format: ``#`` comment lines, then one tab-separated line a parameter, ``system component name value type``, the
type a MAV_PARAM_TYPE (9: REAL32, the only one the vehicle has). Values are written with the digits that give back
the float32 the vehicle holds.
"""

from __future__ import annotations

import numpy as np

from ._core import lib
from .controllers import FlightController
from .flight_computer import FlightComputer, parameter_table

#: MAV_PARAM_TYPE_REAL32
REAL32 = 9


def params_file_text(controller: FlightController, system_id: int = 1, command: str = "") -> str:
    """The ``.params`` file of ``controller``'s design: every MAVLink parameter of the vehicle, in the table's
    order, with the value the flight code starts with."""
    fc = FlightComputer(controller, system_id=system_id)
    lines = [
        f"# Onboard parameters for the Omnicopter ({controller.vehicle.name}, {controller.law}, {controller.mode})",
        *([f"# written by: {command}"] if command else []),
        "#",
        "# Vehicle-Id\tComponent-Id\tName\tValue\tType",
    ]
    for i, row in enumerate(parameter_table()):
        value = np.float32(lib.oc_mav_param_get(fc.link_params, fc.params, i))
        text = np.format_float_positional(value, unique=True, trim="-")
        lines.append(f"{system_id}\t{int(fc.link_params.component_id)}\t{row['name']}\t{text}\t{REAL32}")
    return "\n".join(lines) + "\n"


def read_params_file(text: str) -> dict[str, float]:
    """The name -> value pairs of a ``.params`` file's text (comment lines skipped)."""
    out = {}
    for line in text.splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = line.split("\t")
        if len(fields) != 5:
            raise ValueError(f"a .params line has 5 tab-separated fields, got {line!r}")
        out[fields[2]] = float(fields[3])
    return out


__all__ = ["params_file_text", "read_params_file"]
