"""Builds the C core into the extension module ``omnicopter._core`` (cffi, API mode).

The declarations handed to cffi are read from the core's own headers, so the extension can never
disagree with the C sources about a struct layout or a signature: preprocessor lines are dropped except
integer ``#define`` constants, which cffi exposes as module constants.
"""

import os
import pathlib
import re
import shlex
import subprocess
import sysconfig
import tempfile

from cffi import FFI

CORE = pathlib.Path(__file__).resolve().parent.parent
HEADERS = [
    "model/oc_state.h",
    "model/oc_vehicle.h",
    "model/oc_rotation.h",
    "model/oc_wrench.h",
    "model/oc_rigid_body.h",
    "model/oc_ground.h",
    "model/oc_actuators.h",
    "model/oc_disturbance.h",
    "model/oc_aero.h",
    "model/oc_wind.h",
    "model/oc_plant.h",
    "model/oc_lanes.h",
    "model/oc_power.h",
    "fc/oc_allocation.h",
    "fc/oc_tilt_allocation.h",
    "fc/oc_nonlinear.h",
    "fc/oc_fc.h",
    "fc/oc_estimator.h",
    "fc/oc_motor.h",
    "fc/oc_link.h",
    "fc/oc_supervisor.h",
    "fc/oc_flight.h",
    "fc/oc_mavlink.h",
    "sim/oc_rng.h",
    "sim/oc_sensor_lanes.h",
    "sim/oc_imu.h",
    "sim/oc_metrics.h",
    "sim/oc_block.h",
    "sim/oc_batch.h",
    "sim/oc_wind_series.h",
]
SOURCES = sorted(str(p.relative_to(CORE.parent)) for d in ("model", "fc", "sim") for p in (CORE / d).glob("*.c"))
_INT_DEFINE = re.compile(r"^#define\s+\w+\s+-?\d+\s*$")
#: A struct's members of a library's types that Python does not read (oc_mavlink.h: MAVLink's parser state): cffi
#: is told "...;", and takes the struct's size and layout from the compiler.
_LIBRARY_MEMBERS = re.compile(r"^\s*OC_\w+_LIBRARY_MEMBERS\s*$")


def _declarations(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    lines = []
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("#") and not _INT_DEFINE.match(stripped):
            continue
        lines.append("    ...;" if _LIBRARY_MEMBERS.match(line) else line)
    return "\n".join(lines)


def _compiler() -> list[str]:
    """The C compiler setuptools will use: $CC, else Python's configured one."""
    cc = os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc"
    return shlex.split(cc)


def _supported(flags: list[str]) -> bool:
    """Whether the compiler accepts ``flags`` (compiling and linking a trivial program with them)."""
    with tempfile.TemporaryDirectory() as tmp:
        src = pathlib.Path(tmp) / "probe.c"
        src.write_text("int main(void) { return 0; }\n")
        try:
            res = subprocess.run(
                [*_compiler(), *flags, str(src), "-o", str(pathlib.Path(tmp) / "probe")],
                capture_output=True,
                check=False,
            )
        except OSError:
            return False
        return res.returncode == 0


#: Always: C99, and no contraction of a * b + c into a fused multiply-add, stated explicitly rather than left
#: to a compiler default (GCC contracts by default outside ISO modes; clang's default changed over versions):
#: the bit-for-bit results across CPUs and builds rest on it. -fno-math-errno lets sqrt inline.
BASE_FLAGS = ["-std=c99", "-O2", "-ffp-contract=off", "-fno-math-errno"]
#: Where the compiler supports them: OpenMP (batches across threads; without it one thread, same results),
#: LTO (the plant's small functions inline across files; measured faster than -O3 or -march builds here).
OPTIONAL_FLAGS = [["-fopenmp"], ["-flto"], ["-fno-semantic-interposition"]]


#: OC_SANITIZE=1 at build time (scripts/test_sanitized.sh): the core built with address and undefined-behaviour
#: sanitizers (float-cast-overflow included, every report fatal) for running the Python tests against it; no LTO.
SANITIZE_FLAGS = [
    "-fsanitize=address,undefined,float-cast-overflow",
    "-fno-sanitize-recover=all",
    "-fno-omit-frame-pointer",
    "-g",
]


def compile_flags() -> list[str]:
    """The flags the core is built with on this machine (each optional one probed)."""
    if os.environ.get("OC_SANITIZE") == "1":
        return BASE_FLAGS + SANITIZE_FLAGS + (["-fopenmp"] if _supported(["-fopenmp"]) else [])
    return BASE_FLAGS + [f for opt in OPTIONAL_FLAGS if _supported(opt) for f in opt]


def make_builder(module: str, real: str, defines: list[tuple[str, str | None]], flags: list[str]) -> FFI:
    """An FFI builder of the whole core as ``module``, with the flight code's number type ``real``."""
    ffi = FFI()
    ffi.cdef(f"typedef {real} oc_real;\n" + "\n".join(_declarations((CORE / h).read_text()) for h in HEADERS))
    ffi.set_source(
        module,
        "\n".join(f'#include "{h.split("/")[1]}"' for h in HEADERS),
        sources=SOURCES,
        include_dirs=[str((CORE / d).relative_to(CORE.parent)) for d in ("model", "fc", "sim")],
        define_macros=defines,
        extra_compile_args=flags,
        extra_link_args=[f for f in flags if f != "-std=c99" and f != "-ffp-contract=off"],
        libraries=["m"],
    )
    return ffi


_FLAGS = compile_flags()
#: The package's core: the flight code in single precision, as on the vehicle (core/fc/oc_fc_real.h).
ffibuilder = make_builder("omnicopter._core", "float", [], _FLAGS)
#: The same sources with the flight code in double precision, only to measure what float32 costs.
ffibuilder_fc64 = make_builder("omnicopter._core_fc64", "double", [("OC_FC_DOUBLE", None)], _FLAGS)

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
