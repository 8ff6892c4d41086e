"""Figures of simulation results.

Every function returns a :class:`matplotlib.figure.Figure` built without pyplot, so importing this module
neither switches the user's backend nor registers figures with pyplot's state; :func:`save` writes one
atomically in the format its suffix names (``.png``, ``.pdf``, ``.svg``).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .results import SimResult, atomic_write

if TYPE_CHECKING:  # matplotlib is imported when a figure is made, not when the command line is parsed
    from matplotlib.figure import Figure

_STYLES = ("-", "--", ":", "-.")
#: Formats :func:`save` writes, by file suffix.
FORMATS = ("png", "pdf", "svg")


def save(fig: Figure, path) -> Path:
    """Write ``fig`` to ``path`` (format from its suffix: png, pdf or svg), atomically; returns the path."""
    path = Path(path)
    fmt = path.suffix.lstrip(".").lower()
    if fmt not in FORMATS:
        raise ValueError(f"{path}: figure format {fmt!r} is not one of {', '.join(FORMATS)}")
    atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=110, format=fmt))
    return path


def _figure(figsize) -> Figure:
    from matplotlib.figure import Figure

    return Figure(figsize=figsize)


def _subplots(rows: int, cols: int = 1, figsize=(8, 7), sharex: bool = True):
    fig = _figure(figsize)
    axes = fig.subplots(rows, cols, sharex=sharex)
    return fig, axes


def _labelled(results) -> list[tuple[str, SimResult]]:
    if isinstance(results, SimResult):
        return [(results.metadata["controller"].upper(), results)]
    if isinstance(results, dict):
        return list(results.items())
    return [(r.metadata["controller"].upper(), r) for r in results]


def _flown(result: SimResult) -> tuple[dict[str, np.ndarray], bool]:
    """The reference as flown (:meth:`SimResult.flown_reference`: after a failsafe its descent, not the scenario's
    point) and whether a failsafe took over."""
    state = result.data.get("flight_state")
    failsafe = state is not None and bool(np.any(np.asarray(state) == 2))  # OC_STATE_FAILSAFE
    return result.flown_reference(), failsafe


def _overlay(results, keys, ref_suffix: str, ref_label: str, unit: str, scale, title: str):
    """Three stacked time plots of ``keys``, every result overlaid, with the first result's reference as flown."""
    fig, axes = _subplots(3)
    items = _labelled(results)
    ref, failsafe = _flown(items[0][1])
    if failsafe:
        ref_label += " (as flown: the failsafe's descent)" if ref_suffix == "_ref" else " (none in the failsafe)"
    for ax, key in zip(axes, keys, strict=True):
        for i, (label, r) in enumerate(items):
            ax.plot(r.t, scale(r.data[key]), _STYLES[i % 4], label=label, lw=1.3)
        ax.plot(items[0][1].t, scale(ref[key + ref_suffix]), "k", lw=0.7, alpha=0.6, label=ref_label)
        ax.set_ylabel(f"{key} [{unit}]")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    axes[0].legend(loc="best", fontsize=8)
    fig.suptitle(title)
    return fig, axes


def position(results, title: str = "Position") -> Figure:
    """x, y, z (NED) against time with the reference; several results are overlaid."""
    fig, axes = _overlay(results, ("x", "y", "z"), "_ref", "reference", "m", lambda v: v, title)
    axes[2].invert_yaxis()
    axes[2].set_ylabel("z [m] (NED, up)")
    fig.tight_layout()
    return fig


def attitude(results, title: str = "Attitude") -> Figure:
    """Roll, pitch, yaw (deg) with the desired angles of the position loop."""
    fig, _ = _overlay(results, ("roll", "pitch", "yaw"), "_des", "desired", "deg", np.degrees, title)
    fig.tight_layout()
    return fig


def controls(result: SimResult, title: str = "Control inputs") -> Figure:
    """U1..U4 and the five rotor speeds; saturated samples marked."""
    fig, axes = _subplots(5, figsize=(8, 9))
    t, d = result.t, result.data
    units = ("N", "N", "N", "N m")
    sat = d["saturation"] > 0
    for i, ax in enumerate(axes[:4]):
        key = f"U{i + 1}"
        ax.plot(t, d[key], lw=0.8, label="commanded")
        ax.plot(t, d[key + "_achieved"], lw=0.8, alpha=0.7, label="achieved")
        if sat.any():
            ax.plot(t[sat], d[key][sat], "r.", ms=2, label="saturated")
        ax.set_ylabel(f"{key} [{units[i]}]")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize=7)
    for i in range(5):
        axes[4].plot(t, d[f"omega{i + 1}"], lw=0.8, label=f"Ω{i + 1}")
    axes[4].set_ylabel("rotor speed [rad/s]")
    axes[4].legend(loc="best", fontsize=7, ncol=5)
    axes[4].grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def actuators(result: SimResult, title: str = "Actuators") -> Figure:
    """Fan angles (commanded and reached), the five rotor speeds and the share of the lateral demand the fans
    gave (M2)."""
    fig, axes = _subplots(3, figsize=(8, 7))
    t, d = result.t, result.data
    for k, name in enumerate(("alpha", "beta", "gamma")):
        axes[0].plot(t, np.degrees(d[name]), _STYLES[0], color=f"C{k}", lw=1.0, label=f"fan {k + 3}")
        axes[0].plot(t, np.degrees(d[name + "_cmd"]), ":", color=f"C{k}", lw=0.8)
    axes[0].set_ylabel("fan angle [deg]\n(dotted: commanded)")
    axes[0].legend(loc="best", fontsize=7, ncol=3)
    for i in range(5):
        axes[1].plot(t, d[f"omega{i + 1}"], lw=0.8, label=f"Ω{i + 1}")
    axes[1].set_ylabel("rotor speed [rad/s]")
    axes[1].legend(loc="best", fontsize=7, ncol=5)
    axes[2].plot(t, d["lateral_scale"], lw=0.8)
    axes[2].set_ylabel("lateral share given")
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def wind(results, title: str = "Wind and drag") -> Figure:
    """The air's velocity at the vehicle (NED) and the aerodynamic force on it (body axes) against time; several
    results are overlaid (the wind of the first)."""
    fig, axes = _subplots(2, figsize=(8, 5))
    items = _labelled(results)
    first = items[0][1]
    for k, name in enumerate(("wind_n", "wind_e", "wind_d")):
        axes[0].plot(first.t, first.data[name], lw=0.8, color=f"C{k}", label=name.split("_")[1].upper())
    axes[0].set_ylabel("wind [m/s]")
    axes[0].legend(loc="best", fontsize=7, ncol=3)
    for i, (label, r) in enumerate(items):
        for k, name in enumerate(("aero_fx", "aero_fy", "aero_fz")):
            axes[1].plot(r.t, r.data[name], _STYLES[i % 4], lw=0.8, color=f"C{k}", label=f"{label} {name[-2:]}")
    axes[1].set_ylabel("drag, body axes [N]")
    axes[1].legend(loc="best", fontsize=7, ncol=3)
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def power(results, title: str = "Electrical power") -> Figure:
    """Battery power (terminal voltage times current) against time; several results are overlaid."""
    fig, ax = _subplots(1, figsize=(8, 3.2))
    for i, (label, r) in enumerate(_labelled(results)):
        ax.plot(r.t, r.data["battery_v"] * r.data["battery_a"], _STYLES[i % 4], lw=1.0, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("power [W]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def path3d(results, title: str = "3D path") -> Figure:
    """The flown path in 3D with the reference (height plotted up)."""
    fig = _figure((7, 6))
    ax = fig.add_subplot(projection="3d")
    items = _labelled(results)
    for i, (label, r) in enumerate(items):
        ax.plot(r.data["x"], r.data["y"], -r.data["z"], _STYLES[i % 4], lw=1.2, label=label)
    ref, failsafe = _flown(items[0][1])
    label = "reference (as flown: the failsafe's descent)" if failsafe else "reference"
    ax.plot(ref["x_ref"], ref["y_ref"], -ref["z_ref"], "k", lw=0.8, alpha=0.6, label=label)
    ax.set_xlabel("x (north) [m]")
    ax.set_ylabel("y (east) [m]")
    ax.set_zlabel("height -z [m]")
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    return fig


def envelope(log: np.ndarray, title: str = "Trajectory envelope") -> Figure:
    """x, y, z over time across runs: median, 5-95 % band and min-max, from logged runs (n, rows, ncol)."""
    from .results import COLUMNS

    fig, axes = _subplots(3)
    t = log[0, :, COLUMNS["t"][0]]
    for ax, key in zip(axes, ("x", "y", "z"), strict=True):
        y = log[:, :, COLUMNS[key][0]]
        lo, p5, med, p95, hi = np.percentile(y, [0, 5, 50, 95, 100], axis=0)
        ax.fill_between(t, lo, hi, color="C0", alpha=0.15, lw=0, label="min-max")
        ax.fill_between(t, p5, p95, color="C0", alpha=0.35, lw=0, label="5-95 %")
        ax.plot(t, med, "C0", lw=1.2, label="median")
        ax.plot(t, log[0, :, COLUMNS[key + "_ref"][0]], "k", lw=0.8, alpha=0.6, label="reference")
        ax.set_ylabel(f"{key} [m]")
        ax.grid(alpha=0.3)
    axes[2].invert_yaxis()
    axes[-1].set_xlabel("t [s]")
    axes[0].legend(loc="best", fontsize=8)
    fig.suptitle(f"{title} ({log.shape[0]} runs)")
    fig.tight_layout()
    return fig


def histograms(
    metrics: dict,
    names=("final_error_m", "rms_tracking_error_m", "settling_time_s", "peak_pitch_deg"),
    title: str = "Metrics over runs",
) -> Figure:
    """One histogram per metric (finite values only)."""
    fig, axes = _subplots(1, len(names), figsize=(3.2 * len(names), 3.2), sharex=False)
    for ax, name in zip(np.atleast_1d(axes), names, strict=True):
        x = np.asarray(metrics[name])
        x = x[np.isfinite(x)]
        if x.size:
            ax.hist(x, bins=min(50, max(5, int(np.sqrt(x.size)))), color="C0", alpha=0.8)
        ax.set_title(name, fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def attraction(result, title: str = "Region of attraction") -> Figure:
    """Recovery from random upsets (:func:`omnicopter.attraction.region_of_attraction`): the fraction recovered
    per band of initial tilt, each law a line (left), and the recovery times of the recovered runs (right)."""
    from .laws import TITLES

    fig, (ax, ax2) = _subplots(1, 2, figsize=(11, 4), sharex=False)
    edges = np.arange(0.0, 181.0, 15.0)
    mid = 0.5 * (edges[:-1] + edges[1:])
    for i, (law, r) in enumerate(result.laws.items()):
        band = np.clip(np.digitize(r.tilt_deg, edges) - 1, 0, len(mid) - 1)
        frac = [np.mean(r.recovered[band == k]) if np.any(band == k) else np.nan for k in range(len(mid))]
        ax.plot(mid, frac, _STYLES[i % 4], marker="o", ms=3, label=f"{TITLES[law]} ({100 * r.fraction:.0f} %)")
        t = r.recovery_time_s[r.recovered & np.isfinite(r.recovery_time_s)]
        if t.size:
            ax2.hist(t, bins=30, range=(0.0, result.duration_s), histtype="step", lw=1.3, label=TITLES[law])
    ax.set_xlabel("initial tilt [deg]")
    ax.set_ylabel("fraction recovered")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax2.set_xlabel("recovery time (within 1 cm for good) [s]")
    ax2.set_ylabel("runs")
    ax2.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def sitl(result, title: str = "The APM2 image under simavr and the simulator") -> Figure:
    """An :class:`omnicopter.sitl.SitlResult`: x, y, z of both flights over time, the cycles between the image's
    loop ticks (its period dashed: a tick above it started late) and each tick's step (sensors, commands, tasks)."""
    from .sitl import F_CPU_HZ

    fig, axes = _subplots(4, figsize=(8, 9))
    for i, ax in enumerate(axes[:3]):
        ax.plot(result.sim_t_s, result.sim_p_N[:, i], "-", lw=1.3, label="simulator (same flight code)")
        ax.plot(result.t_s, result.p_N[:, i], "--", lw=1.3, label="APM2 image under simavr")
        ax.set_ylabel(f"{'xyz'[i]} [m]")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    sp = result.tick_spacing_cycles
    t_ticks = np.cumsum(sp) / F_CPU_HZ
    axes[3].plot(t_ticks, sp, ".", ms=2, label="tick to tick")
    steps = result.step_cycles[: len(sp) + 1]
    axes[3].plot(np.concatenate([[0.0], t_ticks])[: len(steps)], steps, ".", ms=2, label="step")
    axes[3].axhline(result.period_cycles, color="k", ls="--", lw=0.8)
    axes[3].set_ylabel("cycles")
    axes[3].legend(loc="best", fontsize=8)
    axes[3].grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    return fig


def _events(result: SimResult) -> list[tuple[float, str]]:
    """The run's events (``metadata.events``: :func:`omnicopter.results.events`) within its time span, as (time,
    name); entries that are not an event (a damaged or hand-made run.json) are left out."""
    t = np.asarray(result.t, dtype=float)
    out = []
    for e in result.metadata.get("events") or []:
        if not isinstance(e, dict) or not isinstance(e.get("event"), str):
            continue
        ts = e.get("t_s")
        if isinstance(ts, (int, float)) and not isinstance(ts, bool) and len(t) and t[0] <= ts <= t[-1]:
            out.append((float(ts), e["event"]))
    return out


def mark_events(fig: Figure, events) -> Figure:
    """A dashed vertical line at each ``(time, name)`` of ``events`` on every time axis of ``fig``, named at the top
    of the first (the failsafe, touchdown, arming, disarm, an empty battery, a failure check: what the run's
    ``metadata.events`` lists)."""
    axes = [ax for ax in fig.axes if ax.name != "3d"]
    for i, ax in enumerate(axes):
        for t, name in events:
            ax.axvline(t, color="0.3", ls="--", lw=0.8, alpha=0.8, zorder=0)
            if i == 0:
                ax.text(
                    t,
                    0.97,
                    f"{name} ",
                    transform=ax.get_xaxis_transform(),
                    rotation=90,
                    ha="right",
                    va="top",
                    fontsize=7,
                    color="0.2",
                    bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.7, "pad": 1.0},
                )
    return fig


def standard_set(result: SimResult) -> dict[str, Figure]:
    """The figures of one run by file stem: position, attitude, controls, 3D path, and in M2 the actuators (fan
    angles, rotor speeds, the lateral share). The time plots mark the run's events (:func:`mark_events`); the
    reference drawn is the one flown (after a failsafe its descent: :meth:`SimResult.flown_reference`)."""
    name = result.metadata["scenario"]
    figures = {
        "position": position(result, f"{name}: position"),
        "attitude": attitude(result, f"{name}: attitude"),
        "controls": controls(result, f"{name}: controls"),
        "path3d": path3d(result, f"{name}: 3D path"),
    }
    if result.metadata.get("mode") == "m2":
        figures["actuators"] = actuators(result, f"{name}: fans and rotors (M2)")
    events = _events(result)
    for stem, fig in figures.items():
        if stem != "path3d":
            mark_events(fig, events)
    return figures


def save_all(figures: dict[str, Figure], out_dir, fmt: str = "png") -> list[Path]:
    """Write ``{stem: figure}`` as ``out_dir/stem.fmt``; returns the paths."""
    out = Path(out_dir)
    return [save(fig, out / f"{stem}.{fmt}") for stem, fig in figures.items()]


__all__ = [
    "actuators",
    "power",
    "position",
    "attitude",
    "controls",
    "path3d",
    "envelope",
    "histograms",
    "standard_set",
    "mark_events",
    "save",
    "save_all",
    "FORMATS",
]
