#!/usr/bin/env bash
# The source distribution installs: build it, install it into a fresh virtual environment (the heavy
# dependencies are taken from the running Python's site-packages, so nothing is downloaded twice), and run
# CLI commands from that environment, checking it imported the installed copy, not the working tree.
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 -m build --sdist --outdir "$work/dist" . >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
sdist=$(ls "$work"/dist/omnicopter-*.tar.gz)
python3 -m venv --system-site-packages "$work/venv"
# Run from inside a virtual environment, the new one's "system" packages are the base interpreter's, not this
# environment's: it is given this environment's site-packages as well, as paths (their .pth files, an editable
# install of omnicopter among them, are not run, so the copy installed below is the one imported).
inner=$("$work/venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
python3 -c 'import site; print("\n".join(site.getsitepackages()))' >"$inner/outer-site-packages.pth"
"$work/venv/bin/python" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps "$sdist"
cd "$work"
where=$("$work/venv/bin/python" -c 'import omnicopter; print(omnicopter.__file__)')
case "$where" in
  "$work/venv/"*) ;;
  *) echo "sdist check: imported omnicopter from $where, not from the fresh environment"; exit 1 ;;
esac
"$work/venv/bin/omnicopter" gains lqr --json >/dev/null
"$work/venv/bin/omnicopter" run hover --no-plots --quiet --out "$work/run"
test -s "$work/run/log.parquet"
echo "sdist check: $(basename "$sdist") built, installed into a fresh environment, and ran (gains, run)"
