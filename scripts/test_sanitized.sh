#!/usr/bin/env bash
# The Python tests against the C core built with AddressSanitizer and UndefinedBehaviorSanitizer (float-cast-overflow
# included, every report fatal): the package is built with OC_SANITIZE=1 into a scratch folder that goes first on
# PYTHONPATH, and the sanitizer runtime is preloaded into the (uninstrumented) Python. Leak detection is off: the
# interpreter's own allocations at exit are not ours. Arguments go to pytest (default: the whole suite, about
# 30 minutes on two cores; scripts/test.sh runs the tests that drive the C core, the command line, plots, browser,
# Dask and firmware tests adding only Python-side coverage at several times the cost).
set -euo pipefail
cd "$(dirname "$0")/.."
site="$(pwd)/build/sanitized-site"
rm -rf "$site"
OC_SANITIZE=1 python3 -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation \
  --target "$site" . >/dev/null
asan="$(${CC:-cc} -print-file-name=libasan.so)"
ubsan="$(${CC:-cc} -print-file-name=libubsan.so)"
export PYTHONPATH="$site${PYTHONPATH:+:$PYTHONPATH}"
export LD_PRELOAD="$asan:$ubsan"
export ASAN_OPTIONS="detect_leaks=0:halt_on_error=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# a quarter of the tilt allocation's 10,000 LP-oracle demands (tests/test_tilt_allocation.py): the C paths are
# the sanitizers' concern, and scipy's LPs were most of the sanitized run's time
export OC_TEST_ORACLE_SHARE=0.25
python3 -c "import omnicopter, omnicopter._core as c; assert omnicopter.__file__.startswith('$site'), omnicopter.__file__"
python3 -m pytest -q -p no:cacheprovider "$@"
