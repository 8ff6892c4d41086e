"""M1 and M2 in the same wind, for the reproduce report's section "Wind": hover in steady wind with Dryden
turbulence (``hover-wind``) and a side gust hitting a level translation (``gust-translation``).

Per case and mode: one run without measurement noise (the wind's turbulence is still the seed's draw) and a
batch of ``seeds`` runs with the paper's noise, each with its own turbulence (median and 5-95 % range). Every
number is measured by the C core.
"""

from __future__ import annotations

from pathlib import Path

from . import plots
from .m2_comparison import MODES, fly_cases, fmt_num, fmt_range

CASES = {
    "hover-wind": "hover at 1 m in 3 m/s steady wind, Dryden turbulence of the low-altitude model (W20 = 4 m/s)",
    "gust-translation": "min-jerk 0.5 m N + 0.5 m E, a 3 m/s side gust (1-cosine, 1.5 s) at t = 2 s",
}
BATCH_METRICS = ("peak_tilt_deg", "rms_tracking_error_m", "max_tracking_error_m")


def run(out: Path, vehicle="stevens2012", seed: int = 2012, seeds: int = 100, progress: bool = False) -> dict:
    """Fly both cases in both modes, write the figures into ``out``; returns the numbers for the report
    (``progress``: a bar on a terminal for any run or batch over a second)."""
    out = Path(out)
    result: dict = {"seeds": seeds}
    result["cases"], traces = fly_cases(vehicle, CASES, seed, seeds, BATCH_METRICS, progress)
    gust = {m.upper(): traces[("gust-translation", m)] for m in MODES}
    plots.save(plots.position(gust, "Side gust during a translation: M1 vs M2"), out / "wind_gust_position.png")
    plots.save(plots.attitude(gust, "Side gust during a translation: attitude"), out / "wind_gust_attitude.png")
    hover = {m.upper(): traces[("hover-wind", m)] for m in MODES}
    plots.save(plots.wind(hover, "Hover in turbulence: the wind and the drag, M1 vs M2"), out / "wind_hover.png")
    plots.save(plots.position(hover, "Hover in turbulence: position, M1 vs M2"), out / "wind_hover_position.png")
    return result


def report_lines(m: dict) -> list[str]:
    """The report's Markdown section."""
    lines = [
        "## Wind: M1 and M2 in the same wind",
        "",
        "The paper's only disturbance is two sines per axis. Here the wind acts through the vehicle file's drag "
        "(body drag quadratic in airspeed, each rotor's H-force linear in the airspeed in its disc) and the "
        'MIL-F-8785C Dryden turbulence (docs/model.md, "Wind and drag"): '
        + "; ".join(f"`{k}`: {v}" for k, v in CASES.items())
        + ". Both modes fly the paper's PD loops without integral action, so steady wind leaves a downwind offset.",
        "",
        "Without measurement noise (one run per mode; the turbulence is the seed's):",
        "",
        "| case | mode | peak tilt (deg) | RMS position error (m) | max error (m) | final error (m) |",
        "|---|---|---|---|---|---|",
    ]
    for case, row in m["cases"].items():
        for mode in MODES:
            s = row[mode]["noiseless"]
            lines.append(
                f"| {case} | {mode.upper()} | {s['peak_tilt_deg']:.2f} | {s['rms_tracking_error_m']:.3f} | "
                f"{s['max_tracking_error_m']:.3f} | {fmt_num(s['final_error_m'], 3)} |"
            )
    lines += [
        "",
        f"With the paper's noise, {m['seeds']} seeds per mode, each with its own turbulence: median [5 %, 95 %].",
        "",
        "| case | mode | peak tilt (deg) | RMS position error (m) | max error (m) | diverged |",
        "|---|---|---|---|---|---|",
    ]
    for case, row in m["cases"].items():
        for mode in MODES:
            s = row[mode]["noisy"]
            cells = [fmt_range(s[name], nd) for name, nd in zip(BATCH_METRICS, (2, 3, 3), strict=True)]
            lines.append(f"| {case} | {mode.upper()} | " + " | ".join(cells) + f" | {s['diverged']} |")
    lines += [
        "",
        "![gust position](wind_gust_position.png)",
        "",
        "![gust attitude](wind_gust_attitude.png)",
        "",
        "![hover wind](wind_hover.png)",
        "",
        "![hover position](wind_hover_position.png)",
        "",
    ]
    return lines
