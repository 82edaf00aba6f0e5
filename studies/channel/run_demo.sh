#!/usr/bin/env bash
# The pipeline's last stage in the demo: spheroids driven by the table that the demo's campaign
# fitted (run studies/correlations/run_demo.sh first), in a short, coarse channel (10 s), with
# the particle statistics and the plane y+ = 8 plotted. usage: run_demo.sh BUILD PYTHON
set -euo pipefail
build=${1:-build}
python=${2:-python3}
here=$(cd "$(dirname "$0")" && pwd)
table=$build/studies/correlations/demo/table.h5
out=$build/studies/channel/demo
if [ ! -f "$table" ]; then
  echo "no $table: run studies/correlations/run_demo.sh $build $python first" >&2
  exit 1
fi
"$build/bin/shapeflow" channel "$here/demo.toml" -o "$out" --set "types.spheroids.correlation=$table"
"$python" "$here/plot_particles.py" "$out" -o "$out/particles.png"
"$python" "$here/plot_plane.py" "$out" --y-plus 8 --band 4 -o "$out/plane.png"
