"""Sweeps: a grid or random design over scenario and vehicle parameters, each point a Monte Carlo of M runs
(:func:`omnicopter.batch.simulate_batch`, locally or on Dask), summarised in one table with a row per point.

A sweep file (TOML)::

    scenario = "disturbance-rejection"   # built-in name, or a file ("base.toml", "../x/base.toml": beside this file)
    vehicle = "stevens2012"
    runs = 100                           # Monte Carlo runs per point
    seed = 1                             # master seed: the same noise seeds at every point (common random numbers)
    design = "grid"                      # or "random", with points = N
    metric = "rms_tracking_error_m"      # the plot's metric (its median)
    plot = ["scenario.controller.mode", "vehicle.mass_kg"]

    [[parameter]]
    name = "scenario.controller.mode"    # scenario.SECTION.FIELD or vehicle.ATTRIBUTE
    values = ["m1", "m2"]                # grid: the values; random: range = [lo, hi] (uniform)

Every value goes through the same validation as the files (a bad one names the sweep file and the parameter), and
every point is validated before the first run. ``scenario`` and ``vehicle`` follow the loaders' rule (a ``/`` or a
``.toml`` suffix: a file, else a built-in name); a relative file path is read relative to the sweep file's folder.
A parameter may be swept once.
"""

from __future__ import annotations

import itertools
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ._schema import Field, echo, is_path, key_text, load_toml, validate
from .errors import InputFileError
from .params import Vehicle, load_vehicle
from .scenario import Scenario, load_scenario
from .simulate import METRIC_NAMES

SWEEP_SCHEMA: dict[str, dict[str, Field]] = {
    "": {
        "scenario": Field("str", doc="built-in scenario name or file"),
        "vehicle": Field("str", doc="built-in vehicle name or file", default="stevens2012"),
        "runs": Field("int", "", "Monte Carlo runs per point", min=1, max=10**7),
        "seed": Field("int", "", "master seed (the same noise seeds at every point)", min=0, max=2**63 - 1, default=0),
        "design": Field(
            "str",
            "",
            "grid: every combination; random: points drawn uniformly",
            choices=("grid", "random"),
            default="grid",
        ),
        "points": Field("int", "", "random design: how many points", min=1, max=10**6, default=10),
        "metric": Field(
            "str", "", "the metric plotted (its median)", choices=METRIC_NAMES, default="rms_tracking_error_m"
        ),
        "plot": Field("str[2]", "", "the two parameters the plot spans", default=None),
    },
}
#: The most points a design may have (the random design's ``points`` has the same bound).
MAX_POINTS = 10**6
#: Statistics of each metric per point (over the runs that did not diverge, finite values).
STATS = ("median", "p5", "p95", "mean")


@dataclass(frozen=True)
class Parameter:
    """One swept quantity: ``name`` (``scenario.SECTION.FIELD`` or ``vehicle.ATTRIBUTE``), its grid ``values`` or
    its random ``range``."""

    name: str
    values: tuple = ()
    range: tuple[float, float] | None = None


@dataclass(frozen=True)
class Sweep:
    scenario: Scenario
    vehicle: Vehicle
    runs: int
    seed: int
    design: str
    points: int
    metric: str
    plot: tuple[str, str] | None
    parameters: tuple[Parameter, ...]
    source_file: str = ""

    def design_points(self) -> list[dict[str, Any]]:
        """The points: ``{parameter name: value}`` each, in a fixed order (the same file gives the same points)."""
        if self.design == "grid":
            names = [p.name for p in self.parameters]
            return [
                dict(zip(names, combo, strict=True))
                for combo in itertools.product(*(p.values for p in self.parameters))
            ]
        rng = np.random.default_rng(np.random.SeedSequence([self.seed, 2]))
        return [
            {
                p.name: float(rng.uniform(*p.range)) if p.range else p.values[int(rng.integers(len(p.values)))]
                for p in self.parameters
            }
            for _ in range(self.points)
        ]

    def apply(self, point: dict[str, Any]) -> tuple[Vehicle, Scenario]:
        """The vehicle and scenario of one point (validated as files are)."""
        v, sc = self.vehicle, self.scenario
        for name, value in point.items():
            kind, _, rest = name.partition(".")
            try:
                if kind == "vehicle":
                    v = v.replace(**{rest: _plain(value)})
                else:
                    section, _, field = rest.partition(".")
                    sc = sc.replace(**{section: {field: _plain(value)}})
            except InputFileError as exc:
                raise InputFileError(
                    self.source_file, f"parameter {name}", f"value {echo(value)}: {exc.problem}", exc.allowed
                ) from None
        return v, sc


def _plain(value):
    return list(value) if isinstance(value, tuple) else value


def _beside(value: str, sweep_file: Path) -> str:
    """A scenario or vehicle of a sweep file: a built-in name as it is, a relative path from the sweep's folder."""
    if is_path(value) and not Path(value).is_absolute():
        return str(sweep_file.parent / value)
    return value


def _is_number(x) -> bool:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return False
    try:
        return math.isfinite(float(x))
    except OverflowError:  # an integer beyond any float
        return False


def load_sweep(path) -> Sweep:
    """Read and validate a sweep file, and every point of its design (before any run). Raises
    :class:`~omnicopter.errors.InputFileError` naming the field."""
    file = str(path)
    data = load_toml(Path(path), file)
    top = validate(data, SWEEP_SCHEMA, file, free_sections=("parameter",))[""]
    raw = data.get("parameter", [])
    if not isinstance(raw, list) or not raw:
        raise InputFileError(
            file,
            "parameter",
            "at least one [[parameter]] table is needed",
            "[[parameter]] with name and values (grid) or range (random)",
        )
    vehicle = load_vehicle(_beside(top["vehicle"], Path(path)))
    scenario = load_scenario(_beside(top["scenario"], Path(path)))
    params: list[Parameter] = []
    first: dict[str, int] = {}
    for i, p in enumerate(raw):
        where = f"parameter[{i}]"
        if not isinstance(p, dict) or not isinstance(p.get("name"), str):
            raise InputFileError(
                file, f"{where}.name", "missing or not a string", "scenario.SECTION.FIELD or vehicle.ATTRIBUTE"
            )
        unknown = set(p) - {"name", "values", "range"}
        if unknown:
            raise InputFileError(file, f"{where}.{key_text(sorted(unknown)[0])}", "unknown key", "name, values, range")
        name = p["name"]
        if not name.startswith(("scenario.", "vehicle.")) or (name.startswith("scenario.") and name.count(".") != 2):
            raise InputFileError(
                file,
                f"{where}.name",
                f"{echo(name)} is not a sweepable quantity",
                "scenario.SECTION.FIELD or vehicle.ATTRIBUTE",
            )
        if name in first:
            raise InputFileError(
                file,
                f"{where}.name",
                f"{echo(name)} is swept already by parameter[{first[name]}]",
                "each quantity in one [[parameter]] table",
            )
        first[name] = i
        if top["design"] == "grid":
            values = p.get("values")
            if not isinstance(values, list) or not values:
                raise InputFileError(file, f"{where}.values", "a grid needs a non-empty list of values")
            params.append(Parameter(name, tuple(tuple(x) if isinstance(x, list) else x for x in values)))
        else:
            rng_ = p.get("range")
            if "values" in p and rng_ is None:
                params.append(Parameter(name, tuple(p["values"])))
                continue
            if not (isinstance(rng_, list) and len(rng_) == 2 and all(map(_is_number, rng_)) and rng_[0] < rng_[1]):
                raise InputFileError(
                    file,
                    f"{where}.range",
                    f"expected [lo, hi] with lo < hi, got {echo(rng_)}",
                    "two numbers, or values = [...] to draw from",
                )
            params.append(Parameter(name, (), (float(rng_[0]), float(rng_[1]))))
    if top["design"] == "grid" and math.prod(len(p.values) for p in params) > MAX_POINTS:
        raise InputFileError(
            file,
            "parameter",
            f"a grid of {math.prod(len(p.values) for p in params)} points",
            f"at most {MAX_POINTS} points (the product of the values' counts)",
        )
    plot = tuple(top["plot"]) if top["plot"] else None
    names = [p.name for p in params]
    if plot and any(q not in names for q in plot):
        raise InputFileError(file, "plot", f"{echo(list(plot))} are not both swept parameters", ", ".join(names))
    sweep = Sweep(
        scenario,
        vehicle,
        top["runs"],
        top["seed"],
        top["design"],
        top["points"],
        top["metric"],
        plot,
        tuple(params),
        file,
    )
    for k, point in enumerate(sweep.design_points()):
        try:
            sweep.apply(point)  # every point before the first run: none fails half-way through the sweep
        except InputFileError as exc:
            raise InputFileError(file, exc.field, f"point {k}: {exc.problem}", exc.allowed) from None
    return sweep


def _stats(x: np.ndarray) -> dict[str, float]:
    x = x[np.isfinite(x)]
    if not x.size:
        return {s: float("nan") for s in STATS}
    p5, p50, p95 = np.percentile(x, [5, 50, 95])
    return {"median": float(p50), "p5": float(p5), "p95": float(p95), "mean": float(x.mean())}


def run_sweep(
    sweep: Sweep,
    engine: str = "local",
    address: str | None = None,
    workers: int | None = None,
    progress: bool = False,
    security=None,
) -> dict[str, np.ndarray]:
    """Every point's Monte Carlo; one table (columns: ``point``, each parameter's value, ``diverged`` and
    ``<metric>_<stat>`` for every metric and :data:`STATS`). On Dask one cluster serves every point (``address``,
    ``workers``, ``security`` as in :func:`omnicopter.batch.simulate_batch`), closed when the sweep ends."""
    from contextlib import nullcontext

    from .batch import simulate_batch

    session: Any = nullcontext(None)
    if engine == "dask":
        from .distributed import connected

        session = connected(address, None if address else workers, security)
    rows: list[dict[str, Any]] = []
    with session as client:
        for k, point in enumerate(sweep.design_points()):
            v, sc = sweep.apply(point)
            res = simulate_batch(v, sc, n=sweep.runs, seed=sweep.seed, engine=engine, client=client, progress=progress)
            row: dict[str, Any] = {"point": k}
            row.update(
                {
                    name: (json.dumps(value) if isinstance(value, (list, tuple)) else value)
                    for name, value in point.items()
                }
            )
            ok = ~res.metrics["diverged"]
            row["diverged"] = int((~ok).sum())
            for metric in METRIC_NAMES:
                for stat, value in _stats(res.metrics[metric][ok]).items():
                    row[f"{metric}_{stat}"] = value
            rows.append(row)
    return {key: np.array([r[key] for r in rows]) for key in rows[0]}


def plot(sweep: Sweep, table: dict[str, np.ndarray]):
    """The median of the sweep's metric over its two plot parameters (categories for non-numeric values)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.5, 5))
    ax = fig.subplots()
    a, b = sweep.plot or (sweep.parameters[0].name, sweep.parameters[-1].name)
    axes: list[tuple[np.ndarray, list | None]] = []
    for name in (a, b):
        col = table[name]
        if np.issubdtype(col.dtype, np.number):
            axes.append((col.astype(float), None))
        else:
            cats = sorted(set(col.tolist()))
            axes.append((np.array([cats.index(x) for x in col], dtype=float), cats))
    sc = ax.scatter(axes[0][0], axes[1][0], c=table[f"{sweep.metric}_median"], s=120, cmap="viridis")
    for ax_set, (_, labels) in ((ax.set_xticks, axes[0]), (ax.set_yticks, axes[1])):
        if labels:
            ax_set(range(len(labels)), labels)
    ax.set_xlabel(a)
    ax.set_ylabel(b)
    fig.colorbar(sc, ax=ax, label=f"{sweep.metric} (median over {sweep.runs} runs)")
    ax.grid(alpha=0.3)
    fig.suptitle(f"Sweep of {sweep.scenario.name}: {len(table['point'])} points")
    fig.tight_layout()
    return fig


__all__ = ["Sweep", "Parameter", "load_sweep", "run_sweep", "plot", "SWEEP_SCHEMA", "STATS"]
