"""A flight you can look at: ``omnicopter replay DIR`` writes ``DIR/replay.html``, one self-contained page.

The page (``web/replay.html``) inlines its scripts (three.js and uPlot, vendored at pinned versions: web/LICENSES.md)
and the run's data, so it opens from ``file://`` with no network: the vehicle in 3D (central duct, three fans at
their logged tilt with thrust arrows, the nose), the flown and reference paths over a ground grid, up being up;
a time slider, play/pause and speed; position, attitude, controls and rotor speeds plotted below, linked to the
time. ``?t=SECONDS`` opens it at a time (paused), and ``window.omnicopterReplay`` (``setTime``, ``pose``) and
``document.body.dataset.pose`` let a script check what it shows. For a Monte Carlo folder (``omnicopter
montecarlo``) the page shows the envelope of the logged runs (median and 5-95 % of x, y, z) and their paths, with
a marker per run moving with the time. :func:`video` renders the same flight as an MP4 with matplotlib and ffmpeg.
"""

from __future__ import annotations

import html
import json
import math
from importlib import resources
from pathlib import Path

import numpy as np

from . import model
from .errors import InputFileError, OmnicopterError
from .results import SimResult, atomic_write, load_summary, read_parquet, require_finite, vehicle_from_metadata

#: Frames the page holds at most (a longer log is decimated evenly).
MAX_FRAMES = 3000
#: Runs of a Monte Carlo folder whose paths are kept (paths.parquet) and drawn.
PATH_RUNS = 50
#: Rows of a Monte Carlo's logged runs kept per path: every PATH_STRIDE-th (25 Hz for 100 Hz logs).
PATH_STRIDE = 4
_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd")


def _web(name: str) -> str:
    return resources.files(__package__).joinpath("web", name).read_text(encoding="utf-8")


def _vehicle_json(vehicle) -> dict:
    hubs = model.rotor_positions(vehicle)[2:]
    return {
        "duct_radius_m": 0.15,
        "arm_m": float(vehicle.arm_length_m),
        "hubs_m": hubs.tolist(),
        "azimuth_rad": [math.radians(a) for a in vehicle.fan_azimuth_deg],
    }


def _series(d, keys, labels=None, scale=1.0, dashed=()):
    """Plot series of log columns; a dashed one (a reference) takes the colour of the series it follows."""
    solid = [k for k in keys if k not in dashed]
    return [
        {
            "label": (labels or keys)[i],
            "color": _COLORS[(solid.index(k.removesuffix("_ref")) if k in dashed else solid.index(k)) % len(_COLORS)],
            "values": np.round(np.asarray(d[k], dtype=float)[...] * scale, 6).tolist(),
            "dashed": k in dashed,
        }
        for i, k in enumerate(keys)
    ]


#: Log columns the page of a run shows (each must be a number in every row).
RUN_COLUMNS = (
    ("t", "x", "y", "z", "x_ref", "y_ref", "z_ref", "qw", "qx", "qy", "qz", "alpha", "beta", "gamma")
    + ("roll", "pitch", "yaw", "U1", "U2", "U3", "U4")
    + tuple(f"omega{i}" for i in range(1, 6))
)


#: The largest magnitude a shown column may hold: float32's, the number type of the page's 3D view (three.js
#: geometry is Float32Array; 1e305 m would be infinity there) and within which the page's rounding, degrees and
#: thrust shares stay finite. A run never logs more (it stops at |z| >= 1e6 m, the state non-finite).
MAX_SHOWN = float(np.finfo(np.float32).max)


def _require_drawable(result: SimResult, columns) -> None:
    """Refuse (naming the log, the column and the row) finite values beyond :data:`MAX_SHOWN`: the page could not
    draw them, and its arithmetic on them (x 1e6 to round, a square, degrees) would overflow to infinity, which its
    JSON cannot hold."""
    for c in columns:
        values = np.asarray(result.data[c], dtype=float)
        bad = np.abs(values) > MAX_SHOWN
        if bad.any():
            k = int(np.argmax(bad))
            t = result.t
            at = f" (t = {float(t[k]):g} s)" if np.isfinite(t[k]) else ""
            raise InputFileError(
                result.log_file or "the log",
                c,
                f"row {k + 1}{at} is {float(values[k]):g}, beyond what the replay draws",
                f"|x| <= {MAX_SHOWN:.4g} (float32)",
            )


def run_data(result: SimResult, vehicle) -> dict:
    """The page's data for one run (refused, naming the log, where a column it shows is not a number, or a number
    beyond float32's range, :data:`MAX_SHOWN`)."""
    result.require_finite(RUN_COLUMNS)
    _require_drawable(result, RUN_COLUMNS)
    d = result.data
    n = len(result.t)
    idx = np.unique(np.linspace(0, n - 1, min(n, MAX_FRAMES)).round().astype(int))
    sub = {k: np.asarray(d[k])[idx] for k in RUN_COLUMNS}
    pos = np.column_stack([sub[k] for k in ("x", "y", "z")])
    omega = np.column_stack([sub[f"omega{i}"] for i in range(1, 6)])
    with np.errstate(over="ignore", divide="ignore"):
        share = (omega / np.asarray(vehicle.rotor_speed_max_rad_s)) ** 2
    if not np.all(np.isfinite(share)):  # a speed a vehicle's (validated, tiny) limit makes too large to square
        j = int(np.argmax(~np.all(np.isfinite(share), axis=0)))
        raise InputFileError(
            result.log_file or "the log", f"omega{j + 1}", "its share of the rotor's top speed, squared, overflows"
        )
    plots = [
        {
            "title": "position",
            "unit": "m",
            "series": _series(sub, ("x", "y", "z", "x_ref", "y_ref", "z_ref"), dashed=("x_ref", "y_ref", "z_ref")),
        },
        {"title": "attitude", "unit": "deg", "series": _series(sub, ("roll", "pitch", "yaw"), scale=180 / math.pi)},
        {"title": "controls", "unit": "N, N m", "series": _series(sub, ("U1", "U2", "U3", "U4"))},
        {"title": "rotor speeds", "unit": "rad/s", "series": _series(sub, tuple(f"omega{i}" for i in range(1, 6)))},
        {
            "title": "fan angles",
            "unit": "deg",
            "series": _series(sub, ("alpha", "beta", "gamma"), ("fan 3", "fan 4", "fan 5"), scale=180 / math.pi),
        },
    ]
    return {
        "kind": "run",
        "t": np.round(sub["t"], 6).tolist(),
        "pos": np.round(pos, 6).tolist(),
        "quat": np.round(np.column_stack([sub[k] for k in ("qw", "qx", "qy", "qz")]), 8).tolist(),
        "fans": np.round(np.column_stack([sub[k] for k in ("alpha", "beta", "gamma")]), 6).tolist(),
        "euler_deg": np.round(np.degrees(np.column_stack([sub[k] for k in ("roll", "pitch", "yaw")])), 4).tolist(),
        "thrust_share": np.round(share, 4).tolist(),
        "reference": np.round(np.column_stack([sub[k] for k in ("x_ref", "y_ref", "z_ref")]), 6).tolist(),
        "paths": [{"points": np.round(pos, 6).tolist()}],
        "vehicle": _vehicle_json(vehicle),
        "plots": plots,
    }


def envelope_data(paths, vehicle) -> dict:
    """The page's data for a Monte Carlo folder: ``paths`` (run, t, x, y, z, x_ref, y_ref, z_ref, qw..qz,
    alpha, beta, gamma; several runs of the same number of rows) as written by :func:`write_paths` and read back
    by :func:`load_paths`."""
    run = np.asarray(paths["run"])
    runs = np.unique(run)
    first = run == runs[0]
    t = np.asarray(paths["t"])[first]
    per = {k: np.stack([np.asarray(paths[k])[run == r] for r in runs]) for k in ("x", "y", "z")}
    pos0 = np.column_stack([np.asarray(paths[k])[first] for k in ("x", "y", "z")])
    plots = []
    for k in ("x", "y", "z"):
        p5, med, p95 = np.percentile(per[k], [5, 50, 95], axis=0)
        ref = np.asarray(paths[k + "_ref"])[first]
        plots.append(
            {
                "title": f"{k}: {len(runs)} runs",
                "unit": "m",
                "series": [
                    {"label": "median", "color": _COLORS[0], "values": np.round(med, 6).tolist(), "dashed": False},
                    {"label": "5 %", "color": _COLORS[0], "values": np.round(p5, 6).tolist(), "dashed": True},
                    {"label": "95 %", "color": _COLORS[0], "values": np.round(p95, 6).tolist(), "dashed": True},
                    {"label": "reference", "color": "#555555", "values": np.round(ref, 6).tolist(), "dashed": False},
                ],
            }
        )
    q = np.column_stack([np.asarray(paths[k])[first] for k in ("qw", "qx", "qy", "qz")])
    fans = np.column_stack([np.asarray(paths[k])[first] for k in ("alpha", "beta", "gamma")])
    euler = np.array([model.quat_to_euler(qq) for qq in q])
    return {
        "kind": "envelope",
        "t": np.round(t, 6).tolist(),
        "pos": np.round(pos0, 6).tolist(),
        "quat": np.round(q, 8).tolist(),
        "fans": np.round(fans, 6).tolist(),
        "euler_deg": np.round(np.degrees(euler), 4).tolist(),
        "thrust_share": [[0.5] * 5] * len(t),
        "reference": np.round(
            np.column_stack([np.asarray(paths[k])[first] for k in ("x_ref", "y_ref", "z_ref")]), 6
        ).tolist(),
        "paths": [
            {"points": np.round(np.column_stack([per[k][i] for k in ("x", "y", "z")]), 5).tolist()}
            for i in range(len(runs))
        ],
        "vehicle": _vehicle_json(vehicle),
        "plots": plots,
    }


#: Columns of a Monte Carlo's paths.parquet.
PATH_COLUMNS = ("t", "x", "y", "z", "x_ref", "y_ref", "z_ref", "qw", "qx", "qy", "qz", "alpha", "beta", "gamma")


def load_paths(path) -> dict[str, np.ndarray]:
    """A Monte Carlo's ``paths.parquet``, checked: every column of :data:`PATH_COLUMNS` and ``run`` (whole numbers),
    at least one row, numbers everywhere (no NaN), each run as many rows as the others, unit quaternions.

    Raises
    ------
    InputFileError
        Names the file, the column and the problem.
    """
    name = str(path)
    paths = read_parquet(path, ("run", *PATH_COLUMNS), {"run": np.int64})
    run = paths["run"]
    if len(run) == 0:
        raise InputFileError(name, "", "has no rows: no runs' paths")
    require_finite(paths, PATH_COLUMNS, name)
    runs, counts = np.unique(run, return_counts=True)
    if counts.min() != counts.max():
        raise InputFileError(
            name, "run", f"the runs hold different numbers of rows ({counts.min()} to {counts.max()}): not one batch"
        )
    norm = np.sqrt(sum(paths[k].astype(float) ** 2 for k in ("qw", "qx", "qy", "qz")))
    bad = np.abs(norm - 1.0) > 1e-3
    if bad.any():
        k = int(np.argmax(bad))
        raise InputFileError(name, "qw", f"row {k + 1}: (qw, qx, qy, qz) has length {norm[k]:g}, not a unit quaternion")
    return paths


def write_paths(log: np.ndarray, path) -> Path:
    """A Monte Carlo's logged runs (runs x rows x C log columns) as ``paths.parquet`` for the replay page: the first
    :data:`PATH_RUNS` runs, every :data:`PATH_STRIDE`-th row, float32."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from .results import COLUMNS

    runs = log[:PATH_RUNS, ::PATH_STRIDE]
    cols = {"run": pa.array(np.repeat(np.arange(runs.shape[0], dtype=np.int32), runs.shape[1]))}
    for k in PATH_COLUMNS:
        cols[k] = pa.array(runs[:, :, COLUMNS[k][0]].reshape(-1).astype(np.float32))
    table = pa.table(cols)
    path = Path(path)
    atomic_write(path, lambda tmp: pq.write_table(table, tmp))
    return path


def page(data: dict, title: str) -> str:
    """The self-contained HTML page for ``data``."""
    text = _web("replay.html")
    safe = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    for key, value in (
        ("/*UPLOT_CSS*/", _web("uPlot.min.css")),
        ("/*THREE_JS*/", _web("three.min.js")),
        ("/*UPLOT_JS*/", _web("uPlot.iife.min.js")),
        ("/*DATA*/", safe),
        ("/*TITLE*/", html.escape(title, quote=False)),
    ):
        text = text.replace(key, value)
    return text


def _load(folder: Path):
    """(data, title) for a run folder or a Monte Carlo folder, from what the folder holds alone: the vehicle from
    the parameters its metadata records, never from a path it names."""
    if (folder / "run.json").exists():
        result = SimResult.load(folder)
        meta = result.metadata
        vehicle = result.vehicle()
        title = f"{meta.get('scenario')} ({meta.get('controller')}, {meta.get('mode', 'm1')}), seed {meta.get('seed')}"
        return run_data(result, vehicle), title
    if (folder / "summary.json").exists():
        if not (folder / "paths.parquet").exists():
            raise InputFileError(
                str(folder / "paths.parquet"), "", "file not found (run omnicopter montecarlo without --no-plots)"
            )
        summary = load_summary(folder)
        meta = summary["metadata"]
        vehicle = vehicle_from_metadata(meta, str(folder / "summary.json"))
        paths = load_paths(folder / "paths.parquet")
        title = f"{meta.get('scenario')} ({meta.get('controller')}): Monte Carlo of {summary['n']} runs"
        return envelope_data(paths, vehicle), title
    raise InputFileError(str(folder), "", "is neither a run folder (run.json) nor a Monte Carlo folder (summary.json)")


def write(folder) -> Path:
    """Write ``folder/replay.html`` for the run or Monte Carlo in ``folder``; returns its path."""
    folder = Path(folder)
    data, title = _load(folder)
    out = folder / "replay.html"
    text = page(data, title)
    atomic_write(out, lambda tmp: tmp.write_text(text, encoding="utf-8"))
    return out


#: Log columns the video shows.
VIDEO_COLUMNS = ("t", "x", "y", "z", "x_ref", "y_ref", "z_ref", "qw", "qx", "qy", "qz", "alpha", "beta", "gamma")


def video(folder, out, fps: int = 30, speed: float = 1.0) -> Path:
    """An MP4 of the run in ``folder`` (matplotlib animation through ffmpeg): the vehicle from the side and from
    above with its fans' tilt, and the position against time."""
    import shutil

    from matplotlib.animation import FFMpegWriter
    from matplotlib.figure import Figure

    if shutil.which("ffmpeg") is None:
        raise OmnicopterError("--video needs ffmpeg on the PATH (Debian: apt-get install ffmpeg)")
    folder = Path(folder)
    if not (folder / "run.json").exists():
        raise InputFileError(str(folder), "", "--video takes a run folder (run.json)")
    from .memory import check_memory

    result = SimResult.load(folder)
    vehicle = result.vehicle()
    result.require_finite(VIDEO_COLUMNS)
    d = result.data
    t = np.asarray(result.t, dtype=float)
    n_frames = (t[-1] - t[0]) * fps / speed + 1
    check_memory(f"a video of {n_frames:.3g} frames", 16.0 * n_frames, "use a higher --speed or a lower --fps")
    frames = np.unique(np.searchsorted(t, np.arange(t[0], t[-1] + 1e-9, speed / fps)).clip(0, len(t) - 1))
    pos = np.column_stack([np.asarray(d[k], dtype=float) for k in ("x", "y", "z")])
    ref = np.column_stack([np.asarray(d[k], dtype=float) for k in ("x_ref", "y_ref", "z_ref")])
    q = np.column_stack([np.asarray(d[k], dtype=float) for k in ("qw", "qx", "qy", "qz")])
    fans = np.column_stack([np.asarray(d[k], dtype=float) for k in ("alpha", "beta", "gamma")])
    hubs = model.rotor_positions(vehicle)
    fig = Figure(figsize=(9, 4.5), dpi=100)
    ax_top, ax_side, ax_t = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1, 1, 1.4]})
    pad = 0.4
    lo, hi = np.minimum(pos.min(0), ref.min(0)) - pad, np.maximum(pos.max(0), ref.max(0)) + pad
    ax_top.set(
        xlim=(lo[1], hi[1]),
        ylim=(lo[0], hi[0]),
        xlabel="east [m]",
        ylabel="north [m]",
        aspect="equal",
        title="from above",
    )
    ax_side.set(
        xlim=(lo[1], hi[1]),
        ylim=(-hi[2], -lo[2]),
        xlabel="east [m]",
        ylabel="up [m]",
        aspect="equal",
        title="from the south",
    )
    for ax in (ax_top, ax_side):
        ax.grid(alpha=0.3)
    ax_top.plot(ref[:, 1], ref[:, 0], "k--", lw=0.8)
    ax_side.plot(ref[:, 1], -ref[:, 2], "k--", lw=0.8)
    for i, k in enumerate("xyz"):
        ax_t.plot(t, pos[:, i], color=_COLORS[i], lw=1, label=k)
        ax_t.plot(t, ref[:, i], color=_COLORS[i], lw=0.6, ls="--")
    ax_t.set(xlabel="t [s]", ylabel="position [m]")
    ax_t.legend(loc="best", fontsize=8)
    cursor = ax_t.axvline(t[0], color="r", lw=1)
    (body_top,) = ax_top.plot([], [], "o-", color="C0", lw=2)
    (body_side,) = ax_side.plot([], [], "o-", color="C0", lw=2)
    thrust_side = [ax_side.plot([], [], color="C1", lw=2)[0] for _ in range(3)]
    fig.tight_layout()
    scale = 3.0  # the vehicle drawn three times its size
    writer = FFMpegWriter(fps=fps)
    out = Path(out)
    with writer.saving(fig, str(out), dpi=100):
        for k in frames:
            R = model.rotation_matrix(q[k])
            world = pos[k] + scale * (R @ hubs[2:].T).T  # fan hubs, NED
            ring = np.vstack([world, world[:1]])
            body_top.set_data(ring[:, 1], ring[:, 0])
            body_side.set_data(ring[:, 1], -ring[:, 2])
            axes = model.rotor_axes(vehicle, fans[k])
            for i in range(3):
                a = world[i] + 0.6 * scale * 0.1 * (R @ axes[2 + i])
                thrust_side[i].set_data([world[i, 1], a[1]], [-world[i, 2], -a[2]])
            cursor.set_xdata([t[k], t[k]])
            writer.grab_frame()
    return out


__all__ = ["write", "video", "page", "run_data", "envelope_data", "write_paths", "load_paths"]
