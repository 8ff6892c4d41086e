"""Builds the C core into the extension module ``omnicopter._core`` (cffi, API mode).

The declarations handed to cffi are read from the core's own headers, so the extension can never
disagree with the C sources about a struct layout or a signature: preprocessor lines are dropped except
integer ``#define`` constants, which cffi exposes as module constants.
"""

import pathlib
import re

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
    "model/oc_plant.h",
    "model/oc_lanes.h",
    "model/oc_power.h",
    "fc/oc_allocation.h",
    "fc/oc_fc.h",
    "fc/oc_estimator.h",
    "fc/oc_motor.h",
    "fc/oc_flight.h",
    "sim/oc_rng.h",
    "sim/oc_imu.h",
    "sim/oc_metrics.h",
    "sim/oc_block.h",
    "sim/oc_batch.h",
]
SOURCES = sorted(str(p.relative_to(CORE.parent)) for d in ("model", "fc", "sim") for p in (CORE / d).glob("*.c"))
_INT_DEFINE = re.compile(r"^#define\s+\w+\s+-?\d+\s*$")


def _declarations(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    lines = []
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("#") and not _INT_DEFINE.match(stripped):
            continue
        lines.append(line)
    return "\n".join(lines)


def make_builder(module: str, real: str, defines: list[tuple[str, str | None]]) -> FFI:
    """An FFI builder of the whole core as ``module``, with the flight code's number type ``real``."""
    ffi = FFI()
    ffi.cdef(f"typedef {real} oc_real;\n" + "\n".join(_declarations((CORE / h).read_text()) for h in HEADERS))
    ffi.set_source(
        module,
        "\n".join(f'#include "{h.split("/")[1]}"' for h in HEADERS),
        sources=SOURCES,
        include_dirs=[str((CORE / d).relative_to(CORE.parent)) for d in ("model", "fc", "sim")],
        define_macros=defines,
        # -O2 measured faster than -O3 and -march builds here; LTO lets the plant's small functions inline
        # across files. No -ffast-math and no FMA contraction (-std=c99 keeps it off): bit-reproducible.
        extra_compile_args=["-std=c99", "-O2", "-fno-math-errno", "-flto", "-fopenmp", "-fno-semantic-interposition"],
        extra_link_args=["-O2", "-flto", "-fopenmp", "-fno-semantic-interposition"],
        libraries=["m"],
    )
    return ffi


#: The package's core: the flight code in single precision, as on the vehicle (core/fc/oc_fc_real.h).
ffibuilder = make_builder("omnicopter._core", "float", [])
#: The same sources with the flight code in double precision, only to measure what float32 costs.
ffibuilder_fc64 = make_builder("omnicopter._core_fc64", "double", [("OC_FC_DOUBLE", None)])

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
