"""M1 against M2, the paper's future work: the same moves flown with fixed fans (the vehicle tilts to move) and
with tilting fans (it stays level), for the reproduce report's section "M2: the paper's future work".

Each comparison is one noiseless run per mode (the targets of docs/controllers.md "M2") and, for the noisy
numbers, statistics over ``seeds`` runs per mode in one batch (median and 5-95 % range): one seed's draw is
not evidence. Every number is measured by the C core; nothing here computes the physics.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from . import controllers, plots
from .batch import simulate_batch
from .simulate import simulate

#: The comparisons: scenario and what it shows.
CASES = {
    "level-translation": "min-jerk 0.5 m north + 0.5 m east at constant height, motor lags",
    "disturbance-rejection": "hover under 0.6 N peak lateral force (60 x the paper's d1), motor lags",
    "point-to-point": "the paper's Fig. 3 step (0,0,0) -> (0.5,0.5,-0.8) m, ideal actuators",
}
MODES = ("m1", "m2")
#: Statistics of the batches: metric -> how the report rounds it.
BATCH_METRICS = ("peak_tilt_deg", "rms_tracking_error_m", "settling_time_s", "mean_power_w")


def peak_tilt(metrics: dict) -> float | np.ndarray:
    return np.maximum(metrics["peak_roll_deg"], metrics["peak_pitch_deg"])


def stats(x) -> dict:
    x = np.asarray(x, dtype=float)
    finite = x[np.isfinite(x)]
    if finite.size == 0:
        return {"median": float("nan"), "p5": float("nan"), "p95": float("nan"), "finite": 0}
    p5, p50, p95 = np.percentile(finite, [5, 50, 95])
    return {"median": float(p50), "p5": float(p5), "p95": float(p95), "finite": int(finite.size)}


def fly_cases(vehicle, cases, seed: int, seeds: int, batch_metrics, progress: bool = False) -> tuple[dict, dict]:
    """Each case in both modes: one run without measurement noise (its metrics and peak tilt) and a batch of
    ``seeds`` noisy runs (median and 5-95 % of ``batch_metrics``, diverged runs). Returns (rows by case and mode,
    the noiseless results by (case, mode)). ``progress``: a bar on a terminal for any run or batch over a second."""
    rows: dict = {}
    traces = {}
    for case in cases:
        row: dict = {}
        for mode in MODES:
            r = simulate(vehicle, case, mode=mode, seed=seed, noise=False, progress=progress)
            traces[(case, mode)] = r
            single = dict(r.metrics)
            single["peak_tilt_deg"] = float(peak_tilt(r.metrics))
            b = simulate_batch(vehicle, case, n=seeds, seed=seed, mode=mode, progress=progress)
            noisy: dict[str, Any] = {
                name: stats(peak_tilt(b.metrics) if name == "peak_tilt_deg" else b.metrics[name])
                for name in batch_metrics
            }
            noisy["diverged"] = int(b.metrics["diverged"].sum())
            row[mode] = {"noiseless": single, "noisy": noisy}
        rows[case] = row
    return rows, traces


def run(out: Path, vehicle="stevens2012", seed: int = 2012, seeds: int = 100, progress: bool = False) -> dict:
    """Fly every case in both modes, write the figures into ``out``; returns the numbers for the report
    (``progress``: as :func:`fly_cases`)."""
    out = Path(out)
    result: dict = {"seeds": seeds, "cases": {}}
    fc = controllers.FlightController.create(vehicle, mode="m2")
    capacity = controllers.lateral_capacity(fc)
    result["lateral_capacity_m_s2"] = {
        "min": float(capacity.min()),
        "max": float(capacity.max()),
        "used": fc.lateral_accel_max_m_s2,
    }
    result["cases"], traces = fly_cases(vehicle, CASES, seed, seeds, BATCH_METRICS, progress)
    _figures(traces, out)
    return result


def _figures(traces: dict, out: Path) -> None:
    lt = {f"{m.upper()}": traces[("level-translation", m)] for m in MODES}
    plots.save(
        plots.position(lt, "Level translation: M1 (tilting) vs M2 (fans tilting)"), out / "m2_translation_position.png"
    )
    plots.save(plots.attitude(lt, "Level translation: attitude, M1 vs M2"), out / "m2_translation_attitude.png")
    plots.save(
        plots.actuators(traces[("level-translation", "m2")], "Level translation in M2: fans and rotors"),
        out / "m2_translation_actuators.png",
    )
    dr = {f"{m.upper()}": traces[("disturbance-rejection", m)] for m in MODES}
    plots.save(plots.attitude(dr, "Lateral disturbance: attitude, M1 vs M2"), out / "m2_disturbance_attitude.png")
    plots.save(plots.power(lt, "Level translation: electrical power"), out / "m2_translation_power.png")


def report_lines(m: dict) -> list[str]:
    """The report's Markdown section."""
    cap = m["lateral_capacity_m_s2"]
    lines = [
        "## M2: the paper's future work",
        "",
        '"The Omnicopter design allows for agile movements in any planar direction with fixed (zero) yaw, pitch '
        'and roll angles" (section II): mode M2, variable fan angles and speeds. The fans tilt (30-150 deg, '
        "600 deg/s servos with a 50 ms lag) and push sideways while the attitude loop holds the vehicle level; "
        "beyond the fans' share the vehicle tilts for the rest (docs/controllers.md, \"M2\"). M1 is the paper's "
        "fixed-fan flight. Same vehicle, same attitude gains, position loops of the same bandwidth.",
        "",
        f"Lateral acceleration the fans can hold at zero attitude (computed from the vehicle file by the C "
        f"allocation): {cap['min']:.2f} to {cap['max']:.2f} m/s^2 depending on the direction; the position loop "
        f"gives them {cap['used']:.2f} m/s^2 (80 % of the least) and tilts beyond.",
        "",
        "Noiseless runs (one per mode):",
        "",
        "| case | mode | peak tilt (deg) | RMS position error (m) | final error (m) | settling (s) | mean power (W) |",
        "|---|---|---|---|---|---|---|",
    ]
    for case, row in m["cases"].items():
        for mode in MODES:
            s = row[mode]["noiseless"]
            lines.append(
                f"| {case} | {mode.upper()} | {s['peak_tilt_deg']:.3f} | {s['rms_tracking_error_m']:.4f} | "
                f"{s['final_error_m']:.4f} | {fmt_num(s['settling_time_s'], 2)} | {s['mean_power_w']:.1f} |"
            )
    lines += [
        "",
        f"With the paper's noise, {m['seeds']} seeds per mode (one batch each): median [5 %, 95 %].",
        "",
        "| case | mode | peak tilt (deg) | RMS position error (m) | settling (s) | mean power (W) | diverged |",
        "|---|---|---|---|---|---|---|",
    ]
    for case, row in m["cases"].items():
        for mode in MODES:
            s = row[mode]["noisy"]
            cells = [fmt_range(s[name], nd) for name, nd in zip(BATCH_METRICS, (2, 3, 2, 1), strict=True)]
            lines.append(f"| {case} | {mode.upper()} | " + " | ".join(cells) + f" | {s['diverged']} |")
    lines += [
        "",
        "Settling: the first time after which the vehicle stays within max(5 % of the move, 1 cm) of the "
        "target; with the paper's 10 cm position noise many runs never settle by that rule (nan: none of the "
        "runs did). Power: battery terminal voltage times current, averaged over the run.",
        "",
        "![M2 translation](m2_translation_position.png)",
        "",
        "![M2 translation attitude](m2_translation_attitude.png)",
        "",
        "![M2 actuators](m2_translation_actuators.png)",
        "",
        "![M2 disturbance](m2_disturbance_attitude.png)",
        "",
        "![M2 power](m2_translation_power.png)",
        "",
    ]
    return lines


def fmt_num(x, nd) -> str:
    return "nan" if x is None or not np.isfinite(x) else f"{x:.{nd}f}"


def fmt_range(s: dict, nd: int) -> str:
    if not s["finite"]:
        return "nan"
    return f"{s['median']:.{nd}f} [{s['p5']:.{nd}f}, {s['p95']:.{nd}f}]"
