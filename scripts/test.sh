#!/usr/bin/env bash
# The project's test command (README, .ci/run): installs the package with its test and lint extras; checks
# lint, format and types (ruff, mypy); builds the C core alone with warnings as errors and sanitizers and runs
# its unit tests (ctest); checks that the source distribution installs; then runs the Python tests.
set -euo pipefail
cd "$(dirname "$0")/.."
# Firmware toolchains for the AVR and Cortex-M4F tests (tests/test_firmware.py), headless Chromium for the replay
# page and ffmpeg for its video (tests/test_replay.py), from Debian's packages.
need=()
for tool in avr-gcc arm-none-eabi-gcc qemu-system-arm cmake make cc pkg-config clang clang-format chromium ffmpeg; do
  command -v "$tool" >/dev/null || need+=("$tool")
done
[ -f /usr/include/simavr/sim_avr.h ] || need+=(simavr)
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
    echo "installing toolchains for: ${need[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq build-essential cmake pkg-config gcc-avr avr-libc \
      binutils-avr simavr libsimavr-dev libelf-dev gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm \
      clang clang-format libomp-dev chromium ffmpeg >/dev/null
  else
    echo "note: missing ${need[*]}; the tests that need them will be skipped (run as root with apt-get to install)"
  fi
fi
python3 -m pip install --quiet --disable-pip-version-check '.[test,lint,dask,gym,foxglove,mavlink,ground]'
echo "== lint, format, types, generated files"
python3 -m ruff check .
python3 -m ruff format --check .
python3 -m mypy
if command -v clang-format >/dev/null; then bash scripts/c_format.sh --check; fi
python3 scripts/mavlink_generate.py --check  # core/fc/mavlink/ is what mavgen makes of pymavlink's definitions
echo "== C core: -Wall -Wextra -Werror, address and undefined-behaviour sanitizers"
cmake -S . -B build/host-sanitize -DOC_SANITIZE=ON -DOC_WERROR=ON -DCMAKE_BUILD_TYPE=Debug
cmake --build build/host-sanitize --parallel 2
ctest --test-dir build/host-sanitize --output-on-failure
if command -v clang >/dev/null; then
  echo "== C core with clang, -Werror"
  CC=clang cmake -S . -B build/host-clang -DOC_WERROR=ON
  cmake --build build/host-clang --parallel 2
  ctest --test-dir build/host-clang --output-on-failure
fi
echo "== source distribution"
bash scripts/check_sdist.sh
echo "== Python tests"
# In a random order (pytest-randomly, the same order for the sanitized run below): a test that depends on which
# tests ran before it fails; the seed is printed so that the order can be replayed with --randomly-seed.
order="$(python3 -c 'import secrets; print(secrets.randbelow(2**32))')"
echo "test order: --randomly-seed=$order"
# Two pytest workers, a test file to each at a time (its module fixtures, the firmware and SITL builds, are then
# built once): 9 minutes become 5 on two cores.
python3 -m pytest -q -p no:cacheprovider -n 2 --dist loadfile --randomly-seed="$order"
echo "== the tests that drive the C core, against the core built with ASan and UBSan (float-cast-overflow included)"
# Two workers, a test to each at a time (these files' module fixtures are cheap; the two LP-oracle tests of the tilt
# allocation, two minutes each under the sanitizers, then run side by side): 9 minutes become 5.5.
bash scripts/test_sanitized.sh -n 2 --dist load --randomly-seed="$order" tests/test_dynamics.py tests/test_wrench.py tests/test_lanes.py tests/test_block.py \
  tests/test_batch.py tests/test_rng.py tests/test_sensors.py tests/test_failures.py tests/test_allocation.py \
  tests/test_tilt_allocation.py tests/test_stepping.py tests/test_gym.py tests/test_wind.py tests/test_properties.py \
  tests/test_nonlinear.py tests/test_supervisor.py \
  tests/test_fuzz_files.py tests/test_memory.py tests/test_api_strict.py tests/test_mavlink.py
