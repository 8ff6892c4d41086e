"""Reproduce the paper's section IV-C and V results: the K_c table, Fig. 3 with the three controllers, and
Figs. 4-6, plus what the paper's idealised simulation leaves out (motor lags), and a take-off and landing.
Writes the figures, ``metrics.json`` and ``report.md`` into one folder."""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from . import design, m2_comparison, nonlinear_comparison, plots, wind_comparison
from .laws import PAPER_LAWS, TITLES
from .params import load_vehicle
from .results import atomic_write, json_safe, versions
from .simulate import simulate

LAW_NAMES = TITLES


def _max_deviation(a, b) -> float:
    return float(np.max(np.linalg.norm(a.position() - b.position(), axis=1)))


def _fmt(v, nd=3):
    if isinstance(v, float) and math.isnan(v):
        return "n/a"
    return f"{v:.{nd}f}"


class Sections:
    """Says what a long piece of work is doing: ``with sections("Fig. 3"):`` logs ``[ 2/11] Fig. 3 ...`` as the
    section starts and ``[ 2/11] Fig. 3: done in 1.9 s`` as it ends (nothing when it raises: the error says it)."""

    def __init__(self, total: int, log: Callable[[str], object]):
        self.total, self.log, self.done = total, log, 0

    @contextmanager
    def __call__(self, title: str) -> Iterator[None]:
        self.done += 1
        tag = f"[{self.done:>{len(str(self.total))}}/{self.total}]"
        self.log(f"{tag} {title} ...")
        t0 = time.perf_counter()
        yield
        self.log(f"{tag} {title}: done in {time.perf_counter() - t0:.1f} s")


#: The sections :func:`run` reports: its own six and the nonlinear laws' parts.
SECTIONS = 6 + nonlinear_comparison.PARTS


def run(
    out_dir,
    vehicle="stevens2012",
    seed: int = 2012,
    log: Callable[[str], object] = print,
    m2_seeds: int = 100,
    roa_runs: int = 10_000,
    progress: bool = False,
) -> dict:
    """Run everything, write figures, ``metrics.json`` and ``report.md`` into ``out_dir``; returns the metrics.
    ``m2_seeds``: noisy runs per mode in each M1-M2 comparison (:mod:`omnicopter.m2_comparison`), each wind case
    (:mod:`omnicopter.wind_comparison`) and per law in the nonlinear laws' comparisons
    (:mod:`omnicopter.nonlinear_comparison`); ``roa_runs``: upsets per law in the region-of-attraction study.
    ``log(line)`` is called as each of the :data:`SECTIONS` sections starts and as it ends (with its time);
    ``progress``: a bar on standard error, when it is a terminal, over the region of attraction's upsets and any
    run or batch that takes more than a second."""
    t0 = time.perf_counter()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    section = Sections(SECTIONS, log)
    v = load_vehicle(vehicle)

    with section("LQR gain table K_c (section IV-C)"):
        lqr = design.paper_lqr(v)
        K = np.round(lqr.K, 4) + 0.0
        kc_match = bool(np.array_equal(K, design.PAPER_KC))

    with section("Fig. 3: point to point, PD, Lyapunov and LQR"):
        fig3 = {law: simulate(v, "point-to-point", law, seed=seed, progress=progress) for law in PAPER_LAWS}
        dev = {
            f"{a}-{b}": _max_deviation(fig3[a], fig3[b])
            for a, b in (("pd", "lyapunov"), ("pd", "lqr"), ("lyapunov", "lqr"))
        }
        plots.save(
            plots.position(
                {LAW_NAMES[k]: r for k, r in fig3.items()},
                "Fig. 3: point-to-point (0,0,0) -> (0.5,0.5,-0.8) m, noise and disturbances",
            ),
            out / "fig3_point_to_point.png",
        )
        plots.save(
            plots.attitude({LAW_NAMES[k]: r for k, r in fig3.items()}, "Fig. 3 run: attitude of the three controllers"),
            out / "fig3_attitude.png",
        )

    with section("Figs. 4-6: trajectory tracking"):
        traj = simulate(v, "trajectory", "pd", seed=seed, progress=progress)
        plots.save(plots.position(traj, "Fig. 4: PD trajectory tracking, position"), out / "fig4_position.png")
        plots.save(plots.attitude(traj, "Fig. 4: PD trajectory tracking, attitude"), out / "fig4_attitude.png")
        plots.save(plots.controls(traj, "Fig. 5: PD trajectory tracking, control inputs"), out / "fig5_controls.png")
        plots.save(plots.path3d(traj, "Fig. 6: PD 3D trajectory tracking with noise"), out / "fig6_path3d.png")
        traj_laws = {
            law: (traj if law == "pd" else simulate(v, "trajectory", law, seed=seed, progress=progress))
            for law in PAPER_LAWS
        }

    with section("beyond the paper: motor lags, take-off and landing"):
        lagged = {
            law: simulate(v, "point-to-point", law, seed=seed, actuators="lag", progress=progress) for law in PAPER_LAWS
        }
        plots.save(
            plots.position(
                {"ideal actuators (paper)": fig3["pd"], "motor lags (50 ms)": lagged["pd"]},
                "Point-to-point, PD: the paper's ideal actuators vs motor lags",
            ),
            out / "extra_motor_lag.png",
        )
        landing = simulate(v, "takeoff-land", "pd", seed=seed, progress=progress)
        plots.save(
            plots.position(landing, "Take-off, hold, landing (PD, motor lags, noise)"), out / "extra_takeoff_land.png"
        )
    with section(f"M2: the fans tilting, against M1 ({m2_seeds} noisy runs a case and mode)"):
        m2 = m2_comparison.run(out, v, seed=seed, seeds=m2_seeds, progress=progress)
    with section("wind: M1 and M2 in the same wind and turbulence"):
        wind = wind_comparison.run(out, v, seed=seed, seeds=m2_seeds, progress=progress)
    nonlinear = nonlinear_comparison.run(
        out, v, seed=seed, seeds=m2_seeds, roa_runs=roa_runs, progress=progress, section=section
    )

    metrics = {
        "kc": {
            "computed": lqr.K.tolist(),
            "paper": design.PAPER_KC.tolist(),
            "match_4_decimals": kc_match,
            "closed_loop_poles": [[p.real, p.imag] for p in lqr.poles],
        },
        "point_to_point": {law: r.metrics for law, r in fig3.items()},
        "point_to_point_max_deviation_between_laws_m": dev,
        "trajectory": {law: r.metrics for law, r in traj_laws.items()},
        "point_to_point_motor_lag": {law: r.metrics for law, r in lagged.items()},
        "takeoff_land": landing.metrics,
        "motor_lag_vertical_offset_m": float(
            np.mean(lagged["pd"].data["z"][-200:] - lagged["pd"].data["z_ref"][-200:])
        ),
        "motor_lag_thrust_shortfall_n": float(
            v.mass_kg
            * lagged["pd"].metadata["gains"]["pos_kp"][2]
            * np.mean(lagged["pd"].data["z"][-200:] - lagged["pd"].data["z_ref"][-200:])
        ),
        "printed_altitude_law_poles": [
            [complex(p).real, complex(p).imag]
            for p in np.roots([1.0, -design.DEFAULT_POS_KD[2], -design.DEFAULT_POS_KP[2]])
        ],
        "takeoff_land_final_state": {
            "z_m": float(landing.data["z"][-1]),
            "vz_m_s": float(landing.data["vz"][-1]),
            "rotor_speed_max_rad_s": float(max(landing.data[f"omega{i}"][-1] for i in range(1, 6))),
        },
        "m2": m2,
        "wind": wind,
        "nonlinear": nonlinear,
        "seed": seed,
        "vehicle": v.name,
        "versions": versions(),
    }
    metrics["wall_time_s"] = time.perf_counter() - t0
    text = json.dumps(json_safe(metrics), indent=2, sort_keys=True, allow_nan=False) + "\n"
    atomic_write(out / "metrics.json", lambda tmp: tmp.write_text(text))
    report = _report(metrics, v)
    atomic_write(out / "report.md", lambda tmp: tmp.write_text(report))
    return metrics


def _metric_rows(runs: dict, keys) -> list[str]:
    head = "| controller | " + " | ".join(k for k, _ in keys) + " |"
    rows = [head, "|" + "---|" * (len(keys) + 1)]
    for law, m in runs.items():
        rows.append(
            f"| {LAW_NAMES.get(law, law)} | " + " | ".join(_fmt(m.get(k, float("nan")), nd) for k, nd in keys) + " |"
        )
    return rows


def _report(m: dict, v) -> str:
    kc = np.array(m["kc"]["computed"])
    p2p, traj, lag = m["point_to_point"], m["trajectory"], m["point_to_point_motor_lag"]
    dev = m["point_to_point_max_deviation_between_laws_m"]
    step_keys = [
        ("final_error_m", 3),
        ("rms_tracking_error_m", 3),
        ("settling_time_s", 2),
        ("overshoot_percent", 1),
        ("peak_roll_deg", 2),
        ("peak_pitch_deg", 2),
        ("rms_U2_n", 3),
        ("rms_U4_nm", 3),
        ("saturation_time_s", 2),
    ]
    track_keys = [
        ("rms_tracking_error_m", 3),
        ("max_tracking_error_m", 3),
        ("final_error_m", 3),
        ("peak_roll_deg", 2),
        ("peak_pitch_deg", 2),
        ("rms_U3_n", 3),
        ("saturation_time_s", 2),
    ]
    lines = [
        "# Reproduction of DETC2012-70486 (Long, Lyttle, Cappelleri)",
        "",
        f"Vehicle `{v.name}` (mass {v.mass_kg:.5f} kg, inertia {list(v.inertia_kg_m2)} kg m^2, "
        f"l = {v.arm_length_m} m), "
        f"seed {m['seed']}, omnicopter {m['versions']['omnicopter']}. Generated by `omnicopter reproduce` in "
        f"{m['wall_time_s']:.1f} s.",
        "",
        "## LQR gain table K_c (section IV-C)",
        "",
        "Q = diag(1, 0.001, 1, 0.001, 1, 0.001), R = 0.01 I on the attitude model (6).",
        "",
        "| row | computed | paper |",
        "|---|---|---|",
    ]
    for i in range(3):
        lines.append(
            f"| {i + 1} | "
            + ", ".join(f"{x:.4f}" for x in kc[i])
            + " | "
            + ", ".join(f"{x:g}" for x in m["kc"]["paper"][i])
            + " |"
        )
    lines += [
        "",
        f"Agreement to 4 decimals: **{'yes' if m['kc']['match_4_decimals'] else 'NO'}**. Closed-loop "
        "poles: " + ", ".join(f"{re:.3f}{im:+.3f}j" for re, im in m["kc"]["closed_loop_poles"]) + ".",
        "",
        "## Fig. 3: point-to-point with noise and disturbances",
        "",
        "![Fig. 3](fig3_point_to_point.png)",
        "",
        "From (0, 0, 0) to (0.5, 0.5, -0.8) m (NED), the paper's noise (variance 0.01 on position and velocity, "
        "0.0001 on attitude and rates, per sample at the loop rates) and disturbances d1, d2; the three "
        "controllers use the equivalent gains of the paper's LQR design and see the same noise "
        "(same seed). Ideal actuators, as in the paper's simulation.",
        "",
    ]
    lines += _metric_rows(p2p, step_keys)
    lines += [
        "",
        "Largest distance between the controllers' positions over the run: "
        + ", ".join(f"{k}: {1000 * x:.1f} mm" for k, x in dev.items())
        + ".",
        "",
        f'*Paper:* "the position responses of the closed loop system using the controllers designed in three '
        f'different ways are almost identical." *Here:* they differ by at most {1000 * max(dev.values()):.1f} mm '
        f"on a 1.07 m move. PD and Lyapunov coincide to float rounding (with k7..k12 = b KP, b KD the laws are "
        f"the same arithmetic); LQR differs by using Euler-angle rates instead of body rates.",
        "",
        "![Fig. 3 attitude](fig3_attitude.png)",
        "",
        "## Figs. 4-6: trajectory tracking with noise (PD)",
        "",
        "A climbing circle (radius 1 m, 12 s a turn, 0.05 m/s climb) blended in from hover, reference "
        "velocity and acceleration fed forward, measurement noise on, no disturbances.",
        "",
        "![Fig. 4 position](fig4_position.png)",
        "",
        "![Fig. 4 attitude](fig4_attitude.png)",
        "",
        "![Fig. 5](fig5_controls.png)",
        "",
        "![Fig. 6](fig6_path3d.png)",
        "",
    ]
    lines += _metric_rows(traj, track_keys)
    lines += [
        "",
        f'*Paper:* "These results prove the effectiveness of the proposed PD controller." *Here:* RMS '
        f"tracking error {100 * traj['pd']['rms_tracking_error_m']:.1f} cm with noise of 10 cm standard deviation "
        f"on every position sample.",
        "",
        "## Beyond the paper: motor lags",
        "",
        "The same point-to-point run with first-order motor lags (50 ms) instead of ideal actuators:",
        "",
    ]
    lines += _metric_rows(lag, step_keys)
    lines += [
        "",
        "![motor lag](extra_motor_lag.png)",
        "",
        "The vehicle now ends "
        f"{100 * lag['pd']['final_error_m']:.0f} cm from the target and holds "
        f"{100 * m['motor_lag_vertical_offset_m']:.0f} cm below it on average over the last 2 s. "
        "The cause is the paper's yaw gain (10 N m/rad) acting on attitude "
        f"noise (0.01 rad): U4 swings by {lag['pd']['rms_U4_nm']:.2f} N m rms, a third of the central rotors' yaw "
        "authority, so their commanded speeds swing widely; a motor that lags averages its speed, and thrust, "
        "which goes as speed squared, falls short of the commanded mean (Jensen's inequality), by "
        f"{m['motor_lag_thrust_shortfall_n']:.2f} N here (m kp_z times the offset). A PD law has no integral "
        "action to remove that offset. The paper's simulation, driven by U directly, cannot show it.",
        "",
        "## Take-off and landing (section VI-B)",
        "",
        "![take-off and landing](extra_takeoff_land.png)",
        "",
        f"From rest on the ground with the motors stopped: climb to 1 m, hold, land, stop the motors. Final "
        f"state: z = {1000 * m['takeoff_land_final_state']['z_m']:.2f} mm (the gear's static deflection is "
        f"{1000 * v.weight_n / v.gear_stiffness_n_m:.2f} mm), vertical speed "
        f"{m['takeoff_land_final_state']['vz_m_s']:.2e} m/s, rotors at "
        f"{m['takeoff_land_final_state']['rotor_speed_max_rad_s']:.2f} rad/s.",
        "",
        *m2_comparison.report_lines(m["m2"]),
        *wind_comparison.report_lines(m["wind"]),
        *nonlinear_comparison.report_lines(m["nonlinear"]),
        "## Errata applied",
        "",
        "The printed altitude laws (8) and (12) do not stabilise the vehicle in NED: with the altitude gains used "
        "here the printed PD law (8) puts the closed-loop poles at "
        + ", ".join(f"{re:.2f}{im:+.2f}j" for re, im in m["printed_altitude_law_poles"])
        + " (one in the right half-plane), and the printed Lyapunov law (12) turns the damping negative. "
        "See docs/errata.md (E3, E4) for the derivations and the laws used.",
        "",
    ]
    return "\n".join(lines)
