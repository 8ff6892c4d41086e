"""The ``omnicopter`` command line. Every command has ``--help``; bad input exits with status 2 and one line
on standard error naming the file, the field and what is allowed; a run stopped by a failure check exits 3
(its files written, one line saying which check, when and at what value)."""

from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path

import numpy as np

from .errors import OmnicopterError

EXIT_USAGE = 2
#: A run that a failure check stopped (docs/model.md "Failures"): its files are written, the exit code says so.
EXIT_FAILED = 3
#: Ctrl-C, as shells report SIGINT.
EXIT_INTERRUPTED = 130


class Terminated(KeyboardInterrupt):
    """SIGTERM or SIGHUP, raised where Python is running as Ctrl-C's KeyboardInterrupt is, so that every clean-up
    Ctrl-C gets (a C batch's stop flag, an output folder's temporary sibling) happens for them too."""

    def __init__(self, signum: int):
        self.signum = signum
        super().__init__(signal.Signals(signum).name)


def _raise_terminated(signum, frame):
    raise Terminated(signum)


#: The signals that end a command as Ctrl-C does (exit 128 + the signal's number).
ENDING_SIGNALS = (signal.SIGTERM, signal.SIGHUP)


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line: the message and where to look."""

    def error(self, message):  # noqa: D401 - argparse's interface
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _show_name(args, kind: str, builtins: list[str]) -> str:
    """The name given to ``show``, or a one-line error listing the built-ins."""
    if not args.name:
        raise OmnicopterError(f"omnicopter {args.command} show: give a {kind} name (built-ins: {', '.join(builtins)})")
    return args.name


def _cmd_scenarios(args) -> int:
    from .scenario import builtin_scenario_text, builtin_scenarios, load_scenario

    if args.action == "show":
        name = _show_name(args, "scenario", builtin_scenarios())
        sys.stdout.write(load_scenario(name).annotated_toml() if args.full else builtin_scenario_text(name))
        return 0
    _print_table([(name, load_scenario(name).description) for name in builtin_scenarios()])
    return 0


def _print_table(rows: list[tuple[str, str]]) -> None:
    """Names and descriptions in two columns, the first as wide as the longest name."""
    width = max((len(name) for name, _ in rows), default=0)
    for name, text in rows:
        print(f"{name:<{width}}  {text}")


def _cmd_vehicles(args) -> int:
    from importlib import resources

    from .errors import UnknownNameError
    from .params import builtin_vehicles, load_vehicle

    if args.action == "show":
        name = _show_name(args, "vehicle", builtin_vehicles())
        if name not in builtin_vehicles():
            raise UnknownNameError("vehicle", name, builtin_vehicles())
        sys.stdout.write(resources.files("omnicopter").joinpath("vehicles", name + ".toml").read_text())
        return 0
    _print_table([(name, load_vehicle(name).description) for name in builtin_vehicles()])
    return 0


def _out_or(out, default: Path):
    """The --out given (as typed: an empty string stays one, to be refused), or the command's default."""
    return default if out is None else out


def _say(args, text: str) -> None:
    """A line on standard output unless --quiet, flushed: a pipe or a log file gets it now, not at the end."""
    if not getattr(args, "quiet", False):
        print(text, flush=True)


def _cmd_run(args) -> int:
    from .output_folder import check_output_target, output_directory
    from .params import load_vehicle
    from .results import WARNING_EVENTS
    from .scenario import load_scenario
    from .simulate import simulate

    vehicle = load_vehicle(args.vehicle)
    scenario = load_scenario(args.scenario)
    law = args.controller or scenario.controller_law
    mode = args.mode or scenario.mode
    inputs = (args.scenario, args.vehicle)
    # refused before the flight, not after it
    out = check_output_target(_out_or(args.out, Path("results") / f"{scenario.name}-{law}-{mode}"), inputs)
    result = simulate(
        vehicle,
        scenario,
        law,
        mode=mode,
        seed=args.seed,
        noise=False if args.no_noise else None,
        disturbance=False if args.no_disturbance else None,
        actuators=args.actuators,
        progress=not args.quiet,
    )
    with output_directory(out, "run", inputs) as tmp:  # written whole, or the folder left as it was
        written = list(result.save(tmp).values())
        if _has_mcap():
            from . import mcap_log

            written.append(mcap_log.write(result, tmp / "log.mcap"))
        if not args.no_plots:
            from . import plots

            written += plots.save_all(plots.standard_set(result), tmp, args.plot_format)
    paths = [out / p.name for p in written]
    m = result.metrics
    _say(
        args,
        f"{scenario.name} with {law} ({mode}): final error {m['final_error_m']:.3f} m, RMS tracking error "
        f"{m['rms_tracking_error_m']:.3f} m, saturated {m['saturation_time_s']:.2f} s",
    )
    for e in result.metadata["events"]:  # what happened, in time order (run.json's metadata.events)
        _say(args, f"  {e['t_s']:8.2f} s  {e['event']}: {e['detail']}")
    _say(args, f"wrote {', '.join(str(p) for p in paths)}")
    for e in result.metadata["events"]:
        if e["event"] in WARNING_EVENTS:
            print(f"omnicopter run: warning: {e['event']} at t = {e['t_s']:.2f} s ({e['detail']})", file=sys.stderr)
    f = result.metadata["failure"]
    if f:
        print(
            f"omnicopter run: run failed: {f['check']} at t = {f['t_s']:.3f} s ({f['variable']} = {f['value']:.4g}: "
            f"{f['meaning']}); the files hold the flown part",
            file=sys.stderr,
        )
        return EXIT_FAILED
    return 0


def _cmd_montecarlo(args) -> int:
    import pyarrow as pa
    import pyarrow.parquet as pq

    from .batch import MAX_THREADS, simulate_batch, summarize
    from .output_folder import check_output_target, output_directory
    from .params import load_vehicle
    from .results import atomic_write, json_safe, versions
    from .scenario import load_scenario

    if args.n < 1:
        raise OmnicopterError(f"-n must be a positive number of runs, got {args.n}")
    if args.threads is not None and not 1 <= args.threads <= MAX_THREADS:
        raise OmnicopterError(f"--threads must be between 1 and {MAX_THREADS}, got {args.threads}")
    if not (np.isfinite(args.failure_error) and args.failure_error > 0):
        raise OmnicopterError(f"--failure-error must be a positive distance in m, got {args.failure_error}")
    security = _check_engine(args)
    vehicle = load_vehicle(args.vehicle)
    scenario = load_scenario(args.scenario)
    perturb = args.perturb or None  # the file's path: its errors name it
    law = args.controller or scenario.controller_law
    mode = args.mode or scenario.mode
    inputs = (args.scenario, args.vehicle, args.perturb)
    default = Path("results") / f"montecarlo-{scenario.name}-{law}-{mode}"
    out = check_output_target(_out_or(args.out, default), inputs)  # refused before the runs, not after them
    res = simulate_batch(
        vehicle,
        scenario,
        mode=mode,
        n=args.n,
        seed=args.seed,
        perturb=perturb,
        controller=law,
        threads=args.threads,
        noise=False if args.no_noise else None,
        disturbance=False if args.no_disturbance else None,
        actuators=args.actuators,
        # time series only for the envelope plot
        log_every=None if args.no_plots else 1,
        log_runs=min(args.n, ENVELOPE_RUNS),
        progress=not args.quiet,
        engine=args.engine,
        address=args.address,
        workers=args.workers,
        chunk_runs=args.chunk_runs,
        security=security,
    )
    summary = summarize(res, args.failure_error)
    summary["metadata"]["versions"] = versions()
    table = pa.table(res.table())
    text = json.dumps(json_safe(summary), indent=2, sort_keys=True, allow_nan=False) + "\n"
    with output_directory(out, "montecarlo", inputs) as d:  # written whole, or the folder left as it was
        atomic_write(d / "runs.parquet", lambda tmp: pq.write_table(table, tmp))
        atomic_write(d / "summary.json", lambda tmp: tmp.write_text(text))
        written = [d / "runs.parquet", d / "summary.json"]
        if not args.no_plots and res.log is not None:
            from . import plots

            figures = {
                "envelope": plots.envelope(res.log, f"{scenario.name}, {law}: trajectory envelope"),
                "histograms": plots.histograms(res.metrics, title=f"{scenario.name}, {law}: {res.n} runs"),
            }
            written += plots.save_all(figures, d, args.plot_format)
            from .replay import write_paths

            written.append(write_paths(res.log, d / "paths.parquet"))
    paths = [out / p.name for p in written]
    fe = summary["metrics"]["final_error_m"]
    _say(
        args,
        f"{res.n} runs of {scenario.name} with {law}: final error median {fe['p50']:.3f} m, p95 {fe['p95']:.3f} m;"
        f" {summary['failures']} failures ({summary['failure_rule']})"
        if fe
        else f"{res.n} runs: all diverged",
    )
    if summary["stopped_by"]:
        _say(
            args,
            "stopped by failure checks: "
            + ", ".join(f"{k} {v}" for k, v in summary["stopped_by"].items())
            + " (summary.json lists the first 20)",
        )
    _say(args, f"wrote {', '.join(str(p) for p in paths)}")
    if summary["failures"] == res.n:
        print(
            f"omnicopter montecarlo: every run failed ({summary['failure_rule']}); the files hold them",
            file=sys.stderr,
        )
        return EXIT_FAILED
    return 0


def _check_engine(args):
    """The engine options that only mean something together; the ``distributed.security.Security`` that the TLS
    options make (their files read now: a missing or bad one is refused before any run), or None."""
    from .batch import MAX_THREADS

    tls = {"--tls-ca-file": args.tls_ca_file, "--tls-cert": args.tls_cert, "--tls-key": args.tls_key}
    if args.engine == "local":
        for flag, value in (
            ("--address", args.address),
            ("--workers", args.workers),
            ("--chunk-runs", args.chunk_runs),
            *tls.items(),
        ):
            if value is not None:
                raise OmnicopterError(f"{flag} needs --engine dask (the local engine runs on this machine's threads)")
        return None
    for module in ("dask", "distributed"):  # before any work: a missing extra is one line, not a traceback
        _require(module, "dask", "--engine dask")
    if args.workers is not None and args.address is not None:
        raise OmnicopterError("--workers starts a local cluster; with --address the cluster is the one given")
    if args.workers is not None and not 1 <= args.workers <= MAX_THREADS:
        raise OmnicopterError(f"--workers must be between 1 and {MAX_THREADS}, got {args.workers}")
    if args.chunk_runs is not None and args.chunk_runs < 1:
        raise OmnicopterError(f"--chunk-runs must be a positive number of runs, got {args.chunk_runs}")
    given = {flag: path for flag, path in tls.items() if path is not None}
    is_tls = args.address is not None and args.address.startswith("tls://")
    if not given:
        if is_tls:
            raise OmnicopterError(
                f"--address {args.address} speaks TLS: give --tls-ca-file and --tls-cert (and --tls-key unless the "
                "certificate file holds the key), docs/montecarlo.md 'Shared machines'"
            )
        return None
    for flag in ("--tls-ca-file", "--tls-cert"):
        if flag not in given:
            raise OmnicopterError(
                f"{', '.join(given)}: mutual TLS needs {flag} too (the CA and this side's certificate)"
            )
    if args.address is not None and not is_tls:
        raise OmnicopterError(f"--tls-* options need a tls:// --address (got {args.address}), or none: a local cluster")
    for flag, path in given.items():
        try:
            with open(path, "rb") as fh:
                fh.read(1)
        except OSError as exc:
            raise OmnicopterError(f"{flag} {path}: cannot be read ({exc.strerror or exc})") from None
    from .distributed import tls_security

    return tls_security(args.tls_ca_file, args.tls_cert, args.tls_key)


def _has_mcap() -> bool:
    """Whether the [foxglove] extra (the mcap package) is installed and loads: runs then also write log.mcap."""
    return _import_error("mcap") is None


def _cmd_export(args) -> int:
    from . import mcap_log
    from .results import SimResult

    folder = Path(args.folder)
    _require("mcap", "foxglove", "MCAP output")
    path = mcap_log.write(SimResult.load(folder), folder / "log.mcap")
    _say(args, f"wrote {path}")
    return 0


def _cmd_replay(args) -> int:
    from . import replay

    if args.video:
        if args.fps < 1 or args.speed <= 0:
            raise OmnicopterError(f"--fps must be >= 1 and --speed > 0, got {args.fps} and {args.speed}")
        _require_program("ffmpeg", "--video")
        path = replay.video(args.folder, args.video, fps=args.fps, speed=args.speed)
    else:
        path = replay.write(args.folder)
    _say(args, f"wrote {path}")
    return 0


def _cmd_sweep(args) -> int:
    import pyarrow as pa
    import pyarrow.parquet as pq

    from . import sweep as sw
    from .output_folder import check_output_target, output_directory
    from .results import atomic_write

    security = _check_engine(args)
    s = sw.load_sweep(args.file)
    inputs = (args.file,)
    # refused before the points, not after them
    out = check_output_target(_out_or(args.out, sweep_folder(args.file)), inputs)
    table = sw.run_sweep(
        s, engine=args.engine, address=args.address, workers=args.workers, progress=not args.quiet, security=security
    )
    pa_table = pa.table(table)
    with output_directory(out, "sweep", inputs) as d:  # written whole, or the folder left as it was
        atomic_write(d / "sweep.parquet", lambda tmp: pq.write_table(pa_table, tmp))
        atomic_write(d / "sweep.csv", lambda tmp: _write_csv(table, tmp))
        written = [d / "sweep.parquet", d / "sweep.csv"]
        if not args.no_plots:
            from . import plots

            written += plots.save_all({"sweep": sw.plot(s, table)}, d, args.plot_format)
    paths = [out / p.name for p in written]
    medians = table[f"{s.metric}_median"]
    head = f"{len(table['point'])} points x {s.runs} runs of {s.scenario.name}: "
    if np.all(np.isnan(medians)):
        _say(args, head + f"no point has a median {s.metric} (every run diverged or the metric does not apply)")
    else:
        best = int(np.nanargmin(medians))
        values = ", ".join(f"{p.name} = {_cell_text(table[p.name][best])}" for p in s.parameters)
        _say(args, head + f"lowest median {s.metric} {medians[best]:.4g} at {values} (point {best})")
    _say(args, f"wrote {', '.join(str(p) for p in paths)}")
    return 0


def sweep_folder(file) -> Path:
    """``omnicopter sweep``'s default output folder for a sweep file: ``results/<stem>`` when the file's stem says
    sweep already (``examples/sweep.toml``: ``results/sweep``, ``mass-sweep.toml``: ``results/mass-sweep``), else
    ``results/sweep-<stem>`` (``grid.toml``: ``results/sweep-grid``)."""
    stem = Path(file).stem
    return Path("results") / (stem if "sweep" in stem.lower() else f"sweep-{stem}")


def _cell_text(x) -> str:
    """A parameter's value of a sweep's table as its file wrote it (lists are JSON text in the table)."""
    if isinstance(x, (float, np.floating)):
        return f"{float(x):g}"
    return str(x.item() if isinstance(x, np.generic) else x)


def _write_csv(table: dict, path) -> None:
    keys = list(table)
    with open(path, "w") as fh:
        fh.write(",".join(keys) + "\n")
        for i in range(len(table[keys[0]])):
            fh.write(",".join(_csv_cell(table[k][i]) for k in keys) + "\n")


def _csv_cell(x) -> str:
    text = repr(float(x)) if isinstance(x, (float, np.floating)) else str(x)
    return f'"{text}"' if "," in text else text


#: Runs whose time series are kept for the envelope plot of ``omnicopter montecarlo``.
ENVELOPE_RUNS = 200


def _cmd_gains(args) -> int:
    from . import design
    from .params import load_vehicle

    v = load_vehicle(args.vehicle)
    res = design.paper_lqr(v)
    if args.json:
        print(
            json.dumps(
                {
                    "vehicle": v.name,
                    "law": "lqr",
                    "Q": design.PAPER_Q.tolist(),
                    "R": design.PAPER_R.tolist(),
                    "K": res.K.tolist(),
                    "poles": [[p.real, p.imag] for p in res.poles],
                }
            )
        )
        return 0
    print(f"LQR on the attitude model (6) of {v.name}: Q = diag(1, 0.001, 1, 0.001, 1, 0.001), R = 0.01 I")
    print("K_c (u = -K x, x = [phi, phi', theta, theta', psi, psi']):")
    for row in np.round(np.asarray(res.K, dtype=float), 4) + 0.0:  # + 0.0: no "-0.0000"
        print("  " + " ".join(f"{x:9.4f}" for x in row))
    print("closed-loop poles: " + ", ".join(f"{p.real:.3f}{p.imag:+.3f}j" for p in res.poles))
    return 0


def _cmd_export_gains(args) -> int:
    from .export import flight_params_header
    from .params import load_vehicle
    from .results import atomic_write
    from .scenario import load_scenario

    vehicle = load_vehicle(args.vehicle)
    scenario = load_scenario(args.scenario)
    fc = scenario.flight_controller(vehicle, args.controller, mode=args.mode)
    command = f"omnicopter export-gains --vehicle {args.vehicle} --scenario {args.scenario} --controller {fc.law}" + (
        f" --mode {fc.mode}" if fc.mode != "m1" else ""
    )
    text = flight_params_header(fc, command)
    if args.out:
        out = Path(args.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(out, lambda tmp: tmp.write_text(text))
        print(f"wrote {out}")
    else:
        sys.stdout.write(text)
    return 0


def _cmd_export_params(args) -> int:
    from .params import load_vehicle
    from .qgc_params import params_file_text
    from .results import atomic_write
    from .scenario import load_scenario

    vehicle = load_vehicle(args.vehicle)
    scenario = load_scenario(args.scenario)
    fc = scenario.flight_controller(vehicle, args.controller, mode=args.mode)
    text = params_file_text(fc, command=f"omnicopter export-params --vehicle {args.vehicle} --scenario {args.scenario}")
    if args.out is None:
        sys.stdout.write(text)
        return 0
    out = Path(args.out)
    if out.exists() and not out.is_file():
        raise OmnicopterError(f"--out {args.out!r}: is not a file")
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(out, lambda tmp: tmp.write_text(text))
    _say(args, f"wrote {out}")
    return 0


def _cmd_sitl(args) -> int:
    from .output_folder import check_output_target, output_directory
    from .sitl import fly

    inputs = (args.vehicle, args.scenario)
    if args.out is not None:
        check_output_target(args.out, inputs)  # before the flight, not after it
    res = fly(
        args.vehicle,
        args.scenario,
        duration_s=args.duration,
        build_dir=args.build,
        mode=args.mode,
        imu_fault_at_s=args.imu_fault_at,
        imu_fault=args.imu_fault,
        firmware_dir=args.firmware,
    )
    summary = res.summary()
    if args.out is not None:
        with output_directory(args.out, "sitl", inputs) as tmp:
            res.save(tmp)
    if args.json:
        print(json.dumps(summary))
        return 0
    print(
        f"APM2 image ({summary['mode'].upper()}) under simavr (ATmega2560, 16 MHz) flying {summary['scenario']}"
        f" for {summary['duration_s']:g} s"
    )
    print(f"  telemetry reports it armed at {summary['armed_reported_s']} s; last state {summary['last_state']}")
    if summary["failsafe_reported_s"] is not None:
        sim = summary["simulator_state_times_s"]
        print(
            f"  failsafe         reported at {summary['failsafe_reported_s']} s ({summary['last_cause']}), disarmed at"
            f" {summary['disarmed_reported_s']} s"
            f" (the simulator's: {sim['failsafe']} s, {sim['disarmed after failsafe']} s)"
        )
    print(f"  final position   {summary['final_position_m']} m (the simulator's own flight of the same code:")
    print(f"                   {summary['simulator_final_position_m']} m)")
    print(f"  difference       {summary['final_difference_m']} m at the end, {summary['rms_difference_m']} m RMS")
    print(
        f"  peak tilt        {summary['peak_tilt_deg']} deg (the simulator's: {summary['simulator_peak_tilt_deg']} deg)"
    )
    for line in sitl_timing_lines(summary, res.period_cycles):
        print(line)
    return 0


def sitl_timing_lines(summary: dict, period_cycles: float) -> list[str]:
    """``omnicopter sitl``'s loop timing in words that say what each number is against the period: the ticks
    (start to start: a few cycles over the period is the start mark's latency, not a late tick) and the steps
    (the longest as a share of the period; above it, what that did and did not do)."""
    import textwrap

    period = int(round(period_cycles))
    late, overruns = summary["ticks_late"], summary["loop_overruns"]
    longest_tick, longest_step = summary["longest_tick_cycles"], summary["longest_step_cycles"]
    tick_over, step_over = longest_tick - period, longest_step - period
    ticks = f"{summary['ticks']:,}, {'none' if late == 0 else f'{late:,}'} late, " + (
        "no period missed" if overruns == 0 else f"{overruns:,} periods missed (the overrun counter)"
    )
    if late:
        ticks += f"; start to start up to {longest_tick:,} cycles, {tick_over:,} over the {period:,}-cycle period"
    elif tick_over > 0 and step_over > 0:
        ticks += (
            f"; start to start at most {longest_tick:,} cycles, {tick_over:,} over the {period:,}-cycle period "
            "after a step that ran past it (below), within the 1 % a tick may start late and count as on time"
        )
    elif tick_over > 0:
        ticks += (
            f"; start to start at most {longest_tick:,} cycles: the {period:,}-cycle period and {tick_over:,} "
            "cycles of the start mark's latency (the tick's IMU read begins a few cycles after the timer's "
            "interrupt, by what the chip was doing then), not a late tick"
        )
    share = 100.0 * longest_step / period
    percent = f"{share:.1f} %" if abs(share - 100.0) < 1.0 else f"{share:.0f} %"
    steps = (
        f"sensors, commands and tasks {summary['step_cycles_median']:,.0f} cycles median, longest "
        f"{longest_step:,} cycles of the {period:,}-cycle period ({percent}"
    )
    if step_over <= 0:
        steps += f", {-step_over:,} to spare)"
    else:
        steps += f"), {step_over:,} cycles over it: the tick after it started that much late" + (
            ", within the 1 % counted as on time, and no period was missed (the overrun counter counts a timer "
            "interrupt that comes twice during one step)"
            if late == 0 and overruns == 0
            else ""
        )
    return [
        textwrap.fill(text, 116, initial_indent=f"  {label:<17}", subsequent_indent=" " * 19)
        for label, text in (("loop ticks", ticks), ("steps", steps))
    ]


def _cmd_serve(args) -> int:
    from .output_folder import check_output_target, output_directory
    from .serve import NetworkVehicle, parse_address

    _require("pymavlink", "mavlink", "omnicopter serve")
    parse_address(args.mavlink)
    if not (np.isfinite(args.speed) and 0 <= args.speed <= 1000):
        raise OmnicopterError(f"--speed must be a number in [0, 1000] (0: as fast as it computes), got {args.speed}")
    if args.duration is not None and not (np.isfinite(args.duration) and 0 < args.duration <= 1e6):
        raise OmnicopterError(f"--duration must be a number of seconds in (0, 1e6], got {args.duration}")
    inputs = (args.scenario, args.vehicle)
    if args.out is not None:
        check_output_target(args.out, inputs)  # before the flight, not after it
    v = NetworkVehicle(args.vehicle, args.scenario, args.mavlink, mode=args.mode, seed=args.seed, law=args.controller)
    _say(
        args,
        f"omnicopter serve: {v.vehicle.name} ({v.controller.law}, {v.controller.mode}) on the ground, disarmed; "
        f"MAVLink 2 from udp port {v.local_port} to {args.mavlink} (then to whoever answers); Ctrl-C ends it",
    )
    try:
        summary = v.run(args.duration, args.speed)
    finally:
        v.close()
    if args.out is not None:
        with output_directory(args.out, "serve", inputs) as d:
            v.save(d, summary)
    link = summary["link"]
    _say(
        args,
        f"flew {summary['simulated_s']:.1f} s in {summary['wall_s']:.1f} s ({summary['real_time_factor']:.2f} x real "
        f"time); link: {link['rx_frames']} frames in ({link['rx_bad']} bad, {link['rx_refused']} refused), "
        f"{link['tx_frames']} out" + (f"; wrote {args.out}" if args.out is not None else ""),
    )
    return 0


def _import_error(module: str) -> ImportError | None:
    """Why ``module`` cannot be imported (None: it can). Imported, not only looked up: a package that is there but
    cannot load (a dependency of its own missing) is as missing as one that is not there."""
    import importlib

    try:
        importlib.import_module(module)
    except ImportError as exc:
        return exc
    return None


def _require(module: str, extra: str, what: str) -> None:
    """A one-line error (exit 2) naming the extra to install when an optional dependency is missing: every
    command that needs one checks it before any work (``omnicopter serve``, ``montecarlo``/``sweep --engine dask``,
    ``export mcap``)."""
    exc = _import_error(module)
    if exc is None:
        return
    # a package that is there but whose own import failed: say what failed, in the same line
    why = "" if exc.name in (None, module) else f" (importing it failed: {exc})"
    raise OmnicopterError(f"{what} needs the {module} package{why}: pip install 'omnicopter[{extra}]'")


def _require_program(program: str, what: str) -> None:
    """A one-line error (exit 2) when a program an option runs is not on the PATH."""
    import shutil

    if shutil.which(program) is None:
        raise OmnicopterError(
            f"{what} needs the {program} program on the PATH: apt-get install {program} (Debian, Ubuntu), "
            f"brew install {program} (macOS)"
        )


def _cmd_reproduce(args) -> int:
    from . import reproduce
    from .output_folder import check_output_target, output_directory

    if args.roa_runs < 1:
        raise ValueError(f"--roa-runs must be a positive integer, got {args.roa_runs}")
    out = check_output_target(args.out, (args.vehicle,))  # before the work, not after it
    # each section's start and end as it happens (flushed: a pipe or a log file sees them then, not at the end);
    # a bar only where the output is a terminal
    with output_directory(out, "reproduce", (args.vehicle,)) as d:  # written whole, or the folder left as it was
        metrics = reproduce.run(
            d,
            vehicle=args.vehicle,
            seed=args.seed,
            log=lambda line: _say(args, line),
            roa_runs=args.roa_runs,
            progress=not args.quiet and _on_terminal(sys.stdout),
        )
    _say(args, f"K_c matches the paper to 4 decimals: {metrics['kc']['match_4_decimals']}")
    for law, m in metrics["point_to_point"].items():
        _say(
            args,
            f"point-to-point {law:>8}: final error {m['final_error_m']:.3f} m, settling {m['settling_time_s']:.2f} s",
        )
    for row in metrics["nonlinear"]["attraction"]["table"]:
        _say(args, f"recovered from random upsets {row['law']:>10}: {100 * row['recovered']:.1f} % of {row['n']}")
    _say(args, f"wrote {out / 'report.md'} and figures in {metrics['wall_time_s']:.1f} s")
    return 0


def _on_terminal(stream) -> bool:
    isatty = getattr(stream, "isatty", None)
    return bool(isatty and isatty())


def _flight_options(s) -> None:
    """What run and montecarlo both let the command line change in a scenario."""
    from .laws import MODES
    from .scenario import SCENARIO_SCHEMA

    s.add_argument(
        "--mode",
        choices=MODES,
        help="m1: fixed fans, the vehicle tilts to move (the paper); m2: tilting fans push sideways at the held "
        "attitude (default: the scenario's)",
    )
    s.add_argument("--no-noise", action="store_true", help="switch the measurement noise off")
    s.add_argument("--no-disturbance", action="store_true", help="switch the periodic disturbances off")
    s.add_argument(
        "--actuators",
        choices=SCENARIO_SCHEMA["actuators"]["model"].choices,
        help="actuator model (default: the scenario's; docs/model.md)",
    )


def _engine_options(s) -> None:
    s.add_argument(
        "--engine",
        choices=("local", "dask"),
        default="local",
        help="local: this machine's threads; dask: chunks of runs on a Dask cluster, the same bytes (the [dask] "
        "extra; default: local)",
    )
    s.add_argument(
        "--address",
        help="with --engine dask: an existing scheduler, e.g. tls://host:8786 (with --tls-*) or tcp://host:8786 "
        "(default: a local cluster on 127.0.0.1, closed when the command ends)",
    )
    s.add_argument(
        "--workers", type=int, help="with --engine dask and no --address: local worker processes (default: 2)"
    )
    s.add_argument("--chunk-runs", type=int, help="with --engine dask: runs per chunk (default: about n / (4 workers))")
    s.add_argument(
        "--tls-ca-file",
        metavar="FILE",
        help="with --engine dask: mutual TLS, trusting the certificates this CA signed (PEM); needed for a tls:// "
        "--address, and a local cluster uses it too (docs/montecarlo.md 'Shared machines')",
    )
    s.add_argument("--tls-cert", metavar="FILE", help="with --tls-ca-file: this side's certificate (PEM)")
    s.add_argument("--tls-key", metavar="FILE", help="with --tls-cert: its private key (PEM; default: in --tls-cert)")


def _output_options(s) -> None:
    from .plots import FORMATS

    s.add_argument(
        "--no-plots", action="store_true", help="write the data files only (plotting is most of a run's time)"
    )
    s.add_argument("--plot-format", choices=FORMATS, default="png", help="figure format (default: %(default)s)")
    s.add_argument(
        "-q", "--quiet", action="store_true", help="no progress bar, no summary lines (errors still go to stderr)"
    )


def build_parser() -> argparse.ArgumentParser:
    from . import __version__
    from .laws import LAWS, MODES

    p = _Parser(prog="omnicopter", description="Model, control and simulate the Omnicopter MAV (DETC2012-70486).")
    p.add_argument("--version", action="version", version=f"omnicopter {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    s = sub.add_parser(
        "scenarios",
        help="list the built-in scenarios, or print one's TOML",
        description="List the built-in scenarios, or print one's TOML file (a starting point for your own).",
    )
    s.add_argument("action", nargs="?", choices=["list", "show"], default="list")
    s.add_argument("name", nargs="?", help="scenario name, with 'show'")
    s.add_argument(
        "--full",
        action="store_true",
        help="with 'show': every field the scenario runs with, defaults included, each with its unit, range and "
        "default as a comment",
    )
    s.set_defaults(func=_cmd_scenarios)

    s = sub.add_parser(
        "vehicles",
        help="list the built-in vehicles, or print one's TOML",
        description="List the built-in vehicles, or print one's TOML file.",
    )
    s.add_argument("action", nargs="?", choices=["list", "show"], default="list")
    s.add_argument("name", nargs="?", help="vehicle name, with 'show'")
    s.set_defaults(func=_cmd_vehicles)

    s = sub.add_parser(
        "run",
        help="fly a scenario and write logs and plots",
        description="Fly a scenario; write DIR/log.csv, DIR/log.parquet, DIR/run.json (units, "
        "metadata with the run's events, metrics) and PNG plots of position, attitude, controls and the 3D path (the "
        "events marked). Prints a summary and the events with their times: arming, a failsafe and its cause, "
        "touchdown, disarm, an empty battery, the failure check that stopped the run.",
    )
    s.add_argument("scenario", help="built-in scenario name or TOML file")
    s.add_argument("--vehicle", default="stevens2012", help="built-in vehicle name or TOML file (default: %(default)s)")
    s.add_argument("--controller", choices=LAWS, help="attitude law (default: the scenario's)")
    s.add_argument("--seed", type=int, default=0, help="seed of the measurement noise (default: %(default)s)")
    s.add_argument("--out", help="output folder (default: results/SCENARIO-CONTROLLER)")
    _flight_options(s)
    _output_options(s)
    s.set_defaults(func=_cmd_run)

    s = sub.add_parser(
        "montecarlo",
        help="many runs of a scenario: statistics over seeds and perturbations",
        description="Fly a scenario N times (own noise seed each, optional parameter perturbations), "
        "in C across threads; write DIR/runs.parquet (one row per run: seed, factors, "
        "metrics), DIR/summary.json (mean, std, percentiles, failures) and plots (trajectory "
        f"envelope of the first {ENVELOPE_RUNS} runs, metric histograms) with DIR/paths.parquet (the first "
        "runs' paths, for omnicopter replay). The same seed "
        "gives the same bytes whatever the thread count.",
    )
    s.add_argument("scenario", help="built-in scenario name or TOML file")
    s.add_argument("-n", type=int, required=True, help="number of runs")
    s.add_argument("--vehicle", default="stevens2012", help="built-in vehicle name or TOML file (default: %(default)s)")
    s.add_argument("--controller", choices=LAWS, help="attitude law (default: the scenario's)")
    s.add_argument(
        "--seed", type=int, default=0, help="master seed of noise seeds and perturbations (default: %(default)s)"
    )
    s.add_argument("--perturb", help="TOML file of per-run perturbations (docs/montecarlo.md)")
    s.add_argument("--threads", type=int, help="threads (default: all cores)")
    s.add_argument(
        "--failure-error",
        type=float,
        default=0.25,
        help="a run fails if it diverged or ended farther than this from the reference, m (default: %(default)s)",
    )
    s.add_argument("--out", help="output folder (default: results/montecarlo-SCENARIO-CONTROLLER)")
    _engine_options(s)
    _flight_options(s)
    _output_options(s)
    s.set_defaults(func=_cmd_montecarlo)

    s = sub.add_parser(
        "sweep",
        help="a grid or random design over scenario and vehicle parameters, a Monte Carlo at each point",
        description="Run a sweep file (docs/montecarlo.md, 'Sweeps'): each point a Monte Carlo of the file's runs; "
        "write DIR/sweep.parquet and DIR/sweep.csv (a row per point: its parameters, diverged runs, median, 5 %, "
        "95 % and mean of every metric) and a plot of the file's metric over two parameters.",
    )
    s.add_argument("file", help="sweep TOML file")
    s.add_argument(
        "--out",
        help="output folder (default: results/STEM, the file's name without .toml, when it has 'sweep' in it, "
        "else results/sweep-STEM)",
    )
    _engine_options(s)
    _output_options(s)
    s.set_defaults(func=_cmd_sweep)

    s = sub.add_parser(
        "gains",
        help="print controller gains",
        description="Print the LQR gain table of the paper's design (section IV-C) for a vehicle.",
    )
    s.add_argument("law", choices=["lqr"], help="which design")
    s.add_argument("--vehicle", default="stevens2012", help="built-in vehicle name or TOML file (default: %(default)s)")
    s.add_argument("--json", action="store_true", help="print one JSON object; its K is the 3 x 6 gain matrix")
    s.set_defaults(func=_cmd_gains)

    s = sub.add_parser(
        "export-gains",
        help="write the flight code's parameter block as a C header",
        description="Write the generated, labelled C header (oc_params_generated.h) with the "
        "flight parameters the simulator flies: vehicle constants, control law and "
        "gains, allocation, estimator, motor map, loop rates. The firmware builds "
        "include it (firmware/Makefile).",
    )
    s.add_argument("--vehicle", default="stevens2012", help="built-in vehicle name or TOML file (default: %(default)s)")
    s.add_argument(
        "--scenario",
        default="hover",
        help="scenario whose rates, estimator and gain overrides to use (default: %(default)s)",
    )
    s.add_argument("--controller", choices=LAWS, help="attitude law (default: the scenario's)")
    s.add_argument("--mode", choices=MODES, help="m1 or m2 (default: the scenario's)")
    s.add_argument("--out", help="output file (default: standard output)")
    s.set_defaults(func=_cmd_export_gains)

    s = sub.add_parser(
        "export-params",
        help="write the vehicle's MAVLink parameters as a QGroundControl .params file",
        description="Write the MAVLink parameters of the flight code (docs/ground-station.md, 'Parameters') with "
        "the values the design gives them, as a QGroundControl parameter file (Parameters, Tools, Load from file; "
        "MAVProxy's param load reads it too).",
    )
    s.add_argument("--vehicle", default="stevens2012", help="built-in vehicle name or TOML file (default: %(default)s)")
    s.add_argument(
        "--scenario", default="hover", help="scenario whose rates and gain overrides to use (default: %(default)s)"
    )
    s.add_argument("--controller", choices=LAWS, help="attitude law (default: the scenario's)")
    s.add_argument("--mode", choices=MODES, help="m1 or m2 (default: the scenario's)")
    s.add_argument("--out", help="output file (default: standard output)")
    s.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    s.set_defaults(func=_cmd_export_params)

    s = sub.add_parser(
        "export",
        help="write an existing run's log in another format (mcap: Foxglove)",
        description="Write DIR/log.mcap for the run in DIR (omnicopter run's output): Foxglove's FrameTransform for "
        "the body and each fan's tilt, a SceneUpdate with a simple vehicle model and the paths, and plot-friendly "
        "channels of references, state, controls, rotor speeds, saturation and wind (docs/replay.md). Needs the "
        "[foxglove] extra; omnicopter run writes it by itself when that is installed.",
    )
    s.add_argument("format", choices=["mcap"], help="output format")
    s.add_argument("folder", help="a run folder (run.json, log.parquet)")
    s.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    s.set_defaults(func=_cmd_export)

    s = sub.add_parser(
        "replay",
        help="write a replay page (DIR/replay.html) of a run or a Monte Carlo, or an MP4 with --video",
        description="Write DIR/replay.html: one self-contained page (no network; opens from file://) with the "
        "vehicle in 3D, its fans at their logged tilt, the flown and reference paths, a time slider with "
        "play/pause/speed and linked plots; for a Monte Carlo folder, the envelope of its runs. With --video, an "
        "MP4 of the run instead (matplotlib and ffmpeg).",
    )
    s.add_argument("folder", help="a run folder (omnicopter run) or a Monte Carlo folder (omnicopter montecarlo)")
    s.add_argument("--video", metavar="OUT.mp4", help="write an MP4 of the run here instead of the page")
    s.add_argument("--fps", type=int, default=30, help="with --video: frames per second (default: %(default)s)")
    s.add_argument("--speed", type=float, default=1.0, help="with --video: simulated s per video s (default: 1)")
    s.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    s.set_defaults(func=_cmd_replay)

    s = sub.add_parser(
        "sitl",
        help="fly the APM2 firmware image under simavr in closed loop with the simulator",
        description="Build the ArduPilotMega 2 image with the scenario's flight parameters and fly it on simavr's "
        "ATmega2560 against the simulated vehicle: IMU samples through its MPU-6000 SPI registers, the battery on "
        "its ADC, arm command, setpoint and position fixes over its telemetry port, ESC pulses read from its timers "
        "(docs/firmware.md 'The image in the loop'). Prints how far its flight ends from the simulator's own "
        "flight of the same code, and its loop timing. Needs avr-gcc and libsimavr-dev, and a clone of the "
        "repository (firmware/).",
    )
    s.add_argument("--vehicle", default="stevens2012", help="built-in vehicle name or TOML file (default: %(default)s)")
    s.add_argument(
        "--scenario", default="point-to-point", help="its last waypoint is the setpoint (default: %(default)s)"
    )
    s.add_argument("--duration", type=float, default=10.0, help="simulated seconds (default: %(default)s)")
    s.add_argument("--mode", choices=MODES, help="m1 or m2 (default: the scenario's)")
    s.add_argument("--imu-fault-at", type=float, metavar="S", help="the IMU fails at S seconds (both flights)")
    s.add_argument(
        "--imu-fault",
        choices=["read", "stuck"],
        default="read",
        help="read: the MPU-6000 stops answering; stuck: its samples freeze (default: %(default)s)",
    )
    s.add_argument("--build", default="build/sitl", help="build folder (default: %(default)s)")
    s.add_argument("--firmware", metavar="DIR", help="the repository's firmware folder (default: ./firmware)")
    s.add_argument("--json", action="store_true", help="print one JSON object")
    s.add_argument("--out", metavar="DIR", help="also write DIR/sitl.json, sitl.csv (both flights) and sitl.png")
    s.set_defaults(func=_cmd_sitl)

    s = sub.add_parser(
        "serve",
        help="a simulated vehicle on the network: MAVLink 2 over UDP for QGroundControl, MAVProxy, MAVSDK, pymavlink",
        description="Fly the simulated Omnicopter with its flight code and MAVLink endpoint in real time (times "
        "--speed), as PX4's and ArduPilot's SITL are: it sends MAVLink 2 to the --mavlink address (QGroundControl "
        "and mavproxy.py --master udpin:0.0.0.0:14550 listen there) and takes commands from whoever answers. It "
        "starts disarmed on the ground; the simulated motion capture's fixes are relayed into its link. Ctrl-C "
        "ends it cleanly; with --out the flight is written to DIR/log.parquet and DIR/serve.json (the link's "
        "counts). docs/ground-station.md. Needs the [mavlink] extra (pymavlink).",
    )
    s.add_argument("scenario", nargs="?", default="hover", help="its rates, noise and gains (default: %(default)s)")
    s.add_argument("--vehicle", default="stevens2012", help="built-in vehicle name or TOML file (default: %(default)s)")
    s.add_argument("--controller", choices=LAWS, help="attitude law (default: the scenario's)")
    s.add_argument("--mode", choices=MODES, help="m1 or m2 (default: the scenario's)")
    s.add_argument(
        "--mavlink", default="udp:127.0.0.1:14550", help="udp:HOST:PORT to send to first (default: %(default)s)"
    )
    s.add_argument("--speed", type=float, default=1.0, help="times real time; 0: as fast as it computes (default: 1)")
    s.add_argument("--duration", type=float, help="simulated seconds (default: until Ctrl-C)")
    s.add_argument("--seed", type=int, default=0, help="seed of the sensors' noise (default: %(default)s)")
    s.add_argument("--out", metavar="DIR", help="write DIR/log.parquet and DIR/serve.json at the end")
    s.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    s.set_defaults(func=_cmd_serve)

    s = sub.add_parser(
        "reproduce",
        help="reproduce the paper's simulations and write report.md",
        description="Run the paper's simulations (K_c table, Fig. 3 with the three controllers, "
        "Figs. 4-6), then what lies beyond them (M2, wind, the nonlinear laws' region of attraction and "
        "aggressive trajectories, integral action), and write the figures and report.md. Prints each section as it "
        "starts and ends, with its time (a progress bar on a terminal over the long batches), then a summary.",
    )
    s.add_argument("--out", default="results/reproduce", help="output folder (default: %(default)s)")
    s.add_argument("--vehicle", default="stevens2012", help="built-in vehicle name or TOML file (default: %(default)s)")
    s.add_argument("--seed", type=int, default=2012, help="seed of the measurement noise (default: %(default)s)")
    s.add_argument(
        "--roa-runs",
        type=int,
        default=10_000,
        help="random upsets per law in the region-of-attraction study (default: %(default)s)",
    )
    s.add_argument(
        "-q",
        "--quiet",
        action="store_true",
        help="print nothing but errors (by default each section's start and end with its time, a progress bar on a "
        "terminal, and a summary)",
    )
    s.set_defaults(func=_cmd_reproduce)
    return p


def _one_line_warning(message, category, filename, lineno, line=None) -> str:
    """A warning as the command line shows it: one line, without the source line Python would add."""
    return f"omnicopter: note: {message}\n"


def main(argv=None) -> int:
    import warnings

    parser = build_parser()
    args = parser.parse_args(argv)
    warnings.formatwarning = _one_line_warning
    previous = {}
    try:
        for signum in ENDING_SIGNALS:
            previous[signum] = signal.signal(signum, _raise_terminated)
    except ValueError:  # not the main thread: signals stay as they are
        pass
    try:
        return args.func(args)
    except OmnicopterError as exc:
        print(f"omnicopter {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except ValueError as exc:
        print(f"omnicopter {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except OSError as exc:
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"omnicopter {args.command}: error: {where}{exc.strerror or exc or type(exc).__name__}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt as exc:
        name, code = "interrupted", EXIT_INTERRUPTED
        if isinstance(exc, Terminated):
            name, code = f"ended by {signal.Signals(exc.signum).name}", 128 + exc.signum
        print(
            f"omnicopter {args.command}: {name} (nothing written: output folders are replaced only when complete)",
            file=sys.stderr,
        )
        return code
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


if __name__ == "__main__":
    sys.exit(main())
