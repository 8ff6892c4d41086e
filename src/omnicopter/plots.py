"""Figures of simulation results (matplotlib, Agg backend, PNG written atomically)."""
from __future__ import annotations

from pathlib import Path


import numpy as np

from .results import SimResult, atomic_write

_STYLES = ("-", "--", ":", "-.")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> Path:
    path = Path(path)
    atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=110, format="png"))
    _pyplot().close(fig)
    return path


def _labelled(results) -> list[tuple[str, SimResult]]:
    if isinstance(results, SimResult):
        return [(results.metadata["controller"].upper(), results)]
    if isinstance(results, dict):
        return list(results.items())
    return [(r.metadata["controller"].upper(), r) for r in results]


def _overlay(results, keys, ref_suffix: str, ref_label: str, unit: str, scale, title: str):
    """Three stacked time plots of ``keys``, every result overlaid, with the first result's reference."""
    plt = _pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    items = _labelled(results)
    for ax, key in zip(axes, keys):
        for i, (label, r) in enumerate(items):
            ax.plot(r.t, scale(r.data[key]), _STYLES[i % 4], label=label, lw=1.3)
        ax.plot(items[0][1].t, scale(items[0][1].data[key + ref_suffix]), "k", lw=0.7, alpha=0.6, label=ref_label)
        ax.set_ylabel(f"{key} [{unit}]")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    axes[0].legend(loc="best", fontsize=8)
    fig.suptitle(title)
    return fig, axes


def position(results, path, title: str = "Position") -> Path:
    """x, y, z (NED) against time with the reference; several results are overlaid."""
    fig, axes = _overlay(results, ("x", "y", "z"), "_ref", "reference", "m", lambda v: v, title)
    axes[2].invert_yaxis()
    axes[2].set_ylabel("z [m] (NED, up)")
    fig.tight_layout()
    return _save(fig, path)


def attitude(results, path, title: str = "Attitude") -> Path:
    """Roll, pitch, yaw (deg) with the desired angles of the position loop."""
    fig, _ = _overlay(results, ("roll", "pitch", "yaw"), "_des", "desired", "deg", np.degrees, title)
    fig.tight_layout()
    return _save(fig, path)


def controls(result: SimResult, path, title: str = "Control inputs") -> Path:
    """U1..U4 and the five rotor speeds; saturated samples marked."""
    plt = _pyplot()
    fig, axes = plt.subplots(5, 1, figsize=(8, 9), sharex=True)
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
    return _save(fig, path)


def path3d(results, path, title: str = "3D path") -> Path:
    """The flown path in 3D with the reference (height plotted up)."""
    plt = _pyplot()
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    items = _labelled(results)
    for i, (label, r) in enumerate(items):
        ax.plot(r.data["x"], r.data["y"], -r.data["z"], _STYLES[i % 4], lw=1.2, label=label)
    ref = items[0][1]
    ax.plot(ref.data["x_ref"], ref.data["y_ref"], -ref.data["z_ref"], "k", lw=0.8, alpha=0.6, label="reference")
    ax.set_xlabel("x (north) [m]")
    ax.set_ylabel("y (east) [m]")
    ax.set_zlabel("height -z [m]")
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    return _save(fig, path)


def envelope(log: np.ndarray, path, title: str = "Trajectory envelope") -> Path:
    """x, y, z over time across runs: median, 5-95 % band and min-max, from logged runs (n, rows, ncol)."""
    from .results import COLUMNS

    plt = _pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    t = log[0, :, COLUMNS["t"][0]]
    for ax, key in zip(axes, ("x", "y", "z")):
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
    return _save(fig, path)


def histograms(metrics: dict, path, names=("final_error_m", "rms_tracking_error_m", "settling_time_s",
                                           "peak_pitch_deg"), title: str = "Metrics over runs") -> Path:
    """One histogram per metric (finite values only)."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, len(names), figsize=(3.2 * len(names), 3.2))
    for ax, name in zip(np.atleast_1d(axes), names):
        x = np.asarray(metrics[name])
        x = x[np.isfinite(x)]
        if x.size:
            ax.hist(x, bins=min(50, max(5, int(np.sqrt(x.size)))), color="C0", alpha=0.8)
        ax.set_title(name, fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


def standard_set(result: SimResult, out_dir, prefix: str = "") -> list[Path]:
    """The four figures of one run: position, attitude, controls, 3D path."""
    out = Path(out_dir)
    name = result.metadata["scenario"]
    return [position(result, out / f"{prefix}position.png", f"{name}: position"),
            attitude(result, out / f"{prefix}attitude.png", f"{name}: attitude"),
            controls(result, out / f"{prefix}controls.png", f"{name}: controls"),
            path3d(result, out / f"{prefix}path3d.png", f"{name}: 3D path")]


__all__ = ["position", "attitude", "controls", "path3d", "envelope", "histograms", "standard_set"]
