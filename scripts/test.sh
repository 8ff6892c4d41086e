#!/usr/bin/env bash
# The project's test command (README, .ci/run): installs the package with its test extras, builds the C core
# alone with sanitizers and runs its unit tests (ctest), then runs the Python tests.
set -euo pipefail
cd "$(dirname "$0")/.."
# Firmware toolchains for the AVR and Cortex-M4F tests (tests/test_firmware.py), from Debian's packages.
need=()
for tool in avr-gcc arm-none-eabi-gcc qemu-system-arm cmake make cc pkg-config; do
  command -v "$tool" >/dev/null || need+=("$tool")
done
[ -f /usr/include/simavr/sim_avr.h ] || need+=(simavr)
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
    echo "installing toolchains for: ${need[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq build-essential cmake pkg-config gcc-avr avr-libc \
      binutils-avr simavr libsimavr-dev libelf-dev gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm >/dev/null
  else
    echo "note: missing ${need[*]}; the firmware tests will be skipped (run as root with apt-get to install)"
  fi
fi
python3 -m pip install --quiet --disable-pip-version-check '.[test]'
cmake -S . -B build/host-sanitize -DOC_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug >/dev/null
cmake --build build/host-sanitize --parallel 2 >/dev/null
ctest --test-dir build/host-sanitize --output-on-failure
python3 -m pytest -q -p no:cacheprovider
