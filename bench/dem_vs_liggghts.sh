#!/usr/bin/env bash
# DEM speed beside LIGGGHTS 3.8 on the same machine, same particles, same step: the bed of
# studies/dem/bed_benchmark.toml (19,322 spheres) in two phases,
#   dilute:  falling from a lattice of 6 mm spacing (few contacts),
#   settled: spheres inserted at random, poured and settled by shapeflow for 0.6 s.
# Both codes start each phase from the same positions and velocities (a LIGGGHTS data file written
# from shapeflow's checkpoint) and run STEPS steps on one core; the figure is particle-steps per
# second of the time-stepping loop (LIGGGHTS: "Loop time"; shapeflow: summary.json step_time).
# Usage: bench/dem_vs_liggghts.sh [BUILD_DIR] [STEPS]. About 5 minutes the first time (the pour),
# 20 s after.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-build}" && pwd)
steps=${2:-2000}
python=/usr/bin/python3
work="$build/bench/dem_vs_liggghts"
mkdir -p "$work"
shapeflow="$build/bin/shapeflow"
case_file="$root/studies/dem/bed_benchmark.toml"
dt=1e-5
end=$($python -c "print($steps * $dt)")
export OMP_NUM_THREADS=1

prepare() {  # phase, extra --set options
  local phase=$1; shift
  "$shapeflow" dem "$case_file" "$@" -o "$work/$phase-setup" > "$work/$phase-setup.log" 2>&1
  $python "$root/studies/dem/liggghts/to_liggghts_data.py" "$work/$phase-setup/checkpoint.h5" \
    0.1 0.1 0.5 0.002 2500 "$work/$phase.data" "$work/$phase.csv" > /dev/null
}

measure() {  # phase -> prints "shapeflow liggghts" particle-steps per second
  local phase=$1
  "$shapeflow" dem "$case_file" --set types.beads.placement=file --set "types.beads.file=$work/$phase.csv" \
    --set "dem.end_time=$end" -o "$work/$phase-shapeflow" > "$work/$phase-shapeflow.log" 2>&1
  local ours
  ours=$($python -c "import json; print(json.load(open('$work/$phase-shapeflow/summary.json'))['particle_steps_per_second'])")
  local loop
  loop=$(cd "$work" && liggghts -in "$root/studies/dem/liggghts/in.bed" -var DATA "$phase.data" \
           -var STEPS "$steps" -var XHI 0.1 -var YHI 0.1 -var ZHI 0.5 -echo none -log none 2>&1 |
         awk '/Loop time of/ {print $4}')
  local theirs
  theirs=$($python -c "print(19322 * $steps / $loop)")
  echo "$ours $theirs"
}

echo "== preparing the dilute phase (lattice) and, once, the settled phase (0.6 s of pouring)"
prepare dilute --set types.beads.lattice_spacing=0.006 --set dem.end_time=1e-5
[ -f "$work/settled.data" ] || prepare settled --set types.beads.placement=random --set dem.end_time=0.6

printf "\n%-10s %22s %22s %8s\n" phase "shapeflow [p-steps/s]" "LIGGGHTS [p-steps/s]" ratio
for phase in dilute settled; do
  read -r ours theirs <<< "$(measure $phase)"
  printf "%-10s %22.3e %22.3e %8.2f\n" "$phase" "$ours" "$theirs" "$($python -c "print($ours / $theirs)")"
done
