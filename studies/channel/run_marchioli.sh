#!/usr/bin/env bash
# The channel of Marchioli et al. 2008 with spheres of St+ = 1, 5, 25 and fibres of aspect ratio 5
# at St+ = 5, one-way coupled, and the fibres four-way coupled too, all released into the same
# developed single-phase flow; then the plots. Usage: bash studies/channel/run_marchioli.sh BUILD_DIR PYTHON [short|full] [PARTICLES]
# "short" runs 2,000 particles for 0.2 s (a first look in minutes); "full" 20,000 (or PARTICLES)
# for 1 s after 4 s of single-phase flow: about an hour on one core for 10,000.
set -euo pipefail
build=${1:-build}
python=${2:-python3}
mode=${3:-full}
here=$(cd "$(dirname "$0")" && pwd)
out=$build/studies/channel
bin=$build/bin/shapeflow
mkdir -p "$out"
set_short=()
if [ "$mode" = short ]; then
  set_short=(--set run.end_time=0.2 --set run.statistics_start=0.05)
fi
# The flow the particles go into: developed for 24 h / u_tau (resumes if already there).
if [ ! -f "$out/flow/summary.json" ]; then
  flow_end=4.0
  [ "$mode" = short ] && flow_end=1.0
  "$bin" channel "$here/channel150.toml" -o "$out/flow" --set run.end_time=$flow_end \
    --set run.statistics_start=$(awk "BEGIN { print $flow_end / 2 }")
fi
start=$out/flow/checkpoint.h5
count=${4:-20000}
[ "$mode" = short ] && count=${4:-2000}
for st in 1:20.4e-6 5:45.6e-6 25:102e-6; do
  name=spheres_st${st%%:*}
  [ -f "$out/$name/summary.json" ] && continue
  "$bin" channel "$here/spheres_marchioli.toml" -o "$out/$name" --initial-flow "$start" \
    --set "types.spheres.shape.d_eq=${st##*:}" --set types.spheres.count=$count "${set_short[@]}"
done
if [ ! -f "$out/fibres_st5/summary.json" ]; then
  "$bin" channel "$here/fibres_marchioli.toml" -o "$out/fibres_st5" --initial-flow "$start" \
    --set types.fibres.count=$count "${set_short[@]}"
fi
# The same fibres four-way coupled: hard collisions (impulses detected a sub-step ahead).
if [ ! -f "$out/fibres_st5_4way/summary.json" ]; then
  "$bin" channel "$here/fibres_marchioli.toml" -o "$out/fibres_st5_4way" --initial-flow "$start" \
    --set types.fibres.count=$count --set coupling.mode=four-way \
    --set dem.particle_contacts=hard "${set_short[@]}"
fi
"$python" "$here/plot_particles.py" "$out"/spheres_st1 "$out"/spheres_st5 "$out"/spheres_st25 \
  "$out"/fibres_st5 "$out"/fibres_st5_4way -o "$out/marchioli.png"
"$python" "$here/plot_plane.py" "$out/fibres_st5" --y-plus 8 -o "$out/figure5.png"
