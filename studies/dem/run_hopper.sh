#!/usr/bin/env bash
# Hopper discharge of spheroids against spheres (studies/dem/README.md).
# Usage: run_hopper.sh BUILD_DIR PYTHON [short]
#   full:  1,000 particles each, 1.2 s simulated (2.5 min on one core)
#   short: 300 particles each, 0.7 s simulated (the demo, about 1 min)
set -euo pipefail
build=${1:-build}
python=${2:-/usr/bin/python3}
here=$(cd "$(dirname "$0")" && pwd)
out=$build/studies/dem/hopper
short=()
if [[ ${3:-} == short ]]; then
  out=$build/studies/dem/hopper-short
  short=(--set types.grains.count=300 --set 'types.grains.region_upper=[0.1,0.024,0.35]'
         --set walls.shutter.remove_at=0.4 --set dem.end_time=0.7)
fi
mkdir -p "$out"
sphere='types.grains.shape={kind="sphere",d_eq=4e-3}'
rm -rf "$out/spheres" "$out/spheroids"
"$build/bin/shapeflow" dem "$here/hopper.toml" -o "$out/spheres" --set "$sphere" "${short[@]}"
"$build/bin/shapeflow" dem "$here/hopper.toml" -o "$out/spheroids" "${short[@]}"
"$python" "$here/plot_hopper.py" "$out/hopper.png" spheres="$out/spheres" spheroids="$out/spheroids"
