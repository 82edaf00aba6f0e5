#!/usr/bin/env bash
# Parallel scaling of the DEM (issue 6), on the ranks of this machine:
#   strong: the settled bed of bench/dem_vs_liggghts.sh (19,322 spheres, every one in contact) on
#           1 and 2 ranks, split along x (dem.processors = [2, 1, 1]), and on 2 ranks as PETSc
#           splits the tall box by itself (along z: the bed lies in the lower rank);
#   weak:   8,064 spheres per rank on a lattice settling onto the floor, the box 0.05 m wide per
#           rank along x, on 1, 2 and 4 ranks (4 ranks share this machine's 2 cores).
# Prints particle-steps per second, the parallel efficiency (rate on P ranks / (P x rate on one)),
# particles and ghosts per rank and the communication share of a step from summary.json.
# Usage: bench/dem_scaling.sh [BUILD_DIR] [STEPS]. About 2 minutes once the settled bed exists
# (bench/dem_vs_liggghts.sh makes it; this script makes it too if missing, 5 minutes more).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-build}" && pwd)
steps=${2:-2000}
python=/usr/bin/python3
shapeflow="$build/bin/shapeflow"
case_file="$root/studies/dem/bed_benchmark.toml"
work="$build/bench/dem_scaling"
settled="$build/bench/dem_vs_liggghts/settled.csv"
mkdir -p "$work"
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
end=$($python -c "print($steps * 1e-5)")

if [ ! -f "$settled" ]; then
  echo "== pouring the settled bed once (0.6 s)"
  mkdir -p "$(dirname "$settled")"
  "$shapeflow" dem "$case_file" --set types.beads.placement=random --set dem.end_time=0.6 \
    -o "$work/settled-setup" > "$work/settled-setup.log" 2>&1
  $python "$root/studies/dem/liggghts/to_liggghts_data.py" "$work/settled-setup/checkpoint.h5" \
    0.1 0.1 0.5 0.002 2500 "$(dirname "$settled")/settled.data" "$settled" > /dev/null
fi

run() {  # name ranks options... -> runs shapeflow dem and prints its figures
  local name=$1 ranks=$2; shift 2
  mpirun --oversubscribe -n "$ranks" "$shapeflow" dem "$case_file" --set "dem.end_time=$end" \
    "$@" -o "$work/$name" > "$work/$name.log" 2>&1
  $python - "$work/$name/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
b = s["load_balance"]
print(s["particle_steps_per_second"], b["ranks"], "x".join(map(str, b["layout"])),
      " ".join(str(int(p)) for p in b["particles"]), " ".join(str(int(g)) for g in b["ghosts"]),
      b["communication_share"])
PY
}

report() {  # title, then lines "label rate ranks layout particles... ghosts... share"
  local title=$1 base=""
  printf "\n== %s\n%-26s %6s %8s %14s %11s %22s %16s %8s\n" "$title" case ranks layout \
    "p-steps/s" efficiency "particles per rank" "ghosts per rank" comm
  while IFS='|' read -r label figures; do
    read -r rate ranks layout rest <<< "$figures"
    [ -z "$base" ] && base=$rate
    $python - "$label" "$rate" "$ranks" "$layout" "$base" "$figures" <<'PY'
import sys
label, rate, ranks, layout, base, figures = sys.argv[1:]
fields = figures.split()
ranks = int(ranks)
particles = fields[3:3 + ranks]
ghosts = fields[3 + ranks:3 + 2 * ranks]
share = float(fields[-1])
efficiency = float(rate) / (ranks * float(base))
print(f"{label:26s} {ranks:6d} {layout:>8s} {float(rate):14.3e} {efficiency:11.2f} "
      f"{'/'.join(particles):>22s} {'/'.join(ghosts):>16s} {100 * share:7.1f}%")
PY
  done
}

file_placement=(--set types.beads.placement=file --set "types.beads.file=$settled")
{
  echo "1 rank|$(run strong-1 1 "${file_placement[@]}")"
  echo "2 ranks, x split|$(run strong-2x 2 "${file_placement[@]}" --set 'dem.processors=[2,1,1]')"
  echo "2 ranks, PETSc's split|$(run strong-2 2 "${file_placement[@]}")"
} | report "strong scaling: the settled bed, 19,322 spheres, $steps steps"

weak_options() {  # ranks
  local p=$1
  echo --set "domain.upper=[$($python -c "print(0.05 * $p)"),0.1,0.2]" \
    --set "types.beads.count=$((8064 * p))" --set types.beads.lattice_spacing=0.0041 \
    --set "dem.processors=[$p,1,1]"
}
{
  for p in 1 2 4; do
    # shellcheck disable=SC2046
    echo "$p rank(s)|$(run "weak-$p" "$p" $(weak_options "$p"))"
  done
} | report "weak scaling: 8,064 spheres per rank settling from a lattice, $steps steps"
echo
echo "(4 ranks share 2 cores here: their efficiency is at most 0.5 by the machine, not the code)"
