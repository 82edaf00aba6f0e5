#!/usr/bin/env bash
# An ensemble of placements of one bed (studies/fluidized-bed/investigations.md, "Three
# placements"): the case run from rest once per dem.seed, one rank each, side by side, then
# seed_ensemble.py over the members. Resumable: a member whose summary.json has reached the end
# time is kept, one with a checkpoint continues from it (the same --set options), and the rest
# start from rest.
# Usage: run_ensemble.sh BUILD_DIR PYTHON CASE SEEDS END_TIME [--set KEY=VALUE ...]
#   CASE: spheres or ellipsoids (this folder's CASE.toml); SEEDS: a comma-separated list, e.g.
#   2,3; the members go to BUILD_DIR/studies/fluidized-bed/ensemble-CASE-seedN, their logs beside
#   them, the figure to BUILD_DIR/studies/fluidized-bed/ensemble-CASE.png (window from the
#   statistics' start, run.statistics_start, to END_TIME). SHAPEFLOW=path runs another binary (a member continued
#   across a code change must keep the binary it started with).
#   The ellipsoids' case starts on an exact lattice: pass --set types.ellipsoids.lattice_jitter=1,
#   or every seed places them alike.
set -euo pipefail
build=${1:?BUILD_DIR}
python=${2:?PYTHON}
kind=${3:?CASE}
seeds=${4:?SEEDS}
end=${5:?END_TIME}
shift 5
here=$(cd "$(dirname "$0")" && pwd)
binary=${SHAPEFLOW:-$build/bin/shapeflow}
case=$here/$kind.toml
[[ -f $case ]] || { echo "run_ensemble.sh: no case $case" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$build/studies/fluidized-bed
mkdir -p "$out"

finished() {  # DIR: summary.json at the end time
  [[ -f $1/summary.json ]] &&
    "$python" -c "import json, sys; sys.exit(json.load(open('$1/summary.json'))['time'] < $end - 1e-9)"
}

members=() pids=()
for seed in ${seeds//,/ }; do
  dir=$out/ensemble-$kind-seed$seed
  members+=("$kind:$seed=$dir")
  if finished "$dir"; then
    echo "seed $seed: done ($dir)"
    continue
  fi
  restart=()
  [[ -f $dir/checkpoint.h5 ]] && restart=(--restart "$dir/checkpoint.h5")
  echo "seed $seed: ${restart:+continuing }to $end s, log $dir.log"
  mpirun -n 1 --bind-to none "$binary" bed "$case" -o "$dir" "${restart[@]}" \
    --set run.end_time="$end" --set dem.seed="$seed" --set output.checkpoint_every=0.1 "$@" \
    >>"$dir.log" 2>&1 &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
((status == 0)) || { echo "run_ensemble.sh: a member failed; see its log" >&2; exit 1; }
first=${members[0]#*=}
from=$("$python" -c "import json; print(json.load(open('$first/summary.json'))['statistics']['from'])")
"$python" "$here/seed_ensemble.py" "$out/ensemble-$kind.png" "${members[@]}" --from "$from" --until "$end"
