"""A run's log as MCAP with Foxglove's well-known schemas (``pip install 'omnicopter[foxglove]'``).

:func:`write` turns a :class:`~omnicopter.results.SimResult` into ``log.mcap`` (JSON-encoded messages, each
channel with its JSON schema), timestamped with simulation time:

- ``/tf`` (``foxglove.FrameTransform``): ``world`` (ENU, z up, as Foxglove's 3D panel shows it) -> ``ned`` once,
  ``ned`` -> ``base_link`` (the body, FRD) and ``base_link`` -> ``fan3`` .. ``fan5`` (each fan's tilt: its frame's
  z is its thrust axis) at every logged sample;
- ``/vehicle`` (``foxglove.SceneUpdate``): the body's central duct and the three fan ducts, locked to their
  frames, and the reference and flown paths in ``ned``;
- plot-friendly channels (``omnicopter.*`` schemas, one flat object per sample): ``/reference``, ``/state``,
  ``/controls``, ``/rotors``, ``/saturation``, and ``/wind`` when the run had wind;
- ``/events`` (``foxglove.Log``), when the run had any: its events (``run.json``'s ``metadata.events``: arming,
  the failsafe and its cause, touchdown, disarm, an empty battery, the failure check that stopped the run) at their
  times, a warning for a failsafe or an empty battery, an error for a stopped run, else information (Foxglove's Log
  panel lists them).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from . import model
from .errors import InputFileError
from .results import SimResult, atomic_write

_VEC3 = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_QUAT = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}
_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_POSE = {"type": "object", "properties": {"position": _VEC3, "orientation": _QUAT}}
_COLOR = {"type": "object", "properties": {k: {"type": "number"} for k in "rgba"}}
FRAME_TRANSFORM = {
    "title": "foxglove.FrameTransform",
    "type": "object",
    "properties": {
        "timestamp": _TIME,
        "parent_frame_id": {"type": "string"},
        "child_frame_id": {"type": "string"},
        "translation": _VEC3,
        "rotation": _QUAT,
    },
}
_CYLINDER = {
    "type": "object",
    "properties": {
        "pose": _POSE,
        "size": _VEC3,
        "bottom_scale": {"type": "number"},
        "top_scale": {"type": "number"},
        "color": _COLOR,
    },
}
_LINE = {
    "type": "object",
    "properties": {
        "type": {"type": "integer"},
        "pose": _POSE,
        "thickness": {"type": "number"},
        "scale_invariant": {"type": "boolean"},
        "points": {"type": "array", "items": _VEC3},
        "color": _COLOR,
        "colors": {"type": "array", "items": _COLOR},
        "indices": {"type": "array", "items": {"type": "integer"}},
    },
}
SCENE_UPDATE = {
    "title": "foxglove.SceneUpdate",
    "type": "object",
    "properties": {
        "deletions": {"type": "array"},
        "entities": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "timestamp": _TIME,
                    "frame_id": {"type": "string"},
                    "id": {"type": "string"},
                    "lifetime": _TIME,
                    "frame_locked": {"type": "boolean"},
                    "metadata": {"type": "array"},
                    "arrows": {"type": "array"},
                    "cubes": {"type": "array"},
                    "spheres": {"type": "array"},
                    "cylinders": {"type": "array", "items": _CYLINDER},
                    "lines": {"type": "array", "items": _LINE},
                    "triangles": {"type": "array"},
                    "texts": {"type": "array"},
                    "models": {"type": "array"},
                },
            },
        },
    },
}
LOG = {
    "title": "foxglove.Log",
    "type": "object",
    "properties": {
        "timestamp": _TIME,
        "level": {"type": "integer", "description": "1 debug, 2 info, 3 warning, 4 error, 5 fatal"},
        "message": {"type": "string"},
        "name": {"type": "string"},
        "file": {"type": "string"},
        "line": {"type": "integer"},
    },
}
#: foxglove.Log levels.
INFO, WARNING, ERROR = 2, 3, 4
#: The plot-friendly channels: topic -> (schema name, log columns).
SERIES = {
    "/reference": ("omnicopter.Reference", ("x_ref", "y_ref", "z_ref", "vx_ref", "vy_ref", "vz_ref", "yaw_ref")),
    "/state": ("omnicopter.State", ("x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw", "p", "q", "r")),
    "/controls": (
        "omnicopter.Controls",
        ("U1", "U2", "U3", "U4", "U1_achieved", "U2_achieved", "U3_achieved", "U4_achieved", "f_lat_x", "f_lat_y"),
    ),
    "/rotors": (
        "omnicopter.Rotors",
        tuple(f"omega{i}" for i in range(1, 6))
        + tuple(f"omega{i}_cmd" for i in range(1, 6))
        + ("alpha", "beta", "gamma", "alpha_cmd", "beta_cmd", "gamma_cmd", "battery_v", "battery_a"),
    ),
    "/saturation": ("omnicopter.Saturation", ("saturation", "lateral_scale")),
    "/wind": ("omnicopter.Wind", ("wind_n", "wind_e", "wind_d", "aero_fx", "aero_fy", "aero_fz")),
}
#: Every log column the file is made of (each must be a number in every row).
COLUMNS_USED = tuple(
    dict.fromkeys(
        ("t", "x", "y", "z", "qw", "qx", "qy", "qz", "alpha", "beta", "gamma", "x_ref", "y_ref", "z_ref")
        + tuple(c for _, cols in SERIES.values() for c in cols)
    )
)
#: MCAP timestamps are unsigned 64-bit nanoseconds: times from 0 to this (s).
MAX_TIME_S = 2**64 / 1e9
#: NED (parent) seen from the ENU world frame: x_enu = E, y_enu = N, z_enu = -D.
NED_IN_ENU = (0.7071067811865476, 0.7071067811865476, 0.0, 0.0)  # (x, y, z, w): pi about (1, 1, 0)/sqrt 2
DUCT = {"central": (0.30, 0.08), "fan": (0.07, 0.06)}  # (diameter, height) m, for the picture


def _quat_xyzw_from_matrix(R: np.ndarray) -> dict:
    """The unit quaternion (x, y, z, w) of a rotation matrix (Shepperd's method)."""
    t = np.trace(R)
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        w, x, y, z = 0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        q = np.empty(4)
        q[i] = 0.25 * s
        q[j] = (R[j, i] + R[i, j]) / s
        q[k] = (R[k, i] + R[i, k]) / s
        w = (R[k, j] - R[j, k]) / s
        x, y, z = q[0], q[1], q[2]
    return {"x": float(x), "y": float(y), "z": float(z), "w": float(w)}


def _stamp(t: float) -> dict:
    ns = int(round(t * 1e9))
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def _transform(t, parent, child, xyz, q_xyzw) -> dict:
    return {
        "timestamp": _stamp(t),
        "parent_frame_id": parent,
        "child_frame_id": child,
        "translation": {"x": float(xyz[0]), "y": float(xyz[1]), "z": float(xyz[2])},
        "rotation": q_xyzw,
    }


def _fan_frame(axis: np.ndarray, azimuth_rad: float) -> dict:
    """A fan frame whose z is its thrust axis and x the tangential direction (unchanged by the tilt)."""
    x = np.array([-np.sin(azimuth_rad), np.cos(azimuth_rad), 0.0])
    z = axis / np.linalg.norm(axis)
    y = np.cross(z, x)
    return _quat_xyzw_from_matrix(np.column_stack([x, y, z]))


def _cylinder(diameter, height, rgba) -> dict:
    return {
        "pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}},
        "size": {"x": diameter, "y": diameter, "z": height},
        "bottom_scale": 1.0,
        "top_scale": 1.0,
        "color": dict(zip("rgba", rgba, strict=True)),
    }


def _path(points: np.ndarray, rgba) -> dict:
    return {
        "type": 0,
        "pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}},
        "thickness": 2.0,
        "scale_invariant": True,
        "points": [{"x": float(p[0]), "y": float(p[1]), "z": float(p[2])} for p in points],
        "color": dict(zip("rgba", rgba, strict=True)),
        "colors": [],
        "indices": [],
    }


def run_events(result: SimResult) -> list[dict]:
    """The events the file carries: ``metadata.events`` as the run recorded them, each checked (a time MCAP can
    stamp, text for its name, detail and cause); a run written before events were recorded gets those its log
    shows (the supervisor's transitions, touchdowns: :func:`omnicopter.results.events`).

    Raises
    ------
    InputFileError
        An entry of ``metadata.events`` that is not an event (names ``run.json`` and the entry).
    """
    from .results import events

    recorded = result.metadata.get("events")
    if recorded is None:
        return events({}, None, result.data)
    where = result.json_file or "run.json"
    if not isinstance(recorded, list):
        raise InputFileError(where, "metadata.events", "expected a list of events")
    for i, e in enumerate(recorded):
        ts = e.get("t_s") if isinstance(e, dict) else None
        ok = (
            isinstance(e, dict)
            and isinstance(ts, (int, float))
            and not isinstance(ts, bool)
            and bool(0.0 <= ts < MAX_TIME_S)
            and all(isinstance(e.get(k, ""), str) for k in ("event", "detail", "cause"))
            and isinstance(e.get("event"), str)
        )
        if not ok:
            raise InputFileError(
                where,
                f"metadata.events[{i}]",
                "is not an event",
                f"t_s a time from 0 to {MAX_TIME_S:.3g} s, event, detail and cause text",
            )
    return recorded


def _log_message(e: dict) -> dict:
    from .results import WARNING_EVENTS

    level = ERROR if e["event"] == "run stopped" else WARNING if e["event"] in WARNING_EVENTS else INFO
    detail = e.get("detail", "")
    return {
        "timestamp": _stamp(float(e["t_s"])),
        "level": level,
        "message": f"{e['event']}: {detail}" if detail else e["event"],
        "name": "omnicopter",
        "file": "",
        "line": 0,
    }


def write(result: SimResult, path) -> Path:
    """Write ``result`` as an MCAP file at ``path`` (atomically); returns the path.

    The vehicle drawn is the one the run's metadata records (:meth:`SimResult.vehicle`).

    Raises
    ------
    InputFileError
        The vehicle's parameters are missing or invalid, or a column the file is made of holds NaN or infinity,
        or the times are outside what MCAP can stamp (names the file).
    """
    try:
        from mcap.writer import Writer
    except ImportError:
        from .errors import OmnicopterError

        raise OmnicopterError("MCAP output needs the mcap package: pip install 'omnicopter[foxglove]'") from None
    path = Path(path)
    d = result.data
    vehicle = result.vehicle()  # from the parameters the run recorded, never from the file it names
    result.require_finite(COLUMNS_USED)
    t = np.asarray(result.t, dtype=float)
    if len(t) == 0:
        raise InputFileError(result.log_file or "the log", "", "has no rows: the log is empty")
    if t[0] < 0 or t[-1] >= MAX_TIME_S:
        raise InputFileError(
            result.log_file or "the log", "t", f"runs from {t[0]:g} to {t[-1]:g} s", f"0 to {MAX_TIME_S:.3g} s"
        )
    azimuths = np.radians(vehicle.fan_azimuth_deg)
    fans = np.column_stack([np.asarray(d[k], dtype=float) for k in ("alpha", "beta", "gamma")])
    pos = np.column_stack([np.asarray(d[k], dtype=float) for k in ("x", "y", "z")])
    quat = np.column_stack([np.asarray(d[k], dtype=float) for k in ("qw", "qx", "qy", "qz")])
    ref = np.column_stack([np.asarray(d[k], dtype=float) for k in ("x_ref", "y_ref", "z_ref")])
    hubs = model.rotor_positions(vehicle)
    logged_events = sorted(run_events(result), key=lambda e: float(e["t_s"]))
    windy = any(np.any(np.asarray(d[k])) for k in ("wind_n", "wind_e", "wind_d", "aero_fx", "aero_fy", "aero_fz"))

    def write_file(tmp: Path) -> None:
        with open(tmp, "wb") as fh:
            w = Writer(fh)
            w.start(profile="", library="omnicopter")

            def channel(topic, schema_name, schema):
                sid = w.register_schema(name=schema_name, encoding="jsonschema", data=json.dumps(schema).encode())
                return w.register_channel(topic=topic, message_encoding="json", schema_id=sid)

            def put(cid, time_s, msg):
                ns = int(round(time_s * 1e9))
                w.add_message(channel_id=cid, log_time=ns, publish_time=ns, data=json.dumps(msg).encode())

            tf = channel("/tf", "foxglove.FrameTransform", FRAME_TRANSFORM)
            # like /wind, only where there is something to carry (a channel with no message has no count)
            event_channel = channel("/events", "foxglove.Log", LOG) if logged_events else None
            scene = channel("/vehicle", "foxglove.SceneUpdate", SCENE_UPDATE)
            series = {}
            for topic, (name, cols) in SERIES.items():
                if topic == "/wind" and not windy:
                    continue
                schema = {"title": name, "type": "object", "properties": {c: {"type": "number"} for c in cols}}
                series[topic] = (channel(topic, name, schema), cols)
            t0 = float(t[0])
            put(tf, t0, _transform(t0, "world", "ned", (0.0, 0.0, 0.0), dict(zip("xyzw", NED_IN_ENU, strict=True))))
            entities = [
                {
                    "timestamp": _stamp(t0),
                    "frame_id": "base_link",
                    "id": "central duct",
                    "lifetime": {"sec": 0, "nsec": 0},
                    "frame_locked": True,
                    "metadata": [],
                    "arrows": [],
                    "cubes": [],
                    "spheres": [],
                    "cylinders": [_cylinder(*DUCT["central"], (0.2, 0.4, 0.8, 0.8))],
                    "lines": [],
                    "triangles": [],
                    "texts": [],
                    "models": [],
                }
            ]
            for i in range(3):
                e = dict(entities[0], frame_id=f"fan{i + 3}", id=f"fan {i + 3} duct")
                e["cylinders"] = [_cylinder(*DUCT["fan"], (0.9, 0.5, 0.1, 0.9))]
                entities.append(e)
            paths = dict(entities[0], frame_id="ned", id="paths", frame_locked=False, cylinders=[])
            paths["lines"] = [_path(ref, (0.5, 0.5, 0.5, 1.0)), _path(pos, (0.1, 0.7, 0.2, 1.0))]
            entities.append(paths)
            put(scene, t0, {"deletions": [], "entities": entities})
            values = {c: np.asarray(d[c], dtype=float) for topic in series for c in series[topic][1]}
            pending = list(logged_events)
            for k, tk in enumerate(t):
                tk = float(tk)
                while pending and float(pending[0]["t_s"]) <= tk:  # each event in time order among the samples
                    ev = pending.pop(0)
                    put(event_channel, float(ev["t_s"]), _log_message(ev))
                q = {"x": quat[k, 1], "y": quat[k, 2], "z": quat[k, 3], "w": quat[k, 0]}
                put(tf, tk, _transform(tk, "ned", "base_link", pos[k], {a: float(b) for a, b in q.items()}))
                axes = model.rotor_axes(vehicle, fans[k])
                for i in range(3):
                    put(
                        tf,
                        tk,
                        _transform(tk, "base_link", f"fan{i + 3}", hubs[2 + i], _fan_frame(axes[2 + i], azimuths[i])),
                    )
                for cid, names in series.values():
                    put(cid, tk, {"t_s": tk, **{c: float(values[c][k]) for c in names}})
            for ev in pending:  # after the last sample (a failure check's time may fall between samples)
                put(event_channel, float(ev["t_s"]), _log_message(ev))
            w.finish()

    atomic_write(path, write_file)
    return path


__all__ = ["write", "run_events", "SERIES", "FRAME_TRANSFORM", "SCENE_UPDATE", "LOG"]
