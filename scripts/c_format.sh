#!/usr/bin/env bash
# clang-format over the hand-written C (generated headers are written by their generators and left out).
# With --check: list the files that are not formatted and fail; otherwise format them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files 'core/*.c' 'core/*.h' 'firmware/*.c' 'firmware/*.h' \
  | grep -v -e 'core/sim/oc_ziggurat_table.h' -e '^core/fc/mavlink/' -e '^firmware/generated/')
if [ "${1:-}" = "--check" ]; then
  bad=()
  for f in "${files[@]}"; do clang-format "$f" | cmp -s - "$f" || bad+=("$f"); done
  if [ ${#bad[@]} -gt 0 ]; then
    echo "not clang-formatted (run bash scripts/c_format.sh): ${bad[*]}"
    exit 1
  fi
  echo "clang-format: ${#files[@]} C files formatted"
else
  clang-format -i "${files[@]}"
fi
