"""The laws on the rotation beside the paper's, for the reproduce report's section "Nonlinear laws": where each
works (recovery from upsets, :mod:`omnicopter.attraction`), how each tracks an aggressive minimum-snap loop, and
what integral action does to the built-in hover.

Noiseless runs give one number per law; noisy ones are statistics over ``seeds`` runs in one batch (median and
5-95 % range). Every number is measured by the C core.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from contextlib import AbstractContextManager, nullcontext
from pathlib import Path

import numpy as np

from . import plots
from ._core import lib
from .attraction import region_of_attraction, upset_scenario
from .batch import simulate_batch
from .laws import LAWS, TITLES
from .m2_comparison import fmt_num, fmt_range, peak_tilt, stats
from .scenario import load_scenario
from .simulate import simulate

#: The comparison's two upsets, flown from 30 m at hover rotor speeds: (roll, pitch, yaw) in degrees.
UPSETS = {"rolled 150 deg": (150.0, 0.0, 0.0), "pitched 80 deg, yawed 120 deg": (0.0, 80.0, 120.0)}
TRACK_METRICS = ("rms_tracking_error_m", "max_tracking_error_m", "peak_tilt_deg")
#: The parts :func:`run` passes to its ``section``: the upsets, the region of attraction, the loop, integral action.
PARTS = 4


def _recovered_at(r, tolerance_m: float = 0.1) -> float:
    """The first time after which the run stays within ``tolerance_m`` of its reference (NaN: never)."""
    d = r.data
    err = np.sqrt((d["x"] - d["x_ref"]) ** 2 + (d["y"] - d["y_ref"]) ** 2 + (d["z"] - d["z_ref"]) ** 2)
    outside = np.nonzero(err >= tolerance_m)[0]
    if outside.size == 0:
        return 0.0
    if outside[-1] == err.size - 1:
        return math.nan
    return float(d["t"][outside[-1] + 1])


def _last_seconds_bias(log: np.ndarray, t0: float) -> np.ndarray:
    """Per run, the norm of the mean position error over the samples from ``t0`` on."""
    t = log[0, :, lib.OC_LOG_T]
    keep = t >= t0
    err = log[:, keep, lib.OC_LOG_POS : lib.OC_LOG_POS + 3] - log[:, keep, lib.OC_LOG_REF_POS : lib.OC_LOG_REF_POS + 3]
    return np.linalg.norm(err.mean(axis=1), axis=1)


def run(
    out: Path,
    vehicle="stevens2012",
    seed: int = 2012,
    seeds: int = 100,
    roa_runs: int = 10_000,
    progress: bool = False,
    section: Callable[[str], AbstractContextManager] | None = None,
) -> dict:
    """Fly everything, write the figures into ``out``; returns the numbers for the report. ``progress``: a bar on
    a terminal for the region of attraction's upsets and any run or batch over a second; ``section(title)``: a
    context manager around each part (the upsets, the region of attraction, the minimum-snap loop, integral
    action), which ``omnicopter reproduce`` uses to say what it is doing."""
    out = Path(out)
    part = section or (lambda title: nullcontext())
    result: dict = {"seeds": seeds, "laws": list(LAWS)}
    with part("nonlinear laws: two upsets from 30 m"):
        _upsets(out, vehicle, seed, result, progress)
    with part(f"nonlinear laws: region of attraction, {roa_runs:,} + {max(1, roa_runs // 5):,} upsets per law"):
        _attraction(out, vehicle, seed, roa_runs, result, progress)
    with part("nonlinear laws: minimum-snap loop"):
        _min_snap(out, vehicle, seed, seeds, result, progress)
    with part("integral action"):
        _integral(vehicle, seed, seeds, result, progress)
    return result


def _upsets(out: Path, vehicle, seed: int, result: dict, progress: bool) -> None:
    upsets: dict = {}
    traces = {}
    for name, euler in UPSETS.items():
        sc = upset_scenario(30.0, 15.0).replace(initial={"euler_deg": list(euler)})
        row = {}
        for law in LAWS:
            r = simulate(vehicle, sc, law, seed=seed, progress=progress)
            fail = r.metadata.get("failure")
            row[law] = {
                "final_error_m": r.metrics["final_error_m"],
                "lowest_height_m": float(-r.data["z"].max()),
                "within_10cm_from_s": _recovered_at(r),
                "failure": fail["check"] if fail else "",
            }
            if name == "rolled 150 deg":
                traces[TITLES[law]] = r
        upsets[name] = row
    result["upsets"] = upsets
    plots.save(plots.position(traces, "Upset from 30 m, rolled 150 deg: position"), out / "nl_upset_position.png")
    plots.save(plots.attitude(traces, "Upset from 30 m, rolled 150 deg: attitude"), out / "nl_upset_attitude.png")


def _attraction(out: Path, vehicle, seed: int, roa_runs: int, result: dict, progress: bool) -> None:
    roa = region_of_attraction(vehicle, LAWS, n=roa_runs, seed=seed, progress=progress)
    result["attraction"] = {
        "n": roa_runs,
        "height_m": roa.height_m,
        "duration_s": roa.duration_s,
        "rate_max_deg_s": roa.rate_max_deg_s,
        "tolerance_m": roa.tolerance_m,
        "c_seconds": float(sum(r.c_seconds for r in roa.laws.values())),
        "table": roa.table(),
    }
    plots.save(
        plots.attraction(roa, f"Recovery from {roa_runs:,} random upsets per law (uniform attitudes, 30 m up)"),
        out / "nl_region_of_attraction.png",
    )
    level = region_of_attraction(vehicle, LAWS, n=max(1, roa_runs // 5), seed=seed, heading="zero", progress=progress)
    result["attraction_no_heading_error"] = {
        "n": level.laws[LAWS[0]].recovered.size,
        "c_seconds": float(sum(r.c_seconds for r in level.laws.values())),
        "table": level.table(),
    }


def _min_snap(out: Path, vehicle, seed: int, seeds: int, result: dict, progress: bool) -> None:
    track: dict = {}
    sc = load_scenario("min-snap")
    ref = sc.reference()
    t = np.linspace(0.0, sc.duration_s, 4001)
    s = ref.sample(t)
    result["min_snap"] = {
        "durations_s": ref.durations.tolist(),
        "peak_accel_m_s2": float(np.max(np.hypot(s.a[:, 0], s.a[:, 1]))),
        "peak_speed_m_s": float(np.max(np.linalg.norm(s.v, axis=1))),
    }
    snap_traces = {}
    for law in LAWS:
        r = simulate(vehicle, sc, law, seed=seed, noise=False, progress=progress)
        snap_traces[TITLES[law]] = r
        single = dict(r.metrics)
        single["peak_tilt_deg"] = float(peak_tilt(r.metrics))
        b = simulate_batch(vehicle, sc, n=seeds, seed=seed, controller=law, progress=progress)
        noisy: dict = {
            name: stats(peak_tilt(b.metrics) if name == "peak_tilt_deg" else b.metrics[name]) for name in TRACK_METRICS
        }
        noisy["diverged"] = int(b.metrics["diverged"].sum())
        track[law] = {"noiseless": single, "noisy": noisy}
    result["min_snap"]["laws"] = track
    plots.save(plots.position(snap_traces, "Minimum-snap loop (7 s), no noise"), out / "nl_min_snap_position.png")
    plots.save(plots.path3d(snap_traces, "Minimum-snap loop: paths"), out / "nl_min_snap_path.png")


def _integral(vehicle, seed: int, seeds: int, result: dict, progress: bool) -> None:
    hover = load_scenario("hover")
    integral: dict = {}
    for on in (False, True):
        sc = hover.replace(controller={"integral": on})
        b = simulate_batch(vehicle, sc, n=seeds, seed=seed, log_every=10, progress=progress)
        assert b.log is not None  # asked for with log_every
        integral["on" if on else "off"] = stats(_last_seconds_bias(b.log, hover.duration_s - 5.0))
    result["integral"] = integral


def _time(x: float, duration_s: float) -> str:
    return f"> {duration_s:g}" if x == math.inf else fmt_num(x, 2)


def _attraction_rows(table: list[dict], duration_s: float) -> list[str]:
    """A region-of-attraction table (:meth:`AttractionResult.table` rows) as Markdown."""
    lines = [
        "| law | recovered | tilt 0-30 | 30-60 | 60-90 | 90-120 | 120-150 | 150-180 | median recovery (s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for row in table:
        bands = [row[k] for k in row if k.startswith("tilt_")]
        lines.append(
            f"| {row['title']} | {100 * row['recovered']:.1f} % | "
            + " | ".join(f"{100 * x:.0f} %" for x in bands)
            + f" | {_time(row['median_recovery_s'], duration_s)} |"
        )
    return lines


def report_lines(m: dict) -> list[str]:
    """The report's Markdown section."""
    a = m["attraction"]
    lines = [
        "## Beyond the paper: nonlinear laws, upsets and aggressive trajectories",
        "",
        "Beside the paper's laws on Euler angles, the flight code has two laws on the rotation itself "
        '(docs/controllers.md "Nonlinear laws"): the geometric controller of Lee, Leok and McClamroch (2010) and '
        "the quaternion-error law, both with the thrust direction taken from the whole force demand, the thrust "
        "projected on the body axis, the reference's jerk fed forward as body rates, and a rate demand shaped for "
        "half the angular acceleration the fans can give (about 2 rad/s^2: they make about 1 N each).",
        "",
        "### Two upsets from 30 m (motor lags, no noise)",
        "",
        "| upset | law | final error (m) | lowest height (m) | within 10 cm from (s) | stopped by |",
        "|---|---|---|---|---|---|",
    ]
    for name, row in m["upsets"].items():
        for law, r in row.items():
            lines.append(
                f"| {name} | {TITLES[law]} | {fmt_num(r['final_error_m'], 3)} | {r['lowest_height_m']:.1f} | "
                f"{fmt_num(r['within_10cm_from_s'], 2)} | {r['failure'] or '-'} |"
            )
    lines += [
        "",
        "![upset position](nl_upset_position.png)",
        "",
        "![upset attitude](nl_upset_attitude.png)",
        "",
        "### Region of attraction",
        "",
        f"{a['n']:,} initial attitudes per law, uniform on SO(3), body rates uniform in +-{a['rate_max_deg_s']:g} "
        f"deg/s per axis, rotors at hover speeds, {a['height_m']:g} m up, {a['duration_s']:g} s, no noise; every law "
        "from the same initial conditions. Recovered: no failure check fired, within "
        f"{100 * a['tolerance_m']:g} cm of the hover point at the end, never farther from it than the height "
        f"(so never at the ground). {len(a['table']) * a['n']:,} runs in {a['c_seconds']:.1f} s of C time.",
        "",
        *_attraction_rows(a["table"], a["duration_s"]),
    ]
    z = m["attraction_no_heading_error"]
    lines += [
        "",
        "![region of attraction](nl_region_of_attraction.png)",
        "",
        f"The same study without a heading error ({z['n']:,} per law: each attitude's roll and pitch, yaw set to the "
        "reference's):",
        "",
        *_attraction_rows(z["table"], a["duration_s"]),
    ]
    ms = m["min_snap"]
    lines += [
        "",
        "The paper's laws fail mostly on the yaw: a large Euler yaw error asks for a yaw torque dozens of times "
        "what the central rotors can give, and the allocation, which scales the attitude demand as a whole, "
        "then has little left for roll and pitch. The laws on the rotation shape their rate demand for the "
        "torque there is and give up the yaw while the vehicle is upside down. What they cannot escape is the "
        "vehicle: with about 2 rad/s^2 of roll and pitch acceleration, an upset with fast rates turns past the "
        "horizon before it can be stopped, and a flip costs 10-20 m of height.",
        "",
        "### An aggressive minimum-snap loop",
        "",
        "Scenario `min-snap`: a 2 m square back to the start in 7 s through four waypoints at 1-1.5 m, the "
        "segment times allocated for least snap ("
        + ", ".join(f"{x:.2f}" for x in ms["durations_s"])
        + f" s), peak horizontal acceleration {ms['peak_accel_m_s2']:.2f} m/s^2, peak speed "
        f"{ms['peak_speed_m_s']:.2f} m/s; motor lags and integral action on.",
        "",
        "| law | RMS error (m), no noise | max error (m) | peak tilt (deg) | RMS error, noise and disturbances "
        f"({m['seeds']} seeds) | diverged |",
        "|---|---|---|---|---|---|",
    ]
    for law, r in ms["laws"].items():
        s1, s2 = r["noiseless"], r["noisy"]
        lines.append(
            f"| {TITLES[law]} | {s1['rms_tracking_error_m']:.3f} | {s1['max_tracking_error_m']:.3f} | "
            f"{s1['peak_tilt_deg']:.1f} | {fmt_range(s2['rms_tracking_error_m'], 3)} | {s2['diverged']} |"
        )
    i = m["integral"]
    lines += [
        "",
        "![min-snap position](nl_min_snap_position.png)",
        "",
        "### Integral action",
        "",
        "The built-in `hover` (motor lags, the paper's noise and disturbances) holds below its set-point: the "
        "thrust shortfall of the motor-lag section. With `[controller] integral = true` (gain `pos_ki` from "
        "T_i = 4 T_d, anti-windup on the allocation's saturation), the norm of the mean position error over the "
        f"last 5 s, {m['seeds']} seeds, median [5 %, 95 %]: without {fmt_range(i['off'], 3)} m, with "
        f"{fmt_range(i['on'], 3)} m.",
        "",
    ]
    return lines
