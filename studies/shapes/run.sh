#!/usr/bin/env bash
# The shapes study: the paper's four shapes through `shapeflow shape`, then the filling error
# against the number of spheres, plotted to filling_error.png; shapes.png shows the markers and the
# fillings. About a minute on 2 cores.
# Usage: studies/shapes/run.sh [BUILD_DIR] [PYTHON]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build}" && pwd)
python=${2:-/usr/bin/python3}
out="$build/studies/shapes"
mkdir -p "$out"
shapeflow="$build/bin/shapeflow"

shapes=(spheroid_ar2.5 spheroid_ar1.25 disc fibre_ar5)
for shape in "${shapes[@]}"; do
  echo "== $shape"
  "$shapeflow" shape "$here/$shape.toml" -o "$out/$shape"
done

"$python" "$here/plot_shapes.py" "$out/shapes.png" "${shapes[@]/#/$out/}"

echo "== filling error against the number of spheres"
for shape in "${shapes[@]}"; do
  for n in 1 2 4 8 16 32 64; do
    "$shapeflow" shape "$here/$shape.toml" --set filling.spheres=$n -o "$out/filling/$shape/n$n" \
      2>&1 | grep -E "spheres:" || true
  done
done
"$python" "$here/plot_filling_error.py" "$out/filling" "$out/filling_error.png"
echo "figures: $out/shapes.png, $out/filling_error.png; ParaView: open $out/<shape>/markers.xmf and spheres.xmf"
