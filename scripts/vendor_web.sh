#!/usr/bin/env bash
# Fetch the replay page's scripts (src/omnicopter/web/) from the npm registry at their pinned versions.
# Run by hand when a version changes; the files are committed, so neither install nor run time downloads anything.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
web="$here/src/omnicopter/web"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
npm pack --silent three@0.159.0 uplot@1.6.31 >/dev/null
mkdir three uplot
tar xzf three-0.159.0.tgz -C three
tar xzf uplot-1.6.31.tgz -C uplot
cp three/package/build/three.min.js "$web/three.min.js"
cp uplot/package/dist/uPlot.iife.min.js uplot/package/dist/uPlot.min.css "$web/"
echo "updated $web (three 0.159.0, uplot 1.6.31); LICENSES.md names them"
