#!/usr/bin/env bash
# The project's test command (README, .ci/run): installs the package with its test extras, builds the C core
# alone with sanitizers and runs its unit tests (ctest), then runs the Python tests.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m pip install --quiet --disable-pip-version-check '.[test]'
cmake -S . -B build/host-sanitize -DOC_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug >/dev/null
cmake --build build/host-sanitize --parallel 2 >/dev/null
ctest --test-dir build/host-sanitize --output-on-failure
python3 -m pytest -q -p no:cacheprovider
