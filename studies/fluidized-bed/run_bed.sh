#!/usr/bin/env bash
# The fluidized bed of spheres and of ellipsoids (studies/fluidized-bed/README.md).
# Usage: run_bed.sh BUILD_DIR PYTHON [demo|spheres|ellipsoids|both] [RANKS]
#   demo:       a 30 x 8 x 150 mm slice of the bed, 2,000 beads and 1,400 ellipsoids, 0.6 s
#               (make demo: a few minutes on 2 cores)
#   spheres, ellipsoids, both: the full bed (17,562 beads; 12,085 ellipsoids), 10 s each;
#               restartable: a second call continues each run from its last checkpoint
#               (to the case's end_time, or a later one: --set run.end_time=20 in run())
set -euo pipefail
build=${1:-build}
python=${2:-/usr/bin/python3}
what=${3:-demo}
ranks=${4:-2}
here=$(cd "$(dirname "$0")" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run() {  # CASE OUT [--set ...]
  local case=$1 out=$2
  shift 2
  local restart=()
  [[ -f $out/checkpoint.h5 ]] && restart=(--restart "$out/checkpoint.h5")  # continue to end_time
  mpirun -n "$ranks" --oversubscribe "$build/bin/shapeflow" bed "$here/$case" -o "$out" \
    "${restart[@]}" "$@"
}
if [[ $what == demo ]]; then
  out=$build/studies/fluidized-bed/demo
  small=(--set 'bed.size=[0.03,0.008,0.15]' --set 'bed.cells=[10,3,50]' --set run.end_time=0.6
         --set run.statistics_start=0.3 --set output.fields_every=0.1 --set output.probe_height=0.015
         --set output.checkpoint_every=0)
  rm -rf "$out"
  run spheres.toml "$out/spheres" "${small[@]}" --set types.beads.count=2000 \
    --set 'types.beads.region_upper=[0.03,0.008,0.1]'
  run ellipsoids.toml "$out/ellipsoids" "${small[@]}" --set types.ellipsoids.count=1400 \
    --set 'types.ellipsoids.region_upper=[0.03,0.008,0.14]'
else
  out=$build/studies/fluidized-bed
  [[ $what == spheres || $what == both ]] && run spheres.toml "$out/spheres"
  [[ $what == ellipsoids || $what == both ]] && run ellipsoids.toml "$out/ellipsoids"
fi
runs=()
for kind in spheres ellipsoids; do
  [[ -f $out/$kind/summary.json ]] && runs+=("$kind=$out/$kind")
done
"$python" "$here/plot_bed.py" "$out/bed.png" "${runs[@]}"
[[ -f $out/ellipsoids/summary.json ]] &&
  "$python" "$here/plot_snapshot.py" "$out/figure6.png" "$out/ellipsoids"
true
